#include "PressureSolver.hpp"

#include <algorithm>
#include <iomanip>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "FlowFields.hpp"
#include "core/Errors.hpp"

namespace slosh6 {
namespace {

/// Default iteration cap; a well-preconditioned CG needs tens of iterations, so hitting
/// this means the solve failed.
constexpr PetscInt maxIterations = 2000;
/// Coarsest multigrid level: at least this many cells along every axis; the deepest
/// hierarchy tried (the halvings the ranks' shares are chosen to allow, TankDomain.hpp).
constexpr int coarsestCells = coarsestHalvedCells;
constexpr int maxLevels = maxHalvings + 1;
/// Diagonal of the rows of non-fluid cells relative to the smallest fluid diagonal. The
/// rows are decoupled (p = 0 there), but the Galerkin coarse operators sum them into the
/// coarse cells that straddle a wall, where a diagonal of the fluid's scale (or larger:
/// 1 against 1/rho_liquid) acts as a Dirichlet condition and spoils the coarse correction.
/// At this fraction it adds at most 8e-6 of a coarse diagonal per level.
constexpr double solidDiagonalFraction = 1e-6;
/// Over-correction of the piecewise-constant coarse grids: each coarse operator is the
/// Galerkin product P^T A P divided by this factor, level by level. With piecewise-constant
/// P the Galerkin operator of the 7-point Laplacian is twice the coarse grid's own
/// discretization (4 fine faces of coefficient h against one of 2h per coarse face), so the
/// unscaled coarse correction falls short by about half (Braess, Computing 55, 1995,
/// "Towards algebraic multigrid for elliptic problems of second order"). Measured on the
/// rectangular tank (64 x 32 x 64) and the capsule (64 x 64 x 88), iterations per step
/// against the factor, W-cycles of two sweeps: 1.0: 8.4 / 8.55, 1.4: 6.7 / 6.0,
/// 1.6: 6.5 / 5.7, 1.8: 6.4 / 5.8, 2.0: 6.5 / 5.9, 2.2: 6.7 / 6.0 (walls and the free
/// surface, where the factor of 2 does not hold, favour a little less than 2).
constexpr double defaultCorrectionScale = 1.8;
/// Levels of fewer cells recurse once into the next coarser level (a V-cycle below them)
/// instead of twice: there the W-cycle's second coarse correction bought no iteration and
/// its sweeps are latency-bound on several ranks. Measured from t = 0 to 1.5 s, iterations
/// per step with W on every level / V on the levels below this size: box 32 x 16 x 32
/// 4.33 / 4.33 (V on every level: 4.94), capsule 32 x 32 x 48 4.97 / 4.97, box 64 x 32 x 64
/// and capsule 64 x 64 x 88 (to 1 and 0.4 s) 4.44 / 4.45 and 5.2 / 5.2; pressure phase on two
/// ranks -5 % on the two smaller grids, within the runs' spread on the larger.
constexpr PetscInt wCycleMinCells = 4096;
/// Upper end of the Jacobi-scaled operators' spectrum on every level (Gershgorin: the rows
/// are weakly diagonally dominant with a positive diagonal; setMultigridDefaults).
constexpr double jacobiSpectrumBound = 2.0;
/// Lower end of the interval the Chebyshev smoother damps (the modes below it are the
/// coarse grid's). Measured with the bound above, set-up at every solve, iterations per
/// step for the capsule at 32^3 / 64^3 / 96^3 cells of its box and the rectangular tank
/// at 32 x 16 x 32 / 64 x 32 x 64: 0.15 (of 2): -, 6.9, -, -, -; 0.2: -, 6.0, -, -, -;
/// 0.3: 4.4, 5.0, 5.6, 4.1, 4.3; 0.4: 4.3, 5.0, 5.8, 4.1, 4.3; 0.5: 4.8, 5.1, 6.3, 4.4, 4.9.
constexpr double chebyshevLowerBound = 0.3;
/// Preconditioner reuse when the deck gives none: the geometric multigrid's set-up costs
/// less than an iteration, so before every solve; an algebraic multigrid's costs several
/// solves, so until a solve takes 1.5 times the iterations after its set-up. Box at
/// 32 x 16 x 32, first 0.3 s, one core, pressure phase per step at factors 1 / 1.5 / 2:
/// GAMG 25.5 / 9.0 / 9.0 ms (6.8 and 7.2 iterations at 1.5 and 2), BoomerAMG 49.8 / 21.0 /
/// 22.6 ms (5.5 and 8.4 iterations).
constexpr double geometricRebuildFactor = 1.0;
constexpr double algebraicRebuildFactor = 1.5;
/// The `d` that PressureSolver::forEachEntry passes for a row's diagonal entry.
constexpr int fluidDiagonalEntry = -1, solidDiagonalEntry = -2;

/// Levels of geometric multigrid the grid allows: each coarsening halves every axis.
int multigridLevels(const std::array<int, 3>& n) {
  int levels = 1;
  for (int factor = 2; levels < maxLevels; factor *= 2) {
    bool ok = true;
    for (int m : n) ok = ok && m % factor == 0 && m / factor >= coarsestCells;
    if (!ok) break;
    ++levels;
  }
  return levels;
}

/// Diagonal of a fluid cell's row: the sum of its faces' coefficients.
double fluidDiagonal(const std::array<GhostedField, 3>& beta, int i, int j, int k) {
  double diagonal = 0.0;
  for (int d = 0; d < 3; ++d) {
    const Array3<const double> b = beta[static_cast<std::size_t>(d)].view();
    diagonal += b(i, j, k);
    diagonal += b.shifted(i, j, k, d, 1);
  }
  return diagonal;
}

/// Tell PETSc that a shell matrix's coefficients changed (assembly raises its state, so
/// that set-ups depending on it, the Jacobi diagonal and the Chebyshev bounds, are redone).
void markChanged(Mat shell) {
  SLOSH6_PETSC(MatAssemblyBegin(shell, MAT_FINAL_ASSEMBLY));
  SLOSH6_PETSC(MatAssemblyEnd(shell, MAT_FINAL_ASSEMBLY));
}

/// Set a PETSc option unless the user gave it (command line, PETSC_OPTIONS).
void defaultOption(const char* name, const char* value) {
  PetscBool given = PETSC_FALSE;
  SLOSH6_PETSC(PetscOptionsHasName(nullptr, nullptr, name, &given));
  if (!given) SLOSH6_PETSC(PetscOptionsSetValue(nullptr, name, value));
}

}  // namespace

PressureSolver::PressureSolver(const TankDomain& domain, const GhostedField& openVolume,
                               const std::array<GhostedField, 3>& apertures,
                               double relativeTolerance, double rebuildFactor)
    : domain_(domain),
      openVolume_(openVolume),
      apertures_(apertures),
      rebuildFactor_(rebuildFactor) {
  DM dm = domain.pressureDm();
  stencil_ = stencilOperatorsWanted() && buildStencilHierarchy();
  if (stencil_) {
    markCoupledFaces();
    matrix_ = levels_.back()->createShell();
  } else {
    SLOSH6_PETSC(DMCreateMatrix(dm, matrix_.out()));
    preallocate();
    SLOSH6_PETSC(MatSetOption(matrix_.get(), MAT_SYMMETRIC, PETSC_TRUE));
  }
  SLOSH6_PETSC(DMCreateGlobalVector(dm, rhs_.out()));
  SLOSH6_PETSC(VecDuplicate(rhs_.get(), solution_.out()));
  SLOSH6_PETSC(VecDuplicate(rhs_.get(), nullVector_.out()));
  SLOSH6_PETSC(VecDuplicate(rhs_.get(), previous_.out()));
  SLOSH6_PETSC(VecDuplicate(rhs_.get(), fluidMask_.out()));
  SLOSH6_PETSC(VecSet(solution_.get(), 0.0));
  {
    VecWriteArray v(nullVector_.get());
    const IndexBox& o = domain_.owned();
    std::size_t idx = 0;
    for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
      for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
        for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i) {
          v.data()[idx++] = isFluid(i, j, k) ? 1.0 : 0.0;
        }
      }
    }
  }
  SLOSH6_PETSC(VecCopy(nullVector_.get(), fluidMask_.get()));
  SLOSH6_PETSC(VecNormalize(nullVector_.get(), nullptr));
  Vec basis = nullVector_.get();
  SLOSH6_PETSC(MatNullSpaceCreate(domain.comm(), PETSC_FALSE, 1, &basis, nullSpace_.out()));
  SLOSH6_PETSC(MatSetNullSpace(matrix_.get(), nullSpace_.get()));

  SLOSH6_PETSC(KSPCreate(domain.comm(), ksp_.out()));
  SLOSH6_PETSC(KSPSetOptionsPrefix(ksp_.get(), "pressure_"));
  SLOSH6_PETSC(KSPSetType(ksp_.get(), KSPCG));
  PC pc = nullptr;
  SLOSH6_PETSC(KSPGetPC(ksp_.get(), &pc));
  if (stencil_) {
    multigrid_ = true;
    setupStencilMultigrid(pc);
  } else {
    // Our PCMG on the DMDA hierarchy unless another preconditioner was asked for, which
    // then gets the assembled matrix alone: the over-correction, the coarsest level's null
    // space and the smoother's bounds belong to this multigrid's piecewise-constant
    // Galerkin levels (on GAMG's smoothed-aggregation levels the over-correction took the
    // contraction per iteration to 0.7; hypre crashed in the coarse solve's set-up).
    const int levels = multigridLevels(domain.grid().n);
    multigrid_ = levels >= 3 && geometricMultigridRequested();
    if (multigrid_) {
      setupGalerkinMultigrid(pc, levels);
    } else {
      SLOSH6_PETSC(PCSetType(pc, PCGAMG));
    }
  }
  if (multigrid_) setMultigridDefaults();
  if (rebuildFactor_ == byPreconditioner) {
    rebuildFactor_ = multigrid_ ? geometricRebuildFactor : algebraicRebuildFactor;
  }
  SLOSH6_PETSC(
      KSPSetTolerances(ksp_.get(), relativeTolerance, PETSC_DEFAULT, PETSC_DEFAULT, maxIterations));
  SLOSH6_PETSC(KSPSetNormType(ksp_.get(), KSP_NORM_UNPRECONDITIONED));
  if (!stencil_) {
    SLOSH6_PETSC(KSPSetDM(ksp_.get(), dm));
    SLOSH6_PETSC(KSPSetDMActive(ksp_.get(), PETSC_FALSE));
  }
  SLOSH6_PETSC(KSPSetInitialGuessNonzero(ksp_.get(), PETSC_TRUE));
  residualHistory_.assign(static_cast<std::size_t>(maxIterations) + 1, 0.0);
  SLOSH6_PETSC(KSPSetResidualHistory(ksp_.get(), residualHistory_.data(),
                                     static_cast<PetscInt>(residualHistory_.size()), PETSC_TRUE));
  SLOSH6_PETSC(KSPSetFromOptions(ksp_.get()));
}

