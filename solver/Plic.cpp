/*
 * PLIC kernels and the Weymouth & Yue split advection sweep; the equations, their sources
 * (Scardovelli & Zaleski JCP 164, 2000; Aulisa et al. JCP 225, 2007; Weymouth & Yue
 * JCP 229, 2010) and the CFL condition are stated in Plic.hpp.
 */
#include "Plic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace slosh6::plic {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
/// Newton/bisection on the cubic range stops when a step is below this many ulps of a
/// (a <= 1/2): the volume is then exact to a few ulps, the best double can give.
constexpr double newtonStepUlps = 4.0;
/// Safeguarded Newton converges quadratically in < 10 iterations; bisection alone halves
/// the bracket (<= 1/2) per iteration, so 64 iterations exhaust double precision anyway.
constexpr int maxNewtonIterations = 64;
/// Youngs stencil weights along a tangential offset -1, 0, +1 (average of the 8 vertex
/// gradients of the cell, each a 2x2 average of differences).
constexpr std::array<double, 3> youngsWeight{1.0, 2.0, 1.0};
/// Centre of the central symmetry V(m, a) = 1 - V(m, 1 - a) (canonical units).
constexpr double symmetryCentre = 0.5;
/// W&Y 2010: c_c = 1 in cells more than half full at the start of the step.
constexpr double ccThreshold = 0.5;

/// A plane reduced to the canonical configuration of Scardovelli & Zaleski: components
/// m1 <= m2 <= m3, all >= 0, summing to 1, and a = (alpha + shift) / scale, where shift
/// undoes the reflections of the negative components.
struct Canonical {
  double m1 = 0.0;
  double m2 = 0.0;
  double m3 = 0.0;
  double scale = 0.0;  // |n|_1
  double shift = 0.0;  // sum of |n_i| over negative n_i
};

Canonical canonical(const Vec3& n) {
  std::array<double, 3> m{std::abs(n.x()), std::abs(n.y()), std::abs(n.z())};
  Canonical r;
  r.scale = m[0] + m[1] + m[2];
  r.shift = -(std::min(n.x(), 0.0) + std::min(n.y(), 0.0) + std::min(n.z(), 0.0));
  if (r.scale <= 0.0) return r;
  std::sort(m.begin(), m.end());
  r.m1 = m[0] / r.scale;
  r.m2 = m[1] / r.scale;
  r.m3 = 1.0 - r.m1 - r.m2;  // exact complement keeps m1 + m2 + m3 == 1
  return r;
}

/// V(m, a) for 0 <= a <= 1/2 (S&Z 2000, corner terms bounded; see Plic.hpp).
double lowerVolume(const Canonical& m, double a) {
  if (a < m.m1) return (a / m.m1) * (a / m.m2) * (a / m.m3) / 6.0;
  const double quadratic = 3.0 * a * a - 3.0 * a * m.m1 + m.m1 * m.m1;
  if (a < m.m2) return quadratic / (6.0 * m.m2 * m.m3);
  const double m12 = m.m1 + m.m2;
  if (a < m12) {
    const double t2 = a - m.m2;
    const double t3 = std::max(a - m.m3, 0.0);
    const double corners = (t2 / m.m1) * t2 * t2 + (t3 / m.m1) * t3 * t3;
    return (quadratic - corners) / (6.0 * m.m2 * m.m3);
  }
  return (2.0 * a - m12) / (2.0 * m.m3);
}

/// dV/da for 0 <= a <= 1/2 (derivative of lowerVolume, branch by branch).
double lowerVolumeSlope(const Canonical& m, double a) {
  if (a < m.m1) return (a / m.m1) * (a / m.m2) / (2.0 * m.m3);
  if (a < m.m2) return (2.0 * a - m.m1) / (2.0 * m.m2 * m.m3);
  if (a < m.m1 + m.m2) {
    const double t2 = a - m.m2;
    const double t3 = std::max(a - m.m3, 0.0);
    return (2.0 * a - m.m1 - (t2 / m.m1) * t2 - (t3 / m.m1) * t3) / (2.0 * m.m2 * m.m3);
  }
  return 1.0 / m.m3;
}

