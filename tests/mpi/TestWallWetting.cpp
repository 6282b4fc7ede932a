// WallWetting: at 90 degrees solid cells take the liquid of the nearest fluid cell across
// a plane wall (the condition dc/dn = 0), edges and corners included; at other angles a
// plane that meets the wall at the contact angle is continued into the wall unchanged;
// both whatever the decomposition, the fluid cells left as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "Plic.hpp"
#include "WallWetting.hpp"
#include "core/Constants.hpp"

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
  const TankDomain domain(MPI_COMM_WORLD, grid, 5);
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
  WallWetting wetting(domain, volume, 0.5 * constants::pi);
  wetting.fill(c);
  // Every cell of the ghosted box (solid layers up to four deep, outer ghosts) holds the
  // liquid of its mirror cell: the fill only averages equal values (up to three), exact
  // but for the rounding of the mean, a few ulps of values below 1.
  double worst = 0.0;
  forEachCell(domain.ghosted(), [&](int i, int j, int k) {
    worst = std::max(worst, std::abs(c(i, j, k) - liquid(mirrored(i), mirrored(j), mirrored(k))));
  });
  EXPECT_LE(worst, 4.0 * std::numeric_limits<double>::epsilon());
}

/// Liquid fraction of cell (i, j, k) under the plane n . X <= level (X in cells from the
/// grid's low corner).
double underPlane(const Vec3& n, double level, int i, int j, int k) {
  return plic::cubeVolume(n, level - n.dot(Vec3(i, j, k)));
}

/// A plane that meets the low-x wall at the angle theta (through the liquid) and does not
/// depend on y, so that the MYC normal has no y part even next to the wall: the solid and
/// ghost cells near the contact line must hold that same plane's volumes, to round-off
/// (cubeAlpha converges to a few ulps; bound 1e-12). With `padded` the wall lies between
/// cells 0 and 1 (one in-grid solid layer); without, at the grid's boundary (the ghost
/// cells beyond it take the angle).
void checkContinuedPlane(double theta, bool padded) {
  UniformGrid grid;
  grid.n = {cells, cells, cells};
  grid.h = 1.0 / cells;
  const TankDomain domain(MPI_COMM_WORLD, grid, 5);
  GhostedField volume(domain, 0.0, OuterFill::Zero);
  GhostedField c(domain, 0.0, OuterFill::Mirror);
  const int first = padded ? 1 : 0;
  const auto fluid = [&](int i, int j, int k) {
    const auto in = [&](int a) { return a >= first && a < cells - first; };
    return in(i) && in(j) && in(k);
  };
  // The wall normal is -x; n . n_w = -cos(theta) (header of WallWetting.hpp).
  const Vec3 n(std::cos(theta), 0.0, std::sin(theta));
  const double level = n.dot(Vec3(first + 1.3, 0.0, 0.5 * cells));  // crosses the wall mid-height
  forEachCell(domain.owned(), [&](int i, int j, int k) {
    volume(i, j, k) = fluid(i, j, k) ? 1.0 : 0.0;
    c(i, j, k) = fluid(i, j, k) ? underPlane(n, level, i, j, k) : -1.0;
  });
  volume.updateGhosts();
  c.updateGhosts();
  WallWetting wetting(domain, volume, theta);
  wetting.fill(c);
  // Rows k of the contact cells (wall cells with 0 < c < 1), from the plane itself.
  const auto isContactRow = [&](int k) {
    const double v = underPlane(n, level, first, 0, k);
    return v > 1e-6 && v < 1.0 - 1e-6;
  };
  long checked = 0;
  double worst = 0.0;
  forEachCell(domain.ghosted(), [&](int i, int j, int k) {
    // Solid cells in front of the low-x wall, away from the other walls (whose contact
    // angle the plane does not meet), within the reach of a contact cell.
    if (i >= first || i < first - WallWetting::layers) return;
    if (j < 6 || j > cells - 7 || k < 2 || k > cells - 3) return;
    bool near = false;
    for (int r = -WallWetting::reach; r <= WallWetting::reach; ++r)
      near = near || isContactRow(k + r);
    if (!near) return;
    if (padded && i < 0) return;  // beyond the padding: the neutral mirror
    worst = std::max(worst, std::abs(c(i, j, k) - underPlane(n, level, i, j, k)));
    ++checked;
  });
  EXPECT_GT(checked, 0);
  EXPECT_LE(worst, 1e-12) << "theta " << theta << (padded ? ", padded" : ", grid wall");
  // The fluid cells are untouched.
  forEachCell(domain.owned(), [&](int i, int j, int k) {
    if (fluid(i, j, k)) {
      ASSERT_EQ(c(i, j, k), underPlane(n, level, i, j, k));
    }
  });
}

TEST(WallWetting, ContinuesAPlaneMeetingTheWallAtTheContactAngle) {
  for (const double degrees : {30.0, 60.0, 120.0}) {
    for (const bool padded : {true, false})
      checkContinuedPlane(degrees * constants::pi / 180.0, padded);
  }
}

}  // namespace
}  // namespace slosh6
