#include "Projection.hpp"

#include <algorithm>
#include <cmath>

#include "FaceDensity.hpp"

namespace slosh6 {

Projection::Projection(const TankDomain& domain, const FlowFields& fields, double relativeTolerance,
                       double rebuildFactor)
    : domain_(domain),
      solver_(domain, fields.volume, fields.aperture, relativeTolerance, rebuildFactor),
      beta_(makeFaceFields(domain)),
      rhs_(domain) {}

ProjectionResult Projection::project(FlowFields& fields, FaceFields& uStar, double dt) {
  const double h = domain_.grid().h;
  const IndexBox& owned = domain_.owned();
  GhostedField::updateGhosts(uStar);
  // beta = A/rho_f wherever the face densities are known (two layers of ghosts), so that
  // the operator's off-rank coefficients need no exchange.
  const IndexBox inner = faceDensityRegion(domain_);
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const Array3<const double> a = fields.aperture[ud].view();
    const Array3<const double> rhoFace = fields.rhoFace[ud].view();
    Array3<double> b = beta_[ud].view();
    forEachCell(inner, [&](int i, int j, int k) {
      b(i, j, k) = a(i, j, k) > 0.0 ? a(i, j, k) / rhoFace(i, j, k) : 0.0;
    });
  }
  forEachNetOutflow(uStar, fields.aperture, owned, [&](int i, int j, int k, double outflow) {
    rhs_(i, j, k) = -(h / dt) * outflow;
  });
  ProjectionResult result;
  result.solve = solver_.solve(beta_, rhs_, fields.p);

  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const Array3<const double> a = fields.aperture[ud].view();
    const Array3<const double> rhoFace = fields.rhoFace[ud].view();
    const Array3<const double> star = uStar[ud].view();
    const Array3<const double> p = fields.p.view();
    Array3<double> u = fields.u[ud].view();
    forEachCell(owned, [&](int i, int j, int k) {
      if (!(a(i, j, k) > 0.0)) {
        u(i, j, k) = 0.0;
        return;
      }
      const double gradient = (p(i, j, k) - p.shifted(i, j, k, d, -1)) / h;
      u(i, j, k) = star(i, j, k) - dt * gradient / rhoFace(i, j, k);
    });
  }
  GhostedField::updateGhosts(fields.u);
  const Array3<const double> volume = fields.volume.view();
  forEachNetOutflow(fields.u, fields.aperture, owned, [&](int i, int j, int k, double outflow) {
    const double v = volume(i, j, k);
    if (v > 0.0) result.maxDivergence = std::max(result.maxDivergence, std::abs(outflow) / (v * h));
  });
  return result;
}

}  // namespace slosh6
