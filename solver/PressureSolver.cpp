#include "PressureSolver.hpp"

#include <algorithm>
#include <string>

namespace slosh6 {
namespace {

/// Default iteration cap; a well-preconditioned CG needs tens of iterations, so hitting
/// this means the solve failed.
constexpr PetscInt maxIterations = 2000;
/// Coarsest multigrid level: at least this many cells along every axis.
constexpr int coarsestCells = 2;
/// Deepest hierarchy tried.
constexpr int maxLevels = 6;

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
  SLOSH6_PETSC(DMCreateMatrix(dm, matrix_.out()));
  SLOSH6_PETSC(MatSetOption(matrix_.get(), MAT_SYMMETRIC, PETSC_TRUE));
  SLOSH6_PETSC(DMCreateGlobalVector(dm, rhs_.out()));
  SLOSH6_PETSC(VecDuplicate(rhs_.get(), solution_.out()));
  SLOSH6_PETSC(VecDuplicate(rhs_.get(), nullVector_.out()));
  SLOSH6_PETSC(VecDuplicate(rhs_.get(), previous_.out()));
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
  SLOSH6_PETSC(VecNormalize(nullVector_.get(), nullptr));
  Vec basis = nullVector_.get();
  SLOSH6_PETSC(MatNullSpaceCreate(domain.comm(), PETSC_FALSE, 1, &basis, nullSpace_.out()));
  SLOSH6_PETSC(MatSetNullSpace(matrix_.get(), nullSpace_.get()));

  SLOSH6_PETSC(KSPCreate(domain.comm(), ksp_.out()));
  SLOSH6_PETSC(KSPSetOptionsPrefix(ksp_.get(), "pressure_"));
  SLOSH6_PETSC(KSPSetType(ksp_.get(), KSPCG));
  PC pc = nullptr;
  SLOSH6_PETSC(KSPGetPC(ksp_.get(), &pc));
  const int levels = multigridLevels(domain.grid().n);
  if (levels >= 3) {
    // Geometric multigrid on the DMDA hierarchy, coarse operators by Galerkin projection
    // (the coefficients jump 1000:1 at the interface): measured 2x faster than GAMG.
    SLOSH6_PETSC(PCSetType(pc, PCMG));
    SLOSH6_PETSC(PCMGSetLevels(pc, levels, nullptr));
    SLOSH6_PETSC(PCMGSetGalerkin(pc, PC_MG_GALERKIN_BOTH));
    // Chebyshev smoothers: PETSc's eigenvalue estimate (from a random vector, so it depends
    // on the decomposition) can undershoot with cut cells enough to make the smoother, and
    // CG's preconditioner, indefinite. A 20 % margin on the largest eigenvalue (PETSc's
    // default is 10 %) keeps it positive.
    defaultOption("-pressure_mg_levels_ksp_chebyshev_esteig", "0,0.1,0,1.2");
    // The coarsest Galerkin operator of a tank without solid cells is singular (pure
    // Neumann): LU breaks down on it, a pseudo-inverse (a few dozen unknowns) does not.
    defaultOption("-pressure_mg_coarse_pc_type", "svd");
  } else {
    SLOSH6_PETSC(PCSetType(pc, PCGAMG));
  }
  SLOSH6_PETSC(
      KSPSetTolerances(ksp_.get(), relativeTolerance, PETSC_DEFAULT, PETSC_DEFAULT, maxIterations));
  SLOSH6_PETSC(KSPSetNormType(ksp_.get(), KSP_NORM_UNPRECONDITIONED));
  SLOSH6_PETSC(KSPSetDM(ksp_.get(), dm));
  SLOSH6_PETSC(KSPSetDMActive(ksp_.get(), PETSC_FALSE));
  SLOSH6_PETSC(KSPSetInitialGuessNonzero(ksp_.get(), PETSC_TRUE));
  SLOSH6_PETSC(KSPSetFromOptions(ksp_.get()));
}

bool PressureSolver::isFluid(int i, int j, int k) const {
  if (!(openVolume_(i, j, k) > 0.0)) return false;
  for (int d = 0; d < 3; ++d) {
    if (apertures_[static_cast<std::size_t>(d)](i, j, k) > 0.0) return true;
    if (apertures_[static_cast<std::size_t>(d)].view().shifted(i, j, k, d, 1) > 0.0) return true;
  }
  return false;
}

void PressureSolver::assemble(const std::array<GhostedField, 3>& beta) {
  Mat a = matrix_.get();
  const IndexBox& o = domain_.owned();
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i) {
        MatStencil row{};
        row.i = i;
        row.j = j;
        row.k = k;
        std::array<MatStencil, 7> cols{};
        std::array<PetscScalar, 7> values{};
        PetscInt count = 0;
        double diagonal = 0.0;
        const bool fluid = isFluid(i, j, k);
        for (int d = 0; fluid && d < 3; ++d) {
          for (int side : {0, 1}) {
            const double b = beta[static_cast<std::size_t>(d)].view().shifted(i, j, k, d, side);
            if (!(b > 0.0)) continue;
            MatStencil nb = row;
            (d == 0 ? nb.i : d == 1 ? nb.j : nb.k) += side == 0 ? -1 : 1;
            cols[static_cast<std::size_t>(count)] = nb;
            values[static_cast<std::size_t>(count++)] = -b;
            diagonal += b;
          }
        }
        cols[static_cast<std::size_t>(count)] = row;
        values[static_cast<std::size_t>(count++)] = fluid ? diagonal : 1.0;
        SLOSH6_PETSC(
            MatSetValuesStencil(a, 1, &row, count, cols.data(), values.data(), INSERT_VALUES));
      }
    }
  }
  SLOSH6_PETSC(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY));
  SLOSH6_PETSC(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY));
}

