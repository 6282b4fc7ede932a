#pragma once
/*
 * WallWetting: the volume fraction carried by solid cells, so that the interface
 * reconstruction (PLIC normals, height functions) sees the wall as a neutrally wetted
 * one: a static contact angle of 90 degrees.
 *
 * The liquid's own cells are never changed; a solid cell (no open volume) gets, layer by
 * layer away from the fluid, the mean c of its face neighbours one layer closer:
 *
 *   c_s = (1 / |N(s)|) sum_{n in N(s)} c_n,   N(s) = face neighbours of s in layer(s) - 1.
 *
 * On a plane wall aligned with the grid this is the mirror image of the fluid, c(-x) =
 * c(x), i.e. dc/dn = 0 at the wall: the interface meets the wall at a right angle (the
 * ghost-cell form of the contact-angle condition, Afkhami & Bussmann, Int. J. Numer. Meth.
 * Fluids 57, 2008, with theta = 90 deg). On curved embedded walls it is the first-order
 * version of the same extrapolation. Without it, solid cells read as gas (c = 0) and the
 * reconstruction bends every interface that meets a wall down towards it, a spurious
 * non-wetting meniscus that drives currents along the contact line.
 *
 * Beyond the grid's outer boundary c is mirrored (OuterFill::Mirror), which continues the
 * same rule for a box tank that fills the grid. Layers are filled up to the ghost width
 * minus one (the height functions read 4 cells), with a ghost exchange after each layer,
 * so the result does not depend on the decomposition.
 */
#include <array>
#include <vector>

#include "FlowFields.hpp"

namespace slosh6 {

class WallWetting {
 public:
  /// Layers of solid cells that receive a value (the height-function reach).
  static constexpr int layers = 4;

  /// Classifies the solid cells of `volume` (ghosts current) by distance from the fluid.
  WallWetting(const TankDomain& domain, const GhostedField& volume);

  /// Fill c in the solid cells of the first `layers` layers; c's ghosts are current after.
  void fill(GhostedField& c) const;

 private:
  using Cell = std::array<int, 3>;
  std::array<std::vector<Cell>, layers> layer_;  ///< owned solid cells, by layer
  GhostedField depth_;                           ///< layer index; 0 fluid, -1 not reached
};

}  // namespace slosh6
