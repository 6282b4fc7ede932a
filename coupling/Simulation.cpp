#include "Simulation.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "FluidModelFactory.hpp"
#include "core/Errors.hpp"
#include "fsw/ReferenceFlightSoftware.hpp"
#include "output/HistoryWriter.hpp"
#include "output/Progress.hpp"

#ifndef SLOSH6_VERSION
#define SLOSH6_VERSION "unknown"
#endif

namespace slosh6 {

CompositeMassProperties compositeMassProperties(const VehicleFluidSystem& system, const VecX& x) {
  const DryBody& dry = system.dryBody();
  CompositeMassProperties c;
  c.mass = dry.mass;
  Vec3 first = dry.mass * dry.com;
  std::vector<LiquidState> liquids;
  for (std::size_t k = 0; k < system.tankCount(); ++k) {
    liquids.push_back(system.tank(k).model->liquidState(system.tankState(x, k)));
    const TankMount& m = system.tank(k).mount;
    c.mass += liquids.back().mass;
    first += liquids.back().mass * (m.origin + m.rotationBodyFromTank * liquids.back().com);
  }
  c.com = first / c.mass;
  c.inertia = dry.inertia + parallelAxis(dry.mass, dry.com - c.com);
  for (std::size_t k = 0; k < system.tankCount(); ++k) {
    const TankMount& m = system.tank(k).mount;
    const LiquidState& l = liquids[k];
    const Mat3& r = m.rotationBodyFromTank;
    const Mat3 aboutOwnCom = l.inertiaAboutOrigin - parallelAxis(l.mass, l.com);
    c.inertia +=
        r * aboutOwnCom * r.transpose() + parallelAxis(l.mass, m.origin + r * l.com - c.com);
  }
  return c;
}

namespace {

/// Tank kinematics at the start from the initial state alone: before any thrust the
/// vehicle falls freely, so the specific force is the centripetal part of the body rate.
TankKinematics startKinematics(const Deck& deck, const TankMount& mount) {
  const Vec3 w = deck.initial.omega;
  const Vec3 s = mount.origin - deck.dry.com;
  const Mat3 rTB = mount.rotationBodyFromTank.transpose();
  return {deck.startTime, rTB * w.cross(w.cross(s)), rTB * w, Vec3::Zero()};
}

std::vector<Tank> buildTanks(const Deck& deck) {
  std::vector<Tank> tanks;
  for (const TankDeck& t : deck.tanks) {
    tanks.push_back({t.mount, makeFluidModel(t, startKinematics(deck, t.mount))});
  }
  return tanks;
}

FlightSoftwareConfig fswConfig(const Deck& deck, const CompositeMassProperties& mass) {
  FlightSoftwareConfig c;
  c.dt = deck.dt;
  c.com = mass.com;
  c.inertia = mass.inertia;
  for (const ThrustSource& s : deck.thrusters) {
    c.thrusters.push_back({s.name, s.position, s.direction, s.thrust});
  }
  c.acsThrusters = deck.fsw.acsThrusters;
  c.engineCount = deck.engines.size();
  c.gains = deck.fsw.gains;
  c.estimatorGain = deck.fsw.estimatorGain;
  c.timeline = deck.fsw.timeline;
  return c;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

}  // namespace

Simulation::Simulation(const Deck& deck) : deck_(deck) {
  system_ = std::make_unique<VehicleFluidSystem>(deck_.dry, buildTanks(deck_), deck_.gravity);
  propulsion_ = std::make_unique<Propulsion>(deck_.thrusters, deck_.engines, deck_.dry.com,
                                             deck_.tanks.size());
  const VecX x0 = system_->initialState(deck_.initial);
  if (deck_.fsw.com && deck_.fsw.inertia) {
    fswMass_ = {0.0, *deck_.fsw.com, *deck_.fsw.inertia};
    fswMassSource_ = "deck (fsw.mass_properties)";
  } else {
    fswMass_ = compositeMassProperties(*system_, x0);
    fswMassSource_ = "composite vehicle with frozen liquid at start";
  }
  try {
    fsw_ = std::make_unique<ReferenceFlightSoftware>(fswConfig(deck_, fswMass_));
  } catch (const std::invalid_argument& e) {
    throw InputError(deck_.fsw.acsLocation.describe() + ": " + e.what());
  }
}

Simulation::~Simulation() = default;

std::string Simulation::label() const {
  if (!deck_.output.label.empty()) return deck_.output.label;
  std::vector<std::string> kinds;
  for (std::size_t k = 0; k < system_->tankCount(); ++k) {
    const std::string kind = system_->tank(k).model->kind();
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) kinds.push_back(kind);
  }
  return kinds.empty() ? "no tanks" : join(kinds);
}

// ---- history recording ------------------------------------------------------------------

/// Declares the history layout and writes one row per output time.
class Simulation::Recorder {
 public:
  Recorder(HistoryWriter& w, const Simulation& sim) : w_(w) {
    const VehicleFluidSystem& sys = *sim.system_;
    const std::size_t nt = sim.deck_.thrusters.size(), ne = sim.deck_.engines.size();
    std::vector<std::string> thrusterNames, engineNames;
    for (const ThrustSource& s : sim.deck_.thrusters) thrusterNames.push_back(s.name);
    for (const ThrustSource& s : sim.deck_.engines) engineNames.push_back(s.name);
    time_ = w.addSeries("/history/time", 0, "s");
    position_ = w.addSeries("/history/position", 3, "m", "x,y,z");
    velocity_ = w.addSeries("/history/velocity", 3, "m/s", "x,y,z");
    quaternion_ = w.addSeries("/history/quaternion", 4, "1", "w,x,y,z");
    omega_ = w.addSeries("/history/omega_body", 3, "rad/s", "roll,pitch,yaw");
    omegaDot_ = w.addSeries("/history/omega_dot_body", 3, "rad/s^2", "x,y,z");
    error_ = w.addSeries("/history/attitude_error", 3, "rad", "x,y,z");
    errorEstimated_ = w.addSeries("/history/attitude_error_estimated", 3, "rad", "x,y,z");
    refQuaternion_ = w.addSeries("/history/reference_quaternion", 4, "1", "w,x,y,z");
    refRate_ = w.addSeries("/history/reference_rate", 3, "rad/s", "x,y,z");
    segment_ = w.addSeries("/history/segment", 0, "1");
    if (nt > 0) {
      thrusterOn_ = w.addSeries("/history/thruster_on", nt, "1", join(thrusterNames));
      byThruster_ =
          w.addSeries("/history/acs_propellant_by_thruster", nt, "kg", join(thrusterNames));
    }
    if (ne > 0) engineOn_ = w.addSeries("/history/engine_on", ne, "1", join(engineNames));
    acsUsed_ = w.addSeries("/history/acs_propellant_used", 0, "kg");
    totalMass_ = w.addSeries("/history/total_mass", 0, "kg");
    com_ = w.addSeries("/history/composite_com", 3, "m", "x,y,z");
    momentum_ = w.addSeries("/history/linear_momentum_inertial", 3, "N s", "x,y,z");
    angular_ = w.addSeries("/history/angular_momentum_inertial", 3, "N m s", "x,y,z");
    kinetic_ = w.addSeries("/history/kinetic_energy", 0, "J");
    potential_ = w.addSeries("/history/potential_energy", 0, "J");
    work_ = w.addSeries("/history/external_work", 0, "J");
    angularImpulse_ = w.addSeries("/history/external_angular_impulse", 3, "N m s", "x,y,z");
    for (std::size_t k = 0; k < sys.tankCount(); ++k) {
      const Tank& t = sys.tank(k);
      const std::string g = "/tanks/" + t.mount.name + "/";
      TankSeries s;
      s.force = w.addSeries(g + "force", 3, "N", "x,y,z");
      s.moment = w.addSeries(g + "moment", 3, "N m", "x,y,z");
      s.com = w.addSeries(g + "liquid_com", 3, "m", "x,y,z");
      s.mass = w.addSeries(g + "liquid_mass", 0, "kg");
      s.specificForce = w.addSeries(g + "specific_force", 3, "m/s^2", "x,y,z");
      const std::size_t n = t.model->stateSize();
      if (n > 0) s.state = w.addSeries(g + "state", n, "SI", join(t.model->stateNames()));
      s.stateSize = n;
      tanks_.push_back(s);
    }
  }

