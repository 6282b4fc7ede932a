// GhostedField::updateGhosts: every ghost cell of the rank's box holds the value of the
// cell it stands for - inside the grid the owning rank's (edges and corners of the box
// stencil included), beyond the grid the nearest grid cell's (OuterFill::Nearest) - on
// any rank count, and with the cut across each axis in turn.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "FlowFields.hpp"

namespace slosh6 {
namespace {

/// A value that names its cell exactly (integers below 2^53).
double label(int i, int j, int k) {
  return i + 100.0 * j + 10000.0 * k;
}

void expectEveryGhostFromItsCell(const std::array<int, 3>& n, int unsplitAxis, int cutAxis) {
  UniformGrid grid;
  grid.n = n;
  grid.h = 0.1;
  constexpr int ghostWidth = 3;
  const TankDomain domain(MPI_COMM_WORLD, grid, ghostWidth, unsplitAxis);
  if (domain.size() == 2) {
    EXPECT_EQ(domain.ranksPerAxis()[static_cast<std::size_t>(cutAxis)], 2);
  }
  GhostedField field(domain, -1.0, OuterFill::Nearest);
  forEachCell(domain.owned(), [&](int i, int j, int k) { field(i, j, k) = label(i, j, k); });
  field.updateGhosts();
  int wrong = 0;
  forEachCell(domain.ghosted(), [&](int i, int j, int k) {
    const double expected =
        label(std::clamp(i, 0, n[0] - 1), std::clamp(j, 0, n[1] - 1), std::clamp(k, 0, n[2] - 1));
    if (field(i, j, k) != expected) ++wrong;
  });
  EXPECT_EQ(wrong, 0);
}

TEST(GhostExchange, EveryGhostHoldsItsCell) {
  // Two ranks cut the long axis: x, y, z in turn.
  for (int axis = 0; axis < 3; ++axis) {
    std::array<int, 3> n{8, 8, 8};
    n[static_cast<std::size_t>(axis)] = 16;
    SCOPED_TRACE(::testing::Message() << n[0] << " x " << n[1] << " x " << n[2] << " cells");
    expectEveryGhostFromItsCell(n, (axis + 1) % 3, axis);
  }
}

}  // namespace
}  // namespace slosh6
