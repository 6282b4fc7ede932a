// Curvature from volume fractions (solver/HeightFunctions): spheres, cylinders, planes,
// bubbles, under-resolved drops and walls, with volume fractions integrated to ~1e-12 from
// the exact shapes, so that the measured errors are those of the curvature method alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <vector>

#include "Array3.hpp"
#include "HeightFunctions.hpp"
#include "core/Conventions.hpp"

namespace slosh6 {
namespace {

using curvature::atCell;
using curvature::FieldStats;
using curvature::Result;

// ---- Exact volume fractions ------------------------------------------------------------
// All lengths in this section are in cells; cell (i, j, k) spans [i, i+1] x [j, j+1] x
// [k, k+1].

/// Antiderivative of sqrt(rho^2 - y^2) in y.
double circleIntegral(double rho, double y) {
  const double t = std::clamp(y / rho, -1.0, 1.0);
  const double yc = rho * t;
  return 0.5 * (yc * std::sqrt(std::max(rho * rho - yc * yc, 0.0)) + rho * rho * std::asin(t));
}

/// Area of the disk of radius rho about the origin with y <= Y and z <= Z, in closed form:
/// the integral over y of the chord length of the disk below z = Z.
double quadrantArea(double rho, double Y, double Z) {
  if (rho <= 0.0 || Y <= -rho || Z <= -rho) return 0.0;
  const double top = std::min(Y, rho);
  const auto chord = [&](double a, double b) {  // integral of sqrt(rho^2 - y^2), a < b
    return b > a ? circleIntegral(rho, b) - circleIntegral(rho, a) : 0.0;
  };
  // |y| < w: the line z = Z cuts the chord; elsewhere the chord is all below (Z >= 0) or
  // all above (Z < 0) the line.
  const double w = Z < rho ? std::sqrt(rho * rho - Z * Z) : 0.0;
  const double a = -w;
  const double b = std::min(w, top);
  const double cut = b > a ? (chord(a, b) + Z * (b - a)) : 0.0;  // integral of s + Z
  if (Z < 0.0) return cut;
  const double whole = 2.0 * chord(-rho, top);
  return whole - (b > a ? 2.0 * chord(a, b) : 0.0) + cut;
}

/// Area of the disk of radius rho about the origin inside [y0, y1] x [z0, z1].
double diskRectangleArea(double rho, double y0, double y1, double z0, double z1) {
  return quadrantArea(rho, y1, z1) - quadrantArea(rho, y0, z1) - quadrantArea(rho, y1, z0) +
         quadrantArea(rho, y0, z0);
}

/// Gauss-Legendre nodes and weights on [0, 1] (Newton on the Legendre polynomial).
struct GaussRule {
  std::vector<double> x, w;
  explicit GaussRule(int n) {
    for (int m = 0; m < n; ++m) {
      double t = std::cos(std::numbers::pi * (m + 0.75) / (n + 0.5));
      double dp = 1.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0;
        double p1 = t;
        for (int l = 2; l <= n; ++l) {
          const double p2 = ((2 * l - 1) * t * p1 - (l - 1) * p0) / l;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double step = p1 / dp;
        t -= step;
        if (std::abs(step) < 1e-16) break;
      }
      x.push_back(0.5 * (1.0 - t));
      w.push_back(1.0 / ((1.0 - t * t) * dp * dp));
    }
  }
};

/// Integral of f over [a, b], after the substitution x = a + (b - a)(3u^2 - 2u^3) that
/// turns the (x - a)^{3/2} end behaviour of a disk just touching a line into a smooth one.
double integrate(const std::function<double(double)>& f, double a, double b) {
  // 16 points per piece: the pieces are smooth after the substitution; the fractions of
  // 2700 cut cells agree with a 40-point rule to 1.4e-12, which moves kappa h by ~1e-11,
  // far below the errors measured.
  static const GaussRule rule(16);
  double sum = 0.0;
  for (std::size_t m = 0; m < rule.x.size(); ++m) {
    const double u = rule.x[m];
    sum += rule.w[m] * 6.0 * u * (1.0 - u) * f(a + (b - a) * u * u * (3.0 - 2.0 * u));
  }
  return sum * (b - a);
}

/// Liquid fraction of cell (i, j, k) inside the sphere of radius R about `centre`: the
/// integral along x of the disk-rectangle area, split where that area is not smooth
/// (where the disk radius passes the distance to an edge or a corner of the rectangle).
double sphereFraction(const Vec3& centre, double R, int i, int j, int k) {
  const Vec3 lo = Vec3(i, j, k) - centre;
  const Vec3 hi = lo + Vec3::Ones();
  Vec3 near;
  Vec3 far;
  for (int d = 0; d < 3; ++d) {
    near[d] = std::clamp(0.0, lo[d], hi[d]);
    far[d] = std::max(std::abs(lo[d]), std::abs(hi[d]));
  }
  if (near.norm() >= R) return 0.0;
  if (far.norm() <= R) return 1.0;
  std::vector<double> breaks{lo.x(), hi.x()};
  const std::array<double, 2> ys{lo.y(), hi.y()};
  const std::array<double, 2> zs{lo.z(), hi.z()};
  std::vector<double> distances{0.0};
  for (const double y : ys) distances.push_back(std::abs(y));
  for (const double z : zs) distances.push_back(std::abs(z));
  for (const double y : ys) {
    for (const double z : zs) distances.push_back(std::hypot(y, z));
  }
  for (const double d : distances) {
    if (d >= R) continue;
    const double x = std::sqrt(R * R - d * d);
    for (const double xb : {-x, x}) {
      if (xb > lo.x() && xb < hi.x()) breaks.push_back(xb);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  const auto area = [&](double x) {
    return diskRectangleArea(std::sqrt(std::max(R * R - x * x, 0.0)), lo.y(), hi.y(), lo.z(),
                             hi.z());
  };
  double volume = 0.0;
  for (std::size_t m = 0; m + 1 < breaks.size(); ++m)
    volume += integrate(area, breaks[m], breaks[m + 1]);
  return std::clamp(volume, 0.0, 1.0);
}

/// Liquid fraction of cell (i, j, k) inside the cylinder of radius R about the z axis
/// through (centre.x, centre.y): exact.
double cylinderFraction(const Vec3& centre, double R, int i, int j, int /*k*/) {
  return std::clamp(
      diskRectangleArea(R, i - centre.x(), i + 1 - centre.x(), j - centre.y(), j + 1 - centre.y()),
      0.0, 1.0);
}

/// Liquid fraction of cell (i, j, k) below the plane m . x <= alpha (all m_d != 0): the
/// inclusion-exclusion formula over the cube's corners.
double planeFraction(const Vec3& m, double alpha, int i, int j, int k) {
  Vec3 mm = m.cwiseAbs();
  double a = alpha - m.dot(Vec3(i, j, k));
  for (int d = 0; d < 3; ++d) {
    if (m[d] < 0.0) a -= m[d];  // reflect x_d -> 1 - x_d
  }
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 v((corner & 1) != 0, (corner & 2) != 0, (corner & 4) != 0);
    const double r = std::max(a - mm.dot(v), 0.0);
    sum += (std::popcount(static_cast<unsigned>(corner)) % 2 == 0 ? 1.0 : -1.0) * r * r * r;
  }
  return std::clamp(sum / (6.0 * mm.x() * mm.y() * mm.z()), 0.0, 1.0);
}

using Fraction = std::function<double(int, int, int)>;

Field3<double> fill(const IndexBox& box, const Fraction& f) {
  Field3<double> c(box);
  for (int k = box.start[2]; k < box.start[2] + box.size[2]; ++k) {
    for (int j = box.start[1]; j < box.start[1] + box.size[1]; ++j) {
      for (int i = box.start[0]; i < box.start[0] + box.size[0]; ++i) c(i, j, k) = f(i, j, k);
    }
  }
  return c;
}

const Array3<const double> kNoSolid{};

/// The closed-form fractions carry cancellation round-off (~1e-13) in cells that are in
/// fact full or empty; cells within this of 0 or 1 are not interface cells of the tests.
constexpr double kRoundOffFraction = 1e-9;
bool isMixed(double c) {
  return c > kRoundOffFraction && c < 1.0 - kRoundOffFraction;
}

/// Relative curvature errors over the interface cells (isMixed) of `interior`.
struct Errors {
  double mean = 0.0;  ///< over all those cells
  double max = 0.0;
  double meanHeights = 0.0;  ///< over the cells whose curvature came from the 3x3 heights
  double maxHeights = 0.0;
  long cells = 0;
  long fromHeights = 0;
  long invalid = 0;
};

template <class F>
void forEachCell(const IndexBox& b, F&& f) {
  for (int k = b.start[2]; k < b.start[2] + b.size[2]; ++k) {
    for (int j = b.start[1]; j < b.start[1] + b.size[1]; ++j) {
      for (int i = b.start[0]; i < b.start[0] + b.size[0]; ++i) f(i, j, k);
    }
  }
}

Errors measure(const Field3<double>& c, const IndexBox& interior, double h, double exact) {
  Errors e;
  forEachCell(interior, [&](int i, int j, int k) {
    const double v = c(i, j, k);
    if (!isMixed(v)) return;
    const Result r = atCell(c.view(), kNoSolid, i, j, k, h);
    ++e.cells;
    if (!r.valid) {
      ++e.invalid;
      return;
    }
    const double error = std::abs(r.kappa - exact) / std::abs(exact);
    e.mean += error;
    e.max = std::max(e.max, error);
    if (r.fromHeights) {
      ++e.fromHeights;
      e.meanHeights += error;
      e.maxHeights = std::max(e.maxHeights, error);
    }
  });
  e.mean /= static_cast<double>(std::max(e.cells - e.invalid, 1L));
  e.meanHeights /= static_cast<double>(std::max(e.fromHeights, 1L));
  return e;
}

FieldStats fieldStats(const Field3<double>& c, const IndexBox& interior, double h) {
  Field3<double> kappa(interior);
  return curvature::field(c.view(), kNoSolid, kappa.view(), interior, h);
}

void print(const char* name, double cellsPerRadius, const Errors& e, const FieldStats& f) {
  std::cout << "[ curvature ] " << name << " R/h = " << cellsPerRadius << ": " << e.cells
            << " cells, " << e.fromHeights << " from 3x3 heights, " << e.invalid
            << " invalid; relative error mean " << e.mean << " max " << e.max
            << " (3x3 heights: mean " << e.meanHeights << " max " << e.maxHeights
            << "); field(): heights " << f.heights << " fallback " << f.fallback << " averaged "
            << f.averaged << " failed " << f.failed << "\n";
}

/// Physical radius of the test shapes [m]: a centimetre drop; h = kRadius / (R/h).
constexpr double kRadius = 0.01;
/// Off-grid centre (cells): no symmetry of the grid is shared by the shape.
const Vec3 kCentre(0.37, 0.21, 0.53);
/// Ghost width of the test blocks: 4 for atCell, 5 so that field() sees the ring too.
constexpr int kGhost = 5;

/// The octant x, y, z >= centre of a sphere of radius R cells (the octant holds every
/// normal orientation up to symmetry, at an eighth of the cost).
struct SphereCase {
  IndexBox interior;
  Field3<double> c;
  SphereCase(double R, bool bubble) {
    const int n = static_cast<int>(std::ceil(R)) + 2;
    interior = IndexBox{{0, 0, 0}, {n, n, n}};
    c = fill(interior.grown(kGhost), [&](int i, int j, int k) {
      const double f = sphereFraction(kCentre, R, i, j, k);
      return bubble ? 1.0 - f : f;
    });
  }
};

/// A whole cylinder of radius R cells about the z axis, one cell thick (c does not vary
/// along z).
struct CylinderCase {
  IndexBox interior;
  Field3<double> c;
  explicit CylinderCase(double R) {
    const int n = static_cast<int>(std::ceil(R)) + 2;
    interior = IndexBox{{-n, -n, 0}, {2 * n + 1, 2 * n + 1, 1}};
    c = fill(interior.grown(kGhost),
             [&](int i, int j, int k) { return cylinderFraction(kCentre, R, i, j, k); });
  }
};

/// Published and measured behaviour the bounds below rest on. Popinet (2009) reports
/// second-order convergence of the height-function curvature of a sphere, about 0.3 % at
/// 25 cells per diameter (R/h = 12.5), with unfiltered second differences. The solver
/// filters them (Basilisk's curvature.h, weight 0.2 on the side rows): that roughly
/// doubles the sphere's mean error but removes the numerical mode that made a static drop's
/// spurious currents grow (header of HeightFunctions.hpp). Measured here, relative errors
/// at R/h = 8, 16, 32:
///   sphere    3x3 heights  mean 1.4e-2 3.6e-3 8.9e-4   max 2.8e-2 6.6e-3 1.5e-3
///             all cells    mean 1.6e-2 3.8e-3 9.2e-4   max 3.5e-2 1.1e-2 4.8e-3
///   cylinder  all cells    mean 7.8e-3 1.9e-3 4.8e-4   max 1.4e-2 3.0e-3 7.4e-4
/// (unfiltered, the sphere's means were 5.7e-3 1.6e-3 4.0e-4 on the 3x3 heights; the
/// cylinder's heights do not vary along its axis, so the filter leaves it unchanged). The
/// bounds are those numbers times about 1.5, rounded up: a change that loses accuracy
/// fails, round-off and compiler differences do not. The order checks ask for 1.7 where 2
/// is expected and 1.96-2.05 is measured (means).
struct Bounds {
  double R, meanHeights, maxHeights, mean, max;
};

}  // namespace

// The fixture itself: the integrated volume fractions add up to the exact volumes.
TEST(CurvatureFixture, VolumeFractionsAreExact) {
  const double R = 4.3;
  const IndexBox box{{-6, -6, -6}, {13, 13, 13}};
  const Field3<double> sphere =
      fill(box, [&](int i, int j, int k) { return sphereFraction(kCentre, R, i, j, k); });
  double volume = 0.0;
  for (const double v : sphere.values()) volume += v;
  // ~500 cut cells, each within ~1e-12 (quadrature, above): 1e-11 of the volume (3e-9)
  // bounds their sum with a wide margin and still catches any error in the geometry.
  EXPECT_NEAR(volume, 4.0 / 3.0 * std::numbers::pi * R * R * R, 1e-11 * volume);
  const IndexBox slab{{-6, -6, 0}, {13, 13, 1}};
  const Field3<double> cylinder =
      fill(slab, [&](int i, int j, int k) { return cylinderFraction(kCentre, R, i, j, k); });
  double area = 0.0;
  for (const double v : cylinder.values()) area += v;
  EXPECT_NEAR(area, std::numbers::pi * R * R, 1e-12 * area);  // closed form: round-off
}

TEST(CurvatureSphere, ConvergesAtSecondOrder) {
  const std::array<Bounds, 3> bounds{{{8.0, 2.1e-2, 4.2e-2, 2.4e-2, 5.2e-2},
                                      {16.0, 5.4e-3, 9.9e-3, 5.7e-3, 1.6e-2},
                                      {32.0, 1.4e-3, 2.3e-3, 1.4e-3, 7.2e-3}}};
  std::vector<Errors> errors;
  for (const Bounds& b : bounds) {
    const SphereCase s(b.R, false);
    const double h = kRadius / b.R;
    const Errors e = measure(s.c, s.interior, h, 2.0 / kRadius);
    print("sphere", b.R, e, fieldStats(s.c, s.interior, h));
    EXPECT_EQ(e.invalid, 0);
    EXPECT_LT(e.meanHeights, b.meanHeights);
    EXPECT_LT(e.maxHeights, b.maxHeights);
    EXPECT_LT(e.mean, b.mean);
    EXPECT_LT(e.max, b.max);
    // Most cells use the 3x3 heights (columns of +-4: measured 84 %, 95 %, 98 %).
    EXPECT_GT(e.fromHeights, 3 * e.cells / 4);
    errors.push_back(e);
  }
  for (std::size_t m = 0; m + 1 < errors.size(); ++m) {
    EXPECT_GT(std::log2(errors[m].meanHeights / errors[m + 1].meanHeights), 1.7);
    EXPECT_GT(std::log2(errors[m].mean / errors[m + 1].mean), 1.7);
  }
}

TEST(CurvatureCylinder, ConvergesAtSecondOrder) {
  const std::array<Bounds, 3> bounds{{{8.0, 1.2e-2, 2.1e-2, 1.2e-2, 2.1e-2},
                                      {16.0, 2.9e-3, 4.5e-3, 2.9e-3, 4.5e-3},
                                      {32.0, 7.2e-4, 1.1e-3, 7.2e-4, 1.1e-3}}};
  std::vector<Errors> errors;
  for (const Bounds& b : bounds) {
    const CylinderCase s(b.R);
    const double h = kRadius / b.R;
    const Errors e = measure(s.c, s.interior, h, 1.0 / kRadius);
    print("cylinder", b.R, e, fieldStats(s.c, s.interior, h));
    EXPECT_EQ(e.invalid, 0);
    EXPECT_LT(e.meanHeights, b.meanHeights);
    EXPECT_LT(e.maxHeights, b.maxHeights);
    EXPECT_LT(e.mean, b.mean);
    EXPECT_LT(e.max, b.max);
    // In 2D only cells that the circle clips at a corner miss a column (measured 61/64,
    // 126/128, 255/256 from the 3x3 heights).
    EXPECT_GT(e.fromHeights, 9 * e.cells / 10);
    errors.push_back(e);
  }
  for (std::size_t m = 0; m + 1 < errors.size(); ++m) {
    EXPECT_GT(std::log2(errors[m].mean / errors[m + 1].mean), 1.7);
  }
}

TEST(CurvaturePlane, IsFlatToRoundOff) {
  // Normals from nearly aligned to diagonal, several offsets. The heights of a plane are
  // exactly linear in the column offsets (and the symmetric fits reproduce a plane), so
  // kappa h is the round-off of sums of O(1) fractions: measured <= 6.4e-15; 1e-12 leaves
  // a wide margin and still catches any real curvature (>= 1e-4 / h in these tests).
  const std::array<Vec3, 4> normals{
      {{0.31, -0.52, 0.8}, {0.7, 0.55, -1.0}, {1.0, -0.999, 0.41}, {1.0, 1.0, 1.0}}};
  const IndexBox interior{{0, 0, 0}, {8, 8, 8}};
  const double h = 1e-3;
  long cells = 0;
  long fromHeights = 0;
  for (const Vec3& m : normals) {
    for (const double offset : {0.0, 0.3, 0.77}) {
      const Field3<double> c = fill(interior.grown(kGhost), [&](int i, int j, int k) {
        return planeFraction(m, offset + m.dot(Vec3(4.0, 4.0, 4.0)), i, j, k);
      });
      forEachCell(interior, [&](int i, int j, int k) {
        if (!isMixed(c(i, j, k))) return;
        const Result r = atCell(c.view(), kNoSolid, i, j, k, h);
        ++cells;
        fromHeights += r.fromHeights ? 1 : 0;
        EXPECT_TRUE(r.valid);
        EXPECT_LT(std::abs(r.kappa) * h, 1e-12);
      });
    }
  }
  std::cout << "[ curvature ] planes: " << cells << " cells, " << fromHeights
            << " from 3x3 heights\n";
  EXPECT_GT(cells, 0);
}

TEST(CurvaturePlane, UsesHeightsWhenNearlyAligned) {
  // Largest normal component along z, slopes 0.39 and 0.65: the columns of +-4 cells are
  // complete for every mixed cell (measured 127 of 127; with +-3, 120, the cells that the
  // plane just clips at a corner failing).
  const Vec3 m(0.31, -0.52, 0.8);
  const IndexBox interior{{0, 0, 0}, {8, 8, 8}};
  const Field3<double> c = fill(interior.grown(kGhost), [&](int i, int j, int k) {
    return planeFraction(m, 0.3 + m.dot(Vec3(4.0, 4.0, 4.0)), i, j, k);
  });
  long cells = 0;
  long fromHeights = 0;
  forEachCell(interior, [&](int i, int j, int k) {
    if (!isMixed(c(i, j, k))) return;
    ++cells;
    fromHeights += atCell(c.view(), kNoSolid, i, j, k, 1e-3).fromHeights ? 1 : 0;
  });
  EXPECT_EQ(fromHeights, cells);
}

TEST(CurvaturePlane, DiagonalPlaneFallsBackWhereColumnsAreIncomplete) {
  // n = (1, 1, 1) / sqrt(3), the worst orientation for columns: slope 1 along both
  // transverse axes, so a corner column of the 3x3 stencil meets the interface about 2
  // cells off the cell's row, over 2 cells, and its full or empty end lies 4 to 5 cells
  // away. Columns of +-4 cells complete the heights of some cells (measured 27 of 79; with
  // +-3, none); the others must take the fallback, which is exact for a plane.
  const Vec3 m(1.0, 1.0, 1.0);
  const IndexBox interior{{0, 0, 0}, {6, 6, 6}};
  const double h = 1e-3;
  const Field3<double> c = fill(interior.grown(kGhost), [&](int i, int j, int k) {
    return planeFraction(m, 0.3 + m.dot(Vec3(3.0, 3.0, 3.0)), i, j, k);
  });
  long cells = 0;
  long fromHeights = 0;
  long fallback = 0;
  forEachCell(interior, [&](int i, int j, int k) {
    if (!isMixed(c(i, j, k))) return;
    const Result r = atCell(c.view(), kNoSolid, i, j, k, h);
    ++cells;
    fromHeights += r.valid && r.fromHeights ? 1 : 0;
    fallback += r.valid && !r.fromHeights ? 1 : 0;
    EXPECT_LT(std::abs(r.kappa) * h, 1e-12);  // as IsFlatToRoundOff
  });
  EXPECT_EQ(fromHeights + fallback, cells);
  EXPECT_GT(fromHeights, 0);
  EXPECT_GT(fallback, 0);
}

TEST(CurvatureBubble, HasTheOppositeSignOfTheDrop) {
  const double R = 8.0;
  const double h = kRadius / R;
  const SphereCase drop(R, false);
  const SphereCase bubble(R, true);
  long cells = 0;
  forEachCell(drop.interior, [&](int i, int j, int k) {
    if (!isMixed(drop.c(i, j, k))) return;
    const Result d = atCell(drop.c.view(), kNoSolid, i, j, k, h);
    const Result b = atCell(bubble.c.view(), kNoSolid, i, j, k, h);
    ++cells;
    ASSERT_TRUE(d.valid && b.valid);
    EXPECT_LT(b.kappa, 0.0);
    // Exchanging the phases flips every height and normal exactly, up to the round-off of
    // 1 - c (1e-16 per fraction, amplified by the differences and the fits): 1e-9 of 2/R.
    EXPECT_NEAR(b.kappa, -d.kappa, 1e-9 * 2.0 / kRadius);
    EXPECT_EQ(b.fromHeights, d.fromHeights);
  });
  const Errors e = measure(bubble.c, bubble.interior, h, -2.0 / kRadius);
  print("bubble", R, e, fieldStats(bubble.c, bubble.interior, h));
  EXPECT_GT(cells, 0);
}

/// field() takes cells within this of 0 or 1 as empty or full (header).
constexpr double kFieldTolerance = 1e-6;

/// Curvatures of the interface cells of a whole sphere of radius R cells, from field().
struct SmallDrop {
  std::vector<double> kappa;
  FieldStats stats;
  long fromHeights = 0;
  SmallDrop(double R, double h) {
    const int n = static_cast<int>(std::ceil(R)) + 1;
    const IndexBox interior{{-n, -n, -n}, {2 * n + 1, 2 * n + 1, 2 * n + 1}};
    const Field3<double> c = fill(interior.grown(kGhost), [&](int i, int j, int k) {
      return sphereFraction(kCentre, R, i, j, k);
    });
    Field3<double> out(interior, std::nan(""));
    stats = curvature::field(c.view(), kNoSolid, out.view(), interior, h);
    forEachCell(interior, [&](int i, int j, int k) {
      if (!(c(i, j, k) > kFieldTolerance && c(i, j, k) < 1.0 - kFieldTolerance)) return;
      kappa.push_back(out(i, j, k));
      fromHeights += atCell(c.view(), kNoSolid, i, j, k, h).fromHeights ? 1 : 0;
    });
  }
};

TEST(CurvatureFallback, UnderResolvedDropIsValidAndFinite) {
  const double R = 2.0;
  const SmallDrop drop(R, kRadius / R);
  double mean = 0.0;
  for (const double kappa : drop.kappa) {
    EXPECT_TRUE(std::isfinite(kappa));
    EXPECT_GT(kappa, 0.0);
    mean += kappa / static_cast<double>(drop.kappa.size());
  }
  std::cout << "[ curvature ] drop R/h = 2: " << drop.kappa.size() << " cells, " << drop.fromHeights
            << " from 3x3 heights; field(): heights " << drop.stats.heights << " fallback "
            << drop.stats.fallback << " averaged " << drop.stats.averaged << " failed "
            << drop.stats.failed << "; mean kappa R/2 = " << mean * kRadius / 2.0 << "\n";
  EXPECT_GT(drop.stats.fallback, 0);
  EXPECT_EQ(drop.stats.failed, 0);
  // Four cells across: the 5x5 columns and the 3x3x3 block span the whole drop, so no
  // stencil resolves it; the mean (measured 1.24 times 2/R) is asked to be the right size
  // only.
  EXPECT_NEAR(mean * kRadius / 2.0, 1.0, 0.4);
}

TEST(CurvatureFallback, DropWithoutFullCellsUsesCentroids) {
  // R = 0.8 cells: no cell is full (a cell's diagonal, 1.73, exceeds the diameter), so no
  // column is consistent and every valid curvature comes from the fit to the PLIC
  // centroids.
  const double R = 0.8;
  const SmallDrop drop(R, kRadius / R);
  EXPECT_EQ(drop.fromHeights, 0);
  EXPECT_EQ(drop.stats.heights, 0);
  EXPECT_GT(drop.stats.fallback, 0);
  double mean = 0.0;
  for (const double kappa : drop.kappa) {
    EXPECT_TRUE(std::isfinite(kappa));
    mean += kappa / static_cast<double>(drop.kappa.size());
  }
  std::cout << "[ curvature ] drop R/h = 0.8: " << drop.kappa.size() << " cells; field(): "
            << "fallback " << drop.stats.fallback << " averaged " << drop.stats.averaged
            << " failed " << drop.stats.failed << "; mean kappa R/2 = " << mean * kRadius / 2.0
            << "\n";
}

/// A flat layer: c = 1 in the rows k <= lastFull, `mixed` in the rows up to lastMixed, 0
/// above.
Field3<double> layer(const IndexBox& box, int lastFull, int lastMixed, double mixed) {
  return fill(box, [=](int, int, int k) {
    return k <= lastFull ? 1.0 : k <= lastMixed ? mixed : 0.0;
  });
}

TEST(CurvatureSolid, ColumnsStopAtSolidCells) {
  const IndexBox interior{{0, 0, 0}, {9, 9, 8}};
  const IndexBox box = interior.grown(kGhost);
  const Field3<double> c = layer(box, 2, 3, 0.4);  // interface at z = 3.4 cells
  const double h = 1e-3;
  // Without walls the z columns through row 3 are consistent and flat.
  const Result open = atCell(c.view(), kNoSolid, 4, 4, 3, h);
  EXPECT_TRUE(open.valid && open.fromHeights);
  EXPECT_EQ(open.kappa, 0.0);

  // A ceiling right above the interface row: every z column meets the wall before its
  // empty cell (c in the wall is 0 and would have closed them), so the heights fail and
  // the fit to the (flat) PLIC centroids takes over; exact up to round-off.
  const Field3<double> ceiling = fill(box, [](int, int, int k) { return k >= 4 ? 1.0 : 0.0; });
  const Result capped = atCell(c.view(), ceiling.view(), 4, 4, 3, h);
  EXPECT_TRUE(capped.valid);
  EXPECT_FALSE(capped.fromHeights);
  EXPECT_LT(std::abs(capped.kappa) * h, 1e-12);

  // A side wall at i >= 6: next to it the 3x3 stencil loses a column, the symmetric height
  // fit about the neighbouring column takes over (exactly flat); two cells away the
  // heights are complete again.
  const Field3<double> wall = fill(box, [](int i, int, int) { return i >= 6 ? 1.0 : 0.0; });
  const Result nextToWall = atCell(c.view(), wall.view(), 5, 4, 3, h);
  EXPECT_TRUE(nextToWall.valid);
  EXPECT_FALSE(nextToWall.fromHeights);
  EXPECT_LT(std::abs(nextToWall.kappa) * h, 1e-12);
  const Result twoAway = atCell(c.view(), wall.view(), 4, 4, 3, h);
  EXPECT_TRUE(twoAway.valid && twoAway.fromHeights);

  // field() leaves the solid cells at 0 and fills the fluid interface cells (flat: zero up
  // to the round-off of the fits, as above).
  Field3<double> kappa(interior, std::nan(""));
  const FieldStats stats = curvature::field(c.view(), wall.view(), kappa.view(), interior, h);
  forEachCell(interior, [&](int i, int j, int k) {
    if (wall(i, j, k) > 0.0) {
      EXPECT_EQ(kappa(i, j, k), 0.0);
    }
    EXPECT_LT(std::abs(kappa(i, j, k)) * h, 1e-12);
  });
  // The fluid cells of row 3: heights, or next to the wall the mean of the neighbours'.
  EXPECT_EQ(stats.heights + stats.averaged, 6 * 9);
  EXPECT_EQ(stats.fallback + stats.failed, 0);
}

TEST(CurvatureField, AveragesInvalidCellsAndCountsFailures) {
  const IndexBox interior{{0, 0, 0}, {6, 6, 7}};
  const IndexBox box = interior.grown(kGhost);
  const double h = 1e-3;
  // Three mixed rows (2, 3, 4) over a full row 1: rows 2 and 4 have consistent columns;
  // in row 3 c is uniform over the 3x3x3 block, the normal is undefined and the cell is
  // invalid, so it takes the average of its neighbours in rows 2 and 4.
  const Field3<double> c = layer(box, 1, 4, 0.4);
  Field3<double> kappa(box, std::nan(""));
  const FieldStats stats = curvature::field(c.view(), kNoSolid, kappa.view(), interior, h);
  EXPECT_EQ(stats.heights, 2 * 36);
  EXPECT_EQ(stats.averaged, 36);
  EXPECT_EQ(stats.fallback + stats.failed, 0);
  forEachCell(box, [&](int i, int j, int k) {
    if (interior.contains(i, j, k)) {
      EXPECT_EQ(kappa(i, j, k), 0.0);  // flat, and zero away from the interface
    } else {
      EXPECT_TRUE(std::isnan(kappa(i, j, k)));  // only the interior is written
    }
  });
  // Uniformly mixed: no cell has a normal or a valid neighbour.
  const Field3<double> uniform(box, 0.5);
  const FieldStats none = curvature::field(uniform.view(), kNoSolid, kappa.view(), interior, h);
  EXPECT_EQ(none.failed, static_cast<long>(interior.count()));
  EXPECT_EQ(none.heights + none.fallback + none.averaged, 0);
}

TEST(CurvatureField, DoesNotDependOnTheDecomposition) {
  const double R = 8.0;
  const double h = kRadius / R;
  const SphereCase s(R, false);
  Field3<double> whole(s.interior);
  const FieldStats all = curvature::field(s.c.view(), kNoSolid, whole.view(), s.interior, h);
  // The same cells in two halves, each reading the ghosts of the whole block (width 4).
  Field3<double> split(s.interior);
  const IndexBox& b = s.interior;
  const int half = b.size[0] / 2;
  const IndexBox left{b.start, {half, b.size[1], b.size[2]}};
  const IndexBox right{{b.start[0] + half, b.start[1], b.start[2]},
                       {b.size[0] - half, b.size[1], b.size[2]}};
  FieldStats parts;
  for (const IndexBox& part : {left, right}) {
    const FieldStats p = curvature::field(s.c.view(), kNoSolid, split.view(), part, h);
    parts.heights += p.heights;
    parts.fallback += p.fallback;
    parts.averaged += p.averaged;
    parts.failed += p.failed;
  }
  EXPECT_EQ(whole.values(), split.values());
  EXPECT_EQ(all.heights, parts.heights);
  EXPECT_EQ(all.fallback, parts.fallback);
  // And field() gives atCell's values where atCell has heights.
  forEachCell(b, [&](int i, int j, int k) {
    if (!(s.c(i, j, k) > kFieldTolerance && s.c(i, j, k) < 1.0 - kFieldTolerance)) return;
    const Result r = atCell(s.c.view(), kNoSolid, i, j, k, h);
    if (r.valid && r.fromHeights) {
      EXPECT_EQ(whole(i, j, k), r.kappa);
    }
  });
}

}  // namespace slosh6
