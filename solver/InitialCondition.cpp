#include "InitialCondition.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "EmbeddedGeometry.hpp"
#include "LevelSearch.hpp"
#include "core/Constants.hpp"

namespace slosh6 {
namespace {

/// Signed function of the liquid region (<= 0 inside) and a bound on its gradient norm.
struct Region {
  std::function<double(const Vec3&)> phi;
  double gradientBound = 1.0;
};

Region region(const InitialSurface& s, double level, double radius) {
  if (s.kind == InitialSurface::Kind::Flat) {
    const Vec3 n = s.specificForce.normalized();
    const double a = s.perturbation, k = constants::pi / s.xLength, x0 = s.xMin;
    return {[n, level, a, k, x0](const Vec3& x) {
              return n.dot(x) - level - a * std::cos(k * (x.x() - x0));
            },
            1.0 + std::abs(a) * k};
  }
  const double k = s.spinRate * s.spinRate / (2.0 * s.axialAcceleration);
  return {[k, level](const Vec3& x) { return x.z() - level - k * (x.x() * x.x() + x.y() * x.y()); },
          1.0 + 2.0 * k * radius};
}

/// Liquid fraction of the open volume of cell (i, j, k).
double cellFraction(const UniformGrid& g, const TankShape& shape, const Region& r, int i, int j,
                    int k, int n) {
  const Vec3 centre = g.cellCentre(i, j, k);
  const double margin = 0.5 * std::sqrt(3.0) * g.h * r.gradientBound;
  const double phi = r.phi(centre);
  if (phi <= -margin) return 1.0;
  if (phi >= margin) return 0.0;
  int inTank = 0, inLiquid = 0;
  for (int c = 0; c < n; ++c) {
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a < n; ++a) {
        const Vec3 x =
            g.origin + g.h * Vec3(i + (a + 0.5) / n, j + (b + 0.5) / n, k + (c + 0.5) / n);
        if (shape.levelSet(x) > 0.0) continue;
        ++inTank;
        if (r.phi(x) <= 0.0) ++inLiquid;
      }
    }
  }
  if (inTank == 0) return phi <= 0.0 ? 1.0 : 0.0;  // a sliver no sample hit
  return static_cast<double>(inLiquid) / inTank;
}

double fill(FlowFields& f, const TankDomain& d, const TankShape& shape, const Region& r,
            int subsamples) {
  const UniformGrid& g = d.grid();
  double local = 0.0;
  forEachCell(d.owned(), [&](int i, int j, int k) {
    const double v = f.volume(i, j, k);
    const double c = v > 0.0 ? cellFraction(g, shape, r, i, j, k, subsamples) : 0.0;
    f.c(i, j, k) = c;
    local += c * v * g.cellVolume();
  });
  double total = 0.0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, d.comm());
  return total;
}

/// Coarse search: the bracket's width in cells at which the fine search takes over, and
/// a cap on its halvings (a bracket of 2^40 cells would be a grid error).
constexpr double coarseLevelTolerance = 1.0 / 64.0;
constexpr int maxCoarseBisections = 60;
/// Fine search: the level to 2^-10 of a cell (the remainder goes to correct()), and a
/// cap on its fills (secant steps need 2 or 3; bisection of half a cell would need 10).
constexpr double fineLevelTolerance = 1.0 / 1024.0;
constexpr int maxFineFills = 20;

/// Spread `excess` m^3 over the interface cells (0 < c < 1) by their open volume.
void correct(FlowFields& f, const TankDomain& d, double excess) {
  const double cell = d.grid().cellVolume();
  double localRoom = 0.0;
  forEachCell(d.owned(), [&](int i, int j, int k) {
    const double c = f.c(i, j, k);
    if (c > 0.0 && c < 1.0) localRoom += f.volume(i, j, k) * cell;
  });
  double room = 0.0;
  MPI_Allreduce(&localRoom, &room, 1, MPI_DOUBLE, MPI_SUM, d.comm());
  if (!(room > 0.0)) return;
  const double dc = excess / room;
  forEachCell(d.owned(), [&](int i, int j, int k) {
    double& c = f.c(i, j, k);
    if (c > 0.0 && c < 1.0) c = std::clamp(c - dc, 0.0, 1.0);
  });
}

double dropRadius(double volume) {
  return std::cbrt(3.0 * volume / (4.0 * constants::pi));
}

/// A drop's fractions exactly (as the tank walls are embedded, EmbeddedGeometry.hpp: cut
/// cells to ~1e-7): sampling leaves noise of 1/n^3 in c, which height functions turn into
/// curvature noise of several per cent and the capillary force into spurious currents.
/// Returns the liquid volume filled (m^3), as fill() does.
double fillDrop(FlowFields& f, const TankDomain& d, const InitialSurface& s, double volume) {
  UniformGrid shifted = d.grid();
  shifted.origin -= s.centre;
  const EmbeddedGeometry drop =
      embedTank(TankShape::sphere(dropRadius(volume)), shifted, d.owned());
  double local = 0.0;
  forEachCell(d.owned(), [&](int i, int j, int k) {
    const double open = f.volume(i, j, k);
    f.c(i, j, k) = open > 0.0 ? std::min(1.0, drop.volume(i, j, k) / open) : 0.0;
    local += f.c(i, j, k) * open;
  });
  double total = 0.0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, d.comm());
  return total * d.grid().cellVolume();
}

}  // namespace

double initialiseLiquid(FlowFields& f, const TankDomain& d, const TankShape& shape,
                        const InitialSurface& s, double volume) {
  if (s.kind == InitialSurface::Kind::Drop) {
    correct(f, d, fillDrop(f, d, s, volume) - volume);
    f.c.updateGhosts();
    return dropRadius(volume);
  }
  const double reach = 0.5 * shape.height() + shape.radius() + shape.boxSize().norm();
  double lo = -reach, hi = reach;
  if (s.kind == InitialSurface::Kind::Paraboloid) {
    const double k = s.spinRate * s.spinRate / (2.0 * s.axialAcceleration);
    const double rim = std::max(shape.radius(), 0.5 * shape.boxSize().head<2>().norm());
    lo -= k * rim * rim;
  }
  const double radius = std::max(shape.radius(), 0.5 * shape.boxSize().norm());
  const double h = d.grid().h;
  const auto fillAt = [&](double level, int subsamples) {
    return fill(f, d, shape, region(s, level, radius), subsamples);
  };
  // Bisection on the level (the filled volume grows with it) on coarse samples, to a
  // fraction of a cell; then secant steps on the fine samples from there.
  for (int it = 0; it < maxCoarseBisections && hi - lo > coarseLevelTolerance * h; ++it) {
    const double mid = 0.5 * (lo + hi);
    (fillAt(mid, bisectionSubsamples) < volume ? lo : hi) = mid;
  }
  const double coarse = 0.5 * (lo + hi);
  // The rate at which the volume grows with the level: the free surface's area.
  const double area = (fillAt(coarse + 0.5 * h, bisectionSubsamples) -
                       fillAt(coarse - 0.5 * h, bisectionSubsamples)) /
                      h;
  const LevelFill fine = levelForVolume(
      [&](double level) { return fillAt(level, initialSubsamples); }, volume, coarse, area,
      {coarse - 0.5 * h, coarse + 0.5 * h}, fineLevelTolerance * h, maxFineFills);
  const double level = fine.level, filled = fine.filled;  // f.c holds this fill
  if (filled <= 0.0) throw std::runtime_error("initial liquid: no cell holds liquid at this grid");
  correct(f, d, filled - volume);
  f.c.updateGhosts();
  return level;
}

}  // namespace slosh6
