#pragma once
/*
 * PressureSolver: the variable-coefficient Poisson equation of the projection step,
 *   sum over the faces f of cell c of  beta_f (p_c - p_nb(f)) = b_c,
 *   beta_f = A_f / rho_f   (face aperture over face density),
 * i.e. -h div(A/rho grad p) = b, on the fluid cells of one tank (cells with open volume
 * and at least one open face; other rows are decoupled, with b = 0 and p = 0). The operator is
 * symmetric positive semi-definite with the constant on the fluid cells as its null
 * space (closed tank: pure Neumann), which is attached to the matrix and removed from b
 * (and, in the multigrid, from the coarsest level's right side; the smoothers work on a
 * copy of the matrix without it). The nonzero pattern is the geometry's and fixed: it is
 * set once (MatSetPreallocationCOOLocal) and the values are written in one call per step.
 *
 * Solved with PETSc KSP on the tank's DMDA: CG preconditioned by geometric multigrid
 * (PCMG, piecewise-constant transfer, Galerkin coarse operators divided by an
 * over-correction factor, -pressure_mg_correction_scale, default 1.8; W-cycles with two
 * Chebyshev-Jacobi sweeps, a single recursion below the levels of fewer than 4096 cells,
 * -pressure_mg_w_cycle_min_cells; LU on the coarsest level, its matrix's pattern and
 * symbolic factorization kept from step to step; as many levels as the grid and its
 * decomposition halve into, at least 3). By default the operator and every level are
 * matrix-free 7-point stencils (StencilOperator: the same coarse operators, computed on the
 * stencil, the product at half the memory traffic of AIJ's: box 64 x 32 x 64, 120 steps,
 * pressure phase 70 -> 48 ms per step at 6.95 iterations either way); with
 * -pressure_mg_operators galerkin the matrix is assembled (AIJ) and PCMG forms the Galerkin
 * products itself, and so it is for any other preconditioner or, on grids that do not
 * coarsen, algebraic multigrid (GAMG). Every choice can be changed through PETSc options
 * with the prefix `pressure_` (e.g. -pressure_pc_type hypre, -pressure_pc_type gamg,
 * -pressure_mg_levels_ksp_type richardson). The preconditioner can be
 * reused across steps while it still converges fast: it is rebuilt when the iteration
 * count exceeds `rebuildFactor` times the count right after the last set-up, and before
 * every solve for a factor of 1, the geometric multigrid's default (another
 * preconditioner's is 1.5, its set-up costing several solves): its set-up (coarse
 * stencils, the coarsest LU, no eigenvalue estimates) costs less than one iteration,
 * while a preconditioner one step old costs one to ten more as the interface moves (the
 * capsule at 88 x 88 x 128, first 20 steps: 8.3 iterations per step rebuilt when a solve
 * took more than its set-up's, 5.6 rebuilt every step).
 * Initial guess: the linear extrapolation 2 p^n - p^{n-1} of the last two solutions (the
 * pressure varies smoothly from step to step): on the rectangular tank at 64 x 32 x 64
 * cells 10.4 iterations per step instead of 11.1 from p^n alone (V-cycles of Chebyshev-SOR).
 * The history is dropped when the flow is restored to a saved state.
 */
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "StencilOperator.hpp"
#include "TankDomain.hpp"

namespace slosh6 {

struct PressureSolveStats {
  int iterations = 0;
  double relativeTolerance = 0.0;
  double residualNorm = 0.0;
  double initialResidualNorm = 0.0;  ///< ||b - A x0|| of the initial guess
  bool preconditionerRebuilt = false;
};

class PressureSolver {
 public:
  static constexpr double byPreconditioner = 0.0;
  /// rebuildFactor: set up the preconditioner anew when a solve takes more than this
  /// many times the iterations of the first solve after the previous set-up (1: before
  /// every solve; byPreconditioner: 1 for the geometric multigrid, 1.5 for another).
  PressureSolver(const TankDomain& domain, const GhostedField& openVolume,
                 const std::array<GhostedField, 3>& apertures, double relativeTolerance,
                 double rebuildFactor);

  /// The reuse factor in force (the preconditioner's default where none was given).
  [[nodiscard]] double rebuildFactor() const { return rebuildFactor_; }