bool PressureSolver::geometricMultigridRequested() {
  std::array<char, 64> pcType{};
  PetscBool given = PETSC_FALSE;
  SLOSH6_PETSC(PetscOptionsGetString(nullptr, "pressure_", "-pc_type", pcType.data(), pcType.size(),
                                     &given));
  return !given || std::string(pcType.data()) == PCMG;
}

bool PressureSolver::stencilOperatorsWanted() const {
  std::array<char, 64> operators{};
  PetscBool givenOperators = PETSC_FALSE;
  SLOSH6_PETSC(PetscOptionsGetString(nullptr, "pressure_", "-mg_operators", operators.data(),
                                     operators.size(), &givenOperators));
  const std::string chosen = givenOperators ? operators.data() : "stencil";
  if (chosen != "stencil" && chosen != "galerkin") {
    throw PetscFailure("PETSc option -pressure_mg_operators must be stencil or galerkin, got '" +
                       chosen + "'");
  }
  // Another preconditioner than PCMG (GAMG, hypre, ...) needs the assembled matrix.
  return chosen == "stencil" && geometricMultigridRequested();
}

void PressureSolver::setupGalerkinMultigrid(PC pc, int levels) {
  // Geometric multigrid on the DMDA hierarchy, coarse operators by Galerkin projection
  // of the assembled matrix (the coefficients jump 1000:1 at the interface), divided by
  // the over-correction factor after each set-up (scaleCoarseOperators).
  SLOSH6_PETSC(PCSetType(pc, PCMG));
  SLOSH6_PETSC(PCMGSetLevels(pc, levels, nullptr));
  SLOSH6_PETSC(PCMGSetGalerkin(pc, PC_MG_GALERKIN_BOTH));
  // The products by PETSc's all-at-once algorithm: its default ("scalable") adds the
  // contributions of other ranks to a coarse entry by MatSetValues(ADD_VALUES) and the
  // assembly, in the order their messages arrive (MPI_Waitsome). Where a coarse cell's
  // children lie on three or more ranks (the 5-cell coarsest level of 10-cell shares on a
  // 2 x 2 process grid) that order, and so the entry's round-off, changed from run to run.
  defaultOption("-matptap_via", "allatonce");
  SLOSH6_PETSC(MatDuplicate(matrix_.get(), MAT_DO_NOT_COPY_VALUES, smootherMatrix_.out()));
  // The finest level's smoother gets a copy of the matrix without the null space: CG
  // removes the constant once per iteration, from the preconditioned residual, and the
  // coarsest level from its right side (coarseNullSpace_), so that the shifted LU there
  // adds no large constant. With the null space on the smoother's matrix, each pre- and
  // post-smoothing removed it again: five removals per iteration, 10 % of the solve at
  // 64 x 32 x 64.
  KSP fineSmoother = nullptr;
  SLOSH6_PETSC(PCMGGetSmoother(pc, levels - 1, &fineSmoother));
  SLOSH6_PETSC(KSPSetOperators(fineSmoother, smootherMatrix_.get(), smootherMatrix_.get()));
}

