#include "StencilOperator.hpp"

#include <numeric>

namespace slosh6 {
namespace {

/// Cells of a level along each axis from its ranks' shares.
std::array<PetscInt, 3> totalCells(const std::array<std::vector<PetscInt>, 3>& ownership) {
  std::array<PetscInt, 3> n{};
  for (std::size_t d = 0; d < 3; ++d) {
    n[d] = std::accumulate(ownership[d].begin(), ownership[d].end(), PetscInt{0});
  }
  return n;
}

IndexBox faceBox(const IndexBox& owned, int d) {
  IndexBox box = owned;
  ++box.size[static_cast<std::size_t>(d)];
  return box;
}

// MATSHELL callbacks: C entry points, so no exception may leave them.
template <class Call>
PetscErrorCode guarded(Mat mat, Call&& call) {
  const StencilOperator* op = nullptr;
  PetscCall(MatShellGetContext(mat, &op));
  try {
    call(*op);
  } catch (const PetscFailure&) {
    return PETSC_ERR_LIB;
  }
  return 0;
}

PetscErrorCode shellMult(Mat mat, Vec x, Vec y) {
  return guarded(mat, [&](const StencilOperator& op) { op.multiply(x, y); });
}

PetscErrorCode shellResidual(Mat mat, Vec b, Vec x, Vec r) {
  return guarded(mat, [&](const StencilOperator& op) { op.residual(b, x, r); });
}

PetscErrorCode shellDiagonal(Mat mat, Vec d) {
  return guarded(mat, [&](const StencilOperator& op) { op.diagonal(d); });
}

}  // namespace

StencilOperator::StencilOperator(MPI_Comm comm,
                                 const std::array<std::vector<PetscInt>, 3>& ownership)
    : comm_(comm), ownership_(ownership) {
  const std::array<PetscInt, 3> n = totalCells(ownership);
  SLOSH6_PETSC(DMDACreate3d(
      comm_, DM_BOUNDARY_GHOSTED, DM_BOUNDARY_GHOSTED, DM_BOUNDARY_GHOSTED, DMDA_STENCIL_STAR, n[0],
      n[1], n[2], static_cast<PetscInt>(ownership[0].size()),
      static_cast<PetscInt>(ownership[1].size()), static_cast<PetscInt>(ownership[2].size()), 1, 1,
      ownership[0].data(), ownership[1].data(), ownership[2].data(), dm_.out()));
  SLOSH6_PETSC(DMSetUp(dm_.get()));
  PetscInt x = 0, y = 0, z = 0, m = 0, q = 0, p = 0;
  SLOSH6_PETSC(DMDAGetCorners(dm_.get(), &x, &y, &z, &m, &q, &p));
  owned_ = {{static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)},
            {static_cast<int>(m), static_cast<int>(q), static_cast<int>(p)}};
  for (int d = 0; d < 3; ++d) {
    face_[static_cast<std::size_t>(d)].assign(faceBox(owned_, d).count(), 0.0);
  }
  excess_.assign(owned_.count(), 0.0);
  diagonal_.assign(owned_.count(), 0.0);
  SLOSH6_PETSC(DMCreateLocalVector(dm_.get(), local_.out()));
  PetscInt localSize = 0;
  SLOSH6_PETSC(VecGetLocalSize(local_.get(), &localSize));
  if (localSize != static_cast<PetscInt>(owned_.grown(1).count())) {
    throw PetscFailure("StencilOperator: the DMDA's ghosted box is not the owned box grown by one");
  }
  // The ghosts beyond the outer boundary are never filled; their faces' coefficients are 0.
  SLOSH6_PETSC(VecSet(local_.get(), 0.0));
}

std::array<std::vector<PetscInt>, 3> StencilOperator::coarseOwnership(int minCells) const {
  std::array<std::vector<PetscInt>, 3> coarse;
  const std::array<PetscInt, 3> n = totalCells(ownership_);
  for (std::size_t d = 0; d < 3; ++d) {
    if (n[d] / 2 < minCells) return {};
    for (PetscInt share : ownership_[d]) {
      if (share % 2 != 0 || share < 2) return {};
      coarse[d].push_back(share / 2);
    }
  }
  return coarse;
}

std::size_t StencilOperator::faceIndex(int d, int i, int j, int k) const {
  return static_cast<std::size_t>(faceBox(owned_, d).linearIndex(i, j, k));
}

