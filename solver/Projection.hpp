#pragma once
/*
 * Projection: makes the predicted face velocities discretely divergence-free over the
 * open volume (Chorin 1968; variable density as in Popinet 2009 and FAVOR apertures):
 *   sum_f A_f u_f,out = 0 in every fluid cell, with
 *   u_f = u*_f - dt/rho_f (p_R - p_L)/h on every open face,
 * which gives the Poisson problem of PressureSolver.hpp,
 *   sum_f (A_f/rho_f)(p_c - p_nb) = -(h/dt) sum_f A_f u*_f,out.
 * The same face difference of p appears here as in the surface-tension and body forces of
 * MomentumPredictor.hpp, so that hydrostatic and capillary equilibria are balanced.
 */
#include "FlowFields.hpp"
#include "PressureSolver.hpp"

namespace slosh6 {

struct ProjectionResult {
  PressureSolveStats solve;
  double maxDivergence = 0.0;  ///< max |sum_f A_f u_f,out| h / (V_c h) after the correction, 1/s
};

class Projection {
 public:
  Projection(const TankDomain& domain, const FlowFields& fields, double relativeTolerance,
             double rebuildFactor);

  /// fields.u <- projected uStar (ghosts updated); fields.p updated.
  ProjectionResult project(FlowFields& fields, FaceFields& uStar, double dt);

  /// The pressure history of the solver's initial guess no longer applies (a restored or
  /// re-initialised state).
  void forgetHistory() { solver_.forgetHistory(); }
  [[nodiscard]] const PressureSolver& pressureSolver() const { return solver_; }
  [[nodiscard]] PressureSolver& pressureSolver() { return solver_; }

 private:
  const TankDomain& domain_;
  PressureSolver solver_;
  FaceFields beta_;
  GhostedField rhs_;
};

/// Net volume flux out of cell (i, j, k) through its open faces, per unit face area h^2:
/// sum_d (A u)(high face) - (A u)(low face), m/s.
[[nodiscard]] double netOutflow(const FaceFields& u, const FaceFields& aperture, int i, int j,
                                int k);

}  // namespace slosh6
