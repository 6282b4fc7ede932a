// Pressure Poisson solver on the decomposed tank grid: the solution satisfies the
// discrete operator to the solver tolerance, with a 1000:1 coefficient jump, and is the
// same on every rank count.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "FlowFields.hpp"
#include "PressureSolver.hpp"

namespace slosh6 {
namespace {

UniformGrid cube(int n) {
  UniformGrid g;
  g.n = {n, n, n};
  g.h = 1.0 / n;
  g.origin = Vec3::Zero();
  return g;
}

/// Open box with one solid layer all round.
void openBox(const TankDomain& d, GhostedField& volume, std::array<GhostedField, 3>& apertures) {
  const auto& n = d.grid().n;
  const IndexBox& g = d.ghosted();
  for (int k = g.start[2]; k < g.start[2] + g.size[2]; ++k) {
    for (int j = g.start[1]; j < g.start[1] + g.size[1]; ++j) {
      for (int i = g.start[0]; i < g.start[0] + g.size[0]; ++i) {
        const auto inside = [&](int a, int b, int c) {
          return a >= 1 && b >= 1 && c >= 1 && a < n[0] - 1 && b < n[1] - 1 && c < n[2] - 1;
        };
        volume(i, j, k) = inside(i, j, k) ? 1.0 : 0.0;
        apertures[0](i, j, k) = inside(i, j, k) && inside(i - 1, j, k) ? 1.0 : 0.0;
        apertures[1](i, j, k) = inside(i, j, k) && inside(i, j - 1, k) ? 1.0 : 0.0;
        apertures[2](i, j, k) = inside(i, j, k) && inside(i, j, k - 1) ? 1.0 : 0.0;
      }
    }
  }
}

/// Apply the operator sum_f beta_f (p_c - p_nb) on the owned fluid cells.
double applyAt(const std::array<GhostedField, 3>& beta, const GhostedField& p, int i, int j,
               int k) {
  double r = 0.0;
  for (int d = 0; d < 3; ++d) {
    const auto b = beta[static_cast<std::size_t>(d)].view();
    r += b(i, j, k) * (p(i, j, k) - p.view().shifted(i, j, k, d, -1));
    r += b.shifted(i, j, k, d, 1) * (p(i, j, k) - p.view().shifted(i, j, k, d, 1));
  }
  return r;
}

TEST(PressureSolver, SolvesVariableCoefficientNeumannProblem) {
  const TankDomain domain(MPI_COMM_WORLD, cube(24), 3);
  GhostedField volume(domain);
  std::array<GhostedField, 3> apertures{GhostedField(domain), GhostedField(domain),
                                        GhostedField(domain)};
  openBox(domain, volume, apertures);
  // beta = A/rho with rho jumping 1000:1 across z = 0.5 (liquid below).
  std::array<GhostedField, 3> beta{GhostedField(domain), GhostedField(domain),
                                   GhostedField(domain)};
  const UniformGrid& grid = domain.grid();
  for (int d = 0; d < 3; ++d) {
    auto& bd = beta[static_cast<std::size_t>(d)].field().values();
    const auto& ad = apertures[static_cast<std::size_t>(d)].field().values();
    const IndexBox& g = domain.ghosted();
    std::size_t idx = 0;
    for (int k = g.start[2]; k < g.start[2] + g.size[2]; ++k) {
      for (int j = g.start[1]; j < g.start[1] + g.size[1]; ++j) {
        for (int i = g.start[0]; i < g.start[0] + g.size[0]; ++i, ++idx) {
          const double z = grid.faceCentre(d, i, j, k).z();
          bd[idx] = ad[idx] / (z < 0.5 ? 1000.0 : 1.0);
        }
      }
    }
  }
  // Manufactured right side: b = L p* for a smooth p*, made compatible by the solver.
  GhostedField exact(domain), b(domain), p(domain);
  const IndexBox& g = domain.ghosted();
  for (int k = g.start[2]; k < g.start[2] + g.size[2]; ++k) {
    for (int j = g.start[1]; j < g.start[1] + g.size[1]; ++j) {
      for (int i = g.start[0]; i < g.start[0] + g.size[0]; ++i) {
        const Vec3 x = grid.cellCentre(i, j, k);
        exact(i, j, k) = std::cos(3.0 * x.x()) * std::sin(2.0 * x.y() + x.z());
      }
    }
  }
  PressureSolver solver(domain, volume, apertures, 1e-10, 1.5);
  const IndexBox& o = domain.owned();
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i) {
        b(i, j, k) = solver.isFluid(i, j, k) ? applyAt(beta, exact, i, j, k) : 0.0;
      }
    }
  }
  const PressureSolveStats s = solver.solve(beta, b, p);
  EXPECT_GT(s.iterations, 0);
  // The solution satisfies the operator: residual relative to b, bounded by the solver's
  // relative tolerance 1e-10 times the conditioning slack of the unpreconditioned norm.
  double residual = 0.0, norm = 0.0;
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i) {
        if (!solver.isFluid(i, j, k)) continue;
        residual = std::max(residual, std::abs(applyAt(beta, p, i, j, k) - b(i, j, k)));
        norm = std::max(norm, std::abs(b(i, j, k)));
      }
    }
  }
  double global[2] = {residual, norm}, out[2] = {0, 0};
  MPI_Allreduce(global, out, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_LT(out[0], 1e-7 * out[1]);
  // A second solve from the converged answer alone (no extrapolation) reuses the
  // preconditioner and takes few steps.
  solver.forgetHistory();
  const PressureSolveStats again = solver.solve(beta, b, p);
  EXPECT_FALSE(again.preconditionerRebuilt);
  EXPECT_LE(again.iterations, 2);
  // Right sides growing linearly, 2 b then 3 b: the last solution is the linear
  // extrapolation of the two before it, so its initial guess is already converged and it
  // takes few steps too (from 2 p alone the residual would have to fall by 1e-10 / 3).
  const auto scaleRightSide = [&](double factor) {
    for (double& v : b.field().values()) v *= factor;
  };
  scaleRightSide(2.0);
  (void)solver.solve(beta, b, p);
  scaleRightSide(1.5);
  const PressureSolveStats extrapolated = solver.solve(beta, b, p);
  EXPECT_LE(extrapolated.iterations, 2);
}