void PressureSolver::setupStencilMultigrid(PC pc) {
  // The same cycle as setupGalerkinMultigrid's on matrix-free levels: PCMG with the
  // stencils' own coarse operators (PC_MG_GALERKIN_NONE) and piecewise-constant
  // prolongations; the finest level's operator without the null space, as there.
  const auto levels = static_cast<PetscInt>(levels_.size());
  SLOSH6_PETSC(PCSetType(pc, PCMG));
  SLOSH6_PETSC(PCMGSetLevels(pc, levels, nullptr));
  SLOSH6_PETSC(PCMGSetGalerkin(pc, PC_MG_GALERKIN_NONE));
  for (PetscInt l = 0; l < levels; ++l) {
    const auto ul = static_cast<std::size_t>(l);
    levelShells_.push_back(levels_[ul]->createShell());
    if (l > 0) {
      prolongations_.push_back(levels_[ul]->prolongationFrom(*levels_[ul - 1]));
      SLOSH6_PETSC(PCMGSetInterpolation(pc, l, prolongations_.back().get()));
    }
    // The coarsest level's preconditioning matrix (its LU) is assembled at each set-up.
    if (l > 0) {
      KSP smoother = nullptr;
      SLOSH6_PETSC(PCMGGetSmoother(pc, l, &smoother));
      SLOSH6_PETSC(KSPSetOperators(smoother, levelShells_.back().get(), levelShells_.back().get()));
    }
  }
}