/// V(m, a) for any a, by the central symmetry V(a) = 1 - V(1 - a).
double canonicalVolume(const Canonical& m, double a) {
  if (a <= 0.0) return 0.0;
  if (a >= 1.0) return 1.0;
  return a <= symmetryCentre ? lowerVolume(m, a) : 1.0 - lowerVolume(m, 1.0 - a);
}

/// Root of lowerVolume(m, a) = c on [lo, hi], where the volume is a monotone cubic.
double cubicRangeAlpha(const Canonical& m, double c, double lo, double hi) {
  const double vLo = lowerVolume(m, lo);
  const double vHi = lowerVolume(m, hi);
  double a = vHi > vLo ? lo + (hi - lo) * (c - vLo) / (vHi - vLo) : 0.5 * (lo + hi);
  for (int it = 0; it < maxNewtonIterations; ++it) {
    const double f = lowerVolume(m, a) - c;
    if (f == 0.0) return a;
    (f > 0.0 ? hi : lo) = a;
    const double slope = lowerVolumeSlope(m, a);
    double next = slope > 0.0 ? a - f / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - a) <= newtonStepUlps * eps * std::max(a, eps);
    a = next;
    if (converged || hi - lo <= newtonStepUlps * eps * hi) break;
  }
  return a;
}

/// Inverse of lowerVolume for 0 <= c <= 1/2 (S&Z 2000: closed forms outside the cubic
/// range).
double lowerAlpha(const Canonical& m, double c) {
  if (c <= 0.0) return 0.0;
  if (c < lowerVolume(m, m.m1)) return std::cbrt(6.0 * m.m1 * m.m2 * m.m3 * c);
  if (c < lowerVolume(m, m.m2)) {
    return 0.5 * m.m1 + std::sqrt(std::max(2.0 * m.m2 * m.m3 * c - m.m1 * m.m1 / 12.0, 0.0));
  }
  const double m12 = m.m1 + m.m2;
  if (m12 <= symmetryCentre && c >= lowerVolume(m, m12)) return m.m3 * c + 0.5 * m12;
  return cubicRangeAlpha(m, c, m.m2, std::min(m12, symmetryCentre));
}

int otherAxis(int axis, int offset) {
  return (axis + offset) % 3;
}

/// c at the cell (i,j,k) + s e_d + a e_t1 + b e_t2, with t1, t2 the axes after d.
double cAt(const Array3<const double>& c, const std::array<int, 3>& cell, int d, int s, int a,
           int b) {
  std::array<int, 3> idx = cell;
  idx[d] += s;
  idx[otherAxis(d, 1)] += a;
  idx[otherAxis(d, 2)] += b;
  return c(idx[0], idx[1], idx[2]);
}

Vec3 l1Normalised(const Vec3& m) {
  const double s = m.lpNorm<1>();
  return s > 0.0 ? Vec3(m / s) : Vec3::Zero();
}

/// Youngs normal -grad c, |.|_1-normalised.
Vec3 youngsNormal(const Array3<const double>& c, const std::array<int, 3>& cell) {
  Vec3 m = Vec3::Zero();
  for (int d = 0; d < 3; ++d) {
    double g = 0.0;
    for (int a = -1; a <= 1; ++a) {
      for (int b = -1; b <= 1; ++b) {
        const double w = youngsWeight[a + 1] * youngsWeight[b + 1];
        g += w * (cAt(c, cell, d, 1, a, b) - cAt(c, cell, d, -1, a, b));
      }
    }
    m[d] = -g;
  }
  return l1Normalised(m);
}

/// Height of the 3-cell column along d at tangential offset (a, b).
double columnHeight(const Array3<const double>& c, const std::array<int, 3>& cell, int d, int a,
                    int b) {
  return cAt(c, cell, d, -1, a, b) + cAt(c, cell, d, 0, a, b) + cAt(c, cell, d, 1, a, b);
}

/// Liquid in the 3x3 layer at offset s along d.
double layerSum(const Array3<const double>& c, const std::array<int, 3>& cell, int d, int s) {
  double sum = 0.0;
  for (int a = -1; a <= 1; ++a) {
    for (int b = -1; b <= 1; ++b) sum += cAt(c, cell, d, s, a, b);
  }
  return sum;
}

