// The matrix-free pressure stencil against the assembled matrix (product, residual,
// diagonal) and its coarse levels against PETSc's Galerkin product P^T A P, on any rank
// count; and the process grid's choice of cuts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "StencilOperator.hpp"
#include "TankDomain.hpp"

namespace slosh6 {
namespace {

/// A coefficient in [0.1, 1.1) from a global position, 0 for about one in eight: the same
/// on every decomposition.
double coefficient(int salt, int i, int j, int k) {
  std::uint32_t x = static_cast<std::uint32_t>(((salt * 73 + i) * 101 + j) * 103 + k);
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  if (x % 8 == 0) return 0.0;
  return 0.1 + static_cast<double>(x % 1000) / 1000.0;
}

/// Ownership ranges of PETSc's own decomposition of n cells on MPI_COMM_WORLD.
std::array<std::vector<PetscInt>, 3> worldOwnership(const std::array<int, 3>& n) {
  DmHandle dm;
  SLOSH6_PETSC(DMDACreate3d(MPI_COMM_WORLD, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE,
                            DMDA_STENCIL_STAR, n[0], n[1], n[2], PETSC_DECIDE, PETSC_DECIDE,
                            PETSC_DECIDE, 1, 1, nullptr, nullptr, nullptr, dm.out()));
  SLOSH6_PETSC(DMSetUp(dm.get()));
  PetscInt ranks[3] = {0, 0, 0};
  const PetscInt* ranges[3] = {nullptr, nullptr, nullptr};
  SLOSH6_PETSC(DMDAGetInfo(dm.get(), nullptr, nullptr, nullptr, nullptr, &ranks[0], &ranks[1],
                           &ranks[2], nullptr, nullptr, nullptr, nullptr, nullptr, nullptr));
  SLOSH6_PETSC(DMDAGetOwnershipRanges(dm.get(), &ranges[0], &ranges[1], &ranges[2]));
  std::array<std::vector<PetscInt>, 3> out;
  for (std::size_t d = 0; d < 3; ++d) out[d].assign(ranges[d], ranges[d] + ranks[d]);
  return out;
}

/// Random coefficients, zero on the grid's outer faces (a closed tank), and a small excess.
void fillRandom(StencilOperator& op, const std::array<int, 3>& n) {
  const IndexBox& o = op.owned();
  for (int d = 0; d < 3; ++d) {
    IndexBox box = o;
    ++box.size[static_cast<std::size_t>(d)];
    std::size_t f = 0;
    for (int k = box.start[2]; k < box.start[2] + box.size[2]; ++k) {
      for (int j = box.start[1]; j < box.start[1] + box.size[1]; ++j) {
        for (int i = box.start[0]; i < box.start[0] + box.size[0]; ++i, ++f) {
          const std::array<int, 3> at{i, j, k};
          const int along = at[static_cast<std::size_t>(d)];
          const bool outer = along == 0 || along == n[static_cast<std::size_t>(d)];
          op.face(d)[f] = outer ? 0.0 : coefficient(d, i, j, k);
        }
      }
    }
  }
  std::size_t c = 0;
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i, ++c) {
        op.excess()[c] = coefficient(7, i, j, k) > 0.9 ? 1e-3 : 0.0;
      }
    }
  }
  op.updateDiagonal();
}

/// ||A - B||_F / ||B||_F for two assembled matrices.
double relativeDifference(Mat a, Mat b) {
  MatHandle difference;
  SLOSH6_PETSC(MatDuplicate(a, MAT_COPY_VALUES, difference.out()));
  SLOSH6_PETSC(MatAXPY(difference.get(), -1.0, b, DIFFERENT_NONZERO_PATTERN));
  PetscReal num = 0.0, den = 0.0;
  SLOSH6_PETSC(MatNorm(difference.get(), NORM_FROBENIUS, &num));
  SLOSH6_PETSC(MatNorm(b, NORM_FROBENIUS, &den));
  return num / den;
}

// The stencil's products and the assembled matrix's differ only in the order of seven
// terms of the same sign pattern: round-off, 1e-15 of |y|; 1e-13 leaves room for any
// compiler's contraction into fused multiply-adds.
constexpr double roundOff = 1e-13;

