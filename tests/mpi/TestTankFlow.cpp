// Tank CFD solver: balanced-force hydrostatics, volume conservation, capillary pressure,
// wall loads against the momentum balance, and independence of the rank count.
// Run by ctest on 1 and 2 ranks (label mpi) and, for the validation cases, on 2 ranks
// (label validation, gtest filter Validation*).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "TankFlowSolver.hpp"
#include "core/Constants.hpp"

namespace slosh6 {
namespace {

const FluidPair waterAir{1000.0, 1e-3, 1.0, 1.8e-5, 0.07};

TankKinematics still(const Vec3& f, double t) {
  return {t, f, Vec3::Zero(), Vec3::Zero()};
}

/// Advance in output intervals of `interval` to `end`, calling `each` after every one.
void run(TankFlowSolver& s, const std::function<TankKinematics(double)>& motion, double end,
         double interval, const std::function<void(const TankFlowSolver&)>& each = {}) {
  TankKinematics begin = motion(s.time());
  s.initialisePressure(begin);
  while (s.time() < end - 1e-12) {
    const TankKinematics next = motion(std::min(s.time() + interval, end));
    s.advance(begin, next);
    if (each) each(s);
    begin = next;
  }
}

/// The 1.0 x 0.5 x 1.0 m box at 16 cells per metre, half full, its surface released from
/// a 0.02 m first-mode cosine and shaken along x (0.5 m/s^2 at 4 rad/s) under 1 g.
struct ShakenBox {
  CfdSettings settings;
  InitialSurface surface;
  ShakenBox() {
    settings.cellSize = 1.0 / 16.0;
    settings.maxTimeStep = 0.005;
    surface.specificForce = Vec3(0.0, 0.0, 9.81);
    surface.perturbation = 0.02;
    surface.xMin = -0.5;
    surface.xLength = 1.0;
  }
  [[nodiscard]] TankFlowSolver solver(MPI_Comm comm) const {
    return TankFlowSolver(comm, TankShape::box(Vec3(1.0, 0.5, 1.0)), waterAir, 0.25, settings,
                          surface, 0.0);
  }
  static TankKinematics motion(double t) {
    return still(Vec3(0.5 * std::sin(4.0 * t), 0.0, 9.81), t);
  }
};

double maxSpeed(const TankFlowSolver& s) {
  double local = 0.0;
  for (const GhostedField& u : s.fields().u) {
    const Array3<const double> v = u.view();
    forEachCell(s.domain().owned(),
                [&](int i, int j, int k) { local = std::max(local, std::abs(v(i, j, k))); });
  }
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, s.domain().comm());
  return global;
}

// A box with the interface on a grid plane and the specific force along a grid axis is
// an exactly representable rest state: the discrete pressure gradient balances the body
// force face by face, so the velocities stay at the level the pressure solve leaves
// (relative tolerance 1e-12, a few 1e-10 m/s after 20 steps with the multigrid-CG
// error amplification; bound 1e-9), the wall force is -m f and the
// moment about the tank centre is c x F (to the same tolerance, 1e-8 with margin).
TEST(TankFlow, HydrostaticBoxIsBalancedExactly) {
  CfdSettings cfg;
  cfg.cellSize = 1.0 / 16.0;
  cfg.maxTimeStep = 0.01;
  cfg.pressureTolerance = 1e-12;
  cfg.contactAngle = 0.5 * constants::pi;  // the flat surface is the equilibrium
  const Vec3 f(0.0, 0.0, 9.81);
  InitialSurface flat;
  flat.specificForce = f;
  // 0.5 m of water: exactly 8 cells deep.
  TankFlowSolver s(MPI_COMM_WORLD, TankShape::box(Vec3(1.0, 0.5, 1.0)), waterAir, 0.25, cfg, flat,
                   0.0);
  run(
      s, [&](double t) { return still(f, t); }, 0.2, 0.05);
  EXPECT_LT(maxSpeed(s), 1e-9);
  const TankIntegrals& q = s.integrals();
  const Vec3 expected = -q.contents.mass * f;
  EXPECT_LT((q.loads.force - expected).norm(), 1e-8 * expected.norm());
  EXPECT_LT((q.loads.moment - q.contents.com.cross(q.loads.force)).norm(), 1e-8 * expected.norm());
  EXPECT_NEAR(q.liquidVolume, 0.25, 1e-12);
}

// Curved walls cut cells: the rest state is no longer a discrete gradient everywhere, so
// small spurious currents appear at the walls and decay; the wall force stays -m f to
// the quadrature of the cut cells (per-cell Gauss theorem: exact for one fluid; the
// interface row adds the mixture-density mismatch of its cut cells).
TEST(TankFlow, HydrostaticCapsuleStaysNearRest) {
  CfdSettings cfg;
  cfg.cellSize = 0.05;
  cfg.maxTimeStep = 0.01;
  cfg.contactAngle = 0.5 * constants::pi;  // the flat surface is the equilibrium
  const Vec3 f(0.0, 0.0, 2.0);
  InitialSurface flat;
  flat.specificForce = f;
  const TankShape shape = TankShape::capsule(0.3, 0.3);
  TankFlowSolver s(MPI_COMM_WORLD, shape, waterAir, 0.5 * shape.volume(), cfg, flat, 0.0);
  run(
      s, [&](double t) { return still(f, t); }, 0.5, 0.05);
  const TankIntegrals& q = s.integrals();
  const Vec3 expected = -q.contents.mass * f;
  // Spurious currents below 1 mm/s after 0.5 s (against sqrt(f h) = 0.3 m/s, the speed
  // a cell-sized hydrostatic imbalance would drive).
  EXPECT_LT(maxSpeed(s), 1e-3);
  EXPECT_LT((q.loads.force - expected).norm(), 1e-3 * expected.norm());
}

// Geometric VOF with the compression terms taken back out: the liquid volume changes only
// by the telescoping face fluxes, i.e. by round-off (1e-16 per cell-step, summed over
// ~1e3 interface cells and 1000 steps: < 1e-10).
TEST(TankFlow, LiquidVolumeConservedUnderVigorousSloshing) {
  CfdSettings cfg;
  cfg.cellSize = 0.1;
  cfg.maxTimeStep = 0.004;
  InitialSurface flat;
  flat.specificForce = Vec3(0.0, 0.0, 9.81);
  flat.perturbation = 0.15;
  flat.xMin = -0.5;
  flat.xLength = 1.0;
  TankFlowSolver s(MPI_COMM_WORLD, TankShape::box(Vec3(1.0, 0.5, 1.0)), waterAir, 0.25, cfg, flat,
                   0.0);
  const double v0 = s.integrals().liquidVolume;
  // Lateral shaking near resonance on top of the released first mode.
  const auto motion = [](double t) { return still(Vec3(3.0 * std::sin(5.3 * t), 0.0, 9.81), t); };
  run(s, motion, 4.0, 0.1);
  EXPECT_GE(s.statistics().steps, 1000);
  EXPECT_LT(std::abs(s.integrals().liquidVolume - v0), 1e-10 * v0);
  EXPECT_GT(s.integrals().kineticEnergy, 1.0);  // it did slosh vigorously
}

// The same sloshing case on all ranks and on rank 0 alone: domain decomposition changes
// only the summation order of the Krylov solver's reductions, so the wall loads agree to
// what the pressure tolerance (1e-7) lets through, measured ~5e-10 after 50 steps; the
// bound 1e-8 is the requirement. The default contact angle (0 degrees) makes the wall
// wetting exchange the contact planes between the ranks too.
TEST(TankFlow, WallLoadsIndependentOfRankCount) {
  int size = 1, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (size < 2) GTEST_SKIP() << "needs 2 ranks";
  const ShakenBox box;
  const auto loads = [&](MPI_Comm comm) {
    TankFlowSolver s = box.solver(comm);
    run(s, ShakenBox::motion, 0.25, 0.05);
    return s.integrals().loads;
  };
  const WallLoads parallel = loads(MPI_COMM_WORLD);
  double difference = 0.0;
  if (rank == 0) {
    const WallLoads serial = loads(MPI_COMM_SELF);
    difference = std::max((parallel.force - serial.force).norm() / serial.force.norm(),
                          (parallel.moment - serial.moment).norm() / serial.moment.norm());
  }
  MPI_Bcast(&difference, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_LT(difference, 1e-8);
}

// save() then restore() puts the solver back where it was (the implicit coupling's
// iterations redo an interval from the saved state): the time and the step count (the VOF
// sweeps' order follows its parity) exactly, the liquid volume to round-off, and the
// interval redone gives the same wall loads to what the pressure tolerance (1e-7) lets
// through: the restore drops the pressure extrapolation's history, so the first redone
// solves start from another guess (measured 8e-13 relative in the force, 3e-12 in the
// moment after 20 steps, on 1 and 2 ranks; bound 1e-8 as for the rank count). A state
// left out shows far above it: restored with the other sweep order the moment differs by
// 3e-5 (and the step count by one), without the wall layers' state by 9e-4, without the
// pressure by 20 (the redone interval then takes twice the steps).
TEST(TankFlow, RestoreRedoesAnIntervalAlike) {
  TankFlowSolver s = ShakenBox().solver(MPI_COMM_WORLD);
  const auto motion = ShakenBox::motion;
  run(s, motion, 0.1, 0.05);
  const std::vector<double> saved = s.save();
  const double savedTime = s.time();
  const long savedSteps = s.totalSteps();
  const double savedVolume = s.integrals().liquidVolume;
  s.advance(motion(0.1), motion(0.2));
  const TankIntegrals first = s.integrals();
  ASSERT_GT(s.totalSteps(), savedSteps);
  s.restore(saved);
  EXPECT_EQ(s.time(), savedTime);
  EXPECT_EQ(s.totalSteps(), savedSteps);
  EXPECT_NEAR(s.integrals().liquidVolume, savedVolume, 1e-14 * savedVolume);
  s.advance(motion(0.1), motion(0.2));
  const TankIntegrals again = s.integrals();
  EXPECT_LT((again.loads.force - first.loads.force).norm(), 1e-8 * first.loads.force.norm());
  EXPECT_LT((again.loads.moment - first.loads.moment).norm(), 1e-8 * first.loads.moment.norm());
  // It moved: the released wave holds about rho g a^2 A / 4 = 0.5 J (a = 0.02 m over
  // A = 0.5 m^2), a rest state round-off.
  EXPECT_GT(first.kineticEnergy, 1e-3);
  // A state of another length (another grid or decomposition) is refused.
  std::vector<double> wrong = saved;
  wrong.pop_back();
  EXPECT_THROW(s.restore(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace slosh6
