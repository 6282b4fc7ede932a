#pragma once
/*
 * MomentumPredictor: the explicit part of the one-fluid momentum equation in the tank
 * frame, on every open face of the MAC grid (DESIGN.md, physics contract):
 *
 *   u* = u^n + dt [ -(u.grad)u + (1/rho_f) div(2 mu D)
 *                   - (f + omegaDot x x + omega x (omega x x) + 2 omega x u)
 *                   + sigma kappa_f grad_f c / rho_f ]
 *
 * Advection: mass and momentum transported together over the face-centred control volume
 * (consistent transport: Rudman, Int. J. Numer. Meth. Fluids 28, 1998; Bussmann, Kothe &
 * Sicilian, ASME FEDSM2002-31125), so that a light fluid moving fast next to a heavy one
 * cannot hand its velocity to the heavy one:
 *     rho* = rho^n - dt div(rho u),   (rho u)* = rho^n u^n - dt div(rho u u),
 *     u_transported = (rho u)* / rho*,
 * rho^n the control volume's density at the start of the step (from c^n), the mass flux
 * through a control-volume face U rho_donor (donor-cell density; positive for Courant
 * numbers below one), the momentum flux that mass flux times the MUSCL reconstruction of
 * u (van Leer limiter: second order where smooth, no new extrema), U by averaging (as in
 * Harlow & Welch's MAC scheme). A uniform velocity stays uniform whatever the densities.
 * Measured on the rectangular-tank slosh at 32 x 16 x 32: advecting u alone (velocity
 * form) let gas moving at 0.5 m/s above the surface feed the liquid, and the wave
 * amplitude grew by half in 3 s; with consistent transport it decays.
 * Viscosity: full stress tensor, tau_de = mu (d_d u_e + d_e u_d), normal stresses at
 * cell centres, shear stresses on cell edges with the harmonic mean of the mu of the
 * (up to four) fluid cells around the edge; explicit, stable for dt <= h^2 / (12 max nu)
 * (TimeStep.hpp) with nu the largest viscosity over density the face terms see. Walls: closed faces
 * carry u = 0 (no slip, walls at the closed faces: first order). Body force: the non-inertial terms
 * at the face centre x_f, the Coriolis term with the other velocity components averaged from the
 * four surrounding faces. Surface tension: balanced-force CSF (Francois et al., JCP 213, 2006;
 * Popinet 2009): the same face difference grad_f c = (c_R - c_L)/h as the pressure gradient,
 * kappa_f the mean of the curvatures of the two cells (or the one defined). Face density rho_f =
 * (rho_L + rho_R)/2 (fields.rhoFace); the specific force and the centrifugal term act on the
 * face's weight density instead (fields.weightFace, FaceDensity.hpp), the pressure of the
 * free surface's cells then being the cell average of the hydrostatic one.
 */
#include <array>
#include <vector>

#include "Array3.hpp"
#include "FlowFields.hpp"
#include "FluidModel.hpp"
#include "UniformGrid.hpp"

namespace slosh6 {

class WallLayers;

/// Work arrays of predictMomentum, kept between calls so that a step allocates nothing
/// (sized at the first call on a box, overwritten wherever read).
struct PredictorScratch {
  std::vector<double> divMass, divMomentum, fluxMass, fluxMomentum;  ///< ghosted box
  Field3<double> inverseViscosity, fluid;                            ///< owned box + 2
  std::array<Field3<double>, 3> edgeViscosity;                       ///< owned box + 1
};

struct PredictorInputs {
  TankKinematics kinematics;  ///< at the middle of the step
  double dt = 0.0;
  double surfaceTension = 0.0;
  /// Face densities at the start of the step (from c^n); null: unchanged over the step.
  const FaceFields* densityBefore = nullptr;
  /// Wall shear from these layers, advanced over the step (WallLayers.hpp); null: the
  /// grid's own.
  WallLayers* wallLayers = nullptr;
  /// Work arrays to reuse; null: allocated for this call.
  PredictorScratch* scratch = nullptr;
};

/// Write u*[d] on the owned faces (ghosts not updated). fields.u holds u^n with ghosts.
void predictMomentum(const FlowFields& fields, const UniformGrid& grid, const IndexBox& owned,
                     const PredictorInputs& in, FaceFields& uStar);

}  // namespace slosh6