  void row(double t, const VecX& x, const SystemDiagnostics& d, const ActuatorCommand& cmd,
           const FlightSoftwareTelemetry& fsw, double dt, double acsUsed,
           const std::vector<double>& byThruster, const VehicleFluidSystem& sys) {
    const RigidBodyState b = VehicleFluidSystem::rigidBody(x);
    w_.set(time_, t);
    vec(position_, b.position);
    vec(velocity_, b.velocity);
    const Vec4 q = toScalarFirst(b.attitude);
    w_.set(quaternion_, std::span<const double>(q.data(), 4));
    vec(omega_, b.omega);
    vec(omegaDot_, d.accelerations.angular);
    vec(error_, attitudeError(fsw.referenceAttitude, b.attitude));
    vec(errorEstimated_, fsw.estimatedAttitudeError);
    const Vec4 qr = toScalarFirst(fsw.referenceAttitude);
    w_.set(refQuaternion_, std::span<const double>(qr.data(), 4));
    vec(refRate_, fsw.referenceRate);
    w_.set(segment_, static_cast<double>(fsw.segment));
    if (!cmd.thrusterOnTime.empty()) {
      std::vector<double> on(cmd.thrusterOnTime.size());
      for (std::size_t i = 0; i < on.size(); ++i) on[i] = cmd.thrusterOnTime[i] / dt;
      w_.set(thrusterOn_, on);
      w_.set(byThruster_, byThruster);
    }
    if (!cmd.engineOn.empty()) {
      std::vector<double> on(cmd.engineOn.begin(), cmd.engineOn.end());
      w_.set(engineOn_, on);
    }
    w_.set(acsUsed_, acsUsed);
    w_.set(totalMass_, d.totalMass);
    vec(com_, d.compositeComBody);
    vec(momentum_, d.linearMomentum);
    vec(angular_, d.angularMomentum);
    w_.set(kinetic_, d.kineticEnergy);
    w_.set(potential_, d.potentialEnergy);
    w_.set(work_, d.externalWork);
    vec(angularImpulse_, d.externalAngularImpulse);
    for (std::size_t k = 0; k < tanks_.size(); ++k) {
      const TankSeries& s = tanks_[k];
      const TankReport& r = d.tanks[k];
      vec(s.force, r.loadsBody.force);
      vec(s.moment, r.loadsBody.moment);
      vec(s.com, r.liquidComBody);
      w_.set(s.mass, r.liquid.mass);
      vec(s.specificForce, r.kinematics.specificForce);
      if (s.stateSize > 0) w_.set(s.state, sys.tankState(x, k));
    }
    w_.endRow();
  }

