// Volume fractions in the wall's cells for a static contact angle: see the header for the
// equations and the sources.
#include "WallWetting.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "Plic.hpp"
#include "core/Constants.hpp"

namespace slosh6 {
namespace {

constexpr double notReached = -1.0;
/// Cells within this of 0 or 1 are full or empty, not contact cells (as the height
/// functions' tolerance).
constexpr double kVofTolerance = 1e-6;
/// Below this length of the interface normal's part along the wall the interface is
/// parallel to the wall and has no contact line in the cell.
constexpr double kMinTangent = 1e-6;
/// Within this of pi/2 the angle is neutral: the neutral fill is the contact-angle fill of
/// 90 degrees (and cheaper).
constexpr double kNeutralTolerance = 1e-12;

/// Calls f(ni, nj, nk) for each of the six face neighbours of (i, j, k).
template <class F>
void forFaceNeighbours(int i, int j, int k, F&& f) {
  for (int d = 0; d < 3; ++d) {
    for (const int s : {-1, 1}) {
      f(i + (d == 0 ? s : 0), j + (d == 1 ? s : 0), k + (d == 2 ? s : 0));
    }
  }
}

GhostedField zeroField(const TankDomain& domain) {
  return GhostedField(domain, 0.0, OuterFill::Zero);
}

Vec3 offset(const std::array<int, 3>& to, const std::array<int, 3>& from) {
  return {static_cast<double>(to[0] - from[0]), static_cast<double>(to[1] - from[1]),
          static_cast<double>(to[2] - from[2])};
}

bool contains(const IndexBox& box, const std::array<int, 3>& x) {
  return box.contains(x[0], x[1], x[2]);
}

}  // namespace

WallWetting::WallWetting(const TankDomain& domain, const GhostedField& volume, double contactAngle)
    : domain_(&domain),
      angle_(contactAngle),
      depth_(domain, notReached, OuterFill::Mirror),
      isWall_(zeroField(domain)),
      wallNormal_{zeroField(domain), zeroField(domain), zeroField(domain)},
      plane_{zeroField(domain), zeroField(domain), zeroField(domain), zeroField(domain)} {
  if (!(contactAngle >= 0.0 && contactAngle <= constants::pi)) {
    throw std::invalid_argument("WallWetting: contact angle " + std::to_string(contactAngle) +
                                " rad is outside [0, pi]");
  }
  forEachCell(domain.ghosted(), [&](int i, int j, int k) {
    depth_(i, j, k) = volume(i, j, k) > 0.0 ? 0.0 : notReached;
  });
  depth_.updateGhosts();
  for (int l = 1; l <= layers; ++l) {
    auto& cells = layer_[static_cast<std::size_t>(l - 1)];
    const auto previous = static_cast<double>(l - 1);
    forEachCell(domain.owned(), [&](int i, int j, int k) {
      if (depth_(i, j, k) != notReached) return;
      bool touches = false;
      forFaceNeighbours(
          i, j, k, [&](int a, int b, int c) { touches = touches || depth_(a, b, c) == previous; });
      if (touches) cells.push_back({i, j, k});
    });
    for (const Cell& x : cells) depth_(x[0], x[1], x[2]) = static_cast<double>(l);
    depth_.updateGhosts();
    int here = cells.empty() ? 0 : 1, anywhere = 0;
    MPI_Allreduce(&here, &anywhere, 1, MPI_INT, MPI_MAX, domain.comm());
    layerExists_[static_cast<std::size_t>(l - 1)] = anywhere != 0;
  }
  if (isNeutral()) return;
  // Wall cells and their normals: computed by their owners, exchanged.
  forEachCell(domain.owned(), [&](int i, int j, int k) {
    if (!(volume(i, j, k) > 0.0)) return;
    bool wall = false;
    forFaceNeighbours(i, j, k,
                      [&](int a, int b, int c) { wall = wall || !(volume(a, b, c) > 0.0); });
    if (!wall) return;
    isWall_(i, j, k) = 1.0;
    const Vec3 n = plic::mycNormal(volume.view(), i, j, k).normalized();  // fluid -> wall
    for (std::size_t d = 0; d < 3; ++d) wallNormal_[d](i, j, k) = n[static_cast<Eigen::Index>(d)];
  });
  isWall_.updateGhosts();
  GhostedField::updateGhosts(wallNormal_);
  const IndexBox& ghosted = domain.ghosted();
  // The owned solid cells of the layers and their nearest wall cells.
  for (const auto& cells : layer_) {
    for (const Cell& s : cells) {
      SolidCell entry{s, {}};
      double best = std::numeric_limits<double>::infinity();
      forEachCell(IndexBox{{s[0] - layers, s[1] - layers, s[2] - layers},
                           {2 * layers + 1, 2 * layers + 1, 2 * layers + 1}},
                  [&](int i, int j, int k) {
                    if (!ghosted.contains(i, j, k) || isWall_(i, j, k) == 0.0) return;
                    const double d2 = offset({i, j, k}, s).squaredNorm();
                    if (d2 < best) {
                      best = d2;
                      entry.walls.clear();
                    }
                    if (d2 == best) entry.walls.push_back({i, j, k});
                  });
      if (!entry.walls.empty()) solids_.push_back(std::move(entry));
    }
  }
}

bool WallWetting::isNeutral() const {
  return std::abs(angle_ - 0.5 * constants::pi) < kNeutralTolerance;
}

void WallWetting::fill(GhostedField& c) {
  fillNeutral(c);
  if (isNeutral()) return;
  findPlanes(c);
  imposeAngle(c);
}

void WallWetting::fillNeutral(GhostedField& c) const {
  for (int l = 1; l <= layers; ++l) {
    if (!layerExists_[static_cast<std::size_t>(l - 1)]) break;  // nor any deeper one
    const auto previous = static_cast<double>(l - 1);
    for (const Cell& x : layer_[static_cast<std::size_t>(l - 1)]) {
      double sum = 0.0;
      int count = 0;
      forFaceNeighbours(x[0], x[1], x[2], [&](int a, int b, int k) {
        if (depth_(a, b, k) != previous) return;
        sum += c(a, b, k);
        ++count;
      });
      c(x[0], x[1], x[2]) = sum / count;  // count >= 1 by construction of the layer
    }
    c.updateGhosts();
  }
}

std::optional<WallWetting::Plane> WallWetting::contactPlane(const GhostedField& c, int i, int j,
                                                            int k) const {
  if (isWall_(i, j, k) == 0.0) return std::nullopt;
  const double cp = c(i, j, k);
  const bool mixed = cp > kVofTolerance && cp < 1.0 - kVofTolerance;
  // A full (empty) cell is a contact cell if a fluid face neighbour is empty (full): the
  // interface then lies on the face between them.
  const double opposite = cp >= 1.0 - kVofTolerance ? 0.0 : 1.0;
  const Vec3 n = plic::mycNormal(c.view(), i, j, k);
  if (n.isZero(0.0)) return std::nullopt;
  const Vec3 wall(wallNormal_[0](i, j, k), wallNormal_[1](i, j, k), wallNormal_[2](i, j, k));
  const Vec3 t = n - n.dot(wall) * wall;
  if (t.norm() < kMinTangent * n.norm()) return std::nullopt;
  const Vec3 turned = -std::cos(angle_) * wall + std::sin(angle_) * t.normalized();
  if (mixed) return Plane{turned, plic::cubeAlpha(turned, cp)};
  // Through the centre of the face towards the opposite phase that the normal points at
  // most directly (towards the gas from a full cell, towards the liquid from an empty one).
  const double towardsGas = opposite == 0.0 ? 1.0 : -1.0;
  std::optional<Vec3> face;
  double best = -std::numeric_limits<double>::infinity();
  forFaceNeighbours(i, j, k, [&](int a, int b, int e) {
    if (depth_(a, b, e) != 0.0) return;  // not fluid
    if (std::abs(c(a, b, e) - opposite) > kVofTolerance) return;
    const Vec3 direction = offset({a, b, e}, {i, j, k});
    const double score = towardsGas * n.dot(direction);
    if (score > best) {
      best = score;
      face = Vec3::Constant(0.5) + 0.5 * direction;
    }
  });
  if (!face) return std::nullopt;
  return Plane{turned, turned.dot(*face)};
}

void WallWetting::findPlanes(const GhostedField& c) {
  const IndexBox& owned = domain_->owned();
  const IndexBox inner = domain_->ghosted().grown(-1);
  for (GhostedField& p : plane_) p.fill(0.0);
  Field3<double> nearest(owned, std::numeric_limits<double>::infinity());
  // Each contact cell offers its plane to the owned wall cells within the reach; the
  // nearest offer wins, ties to the first in the grid order of this loop (the same on
  // every rank: the loop runs over global indices in increasing order).
  forEachCell(inner, [&](int i, int j, int k) {
    const std::optional<Plane> plane = contactPlane(c, i, j, k);
    if (!plane) return;
    const Cell p{i, j, k};
    forEachCell(
        IndexBox{{i - reach, j - reach, k - reach}, {2 * reach + 1, 2 * reach + 1, 2 * reach + 1}},
        [&](int a, int b, int e) {
          if (!owned.contains(a, b, e) || isWall_(a, b, e) == 0.0) return;
          const Vec3 d = offset({a, b, e}, p);
          if (!(d.squaredNorm() < nearest(a, b, e))) return;
          nearest(a, b, e) = d.squaredNorm();
          for (std::size_t m = 0; m < 3; ++m) {
            plane_[m](a, b, e) = plane->normal[static_cast<Eigen::Index>(m)];
          }
          plane_[3](a, b, e) = plane->alpha - plane->normal.dot(d);
        });
  });
  GhostedField::updateGhosts(plane_);
}

void WallWetting::imposeAngle(GhostedField& c) const {
  // Liquid volume of cell `s` under the plane of wall cell `b`, or -1 if b has none.
  const auto under = [&](const Cell& s, const Cell& b) {
    const Vec3 n(plane_[0](b[0], b[1], b[2]), plane_[1](b[0], b[1], b[2]),
                 plane_[2](b[0], b[1], b[2]));
    if (n.isZero(0.0)) return -1.0;
    return plic::cubeVolume(n, plane_[3](b[0], b[1], b[2]) - n.dot(offset(s, b)));
  };
  for (const SolidCell& s : solids_) {
    double sum = 0.0;
    int count = 0;
    for (const Cell& b : s.walls) {
      const double v = under(s.cell, b);
      if (v < 0.0) continue;
      sum += v;
      ++count;
    }
    if (count > 0) c(s.cell[0], s.cell[1], s.cell[2]) = sum / count;
  }
  c.updateGhosts();
  // Beyond the grid: the plane of the wall cell each ghost projects onto.
  const auto& n = domain_->grid().n;
  const IndexBox& ghosted = domain_->ghosted();
  forEachCell(ghosted, [&](int i, int j, int k) {
    if (domain_->inGrid(i, j, k)) return;
    const Cell s{i, j, k};
    const Cell b{std::clamp(i, 0, n[0] - 1), std::clamp(j, 0, n[1] - 1),
                 std::clamp(k, 0, n[2] - 1)};
    if (!contains(ghosted, b) || isWall_(b[0], b[1], b[2]) == 0.0) return;
    const double v = under(s, b);
    if (v >= 0.0) c(i, j, k) = v;
  });
}

}  // namespace slosh6
