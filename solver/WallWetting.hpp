#pragma once
/*
 * WallWetting: the volume fraction carried by solid cells (and by the ghost cells beyond
 * the grid), so that the interface reconstruction (PLIC normals, height functions) sees the
 * wall with its static contact angle theta, measured through the liquid. This is the
 * ghost-cell form of the contact-angle condition (Afkhami & Bussmann, Int. J. Numer. Meth.
 * Fluids 57, 2008): the interface is continued into the wall so that the columns of the
 * height functions that cross it have heights offset by the angle, h_ghost = h + d cot(theta)
 * at a distance d into a plane wall. The liquid's own cells are never changed.
 *
 * 1. Neutral fill (theta = 90 degrees): a solid cell gets, layer by layer away from the
 *    fluid, the mean c of its face neighbours one layer closer,
 *        c_s = (1 / |N(s)|) sum_{n in N(s)} c_n,   N(s) = face neighbours of s in layer(s) - 1;
 *    beyond the grid's outer boundary c is mirrored (OuterFill::Mirror). On a plane wall
 *    aligned with the grid this gives dc/dn = 0 at the wall: the interface meets the wall
 *    at a right angle. On curved embedded walls it is the first-order version of the same
 *    extrapolation. Without it, solid cells read as gas (c = 0) and the reconstruction bends
 *    every interface down at the walls, a spurious non-wetting meniscus.
 * 2. Contact angle (theta != 90 degrees), on top of the neutral fill:
 *    a. Wall cells are the fluid cells with a face neighbour of zero open volume; their wall
 *       normal n_w (from the fluid into the wall) is the MYC normal of the open-volume
 *       field (exactly the face normal on plane walls aligned with the grid).
 *    b. Contact cells are the wall cells with 0 < c < 1, and the full (empty) wall cells
 *       with an empty (full) fluid face neighbour. With the interface normal n (MYC,
 *       liquid -> gas) and its part along the wall t = n - (n . n_w) n_w, the normal turned
 *       to the contact angle is
 *           n' = -cos(theta) n_w + sin(theta) t / |t|         (n' . n_w = -cos(theta)),
 *       and the plane n' . x = alpha' holds the cell's liquid volume c (PLIC, Plic.hpp) in
 *       a mixed cell, or passes through the centre of the face between the full and the
 *       empty cell (of the faces with the opposite phase, the one n points at most
 *       directly). Without the latter a surface that lies on cell faces, as a flat
 *       initial one may, would have no contact line and would never start to move.
 *    c. Each wall cell b takes the plane of the nearest contact cell within `reach` cells
 *       (Chebyshev distance; the nearest by Euclidean distance, ties to the lowest grid
 *       index), written in b's own coordinates.
 *    d. A solid cell s within `layers` of the fluid gets the volume under the plane of its
 *       nearest wall cells (the mean over those at equal distance that have one):
 *           c_s = V(n', alpha'_b - n' . (s - b)),
 *       and a ghost cell beyond the grid the plane of the wall cell it projects onto. Solid
 *       cells whose wall cells have no plane keep the neutral value.
 *    The reach bounds how far the continued interface can climb a wall: at most about
 *    `reach` cells in the first layer, so angles below atan(1 / reach) = 14 degrees act as
 *    14 degrees on a plane wall (the curvature of a meniscus then deviates by
 *    1 - cos(14 deg) = 3 % from the fully wetting one).
 *
 * Layers are filled up to the ghost width minus one (the height functions read 4 cells).
 * Every value is computed by the rank that owns the cell and exchanged; the wall cells'
 * planes are exchanged before the solid cells use them; the ghost cells beyond the grid are
 * computed from the exchanged planes of the wall cells they project onto. So the result
 * does not depend on the decomposition.
 */
#include <array>
#include <optional>
#include <vector>

#include "FlowFields.hpp"

namespace slosh6 {

class WallWetting {
 public:
  /// Layers of solid cells that receive a value (the height-function reach).
  static constexpr int layers = 4;
  /// A wall cell takes the plane of a contact cell at most this many cells away.
  static constexpr int reach = 4;

  /// Classifies the solid cells of `volume` (ghosts current) by distance from the fluid;
  /// contactAngle in radians, in [0, pi].
  WallWetting(const TankDomain& domain, const GhostedField& volume, double contactAngle);

  /// Fill c in the solid cells of the first `layers` layers and beyond the grid. c's ghosts
  /// must be current before (the layers read them) and are current after; layers that
  /// no rank has (a box tank filling the grid has none) cost no exchange.
  void fill(GhostedField& c);

  [[nodiscard]] double contactAngle() const { return angle_; }

 private:
  using Cell = std::array<int, 3>;
  /// A solid cell and the wall cells nearest to it.
  struct SolidCell {
    Cell cell;
    std::vector<Cell> walls;
  };

  /// A plane n . x = alpha in a cell's unit-cube coordinates (Plic.hpp).
  struct Plane {
    Vec3 normal;
    double alpha;
  };

  /// The plane a contact cell offers (header, step 2b), if (i, j, k) is one.
  [[nodiscard]] std::optional<Plane> contactPlane(const GhostedField& c, int i, int j, int k) const;
  void fillNeutral(GhostedField& c) const;
  void findPlanes(const GhostedField& c);
  void imposeAngle(GhostedField& c) const;
  [[nodiscard]] bool isNeutral() const;

  const TankDomain* domain_;
  double angle_;
  std::array<std::vector<Cell>, layers> layer_;  ///< owned solid cells, by layer
  std::array<bool, layers> layerExists_{};       ///< the layer has cells on some rank
  GhostedField depth_;                           ///< layer index; 0 fluid, -1 not reached
  GhostedField isWall_;                          ///< 1 on wall cells (ghosted box)
  std::array<GhostedField, 3> wallNormal_;       ///< n_w on wall cells, unit
  std::vector<SolidCell> solids_;                ///< owned solid cells of the layers
  std::array<GhostedField, 4> plane_;            ///< n' and alpha' on wall cells; n' = 0: none
};

}  // namespace slosh6