/// Sphere of fluid cells (centre inside radius 0.45 of the unit cube's centre; faces open
/// between two fluid cells) in a solid shell, liquid (rho 1000) below z = 0.5 and gas
/// (rho 1) above: the cut-cell tank's operator without the cut cells. Returns the
/// iterations of CG to the default relative tolerance from a zero guess, with a smooth
/// manufactured right side, and checks that the solution is zero in the solid cells.
/// The preconditioner's reuse is the solver's choice for the preconditioner in use.
struct SphereSolve {
  int iterations = 0;
  double rebuildFactor = 0.0;
};
SphereSolve sphereSolve(int n) {
  const TankDomain domain(MPI_COMM_WORLD, cube(n), 3);
  const UniformGrid& grid = domain.grid();
  const IndexBox& g = domain.ghosted();
  const auto fluid = [&](int i, int j, int k) {
    const Vec3 x = grid.cellCentre(i, j, k) - Vec3(0.5, 0.5, 0.5);
    constexpr double radius = 0.45;
    return i >= 0 && j >= 0 && k >= 0 && i < n && j < n && k < n && x.norm() < radius;
  };
  GhostedField volume(domain), exact(domain), b(domain), p(domain);
  std::array<GhostedField, 3> apertures{GhostedField(domain), GhostedField(domain),
                                        GhostedField(domain)};
  std::array<GhostedField, 3> beta{GhostedField(domain), GhostedField(domain),
                                   GhostedField(domain)};
  forEachCell(g, [&](int i, int j, int k) {
    volume(i, j, k) = fluid(i, j, k) ? 1.0 : 0.0;
    const Vec3 x = grid.cellCentre(i, j, k);
    exact(i, j, k) = std::cos(3.0 * x.x()) * std::sin(2.0 * x.y() + x.z());
    for (int d = 0; d < 3; ++d) {
      std::array<int, 3> low{i, j, k};
      low[static_cast<std::size_t>(d)] -= 1;
      const bool open = fluid(i, j, k) && fluid(low[0], low[1], low[2]);
      const double z = grid.faceCentre(d, i, j, k).z();
      apertures[static_cast<std::size_t>(d)](i, j, k) = open ? 1.0 : 0.0;
      beta[static_cast<std::size_t>(d)](i, j, k) = open ? 1.0 / (z < 0.5 ? 1000.0 : 1.0) : 0.0;
    }
  });
  constexpr double defaultTolerance = 1e-7;  // the deck's pressure_tolerance default
  PressureSolver solver(domain, volume, apertures, defaultTolerance,
                        PressureSolver::byPreconditioner);
  forEachCell(domain.owned(), [&](int i, int j, int k) {
    b(i, j, k) = solver.isFluid(i, j, k) ? applyAt(beta, exact, i, j, k) : 0.0;
  });
  const PressureSolveStats s = solver.solve(beta, b, p);
  double solid = 0.0;
  forEachCell(domain.owned(), [&](int i, int j, int k) {
    if (!solver.isFluid(i, j, k)) solid = std::max(solid, std::abs(p(i, j, k)));
  });
  EXPECT_EQ(solid, 0.0) << "pressure left in the solid cells at n = " << n;
  return {s.iterations, solver.rebuildFactor()};
}