void StencilOperator::updateDiagonal() {
  const IndexBox& o = owned_;
  std::size_t c = 0;
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i, ++c) {
        double sum = 0.0;
        for (int d = 0; d < 3; ++d) {
          const std::vector<double>& a = face_[static_cast<std::size_t>(d)];
          std::array<int, 3> high{i, j, k};
          ++high[static_cast<std::size_t>(d)];
          sum += a[faceIndex(d, i, j, k)];
          sum += a[faceIndex(d, high[0], high[1], high[2])];
        }
        diagonal_[c] = excess_[c] + sum;
      }
    }
  }
}

void StencilOperator::coarsen(const StencilOperator& fine, double correctionScale) {
  const double w = 1.0 / correctionScale;
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const IndexBox box = faceBox(owned_, d);
    // The two axes across face direction d: the four fine faces of a coarse face.
    const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
    std::size_t f = 0;
    for (int k = box.start[2]; k < box.start[2] + box.size[2]; ++k) {
      for (int j = box.start[1]; j < box.start[1] + box.size[1]; ++j) {
        for (int i = box.start[0]; i < box.start[0] + box.size[0]; ++i, ++f) {
          double sum = 0.0;
          for (int a = 0; a < 2; ++a) {
            for (int b = 0; b < 2; ++b) {
              std::array<int, 3> child{2 * i, 2 * j, 2 * k};
              child[static_cast<std::size_t>(t1)] += a;
              child[static_cast<std::size_t>(t2)] += b;
              sum += fine.face_[ud][fine.faceIndex(d, child[0], child[1], child[2])];
            }
          }
          face_[ud][f] = w * sum;
        }
      }
    }
  }
  const IndexBox& o = owned_;
  std::size_t c = 0;
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i, ++c) {
        double sum = 0.0;
        for (int child = 0; child < 8; ++child) {
          sum += fine.excess_[static_cast<std::size_t>(fine.owned_.linearIndex(
              2 * i + (child & 1), 2 * j + ((child >> 1) & 1), 2 * k + (child >> 2)))];
        }
        excess_[c] = w * sum;
      }
    }
  }
  updateDiagonal();
}

template <class Out>
void StencilOperator::sweep(Vec x, Out&& out) const {
  SLOSH6_PETSC(DMGlobalToLocalBegin(dm_.get(), x, INSERT_VALUES, local_.get()));
  SLOSH6_PETSC(DMGlobalToLocalEnd(dm_.get(), x, INSERT_VALUES, local_.get()));
  const VecReadArray ghosted(local_.get());
  const std::ptrdiff_t m = owned_.size[0], n = owned_.size[1], p = owned_.size[2];
  const std::ptrdiff_t sy = m + 2, sz = (m + 2) * (n + 2);  // ghosted box: owned +- 1
  const double* ax = face_[0].data();
  const double* ay = face_[1].data();
  const double* az = face_[2].data();
  for (std::ptrdiff_t k = 0; k < p; ++k) {
    for (std::ptrdiff_t j = 0; j < n; ++j) {
      const std::ptrdiff_t row = (k * n + j) * m;
      const double* xc = ghosted.data() + (k + 1) * sz + (j + 1) * sy + 1;
      const double* fx = ax + (k * n + j) * (m + 1);
      const double* fy = ay + (k * (n + 1) + j) * m;
      const double* fz = az + row;
      const double* dc = diagonal_.data() + row;
      for (std::ptrdiff_t i = 0; i < m; ++i) {
        const double ax_ = dc[i] * xc[i] - fx[i] * xc[i - 1] - fx[i + 1] * xc[i + 1] -
                           fy[i] * xc[i - sy] - fy[i + m] * xc[i + sy] - fz[i] * xc[i - sz] -
                           fz[i + m * n] * xc[i + sz];
        out(row + i, ax_);
      }
    }
  }
}

void StencilOperator::multiply(Vec x, Vec y) const {
  const VecWriteArray out(y);
  PetscScalar* yd = out.data();
  sweep(x, [yd](std::ptrdiff_t c, double value) { yd[c] = value; });
}

void StencilOperator::residual(Vec b, Vec x, Vec r) const {
  const VecReadArray right(b);
  const VecWriteArray out(r);
  const PetscScalar* bd = right.data();
  PetscScalar* rd = out.data();
  sweep(x, [bd, rd](std::ptrdiff_t c, double value) { rd[c] = bd[c] - value; });
}

void StencilOperator::diagonal(Vec d) const {
  const VecWriteArray out(d);
  std::copy(diagonal_.begin(), diagonal_.end(), out.data());
}

