#pragma once
/*
 * FieldOutput: snapshots of a tank's fields, written collectively by the tank's ranks to
 * parallel HDF5 (PetscViewerHDF5 on the DMDA: datasets of nz x ny x nx cells), with an
 * XDMF file beside them that ParaView and VisIt open directly as a time series:
 *   c                liquid volume fraction
 *   p                pressure, Pa
 *   u_x, u_y, u_z    cell-centred velocity relative to the tank (mean of the two faces),
 *                    joined into the vector `velocity` in the XDMF
 *   solid            solid fraction 1 - V_c of the embedded walls
 *   kappa            interface curvature, 1/m
 *   face_u_x, _y, _z the staggered face velocities themselves (on the low face of each
 *                    cell), so that a run can start again from a snapshot exactly
 * Each snapshot is DIR/fields/fields_NNNNN.h5; DIR/fields.xdmf lists them all and is
 * rewritten after every snapshot, so a killed run keeps a readable series.
 */
#include <string>
#include <vector>

#include "FlowFields.hpp"

namespace slosh6 {

class FieldOutput {
 public:
  /// earlierTimes: snapshots already in the directory (a restarted run), kept in the XDMF
  /// and numbered on from.
  FieldOutput(const TankDomain& domain, std::string directory,
              std::vector<double> earlierTimes = {});

  /// Write one snapshot at time t (collective on the tank's communicator).
  void write(const FlowFields& fields, double t);
  [[nodiscard]] std::size_t snapshots() const { return times_.size(); }
  [[nodiscard]] const std::vector<double>& times() const { return times_; }

  /// Read c, the face velocities and p of a snapshot written on the same grid into
  /// `fields` (collective); returns the snapshot's time.
  static double read(const TankDomain& domain, const std::string& path, FlowFields& fields);
  /// The same from a file open for reading (a snapshot or a checkpoint).
  static void readFields(const TankDomain& domain, PetscViewer viewer, FlowFields& fields);

 private:
  void writeXdmf() const;

  const TankDomain& domain_;
  std::string directory_;
  std::vector<double> times_;
  VecHandle global_;
};

}  // namespace slosh6