/// The product, residual and diagonal of the stencil on an n grid against its assembly.
void expectMatchesAssembled(const std::array<int, 3>& n) {
  StencilOperator op(MPI_COMM_WORLD, worldOwnership(n));
  fillRandom(op, n);
  const MatHandle shell = op.createShell();
  MatHandle assembled;
  op.assemble(assembled);
  VecHandle x, b, y, reference, r;
  SLOSH6_PETSC(MatCreateVecs(assembled.get(), x.out(), y.out()));
  SLOSH6_PETSC(VecDuplicate(y.get(), reference.out()));
  SLOSH6_PETSC(VecDuplicate(y.get(), b.out()));
  SLOSH6_PETSC(VecDuplicate(y.get(), r.out()));
  PetscRandom random = nullptr;
  SLOSH6_PETSC(PetscRandomCreate(MPI_COMM_WORLD, &random));
  SLOSH6_PETSC(VecSetRandom(x.get(), random));
  SLOSH6_PETSC(VecSetRandom(b.get(), random));
  SLOSH6_PETSC(PetscRandomDestroy(&random));

  SLOSH6_PETSC(MatMult(shell.get(), x.get(), y.get()));
  SLOSH6_PETSC(MatMult(assembled.get(), x.get(), reference.get()));
  PetscReal scale = 0.0, error = 0.0;
  SLOSH6_PETSC(VecNorm(reference.get(), NORM_INFINITY, &scale));
  SLOSH6_PETSC(VecAXPY(y.get(), -1.0, reference.get()));
  SLOSH6_PETSC(VecNorm(y.get(), NORM_INFINITY, &error));
  EXPECT_GT(scale, 0.1);
  EXPECT_LE(error, roundOff * scale);

  SLOSH6_PETSC(MatResidual(shell.get(), b.get(), x.get(), r.get()));
  SLOSH6_PETSC(VecAYPX(reference.get(), -1.0, b.get()));  // b - A x
  SLOSH6_PETSC(VecAXPY(r.get(), -1.0, reference.get()));
  SLOSH6_PETSC(VecNorm(r.get(), NORM_INFINITY, &error));
  EXPECT_LE(error, roundOff * scale);

  SLOSH6_PETSC(MatGetDiagonal(shell.get(), y.get()));
  SLOSH6_PETSC(MatGetDiagonal(assembled.get(), reference.get()));
  SLOSH6_PETSC(VecAXPY(y.get(), -1.0, reference.get()));
  SLOSH6_PETSC(VecNorm(y.get(), NORM_INFINITY, &error));
  EXPECT_EQ(error, 0.0);  // the same numbers copied
}

// On two ranks PETSc cuts the longest axis: each grid below puts the cut across another
// axis, so that the terms across the ranks' faces are checked in x, y and z.
TEST(StencilOperator, MatchesAssembledOperator) {
  for (const std::array<int, 3>& n :
       {std::array<int, 3>{12, 6, 8}, std::array<int, 3>{6, 12, 8}, std::array<int, 3>{8, 6, 12}}) {
    SCOPED_TRACE(::testing::Message() << n[0] << " x " << n[1] << " x " << n[2] << " cells");
    expectMatchesAssembled(n);
  }
}

TEST(StencilOperator, CoarseLevelIsOverCorrectedGalerkinProduct) {
  const std::array<int, 3> n{8, 8, 12};
  StencilOperator fine(MPI_COMM_WORLD, worldOwnership(n));
  const std::array<std::vector<PetscInt>, 3> half = fine.coarseOwnership(2);
  ASSERT_FALSE(half[0].empty());
  StencilOperator coarse(MPI_COMM_WORLD, half);
  fillRandom(fine, n);
  constexpr double scale = 1.8;
  coarse.coarsen(fine, scale);
  MatHandle fineMatrix;
  fine.assemble(fineMatrix);
  const MatHandle prolongation = fine.prolongationFrom(coarse);
  MatHandle galerkin;
  SLOSH6_PETSC(MatPtAP(fineMatrix.get(), prolongation.get(), MAT_INITIAL_MATRIX, PETSC_DEFAULT,
                       galerkin.out()));
  SLOSH6_PETSC(MatScale(galerkin.get(), 1.0 / scale));
  MatHandle coarseMatrix;
  coarse.assemble(coarseMatrix);
  // Sums of 4 faces and 8 excesses in another order than PETSc's: round-off.
  EXPECT_LE(relativeDifference(coarseMatrix.get(), galerkin.get()), roundOff);
}

// Assembling into the matrix of an earlier assembly (the pressure solver's coarsest level,
// every step) gives the new coefficients in the same pattern: the entries equal a fresh
// assembly's bit for bit (the same numbers copied), the nonzero state is unchanged (what
// PETSc keeps the LU's symbolic factorization by), and the matrix object is the same.
TEST(StencilOperator, ReassemblyOverwritesValuesInPlace) {
  const std::array<int, 3> n{8, 6, 12};
  StencilOperator op(MPI_COMM_WORLD, worldOwnership(n));
  fillRandom(op, n);
  MatHandle reused;
  op.assemble(reused);
  const Mat first = reused.get();
  PetscObjectState pattern = 0, after = 0;
  SLOSH6_PETSC(MatGetNonzeroState(reused.get(), &pattern));
  // Other coefficients: the same faces scaled and one face closed (a zero entry, kept).
  for (int d = 0; d < 3; ++d) {
    for (double& a : op.face(d)) a *= 1.0 + 0.5 * d;
  }
  op.face(0)[op.face(0).size() / 2] = 0.0;
  op.updateDiagonal();
  op.assemble(reused);
  MatHandle fresh;
  op.assemble(fresh);
  SLOSH6_PETSC(MatGetNonzeroState(reused.get(), &after));
  EXPECT_EQ(reused.get(), first);
  EXPECT_EQ(after, pattern);
  EXPECT_EQ(relativeDifference(reused.get(), fresh.get()), 0.0);
}