void PressureSolver::setMultigridDefaults() {
  // W-cycles with two Chebyshev-Jacobi sweeps before and after on every level: with the
  // piecewise-constant transfers the V-cycle's coarse corrections fall short, and the
  // W-cycle's extra coarse visits cost little in 3D (measured, 20 steps of the capsule
  // at 64 x 64 x 88 cells: 241 ms per solve against 507 with V-cycles of two
  // Chebyshev-SOR sweeps, 12.0 against 10.8 iterations; rectangular tank 64 x 32 x 64:
  // 88 against 157 ms). With the over-corrected coarse grids (correctionScale_) two
  // sweeps take the time of one (5.5 against 8.6 iterations per step at 64 x 32 x 64)
  // and keep the count flatter as the grid refines. Jacobi, unlike SOR, gives the same
  // smoother on any decomposition.
  PC pc = nullptr;
  SLOSH6_PETSC(KSPGetPC(ksp_.get(), &pc));
  setCycleTypes(pc);
  defaultOption("-pressure_mg_levels_pc_type", "jacobi");
  defaultOption("-pressure_mg_levels_ksp_max_it", "2");
  readCorrectionScale();
  // The Chebyshev smoother's interval from a bound instead of an estimate. Every level's
  // operator is symmetric with a positive diagonal at least the sum of its off-diagonal
  // magnitudes (a coarse face is a sum of fine faces, a coarse diagonal the sum of its
  // faces and of its children's excess, both divided by the same factor), so by
  // Gershgorin's theorem the Jacobi-scaled operator's eigenvalues lie in [0, 2]. PETSc's
  // estimate (ten Krylov steps from a random vector on every level, at every set-up)
  // depended on the decomposition and cost four iterations' worth at each set-up.
  defaultOption("-pressure_mg_levels_ksp_chebyshev_esteig", "0,0,0,0");
  defaultOption(
      "-pressure_mg_levels_ksp_chebyshev_eigenvalues",
      (std::to_string(chebyshevLowerBound) + "," + std::to_string(jacobiSpectrumBound)).c_str());
  // The coarsest Galerkin operator is singular (pure Neumann on the fluid cells): LU with
  // its zero pivot shifted solves it up to the constant. (A pseudo-inverse by SVD does the
  // same but is dense: at the capsule's 11 x 11 x 16 coarsest level of 88 x 88 x 128
  // cells it took 20 s to set up and half of each multigrid cycle.) Every rank solves the
  // whole coarsest problem (PCREDUNDANT): a distributed LU there took 30 % of the solve
  // on two ranks.
  defaultOption("-pressure_mg_coarse_pc_type", "redundant");
  defaultOption("-pressure_mg_coarse_redundant_pc_type", "lu");
  defaultOption("-pressure_mg_coarse_redundant_pc_factor_shift_type", "nonzero");
}

