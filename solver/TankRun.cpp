#include "TankRun.hpp"

#include <sys/resource.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "FieldOutput.hpp"
#include "TankCheckpoint.hpp"
#include "TankHistory.hpp"
#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "output/Progress.hpp"

namespace slosh6 {

TankKinematics tankMotion(const TankMotionDeck& m, double t) {
  TankKinematics k;
  k.time = t;
  k.specificForce = m.specificForce;
  if (m.type == "harmonic") {
    k.specificForce += m.amplitude * std::sin(m.frequency * t) * m.axis;
  } else if (m.type == "pitch") {
    const double theta = m.amplitude * std::sin(m.frequency * t);
    k.omega = m.amplitude * m.frequency * std::cos(m.frequency * t) * m.axis;
    k.omegaDot = -m.frequency * m.frequency * theta * m.axis;
    k.specificForce = quaternionFromRotationVector(-theta * m.axis) * m.specificForce;
  } else if (m.type == "spin-up") {
    const bool ramping = t < m.rampTime;
    k.omega = m.rate * std::min(t / m.rampTime, 1.0) * m.axis;
    k.omegaDot = ramping ? Vec3(m.rate / m.rampTime * m.axis) : Vec3::Zero();
  } else if (m.type == "impulse") {
    if (t >= 0.0 && t < m.duration) k.specificForce += m.deltaV / m.duration * m.axis;
  }
  return k;
}

CfdSettings cfdSettings(const CfdDeck& d) {
  CfdSettings s;
  s.cellSize = d.cellSize;
  s.targetCells = d.cells;
  s.courant = d.courant;
  s.maxTimeStep = d.maxTimeStep;
  s.pressureTolerance = d.pressureTolerance;
  s.rebuildFactor = d.rebuildFactor;
  s.contactAngle = d.contactAngle * constants::pi / 180.0;
  s.wallLayers = d.wallShear == "stokes_layer";
  return s;
}

InitialSurface initialSurface(const CfdDeck& d, const TankShape& shape, const Vec3& f0) {
  InitialSurface s;
  if (d.initial == "drop") {
    s.kind = InitialSurface::Kind::Drop;
    s.centre = d.dropCentre;
    return s;
  }
  if (d.initial == "file") {
    s.kind = InitialSurface::Kind::File;
    s.file = d.file;
    return s;
  }
  if (d.initial == "paraboloid") {
    s.kind = InitialSurface::Kind::Paraboloid;
    s.spinRate = d.spinRate;
    s.axialAcceleration = f0.z();
    return s;
  }
  // In free fall there is no settling direction: the liquid is taken as settled along the
  // tank axis, towards -z.
  s.specificForce = f0.norm() > 0.0 ? f0 : Vec3::UnitZ();
  s.perturbation = d.perturbation;
  const double half =
      shape.kind() == TankShapeKind::Box ? 0.5 * shape.boxSize().x() : shape.radius();
  s.xMin = -half;
  s.xLength = 2.0 * half;
  return s;
}

namespace {

/// Free-surface elevation at the two ends of the tank along x (y = 0): the liquid height
/// of the grid column next to each wall, sum_k c V h, over the cells' open fraction of the
/// column (1 away from curved walls). Collective.
std::array<double, 2> wallElevations(const TankFlowSolver& s) {
  const UniformGrid& g = s.grid();
  const FlowFields& f = s.fields();
  std::array<double, 4> local{0, 0, 0, 0};  // liquid height, open height, at x_min, x_max
  const int jMid = g.n[1] / 2 - (g.n[1] % 2 == 0 ? 1 : 0);
  forEachCell(s.domain().owned(), [&](int i, int j, int k) {
    if (j != jMid) return;
    const double v = f.volume(i, j, k);
    if (!(v > 0.0)) return;
    // The first and last columns with open cells along x at this height.
    const bool lowWall = !(f.volume(i - 1, j, k) > 0.0);
    const bool highWall = !(f.volume(i + 1, j, k) > 0.0);
    if (lowWall) {
      local[0] += f.c(i, j, k) * v * g.h;
      local[1] += v * g.h;
    }
    if (highWall) {
      local[2] += f.c(i, j, k) * v * g.h;
      local[3] += v * g.h;
    }
  });
  std::array<double, 4> total{};
  MPI_Allreduce(local.data(), total.data(), 4, MPI_DOUBLE, MPI_SUM, s.domain().comm());
  return {total[0], total[2]};
}

void writeSummary(const std::string& path, const TankRunDeck& deck, const TankFlowSolver& solver,
                  const TankRunSummary& s, int ranks) {
  const SolverStatistics& st = s.statistics;
  const double perStep = 1.0 / static_cast<double>(std::max(s.steps, 1L));
  const UniformGrid& g = solver.grid();
  std::ofstream out(path);
  out.precision(9);
  out << "{\n  \"deck\": \"" << deck.file << "\",\n  \"ranks\": " << ranks << ",\n  \"grid\": ["
      << g.n[0] << ", " << g.n[1] << ", " << g.n[2] << "],\n  \"cell_size\": " << g.h
      << ",\n  \"cells\": " << s.cells << ",\n  \"steps\": " << s.steps
      << ",\n  \"simulated_time\": " << s.endTime << ",\n  \"wall_seconds\": " << s.wallSeconds
      << ",\n  \"cell_steps_per_second_per_core\": " << s.cellStepsPerSecondPerCore
      << ",\n  \"poisson_iterations_per_step\": " << s.meanPoissonIterations
      << ",\n  \"poisson_contraction_per_iteration\": " << s.poissonContraction
      << ",\n  \"pressure_tolerance\": " << st.pressureTolerance
      << ",\n  \"preconditioner_setups\": " << st.preconditionerSetups
      << ",\n  \"seconds_per_step\": {\"advection\": " << st.secondsAdvection * perStep
      << ", \"curvature_tension\": " << st.secondsCurvature * perStep
      << ", \"momentum\": " << st.secondsMomentum * perStep
      << ", \"pressure\": " << st.secondsPressure * perStep
      << ", \"integrals\": " << st.secondsIntegrals * perStep
      << ", \"output\": " << s.outputSeconds * perStep
      << "},\n  \"peak_bytes_per_cell\": " << s.peakBytesPerCell << "\n}\n";
}

/// The deck's physical parameters, stored with a checkpoint so that a restart with other
/// physics is noticed (the grid and rank count are checked as errors; the end time and
/// output cadence may change).
std::vector<CheckpointParameter> physicalParameters(const TankRunDeck& d) {
  const TankMotionDeck& m = d.motion;
  return {{"liquid_density", d.liquid.density},
          {"liquid_viscosity", d.liquid.viscosity},
          {"surface_tension", d.liquid.surfaceTension},
          {"gas_density", d.gas.density},
          {"gas_viscosity", d.gas.viscosity},
          {"liquid_mass", d.liquidMass},
          {"contact_angle", d.cfd.contactAngle},
          {"courant", d.cfd.courant},
          {"max_time_step", d.cfd.maxTimeStep},
          {"pressure_tolerance", d.cfd.pressureTolerance},
          {"specific_force_x", m.specificForce.x()},
          {"specific_force_y", m.specificForce.y()},
          {"specific_force_z", m.specificForce.z()},
          {"motion_axis_x", m.axis.x()},
          {"motion_axis_y", m.axis.y()},
          {"motion_axis_z", m.axis.z()},
          {"motion_amplitude", m.amplitude},
          {"motion_frequency", m.frequency},
          {"motion_rate", m.rate},
          {"motion_ramp_time", m.rampTime},
          {"motion_delta_v", m.deltaV},
          {"motion_duration", m.duration},
          {"motion_type", m.type}};
}

/// The tank's shape and size: a checkpoint of another tank does not continue on this one,
/// even where both give the same grid.
std::vector<CheckpointParameter> shapeParameters(const TankShape& shape) {
  return {{"tank_shape", shape.name()},
          {"tank_radius", shape.radius()},
          {"tank_cylinder_length", shape.cylinderLength()},
          {"tank_size_x", shape.boxSize().x()},
          {"tank_size_y", shape.boxSize().y()},
          {"tank_size_z", shape.boxSize().z()}};
}

/// Every parameter a checkpoint records.
std::vector<CheckpointParameter> checkpointParameters(const TankRunDeck& deck) {
  std::vector<CheckpointParameter> all = physicalParameters(deck);
  for (CheckpointParameter& p : shapeParameters(deck.shape)) all.push_back(std::move(p));
  return all;
}

/// Throws InputError unless the checkpoint was written for this deck's tank (collective;
/// a checkpoint that does not record the shape is taken as written for it).
void checkSameTank(const std::string& checkpoint, MPI_Comm comm, const TankShape& shape) {
  const std::vector<std::string> changes =
      changedParameters(checkpoint, comm, shapeParameters(shape), false);
  if (changes.empty()) return;
  std::string list;
  for (const std::string& c : changes) list += (list.empty() ? "" : "; ") + c;
  throw InputError(checkpoint + ": written for another tank (" + list +
                   "): a restart continues the tank of its checkpoint");
}

/// Times within this fraction of an output interval are the same output time (the
/// intervals' ends are sums of sub-steps, exact to round-off).
constexpr double intervalRoundOff = 1e-9;

/// A restarted run's history: the earlier run's rows up to the checkpoint's time, written
/// to a new file that replaces the old one once they are all on disk (a restart killed
/// before its first flush leaves the old history as it was), then this run's.
std::unique_ptr<TankHistory> continueHistory(const std::string& path, const TankRunDeck& deck,
                                             const TankFlowSolver& solver,
                                             const TankKinematics& start,
                                             const std::array<double, 2>& elevation,
                                             std::ostream& log) {
  const double tolerance = intervalRoundOff * deck.outputInterval;
  EarlierRows earlier;
  try {
    if (std::filesystem::exists(path)) {
      earlier = TankHistory::readEarlier(path, start.time + tolerance);
    }
  } catch (const std::exception& e) {
    log << "warning: " << path << " unreadable (" << e.what()
        << "); the history starts again at the checkpoint\n";
  }
  const std::string replacement = path + ".restart";
  auto history = std::make_unique<TankHistory>(replacement, deck, solver);
  const double last = history->replay(earlier);
  if (last < start.time - tolerance) {
    log << "warning: " << path << " held rows up to t = " << last
        << " s only; the rows up to the checkpoint's t = " << start.time
        << " s went with the run that wrote them\n";
    history->row(start, solver, 0.0, elevation);
  }
  history->flush();
  std::filesystem::rename(replacement, path);
  return history;
}

std::string checkFlow(const TankFlowSolver& s) {
  const TankIntegrals& q = s.integrals();
  if (!q.loads.force.allFinite() || !q.loads.moment.allFinite() ||
      !std::isfinite(q.kineticEnergy)) {
    return "the wall loads are no longer finite";
  }
  // The VOF sweeps are bounded for a Courant number up to 1/2 and meaningless beyond 1.
  if (s.statistics().maxCourant > 1.0) {
    return "the Courant number reached " + std::to_string(s.statistics().maxCourant);
  }
  return {};
}

}  // namespace

TankRunSummary runTank(const TankRunDeck& deck, MPI_Comm comm, const TankRunOptions& options) {
  std::ostream& log = options.log ? *options.log : std::cerr;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::string checkpoint = checkpointPath(options.outputDirectory);
  // Before the solver is built: a checkpoint of another grid or rank count is bad input.
  if (options.restart) {
    checkCheckpoint(checkpoint, comm, solverGrid(deck.shape, cfdSettings(deck.cfd)));
    checkSameTank(checkpoint, comm, deck.shape);
  }
  const TankKinematics start = tankMotion(deck.motion, 0.0);
  const FluidPair fluids{deck.liquid.density, deck.liquid.viscosity, deck.gas.density,
                         deck.gas.viscosity, deck.liquid.surfaceTension};
  InitialSurface surface = initialSurface(deck.cfd, deck.shape, start.specificForce);
  if (options.restart) surface.fieldsFrom = checkpoint;  // it holds a snapshot's fields
  TankFlowSolver solver(comm, deck.shape, fluids, deck.liquidMass / deck.liquid.density,
                        cfdSettings(deck.cfd), surface, 0.0);
  std::vector<double> snapshotTimes;
  if (options.restart) {
    snapshotTimes = solver.readCheckpoint(checkpoint);
  } else {
    try {
      solver.initialisePressure(start);
    } catch (const DivergenceError& e) {  // before any output: nothing to write yet
      throw DivergenceError(std::string("diverged in the pressure at rest at t = 0 s: ") +
                            e.what());
    }
  }
  const double startTime = solver.time();
  if (startTime > deck.endTime * (1.0 + 1e-12)) {
    std::ostringstream message;
    message << checkpoint << ": written at t = " << startTime
            << " s, past this deck's simulation.end_time = " << deck.endTime << " s";
    throw InputError(message.str());
  }
  const UniformGrid& g = solver.grid();
  TankRunSummary summary;
  summary.cells = g.cellCount();
  if (rank == 0) {
    std::filesystem::create_directories(options.outputDirectory);
    log << "slosh6 tank: " << deck.file << ": " << g.n[0] << "x" << g.n[1] << "x" << g.n[2]
        << " cells of " << g.h << " m on " << size << " rank(s) ("
        << solver.domain().ranksPerAxis()[0] << "x" << solver.domain().ranksPerAxis()[1] << "x"
        << solver.domain().ranksPerAxis()[2] << "); tank volume " << solver.discreteTankVolume()
        << " m^3 on the grid (" << deck.shape.volume() << " exact)\n";
    if (options.restart) {
      log << "restart from " << checkpoint << " at t = " << startTime << " s (step "
          << solver.totalSteps() << ")\n";
      for (const std::string& change :
           changedParameters(checkpoint, MPI_COMM_SELF, physicalParameters(deck))) {
        log << "warning: this deck changes what the checkpointed run had: " << change << "\n";
      }
      if (solver.preconditionerRebuildFactor() > 1.0) {
        log << "note: the pressure preconditioner is reused across steps (factor "
            << solver.preconditionerRebuildFactor()
            << ") and is not in the checkpoint: the restart sets it up anew, so its steps "
               "match the uninterrupted run's to the pressure tolerance, not bitwise\n";
      }
    }
  }
  const std::string historyPath = options.outputDirectory + "/tank.h5";
  const TankKinematics first = tankMotion(deck.motion, startTime);
  std::unique_ptr<TankHistory> history;
  const std::array<double, 2> startElevation = wallElevations(solver);  // collective
  if (rank == 0) {
    history = options.restart
                  ? continueHistory(historyPath, deck, solver, first, startElevation, log)
                  : std::make_unique<TankHistory>(historyPath, deck, solver);
    if (!options.restart) history->row(first, solver, 0.0, startElevation);
  }
  std::unique_ptr<FieldOutput> fields;
  if (deck.fieldInterval > 0.0) {
    fields = std::make_unique<FieldOutput>(solver.domain(), options.outputDirectory, snapshotTimes);
    if (!options.restart) fields->write(solver.fields(), 0.0);
  }
  const auto writeCheckpoint = [&] {
    if (history) history->flush();  // the history holds every row up to the checkpoint
    solver.writeCheckpoint(checkpoint, fields ? fields->times() : snapshotTimes,
                           checkpointParameters(deck));
  };
  // What a diverged run has, for the diagnosis: the history, and the fields as the last
  // snapshot (no checkpoint: the one before stays the state to restart from). Collective.
  const auto diverged = [&](const std::string& message, double time) {
    if (history) history->flush();
    const bool written = fields && !fields->times().empty() && fields->times().back() >= time;
    if (fields && !written) fields->write(solver.fields(), time);
    return DivergenceError(message + (fields ? " (its fields are the last snapshot in " +
                                                   options.outputDirectory + "/fields.xdmf)"
                                             : ""));
  };
  Progress progress(log, options.progressInPlace, deck.progressInterval, startTime, deck.endTime);
  const auto intervals =
      static_cast<long>(std::ceil(deck.endTime / deck.outputInterval - intervalRoundOff));
  const long fieldEvery = deck.fieldInterval > 0.0
                              ? std::max(1L, std::lround(deck.fieldInterval / deck.outputInterval))
                              : 0;
  // The intervals already done: those ending at or before the start (a restart's time).
  const long done =
      static_cast<long>(std::floor(startTime / deck.outputInterval + intervalRoundOff));
  double lastCheckpoint = MPI_Wtime();
  TankKinematics begin = first;
  for (long n = done + 1; n <= intervals; ++n) {
    const TankKinematics end = tankMotion(
        deck.motion, std::min(static_cast<double>(n) * deck.outputInterval, deck.endTime));
    const long stepsBefore = solver.statistics().steps;
    const long itsBefore = solver.statistics().poissonIterations;
    try {
      solver.advance(begin, end);
    } catch (const DivergenceError& e) {  // collective: every rank is here
      std::ostringstream where;
      where << std::setprecision(10) << "diverged in fluid step " << solver.totalSteps() + 1
            << " (from t = " << solver.time() << " s): " << e.what();
      throw diverged(where.str(), solver.time());
    }
    const long steps = solver.statistics().steps - stepsBefore;
    const double meanIts =
        steps > 0 ? static_cast<double>(solver.statistics().poissonIterations - itsBefore) /
                        static_cast<double>(steps)
                  : 0.0;
    const double outputStart = MPI_Wtime();
    const std::array<double, 2> elevation = wallElevations(solver);
    if (history) history->row(end, solver, meanIts, elevation);
    const bool snapshot = fieldEvery > 0 && n % fieldEvery == 0;
    if (snapshot) fields->write(solver.fields(), end.time);
    summary.outputSeconds += MPI_Wtime() - outputStart;
    const std::string why = checkFlow(solver);
    if (!why.empty()) {
      std::ostringstream where;
      where << std::setprecision(10) << "diverged at fluid step " << solver.totalSteps()
            << ", t = " << end.time << " s: " << why;
      throw diverged(where.str(), end.time);
    }
    if (rank == 0) progress.update(end.time);
    // One reduction for both decisions, so that every rank takes them alike.
    const bool due =
        deck.checkpointInterval > 0.0 && MPI_Wtime() - lastCheckpoint >= deck.checkpointInterval;
    std::array<int, 2> flags{options.stopRequested && options.stopRequested->load() ? 1 : 0,
                             due ? 1 : 0};
    MPI_Allreduce(MPI_IN_PLACE, flags.data(), 2, MPI_INT, MPI_MAX, comm);
    begin = end;
    if (flags[0] != 0 && n < intervals) {
      summary.stoppedBySignal = true;
      break;
    }
    if (flags[1] != 0 && n < intervals) {
      const double checkpointStart = MPI_Wtime();
      writeCheckpoint();
      summary.outputSeconds += MPI_Wtime() - checkpointStart;
      lastCheckpoint = MPI_Wtime();
    }
  }
  writeCheckpoint();
  if (rank == 0) {
    progress.update(solver.time(), true);
    progress.finish();
  }
  const SolverStatistics& st = solver.statistics();
  summary.statistics = st;
  summary.steps = st.steps;
  summary.endTime = solver.time();
  summary.wallSeconds = progress.elapsed();
  summary.cellStepsPerSecondPerCore = static_cast<double>(summary.cells) *
                                      static_cast<double>(summary.steps) /
                                      (summary.wallSeconds * size);
  summary.meanPoissonIterations =
      st.steps > 0 ? static_cast<double>(st.poissonIterations) / static_cast<double>(st.steps)
                   : 0.0;
  summary.poissonContraction =
      st.poissonReducingIterations > 0
          ? std::pow(10.0,
                     st.poissonLog10Reduction / static_cast<double>(st.poissonReducingIterations))
          : 0.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double localBytes = static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux: KiB
  double bytes = 0.0;
  MPI_Allreduce(&localBytes, &bytes, 1, MPI_DOUBLE, MPI_SUM, comm);
  summary.peakBytesPerCell = bytes / static_cast<double>(summary.cells);
  if (rank == 0)
    writeSummary(options.outputDirectory + "/summary.json", deck, solver, summary, size);
  return summary;
}

}  // namespace slosh6