/// Centred-columns normal with columns along d, |.|_1-normalised.
Vec3 centredColumnsNormal(const Array3<const double>& c, const std::array<int, 3>& cell, int d,
                          double youngsComponent) {
  const double below = layerSum(c, cell, d, -1);
  const double above = layerSum(c, cell, d, 1);
  double sigma = youngsComponent < 0.0 ? -1.0 : 1.0;  // tie: follow Youngs
  if (below != above) sigma = below > above ? 1.0 : -1.0;
  Vec3 m;
  m[d] = sigma;
  m[otherAxis(d, 1)] = -0.5 * (columnHeight(c, cell, d, 1, 0) - columnHeight(c, cell, d, -1, 0));
  m[otherAxis(d, 2)] = -0.5 * (columnHeight(c, cell, d, 0, 1) - columnHeight(c, cell, d, 0, -1));
  return l1Normalised(m);
}

double dominant(const Vec3& m) {
  return m.cwiseAbs().maxCoeff();
}

/// The points where the plane n.x = alpha meets the 12 cube edges.
struct Polygon {
  std::array<Vec3, 24> points;  // 12 edges, at most 2 points each (edge in the plane)
  int count = 0;
  void add(const Vec3& p) { points[static_cast<std::size_t>(count++)] = p; }
};

Polygon edgeIntersections(const Vec3& n, double alpha) {
  Polygon poly;
  for (int d = 0; d < 3; ++d) {
    for (int corner = 0; corner < 4; ++corner) {
      Vec3 p = Vec3::Zero();
      p[otherAxis(d, 1)] = corner & 1;
      p[otherAxis(d, 2)] = (corner >> 1) & 1;
      const double fp = n.dot(p) - alpha;
      const double fq = fp + n[d];
      if (fp == 0.0 && fq == 0.0) {
        poly.add(p);
        Vec3 q = p;
        q[d] = 1.0;
        poly.add(q);
      } else if ((fp <= 0.0 && fq >= 0.0) || (fp >= 0.0 && fq <= 0.0)) {
        p[d] = std::clamp(fp / (fp - fq), 0.0, 1.0);
        poly.add(p);
      }
    }
  }
  return poly;
}

struct AreaCentroid {
  double area = 0.0;
  Vec3 centroid = Vec3::Zero();
};

/// Area and centroid of the convex polygon: points ordered by angle about their mean in
/// the plane, then a triangle fan from the mean (duplicate points add empty triangles).
AreaCentroid polygonAreaCentroid(const Vec3& n, Polygon poly) {
  AreaCentroid r;
  Vec3 mean = Vec3::Zero();
  for (int p = 0; p < poly.count; ++p) mean += poly.points[static_cast<std::size_t>(p)];
  mean /= poly.count;
  r.centroid = mean;
  if (poly.count < 3) return r;
  const Vec3 unit = n.normalized();
  Eigen::Index minAxis = 0;
  unit.cwiseAbs().minCoeff(&minAxis);
  const Vec3 e1 = unit.cross(Vec3::Unit(minAxis)).normalized();
  const Vec3 e2 = unit.cross(e1);
  auto angle = [&](const Vec3& p) { return std::atan2((p - mean).dot(e2), (p - mean).dot(e1)); };
  std::sort(poly.points.begin(), poly.points.begin() + poly.count,
            [&](const Vec3& a, const Vec3& b) { return angle(a) < angle(b); });
  Vec3 weighted = Vec3::Zero();
  for (int p = 0; p < poly.count; ++p) {
    const Vec3& a = poly.points[static_cast<std::size_t>(p)];
    const Vec3& b = poly.points[static_cast<std::size_t>((p + 1) % poly.count)];
    const double triangle = 0.5 * unit.dot((a - mean).cross(b - mean));
    r.area += triangle;
    weighted += triangle * (mean + a + b) / 3.0;
  }
  if (r.area > 0.0) r.centroid = weighted / r.area;
  return r;
}