void PressureSolver::setCycleTypes(PC pc) const {
  // W-cycles, and a single recursion below the levels of fewer than the set number of
  // cells (every level halves the grid along each axis).
  SLOSH6_PETSC(PCMGSetCycleType(pc, PC_MG_CYCLE_W));
  PetscInt minCells = wCycleMinCells;  // unchanged unless the option is given
  SLOSH6_PETSC(
      PetscOptionsGetInt(nullptr, "pressure_", "-mg_w_cycle_min_cells", &minCells, nullptr));
  if (minCells < 0) {
    throw PetscFailure("PETSc option -pressure_mg_w_cycle_min_cells must be >= 0, got " +
                       std::to_string(minCells));
  }
  PetscInt levels = 0;
  SLOSH6_PETSC(PCMGGetLevels(pc, &levels));
  const std::array<int, 3>& n = domain_.grid().n;
  for (PetscInt l = 1; l < levels; ++l) {
    const PetscInt factor = PetscInt{1} << (levels - 1 - l);
    const PetscInt cells = (n[0] / factor) * (n[1] / factor) * (n[2] / factor);
    if (cells < minCells) SLOSH6_PETSC(PCMGSetCycleTypeOnLevel(pc, l, PC_MG_CYCLE_V));
  }
}

bool PressureSolver::buildStencilHierarchy() {
  std::array<std::vector<PetscInt>, 3> ownership;
  const PetscInt* ranges[3] = {nullptr, nullptr, nullptr};
  PetscInt ranks[3] = {0, 0, 0};
  SLOSH6_PETSC(DMDAGetInfo(domain_.pressureDm(), nullptr, nullptr, nullptr, nullptr, &ranks[0],
                           &ranks[1], &ranks[2], nullptr, nullptr, nullptr, nullptr, nullptr,
                           nullptr));
  SLOSH6_PETSC(DMDAGetOwnershipRanges(domain_.pressureDm(), &ranges[0], &ranges[1], &ranges[2]));
  for (std::size_t d = 0; d < 3; ++d) ownership[d].assign(ranges[d], ranges[d] + ranks[d]);
  std::vector<std::unique_ptr<StencilOperator>> fineFirst;
  fineFirst.push_back(std::make_unique<StencilOperator>(domain_.comm(), ownership));
  while (static_cast<int>(fineFirst.size()) < maxLevels) {
    ownership = fineFirst.back()->coarseOwnership(coarsestCells);
    if (ownership[0].empty()) break;
    fineFirst.push_back(std::make_unique<StencilOperator>(domain_.comm(), ownership));
  }
  if (fineFirst.size() < 3) return false;
  levels_.assign(std::make_move_iterator(fineFirst.rbegin()),
                 std::make_move_iterator(fineFirst.rend()));
  return true;
}

bool PressureSolver::isFluid(int i, int j, int k) const {
  if (!(openVolume_(i, j, k) > 0.0)) return false;
  for (int d = 0; d < 3; ++d) {
    if (apertures_[static_cast<std::size_t>(d)](i, j, k) > 0.0) return true;
    if (apertures_[static_cast<std::size_t>(d)].view().shifted(i, j, k, d, 1) > 0.0) return true;
  }
  return false;
}

/// The matrix's entries, row by row over the owned cells: for a fluid cell one entry per
/// open face (the neighbour across it), then the diagonal; for any other cell the diagonal
/// alone. The pattern is the geometry's and fixed, so the values are set in one call in
/// this order each step (MatSetValuesCOO) instead of row by row with index look-ups.
template <class Visit>
void PressureSolver::forEachEntry(Visit&& visit) const {
  const IndexBox& o = domain_.owned();
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i) {
        const bool fluid = isFluid(i, j, k);
        for (int d = 0; fluid && d < 3; ++d) {
          for (int side : {0, 1}) {
            const Array3<const double> a = apertures_[static_cast<std::size_t>(d)].view();
            if (a.shifted(i, j, k, d, side) > 0.0) visit(i, j, k, d, side);
          }
        }
        visit(i, j, k, fluid ? fluidDiagonalEntry : solidDiagonalEntry, 0);
      }
    }
  }
}

