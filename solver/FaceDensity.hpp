#pragma once
/*
 * FaceDensity: the density rho_f of the MAC grid's face-centred control volumes, which the
 * projection (beta = A/rho_f), the momentum predictor (1/rho_f of every face force) and the
 * momentum transport (the control volumes' mass) share.
 *
 * From the liquid fractions c1, c2 of the face's two cells, with a = max, b = min:
 *   c_f = b + (a^2 - b^2) / 2,     rho_f = c_f rho_l + (1 - c_f) rho_g.
 * Derivation. Take a free surface normal to the face direction, liquid below under gravity
 * g, at height e h above the bottom of a cell (0 <= e <= 1, so c = e for that cell). The
 * momentum balance of the faces along the surface (the horizontal faces) is right when the
 * cell pressures are the cell averages of the hydrostatic pressure: the liquid of a layer of
 * cells then feels the horizontal force -d/dx int p dz = -rho_l g e h d(eh)/dx per unit
 * area, and its face density e rho_l turns that into the acceleration -g d(eh)/dx of the
 * exact solution. The cell average of p = rho_l g (surface - z)+ is rho_l g h e^2/2 in the
 * surface cell and rho_l g h (1/2 + e) in the full cell below it, so the faces across the
 * surface must carry the weights (p_below - p_above) / (g h):
 *   surface cell over gas:        rho_l e^2 / 2       (a = e, b = 0),
 *   full cell under surface cell: rho_l (1/2 + e - e^2/2)  (a = 1, b = e),
 * which is the formula above; it gives c_f = c for equal fractions (liquid, gas, and the
 * faces along a layer) and 1/2 for a surface on the face, and the weights of a column of
 * faces add up to the liquid's depth, so the pressure below the surface layer is exact.
 * The mean of the two densities (Harlow & Welch's c_f = (c1 + c2)/2), the usual choice,
 * gives the surface cell the pressure rho_l g h e/2 instead of rho_l g h e^2/2: a cell with
 * a thin film of liquid is pushed along the surface h/(2 e h) times too hard, and a slosh
 * wave loses energy each time its crest or trough crosses a grid plane. Measured on the
 * rectangular-tank slosh (jobs/bench, 3 s from the first mode, amplitude 0.01 m):
 *   grid          period error (mean / this)   decay, 1/s (mean / this)
 *   16 x 8 x 16   +2.42 % / +0.62 %            0.144 / 0.030
 *   32 x 16 x 32  +0.71 % / +0.07 %            0.072 / 0.014
 *   64 x 32 x 64  +0.22 % / +0.02 %            0.034 / 0.011
 * (with the surface at a cell centre, where the crossing does not happen at this amplitude,
 * the mean gives 0.085 % and 0.001 /s at 32 x 16 x 32, this +0.05 % and 0.012 /s.) The
 * laminar estimate of the physical decay is about 0.005 /s.
 * Which cell is "below" is taken from the fractions (the fuller one), so the formula needs
 * no direction and is symmetric; for a surface oblique to the face, or a face along the
 * surface, it stays within (a - b)/2 of the mean.
 */
#include "FlowFields.hpp"

namespace slosh6 {

/// c_f of the face between cells of liquid fractions c1 and c2 (both in [0, 1]).
[[nodiscard]] inline double faceLiquidFraction(double c1, double c2) {
  const double a = c1 > c2 ? c1 : c2, b = c1 > c2 ? c2 : c1;
  return b + 0.5 * (a - b) * (a + b);
}

/// rhoFace[d](i, j, k) on the low faces along d of the cells of `box`; c (clamped to
/// [0, 1]) read on box and its low neighbours (box within c's block grown by -1).
void computeFaceDensities(const GhostedField& c, const FluidPair& fluids, const IndexBox& box,
                          FaceFields& rhoFace);

/// The cells whose low-face densities the flow solver reads: the owned cells and two
/// layers of ghosts (the pressure operator's off-rank faces, the momentum transport's
/// donor control volumes). Needs a ghost width of 3 or more.
[[nodiscard]] IndexBox faceDensityRegion(const TankDomain& domain);

}  // namespace slosh6
