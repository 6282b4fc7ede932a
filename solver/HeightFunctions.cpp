// Interface curvature by height functions with a paraboloid-fit fallback: see the header
// for the equations, the conventions and the sources.
#include "HeightFunctions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "Plic.hpp"
#include "core/Conventions.hpp"

namespace slosh6::curvature {
namespace {

using Offset = std::array<int, 3>;

/// Cells within this of 0 or 1 count as empty or full (the ends of a column; interface
/// cells): VOF advection leaves residue of this order or below. Heights still sum the
/// end cells' own c, so the tolerance does not enter their values.
constexpr double kVofTolerance = 1e-6;
/// A column reaches this many cells either side of the cell's row (9-cell columns).
constexpr int kColumnReach = 4;
/// A cell at least this solid is solid (a cut cell that is mostly wall).
constexpr double kSolidThreshold = 0.5;
/// Youngs' weights of the centre and side planes of the 3x3x3 difference stencil.
constexpr double kYoungsCentreWeight = 2.0;
constexpr double kYoungsSideWeight = 1.0;
/// Below this change of c per cell the normal is undefined (c uniform up to round-off):
/// far above round-off, far below the O(0.1) per cell across a resolved interface.
constexpr double kMinGradient = 1e-8;
/// Weight of the two side rows in the filtered second differences of the heights (header,
/// step 3): Basilisk's value (src/curvature.h, kappa_z).
constexpr double kSecondDifferenceFilter = 0.2;
/// The least-squares height fit uses the 5x5 columns with transverse offsets up to this
/// (still inside the cube +-kColumnReach that the caller provides).
constexpr int kFitReach = 2;
/// Centres (transverse column offsets) tried for the least-squares height fit, nearest
/// first: the cell's own column, then its four edge and its four corner neighbours.
constexpr std::array<std::array<int, 2>, 9> kFitCentres{
    {{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}}};
/// Unknowns of the full paraboloid and of the slope-free one (header, step 3).
constexpr int kFullFitUnknowns = 6;
constexpr int kReducedFitUnknowns = 4;
/// The height fit needs this many columns: the centre column and three symmetric pairs,
/// one more than the unknowns so that it is a fit, not an interpolation.
constexpr std::size_t kMinFitColumns = 7;
/// Relative pivot threshold below which a fit matrix counts as rank deficient (the
/// columns are O(1) in cell units, so this is far above round-off and far below any
/// well-posed fit).
constexpr double kRankTolerance = 1e-8;
/// PLIC fragments smaller than this (cell faces) carry no usable centroid.
constexpr double kMinFragmentArea = 1e-12;

enum class Phase { empty = 0, mixed = 1, full = 2 };

Phase phaseOf(double c) {
  if (c <= kVofTolerance) return Phase::empty;
  if (c >= 1.0 - kVofTolerance) return Phase::full;
  return Phase::mixed;
}

/// The stencil around the cell (i, j, k): c and solid addressed by offsets.
struct Stencil {
  const Array3<const double>& c;
  const Array3<const double>& solid;
  Offset centre;

