#include "TankDomain.hpp"

#include <algorithm>
#include <tuple>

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
}

GhostedField::GhostedField(const TankDomain& domain, double value, OuterFill outer)
    : domain_(&domain), field_(domain.ghosted(), value), outer_(outer) {
  SLOSH6_PETSC(VecCreateSeqWithArray(PETSC_COMM_SELF, 1,
                                     static_cast<PetscInt>(field_.values().size()),
                                     field_.values().data(), wrapped_.out()));
}

void GhostedField::updateGhosts() {
  SLOSH6_PETSC(DMLocalToLocalBegin(domain_->dm(), wrapped_.get(), INSERT_VALUES, wrapped_.get()));
  SLOSH6_PETSC(DMLocalToLocalEnd(domain_->dm(), wrapped_.get(), INSERT_VALUES, wrapped_.get()));
  // Beyond the grid's outer boundary: the field's OuterFill rule.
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
  const auto copyNearest = [&](int i, int j, int k) {
    a(i, j, k) =
        rule == OuterFill::Zero ? 0.0 : a(source(i, n[0]), source(j, n[1]), source(k, n[2]));
  };
  for (int k = g.start[2]; k < g.start[2] + g.size[2]; ++k) {
    for (int j = g.start[1]; j < g.start[1] + g.size[1]; ++j) {
      const bool rowOutside = j < 0 || j >= n[1] || k < 0 || k >= n[2];
      if (rowOutside) {
        for (int i = i0; i < i1; ++i) copyNearest(i, j, k);
        continue;
      }
      for (int i = i0; i < std::min(0, i1); ++i) copyNearest(i, j, k);
      for (int i = std::max(n[0], i0); i < i1; ++i) copyNearest(i, j, k);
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
