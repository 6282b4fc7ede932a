#include "TimeStep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Constants.hpp"

namespace slosh6 {

double TimeStepLimits::limit() const {
  return std::min({advective, capillary, viscous, cap});
}

TimeStepLimits stableTimeStep(const FlowFields& fields, const UniformGrid& grid,
                              const IndexBox& owned, const FluidPair& fluids, double courant,
                              double cap, MPI_Comm comm) {
  constexpr double unlimited = std::numeric_limits<double>::infinity();
  double local = 0.0;
  for (const GhostedField& u : fields.u) {
    const Array3<const double> v = u.view();
    forEachCell(owned, [&](int i, int j, int k) { local = std::max(local, std::abs(v(i, j, k))); });
  }
  TimeStepLimits t;
  MPI_Allreduce(&local, &t.maxVelocity, 1, MPI_DOUBLE, MPI_MAX, comm);
  const double h = grid.h;
  t.advective = t.maxVelocity > 0.0 ? courant * h / t.maxVelocity : unlimited;
  const double meanDensity = 0.5 * (fluids.liquidDensity + fluids.gasDensity);
  t.capillary = fluids.surfaceTension > 0.0
                    ? std::sqrt(meanDensity * h * h * h / (constants::pi * fluids.surfaceTension))
                    : unlimited;
  // The face terms divide a cell's mu (normal stress) or an edge's harmonic mean (shear)
  // by the face density (FaceDensity.hpp): at most the larger of the two cells' mu over
  // it, found by scanning the open faces.
  double localNu = std::max(fluids.liquidViscosity / fluids.liquidDensity,
                            fluids.gasViscosity / fluids.gasDensity);
  for (int d = 0; d < 3; ++d) {
    const Array3<const double> a = fields.aperture[static_cast<std::size_t>(d)].view();
    const Array3<const double> mu = fields.mu.view();
    const Array3<const double> rhoFace = fields.rhoFace[static_cast<std::size_t>(d)].view();
    forEachCell(owned, [&](int i, int j, int k) {
      if (!(a(i, j, k) > 0.0)) return;
      const double muFace = std::max(mu(i, j, k), mu.shifted(i, j, k, d, -1));
      localNu = std::max(localNu, muFace / rhoFace(i, j, k));
    });
  }
  double nuMax = 0.0;
  MPI_Allreduce(&localNu, &nuMax, 1, MPI_DOUBLE, MPI_MAX, comm);
  // Forward Euler on the 3D stress: 2 mu along the face normal and mu across it give
  // 2 + 1 + 1 = 4 times the 1D limit h^2/(2 nu); a factor 3/2 more covers the harmonic
  // edge means (at most twice the larger face-cell mu).
  constexpr double viscousDenominator = 12.0;
  t.viscous = nuMax > 0.0 ? h * h / (viscousDenominator * nuMax) : unlimited;
  t.cap = cap > 0.0 ? cap : unlimited;  // NOLINT(bugprone-narrowing-conversions): infinity
  return t;
}

long subSteps(double interval, double limit) {
  // A step within 1e-9 of the limit is not split in two by round-off.
  constexpr double slack = 1e-9;
  return std::max(1L, static_cast<long>(std::ceil(interval / limit - slack)));
}

}  // namespace slosh6
