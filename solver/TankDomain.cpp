#include "TankDomain.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "FlowFields.hpp"

namespace slosh6 {

namespace {

/// Times every rank's share of n cells over p ranks (PETSc's split: n/p, one more for the
/// first n % p) halves into even shares, the grid staying at least `coarsest` cells.
int halvings(int n, int p, int coarsest) {
  int count = 0;
  for (int factor = 2; n / factor >= coarsest && n % factor == 0; factor *= 2) {
    for (int r = 0; r < p; ++r) {
      if ((n / p + (r < n % p ? 1 : 0)) % factor != 0) return count;
    }
    ++count;
  }
  return count;
}

}  // namespace

std::array<int, 3> processGrid(const std::array<int, 3>& n, int ranks, int minShare,
                               int unsplitAxis) {
  std::array<int, 3> best{0, 0, 0};
  int bestDepth = -1;
  bool bestWhole = false;
  long bestCut = 0;
  for (int px = 1; px <= ranks; ++px) {
    for (int py = 1; px * py <= ranks; ++py) {
      if (ranks % (px * py) != 0) continue;
      const std::array<int, 3> p{px, py, ranks / (px * py)};
      bool fits = true;
      long cut = 0;
      int depth = maxHalvings;
      for (std::size_t d = 0; d < 3; ++d) {
        fits = fits && n[d] / p[d] >= minShare;
        cut += static_cast<long>(p[d] - 1) * n[(d + 1) % 3] * n[(d + 2) % 3];
        depth = std::min(depth, halvings(n[d], p[d], coarsestHalvedCells));
      }
      if (!fits) continue;
      const bool whole = unsplitAxis >= 0 && p[static_cast<std::size_t>(unsplitAxis)] == 1;
      const auto rank = [](int dep, bool w, long c) { return std::tuple(-dep, !w, c); };
      if (best[0] == 0 || rank(depth, whole, cut) < rank(bestDepth, bestWhole, bestCut)) {
        best = p;
        bestDepth = depth;
        bestWhole = whole;
        bestCut = cut;
      }
    }
  }
  return best;
}

TankDomain::TankDomain(MPI_Comm comm, const UniformGrid& grid, int ghostWidth, int unsplitAxis)
    : comm_(comm), grid_(grid), ghostWidth_(ghostWidth) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  const std::array<int, 3> arrangement = processGrid(grid.n, size_, ghostWidth, unsplitAxis);
  // No arrangement fits: PETSc's choice, and its error naming the share that is too small.
  const auto ranks = [&arrangement](std::size_t d) {
    return arrangement[d] > 0 ? PetscInt{arrangement[d]} : PETSC_DECIDE;
  };
  SLOSH6_PETSC(DMDACreate3d(comm_, DM_BOUNDARY_GHOSTED, DM_BOUNDARY_GHOSTED, DM_BOUNDARY_GHOSTED,
                            DMDA_STENCIL_BOX, grid.n[0], grid.n[1], grid.n[2], ranks(0), ranks(1),
                            ranks(2), 1, ghostWidth, nullptr, nullptr, nullptr, dm_.out()));
  SLOSH6_PETSC(DMSetUp(dm_.get()));
  const PetscInt *lx = nullptr, *ly = nullptr, *lz = nullptr;
  PetscInt px = 0, py = 0, pz = 0;
  SLOSH6_PETSC(DMDAGetInfo(dm_.get(), nullptr, nullptr, nullptr, nullptr, &px, &py, &pz, nullptr,
                           nullptr, nullptr, nullptr, nullptr, nullptr));
  SLOSH6_PETSC(DMDAGetOwnershipRanges(dm_.get(), &lx, &ly, &lz));
  ranksPerAxis_ = {static_cast<int>(px), static_cast<int>(py), static_cast<int>(pz)};
  SLOSH6_PETSC(DMDACreate3d(comm_, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE,
                            DMDA_STENCIL_STAR, grid.n[0], grid.n[1], grid.n[2], px, py, pz, 1, 1,
                            lx, ly, lz, pressureDm_.out()));
  SLOSH6_PETSC(DMSetUp(pressureDm_.get()));
  // Cell-centred unknowns: piecewise-constant interpolation between multigrid levels.
  SLOSH6_PETSC(DMDASetInterpolationType(pressureDm_.get(), DMDA_Q0));
  PetscInt x = 0, y = 0, z = 0, m = 0, n = 0, p = 0;
  SLOSH6_PETSC(DMDAGetCorners(dm_.get(), &x, &y, &z, &m, &n, &p));
  owned_ = {{static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)},
            {static_cast<int>(m), static_cast<int>(n), static_cast<int>(p)}};
  SLOSH6_PETSC(DMDAGetGhostCorners(dm_.get(), &x, &y, &z, &m, &n, &p));
  ghosted_ = {{static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)},
              {static_cast<int>(m), static_cast<int>(n), static_cast<int>(p)}};
  createGhostExchange();
}

