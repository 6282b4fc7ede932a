#pragma once
/*
 * TankRun: `slosh6 tank DECK` - one tank's CFD under a prescribed motion of its frame,
 * decomposed over the communicator it is given. The motion (TankMotion) is the deck's
 * steady specific force f0 plus one excitation:
 *   constant   f = f0
 *   harmonic   f = f0 + A sin(w t) e                       (lateral shaking)
 *   pitch      theta = A sin(w t) about e: omega = A w cos(w t) e,
 *              omegaDot = -A w^2 sin(w t) e, f = R(-theta e) f0 (f0 fixed in N)
 *   spin-up    omega = W min(t / T_ramp, 1) e, omegaDot = W / T_ramp while ramping
 *   impulse    f = f0 + (dv / tau) e for 0 <= t < tau
 * Writes DIR/tank.h5 (rank 0; time history, flushed like history.h5), field snapshots
 * DIR/fields/ + DIR/fields.xdmf (collective) every field_interval, a progress line, and
 * DIR/summary.json with the solver's cost: cell-steps per second per core, seconds per
 * step by phase, pressure iterations, peak memory per cell (of this run: a restarted one
 * counts its own steps and wall time).
 * Checkpoints (DIR/checkpoint.h5, TankCheckpoint.hpp) at the end of the first output
 * interval after every checkpoint_interval of wall time, on a stop signal (the run ends
 * its interval, writes and exits) and at the end, the history flushed first. A restart
 * continues from the checkpoint to the deck's end_time (the same deck, or a later end):
 * the history keeps the earlier run's rows up to the checkpoint, the XDMF its snapshots,
 * and the steps are those the uninterrupted run takes.
 */
#include <atomic>
#include <iosfwd>
#include <string>

#include <mpi.h>

#include "FluidModel.hpp"
#include "TankFlowSolver.hpp"
#include "input/Deck.hpp"

namespace slosh6 {

/// Kinematics of the tank frame at time t for a deck's motion.
[[nodiscard]] TankKinematics tankMotion(const TankMotionDeck& motion, double t);

/// The solver settings and initial surface a CFD deck asks for.
[[nodiscard]] CfdSettings cfdSettings(const CfdDeck& deck);
[[nodiscard]] InitialSurface initialSurface(const CfdDeck& deck, const TankShape& shape,
                                            const Vec3& initialSpecificForce);

struct TankRunOptions {
  std::string outputDirectory;
  const std::atomic<bool>* stopRequested = nullptr;
  std::ostream* log = nullptr;
  bool progressInPlace = false;
  /// Continue from outputDirectory's checkpoint (TankCheckpoint.hpp) to the deck's end.
  bool restart = false;
};

struct TankRunSummary {
  long steps = 0;
  long cells = 0;
  double endTime = 0.0;
  double wallSeconds = 0.0;
  double cellStepsPerSecondPerCore = 0.0;
  double meanPoissonIterations = 0.0;
  /// Mean factor by which a pressure iteration reduced the residual (geometric mean over
  /// all iterations; 0 when no solve iterated). Independent of the grid for a multigrid
  /// that converges independently of it, unlike the iteration count, which also follows
  /// how close the initial guess came.
  double poissonContraction = 0.0;
  SolverStatistics statistics;    ///< rank 0's counters and phase timings
  double outputSeconds = 0.0;     ///< history and field output
  double peakBytesPerCell = 0.0;  ///< peak resident memory of all ranks over the cells
  bool stoppedBySignal = false;
};

/// Run the deck on `comm`; throws DivergenceError (after writing) if the flow diverges.
TankRunSummary runTank(const TankRunDeck& deck, MPI_Comm comm, const TankRunOptions& options);

}  // namespace slosh6
