#pragma once
/*
 * TankFlowSolver: incompressible two-phase (liquid + ullage gas) flow with surface tension
 * in one tank's accelerating, rotating frame, on the tank's communicator.
 *
 * One step from t to t + dt, kinematics interpolated linearly to t + dt/2:
 *   1. VOF: c^n -> c^{n+1} with the face velocities u^n (VofAdvection);
 *   2. c in the solid cells next to the walls (WallWetting: neutral wetting), properties
 *      rho, mu and the face densities (FaceDensity) from c^{n+1}; curvature kappa by
 *      height functions;
 *   3. momentum predictor u* (MomentumPredictor: advection, viscous stress, non-inertial
 *      body force, balanced-force surface tension), all with c^{n+1};
 *   4. projection to u^{n+1} and p^{n+1} (Projection, PressureSolver).
 * Interface position first, then the pressure that the new interface implies: for a
 * gravity wave this is the symplectic Euler scheme (x^{n+1} = x^n + dt v^n,
 * v^{n+1} = v^n - dt w^2 x^{n+1}), whose frequency error is (w dt)^2 / 24 with no
 * numerical damping of its own.
 *
 * advance(begin, end) covers an interval with equal sub-steps no longer than the stable
 * step (TimeStep.hpp), landing exactly on end.time. After each interval the wall loads and
 * the contents' mass properties are integrated (TankIntegrals.hpp).
 */
#include <memory>
#include <span>
#include <vector>

#include "FlowFields.hpp"
#include "FluidModel.hpp"
#include "HeightFunctions.hpp"
#include "InitialCondition.hpp"
#include "TankCheckpoint.hpp"
#include "TankIntegrals.hpp"
#include "geometry/TankShape.hpp"

namespace slosh6 {

class WallWetting;

struct CfdSettings {
  double cellSize = 0.0;            ///< m; 0: from targetCells
  long targetCells = 0;             ///< cells of the grid's box when cellSize is 0
  double courant = 0.45;            ///< advective CFL per sweep (<= 1/2, Weymouth & Yue 2010)
  double maxTimeStep = 0.0;         ///< s; 0: no cap
  double pressureTolerance = 1e-7;  ///< relative residual of the pressure solve
  double rebuildFactor = 0.0;       ///< preconditioner rebuilt beyond this x baseline iterations;
                                    ///< 0: by preconditioner (PressureSolver::byPreconditioner)
  double contactAngle = 0.0;        ///< static contact angle at the walls, rad (0: fully wetting)
  bool wallLayers = true;           ///< wall shear from Stokes layers (WallLayers.hpp)
};

/// Counters and timings since the start (this rank's wall time per phase, s).
struct SolverStatistics {
  long steps = 0;
  long poissonIterations = 0;
  /// Sum of log10(final / initial residual) over the solves that iterated, and their
  /// iterations: the mean contraction per iteration is 10^(reduction / iterations).
  double poissonLog10Reduction = 0.0;
  long poissonReducingIterations = 0;
  long preconditionerSetups = 0;
  int lastIterations = 0;
  double lastDt = 0.0;
  double maxCourant = 0.0;     ///< over the last interval
  double maxDivergence = 0.0;  ///< after the last projection, 1/s
  double pressureTolerance = 0.0;
  long curvatureFallbacks = 0;
  long curvatureFailures = 0;
  double secondsAdvection = 0.0, secondsCurvature = 0.0, secondsMomentum = 0.0,
         secondsPressure = 0.0, secondsIntegrals = 0.0;
};

class Projection;
struct PredictorScratch;
class VofAdvection;
class WallLayers;

class TankFlowSolver {
 public:
  TankFlowSolver(MPI_Comm comm, const TankShape& shape, const FluidPair& fluids,
                 double liquidVolume, const CfdSettings& settings, const InitialSurface& surface,
                 double startTime);
  ~TankFlowSolver();
  TankFlowSolver(const TankFlowSolver&) = delete;
  TankFlowSolver& operator=(const TankFlowSolver&) = delete;