void TankDomain::createGhostExchange() {
  // Every rank's owned box from the ownership ranges, grown by the ghost width: its
  // ghosted box (ghosted boundaries on every side).
  std::array<std::vector<int>, 3> first;
  const PetscInt* ranges[3] = {nullptr, nullptr, nullptr};
  SLOSH6_PETSC(DMDAGetOwnershipRanges(dm_.get(), &ranges[0], &ranges[1], &ranges[2]));
  for (std::size_t d = 0; d < 3; ++d) {
    first[d].assign(1, 0);
    for (int r = 0; r < ranksPerAxis_[d]; ++r) {
      first[d].push_back(first[d].back() + static_cast<int>(ranges[d][r]));
    }
  }
  if (owned_.grown(ghostWidth_).start != ghosted_.start ||
      owned_.grown(ghostWidth_).size != ghosted_.size) {
    throw std::logic_error(
        "TankDomain: the DMDA's ghosted box is not the owned box grown by "
        "the ghost width");
  }
  std::vector<PetscInt> leaves;
  std::vector<PetscSFNode> roots;
  forEachCell(ghosted_, [&](int i, int j, int k) {
    if (!inGrid(i, j, k) || owned_.contains(i, j, k)) return;
    const std::array<int, 3> at{i, j, k};
    std::array<int, 3> owner{};
    IndexBox box;
    for (std::size_t d = 0; d < 3; ++d) {
      const auto above = std::upper_bound(first[d].begin(), first[d].end(), at[d]);
      owner[d] = static_cast<int>(above - first[d].begin()) - 1;
      box.start[d] = first[d][static_cast<std::size_t>(owner[d])];
      box.size[d] = first[d][static_cast<std::size_t>(owner[d]) + 1] - box.start[d];
    }
    leaves.push_back(static_cast<PetscInt>(ghosted_.linearIndex(i, j, k)));
    PetscSFNode root{};
    root.rank = dmdaRank(owner, ranksPerAxis_);
    root.index = static_cast<PetscInt>(box.grown(ghostWidth_).linearIndex(i, j, k));
    roots.push_back(root);
  });
  SLOSH6_PETSC(PetscSFCreate(comm_, ghostExchange_.out()));
  SLOSH6_PETSC(PetscSFSetGraph(ghostExchange_.get(), static_cast<PetscInt>(ghosted_.count()),
                               static_cast<PetscInt>(leaves.size()), leaves.data(),
                               PETSC_COPY_VALUES, roots.data(), PETSC_COPY_VALUES));
  SLOSH6_PETSC(PetscSFSetUp(ghostExchange_.get()));
}

void TankDomain::exchangeGhosts(std::span<double* const> arrays) const {
  // Roots and leaves in the same array: the leaves (ghost cells) are never roots. One star
  // forest may carry several broadcasts at once, on distinct arrays.
  for (double* values : arrays) {
    SLOSH6_PETSC(PetscSFBcastBegin(ghostExchange_.get(), MPIU_SCALAR, values, values, MPI_REPLACE));
  }
  for (double* values : arrays) {
    SLOSH6_PETSC(PetscSFBcastEnd(ghostExchange_.get(), MPIU_SCALAR, values, values, MPI_REPLACE));
  }
}

