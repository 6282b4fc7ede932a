#include "TankIntegrals.hpp"

#include <array>
#include <cmath>

namespace slosh6 {
namespace {

/// Floor of the wall distance in cells, so that slivers of cut cells do not make the
/// first-order shear estimate blow up.
constexpr double minimumWallDistance = 0.05;

/// Running sums, packed for one MPI_Allreduce.
struct Sums {
  std::array<double, 36> v{};
  // layout
  static constexpr std::size_t force = 0, moment = 3, vforce = 6, vmoment = 9, mass = 12,
                               first = 13, second = 16, momentum = 25, angular = 28, kinetic = 31,
                               liquidVolume = 32, liquidFirst = 33;
  void add(std::size_t at, const Vec3& x) {
    for (std::size_t i = 0; i < 3; ++i) v[at + i] += x[static_cast<Eigen::Index>(i)];
  }
  [[nodiscard]] Vec3 vec(std::size_t at) const { return {v[at], v[at + 1], v[at + 2]}; }
};

/// The flow fields of one cell, read through raw pointers on the ghosted box that they
/// all share (each field's own operator() recomputes its views and index).
struct CellReader {
  explicit CellReader(const FlowFields& f)
      : volume(data(f.volume)),
        c(data(f.c)),
        p(data(f.p)),
        u{data(f.u[0]), data(f.u[1]), data(f.u[2])},
        aperture{data(f.aperture[0]), data(f.aperture[1]), data(f.aperture[2])},
        wall{data(f.wall[0]), data(f.wall[1]), data(f.wall[2])},
        box(f.c.field().box()),
        step{box.stride(0), box.stride(1), box.stride(2)} {}
  static const double* data(const GhostedField& g) { return g.field().values().data(); }

  /// Per direction the mean of the pressure differences across the cell's open faces.
  [[nodiscard]] Vec3 pressureGradient(std::ptrdiff_t n, double h) const {
    Vec3 g = Vec3::Zero();
    for (std::size_t d = 0; d < 3; ++d) {
      const std::ptrdiff_t s = step[d];
      double sum = 0.0;
      int open = 0;
      if (aperture[d][n] > 0.0) {
        sum += (p[n] - p[n - s]) / h;
        ++open;
      }
      if (aperture[d][n + s] > 0.0) {
        sum += (p[n + s] - p[n]) / h;
        ++open;
      }
      g[static_cast<Eigen::Index>(d)] = open > 0 ? sum / open : 0.0;
    }
    return g;
  }

  const double *volume, *c, *p;
  std::array<const double*, 3> u, aperture, wall;
  IndexBox box;
  std::array<std::ptrdiff_t, 3> step;
};

}  // namespace

TankIntegrals integrateTank(const FlowFields& f, const UniformGrid& grid, const IndexBox& owned,
                            const FluidPair& fluids, MPI_Comm comm, const WallLoads* layerShear) {
  const double h = grid.h;
  const double cell = grid.cellVolume();
  const CellReader cells(f);
  Sums s;
  forEachCell(owned, [&](int i, int j, int k) {
    const std::ptrdiff_t n = cells.box.linearIndex(i, j, k);
    const double volume = cells.volume[n];
    if (!(volume > 0.0)) return;
    const Vec3 x = grid.cellCentre(i, j, k);
    const double c = cells.c[n];
    const double m = fluids.density(c) * volume * cell;
    const Vec3 u(0.5 * (cells.u[0][n] + cells.u[0][n + cells.step[0]]),
                 0.5 * (cells.u[1][n] + cells.u[1][n + cells.step[1]]),
                 0.5 * (cells.u[2][n] + cells.u[2][n + cells.step[2]]));
    const Vec3 pressureForce = volume * cell * cells.pressureGradient(n, h);
    s.add(Sums::force, pressureForce);
    s.add(Sums::moment, x.cross(pressureForce));
    const Vec3 wall(cells.wall[0][n], cells.wall[1][n], cells.wall[2][n]);
    const double area = layerShear == nullptr ? wall.norm() : 0.0;  // else: the layers' shear
    if (area > 0.0) {
      const Vec3 normal = wall / area;
      const Vec3 tangential = u - u.dot(normal) * normal;
      const double distance = std::max(0.5 * volume * cell / area, minimumWallDistance * h);
      const Vec3 shear = fluids.viscosity(c) * tangential * area / distance;
      s.add(Sums::vforce, shear);
      s.add(Sums::vmoment, x.cross(shear));
    }
    s.v[Sums::mass] += m;
    s.add(Sums::first, m * x);
    // Second moments sum m x_r x_q (upper triangle); the inertia is formed from them once.
    for (int a = 0; a < 3; ++a) {
      for (int q = a; q < 3; ++q)
        s.v[Sums::second + static_cast<std::size_t>(3 * a + q)] += m * x[a] * x[q];
    }
    s.add(Sums::momentum, m * u);
    s.add(Sums::angular, x.cross(m * u));
    s.v[Sums::kinetic] += 0.5 * m * u.squaredNorm();
    s.v[Sums::liquidVolume] += c * volume * cell;
    s.add(Sums::liquidFirst, c * volume * cell * x);
  });
  if (layerShear != nullptr) {
    s.add(Sums::vforce, layerShear->force);
    s.add(Sums::vmoment, layerShear->moment);
  }
  Sums total;
  MPI_Allreduce(s.v.data(), total.v.data(), static_cast<int>(s.v.size()), MPI_DOUBLE, MPI_SUM,
                comm);

  TankIntegrals out;
  out.viscousLoads = {total.vec(Sums::vforce), total.vec(Sums::vmoment)};
  out.loads = {total.vec(Sums::force) + out.viscousLoads.force,
               total.vec(Sums::moment) + out.viscousLoads.moment};
  LiquidState& q = out.contents;
  q.mass = total.v[Sums::mass];
  q.com = q.mass > 0.0 ? Vec3(total.vec(Sums::first) / q.mass) : Vec3::Zero();
  // I = sum m (|x|^2 1 - x x^T) + (h^2 / 6) m 1: point masses plus each cell's own inertia.
  Mat3 second;
  for (int r = 0; r < 3; ++r) {
    for (int c = r; c < 3; ++c) {
      second(r, c) = second(c, r) = total.v[Sums::second + static_cast<std::size_t>(3 * r + c)];
    }
  }
  q.inertiaAboutOrigin = (second.trace() + q.mass * h * h / 6.0) * Mat3::Identity() - second;
  q.relativeMomentum = total.vec(Sums::momentum);
  q.relativeAngularMomentum = total.vec(Sums::angular);
  q.relativeKineticEnergy = total.v[Sums::kinetic];
  out.kineticEnergy = q.relativeKineticEnergy;
  out.liquidVolume = total.v[Sums::liquidVolume];
  out.liquidMass = out.liquidVolume * fluids.liquidDensity;
  if (out.liquidVolume > 0.0) out.liquidCom = total.vec(Sums::liquidFirst) / out.liquidVolume;
  return out;
}

}  // namespace slosh6
