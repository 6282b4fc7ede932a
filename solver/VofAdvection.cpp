#include "VofAdvection.hpp"

#include <algorithm>

#include "Plic.hpp"

namespace slosh6 {

void VofAdvection::advance(FlowFields& f, double dt, long step) {
  const IndexBox& owned = domain_.owned();
  const double h = domain_.grid().h;
  plic::fillCcFlag(f.c.view(), cc_.view(), owned);
  constexpr int sweeps = 3;  // one per axis, the first axis turning with the step
  const int first = static_cast<int>(step % sweeps);
  for (int s = 0; s < sweeps; ++s) {
    const int axis = (first + s) % sweeps;
    const auto a = static_cast<std::size_t>(axis);
    plic::advectSweep(f.c.view(), cc_.view(), f.u[a].view(), f.aperture[a].view(), f.volume.view(),
                      axis, dt, h, owned);
    // The next sweep reads the ghosts; after the last, the compression and the clipping
    // read and write owned cells alone, and the exchange below follows them.
    if (s + 1 < sweeps) f.c.updateGhosts();
  }
  const double courant = dt / h;
  forEachCell(owned, [&](int i, int j, int k) {
    const double v = f.volume(i, j, k);
    if (!(v > 0.0) || cc_(i, j, k) == 0.0) return;
    double compression = 0.0;
    for (int d = 0; d < 3; ++d) {
      const auto ud = static_cast<std::size_t>(d);
      const Array3<const double> ap = f.aperture[ud].view();
      const Array3<const double> u = f.u[ud].view();
      compression +=
          ap.shifted(i, j, k, d, 1) * u.shifted(i, j, k, d, 1) - ap(i, j, k) * u(i, j, k);
    }
    if (compression == 0.0) return;
    f.c(i, j, k) -= courant * compression / v;
  });
  clipAndRedistribute(f);
  f.c.updateGhosts();
}

void VofAdvection::clipAndRedistribute(FlowFields& f) {
  const IndexBox& owned = domain_.owned();
  double clipped = 0.0;  // liquid volume removed by clipping (negative: added), in cell units
  forEachCell(owned, [&](int i, int j, int k) {
    const double v = f.volume(i, j, k);
    if (!(v > 0.0)) return;
    double& c = f.c(i, j, k);
    const double bounded = std::clamp(c, 0.0, 1.0);
    clipped += (c - bounded) * v;
    c = bounded;
  });
  double total = 0.0;
  MPI_Allreduce(&clipped, &total, 1, MPI_DOUBLE, MPI_SUM, domain_.comm());
  // Spread back in at most a few passes: each pass moves a fraction of every interface
  // cell's room, so it cannot overshoot again.
  constexpr int passes = 4;
  for (int pass = 0; pass < passes && total != 0.0; ++pass) {
    double room = 0.0;
    forEachCell(owned, [&](int i, int j, int k) {
      const double c = f.c(i, j, k);
      room += f.volume(i, j, k) * std::min(c, 1.0 - c);
    });
    double allRoom = 0.0;
    MPI_Allreduce(&room, &allRoom, 1, MPI_DOUBLE, MPI_SUM, domain_.comm());
    if (!(allRoom > 0.0)) return;
    const double share = std::clamp(total / allRoom, -1.0, 1.0);
    double given = 0.0;
    forEachCell(owned, [&](int i, int j, int k) {
      if (!(f.volume(i, j, k) > 0.0)) return;
      double& c = f.c(i, j, k);
      const double delta = share * std::min(c, 1.0 - c);
      c += delta;
      given += delta * f.volume(i, j, k);
    });
    double allGiven = 0.0;
    MPI_Allreduce(&given, &allGiven, 1, MPI_DOUBLE, MPI_SUM, domain_.comm());
    total -= allGiven;
  }
}

}  // namespace slosh6
