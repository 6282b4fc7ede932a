#pragma once
/*
 * FaceDensity: the two densities of the MAC grid's face-centred control volumes.
 *
 * Inertia, rho_f = (rho_1 + rho_2)/2 from the face's two cells (Harlow & Welch): the mass
 * that the projection (beta = A/rho_f), the face forces (1/rho_f) and the momentum
 * transport (the control volumes' rho^n) work with.
 * Weight, w_f = c_w rho_l + (1 - c_w) rho_g, the density that the potential body force
 * (specific force and centrifugal term, -grad Phi per unit mass) acts on:
 *   c_w = b + (a^2 - b^2) / 2,   a = max(c_1, c_2), b = min(c_1, c_2).
 * Derivation. Take a free surface normal to the face direction, liquid below, at height
 * e h above the bottom of a cell (c = e there). The faces along the surface balance the
 * liquid's momentum right when the cell pressures are the cell averages of the hydrostatic
 * pressure: the liquid of a layer of cells then feels the force -d/dx int p dz =
 * -rho_l g e h d(eh)/dx per unit area, and its face density e rho_l (the mean above, along
 * the layer) makes that the exact acceleration -g d(eh)/dx. The cell average of
 * p = rho_l g (surface - z)+ is rho_l g h e^2/2 in the surface cell and rho_l g h (1/2 + e) in
 * the full cell below, so at rest the faces across the surface must carry the weights
 * (p_below - p_above) / (g h):
 *   surface cell over gas: rho_l e^2/2 (a = e, b = 0);  full cell under it: rho_l (1/2 + e -
 *   e^2/2) (a = 1, b = e),
 * which is c_w. It is c for equal fractions, 1/2 for a surface on the face, symmetric, and
 * within (a - b)/2 of the mean; the weights of a column of faces add up to its liquid, so
 * the pressure below the surface layer is exact, and so is the wall force -m f at rest.
 * With the mean for the weight too, the surface cell gets rho_l g h e/2: a cell with a thin
 * film is pushed along the surface h/(2 e h) times too hard, and a slosh wave loses energy
 * each time its crest or trough crosses a grid plane. Measured on the rectangular-tank slosh
 * (jobs/bench: 3 s from the first mode, amplitude 0.01 m; T = 1.18182 s):
 *   grid          period error, mean / weight    decay (1/s), mean / weight
 *   16 x 8 x 16   +2.42 % / +0.76 %              0.144 / 0.029
 *   32 x 16 x 32  +0.71 % / +0.14 %              0.072 / 0.0093
 *   64 x 32 x 64  +0.22 % / +0.04 %              0.034 / 0.0104
 * (the laminar estimate of the physical decay is about 0.005 /s; with the surface at a cell
 * centre at 32 x 16 x 32, where it does not cross a plane at this amplitude, the mean gives
 * +0.09 % and 0.001 /s, the weight +0.14 % and 0.011 /s). The weight enters only the body
 * force, so capillary flows without gravity are untouched (a lighter inertia across the
 * surface, c_w for rho_f too, made a static drop at 8 cells per radius unstable).
 * Which cell is "below" is taken from the fractions (the fuller one), so no direction is
 * needed.
 */
#include "FlowFields.hpp"

namespace slosh6 {

/// c_w of the face between cells of liquid fractions c1 and c2 (both in [0, 1]).
[[nodiscard]] inline double faceWeightFraction(double c1, double c2) {
  const double a = c1 > c2 ? c1 : c2, b = c1 > c2 ? c2 : c1;
  return b + 0.5 * (a - b) * (a + b);
}

/// rhoFace[d](i, j, k) and weightFace[d](i, j, k) on the low faces along d of the cells of
/// `box`; c (clamped to [0, 1]) read on box and its low neighbours (box within c's block
/// grown by -1).
void computeFaceDensities(const GhostedField& c, const FluidPair& fluids, const IndexBox& box,
                          FaceFields& rhoFace, FaceFields& weightFace);

/// The cells whose low-face densities the flow solver reads: the owned cells and two
/// layers of ghosts (the pressure operator's off-rank faces, the momentum transport's
/// donor control volumes). Needs a ghost width of 3 or more.
[[nodiscard]] IndexBox faceDensityRegion(const TankDomain& domain);

}  // namespace slosh6