void PressureSolver::preallocate() {
  // Local indices: positions on the pressure DMDA's ghosted box.
  PetscInt x = 0, y = 0, z = 0, m = 0, n = 0, q = 0;
  SLOSH6_PETSC(DMDAGetGhostCorners(domain_.pressureDm(), &x, &y, &z, &m, &n, &q));
  const IndexBox ghosted{{static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)},
                         {static_cast<int>(m), static_cast<int>(n), static_cast<int>(q)}};
  std::vector<PetscInt> rows, cols;
  forEachEntry([&](int i, int j, int k, int d, int side) {
    std::array<int, 3> nb{i, j, k};
    if (d >= 0) nb[static_cast<std::size_t>(d)] += side == 0 ? -1 : 1;
    if (d == solidDiagonalEntry) solidDiagonals_.push_back(rows.size());
    rows.push_back(static_cast<PetscInt>(ghosted.linearIndex(i, j, k)));
    cols.push_back(static_cast<PetscInt>(ghosted.linearIndex(nb[0], nb[1], nb[2])));
  });
  values_.resize(rows.size());
  SLOSH6_PETSC(MatSetPreallocationCOOLocal(matrix_.get(), static_cast<PetscCount>(rows.size()),
                                           rows.data(), cols.data()));
}

void PressureSolver::assemble(const std::array<GhostedField, 3>& beta) {
  // Fluid rows in one pass; the solid diagonals, scaled by the smallest fluid diagonal over
  // all ranks, once it is known.
  double smallest = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  forEachEntry([&](int i, int j, int k, int d, int side) {
    if (d >= 0) {
      values_[at++] = -beta[static_cast<std::size_t>(d)].view().shifted(i, j, k, d, side);
    } else if (d == fluidDiagonalEntry) {
      values_[at] = fluidDiagonal(beta, i, j, k);
      smallest = std::min(smallest, values_[at++]);
    } else {
      ++at;
    }
  });
  double global = smallest;
  MPI_Allreduce(&smallest, &global, 1, MPI_DOUBLE, MPI_MIN, domain_.comm());
  for (std::size_t solid : solidDiagonals_) values_[solid] = solidDiagonalFraction * global;
  SLOSH6_PETSC(MatSetValuesCOO(matrix_.get(), values_.data(), INSERT_VALUES));
  if (smootherMatrix_) {
    SLOSH6_PETSC(MatCopy(matrix_.get(), smootherMatrix_.get(), SAME_NONZERO_PATTERN));
    SLOSH6_PETSC(MatAssemblyBegin(smootherMatrix_.get(), MAT_FINAL_ASSEMBLY));
    SLOSH6_PETSC(MatAssemblyEnd(smootherMatrix_.get(), MAT_FINAL_ASSEMBLY));
  }
}

void PressureSolver::markCoupledFaces() {
  // A face couples two cells of the operator when it is open and both are fluid cells;
  // the rows' own diagonals hold any other open face (excess, fillFineStencil).
  const IndexBox& o = domain_.owned();
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const IndexBox box = levels_.back()->faceBox(d);
    const Array3<const double> a = apertures_[ud].view();
    coupled_[ud].reserve(box.count());
    forEachCell(box, [&](int i, int j, int k) {
      std::array<int, 3> low{i, j, k};
      --low[ud];
      coupled_[ud].push_back(a(i, j, k) > 0.0 && isFluid(i, j, k) &&
                             isFluid(low[0], low[1], low[2]));
    });
  }
  fluidCell_.reserve(o.count());
  forEachCell(o, [&](int i, int j, int k) { fluidCell_.push_back(isFluid(i, j, k)); });
}

void PressureSolver::fillFineStencil(const std::array<GhostedField, 3>& beta) {
  StencilOperator& fine = *levels_.back();
  const IndexBox& o = domain_.owned();
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const Array3<const double> b = beta[ud].view();
    std::vector<double>& face = fine.face(d);
    std::size_t f = 0;
    forEachCell(fine.faceBox(d), [&](int i, int j, int k) {
      face[f] = coupled_[ud][f] != 0 ? b(i, j, k) : 0.0;
      ++f;
    });
  }
  // Fluid rows: their open faces that couple to no fluid cell. Decoupled rows: a small
  // diagonal, scaled by the smallest fluid diagonal over all ranks, once it is known.
  std::vector<double>& excess = fine.excess();
  const std::array<IndexBox, 3> faceBoxes{fine.faceBox(0), fine.faceBox(1), fine.faceBox(2)};
  double smallest = std::numeric_limits<double>::infinity();
  std::size_t c = 0;
  forEachCell(o, [&](int i, int j, int k) {
    double open = 0.0;
    if (fluidCell_[c] != 0) {
      smallest = std::min(smallest, fluidDiagonal(beta, i, j, k));
      for (int d = 0; d < 3; ++d) {
        const auto ud = static_cast<std::size_t>(d);
        const IndexBox& box = faceBoxes[ud];
        const Array3<const double> b = beta[ud].view();
        const auto low = static_cast<std::size_t>(box.linearIndex(i, j, k));
        const auto high = low + static_cast<std::size_t>(box.stride(d));
        if (coupled_[ud][low] == 0) open += b(i, j, k);
        if (coupled_[ud][high] == 0) open += b.shifted(i, j, k, d, 1);
      }
    }
    excess[c++] = open;
  });
  double global = smallest;
  MPI_Allreduce(&smallest, &global, 1, MPI_DOUBLE, MPI_MIN, domain_.comm());
  for (std::size_t cell = 0; cell < excess.size(); ++cell) {
    if (fluidCell_[cell] == 0) excess[cell] = solidDiagonalFraction * global;
  }
  fine.updateDiagonal();
  // The coefficients changed under both of the finest level's matrices.
  markChanged(matrix_.get());
  markChanged(levelShells_.back().get());
}

