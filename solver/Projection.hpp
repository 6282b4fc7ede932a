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
#include <array>
#include <cstddef>
#include <stdexcept>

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

/// Net volume flux out of each cell (i, j, k) of `box` through its open faces, per unit
/// face area h^2: sum_d (A u)(high face) - (A u)(low face), m/s, passed to
/// each(i, j, k, outflow), i fastest. The six face fields share one layout (the DMDA's
/// ghosted box), so one linear index and the axis strides address them all.
template <class Each>
void forEachNetOutflow(const FaceFields& u, const FaceFields& aperture, const IndexBox& box,
                       Each&& each) {
  const IndexBox layout = u[0].view().box();  // a copy: view() is a temporary
  const auto same = [&](const GhostedField& f) {
    const IndexBox own = f.view().box();
    return own.start == layout.start && own.size == layout.size;
  };
  for (std::size_t d = 0; d < 3; ++d) {
    if (!same(u[d]) || !same(aperture[d])) {
      throw std::logic_error("forEachNetOutflow: face fields of different layouts");
    }
  }
  const std::array<const double*, 3> v{u[0].view().data(), u[1].view().data(), u[2].view().data()};
  const std::array<const double*, 3> a{aperture[0].view().data(), aperture[1].view().data(),
                                       aperture[2].view().data()};
  const std::ptrdiff_t sy = layout.stride(1);
  const std::ptrdiff_t sz = layout.stride(2);
  for (int k = box.start[2]; k < box.start[2] + box.size[2]; ++k) {
    for (int j = box.start[1]; j < box.start[1] + box.size[1]; ++j) {
      std::ptrdiff_t n = layout.linearIndex(box.start[0], j, k);
      for (int i = box.start[0]; i < box.start[0] + box.size[0]; ++i, ++n) {
        const double out = (a[0][n + 1] * v[0][n + 1] - a[0][n] * v[0][n]) +
                           (a[1][n + sy] * v[1][n + sy] - a[1][n] * v[1][n]) +
                           (a[2][n + sz] * v[2][n + sz] - a[2][n] * v[2][n]);
        each(i, j, k, out);
      }
    }
  }
}

}  // namespace slosh6
