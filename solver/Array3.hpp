#pragma once
/*
 * Array3: a view of a block of a 3D cell (or face) field addressed by global indices
 * (i, j, k), laid out with i fastest - the layout of a PETSc DMDA local (ghosted) vector.
 * Field3 owns such a block (serial use, tests, scratch arrays).
 */
#include <array>
#include <cassert>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace slosh6 {

/// An index box [start, start + size) in global cell indices.
struct IndexBox {
  std::array<int, 3> start{0, 0, 0};
  std::array<int, 3> size{0, 0, 0};
  [[nodiscard]] bool contains(int i, int j, int k) const {
    return i >= start[0] && i < start[0] + size[0] && j >= start[1] && j < start[1] + size[1] &&
           k >= start[2] && k < start[2] + size[2];
  }
  [[nodiscard]] std::size_t count() const {
    return static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1]) *
           static_cast<std::size_t>(size[2]);
  }
  /// Entries between neighbours along `axis` in a block over this box laid out with i
  /// fastest.
  [[nodiscard]] std::ptrdiff_t stride(int axis) const {
    return axis == 0 ? 1 : (axis == 1 ? size[0] : static_cast<std::ptrdiff_t>(size[0]) * size[1]);
  }
  /// Position of cell (i, j, k) in such a block.
  [[nodiscard]] std::ptrdiff_t linearIndex(int i, int j, int k) const {
    return (static_cast<std::ptrdiff_t>(k - start[2]) * size[1] + (j - start[1])) * size[0] +
           (i - start[0]);
  }
  /// The box grown by `g` cells on every side.
  [[nodiscard]] IndexBox grown(int g) const {
    return {{start[0] - g, start[1] - g, start[2] - g},
            {size[0] + 2 * g, size[1] + 2 * g, size[2] + 2 * g}};
  }
};

template <class T>
class Array3 {
 public:
  Array3() = default;
  Array3(T* data, const IndexBox& box) : data_(data), box_(box) {}
  /// A read-only view of a writable one.
  template <class U, class = std::enable_if_t<std::is_same_v<const U, T>>>
  Array3(const Array3<U>& writable)  // NOLINT(google-explicit-constructor): like T* -> const T*
      : data_(writable.data()), box_(writable.box()) {}

  T& operator()(int i, int j, int k) const {
    assert(box_.contains(i, j, k));
    return data_[box_.linearIndex(i, j, k)];
  }
  /// Value at cell c offset by one cell along `axis` (0, 1, 2) times `step`.
  T& shifted(int i, int j, int k, int axis, int step) const {
    return (*this)(i + (axis == 0 ? step : 0), j + (axis == 1 ? step : 0),
                   k + (axis == 2 ? step : 0));
  }
  [[nodiscard]] const IndexBox& box() const { return box_; }
  [[nodiscard]] T* data() const { return data_; }

 private:
  T* data_ = nullptr;
  IndexBox box_;
};

/// Owning block of a 3D field.
template <class T>
class Field3 {
 public:
  Field3() = default;
  Field3(const IndexBox& box, T value = T{}) : box_(box), values_(box.count(), value) {}
  [[nodiscard]] Array3<T> view() { return Array3<T>(values_.data(), box_); }
  [[nodiscard]] Array3<const T> view() const { return Array3<const T>(values_.data(), box_); }
  T& operator()(int i, int j, int k) { return view()(i, j, k); }
  const T& operator()(int i, int j, int k) const { return view()(i, j, k); }
  [[nodiscard]] const IndexBox& box() const { return box_; }
  [[nodiscard]] std::vector<T>& values() { return values_; }
  [[nodiscard]] const std::vector<T>& values() const { return values_; }

 private:
  IndexBox box_;
  std::vector<T> values_;
};

}  // namespace slosh6
