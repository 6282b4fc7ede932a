#include "TankCheckpoint.hpp"

#include <hdf5.h>
#include <petscviewerhdf5.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "FieldOutput.hpp"
#include "Projection.hpp"
#include "TankFlowSolver.hpp"
#include "WallLayers.hpp"
#include "WallWetting.hpp"
#include "core/Errors.hpp"

namespace slosh6 {
namespace {

using ViewerHandle = PetscHandle<PetscViewer, PetscViewerDestroy>;

/// The root attribute that marks a checkpoint, and its layout's version.
constexpr const char* formatTag = "slosh6_tank_checkpoint";
constexpr double formatVersion = 1.0;
/// Root attributes of the process grid (ranks along x, y, z).
constexpr std::array<const char*, 3> ranksAlong{"ranks_x", "ranks_y", "ranks_z"};

void writeAttribute(PetscViewer viewer, const char* name, double value) {
  SLOSH6_PETSC(PetscViewerHDF5WriteAttribute(viewer, "/", name, PETSC_DOUBLE, &value));
}

double readAttribute(PetscViewer viewer, const char* name) {
  double value = 0.0;
  SLOSH6_PETSC(PetscViewerHDF5ReadAttribute(viewer, "/", name, PETSC_DOUBLE, nullptr, &value));
  return value;
}

void writeTextAttribute(PetscViewer viewer, const char* name, const std::string& value) {
  SLOSH6_PETSC(PetscViewerHDF5WriteAttribute(viewer, "/", name, PETSC_STRING, value.c_str()));
}

std::string readTextAttribute(PetscViewer viewer, const char* name) {
  char* value = nullptr;  // allocated by PETSc
  SLOSH6_PETSC(PetscViewerHDF5ReadAttribute(viewer, "/", name, PETSC_STRING, nullptr, &value));
  std::string text(value);
  SLOSH6_PETSC(PetscFree(value));
  return text;
}

/// Relative difference below which a parameter is the same: the attribute holds the
/// double the deck gave, bit for bit, so this admits only the same value written another
/// way in the deck (0.1 against 1e-1 parse alike; 1/3 to 16 digits differs by ~1e-16).
constexpr double kSameParameter = 1e-12;
/// How a parameter absent from an older checkpoint is named.
constexpr const char* kNotRecorded = "(not in the checkpoint)";

/// The parameter's value in the checkpoint differs from p's (or is not there).
bool differs(PetscViewer viewer, const CheckpointParameter& p, bool absentDiffers,
             std::ostringstream& line) {
  const std::string name = "deck_" + p.name;
  PetscBool there = PETSC_FALSE;
  SLOSH6_PETSC(PetscViewerHDF5HasAttribute(viewer, "/", name.c_str(), &there));
  if (!there && !absentDiffers) return false;
  line << p.name << ": ";
  if (!p.choice.empty()) {
    const std::string was = there ? readTextAttribute(viewer, name.c_str()) : kNotRecorded;
    line << was << " -> " << p.choice;
    return was != p.choice;
  }
  const double was = there ? readAttribute(viewer, name.c_str()) : 0.0;
  if (there) {
    line << was;
  } else {
    line << kNotRecorded;
  }
  line << " -> " << p.value;
  return !there ||
         std::abs(was - p.value) > kSameParameter * std::max(std::abs(was), std::abs(p.value));
}

void view(Vec v, const char* name, PetscViewer viewer) {
  SLOSH6_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(v), name));
  SLOSH6_PETSC(VecView(v, viewer));
}

void load(Vec v, const char* name, PetscViewer viewer) {
  SLOSH6_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(v), name));
  SLOSH6_PETSC(VecLoad(v, viewer));
}

/// A vector of `local` values on each rank of comm, holding `values`.
VecHandle spread(MPI_Comm comm, const std::vector<double>& values) {
  VecHandle v;
  SLOSH6_PETSC(VecCreateMPI(comm, static_cast<PetscInt>(values.size()), PETSC_DETERMINE, v.out()));
  VecWriteArray out(v.get());
  std::copy(values.begin(), values.end(), out.data());
  return v;
}

}  // namespace