/// Cube vertex with the smallest |n.v - alpha|.
Vec3 nearestVertex(const Vec3& n, double alpha) {
  Vec3 best = Vec3::Zero();
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int v = 0; v < 8; ++v) {
    const Vec3 p(v & 1, (v >> 1) & 1, (v >> 2) & 1);
    const double distance = std::abs(n.dot(p) - alpha);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = p;
    }
  }
  return best;
}

/// The face box of `interior` along `axis`: the low faces of its cells plus the high face
/// of its last layer.
IndexBox faceBox(const IndexBox& interior, int axis) {
  IndexBox faces = interior;
  faces.size[static_cast<std::size_t>(axis)] += 1;
  return faces;
}

/// F and U on every face of `faces` (the box of f and courantA): each face flux is computed
/// once, from its upwind (donor) cell, and later used by both cells of the face.
/// Volume fractions this close to 0 or 1 are not reconstructed (VOF flotsam). The
/// divergence correction leaves round-off of the pressure tolerance in full cells: at
/// 64 x 32 x 64 after 0.5 s, 2,080 interface cells, 5,541 cells farther than 1e-9 from 0 or 1
/// and 2,080 farther than 1e-6 (at 1e-9 the extra cells' MYC normals were 3 % of a step).
/// Their flux as a uniform cell, c |U|, differs from the PLIC one by less than the
/// threshold times |U|, and is as conservative.
constexpr double reconstructionThreshold = 1e-6;

void computeFaceFluxes(const Array3<const double>& c, const Array3<const double>& u,
                       const Array3<const double>& aperture, int axis, double dtOverH,
                       const Array3<double>& f, const Array3<double>& courantA) {
  const IndexBox& faces = f.box();
  const auto& s = faces.start;
  for (int k = s[2]; k < s[2] + faces.size[2]; ++k) {
    for (int j = s[1]; j < s[1] + faces.size[1]; ++j) {
      for (int i = s[0]; i < s[0] + faces.size[0]; ++i) {
        const double area = aperture(i, j, k);
        const double courant = u(i, j, k) * dtOverH;
        if (area <= 0.0 || courant == 0.0) continue;  // f, courantA start at zero
        std::array<int, 3> donor{i, j, k};
        if (courant > 0.0) donor[static_cast<std::size_t>(axis)] -= 1;  // upwind cell
        const double cd = c(donor[0], donor[1], donor[2]);
        // Cells within round-off of full or empty carry no interface worth reconstructing:
        // their flux is c |U| (a zero normal), as conservative as any other.
        const Vec3 n = cd > reconstructionThreshold && cd < 1.0 - reconstructionThreshold
                           ? mycNormal(c, donor[0], donor[1], donor[2])
                           : Vec3::Zero();
        courantA(i, j, k) = area * courant;
        f(i, j, k) = std::copysign(area * sweptFlux(cd, n, axis, courant), courant);
      }
    }
  }
}

/// c <- c + (cc (U_high - U_low) - (F_high - F_low)) / V on the open cells of `interior`.
void applyFluxBalance(const Array3<double>& c, const Array3<const double>& ccFlag,
                      const Array3<const double>& cellVolume, const Array3<double>& f,
                      const Array3<double>& courantA, int axis, const IndexBox& interior) {
  const auto& s = interior.start;
  for (int k = s[2]; k < s[2] + interior.size[2]; ++k) {
    for (int j = s[1]; j < s[1] + interior.size[1]; ++j) {
      for (int i = s[0]; i < s[0] + interior.size[0]; ++i) {
        const double volume = cellVolume(i, j, k);
        if (volume <= 0.0) continue;
        const double netLiquid = f.shifted(i, j, k, axis, 1) - f(i, j, k);
        const double dilation = courantA.shifted(i, j, k, axis, 1) - courantA(i, j, k);
        c(i, j, k) += (ccFlag(i, j, k) * dilation - netLiquid) / volume;
      }
    }
  }
}

}  // namespace

double cubeVolume(const Vec3& n, double alpha) {
  const Canonical m = canonical(n);
  if (m.scale <= 0.0) return alpha >= 0.0 ? 1.0 : 0.0;
  return canonicalVolume(m, (alpha + m.shift) / m.scale);
}