  [[nodiscard]] bool isSolid(const Offset& q) const {
    return solid.data() != nullptr &&
           solid(centre[0] + q[0], centre[1] + q[1], centre[2] + q[2]) >= kSolidThreshold;
  }
  [[nodiscard]] double fraction(const Offset& q) const {
    return std::clamp(c(centre[0] + q[0], centre[1] + q[1], centre[2] + q[2]), 0.0, 1.0);
  }
};

Vec3 toVec(const Offset& q) {
  return {static_cast<double>(q[0]), static_cast<double>(q[1]), static_cast<double>(q[2])};
}

/// Unit normal (liquid -> gas) at the cell at offset `q` from Youngs' weighted central
/// differences of c; solid cells count with the cell's own c. Zero where c is uniform
/// (differences are taken first, so that uniform data give exactly zero).
Vec3 youngsNormal(const Stencil& s, const Offset& q) {
  const double own = s.fraction(q);
  const auto value = [&](const Offset& r) { return s.isSolid(r) ? own : s.fraction(r); };
  const auto weight = [](int o) { return o == 0 ? kYoungsCentreWeight : kYoungsSideWeight; };
  const double totalWeight = 2.0 * std::pow(kYoungsCentreWeight + 2.0 * kYoungsSideWeight, 2);
  Vec3 gradient = Vec3::Zero();
  for (int d = 0; d < 3; ++d) {
    for (int a = -1; a <= 1; ++a) {
      for (int b = -1; b <= 1; ++b) {
        Offset r = q;
        r[(d + 1) % 3] += a;
        r[(d + 2) % 3] += b;
        Offset low = r;
        Offset high = r;
        --low[d];
        ++high[d];
        gradient[d] += weight(a) * weight(b) * (value(high) - value(low));
      }
    }
  }
  gradient /= totalWeight;
  const double norm = gradient.norm();
  return norm > kMinGradient ? Vec3(-gradient / norm) : Vec3::Zero();
}

/// Height (cells) of the column through the cell at offset `q` (q[axis] = 0) along
/// `sign` e_axis (from liquid to gas), measured from the centre of that cell; empty if
/// the column is inconsistent (header, step 2).
std::optional<double> columnHeight(const Stencil& s, const Offset& q, int axis, int sign) {
  const auto cell = [&](int t) {
    Offset r = q;
    r[axis] = sign * t;
    return r;
  };
  const auto findEnd = [&](int step, Phase wanted) -> std::optional<int> {
    for (int t = 0; std::abs(t) <= kColumnReach; t += step) {
      if (s.isSolid(cell(t))) return std::nullopt;
      if (phaseOf(s.fraction(cell(t))) == wanted) return t;
    }
    return std::nullopt;
  };
  const std::optional<int> full = findEnd(-1, Phase::full);
  const std::optional<int> empty = findEnd(+1, Phase::empty);
  if (!full || !empty) return std::nullopt;
  // From the low face of the full cell, summing the end cells too, so that the tolerance
  // that makes them full and empty does not enter the height.
  double height = *full - 0.5 + s.fraction(cell(*full)) + s.fraction(cell(*empty));
  Phase previous = Phase::full;
  for (int t = *full + 1; t < *empty; ++t) {
    const double value = s.fraction(cell(t));
    const Phase phase = phaseOf(value);
    if (phase > previous) return std::nullopt;  // liquid above gas: a second interface
    previous = phase;
    height += value;
  }
  return height;
}

/// Curvature (cells^-1) of the graph z = f(x, y) with the liquid below, from its
/// derivatives at the evaluation point.
double graphCurvature(double fxx, double fyy, double fxy, double fx, double fy) {
  const double slope2 = 1.0 + fx * fx + fy * fy;
  return -(fxx * (1.0 + fy * fy) + fyy * (1.0 + fx * fx) - 2.0 * fxy * fx * fy) /
         (slope2 * std::sqrt(slope2));
}

/// Curvature (cells^-1) from the 3x3 heights along `sign` e_axis, if all are consistent.
std::optional<double> heightCurvature(const Stencil& s, int axis, int sign) {
  const int ax = (axis + 1) % 3;
  const int ay = (axis + 2) % 3;
  std::array<std::array<double, 3>, 3> heights{};
  for (int a = -1; a <= 1; ++a) {
    for (int b = -1; b <= 1; ++b) {
      Offset q{0, 0, 0};
      q[ax] = a;
      q[ay] = b;
      const std::optional<double> height = columnHeight(s, q, axis, sign);
      if (!height) return std::nullopt;
      heights[a + 1][b + 1] = *height;
    }
  }
  const auto& H = heights;
  const double hx = 0.5 * (H[2][1] - H[0][1]);
  const double hy = 0.5 * (H[1][2] - H[1][0]);
  // Second differences along x on the rows b = -1, 0, 1 (and along y likewise), the
  // side rows weighted by kSecondDifferenceFilter.
  const auto dxx = [&](int b) { return H[2][b] - 2.0 * H[1][b] + H[0][b]; };
  const auto dyy = [&](int a) { return H[a][2] - 2.0 * H[a][1] + H[a][0]; };
  const double f = kSecondDifferenceFilter;
  const double hxx = (dxx(1) + f * (dxx(0) + dxx(2))) / (1.0 + 2.0 * f);
  const double hyy = (dyy(1) + f * (dyy(0) + dyy(2))) / (1.0 + 2.0 * f);
  const double hxy = 0.25 * (H[2][2] - H[2][0] - H[0][2] + H[0][0]);
  return graphCurvature(hxx, hyy, hxy, hx, hy);
}

/// An interface point (cells, from the centre of the cell) with its fit weight.
struct FitPoint {
  Vec3 x;
  double weight = 1.0;
};

/// Weighted least-squares fit z = a0 x^2 + a1 y^2 + a2 x y [+ a3 x + a4 y] + a5 to points
/// given in a local frame (x, y, z) with z from the liquid into the gas; the curvature
/// (cells^-1) at x = y = 0, or empty if rank deficient.
std::optional<double> paraboloidCurvature(const std::vector<FitPoint>& local, bool withSlopes) {
  const int unknowns = withSlopes ? kFullFitUnknowns : kReducedFitUnknowns;
  if (local.size() < static_cast<std::size_t>(unknowns)) return std::nullopt;
  MatX system(static_cast<Eigen::Index>(local.size()), unknowns);
  VecX rhs(system.rows());
  for (Eigen::Index r = 0; r < system.rows(); ++r) {
    const FitPoint& p = local[static_cast<std::size_t>(r)];
    const double w = std::sqrt(p.weight);
    const double x = p.x.x();
    const double y = p.x.y();
    system.row(r).head<3>() << w * x * x, w * y * y, w * x * y;
    if (withSlopes) system.row(r).segment<2>(3) << w * x, w * y;
    system(r, unknowns - 1) = w;
    rhs[r] = w * p.x.z();
  }
  Eigen::ColPivHouseholderQR<MatX> qr(system);
  qr.setThreshold(kRankTolerance);
  if (qr.rank() < unknowns) return std::nullopt;
  const VecX a = qr.solve(rhs);
  const double ax = withSlopes ? a[3] : 0.0;
  const double ay = withSlopes ? a[4] : 0.0;
  const double kappa = graphCurvature(2.0 * a[0], 2.0 * a[1], a[2], ax, ay);
  if (!std::isfinite(kappa)) return std::nullopt;
  return kappa;
}

/// Heights of the 5x5 columns along sign e_axis, indexed [a + kFitReach][b + kFitReach]
/// by the transverse offsets (a along e_{axis+1}, b along e_{axis+2}).
struct ColumnBlock {
  static constexpr int kWidth = 2 * kFitReach + 1;
  std::array<std::array<std::optional<double>, kWidth>, kWidth> heights{};