void PressureSolver::coarsenStencils() {
  for (std::size_t l = levels_.size() - 1; l-- > 0;) {
    levels_[l]->coarsen(*levels_[l + 1], correctionScale_);
    markChanged(levelShells_[l].get());
  }
  levels_.front()->assemble(coarseMatrix_);
  PC pc = nullptr;
  KSP coarse = nullptr;
  SLOSH6_PETSC(KSPGetPC(ksp_.get(), &pc));
  SLOSH6_PETSC(PCMGGetCoarseSolve(pc, &coarse));
  SLOSH6_PETSC(KSPSetOperators(coarse, levelShells_.front().get(), coarseMatrix_.get()));
}

void PressureSolver::readCorrectionScale() {
  PetscBool given = PETSC_FALSE;
  SLOSH6_PETSC(
      PetscOptionsGetReal(nullptr, "pressure_", "-mg_correction_scale", &correctionScale_, &given));
  if (!given) correctionScale_ = defaultCorrectionScale;
  if (!(correctionScale_ >= 1.0 && correctionScale_ <= 4.0)) {
    throw PetscFailure(
        "PETSc option -pressure_mg_correction_scale must lie in [1, 4] (1: plain "
        "Galerkin coarse operators), got " +
        std::to_string(correctionScale_));
  }
}

void PressureSolver::scaleCoarseOperators() {
  // Level 0 is the coarsest; level l's operator becomes G_l / s^(L-1-l) for the Galerkin
  // products G_l that PCMG computed from the unscaled finer operators, i.e. each coarse
  // operator is P^T A P / s of the (scaled) operator above it. The levels' Jacobi
  // diagonals, Chebyshev eigenvalue estimates and the coarsest LU are redone by PETSc on
  // their next use, as the matrices' states changed.
  if (correctionScale_ == 1.0) return;
  PC pc = nullptr;
  SLOSH6_PETSC(KSPGetPC(ksp_.get(), &pc));
  PetscInt levels = 0;
  SLOSH6_PETSC(PCMGGetLevels(pc, &levels));
  double scale = 1.0;
  for (PetscInt l = levels - 2; l >= 0; --l) {
    scale /= correctionScale_;
    KSP smoother = nullptr;
    Mat operatorMatrix = nullptr, preconditionerMatrix = nullptr;
    SLOSH6_PETSC(PCMGGetSmoother(pc, l, &smoother));
    SLOSH6_PETSC(KSPGetOperators(smoother, &operatorMatrix, &preconditionerMatrix));
    SLOSH6_PETSC(MatScale(operatorMatrix, scale));
    if (preconditionerMatrix != operatorMatrix) {
      SLOSH6_PETSC(MatScale(preconditionerMatrix, scale));
    }
  }
}

void PressureSolver::attachCoarseNullSpace() {
  // The coarsest Galerkin operator's near null space is the constant on its cells (exact
  // but for the solid rows' tiny diagonals): removed from its right side before the LU.
  if (!coarseNullSpace_) {
    SLOSH6_PETSC(
        MatNullSpaceCreate(domain_.comm(), PETSC_TRUE, 0, nullptr, coarseNullSpace_.out()));
  }
  PC pc = nullptr;
  KSP coarse = nullptr;
  Mat operatorMatrix = nullptr, preconditionerMatrix = nullptr;
  SLOSH6_PETSC(KSPGetPC(ksp_.get(), &pc));
  SLOSH6_PETSC(PCMGGetCoarseSolve(pc, &coarse));
  SLOSH6_PETSC(KSPGetOperators(coarse, &operatorMatrix, &preconditionerMatrix));
  for (Mat m : {operatorMatrix, preconditionerMatrix}) {
    SLOSH6_PETSC(MatSetNullSpace(m, coarseNullSpace_.get()));
    SLOSH6_PETSC(MatSetTransposeNullSpace(m, coarseNullSpace_.get()));
  }
}

