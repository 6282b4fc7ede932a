// MomentumPredictor's consistent transport: mass and momentum move through the control
// volumes with the same fluxes, so a uniform velocity stays uniform across any density
// field (here a 1000:1 checkerboard of liquid and gas), on 1 and 2 ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "FaceDensity.hpp"
#include "MomentumPredictor.hpp"

namespace slosh6 {
namespace {

constexpr int cells = 16;
constexpr double speed = 0.3;  // m/s along x

TEST(MomentumTransport, UniformVelocityStaysUniformAcrossDensityJumps) {
  UniformGrid grid;
  grid.n = {cells, cells, cells};
  grid.h = 1.0 / cells;
  const TankDomain domain(MPI_COMM_WORLD, grid, 4);
  FlowFields f(domain);
  const FluidPair fluids{1000.0, 0.0, 1.0, 0.0, 0.0};  // inviscid, no surface tension
  forEachCell(domain.owned(), [&](int i, int j, int k) {
    f.volume(i, j, k) = 1.0;
    f.c(i, j, k) = (i + 2 * j + 3 * k) % 3 == 0 ? 1.0 : 0.2 * ((i + j) % 4);
    for (int d = 0; d < 3; ++d) {
      const int at = d == 0 ? i : (d == 1 ? j : k);
      f.aperture[static_cast<std::size_t>(d)](i, j, k) = at > 0 ? 1.0 : 0.0;  // walls round
    }
    f.u[0](i, j, k) = i > 0 ? speed : 0.0;
  });
  f.volume.updateGhosts();
  f.c.updateGhosts();
  for (std::size_t d = 0; d < 3; ++d) {
    f.aperture[d].updateGhosts();
    f.u[d].updateGhosts();
  }
  forEachCell(domain.ghosted(), [&](int i, int j, int k) {
    const double c = std::clamp(f.c(i, j, k), 0.0, 1.0);
    f.rho(i, j, k) = fluids.density(c);
    f.mu(i, j, k) = fluids.viscosity(c);
  });
  FaceFields uStar = makeFaceFields(domain);
  PredictorInputs in;
  in.dt = 0.2 * grid.h / speed;  // Courant number 0.2
  computeFaceDensities(f.c, fluids, faceDensityRegion(domain), f.rhoFace, f.weightFace);
  in.densityBefore = &f.rhoFace;
  predictMomentum(f, grid, domain.owned(), in, uStar);
  // Faces three cells or more from the x walls see only the uniform stream (the MUSCL
  // reconstruction reads two faces upstream): u* = U but for rounding, a few ulps of U.
  double worst = 0.0;
  forEachCell(domain.owned(), [&](int i, int j, int k) {
    if (i < 3 || i > cells - 3) return;
    worst = std::max(worst, std::abs(uStar[0](i, j, k) - speed));
    worst = std::max({worst, std::abs(uStar[1](i, j, k)), std::abs(uStar[2](i, j, k))});
  });
  EXPECT_LE(worst, 16.0 * std::numeric_limits<double>::epsilon() * speed);
}

}  // namespace
}  // namespace slosh6