int sphereIterations(int n) {
  return sphereSolve(n).iterations;
}

TEST(PressureSolver, IterationsDoNotGrowWithTheGridInASolidShell) {
  // An optimal multigrid's convergence factor does not depend on the grid: the sphere at
  // 16, 32 and 64 cells across (4 to 6 levels) takes 9 iterations on each, the residual
  // contracting by 0.139, 0.155 and 0.164 per iteration; one more iteration on the finest
  // grid is the most such a drift can cost (0.164^9 / 0.139^9 = 4.4 < 1 / 0.164). With
  // the Chebyshev interval from PETSc's eigenvalue estimates the same grids took 16, 20
  // and 23 iterations, and with the solid rows as the identity (1 against 1/rho = 1e-3 in
  // the liquid, pinning the Galerkin coarse operators at the walls) 24, 33 and 50.
  const int coarse = sphereIterations(16);
  const int fine = sphereIterations(64);
  EXPECT_LE(fine, coarse + 1);
}

/// p on the owned cells (i fastest) of a fresh solver in the open box of n cells across:
/// liquid below z = 0.5, gas above, the face coefficients varying smoothly by up to 50 %
/// besides (so that no two terms of a coarse-operator sum are equal and their order shows).
std::vector<double> openBoxSolution(int n) {
  const TankDomain domain(MPI_COMM_WORLD, cube(n), 3);
  const UniformGrid& grid = domain.grid();
  GhostedField volume(domain), b(domain), p(domain);
  std::array<GhostedField, 3> apertures{GhostedField(domain), GhostedField(domain),
                                        GhostedField(domain)};
  std::array<GhostedField, 3> beta{GhostedField(domain), GhostedField(domain),
                                   GhostedField(domain)};
  openBox(domain, volume, apertures);
  forEachCell(domain.ghosted(), [&](int i, int j, int k) {
    for (std::size_t d = 0; d < 3; ++d) {
      const Vec3 x = grid.faceCentre(static_cast<int>(d), i, j, k);
      const double variation = 1.0 + 0.5 * std::sin(7.0 * x.x() + 3.0 * x.y() + 5.0 * x.z());
      beta[d](i, j, k) = apertures[d](i, j, k) * variation / (x.z() < 0.5 ? 1000.0 : 1.0);
    }
  });
  PressureSolver solver(domain, volume, apertures, 1e-10, 1.0);
  forEachCell(domain.owned(), [&](int i, int j, int k) {
    const Vec3 x = grid.cellCentre(i, j, k);
    b(i, j, k) =
        solver.isFluid(i, j, k) ? std::cos(3.0 * x.x()) * std::sin(2.0 * x.y() + x.z()) : 0.0;
  });
  (void)solver.solve(beta, b, p);
  std::vector<double> solution;
  forEachCell(domain.owned(), [&](int i, int j, int k) { solution.push_back(p(i, j, k)); });
  return solution;
}

