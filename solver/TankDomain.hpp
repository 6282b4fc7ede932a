#pragma once
/*
 * TankDomain: the domain decomposition of one tank's grid on its communicator - a PETSc
 * DMDA of cell-centred unknowns (one per cell, box stencil, ghost width `ghostWidth`,
 * ghosted boundaries so that every local array has its full ghost frame).
 *
 * A second DMDA with the same decomposition and a 7-point stencil carries the pressure
 * matrix (a width-3 box stencil would preallocate 343 entries a row).
 *
 * Fields live in our own storage (GhostedField: a Field3 over the rank's ghosted box). The
 * ghost exchange is one in-place broadcast of a PETSc star forest (PetscSF) built once:
 * its roots are the entries of the rank's ghosted array, its leaves the ghost cells inside
 * the grid, each tied to the entry of the owning rank's array that holds that cell (the
 * DMDA's box-stencil neighbours, corners included). Only ghost cells move: PETSc's
 * DMLocalToLocal on the same array also copied every owned cell onto itself, 2-5 % of a
 * one-rank run of the rectangular tank at 32 x 16 x 32 and 64 x 32 x 64 cells. Ghost cells
 * beyond the grid's outer boundary are not exchanged; they are filled by the field's
 * OuterFill rule.
 *
 * Process grid (processGrid): of the arrangements px py pz = ranks whose shares hold at
 * least the ghost width, the one whose shares halve most often (up to maxHalvings, into
 * even shares: the pressure multigrid's levels keep each coarse cell's children on its
 * rank, StencilOperator.hpp), then the one that leaves the axis `unsplitAxis` whole, then
 * the smallest cut area (halo cells exchanged). The tank's solver names the axis nearest
 * the free surface's normal: cut across the surface, each rank holds a share of the
 * interface, of the liquid and of the gas, and the interface work (PLIC advection, height
 * functions) splits with the cells; cut along it, one rank holds the liquid and the other
 * the gas, both compute the interface band along their common face, and the rectangular
 * tank's curvature phase took 5.3 ms per step on two ranks against 7.7 on one at
 * 64 x 32 x 64 (PETSc's own choice, 1 x 1 x 2 there; 4.1 ms cut across). The depth comes
 * first: the capsule at 88 x 88 x 128 cut across its axis (44-cell shares: 44, 22, 11)
 * lost a multigrid level to the 1-rank grid's (88, 44, 22, 11), its coarsest LU grew from
 * 11 x 11 x 16 to 22 x 22 x 32 cells, and its pressure phase took 416 ms per step on two
 * ranks against 460 on one.
 */
#include <mpi.h>

#include <array>
#include <span>

#include "Array3.hpp"
#include "Petsc.hpp"
#include "UniformGrid.hpp"

namespace slosh6 {

class TankDomain {
 public:
  /// unsplitAxis: the axis to leave whole where the ranks allow it (-1: none).
  TankDomain(MPI_Comm comm, const UniformGrid& grid, int ghostWidth, int unsplitAxis = -1);

  [[nodiscard]] DM dm() const { return dm_.get(); }
  /// Fill the ghost cells inside the grid of arrays over ghosted() from their owners
  /// (collective): every array's messages are in flight together, so that their latencies
  /// overlap.
  void exchangeGhosts(std::span<double* const> arrays) const;
  /// DMDA with the same decomposition but a star stencil of width 1: the pressure
  /// operator's matrix and multigrid hierarchy.
  [[nodiscard]] DM pressureDm() const { return pressureDm_.get(); }
  [[nodiscard]] MPI_Comm comm() const { return comm_; }
  [[nodiscard]] const UniformGrid& grid() const { return grid_; }
  [[nodiscard]] const IndexBox& owned() const { return owned_; }
  [[nodiscard]] const IndexBox& ghosted() const { return ghosted_; }
  [[nodiscard]] int ghostWidth() const { return ghostWidth_; }
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  /// Ranks along x, y and z (the DMDA's process grid).
  [[nodiscard]] const std::array<int, 3>& ranksPerAxis() const { return ranksPerAxis_; }
  /// True if the cell is inside the grid (not a ghost beyond the outer boundary).
  [[nodiscard]] bool inGrid(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < grid_.n[0] && j < grid_.n[1] && k < grid_.n[2];
  }

 private:
  MPI_Comm comm_;
  UniformGrid grid_;
  int ghostWidth_;
  int rank_ = 0, size_ = 1;
  std::array<int, 3> ranksPerAxis_{1, 1, 1};
  DmHandle dm_;
  DmHandle pressureDm_;
  IndexBox owned_, ghosted_;
  SfHandle ghostExchange_;

  void createGhostExchange();
};

/// Halvings of the grid that processGrid tries to keep on every rank's share (the pressure
/// multigrid's levels: at most 6, down to 2 cells per axis; PressureSolver.cpp).
inline constexpr int maxHalvings = 5;
inline constexpr int coarsestHalvedCells = 2;

/// Ranks along each axis for `ranks` ranks on a grid of n cells (see the header), or
/// {0, 0, 0} when no arrangement gives every rank at least `minShare` cells per axis.
std::array<int, 3> processGrid(const std::array<int, 3>& n, int ranks, int minShare,
                               int unsplitAxis);

/// The number of the rank at position `at` of a process grid of `ranks` ranks per axis,
/// x fastest (DMDACreate3d's numbering).
[[nodiscard]] inline int dmdaRank(const std::array<int, 3>& at, const std::array<int, 3>& ranks) {
  return at[0] + ranks[0] * (at[1] + ranks[1] * at[2]);
}

/// What ghost cells beyond the grid's outer boundary hold.
enum class OuterFill {
  Nearest,  ///< a copy of the nearest cell of the grid (p, properties)
  Mirror,   ///< the mirror image across the grid's boundary plane (c: see WallWetting)
  Zero      ///< zero: solid beyond the boundary (velocities, geometry)
};

/// A cell (or face) field on the rank's ghosted box.
class GhostedField {
 public:
  explicit GhostedField(const TankDomain& domain, double value = 0.0,
                        OuterFill outer = OuterFill::Nearest);
  GhostedField(const GhostedField&) = delete;
  GhostedField& operator=(const GhostedField&) = delete;
  GhostedField(GhostedField&&) = default;
  GhostedField& operator=(GhostedField&&) = default;

  [[nodiscard]] Array3<double> view() { return field_.view(); }
  [[nodiscard]] Array3<const double> view() const { return field_.view(); }
  double& operator()(int i, int j, int k) { return field_(i, j, k); }
  double operator()(int i, int j, int k) const { return field_(i, j, k); }
  [[nodiscard]] Field3<double>& field() { return field_; }
  [[nodiscard]] const Field3<double>& field() const { return field_; }
  /// Fill the ghost frame from the neighbouring ranks and the outer boundary.
  void updateGhosts();
  /// The same for fields of one domain at once, their exchanges in flight together (the
  /// three components of a face field: one latency instead of three).
  static void updateGhosts(std::span<GhostedField> fields);
  /// Copy the owned part into / out of a global DMDA vector.
  void toGlobal(Vec global) const;
  void fromGlobal(Vec global);
  void fill(double value) { std::fill(field_.values().begin(), field_.values().end(), value); }

 private:
  /// The ghosts beyond the grid's outer boundary, by the OuterFill rule.
  void fillOuterFrame();

  const TankDomain* domain_;
  Field3<double> field_;
  OuterFill outer_;
};

}  // namespace slosh6