  /// Pressure at rest for the kinematics at the start: one projection of the body and
  /// capillary forces from zero velocity (the velocity it leaves, zero for a balanced
  /// state, is discarded), so that the first wall loads are already the hydrostatic ones.
  void initialisePressure(const TankKinematics& start);

  /// Advance from begin.time (the solver's current time) to end.time. A step that cannot
  /// be completed throws DivergenceError on every rank, the flow left at that step's start
  /// (time(), fields, wall layers; the pressure extrapolation's history dropped);
  /// integrals() stay those of the last completed call.
  void advance(const TankKinematics& begin, const TankKinematics& end);

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] const TankIntegrals& integrals() const { return integrals_; }
  [[nodiscard]] const SolverStatistics& statistics() const { return stats_; }
  [[nodiscard]] const TankDomain& domain() const { return *domain_; }
  [[nodiscard]] const UniformGrid& grid() const { return domain_->grid(); }
  [[nodiscard]] const FlowFields& fields() const { return *fields_; }
  [[nodiscard]] const FluidPair& fluids() const { return fluids_; }
  [[nodiscard]] const TankShape& shape() const { return shape_; }
  /// Open volume of the embedded tank, sum of V_c h^3 (converges to the tank's volume).
  [[nodiscard]] double discreteTankVolume() const { return discreteVolume_; }
  [[nodiscard]] double stableTimeStep() const;
  /// The pressure preconditioner's reuse factor in force (PressureSolver::rebuildFactor).
  [[nodiscard]] double preconditionerRebuildFactor() const;

  /// Steps since t = 0, across restores and restarts (the VOF sweeps' order alternates
  /// with it); statistics().steps counts this solver's own.
  [[nodiscard]] long totalSteps() const { return totalSteps_; }

  /// The owned part of c, u, p (and the time) for restoring later (implicit coupling).
  [[nodiscard]] std::vector<double> save() const;
  void restore(std::span<const double> saved);

  /// Everything the next step depends on, written collectively to an HDF5 file, with the
  /// times of the field snapshots written so far and the run's parameters to compare on
  /// restart (TankCheckpoint.hpp).
  void writeCheckpoint(const std::string& path, const std::vector<double>& snapshotTimes,
                       const std::vector<CheckpointParameter>& parameters = {}) const;
  /// Read a checkpoint written on the same grid and rank count; returns its snapshot times.
  /// Throws InputError naming the file and the mismatch otherwise (or if there is none).
  std::vector<double> readCheckpoint(const std::string& path);

 private:
  void step(const TankKinematics& middle, double dt);
  /// The step's momentum predictor and projection; step() goes back to c^n if they fail.
  void completeStep(const TankKinematics& middle, double dt);
  /// kappa^{n+1} from c^{n+1}, limited to 1/h, ghosts exchanged; the fit statistics.
  curvature::FieldStats updateCurvature();
  void updateProperties();
  void integrate();

  TankShape shape_;
  FluidPair fluids_;
  CfdSettings settings_;
  std::unique_ptr<TankDomain> domain_;
  std::unique_ptr<FlowFields> fields_;
  std::unique_ptr<VofAdvection> vof_;
  std::unique_ptr<Projection> projection_;
  std::unique_ptr<FaceFields> uStar_;
  std::unique_ptr<FaceFields> densityBefore_;  ///< face densities at the start of the step
  std::unique_ptr<PredictorScratch> predictorScratch_;
  std::unique_ptr<WallWetting> wetting_;
  std::unique_ptr<WallLayers> wallLayers_;  ///< null: resolved wall shear
  std::vector<double> cBefore_;             ///< c at the start of the current step (ghosted box)
  std::vector<double> layersBefore_;        ///< the wall layers' state at the step's start
  double time_ = 0.0;
  long totalSteps_ = 0;
  double discreteVolume_ = 0.0;
  TankIntegrals integrals_;
  SolverStatistics stats_;
};

/// The grid the solver uses for a tank: cubic cells of `settings`' size (or for its
/// target count), padded with solid layers and sized to multiples of 8 cells (4 on small
/// grids) so that geometric multigrid can coarsen it.
[[nodiscard]] UniformGrid solverGrid(const TankShape& shape, const CfdSettings& settings);

}  // namespace slosh6
