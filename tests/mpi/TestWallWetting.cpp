// WallWetting: solid cells take the mirror image of the liquid across a plane wall (the
// 90-degree contact-angle condition dc/dn = 0), edges and corners included, whatever the
// decomposition; the fluid cells are left as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "WallWetting.hpp"

namespace slosh6 {
namespace {

constexpr int cells = 16;

/// Index of the fluid cell a solid cell of a box with one solid layer mirrors (the wall
/// between index 0 and 1, and between n - 2 and n - 1); beyond the grid, the mirror of the
/// mirror image.
int mirrored(int i) {
  const int inGrid = i < 0 ? -1 - i : (i >= cells ? 2 * cells - 1 - i : i);
  return std::clamp(inGrid == 0 ? 1 : (inGrid == cells - 1 ? cells - 2 : inGrid), 1, cells - 2);
}

/// A smooth, non-symmetric liquid fraction.
double liquid(int i, int j, int k) {
  return 0.5 + 0.3 * std::sin(0.3 * i + 0.7 * j - 0.2 * k);
}

TEST(WallWetting, SolidCellsMirrorTheLiquidAcrossPlaneWalls) {
  UniformGrid grid;
  grid.n = {cells, cells, cells};
  grid.h = 1.0 / cells;
  const TankDomain domain(MPI_COMM_WORLD, grid, 4);
  GhostedField volume(domain, 0.0, OuterFill::Zero);
  GhostedField c(domain, 0.0, OuterFill::Mirror);
  const auto fluid = [](int i, int j, int k) {
    const auto in = [](int a) { return a >= 1 && a < cells - 1; };
    return in(i) && in(j) && in(k);
  };
  forEachCell(domain.owned(), [&](int i, int j, int k) {
    volume(i, j, k) = fluid(i, j, k) ? 1.0 : 0.0;
    c(i, j, k) = fluid(i, j, k) ? liquid(i, j, k) : -1.0;  // -1: must be overwritten
  });
  volume.updateGhosts();
  c.updateGhosts();
  const WallWetting wetting(domain, volume);
  wetting.fill(c);
  // Every cell of the ghosted box (solid layers up to three deep, outer ghosts) holds the
  // liquid of its mirror cell: the fill only averages equal values (up to three), exact
  // but for the rounding of the mean, a few ulps of values below 1.
  double worst = 0.0;
  forEachCell(domain.ghosted(), [&](int i, int j, int k) {
    worst = std::max(worst, std::abs(c(i, j, k) - liquid(mirrored(i), mirrored(j), mirrored(k))));
  });
  EXPECT_LE(worst, 4.0 * std::numeric_limits<double>::epsilon());
}

}  // namespace
}  // namespace slosh6
