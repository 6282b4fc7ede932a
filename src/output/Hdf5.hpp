#pragma once
/*
 * Thin RAII layer over the HDF5 C API: every hid_t is owned by a Handle that closes it
 * with the right H5*close, and every call is checked (an HDF5 failure throws with the
 * call and the object named). Used serially by rank 0 for time histories; the CFD
 * solver's collective field output opens files with an MPI-IO access list.
 */
#include <hdf5.h>

#include <string>
#include <utility>
#include <vector>

namespace slosh6::h5 {

/// Owns one HDF5 identifier.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer, const std::string& what);
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
  Handle& operator=(Handle&& o) noexcept;
  [[nodiscard]] hid_t id() const { return id_; }
  void reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

/// Throw std::runtime_error naming `what` if status < 0.
void check(herr_t status, const std::string& what);

/// Create (truncate) a file for writing by this process alone. `latestFormat` selects the
/// newest file format, which single-writer/multiple-reader (SWMR) writing needs.
[[nodiscard]] Handle createFile(const std::string& path, bool latestFormat = false);
[[nodiscard]] Handle openFileReadOnly(const std::string& path);
/// Open a file that a single writer may have left open (SWMR: a killed run's history).
[[nodiscard]] Handle openFileReadOnlySwmr(const std::string& path);
[[nodiscard]] Handle createGroup(hid_t parent, const std::string& name);

void writeAttribute(hid_t object, const std::string& name, const std::string& value);

/// A float64 dataset of rows x columns (or rows), row-major; `columns` set to its second
/// dimension (1 for a one-dimensional dataset).
[[nodiscard]] std::vector<double> readRows(hid_t file, const std::string& path,
                                           std::size_t& columns);
void writeAttribute(hid_t object, const std::string& name, double value);

/// A float64 dataset of rows x columns (columns 0: one-dimensional), growing by rows,
/// chunked so that appends are cheap.
class ExtendibleDataset {
 public:
  ExtendibleDataset(hid_t parent, const std::string& name, std::size_t columns,
                    const std::string& units, std::size_t chunkRows);
  /// Append rows from a row-major buffer of rows x max(columns, 1) values.
  void append(const std::vector<double>& values);
  [[nodiscard]] hid_t id() const { return dataset_.id(); }
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  Handle dataset_;
  std::size_t columns_;
  std::size_t rows_ = 0;
  std::string name_;
};

}  // namespace slosh6::h5