void checkCheckpoint(const std::string& path, MPI_Comm comm, const UniformGrid& grid) {
  if (!std::filesystem::exists(path)) {
    throw InputError(path +
                     ": no checkpoint to restart from (a run with this --output writes "
                     "one every simulation.checkpoint_interval, on a stop signal and at "
                     "its end)");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw InputError(path + ": not a slosh6 tank checkpoint (not an HDF5 file)");
  }
  ViewerHandle viewer;
  SLOSH6_PETSC(PetscViewerHDF5Open(comm, path.c_str(), FILE_MODE_READ, viewer.out()));
  PetscBool tagged = PETSC_FALSE;
  SLOSH6_PETSC(PetscViewerHDF5HasAttribute(viewer.get(), "/", formatTag, &tagged));
  if (!tagged || readAttribute(viewer.get(), formatTag) != formatVersion) {
    throw InputError(path + ": not a slosh6 tank checkpoint of this version (attribute " +
                     formatTag + ")");
  }
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const auto expect = [&](const char* name, double here, const std::string& what) {
    const double there = readAttribute(viewer.get(), name);
    if (std::abs(there - here) > 1e-12 * std::abs(here)) {
      std::ostringstream message;
      message << path << ": written with " << what << " " << there << ", this run has " << here
              << " (a restart needs the same grid and rank count)";
      throw InputError(message.str());
    }
  };
  expect("cells_x", grid.n[0], "cells along x");
  expect("cells_y", grid.n[1], "cells along y");
  expect("cells_z", grid.n[2], "cells along z");
  expect("cell_size", grid.h, "cell size");
  expect("ranks", ranks, "ranks");
}

std::vector<std::string> changedParameters(const std::string& path, MPI_Comm comm,
                                           const std::vector<CheckpointParameter>& parameters,
                                           bool absentDiffers) {
  ViewerHandle viewer;
  SLOSH6_PETSC(PetscViewerHDF5Open(comm, path.c_str(), FILE_MODE_READ, viewer.out()));
  std::vector<std::string> changed;
  for (const CheckpointParameter& p : parameters) {
    std::ostringstream line;
    if (differs(viewer.get(), p, absentDiffers, line)) changed.push_back(line.str());
  }
  return changed;
}

void TankFlowSolver::writeCheckpoint(const std::string& path,
                                     const std::vector<double>& snapshotTimes,
                                     const std::vector<CheckpointParameter>& parameters) const {
  const std::string partial = path + ".tmp";
  {
    ViewerHandle viewer;
    SLOSH6_PETSC(
        PetscViewerHDF5Open(domain_->comm(), partial.c_str(), FILE_MODE_WRITE, viewer.out()));
    VecHandle global;
    SLOSH6_PETSC(DMCreateGlobalVector(domain_->dm(), global.out()));
    const auto field = [&](const char* name, const GhostedField& g) {
      g.toGlobal(global.get());
      view(global.get(), name, viewer.get());
    };
    const FlowFields& f = *fields_;
    field("c", f.c);
    field("p", f.p);
    field("face_u_x", f.u[0]);
    field("face_u_y", f.u[1]);
    field("face_u_z", f.u[2]);
    const Vec previous = projection_->pressureSolver().history();
    if (previous != nullptr) view(previous, "p_previous", viewer.get());
    std::vector<double> layers;
    if (wallLayers_) wallLayers_->appendState(layers);
    const VecHandle layerState = spread(domain_->comm(), layers);
    PetscInt layerValues = 0;
    SLOSH6_PETSC(VecGetSize(layerState.get(), &layerValues));
    if (layerValues > 0) view(layerState.get(), "wall_layers", viewer.get());
    const bool root = domain_->rank() == 0;
    if (!snapshotTimes.empty()) {
      const VecHandle times = spread(domain_->comm(), root ? snapshotTimes : std::vector<double>{});
      view(times.get(), "snapshot_times", viewer.get());
    }
    const UniformGrid& g = grid();
    writeAttribute(viewer.get(), formatTag, formatVersion);
    for (const CheckpointParameter& p : parameters) {
      const std::string name = "deck_" + p.name;
      if (p.choice.empty()) {
        writeAttribute(viewer.get(), name.c_str(), p.value);
      } else {
        writeTextAttribute(viewer.get(), name.c_str(), p.choice);
      }
    }
    writeAttribute(viewer.get(), "time", time_);
    writeAttribute(viewer.get(), "total_steps", static_cast<double>(totalSteps_));
    writeAttribute(viewer.get(), "cells_x", g.n[0]);
    writeAttribute(viewer.get(), "cells_y", g.n[1]);
    writeAttribute(viewer.get(), "cells_z", g.n[2]);
    writeAttribute(viewer.get(), "cell_size", g.h);
    writeAttribute(viewer.get(), "ranks", domain_->size());
    for (std::size_t d = 0; d < 3; ++d) {
      writeAttribute(viewer.get(), ranksAlong[d], domain_->ranksPerAxis()[d]);
    }
    writeAttribute(viewer.get(), "wall_layer_values", static_cast<double>(layerValues));
    writeAttribute(viewer.get(), "snapshots", static_cast<double>(snapshotTimes.size()));
    writeAttribute(viewer.get(), "has_previous_pressure", previous != nullptr ? 1.0 : 0.0);
  }
  MPI_Barrier(domain_->comm());
  if (domain_->rank() == 0) std::filesystem::rename(partial, path);
  MPI_Barrier(domain_->comm());
}