  ColumnBlock(const Stencil& s, int axis, int sign) {
    for (int a = -kFitReach; a <= kFitReach; ++a) {
      for (int b = -kFitReach; b <= kFitReach; ++b) {
        Offset q{0, 0, 0};
        q[(axis + 1) % 3] = a;
        q[(axis + 2) % 3] = b;
        heights[a + kFitReach][b + kFitReach] = columnHeight(s, q, axis, sign);
      }
    }
  }
  [[nodiscard]] const std::optional<double>& at(int a, int b) const {
    static const std::optional<double> none;
    if (std::abs(a) > kFitReach || std::abs(b) > kFitReach) return none;
    return heights[a + kFitReach][b + kFitReach];
  }
};

/// Curvature (cells^-1) from the paraboloid fitted to the consistent columns that come in
/// pairs symmetric about the column (ca, cb), evaluated there. With a centrally symmetric
/// set the odd (cubic) part of the heights cannot leak into the even coefficients, which
/// carry the curvature, so the fit stays second order like the 3x3 differences. The
/// weights 1 / (1 + r^2)^2 (r: distance to the centre, cells) favour the nearest columns,
/// where the quartic part of the heights is smallest (they lower the fit's errors on the
/// sphere tests by 1.5-2 against equal weights).
std::optional<double> symmetricFitCurvature(const ColumnBlock& block, int ca, int cb) {
  std::vector<FitPoint> local;
  for (int a = -kFitReach; a <= kFitReach; ++a) {
    for (int b = -kFitReach; b <= kFitReach; ++b) {
      const std::optional<double>& height = block.at(a, b);
      if (height && block.at(2 * ca - a, 2 * cb - b)) {
        const double r2 = (a - ca) * (a - ca) + (b - cb) * (b - cb);
        local.push_back({Vec3(a - ca, b - cb, *height), 1.0 / ((1.0 + r2) * (1.0 + r2))});
      }
    }
  }
  if (local.size() < kMinFitColumns) return std::nullopt;
  return paraboloidCurvature(local, true);
}

/// Unit tangents (e1, e2) with (e1, e2, n) right-handed and orthonormal, for a unit n.
std::pair<Vec3, Vec3> tangents(const Vec3& n) {
  Eigen::Index minAxis = 0;
  n.cwiseAbs().minCoeff(&minAxis);
  const Vec3 e1 = (Vec3::Unit(minAxis) - n[minAxis] * n).normalized();
  return {e1, n.cross(e1)};
}

/// The PLIC fragment of a mixed cell (exact plane constant, Plic.hpp), centred on the cell,
/// weighted by its area; none where it is too small to carry a centroid.
std::optional<FitPoint> fragment(const Vec3& n, double c) {
  const plic::InterfacePolygon polygon = plic::interfacePolygon(n, plic::cubeAlpha(n, c));
  if (polygon.area < kMinFragmentArea) return std::nullopt;
  return FitPoint{polygon.centroid - Vec3::Constant(0.5), polygon.area};
}

/// Centroids of the PLIC fragments of the interface cells of the 3x3x3 block, weighted
/// by fragment area.
std::vector<FitPoint> fragmentPoints(const Stencil& s) {
  std::vector<FitPoint> points;
  for (int a = -1; a <= 1; ++a) {
    for (int b = -1; b <= 1; ++b) {
      for (int e = -1; e <= 1; ++e) {
        const Offset q{a, b, e};
        const double c = s.fraction(q);
        if (s.isSolid(q) || phaseOf(c) != Phase::mixed) continue;
        const Vec3 n = youngsNormal(s, q);
        if (n.squaredNorm() == 0.0) continue;
        if (const std::optional<FitPoint> f = fragment(n, c)) {
          points.push_back({toVec(q) + f->x, f->weight});
        }
      }
    }
  }
  return points;
}

/// Curvature (cells^-1) from the paraboloid through the PLIC centroids in the frame with
/// z along n (the full paraboloid, else the slope-free one).
std::optional<double> fragmentFitCurvature(const Stencil& s, const Vec3& n) {
  const auto [e1, e2] = tangents(n);
  std::vector<FitPoint> local = fragmentPoints(s);
  for (FitPoint& p : local) p.x = Vec3(p.x.dot(e1), p.x.dot(e2), p.x.dot(n));
  if (auto kappa = paraboloidCurvature(local, true)) return kappa;
  return paraboloidCurvature(local, false);
}

bool isInterfaceCell(const Stencil& s) {
  const Offset self{0, 0, 0};
  if (s.isSolid(self)) return false;
  const Phase phase = phaseOf(s.fraction(self));
  if (phase == Phase::mixed) return true;
  const Phase opposite = phase == Phase::full ? Phase::empty : Phase::full;
  for (int d = 0; d < 3; ++d) {
    for (const int step : {-1, 1}) {
      Offset q{0, 0, 0};
      q[d] = step;
      if (!s.isSolid(q) && phaseOf(s.fraction(q)) == opposite) return true;
    }
  }
  return false;
}

/// Whether `box` holds the cube (i, j, k) +- kColumnReach (a null view needs nothing).
bool stencilFits(const Array3<const double>& a, int i, int j, int k) {
  return a.data() == nullptr ||
         (a.box().contains(i - kColumnReach, j - kColumnReach, k - kColumnReach) &&
          a.box().contains(i + kColumnReach, j + kColumnReach, k + kColumnReach));
}

template <class F>
void forEachCell(const IndexBox& box, F&& f) {
  for (int k = box.start[2]; k < box.start[2] + box.size[2]; ++k) {
    for (int j = box.start[1]; j < box.start[1] + box.size[1]; ++j) {
      for (int i = box.start[0]; i < box.start[0] + box.size[0]; ++i) f(i, j, k);
    }
  }
}

}  // namespace

namespace {

/// The cell's interface normal (Youngs) and the axes by decreasing |n_d| that have n_d != 0.
struct Orientation {
  Vec3 n = Vec3::Zero();
  std::array<int, 3> axes{0, 1, 2};
  int count = 0;
};

Orientation orientation(const Stencil& s) {
  Orientation o;
  o.n = youngsNormal(s, {0, 0, 0});
  if (o.n.squaredNorm() == 0.0) return o;
  std::stable_sort(o.axes.begin(), o.axes.end(),
                   [&](int a, int b) { return std::abs(o.n[a]) > std::abs(o.n[b]); });
  for (const int axis : o.axes) o.count += o.n[axis] != 0.0 ? 1 : 0;
  return o;
}

int sideOf(const Orientation& o, int axis) {
  return o.n[axis] > 0.0 ? 1 : -1;
}

/// Header step 3: the 3x3 height functions, by decreasing |n_d|.
Result heightsResult(const Stencil& s, const Orientation& o, double h) {
  for (int m = 0; m < o.count; ++m) {
    const int axis = o.axes[static_cast<std::size_t>(m)];
    if (const auto kappa = heightCurvature(s, axis, sideOf(o, axis))) {
      return {*kappa / h, true, true};
    }
  }
  return {};
}

/// Header step 4: least-squares heights, about the cell's own column first, then about
/// the nearest columns (the curvature of the interface within a cell or two of this one);
/// then the PLIC centroids.
Result fitResult(const Stencil& s, const Orientation& o, double h) {
  if (o.count == 0) return {};
  std::vector<ColumnBlock> blocks;
  for (int m = 0; m < o.count; ++m) {
    const int axis = o.axes[static_cast<std::size_t>(m)];
    blocks.emplace_back(s, axis, sideOf(o, axis));
  }
  for (const auto& centre : kFitCentres) {
    for (const ColumnBlock& block : blocks) {
      if (const auto kappa = symmetricFitCurvature(block, centre[0], centre[1])) {
        return {*kappa / h, false, true};
      }
    }
  }
  if (const auto kappa = fragmentFitCurvature(s, o.n)) return {*kappa / h, false, true};
  return {};
}

}  // namespace

Result atCell(const Array3<const double>& c, const Array3<const double>& solid, int i, int j, int k,
              double h) {
  const Stencil s{c, solid, {i, j, k}};
  const Orientation o = orientation(s);
  if (const Result r = heightsResult(s, o, h); r.valid) return r;
  return fitResult(s, o, h);
}

FieldStats field(const Array3<const double>& c, const Array3<const double>& solid,
                 Array3<double> kappa, const IndexBox& interior, double h) {
  // Height-function results on the interior and on the ring around it where the ghosts
  // allow; the fits (atCell's fallback, the costly part) only where field() uses them.
  const IndexBox region = interior.grown(1);
  Field3<Result> heights(region);
  Field3<Result> fits(region);
  Field3<char> flagged(region, 0);  // 1: interface cell, 2: and its fit is in `fits`
  forEachCell(region, [&](int i, int j, int k) {
    if (!interior.contains(i, j, k) && !(stencilFits(c, i, j, k) && stencilFits(solid, i, j, k)))
      return;
    const Stencil s{c, solid, {i, j, k}};
    if (!isInterfaceCell(s)) return;
    flagged(i, j, k) = 1;
    heights(i, j, k) = heightsResult(s, orientation(s), h);
  });
  const auto fit = [&](int i, int j, int k) -> const Result& {
    if (flagged(i, j, k) == 1) {
      const Stencil s{c, solid, {i, j, k}};
      fits(i, j, k) = fitResult(s, orientation(s), h);
      flagged(i, j, k) = 2;
    }
    return fits(i, j, k);
  };
  FieldStats stats;
  // Mean over the 3x3x3 block of the interface cells' results that `result` gives.
  const auto neighbourMean = [&](int i, int j, int k, auto result) -> std::optional<double> {
    double sum = 0.0;
    int count = 0;
    forEachCell(IndexBox{{i - 1, j - 1, k - 1}, {3, 3, 3}}, [&](int a, int b, int e) {
      if (flagged(a, b, e) == 0) return;
      const Result& r = result(a, b, e);
      if (r.valid) {
        sum += r.kappa;
        ++count;
      }
    });
    if (count == 0) return std::nullopt;
    return sum / count;
  };
  const auto fromHeights = [&](int a, int b, int e) -> const Result& { return heights(a, b, e); };
  // A cell whose heights failed: its fit (in field()'s fourth choice no neighbour has heights).
  const auto fromFit = [&](int a, int b, int e) -> const Result& {
    return heights(a, b, e).valid ? heights(a, b, e) : fit(a, b, e);
  };
  forEachCell(interior, [&](int i, int j, int k) {
    double& out = kappa(i, j, k);
    out = 0.0;
    if (flagged(i, j, k) == 0) return;
    if (heights(i, j, k).valid) {
      out = heights(i, j, k).kappa;
      ++stats.heights;
    } else if (const auto mean = neighbourMean(i, j, k, fromHeights)) {
      out = *mean;
      ++stats.averaged;
    } else if (const Result& own = fit(i, j, k); own.valid) {
      out = own.kappa;
      ++stats.fallback;
    } else if (const auto any = neighbourMean(i, j, k, fromFit)) {
      out = *any;
      ++stats.averaged;
    } else {
      ++stats.failed;
    }
  });
  return stats;
}

}  // namespace slosh6::curvature
