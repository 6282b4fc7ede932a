#pragma once
/*
 * TankCheckpoint: a tank solver's whole state in one HDF5 file, so that a run stopped at
 * any point (a batch job's wall-clock limit, a signal, a crash after the last checkpoint)
 * continues as if it had not stopped: the restarted steps are those the uninterrupted run
 * would have taken, to round-off.
 *
 * Written collectively (PetscViewerHDF5) by TankFlowSolver::writeCheckpoint, read back by
 * TankFlowSolver::readCheckpoint. Datasets, the fields in the DMDA's natural ordering
 * (nz x ny x nx, independent of the decomposition):
 *   c, p, face_u_x, face_u_y, face_u_z   as in a field snapshot (FieldOutput.hpp), so a
 *                                        checkpoint is also a valid `initial: file`
 *   p_previous                           the pressure before the last (the pressure
 *                                        solve's extrapolated guess), if there is one
 *   wall_layers                          the Stokes layers' deficits (WallLayers.hpp), in
 *                                        the ranks' order: read back on the same rank count
 *   snapshot_times                       times of the field snapshots written so far
 * Attributes on "/": time, total_steps (the VOF sweeps alternate with the step's parity),
 * cells_x, cells_y, cells_z, cell_size, ranks, snapshots, has_previous_pressure, and
 * deck_NAME for the run's physical parameters (compared on restart: a warning per change).
 * What the next step recomputes (densities, curvature, wetting ghosts, integrals) is not
 * stored. The file is written as PATH.tmp and renamed, so a kill while writing leaves the
 * previous checkpoint intact.
 */
#include <string>
#include <utility>
#include <vector>

#include <mpi.h>

#include "UniformGrid.hpp"

namespace slosh6 {

/// A parameter of the run stored with its checkpoint (attribute deck_NAME): a number, or
/// a choice (the motion's type, the tank's shape) when `choice` is not empty.
struct CheckpointParameter {
  CheckpointParameter(std::string parameter, double number)
      : name(std::move(parameter)), value(number) {}
  CheckpointParameter(std::string parameter, std::string chosen)
      : name(std::move(parameter)), choice(std::move(chosen)) {}
  std::string name;
  double value = 0.0;
  std::string choice;
};

/// The parameters whose value in the checkpoint differs from `parameters` (or, with
/// absentDiffers, is not there), as "name: checkpoint -> this run" (collective).
[[nodiscard]] std::vector<std::string> changedParameters(
    const std::string& path, MPI_Comm comm, const std::vector<CheckpointParameter>& parameters,
    bool absentDiffers = true);

/// Throws InputError naming `path` unless its checkpoint was written on `grid` by as many
/// ranks as `comm` has (collective).
void checkCheckpoint(const std::string& path, MPI_Comm comm, const UniformGrid& grid);

/// The checkpoint of a run writing to `directory`.
[[nodiscard]] inline std::string checkpointPath(const std::string& directory) {
  return directory + "/checkpoint.h5";
}

}  // namespace slosh6