double cubeAlpha(const Vec3& n, double c) {
  const Canonical m = canonical(n);
  if (m.scale <= 0.0) return 0.0;
  const double cc = std::clamp(c, 0.0, 1.0);
  const double a = cc <= symmetryCentre ? lowerAlpha(m, cc) : 1.0 - lowerAlpha(m, 1.0 - cc);
  return a * m.scale - m.shift;
}

double boxVolume(const Vec3& n, double alpha, const Vec3& lo, const Vec3& hi) {
  const Vec3 size = hi - lo;
  if ((size.array() <= 0.0).any()) return 0.0;
  return size.prod() * cubeVolume(n.cwiseProduct(size), alpha - n.dot(lo));
}

InterfacePolygon interfacePolygon(const Vec3& n, double alpha) {
  const Polygon poly = edgeIntersections(n, alpha);
  if (poly.count == 0 || n.lpNorm<1>() <= 0.0) return {nearestVertex(n, alpha), 0.0};
  const AreaCentroid r = polygonAreaCentroid(n, poly);
  return {r.centroid, poly.count < 3 ? 0.0 : r.area};
}

Vec3 interfaceCentroid(const Vec3& n, double alpha) {
  return interfacePolygon(n, alpha).centroid;
}

double interfaceArea(const Vec3& n, double alpha) {
  return interfacePolygon(n, alpha).area;
}

Vec3 mycNormal(const Array3<const double>& c, int i, int j, int k) {
  const std::array<int, 3> cell{i, j, k};
  const Vec3 youngs = youngsNormal(c, cell);
  if (youngs.isZero(0.0)) return Vec3::Zero();  // uniform block: no interface
  Vec3 best = Vec3::Zero();
  double bestDominant = -1.0;
  for (int d = 0; d < 3; ++d) {
    const Vec3 candidate = centredColumnsNormal(c, cell, d, youngs[d]);
    if (std::abs(candidate[d]) > bestDominant) {
      bestDominant = std::abs(candidate[d]);
      best = candidate;
    }
  }
  // A CC normal more axis-aligned than Youngs' has truncated heights: keep Youngs then.
  return bestDominant > dominant(youngs) ? youngs : best;
}

double sweptFlux(double c, const Vec3& n, int axis, double courant) {
  const double width = std::min(std::abs(courant), 1.0);
  if (width <= 0.0 || c <= 0.0) return 0.0;
  if (c >= 1.0) return width;
  if (n.lpNorm<1>() <= 0.0) return c * width;
  const double alpha = cubeAlpha(n, c);
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Ones();
  if (courant > 0.0) {
    lo[axis] = 1.0 - width;
  } else {
    hi[axis] = width;
  }
  const double flux = boxVolume(n, alpha, lo, hi);
  // The slab holds at most min(c, width) liquid, and the rest of the cell at most 1 - width.
  return std::clamp(flux, std::max(0.0, c - (1.0 - width)), std::min(c, width));
}

void fillCcFlag(Array3<const double> c, Array3<double> ccFlag, const IndexBox& box) {
  const auto& s = box.start;
  for (int k = s[2]; k < s[2] + box.size[2]; ++k) {
    for (int j = s[1]; j < s[1] + box.size[1]; ++j) {
      for (int i = s[0]; i < s[0] + box.size[0]; ++i) {
        ccFlag(i, j, k) = c(i, j, k) > ccThreshold ? 1.0 : 0.0;
      }
    }
  }
}

void advectSweep(Array3<double> c, Array3<const double> ccFlag, Array3<const double> u,
                 Array3<const double> aperture, Array3<const double> cellVolume, int axis,
                 double dt, double h, const IndexBox& interior) {
  const IndexBox faces = faceBox(interior, axis);
  Field3<double> liquidFlux(faces);   // F, signed along +axis; 0 on closed or still faces
  Field3<double> faceCourant(faces);  // U = A u dt / h
  computeFaceFluxes(Array3<const double>(c.data(), c.box()), u, aperture, axis, dt / h,
                    liquidFlux.view(), faceCourant.view());
  applyFluxBalance(c, ccFlag, cellVolume, liquidFlux.view(), faceCourant.view(), axis, interior);
}

}  // namespace slosh6::plic