TEST(PressureSolver, SolutionRepeatsBitwise) {
  // The same problem solved anew gives the same bits on any rank count: no sum in the
  // set-up or the solve may take its terms in the order messages arrive. At 20 cells
  // across, 10-cell shares allow no third matrix-free level, so the assembled Galerkin
  // multigrid serves (levels 20, 10, 5); on a 2 x 2 process grid some coarse cells have
  // children on 3 and 4 ranks. PETSc's default triple product there ("scalable") added
  // the other ranks' parts as their messages arrived: repeated 4-rank runs of the zero-g
  // meniscus differed by 1 ulp in coarse entries and 1e-16 in the wall force
  // (mpi_solver_repeat_4_ranks runs this test on 4 ranks).
  constexpr int repeats = 10;
  const std::vector<double> first = openBoxSolution(20);
  int differing = 0;
  for (int r = 1; r < repeats; ++r) differing += openBoxSolution(20) != first ? 1 : 0;
  int anyRank = 0;
  MPI_Allreduce(&differing, &anyRank, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_EQ(anyRank, 0) << "repeats differing from the first";
}

/// sphereSolve(n) with -pressure_pc_type `type` (the option removed afterwards).
SphereSolve sphereSolveWith(const char* type, int n) {
  SLOSH6_PETSC(PetscOptionsSetValue(nullptr, "-pressure_pc_type", type));
  const SphereSolve s = sphereSolve(n);
  SLOSH6_PETSC(PetscOptionsClearValue(nullptr, "-pressure_pc_type"));
  return s;
}

TEST(PressureSolver, AlgebraicMultigridOnRequest) {
  // Another preconditioner than PCMG gets the assembled matrix alone: none of the
  // geometric multigrid's coarse-grid over-correction, coarsest null space or smoother
  // bounds, which had taken GAMG from 6 to 27 iterations per step on the rectangular tank
  // and crashed hypre. Measured on the sphere at 24 cells across: PCMG 8, GAMG 12 (11 on
  // two ranks), BoomerAMG 5 iterations; GAMG with the over-corrected levels took 30, and
  // the bound, twice PCMG's count, fails there.
  const SphereSolve geometric = sphereSolve(24);
  const SphereSolve gamg = sphereSolveWith(PCGAMG, 24);
  EXPECT_LE(gamg.iterations, 2 * geometric.iterations);
  // Unless told otherwise, the geometric multigrid is set up before every solve (its
  // set-up costs less than an iteration), an algebraic one reused until a solve takes 1.5
  // times its set-up's iterations (its set-up costs several solves).
  EXPECT_EQ(geometric.rebuildFactor, 1.0);
  EXPECT_EQ(gamg.rebuildFactor, 1.5);
#if defined(PETSC_HAVE_HYPRE)
  const SphereSolve hypre = sphereSolveWith(PCHYPRE, 24);
  EXPECT_LE(hypre.iterations, 2 * geometric.iterations);
  EXPECT_EQ(hypre.rebuildFactor, 1.5);
#endif
}

/// The message of the PetscFailure that building a solver on an open box throws with the
/// PETSc option `name` set to `value` (the option removed afterwards), or "" if none.
std::string failureWith(const char* name, const char* value) {
  const TankDomain domain(MPI_COMM_WORLD, cube(16), 3);
  GhostedField volume(domain);
  std::array<GhostedField, 3> apertures{GhostedField(domain), GhostedField(domain),
                                        GhostedField(domain)};
  openBox(domain, volume, apertures);
  SLOSH6_PETSC(PetscOptionsSetValue(nullptr, name, value));
  std::string message;
  try {
    const PressureSolver solver(domain, volume, apertures, 1e-8, 1.0);
  } catch (const PetscFailure& e) {
    message = e.what();
  }
  SLOSH6_PETSC(PetscOptionsClearValue(nullptr, name));
  return message;
}

TEST(PressureSolver, RejectsMultigridOptionsOutOfRange) {
  // Each message names the option and the value given.
  const std::string cycles = failureWith("-pressure_mg_w_cycle_min_cells", "-1");
  EXPECT_NE(cycles.find("-pressure_mg_w_cycle_min_cells"), std::string::npos) << cycles;
  EXPECT_NE(cycles.find("-1"), std::string::npos) << cycles;
  const std::string scale = failureWith("-pressure_mg_correction_scale", "5");
  EXPECT_NE(scale.find("-pressure_mg_correction_scale"), std::string::npos) << scale;
  const std::string operators = failureWith("-pressure_mg_operators", "dense");
  EXPECT_NE(operators.find("'dense'"), std::string::npos) << operators;
  // In range: no failure.
  EXPECT_EQ(failureWith("-pressure_mg_w_cycle_min_cells", "0"), "");
}

}  // namespace
}  // namespace slosh6
