#pragma once
/*
 * FlowFields: the discrete state of one tank's two-phase flow on its rank's ghosted box,
 * on a MAC (staggered) grid:
 *   c        liquid volume fraction of each cell's open volume (cell centres), 0..1
 *   u[d]     velocity component d on the low face of each cell along d (relative to the
 *            tank frame), m/s
 *   p        pressure (cell centres), Pa
 *   kappa    interface curvature (cell centres), 1/m
 *   rho, mu  one-fluid density and viscosity (cell centres): rho = c rho_l + (1-c) rho_g
 *            (kept on the owned cells and two layers of ghosts, faceDensityRegion)
 *   rhoFace[d], weightFace[d]  inertia and weight densities of the control volume of each
 *            low face along d (FaceDensity.hpp)
 * and the embedded tank walls (FAVOR, computed once):
 *   volume   open volume fraction of each cell, aperture[d] open area fraction of each
 *   low face, wall[d] the wall area vector in each cell (m^2).
 */
#include <array>

#include "TankDomain.hpp"

namespace slosh6 {

using FaceFields = std::array<GhostedField, 3>;

/// Face fields (velocities, apertures): zero beyond the grid, where everything is solid.
inline FaceFields makeFaceFields(const TankDomain& d) {
  return {GhostedField(d, 0.0, OuterFill::Zero), GhostedField(d, 0.0, OuterFill::Zero),
          GhostedField(d, 0.0, OuterFill::Zero)};
}

struct FlowFields {
  /// c is mirrored beyond the grid (the neutral wetting of WallWetting on a box that fills
  /// the grid); geometry and velocities are zero there (solid).
  explicit FlowFields(const TankDomain& d)
      : c(d, 0.0, OuterFill::Mirror),
        u(makeFaceFields(d)),
        p(d),
        kappa(d),
        rho(d),
        rhoFace(makeFaceFields(d)),
        weightFace(makeFaceFields(d)),
        mu(d),
        volume(d, 0.0, OuterFill::Zero),
        aperture(makeFaceFields(d)),
        wall(makeFaceFields(d)) {}

  GhostedField c;
  FaceFields u;
  GhostedField p;
  GhostedField kappa;
  GhostedField rho;
  FaceFields rhoFace;
  FaceFields weightFace;
  GhostedField mu;
  GhostedField volume;
  FaceFields aperture;
  FaceFields wall;
};

/// Two-phase material properties.
struct FluidPair {
  double liquidDensity = 0.0, liquidViscosity = 0.0;
  double gasDensity = 0.0, gasViscosity = 0.0;
  double surfaceTension = 0.0;
  [[nodiscard]] double density(double c) const {
    return c * liquidDensity + (1.0 - c) * gasDensity;
  }
  [[nodiscard]] double viscosity(double c) const {
    return c * liquidViscosity + (1.0 - c) * gasViscosity;
  }
};

/// Loop over the cells of a box, k outermost.
template <class F>
void forEachCell(const IndexBox& b, F&& f) {
  for (int k = b.start[2]; k < b.start[2] + b.size[2]; ++k) {
    for (int j = b.start[1]; j < b.start[1] + b.size[1]; ++j) {
      for (int i = b.start[0]; i < b.start[0] + b.size[0]; ++i) f(i, j, k);
    }
  }
}

/// Unit vector along axis d as integer offsets.
inline std::array<int, 3> unitOffset(int d) {
  return {d == 0 ? 1 : 0, d == 1 ? 1 : 0, d == 2 ? 1 : 0};
}

}  // namespace slosh6