  /// Solve for p (owned cells; ghosts updated) with face coefficients beta (ghosted face
  /// fields: beta[d](i,j,k) on the low face of cell (i,j,k) along d) and right side b.
  PressureSolveStats solve(const std::array<GhostedField, 3>& beta, const GhostedField& b,
                           GhostedField& p);

  /// Forget the previous solutions (the next guess is the given p alone).
  void forgetHistory() { havePrevious_ = false; }
  /// The solution before the last (the extrapolation's history; a pressure-DMDA global
  /// vector), or null when there is none; and setting it (a checkpoint read back).
  [[nodiscard]] Vec history() const { return havePrevious_ ? previous_.get() : nullptr; }
  [[nodiscard]] Vec historyStorage() { return previous_.get(); }
  void historyRestored() { havePrevious_ = true; }

  /// Mark a cell as part of the fluid for the operator (open volume and an open face).
  [[nodiscard]] bool isFluid(int i, int j, int k) const;

 private:
  /// visit(i, j, k, d, side) for each entry of the owned rows: d the axis and side the
  /// face (0 low, 1 high) of an off-diagonal entry; for the diagonal d = -1 (fluid row) or
  /// -2 (decoupled row).
  template <class Visit>
  void forEachEntry(Visit&& visit) const;
  void preallocate();
  void assemble(const std::array<GhostedField, 3>& beta);
  /// The stencil hierarchy (finest level on the pressure DMDA's ownership), as deep as the
  /// grid and its decomposition halve; false if that gives fewer than 3 levels.
  bool buildStencilHierarchy();
  void markCoupledFaces();
  [[nodiscard]] bool stencilOperatorsWanted() const;
  /// -pressure_pc_type is mg or not given (this multigrid, not another preconditioner).
  [[nodiscard]] static bool geometricMultigridRequested();
  void setupGalerkinMultigrid(PC pc, int levels);
  void setupStencilMultigrid(PC pc);
  void setMultigridDefaults();
  /// W-cycles, V below the small levels (-pressure_mg_w_cycle_min_cells).
  void setCycleTypes(PC pc) const;
  void fillFineStencil(const std::array<GhostedField, 3>& beta);
  void coarsenStencils();
  void attachCoarseNullSpace();
  void readCorrectionScale();
  void scaleCoarseOperators();
  [[nodiscard]] bool nearRoundOff(KSPConvergedReason reason, double residual) const;

  const TankDomain& domain_;
  const GhostedField& openVolume_;
  const std::array<GhostedField, 3>& apertures_;
  double rebuildFactor_;
  MatHandle matrix_;
  std::vector<PetscScalar> values_;          ///< the matrix's entries in the order of forEachEntry
  std::vector<std::size_t> solidDiagonals_;  ///< positions in values_ of decoupled rows' diagonals
  /// matrix_'s values without its null space, for the finest multigrid smoother (multigrid only)
  MatHandle smootherMatrix_;
  KspHandle ksp_;
  VecHandle rhs_, solution_, nullVector_, previous_, fluidMask_;  ///< mask: 1 on fluid cells
  bool havePrevious_ = false;  ///< previous_ holds the solution before the last one
  NullSpaceHandle nullSpace_;
  NullSpaceHandle coarseNullSpace_;  ///< the constant on the coarsest multigrid level
  bool multigrid_ = false;
  /// Multigrid on matrix-free stencil levels (StencilOperator) instead of PCMG's Galerkin
  /// products of the assembled matrix (-pressure_mg_operators stencil | galerkin).
  bool stencil_ = false;
  std::vector<std::unique_ptr<StencilOperator>> levels_;  ///< [0] the coarsest
  std::vector<MatHandle> levelShells_;    ///< each level's operator; the finest without null space
  std::vector<MatHandle> prolongations_;  ///< [l]: from level l to l + 1
  MatHandle coarseMatrix_;                ///< the coarsest level assembled, for its LU
  /// Faces that couple two fluid cells, on the finest level's face boxes (StencilOperator::face)
  std::array<std::vector<std::uint8_t>, 3> coupled_;
  std::vector<std::uint8_t> fluidCell_;  ///< owned cells, i fastest
  /// divisor of each Galerkin coarse operator (-pressure_mg_correction_scale)
  PetscReal correctionScale_ = 1.0;
  int baselineIterations_ = -1;
  std::vector<PetscReal> residualHistory_;  ///< CG's residual norms, the initial one first
  bool rebuildNext_ = true;
};

}  // namespace slosh6
