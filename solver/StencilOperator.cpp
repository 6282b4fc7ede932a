#include "StencilOperator.hpp"

#include <algorithm>
#include <numeric>

#include "FlowFields.hpp"
#include "TankDomain.hpp"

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
    : comm_(comm), ownership_(ownership), exchange_(comm) {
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
    face_[static_cast<std::size_t>(d)].assign(faceBox(d).count(), 0.0);
  }
  excess_.assign(owned_.count(), 0.0);
  diagonal_.assign(owned_.count(), 0.0);
  zeros_.assign(static_cast<std::size_t>(owned_.size[0]), 0.0);
  spanBegin_.assign(static_cast<std::size_t>(owned_.size[1]) * owned_.size[2], 0);
  spanEnd_.assign(spanBegin_.size(), owned_.size[0]);
  createPlaneExchange();
}

PersistentRequests::PersistentRequests(MPI_Comm comm) {
  MPI_Comm_dup(comm, &comm_);
}

PersistentRequests::~PersistentRequests() {
  for (MPI_Request& r : requests_) {
    if (r != MPI_REQUEST_NULL) MPI_Request_free(&r);
  }
  if (comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

void PersistentRequests::receive(double* buffer, int count, int from, int tag) {
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Recv_init(buffer, count, MPI_DOUBLE, from, tag, comm_, &request);
  requests_.push_back(request);
}

void PersistentRequests::send(const double* buffer, int count, int to, int tag) {
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Send_init(buffer, count, MPI_DOUBLE, to, tag, comm_, &request);
  requests_.push_back(request);
}

void PersistentRequests::start() {
  MPI_Startall(static_cast<int>(requests_.size()), requests_.data());
}

void PersistentRequests::wait() {
  MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
}

void StencilOperator::createPlaneExchange() {
  // This rank's position in the process grid.
  std::array<int, 3> at{}, ranks{};
  for (std::size_t d = 0; d < 3; ++d) {
    ranks[d] = static_cast<int>(ownership_[d].size());
    for (PetscInt start = 0; start < owned_.start[d]; ++at[d]) {
      start += ownership_[d][static_cast<std::size_t>(at[d])];
    }
  }
  const std::array<PetscInt, 3> n = totalCells(ownership_);
  struct Neighbour {
    int rank, face, count;
    std::size_t sentAt;
  };
  std::vector<Neighbour> neighbours;
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    for (int side : {0, 1}) {
      const int across = side == 0 ? owned_.start[ud] - 1 : owned_.start[ud] + owned_.size[ud];
      if (across < 0 || across >= n[ud]) continue;
      std::array<int, 3> other = at;
      other[ud] += side == 0 ? -1 : 1;
      IndexBox plane = owned_;  // this rank's cells next to the neighbour
      plane.start[ud] = side == 0 ? owned_.start[ud] : across - 1;
      plane.size[ud] = 1;
      const int face = 2 * d + side;
      ghostPlane_[static_cast<std::size_t>(face)] = static_cast<std::ptrdiff_t>(received_.size());
      received_.resize(received_.size() + plane.count());
      neighbours.push_back(
          {dmdaRank(other, ranks), face, static_cast<int>(plane.count()), sentFrom_.size()});
      forEachCell(plane,
                  [&](int i, int j, int k) { sentFrom_.push_back(owned_.linearIndex(i, j, k)); });
    }
  }
  sent_.resize(sentFrom_.size());
  // The plane across this rank's face 2 d + side is the neighbour's next to its face
  // 2 d + (1 - side), sent with that face as the tag.
  for (const Neighbour& nb : neighbours) {
    exchange_.receive(received_.data() + ghostPlane_[static_cast<std::size_t>(nb.face)], nb.count,
                      nb.rank, nb.face ^ 1);
  }
  for (const Neighbour& nb : neighbours) {
    exchange_.send(sent_.data() + nb.sentAt, nb.count, nb.rank, nb.face);
  }
}

void StencilOperator::packPlanes(Vec x) const {
  const VecReadArray in(x);
  for (std::size_t c = 0; c < sentFrom_.size(); ++c) sent_[c] = in.data()[sentFrom_[c]];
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
  return static_cast<std::size_t>(faceBox(d).linearIndex(i, j, k));
}

StencilOperator::RowFaces StencilOperator::rowFaces(std::ptrdiff_t j, std::ptrdiff_t k) const {
  const std::ptrdiff_t m = owned_.size[0], n = owned_.size[1];
  return {face_[0].data() + (k * n + j) * (m + 1), face_[1].data() + (k * (n + 1) + j) * m,
          face_[2].data() + (k * n + j) * m};
}

void StencilOperator::updateDiagonal() {
  const std::ptrdiff_t m = owned_.size[0], n = owned_.size[1], p = owned_.size[2], up = m * n;
  for (std::ptrdiff_t k = 0; k < p; ++k) {
    for (std::ptrdiff_t j = 0; j < n; ++j) {
      const std::ptrdiff_t r = k * n + j, row = r * m;
      const RowFaces f = rowFaces(j, k);
      std::ptrdiff_t first = m, last = 0;
      for (std::ptrdiff_t i = 0; i < m; ++i) {
        const double sum = f.x[i] + f.x[i + 1] + f.y[i] + f.y[i + m] + f.z[i] + f.z[i + up];
        diagonal_[static_cast<std::size_t>(row + i)] =
            excess_[static_cast<std::size_t>(row + i)] + sum;
        const bool coupled = f.x[i] != 0.0 || f.x[i + 1] != 0.0 || f.y[i] != 0.0 ||
                             f.y[i + m] != 0.0 || f.z[i] != 0.0 || f.z[i + up] != 0.0;
        if (coupled) {
          first = std::min(first, i);
          last = i + 1;
        }
      }
      spanBegin_[static_cast<std::size_t>(r)] = static_cast<int>(std::min(first, last));
      spanEnd_[static_cast<std::size_t>(r)] = static_cast<int>(last);
    }
  }
}

void StencilOperator::coarsen(const StencilOperator& fine, double correctionScale) {
  const double w = 1.0 / correctionScale;
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const IndexBox box = faceBox(d);
    // The two axes across face direction d: the four fine faces of a coarse face.
    const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
    std::size_t f = 0;
    forEachCell(box, [&](int i, int j, int k) {
      double sum = 0.0;
      for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
          std::array<int, 3> child{2 * i, 2 * j, 2 * k};
          child[static_cast<std::size_t>(t1)] += a;
          child[static_cast<std::size_t>(t2)] += b;
          sum += fine.face_[ud][fine.faceIndex(d, child[0], child[1], child[2])];
        }
      }
      face_[ud][f++] = w * sum;
    });
  }
  std::size_t c = 0;
  forEachCell(owned_, [&](int i, int j, int k) {
    double sum = 0.0;
    for (int child = 0; child < 8; ++child) {
      sum += fine.excess_[static_cast<std::size_t>(fine.owned_.linearIndex(
          2 * i + (child & 1), 2 * j + ((child >> 1) & 1), 2 * k + (child >> 2)))];
    }
    excess_[c++] = w * sum;
  });
  updateDiagonal();
}

