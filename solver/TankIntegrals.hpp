#pragma once
/*
 * TankIntegrals: what a tank returns to the vehicle after each interval - the loads on its
 * walls and the mass properties and motion of its contents - reduced over the tank's
 * communicator. All in the tank frame T, about the tank origin.
 *
 * Wall pressure force. In each cell the fluid region is bounded by its open faces and a
 * piece of wall; Gauss's theorem on that region gives
 *   int_wall p n dA = int_cell grad p dV - sum_open faces p_f A_f n_f h^2,
 * and summed over the cells the face terms cancel (each interior face appears twice with
 * opposite normals, the outer faces are closed), leaving
 *   F_p = sum_c V_c h^3 (grad p)_c,   M_p = sum_c x_c x V_c h^3 (grad p)_c,
 * with (grad p)_c the mean of the pressure gradients on the cell's open faces in each
 * direction - the gradients the momentum equation balances. At rest under a specific
 * force f, (grad p) = -rho f face by face and F = -m f exactly (one fluid, or an interface
 * along grid planes).
 * Wall shear: tau = mu u_t / d on the wall area |S_c| of each cut cell, u_t the cell
 * velocity tangential to the wall normal S_c/|S_c|, d = V_c h^3 / (2 |S_c|) the distance
 * from the cell's fluid centre to the wall (first order); or, with wall layers, the shear
 * that the momentum equation applied at the wall edges over the last step (WallLayers.hpp).
 * Contents: mass m_c = rho_c V_c h^3 (liquid and ullage gas: the walls carry both), cell
 * velocities the mean of the two faces per direction, cell inertia m h^2/6 about its own
 * centre.
 */
#include <mpi.h>

#include "FlowFields.hpp"
#include "FluidModel.hpp"

namespace slosh6 {

struct TankIntegrals {
  WallLoads loads;
  WallLoads viscousLoads;  ///< the shear part of loads
  LiquidState contents;    ///< liquid and gas together
  double liquidVolume = 0.0;
  double liquidMass = 0.0;
  double kineticEnergy = 0.0;  ///< relative to the tank
  Vec3 liquidCom = Vec3::Zero();
};

/// layerShear: this rank's wall shear loads from the wall layers (WallLayers.hpp), taken
/// instead of the cut cells' first-order estimate; null: the estimate.
[[nodiscard]] TankIntegrals integrateTank(const FlowFields& fields, const UniformGrid& grid,
                                          const IndexBox& owned, const FluidPair& fluids,
                                          MPI_Comm comm, const WallLoads* layerShear = nullptr);

}  // namespace slosh6