MatHandle StencilOperator::createShell() const {
  const auto local = static_cast<PetscInt>(owned_.count());
  MatHandle shell;
  SLOSH6_PETSC(MatCreateShell(comm_, local, local, PETSC_DETERMINE, PETSC_DETERMINE,
                              const_cast<StencilOperator*>(this), shell.out()));
  SLOSH6_PETSC(
      MatShellSetOperation(shell.get(), MATOP_MULT, reinterpret_cast<void (*)(void)>(&shellMult)));
  SLOSH6_PETSC(MatShellSetOperation(shell.get(), MATOP_RESIDUAL,
                                    reinterpret_cast<void (*)(void)>(&shellResidual)));
  SLOSH6_PETSC(MatShellSetOperation(shell.get(), MATOP_GET_DIAGONAL,
                                    reinterpret_cast<void (*)(void)>(&shellDiagonal)));
  SLOSH6_PETSC(MatSetOption(shell.get(), MAT_SYMMETRIC, PETSC_TRUE));
  return shell;
}

MatHandle StencilOperator::assemble() const {
  MatHandle a;
  SLOSH6_PETSC(DMCreateMatrix(dm_.get(), a.out()));
  const std::array<PetscInt, 3> n = totalCells(ownership_);
  const IndexBox& o = owned_;
  std::size_t c = 0;
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i, ++c) {
        MatStencil row{};
        row.i = i;
        row.j = j;
        row.k = k;
        std::array<MatStencil, 7> cols{};
        std::array<PetscScalar, 7> values{};
        std::size_t count = 0;
        cols[count] = row;
        values[count++] = diagonal_[c];
        for (int d = 0; d < 3; ++d) {
          for (int side : {0, 1}) {
            std::array<int, 3> nb{i, j, k};
            nb[static_cast<std::size_t>(d)] += side == 0 ? -1 : 1;
            if (nb[static_cast<std::size_t>(d)] < 0 ||
                nb[static_cast<std::size_t>(d)] >= n[static_cast<std::size_t>(d)]) {
              continue;
            }
            std::array<int, 3> f{i, j, k};
            f[static_cast<std::size_t>(d)] += side;
            cols[count].i = nb[0];
            cols[count].j = nb[1];
            cols[count].k = nb[2];
            values[count++] = -face_[static_cast<std::size_t>(d)][faceIndex(d, f[0], f[1], f[2])];
          }
        }
        SLOSH6_PETSC(MatSetValuesStencil(a.get(), 1, &row, static_cast<PetscInt>(count),
                                         cols.data(), values.data(), INSERT_VALUES));
      }
    }
  }
  SLOSH6_PETSC(MatAssemblyBegin(a.get(), MAT_FINAL_ASSEMBLY));
  SLOSH6_PETSC(MatAssemblyEnd(a.get(), MAT_FINAL_ASSEMBLY));
  return a;
}

MatHandle StencilOperator::prolongationFrom(const StencilOperator& coarse) const {
  const auto rows = static_cast<PetscInt>(owned_.count());
  const auto cols = static_cast<PetscInt>(coarse.owned_.count());
  MatHandle prolongation;
  SLOSH6_PETSC(MatCreateAIJ(comm_, rows, cols, PETSC_DETERMINE, PETSC_DETERMINE, 1, nullptr, 0,
                            nullptr, prolongation.out()));
  PetscInt rowStart = 0, colStart = 0;
  SLOSH6_PETSC(MatGetOwnershipRange(prolongation.get(), &rowStart, nullptr));
  SLOSH6_PETSC(MatGetOwnershipRangeColumn(prolongation.get(), &colStart, nullptr));
  const IndexBox& o = owned_;
  PetscInt row = rowStart;
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i, ++row) {
        // The parent is owned by this rank (coarseOwnership halves every share).
        const PetscInt col =
            colStart + static_cast<PetscInt>(coarse.owned_.linearIndex(i / 2, j / 2, k / 2));
        const PetscScalar one = 1.0;
        SLOSH6_PETSC(MatSetValues(prolongation.get(), 1, &row, 1, &col, &one, INSERT_VALUES));
      }
    }
  }
  SLOSH6_PETSC(MatAssemblyBegin(prolongation.get(), MAT_FINAL_ASSEMBLY));
  SLOSH6_PETSC(MatAssemblyEnd(prolongation.get(), MAT_FINAL_ASSEMBLY));
  return prolongation;
}

}  // namespace slosh6
