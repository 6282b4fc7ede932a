#include "VehicleFluidSystem.hpp"

#include <stdexcept>
#include <string>

#include "core/Errors.hpp"

namespace slosh6 {

struct VehicleFluidSystem::Stage {
  RigidBodyState body;
  Mat3 rotation;  ///< R_NB
  Vec3 gravityBody;
  std::vector<AffineWallLoads> loads;
  DryBodyAccelerations acc;
  std::vector<TankKinematics> kinematics;
  std::vector<LiquidState> liquid;
  double totalMass = 0.0;
  Vec3 momentum = Vec3::Zero();      ///< N
  Vec3 compositeCom = Vec3::Zero();  ///< inertial position
};

namespace {

/// Wall loads of contents moving rigidly with the tank (mass m, centre c, inertia J about
/// the origin): F = -m (f + omegaDot x c + omega x (omega x c)),
/// M = -(c x m f + J omegaDot + omega x J omega).
AffineWallLoads rigidContents(const LiquidState& s, const Vec3& w) {
  AffineWallLoads l;
  const Mat3 cx = skew(s.com);
  l.force0 = -s.mass * w.cross(w.cross(s.com));
  l.forcePerSpecificForce = -s.mass * Mat3::Identity();
  l.forcePerOmegaDot = s.mass * cx;
  l.moment0 = -w.cross(s.inertiaAboutOrigin * w);
  l.momentPerSpecificForce = -s.mass * cx;
  l.momentPerOmegaDot = -s.inertiaAboutOrigin;
  return l;
}

}  // namespace

VehicleFluidSystem::VehicleFluidSystem(DryBody dry, std::vector<Tank> tanks,
                                       const Vec3& gravityInertial)
    : dry_(std::move(dry)), tanks_(std::move(tanks)), gravity_(gravityInertial) {
  for (const Tank& t : tanks_) {
    if (!t.model) throw std::invalid_argument("tank " + t.mount.name + " has no fluid model");
    mounts_.push_back(t.mount);
    hasIntervalModels_ = hasIntervalModels_ || t.model->advancesOverIntervals();
    offsets_.push_back(size_);
    size_ += t.model->stateSize();
  }
}

VecX VehicleFluidSystem::initialState(const RigidBodyState& body) const {
  VecX x = VecX::Zero(static_cast<Eigen::Index>(size_));
  x.segment<3>(position) = body.position;
  x.segment<3>(velocity) = body.velocity;
  x.segment<4>(attitude) = toScalarFirst(body.attitude.normalized());
  x.segment<3>(omega) = body.omega;
  for (std::size_t k = 0; k < tanks_.size(); ++k) {
    const std::size_t n = tanks_[k].model->stateSize();
    tanks_[k].model->initialState(std::span<double>(x.data() + offsets_[k], n));
  }
  return x;
}

RigidBodyState VehicleFluidSystem::rigidBody(const VecX& x) {
  RigidBodyState s;
  s.position = x.segment<3>(position);
  s.velocity = x.segment<3>(velocity);
  s.attitude = fromScalarFirst(x.segment<4>(attitude)).normalized();
  s.omega = x.segment<3>(omega);
  return s;
}

std::span<const double> VehicleFluidSystem::tankState(const VecX& x, std::size_t k) const {
  return {x.data() + offsets_[k], tanks_[k].model->stateSize()};
}

VehicleFluidSystem::Stage VehicleFluidSystem::evaluate(double t, const VecX& x,
                                                       const ExternalLoads& loads,
                                                       bool freezeIntervalModels) const {
  Stage s;
  s.body = rigidBody(x);
  s.rotation = dcmBodyToInertial(s.body.attitude);
  s.gravityBody = s.rotation.transpose() * gravity_;
  const Vec3& w = s.body.omega;
  for (std::size_t k = 0; k < tanks_.size(); ++k) {
    const TankMotion motion{t, mounts_[k].rotationBodyFromTank.transpose() * w};
    const FluidModel& m = *tanks_[k].model;
    s.loads.push_back(freezeIntervalModels && m.advancesOverIntervals()
                          ? rigidContents(m.liquidState(tankState(x, k)), motion.omega)
                          : m.wallLoads(motion, tankState(x, k)));
  }
  s.acc = solveDryBodyAccelerations(dry_, mounts_, s.loads, w, loads, s.gravityBody);

  s.totalMass = dry_.mass;
  s.momentum = dry_.mass * s.body.velocity;
  Vec3 firstMoment = dry_.mass * s.body.position;
  for (std::size_t k = 0; k < tanks_.size(); ++k) {
    const TankMount& mount = mounts_[k];
    s.kinematics.push_back(tankKinematics(t, mount, dry_, w, s.acc, s.gravityBody));
    s.liquid.push_back(tanks_[k].model->liquidState(tankState(x, k)));
    const LiquidState& liq = s.liquid.back();
    const Mat3 rNT = s.rotation * mount.rotationBodyFromTank;
    const Vec3 sk = mount.origin - dry_.com;
    const Vec3 originVelocity = s.body.velocity + s.rotation * w.cross(sk);
    const Vec3 omegaT = s.kinematics.back().omega;
    s.totalMass += liq.mass;
    s.momentum +=
        liq.mass * originVelocity + rNT * (liq.mass * omegaT.cross(liq.com) + liq.relativeMomentum);
    firstMoment += liq.mass * (s.body.position + s.rotation * sk + rNT * liq.com);
  }
  s.compositeCom = firstMoment / s.totalMass;
  return s;
}

void VehicleFluidSystem::derivative(double t, const VecX& x, const ExternalLoads& loads,
                                    VecX& dxdt) const {
  const Stage s = evaluate(t, x, loads);
  dxdt.setZero(x.size());
  dxdt.segment<3>(position) = s.body.velocity;
  dxdt.segment<3>(velocity) = s.rotation * s.acc.linear;
  dxdt.segment<4>(attitude) = quaternionRate(s.body.attitude, s.body.omega);
  dxdt.segment<3>(omega) = s.acc.angular;

  const Vec3 forceN = s.rotation * loads.force;
  dxdt[work] = loads.force.dot(s.rotation.transpose() * s.body.velocity) +
               s.body.omega.dot(loads.moment) + gravity_.dot(s.momentum);
  dxdt.segment<3>(impulse) = forceN + s.totalMass * gravity_;
  dxdt.segment<3>(angularImpulse) = s.body.position.cross(forceN) + s.rotation * loads.moment +
                                    s.totalMass * s.compositeCom.cross(gravity_);

  for (std::size_t k = 0; k < tanks_.size(); ++k) {
    const std::size_t n = tanks_[k].model->stateSize();
    if (n == 0) continue;
    tanks_[k].model->stateDerivative(s.kinematics[k], tankState(x, k),
                                     std::span<double>(dxdt.data() + offsets_[k], n));
  }
}

std::vector<TankKinematics> VehicleFluidSystem::frozenKinematics(double t, const VecX& x,
                                                                 const ExternalLoads& loads) const {
  return evaluate(t, x, loads, true).kinematics;
}

void VehicleFluidSystem::advanceIntervalModels(const std::vector<TankKinematics>& begin,
                                               const std::vector<TankKinematics>& end) {
  for (std::size_t k = 0; k < tanks_.size(); ++k) {
    if (!tanks_[k].model->advancesOverIntervals()) continue;
    try {
      tanks_[k].model->advance(begin[k], end[k]);
    } catch (const DivergenceError& e) {
      throw DivergenceError("tank " + tanks_[k].mount.name + ": " + e.what());
    }
  }
}

void VehicleFluidSystem::step(double t, double dt, VecX& x, const ExternalLoads& loads) {
  VecX k1, k2, k3, k4;
  const double half = t + 0.5 * dt;
  std::vector<TankKinematics> before;
  if (hasIntervalModels_) before = frozenKinematics(t, x, loads);
  derivative(t, x, loads, k1);
  const VecX x2 = x + 0.5 * dt * k1;
  if (hasIntervalModels_) {
    const std::vector<TankKinematics> after = frozenKinematics(half, x2, loads);
    advanceIntervalModels(before, after);
  }
  derivative(half, x2, loads, k2);
  const VecX x3 = x + 0.5 * dt * k2;
  derivative(half, x3, loads, k3);
  const VecX x4 = x + dt * k3;
  if (hasIntervalModels_) {
    advanceIntervalModels(frozenKinematics(half, x3, loads), frozenKinematics(t + dt, x4, loads));
  }
  derivative(t + dt, x4, loads, k4);
  x += (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  x.segment<4>(attitude).normalize();
}

SystemDiagnostics VehicleFluidSystem::diagnostics(double t, const VecX& x,
                                                  const ExternalLoads& loads) const {
  const Stage s = evaluate(t, x, loads);
  const Vec3& w = s.body.omega;
  const Vec3& v = s.body.velocity;
  SystemDiagnostics d;
  d.accelerations = s.acc;
  d.totalMass = s.totalMass;
  d.linearMomentum = s.momentum;
  d.kineticEnergy = 0.5 * dry_.mass * v.squaredNorm() + 0.5 * w.dot(dry_.inertia * w);
  d.angularMomentum = s.body.position.cross(dry_.mass * v) + s.rotation * (dry_.inertia * w);
  d.externalWork = x[work];
  d.externalImpulse = x.segment<3>(impulse);
  d.externalAngularImpulse = x.segment<3>(angularImpulse);
  Vec3 comBody = dry_.mass * dry_.com;
  for (std::size_t k = 0; k < tanks_.size(); ++k) {
    const TankMount& mount = mounts_[k];
    const LiquidState& liq = s.liquid[k];
    const TankKinematics& kin = s.kinematics[k];
    const Mat3& rBT = mount.rotationBodyFromTank;
    const Mat3 rNT = s.rotation * rBT;
    const Vec3 sk = mount.origin - dry_.com;
    const Vec3 originN = s.body.position + s.rotation * sk;
    const Vec3 originVelocityN = v + s.rotation * w.cross(sk);
    const Vec3 originVelocityT = rNT.transpose() * originVelocityN;
    const Vec3 wT = kin.omega;
    const Vec3 momentumT =
        liq.mass * originVelocityT + liq.mass * wT.cross(liq.com) + liq.relativeMomentum;
    d.kineticEnergy += 0.5 * liq.mass * originVelocityT.squaredNorm() +
                       originVelocityT.dot(liq.mass * wT.cross(liq.com) + liq.relativeMomentum) +
                       0.5 * wT.dot(liq.inertiaAboutOrigin * wT) +
                       wT.dot(liq.relativeAngularMomentum) + liq.relativeKineticEnergy;
    d.angularMomentum += originN.cross(rNT * momentumT) +
                         rNT * (liq.mass * liq.com.cross(originVelocityT) +
                                liq.inertiaAboutOrigin * wT + liq.relativeAngularMomentum);
    d.potentialEnergy += liq.potentialEnergy;

    const WallLoads l = s.loads[k].evaluate(kin.specificForce, kin.omegaDot);
    TankReport report;
    report.loadsBody = {rBT * l.force, rBT * l.moment};
    report.kinematics = kin;
    report.liquid = liq;
    report.liquidComBody = mount.origin + rBT * liq.com;
    comBody += liq.mass * report.liquidComBody;
    d.tanks.push_back(report);
  }
  d.compositeComBody = comBody / s.totalMass;
  return d;
}

}  // namespace slosh6