template <class Out>
void StencilOperator::sweep(Vec x, Out&& out) const {
  const VecReadArray own(x);
  const std::ptrdiff_t m = owned_.size[0], n = owned_.size[1], p = owned_.size[2];
  const double* zeros = zeros_.data();
  for (std::ptrdiff_t k = 0; k < p; ++k) {
    for (std::ptrdiff_t j = 0; j < n; ++j) {
      const std::ptrdiff_t r = k * n + j, row = r * m;
      const double* xc = own.data() + row;
      const double* dc = diagonal_.data() + row;
      const auto first = static_cast<std::ptrdiff_t>(spanBegin_[static_cast<std::size_t>(r)]);
      const auto last = static_cast<std::ptrdiff_t>(spanEnd_[static_cast<std::size_t>(r)]);
      for (std::ptrdiff_t i = 0; i < first; ++i) out(row + i, dc[i] * xc[i]);
      for (std::ptrdiff_t i = last; i < m; ++i) out(row + i, dc[i] * xc[i]);
      if (first >= last) continue;
      // The four neighbouring rows: in x itself, or zeros beyond the owned box.
      const double* xs = j > 0 ? xc - m : zeros;
      const double* xn = j < n - 1 ? xc + m : zeros;
      const double* xb = k > 0 ? xc - m * n : zeros;
      const double* xt = k < p - 1 ? xc + m * n : zeros;
      const RowFaces faces = rowFaces(j, k);
      const double *fx = faces.x, *fy = faces.y, *fz = faces.z;
      const std::ptrdiff_t up = m * n;
      const auto cell = [&](std::ptrdiff_t i, double left, double right) {
        return dc[i] * xc[i] - fx[i] * left - fx[i + 1] * right - fy[i] * xs[i] -
               fy[i + m] * xn[i] - fz[i] * xb[i] - fz[i + up] * xt[i];
      };
      if (first == 0) out(row, cell(0, 0.0, m > 1 ? xc[1] : 0.0));
      const std::ptrdiff_t end = std::min(last, m - 1);
      for (std::ptrdiff_t i = std::max<std::ptrdiff_t>(first, 1); i < end; ++i) {
        out(row + i, cell(i, xc[i - 1], xc[i + 1]));
      }
      if (last == m && m > 1) out(row + m - 1, cell(m - 1, xc[m - 2], 0.0));
    }
  }
}

