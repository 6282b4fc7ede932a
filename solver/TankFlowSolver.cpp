#include "TankFlowSolver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "CollectiveFailure.hpp"
#include "EmbeddedGeometry.hpp"
#include "FaceDensity.hpp"
#include "FieldOutput.hpp"
#include "HeightFunctions.hpp"
#include "MomentumPredictor.hpp"
#include "Projection.hpp"
#include "TimeStep.hpp"
#include "VofAdvection.hpp"
#include "WallLayers.hpp"
#include "WallWetting.hpp"

namespace slosh6 {
namespace {

/// Ghost width: PLIC sweeps read +-2, height functions +-4, and the curvature's averaging
/// pass one more ring so that it does not depend on the decomposition.
constexpr int ghostWidth = 5;
/// Solid layers around the tank's bounding box.
constexpr int padding = 1;
/// Grid sizes are rounded up to multiples of 8 (four multigrid levels), or of 4 on small
/// grids where that would waste too many cells.
int roundedSize(int n) {
  constexpr int smallGrid = 32;
  const int multiple = n >= smallGrid ? 8 : 4;
  return (n + multiple - 1) / multiple * multiple;
}

Vec3 boundingBox(const TankShape& s) {
  if (s.kind() == TankShapeKind::Box) return s.boxSize();
  return {2.0 * s.radius(), 2.0 * s.radius(), s.height()};
}

TankKinematics interpolate(const TankKinematics& a, const TankKinematics& b, double t) {
  const double span = b.time - a.time;
  const double w = span > 0.0 ? (t - a.time) / span : 0.0;
  return {t, (1.0 - w) * a.specificForce + w * b.specificForce, (1.0 - w) * a.omega + w * b.omega,
          (1.0 - w) * a.omegaDot + w * b.omegaDot};
}

void copyInto(const Field3<double>& from, GhostedField& to) {
  const IndexBox& b = to.field().box();
  forEachCell(b, [&](int i, int j, int k) { to(i, j, k) = from(i, j, k); });
}

/// Cut cells with less open volume, and faces with less open area, than this are made
/// solid: an explicit VOF sweep may move at most V/2 of a cell per Courant number, and
/// slivers (down to 1e-10 of a cell at tangent walls) would otherwise set the time step
/// or overflow. Removing them changes the tank's volume by a few 1e-4 at CI grids
/// (reported by discreteTankVolume()).
constexpr double minimumOpenVolume = 0.01;
constexpr double minimumAperture = 0.01;

/// Solidify slivers on the ghosted box, then rebuild the wall area vectors from the
/// apertures (S = -sum_faces A n h^2) so that the discrete divergence theorem still holds.
void removeSlivers(FlowFields& f, const UniformGrid& g) {
  const IndexBox& box = f.volume.field().box();
  const IndexBox inner = box.grown(-1);
  forEachCell(box, [&](int i, int j, int k) {
    if (f.volume(i, j, k) < minimumOpenVolume) f.volume(i, j, k) = 0.0;
    for (GhostedField& a : f.aperture) {
      if (a(i, j, k) < minimumAperture) a(i, j, k) = 0.0;
    }
  });
  // A face is open only between two open cells; a cell with no open face is solid.
  forEachCell(inner, [&](int i, int j, int k) {
    for (int d = 0; d < 3; ++d) {
      GhostedField& a = f.aperture[static_cast<std::size_t>(d)];
      if (f.volume(i, j, k) == 0.0 || f.volume.view().shifted(i, j, k, d, -1) == 0.0)
        a(i, j, k) = 0.0;
    }
  });
  forEachCell(inner, [&](int i, int j, int k) {
    bool open = false;
    for (int d = 0; d < 3; ++d) {
      const Array3<const double> a = f.aperture[static_cast<std::size_t>(d)].view();
      open = open || a(i, j, k) > 0.0 || a.shifted(i, j, k, d, 1) > 0.0;
    }
    if (!open) f.volume(i, j, k) = 0.0;
  });
  const double area = g.h * g.h;
  forEachCell(inner, [&](int i, int j, int k) {
    for (int d = 0; d < 3; ++d) {
      const Array3<const double> a = f.aperture[static_cast<std::size_t>(d)].view();
      f.wall[static_cast<std::size_t>(d)](i, j, k) =
          f.volume(i, j, k) > 0.0 ? -area * (a.shifted(i, j, k, d, 1) - a(i, j, k)) : 0.0;
    }
  });
}

/// The axis nearest the initial free surface's normal (the ranks' cuts go across it), or -1
/// for a drop, which has no such axis.
int surfaceNormalAxis(const InitialSurface& surface) {
  switch (surface.kind) {
    case InitialSurface::Kind::Drop:
      return -1;
    case InitialSurface::Kind::Paraboloid:
      return 2;  // about the spin axis z
    case InitialSurface::Kind::Flat:
    case InitialSurface::Kind::File:
      break;
  }
  Eigen::Index axis = 0;
  if (surface.specificForce.cwiseAbs().maxCoeff(&axis) == 0.0) return -1;
  return static_cast<int>(axis);
}

}  // namespace

/// The grid cannot carry curvatures beyond 1/h (a sphere of radius 2 cells); larger values
/// come from fits to a few cells in corners and would only inject capillary noise.
void limitCurvature(GhostedField& kappa, const IndexBox& owned, double h) {
  const double cap = 1.0 / h;
  forEachCell(owned, [&](int i, int j, int k) {
    double& v = kappa(i, j, k);
    v = std::clamp(v, -cap, cap);
  });
}

/// A box whose edges are whole numbers of cells in multigrid-friendly counts fills the
/// grid exactly, with no solid layer.
bool boxFillsGrid(const TankShape& shape, double h) {
  if (shape.kind() != TankShapeKind::Box) return false;
  constexpr double whole = 1e-9;
  for (int d = 0; d < 3; ++d) {
    const double cells = shape.boxSize()[d] / h;
    const double n = std::round(cells);
    if (std::abs(cells - n) > whole * cells ||
        static_cast<int>(n) != roundedSize(static_cast<int>(n))) {
      return false;
    }
  }
  return true;
}

UniformGrid solverGrid(const TankShape& shape, const CfdSettings& settings) {
  const Vec3 extent = boundingBox(shape);
  double h = settings.cellSize;
  if (!(h > 0.0)) {
    if (settings.targetCells <= 0)
      throw std::invalid_argument("cell_size or cells: one is required");
    h = std::cbrt(extent.prod() / static_cast<double>(settings.targetCells));
  }
  UniformGrid g;
  g.h = h;
  if (boxFillsGrid(shape, h)) {
    for (int d = 0; d < 3; ++d) {
      g.n[static_cast<std::size_t>(d)] = static_cast<int>(std::round(extent[d] / h));
      g.origin[d] = -0.5 * extent[d];
    }
    return g;
  }
  for (int d = 0; d < 3; ++d) {
    int n = static_cast<int>(std::ceil(extent[d] / h - 1e-9)) + 2 * padding;
    n = roundedSize(n);
    g.n[static_cast<std::size_t>(d)] = n;
    g.origin[d] = -0.5 * n * h;
  }
  return g;
}

TankFlowSolver::TankFlowSolver(MPI_Comm comm, const TankShape& shape, const FluidPair& fluids,
                               double liquidVolume, const CfdSettings& settings,
                               const InitialSurface& surface, double startTime)
    : shape_(shape), fluids_(fluids), settings_(settings), time_(startTime) {
  domain_ = std::make_unique<TankDomain>(comm, solverGrid(shape, settings), ghostWidth,
                                         surfaceNormalAxis(surface));
  fields_ = std::make_unique<FlowFields>(*domain_);
  FlowFields& f = *fields_;
  const EmbeddedGeometry geometry = embedTank(shape, domain_->grid(), domain_->ghosted());
  copyInto(geometry.volume, f.volume);
  for (std::size_t d = 0; d < 3; ++d) {
    copyInto(geometry.aperture[d], f.aperture[d]);
    copyInto(geometry.wallArea[d], f.wall[d]);
  }
  removeSlivers(f, domain_->grid());
  // Ghosts as their owners computed them (the consistency rules reach across ranks).
  f.volume.updateGhosts();
  for (std::size_t d = 0; d < 3; ++d) {
    f.aperture[d].updateGhosts();
    f.wall[d].updateGhosts();
  }
  wetting_ = std::make_unique<WallWetting>(*domain_, f.volume, settings.contactAngle);
  if (settings.wallLayers) wallLayers_ = std::make_unique<WallLayers>(f, grid(), domain_->owned());
  double local = 0.0;
  forEachCell(domain_->owned(), [&](int i, int j, int k) { local += f.volume(i, j, k); });
  MPI_Allreduce(&local, &discreteVolume_, 1, MPI_DOUBLE, MPI_SUM, comm);
  discreteVolume_ *= domain_->grid().cellVolume();
  if (liquidVolume > discreteVolume_) {
    throw std::invalid_argument("fill: the liquid (" + std::to_string(liquidVolume) +
                                " m^3) does not fit the tank's volume on this grid (" +
                                std::to_string(discreteVolume_) + " m^3)");
  }
  if (!surface.fieldsFrom.empty()) {
    (void)FieldOutput::read(*domain_, surface.fieldsFrom, f);
  } else if (surface.kind == InitialSurface::Kind::File) {
    (void)FieldOutput::read(*domain_, surface.file, f);
  } else {
    (void)initialiseLiquid(f, *domain_, shape, surface, liquidVolume);
  }
  wetting_->fill(f.c);
  updateProperties();
  vof_ = std::make_unique<VofAdvection>(*domain_);
  projection_ =
      std::make_unique<Projection>(*domain_, f, settings.pressureTolerance, settings.rebuildFactor);
  uStar_ = std::make_unique<FaceFields>(makeFaceFields(*domain_));
  densityBefore_ = std::make_unique<FaceFields>(makeFaceFields(*domain_));
  predictorScratch_ = std::make_unique<PredictorScratch>();
  integrate();
}

TankFlowSolver::~TankFlowSolver() = default;

void TankFlowSolver::updateProperties() {
  FlowFields& f = *fields_;
  // Where the predictor reads them (its edge viscosities: two cells beyond the owned ones),
  // as the face densities.
  forEachCell(faceDensityRegion(*domain_), [&](int i, int j, int k) {
    const double c = std::clamp(f.c(i, j, k), 0.0, 1.0);
    f.rho(i, j, k) = fluids_.density(c);
    f.mu(i, j, k) = fluids_.viscosity(c);
  });
  computeFaceDensities(f.c, fluids_, faceDensityRegion(*domain_), f.rhoFace, f.weightFace);
}

double TankFlowSolver::preconditionerRebuildFactor() const {
  return projection_->pressureSolver().rebuildFactor();
}

double TankFlowSolver::stableTimeStep() const {
  return slosh6::stableTimeStep(*fields_, grid(), domain_->owned(), fluids_, settings_.courant,
                                settings_.maxTimeStep, domain_->comm())
      .limit();
}

curvature::FieldStats TankFlowSolver::updateCurvature() {
  const curvature::FieldStats k =
      curvature::field(fields_->c.view(), {}, fields_->kappa.view(), domain_->owned(), grid().h);
  limitCurvature(fields_->kappa, domain_->owned(), grid().h);
  fields_->kappa.updateGhosts();
  return k;
}

void TankFlowSolver::step(const TankKinematics& middle, double dt) {
  FlowFields& f = *fields_;
  const double t0 = MPI_Wtime();
  // rho^n for the momentum transport; f.rho is rewritten from c^{n+1} below.
  std::swap(f.rhoFace, *densityBefore_);
  // c^n, ghosts included, to go back to if the step cannot be completed: a diverged run
  // writes its fields at t^n, all of that time (u and p change only at the step's end).
  cBefore_.assign(f.c.field().values().begin(), f.c.field().values().end());
  layersBefore_.clear();  // the predictor advances the wall layers before it may fail
  if (wallLayers_) wallLayers_->appendState(layersBefore_);
  vof_->advance(f, dt, totalSteps_);
  wetting_->fill(f.c);
  updateProperties();
  const double t1 = MPI_Wtime();
  stats_.secondsAdvection += t1 - t0;
  const curvature::FieldStats k = updateCurvature();
  stats_.curvatureFallbacks += k.fallback;
  stats_.curvatureFailures += k.failed;
  stats_.secondsCurvature += MPI_Wtime() - t1;
  try {
    completeStep(middle, dt);
  } catch (const DivergenceError&) {  // collective (divergesTogether, the KSP's reason)
    std::copy(cBefore_.begin(), cBefore_.end(), f.c.field().values().begin());
    if (wallLayers_) wallLayers_->setState(layersBefore_.data());
    projection_->forgetHistory();  // the solver moved p^n into its history before failing
    updateProperties();
    (void)updateCurvature();
    throw;
  }
}

void TankFlowSolver::completeStep(const TankKinematics& middle, double dt) {
  FlowFields& f = *fields_;
  const double t0 = MPI_Wtime();
  // The predictor finds an emptied control volume on the rank that owns it; no ghost
  // exchange inside it, so every rank reaches the reduction that tells the others.
  divergesTogether(domain_->comm(), [&] {
    predictMomentum(f, grid(), domain_->owned(),
                    {middle, dt, fluids_.surfaceTension, densityBefore_.get(), wallLayers_.get(),
                     predictorScratch_.get()},
                    *uStar_);
  });
  const double t1 = MPI_Wtime();
  stats_.secondsMomentum += t1 - t0;
  const ProjectionResult p = projection_->project(f, *uStar_, dt);
  stats_.secondsPressure += MPI_Wtime() - t1;
  ++stats_.steps;
  ++totalSteps_;
  stats_.lastDt = dt;
  stats_.lastIterations = p.solve.iterations;
  stats_.poissonIterations += p.solve.iterations;
  if (p.solve.iterations > 0 && p.solve.residualNorm > 0.0 && p.solve.initialResidualNorm > 0.0) {
    stats_.poissonLog10Reduction += std::log10(p.solve.residualNorm / p.solve.initialResidualNorm);
    stats_.poissonReducingIterations += p.solve.iterations;
  }
  stats_.preconditionerSetups += p.solve.preconditionerRebuilt ? 1 : 0;
  stats_.pressureTolerance = p.solve.relativeTolerance;
  MPI_Allreduce(&p.maxDivergence, &stats_.maxDivergence, 1, MPI_DOUBLE, MPI_MAX, domain_->comm());
}

void TankFlowSolver::initialisePressure(const TankKinematics& start) {
  FlowFields& f = *fields_;
  for (GhostedField& u : f.u) u.fill(0.0);
  (void)updateCurvature();  // limited as in every step: the same balance of forces
  const double dt = stableTimeStep();
  divergesTogether(domain_->comm(), [&] {
    predictMomentum(f, grid(), domain_->owned(), {start, dt, fluids_.surfaceTension}, *uStar_);
  });
  (void)projection_->project(f, *uStar_, dt);
  projection_->forgetHistory();
  for (GhostedField& u : f.u) u.fill(0.0);
  integrate();
}

void TankFlowSolver::advance(const TankKinematics& begin, const TankKinematics& end) {
  const double span = end.time - time_;
  if (!(span > 0.0)) return;
  const double landing = 1e-12 * span;  // round-off allowance for the last sub-step
  stats_.maxCourant = 0.0;
  while (end.time - time_ > landing) {
    const TimeStepLimits limits =
        slosh6::stableTimeStep(*fields_, grid(), domain_->owned(), fluids_, settings_.courant,
                               settings_.maxTimeStep, domain_->comm());
    const double remaining = end.time - time_;
    const long n = subSteps(remaining, limits.limit());
    const double dt = n == 1 ? remaining : remaining / static_cast<double>(n);
    stats_.maxCourant = std::max(stats_.maxCourant, limits.maxVelocity * dt / grid().h);
    step(interpolate(begin, end, time_ + 0.5 * dt), dt);
    time_ = n == 1 ? end.time : time_ + dt;
  }
  integrate();
}

void TankFlowSolver::integrate() {
  const double t0 = MPI_Wtime();
  integrals_ = integrateTank(*fields_, grid(), domain_->owned(), fluids_, domain_->comm(),
                             wallLayers_ ? &wallLayers_->loads() : nullptr);
  stats_.secondsIntegrals += MPI_Wtime() - t0;
}

std::vector<double> TankFlowSolver::save() const {
  std::vector<double> out{time_, static_cast<double>(totalSteps_)};
  const FlowFields& f = *fields_;
  const auto pack = [&](const GhostedField& g) {
    forEachCell(domain_->owned(), [&](int i, int j, int k) { out.push_back(g(i, j, k)); });
  };
  pack(f.c);
  for (const GhostedField& u : f.u) pack(u);
  pack(f.p);
  if (wallLayers_) wallLayers_->appendState(out);
  return out;
}

void TankFlowSolver::restore(std::span<const double> saved) {
  const std::size_t layers = wallLayers_ ? wallLayers_->stateSize() : 0;
  if (saved.size() != 2 + 5 * domain_->owned().count() + layers) {
    throw std::invalid_argument("TankFlowSolver::restore: saved state of another grid");
  }
  FlowFields& f = *fields_;
  std::size_t at = 0;
  time_ = saved[at++];
  totalSteps_ = static_cast<long>(saved[at++]);
  const auto unpack = [&](GhostedField& g) {
    forEachCell(domain_->owned(), [&](int i, int j, int k) { g(i, j, k) = saved[at++]; });
    g.updateGhosts();
  };
  unpack(f.c);
  for (GhostedField& u : f.u) unpack(u);
  unpack(f.p);
  if (wallLayers_) wallLayers_->setState(saved.data() + at);
  projection_->forgetHistory();
  wetting_->fill(f.c);
  updateProperties();
  integrate();
}

}  // namespace slosh6