std::vector<double> TankFlowSolver::readCheckpoint(const std::string& path) {
  checkCheckpoint(path, domain_->comm(), grid());
  ViewerHandle viewer;
  SLOSH6_PETSC(PetscViewerHDF5Open(domain_->comm(), path.c_str(), FILE_MODE_READ, viewer.out()));
  // The wall layers and nothing else are stored in the ranks' order: the same cuts.
  for (std::size_t d = 0; d < 3; ++d) {
    const double there = readAttribute(viewer.get(), ranksAlong[d]);
    if (there != domain_->ranksPerAxis()[d]) {
      std::ostringstream message;
      message << path << ": written on " << there << " ranks along axis " << d
              << ", this run's decomposition has " << domain_->ranksPerAxis()[d];
      throw InputError(message.str());
    }
  }
  std::vector<double> layers;
  if (wallLayers_) wallLayers_->appendState(layers);
  double layerValues = static_cast<double>(layers.size());
  MPI_Allreduce(MPI_IN_PLACE, &layerValues, 1, MPI_DOUBLE, MPI_SUM, domain_->comm());
  const double written = readAttribute(viewer.get(), "wall_layer_values");
  if (written != layerValues) {
    std::ostringstream message;
    message << path << ": written with another wall shear model (" << written
            << " wall-layer values, this run " << layerValues << ")";
    throw InputError(message.str());
  }

  FlowFields& f = *fields_;
  FieldOutput::readFields(*domain_, viewer.get(), f);
  PressureSolver& pressure = projection_->pressureSolver();
  if (readAttribute(viewer.get(), "has_previous_pressure") > 0.0) {
    load(pressure.historyStorage(), "p_previous", viewer.get());
    pressure.historyRestored();
  } else {
    pressure.forgetHistory();
  }
  if (layerValues > 0.0) {
    const VecHandle state = spread(domain_->comm(), layers);
    load(state.get(), "wall_layers", viewer.get());
    const VecReadArray values(state.get());
    wallLayers_->setState(values.data());
  }
  std::vector<double> snapshotTimes;
  const auto snapshots = static_cast<std::size_t>(readAttribute(viewer.get(), "snapshots"));
  if (snapshots > 0) {
    const VecHandle times =
        spread(domain_->comm(), std::vector<double>(domain_->rank() == 0 ? snapshots : 0, 0.0));
    load(times.get(), "snapshot_times", viewer.get());
    if (domain_->rank() == 0) {
      const VecReadArray values(times.get());
      snapshotTimes.assign(values.data(), values.data() + snapshots);
    }
    snapshotTimes.resize(snapshots);
    MPI_Bcast(snapshotTimes.data(), static_cast<int>(snapshots), MPI_DOUBLE, 0, domain_->comm());
  }
  time_ = readAttribute(viewer.get(), "time");
  totalSteps_ = std::lround(readAttribute(viewer.get(), "total_steps"));
  wetting_->fill(f.c);
  updateProperties();
  integrate();
  return snapshotTimes;
}

}  // namespace slosh6