template <class Add>
void StencilOperator::addAcrossRanks(Add&& add) const {
  const std::ptrdiff_t m = owned_.size[0], n = owned_.size[1], p = owned_.size[2], up = m * n;
  // Face 2 d + side: the ghost plane's values times the coefficients of the owned box's
  // faces there, subtracted from (A x) of the cells inside.
  for (int f = 0; f < 6; ++f) {
    const std::ptrdiff_t at = ghostPlane_[static_cast<std::size_t>(f)];
    if (at < 0) continue;
    const double* g = received_.data() + at;
    const bool high = f % 2 == 1;
    if (f / 2 == 0) {  // x: one value per row (j, k)
      for (std::ptrdiff_t r = 0; r < n * p; ++r) {
        const RowFaces faces = rowFaces(r % n, r / n);
        const std::ptrdiff_t i = high ? m - 1 : 0;
        add(r * m + i, -faces.x[high ? m : 0] * g[r]);
      }
    } else if (f / 2 == 1) {  // y: plane (i, k) at j = 0 or n - 1
      const std::ptrdiff_t j = high ? n - 1 : 0;
      for (std::ptrdiff_t k = 0; k < p; ++k) {
        const double* fy = rowFaces(j, k).y + (high ? m : 0);
        const std::ptrdiff_t row = (k * n + j) * m;
        for (std::ptrdiff_t i = 0; i < m; ++i) add(row + i, -fy[i] * g[k * m + i]);
      }
    } else {  // z: plane (i, j) at k = 0 or p - 1
      const std::ptrdiff_t k = high ? p - 1 : 0;
      for (std::ptrdiff_t j = 0; j < n; ++j) {
        const double* fz = rowFaces(j, k).z + (high ? up : 0);
        const std::ptrdiff_t row = (k * n + j) * m;
        for (std::ptrdiff_t i = 0; i < m; ++i) add(row + i, -fz[i] * g[j * m + i]);
      }
    }
  }
}

template <class Out, class Add>
void StencilOperator::apply(Vec x, Out&& out, Add&& add) const {
  // The neighbours' planes travel while the owned rows are swept with zeros in their
  // place; their terms are added once they have arrived.
  if (exchange_.empty()) {
    sweep(x, out);
    return;
  }
  packPlanes(x);
  exchange_.start();
  sweep(x, out);
  exchange_.wait();
  addAcrossRanks(add);
}

void StencilOperator::multiply(Vec x, Vec y) const {
  const VecWriteArray out(y);
  PetscScalar* yd = out.data();
  apply(
      x, [yd](std::ptrdiff_t c, double value) { yd[c] = value; },
      [yd](std::ptrdiff_t c, double term) { yd[c] += term; });
}

void StencilOperator::residual(Vec b, Vec x, Vec r) const {
  const VecReadArray right(b);
  const VecWriteArray out(r);
  const PetscScalar* bd = right.data();
  PetscScalar* rd = out.data();
  apply(
      x, [bd, rd](std::ptrdiff_t c, double value) { rd[c] = bd[c] - value; },
      [rd](std::ptrdiff_t c, double term) { rd[c] -= term; });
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

void StencilOperator::assemble(MatHandle& a) const {
  if (!a) SLOSH6_PETSC(DMCreateMatrix(dm_.get(), a.out()));
  const std::array<PetscInt, 3> n = totalCells(ownership_);
  std::size_t c = 0;
  forEachCell(owned_, [&](int i, int j, int k) {
    MatStencil row{};
    row.i = i;
    row.j = j;
    row.k = k;
    std::array<MatStencil, 7> cols{};
    std::array<PetscScalar, 7> values{};
    std::size_t count = 0;
    cols[count] = row;
    values[count++] = diagonal_[c++];
    for (int d = 0; d < 3; ++d) {
      const auto ud = static_cast<std::size_t>(d);
      for (int side : {0, 1}) {
        std::array<int, 3> nb{i, j, k};
        nb[ud] += side == 0 ? -1 : 1;
        if (nb[ud] < 0 || nb[ud] >= n[ud]) continue;
        std::array<int, 3> f{i, j, k};
        f[ud] += side;
        cols[count].i = nb[0];
        cols[count].j = nb[1];
        cols[count].k = nb[2];
        values[count++] = -face_[ud][faceIndex(d, f[0], f[1], f[2])];
      }
    }
    SLOSH6_PETSC(MatSetValuesStencil(a.get(), 1, &row, static_cast<PetscInt>(count), cols.data(),
                                     values.data(), INSERT_VALUES));
  });
  SLOSH6_PETSC(MatAssemblyBegin(a.get(), MAT_FINAL_ASSEMBLY));
  SLOSH6_PETSC(MatAssemblyEnd(a.get(), MAT_FINAL_ASSEMBLY));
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
  PetscInt row = rowStart;
  forEachCell(owned_, [&](int i, int j, int k) {
    // The parent is owned by this rank (coarseOwnership halves every share).
    const PetscInt col =
        colStart + static_cast<PetscInt>(coarse.owned_.linearIndex(i / 2, j / 2, k / 2));
    const PetscScalar one = 1.0;
    SLOSH6_PETSC(MatSetValues(prolongation.get(), 1, &row, 1, &col, &one, INSERT_VALUES));
    ++row;
  });
  SLOSH6_PETSC(MatAssemblyBegin(prolongation.get(), MAT_FINAL_ASSEMBLY));
  SLOSH6_PETSC(MatAssemblyEnd(prolongation.get(), MAT_FINAL_ASSEMBLY));
  return prolongation;
}

}  // namespace slosh6
