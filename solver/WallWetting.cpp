#include "WallWetting.hpp"

namespace slosh6 {
namespace {

constexpr double notReached = -1.0;

/// Calls f(ni, nj, nk) for each of the six face neighbours of (i, j, k).
template <class F>
void forFaceNeighbours(int i, int j, int k, F&& f) {
  for (int d = 0; d < 3; ++d) {
    for (const int s : {-1, 1}) {
      f(i + (d == 0 ? s : 0), j + (d == 1 ? s : 0), k + (d == 2 ? s : 0));
    }
  }
}

}  // namespace

WallWetting::WallWetting(const TankDomain& domain, const GhostedField& volume)
    : depth_(domain, notReached, OuterFill::Mirror) {
  forEachCell(domain.ghosted(), [&](int i, int j, int k) {
    depth_(i, j, k) = volume(i, j, k) > 0.0 ? 0.0 : notReached;
  });
  depth_.updateGhosts();
  for (int l = 1; l <= layers; ++l) {
    auto& cells = layer_[static_cast<std::size_t>(l - 1)];
    const auto previous = static_cast<double>(l - 1);
    forEachCell(domain.owned(), [&](int i, int j, int k) {
      if (depth_(i, j, k) != notReached) return;
      bool touches = false;
      forFaceNeighbours(
          i, j, k, [&](int a, int b, int c) { touches = touches || depth_(a, b, c) == previous; });
      if (touches) cells.push_back({i, j, k});
    });
    for (const Cell& x : cells) depth_(x[0], x[1], x[2]) = static_cast<double>(l);
    depth_.updateGhosts();
  }
}

void WallWetting::fill(GhostedField& c) const {
  for (int l = 1; l <= layers; ++l) {
    const auto previous = static_cast<double>(l - 1);
    for (const Cell& x : layer_[static_cast<std::size_t>(l - 1)]) {
      double sum = 0.0;
      int count = 0;
      forFaceNeighbours(x[0], x[1], x[2], [&](int a, int b, int k) {
        if (depth_(a, b, k) != previous) return;
        sum += c(a, b, k);
        ++count;
      });
      c(x[0], x[1], x[2]) = sum / count;  // count >= 1 by construction of the layer
    }
    c.updateGhosts();
  }
}

}  // namespace slosh6