bool PressureSolver::nearRoundOff(double residual) const {
  // CG stopped by a breakdown (an "indefinite" preconditioner from round-off) when the
  // residual had already come within a factor of the requested reduction: accepted.
  constexpr double slack = 1e3;
  PetscReal rtol = 0.0, norm = 0.0;
  SLOSH6_PETSC(KSPGetTolerances(ksp_.get(), &rtol, nullptr, nullptr, nullptr));
  SLOSH6_PETSC(VecNorm(rhs_.get(), NORM_2, &norm));
  return residual <= slack * rtol * norm;
}

PressureSolveStats PressureSolver::solve(const std::array<GhostedField, 3>& beta,
                                         const GhostedField& b, GhostedField& p) {
  PressureSolveStats stats;
  assemble(beta);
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
  SLOSH6_PETSC(KSPSolve(ksp_.get(), rhs_.get(), solution_.get()));
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  SLOSH6_PETSC(KSPGetConvergedReason(ksp_.get(), &reason));
  PetscInt its = 0;
  SLOSH6_PETSC(KSPGetIterationNumber(ksp_.get(), &its));
  PetscReal residual = 0.0;
  SLOSH6_PETSC(KSPGetResidualNorm(ksp_.get(), &residual));
  if (reason < 0 && !nearRoundOff(residual)) {
    throw PetscFailure("pressure solve did not converge (KSP reason " +
                       std::to_string(static_cast<int>(reason)) + " after " + std::to_string(its) +
                       " iterations, residual " + std::to_string(residual) + ")");
  }
  p.fromGlobal(solution_.get());
  p.updateGhosts();
  stats.iterations = static_cast<int>(its);
  stats.residualNorm = residual;
  SLOSH6_PETSC(KSPGetTolerances(ksp_.get(), &stats.relativeTolerance, nullptr, nullptr, nullptr));
  if (rebuildNext_) {
    baselineIterations_ = stats.iterations;
    rebuildNext_ = false;
  } else if (stats.iterations > rebuildFactor_ * std::max(baselineIterations_, 1)) {
    rebuildNext_ = true;
  }
  return stats;
}

}  // namespace slosh6