/// The largest amount by which a row's off-diagonal magnitudes exceed its diagonal, relative
/// to the diagonal (negative: every row weakly diagonally dominant), and the smallest diagonal.
std::pair<double, double> worstDominance(Mat a) {
  PetscInt first = 0, last = 0;
  SLOSH6_PETSC(MatGetOwnershipRange(a, &first, &last));
  double worst = -1.0, smallestDiagonal = 1e300;
  for (PetscInt row = first; row < last; ++row) {
    PetscInt count = 0;
    const PetscInt* columns = nullptr;
    const PetscScalar* values = nullptr;
    SLOSH6_PETSC(MatGetRow(a, row, &count, &columns, &values));
    double diagonal = 0.0, offDiagonal = 0.0;
    for (PetscInt e = 0; e < count; ++e) {
      if (columns[e] == row) {
        diagonal = values[e];
      } else {
        offDiagonal += std::abs(values[e]);
      }
    }
    SLOSH6_PETSC(MatRestoreRow(a, row, &count, &columns, &values));
    smallestDiagonal = std::min(smallestDiagonal, diagonal);
    if (diagonal > 0.0) worst = std::max(worst, (offDiagonal - diagonal) / diagonal);
    if (diagonal == 0.0 && offDiagonal > 0.0) worst = 1.0;
  }
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &smallestDiagonal, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return {worst, smallestDiagonal};
}

// The pressure solver's Chebyshev smoother takes [0, 2] as the spectrum of every level's
// Jacobi-scaled operator without estimating it (Gershgorin): every row of the fine and of
// the coarse stencils must have a non-negative diagonal at least the sum of its
// off-diagonal magnitudes. The coarse rows sum the same positive faces in another grouping,
// so round-off (1e-15 of a diagonal) is all the excess may show.
TEST(StencilOperator, EveryLevelIsDiagonallyDominant) {
  const std::array<int, 3> n{8, 8, 16};
  std::vector<std::unique_ptr<StencilOperator>> levels;
  levels.push_back(std::make_unique<StencilOperator>(MPI_COMM_WORLD, worldOwnership(n)));
  fillRandom(*levels.back(), n);
  while (levels.size() < 3) {
    const std::array<std::vector<PetscInt>, 3> coarser = levels.back()->coarseOwnership(2);
    ASSERT_FALSE(coarser[0].empty());
    auto coarse = std::make_unique<StencilOperator>(MPI_COMM_WORLD, coarser);
    coarse->coarsen(*levels.back(), 1.8);
    levels.push_back(std::move(coarse));
  }
  for (const auto& level : levels) {
    MatHandle matrix;
    level->assemble(matrix);
    const auto [worst, smallestDiagonal] = worstDominance(matrix.get());
    EXPECT_LE(worst, roundOff);
    EXPECT_GE(smallestDiagonal, 0.0);
  }
}

TEST(StencilOperator, CoarsensWhileSharesHalve) {
  std::array<std::vector<PetscInt>, 3> ownership = worldOwnership({12, 12, 12});
  int levels = 1;
  while (true) {
    const StencilOperator level(MPI_COMM_WORLD, ownership);
    ownership = level.coarseOwnership(2);
    if (ownership[0].empty()) break;
    ++levels;
  }
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  // One rank: 12 -> 6 -> 3 (3 cells do not halve into 2); two ranks: shares 6 + 6 ->
  // 3 + 3 (odd shares would put a coarse cell's children on two ranks).
  EXPECT_EQ(levels, ranks == 1 ? 3 : 2);
}

TEST(ProcessGrid, CutsAcrossTheFreeSurface) {
  // Rectangular tank 64 x 32 x 64, surface normal z: two ranks split x (cut 32 x 64)
  // rather than z (64 x 32, the same area, but liquid and gas on separate ranks).
  EXPECT_EQ(processGrid({64, 32, 64}, 2, 5, 2), (std::array<int, 3>{2, 1, 1}));
  // No preferred axis: the smallest cut, the first found among equals (z before x).
  EXPECT_EQ(processGrid({64, 32, 64}, 2, 5, -1), (std::array<int, 3>{1, 1, 2}));
  // Four ranks on the capsule's 64 x 64 x 88: 2 x 2 cuts 2 x 64 x 88 against 3 x 64 x 88.
  EXPECT_EQ(processGrid({64, 64, 88}, 4, 5, 2), (std::array<int, 3>{2, 2, 1}));
  // The capsule's 88 x 88 x 128 on two ranks: halves of 88 (44, 22, 11) lose a multigrid
  // level to 88 (44, 22, 11 on one rank) where halves of 128 keep it, so z is cut.
  EXPECT_EQ(processGrid({88, 88, 128}, 2, 5, 2), (std::array<int, 3>{1, 1, 2}));
  // The surface's axis is split when nothing else fits: 8 cells across x and y hold no
  // second share of 5.
  EXPECT_EQ(processGrid({8, 8, 64}, 2, 5, 2), (std::array<int, 3>{1, 1, 2}));
  // Nothing fits: PETSc decides (and reports the share that is too small).
  EXPECT_EQ(processGrid({8, 8, 8}, 2, 5, -1), (std::array<int, 3>{0, 0, 0}));
}

}  // namespace
}  // namespace slosh6