 private:
  struct TankSeries {
    std::size_t force = 0, moment = 0, com = 0, mass = 0, specificForce = 0, state = 0;
    std::size_t stateSize = 0;
  };
  void vec(std::size_t series, const Vec3& v) {
    w_.set(series, std::span<const double>(v.data(), 3));
  }

  HistoryWriter& w_;
  std::size_t time_ = 0, position_ = 0, velocity_ = 0, quaternion_ = 0, omega_ = 0, omegaDot_ = 0;
  std::size_t error_ = 0, errorEstimated_ = 0, refQuaternion_ = 0, refRate_ = 0, segment_ = 0;
  std::size_t thrusterOn_ = 0, byThruster_ = 0, engineOn_ = 0, acsUsed_ = 0, totalMass_ = 0;
  std::size_t com_ = 0, momentum_ = 0, angular_ = 0, kinetic_ = 0, potential_ = 0, work_ = 0;
  std::size_t angularImpulse_ = 0;
  std::vector<TankSeries> tanks_;
};

// ---- the loop ------------------------------------------------------------------------------

void Simulation::checkState(std::int64_t step, double t, const VecX& x) const {
  std::ostringstream where;
  where << "diverged at step " << step << ", t = " << t << " s: ";
  if (!x.allFinite()) throw DivergenceError(where.str() + "the state is no longer finite");
  const double rate = x.segment<3>(VehicleFluidSystem::omega).norm();
  if (rate > deck_.maxBodyRate) {
    throw DivergenceError(where.str() + "body rate " + std::to_string(rate) +
                          " rad/s exceeds simulation.max_body_rate = " +
                          std::to_string(deck_.maxBodyRate) + " rad/s");
  }
  for (std::size_t k = 0; k < system_->tankCount(); ++k) {
    const std::string why = system_->tank(k).model->checkState(system_->tankState(x, k));
    if (!why.empty()) {
      throw DivergenceError(where.str() + "tank " + system_->tank(k).mount.name + ": " + why);
    }
  }
}

RunSummary Simulation::run(const RunOptions& options) {
  std::ostream& log = options.log ? *options.log : std::cerr;
  std::filesystem::create_directories(options.outputDirectory);
  RunSummary summary;
  summary.historyPath = (std::filesystem::path(options.outputDirectory) / "history.h5").string();
  HistoryWriter writer(summary.historyPath, deck_.output.flushInterval);
  writer.setRootAttribute("deck", deck_.resolvedYaml);
  writer.setRootAttribute("deck_file", deck_.file);
  writer.setRootAttribute("label", label());
  std::vector<std::string> models;
  for (std::size_t k = 0; k < system_->tankCount(); ++k) {
    models.push_back(system_->tank(k).mount.name + "=" + system_->tank(k).model->kind());
  }
  writer.setRootAttribute("fluid_models", join(models));
  writer.setRootAttribute("slosh6_version", SLOSH6_VERSION);
  Recorder recorder(writer, *this);

  for (std::size_t k = 0; k < system_->tankCount(); ++k) {
    for (const std::string& w : system_->tank(k).model->warnings()) {
      log << "warning: tank " << system_->tank(k).mount.name << ": " << w << "\n";
    }
  }
  const double dt = deck_.dt;
  const std::int64_t steps = deck_.steps();
  SensorSuite sensors(deck_.gyro, deck_.attitude, dt, deck_.seed);
  VecX x = system_->initialState(deck_.initial);
  double acsUsed = 0.0;
  std::vector<double> byThruster(deck_.thrusters.size(), 0.0);
  std::vector<std::string> motionWarnings(system_->tankCount());
  Progress progress(log, options.progressInPlace, deck_.output.progressInterval, deck_.startTime,
                    deck_.stopTime());

  for (std::int64_t n = 0;; ++n) {
    const double t = deck_.startTime + static_cast<double>(n) * dt;
    const RigidBodyState truth = VehicleFluidSystem::rigidBody(x);
    const ActuatorCommand cmd = fsw_->step(sensors.measure(n, t, truth.attitude, truth.omega));
    const PropulsionStep prop = propulsion_->apply(cmd, dt);
    const bool last = n == steps;
    if (options.observer) {
      options.observer({n, t, &x, &cmd, &prop, fsw_->telemetry(), acsUsed});
    }
    bool diverged = false;
    std::string why;
    try {
      checkState(n, t, x);
    } catch (const DivergenceError& e) {
      diverged = true;
      why = e.what();
    }
    if (n % deck_.output.everySteps == 0 || last || diverged) {
      const SystemDiagnostics d = system_->diagnostics(t, x, prop.loads);
      recorder.row(t, x, d, cmd, fsw_->telemetry(), dt, acsUsed, byThruster, *system_);
      for (std::size_t k = 0; k < system_->tankCount(); ++k) {
        const std::string w = system_->tank(k).model->motionWarning(d.tanks[k].kinematics);
        if (w.empty() == motionWarnings[k].empty()) continue;
        progress.finish();
        log << "warning: t = " << t << " s: tank " << system_->tank(k).mount.name << ": "
            << (w.empty() ? "back within the model's validity" : w) << "\n";
        motionWarnings[k] = w;
      }
    }
    if (diverged) {
      writer.flush();
      progress.finish();
      throw DivergenceError(why + " (history written to " + summary.historyPath + ")");
    }
    if (last || (options.stopRequested && options.stopRequested->load())) {
      summary.steps = n;
      summary.endTime = t;
      summary.stoppedBySignal = !last;
      break;
    }
    try {
      system_->step(t, dt, x, prop.loads);  // a CFD tank's flow can diverge inside it
    } catch (const DivergenceError& e) {
      writer.flush();
      progress.finish();
      std::ostringstream where;
      // Step n + 1 goes from t_n to t_{n+1}, as checkState's "at step n" is the state at t_n.
      where << std::setprecision(10) << "diverged in step " << n + 1 << " (from t = " << t
            << " s): " << e.what() << " (history written to " << summary.historyPath << ")";
      throw DivergenceError(where.str());
    }
    for (std::size_t k = 0; k < system_->tankCount(); ++k) {
      if (prop.tankDraw[k] == 0.0) continue;
      FluidModel& model = system_->model(k);
      const double left = model.liquidMass() - prop.tankDraw[k];
      if (!(left > 0.0)) {
        writer.flush();
        throw DivergenceError("stopped at step " + std::to_string(n) + ", t = " +
                              std::to_string(t) + " s: tank " + system_->tank(k).mount.name +
                              " ran dry (history written to " + summary.historyPath + ")");
      }
      model.setLiquidMass(left);
    }
    for (std::size_t i = 0; i < byThruster.size(); ++i) {
      byThruster[i] += prop.thrusterPropellant[i];
      acsUsed += prop.thrusterPropellant[i];
    }
    progress.update(t + dt);
  }
  writer.flush();
  progress.update(summary.endTime, true);
  progress.finish();
  summary.wallSeconds = progress.elapsed();
  return summary;
}

}  // namespace slosh6