GhostedField::GhostedField(const TankDomain& domain, double value, OuterFill outer)
    : domain_(&domain), field_(domain.ghosted(), value), outer_(outer) {}

void GhostedField::updateGhosts() {
  double* const values = field_.values().data();
  domain_->exchangeGhosts({&values, 1});
  fillOuterFrame();
}

void GhostedField::updateGhosts(std::span<GhostedField> fields) {
  if (fields.empty()) return;
  std::vector<double*> arrays;
  arrays.reserve(fields.size());
  for (GhostedField& field : fields) {
    if (field.domain_ != fields[0].domain_) {
      throw std::invalid_argument("GhostedField::updateGhosts: fields of different domains");
    }
    arrays.push_back(field.field_.values().data());
  }
  fields[0].domain_->exchangeGhosts(arrays);
  for (GhostedField& field : fields) field.fillOuterFrame();
}

void GhostedField::fillOuterFrame() {
  const IndexBox& g = field_.box();
  const auto& n = domain_->grid().n;
  const int i0 = g.start[0], i1 = g.start[0] + g.size[0];
  if (i0 >= 0 && g.start[1] >= 0 && g.start[2] >= 0 && i1 <= n[0] &&
      g.start[1] + g.size[1] <= n[1] && g.start[2] + g.size[2] <= n[2]) {
    return;  // an interior rank: no outer frame
  }
  Array3<double> a = field_.view();
  const OuterFill rule = outer_;
  // Index of the cell whose value a ghost at index i takes (grid of n cells along one axis).
  const auto source = [rule](int i, int cells) {
    if (rule == OuterFill::Mirror) return i < 0 ? -1 - i : (i >= cells ? 2 * cells - 1 - i : i);
    return std::clamp(i, 0, cells - 1);
  };
  // Row by row: a row's ghosts take the cells of one source row (itself inside the grid),
  // its part over the grid's i range as one copy, its ends beyond it cell by cell.
  const int inner0 = std::max(0, i0), inner1 = std::min(n[0], i1);
  const auto width = static_cast<std::size_t>(i1 - i0);
  for (int k = g.start[2]; k < g.start[2] + g.size[2]; ++k) {
    for (int j = g.start[1]; j < g.start[1] + g.size[1]; ++j) {
      const bool rowOutside = j < 0 || j >= n[1] || k < 0 || k >= n[2];
      double* row = &a(i0, j, k);  // row[i - i0] = a(i, j, k)
      if (rule == OuterFill::Zero) {
        if (rowOutside) {
          std::fill(row, row + width, 0.0);
        } else {
          std::fill(row, row + (inner0 - i0), 0.0);
          std::fill(row + (inner1 - i0), row + width, 0.0);
        }
        continue;
      }
      const double* from = &a(i0, source(j, n[1]), source(k, n[2]));
      if (rowOutside) std::copy(from + (inner0 - i0), from + (inner1 - i0), row + (inner0 - i0));
      for (int i = i0; i < inner0; ++i) row[i - i0] = from[source(i, n[0]) - i0];
      for (int i = inner1; i < i1; ++i) row[i - i0] = from[source(i, n[0]) - i0];
    }
  }
}

void GhostedField::toGlobal(Vec global) const {
  VecWriteArray out(global);
  const IndexBox& o = domain_->owned();
  const Array3<const double> a = field_.view();
  std::size_t idx = 0;
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i) out.data()[idx++] = a(i, j, k);
    }
  }
}

void GhostedField::fromGlobal(Vec global) {
  const VecReadArray in(global);
  const IndexBox& o = domain_->owned();
  Array3<double> a = field_.view();
  std::size_t idx = 0;
  for (int k = o.start[2]; k < o.start[2] + o.size[2]; ++k) {
    for (int j = o.start[1]; j < o.start[1] + o.size[1]; ++j) {
      for (int i = o.start[0]; i < o.start[0] + o.size[0]; ++i) a(i, j, k) = in.data()[idx++];
    }
  }
}

}  // namespace slosh6