bool PressureSolver::nearRoundOff(KSPConvergedReason reason, double residual) const {
  // CG stopped by a breakdown (an "indefinite" preconditioner from round-off) when the
  // residual had already come within a factor of the requested reduction: accepted. Any
  // other stop (the iteration limit, a growing residual) is a failed solve.
  const bool breakdown = reason == KSP_DIVERGED_INDEFINITE_PC || reason == KSP_DIVERGED_BREAKDOWN ||
                         reason == KSP_DIVERGED_INDEFINITE_MAT;
  if (!breakdown) return false;
  constexpr double slack = 1e3;
  PetscReal rtol = 0.0, norm = 0.0;
  SLOSH6_PETSC(KSPGetTolerances(ksp_.get(), &rtol, nullptr, nullptr, nullptr));
  SLOSH6_PETSC(VecNorm(rhs_.get(), NORM_2, &norm));
  return residual <= slack * rtol * norm;
}

PressureSolveStats PressureSolver::solve(const std::array<GhostedField, 3>& beta,
                                         const GhostedField& b, GhostedField& p) {
  PressureSolveStats stats;
  if (stencil_) {
    fillFineStencil(beta);
  } else {
    assemble(beta);
  }
  stats.preconditionerRebuilt = rebuildNext_;
  SLOSH6_PETSC(KSPSetReusePreconditioner(ksp_.get(), rebuildNext_ ? PETSC_FALSE : PETSC_TRUE));
  SLOSH6_PETSC(KSPSetOperators(ksp_.get(), matrix_.get(), matrix_.get()));
  b.toGlobal(rhs_.get());
  SLOSH6_PETSC(MatNullSpaceRemove(nullSpace_.get(), rhs_.get()));
  p.toGlobal(solution_.get());
  if (havePrevious_) {
    // previous <- 2 p - previous (the guess), then swapped: solution = guess, previous = p.
    SLOSH6_PETSC(VecAXPBY(previous_.get(), 2.0, -1.0, solution_.get()));
    SLOSH6_PETSC(VecSwap(previous_.get(), solution_.get()));
  } else {
    SLOSH6_PETSC(VecCopy(solution_.get(), previous_.get()));
    havePrevious_ = true;
  }
  if (stats.preconditionerRebuilt && multigrid_) {
    if (stencil_) coarsenStencils();
    SLOSH6_PETSC(KSPSetUp(ksp_.get()));
    attachCoarseNullSpace();
    if (!stencil_) scaleCoarseOperators();
  }
  SLOSH6_PETSC(KSPSolve(ksp_.get(), rhs_.get(), solution_.get()));
  // The decoupled non-fluid rows keep what the coarse corrections put there: p = 0 there.
  SLOSH6_PETSC(VecPointwiseMult(solution_.get(), solution_.get(), fluidMask_.get()));
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  SLOSH6_PETSC(KSPGetConvergedReason(ksp_.get(), &reason));
  PetscInt its = 0;
  SLOSH6_PETSC(KSPGetIterationNumber(ksp_.get(), &its));
  PetscReal residual = 0.0;
  SLOSH6_PETSC(KSPGetResidualNorm(ksp_.get(), &residual));
  if (reason < 0 && !nearRoundOff(reason, residual)) {
    // Collective (every rank has the same reason): the flow's state, or a solver option,
    // leaves the step without a pressure.
    std::ostringstream why;
    why << "pressure solve did not converge (" << KSPConvergedReasons[reason] << " after " << its
        << " iterations, residual " << std::setprecision(3) << residual << ")";
    throw DivergenceError(why.str());
  }
  p.fromGlobal(solution_.get());
  p.updateGhosts();
  stats.iterations = static_cast<int>(its);
  stats.residualNorm = residual;
  const PetscReal* history = nullptr;
  PetscInt recorded = 0;
  SLOSH6_PETSC(KSPGetResidualHistory(ksp_.get(), &history, &recorded));
  stats.initialResidualNorm = recorded > 0 ? history[0] : residual;
  SLOSH6_PETSC(KSPGetTolerances(ksp_.get(), &stats.relativeTolerance, nullptr, nullptr, nullptr));
  if (rebuildNext_) baselineIterations_ = stats.iterations;
  rebuildNext_ =
      rebuildFactor_ <= 1.0 || stats.iterations > rebuildFactor_ * std::max(baselineIterations_, 1);
  return stats;
}

}  // namespace slosh6
