#pragma once
/*
 * StencilOperator: one level of the pressure operator as a symmetric 7-point stencil,
 * applied without an assembled matrix (a PETSc MATSHELL):
 *   (A x)_c = d_c x_c - sum over the faces f of c of  a_f x_nb(f),
 *   d_c = e_c + sum_f a_f,
 * with a_f >= 0 one coefficient per face (shared by the two cells) and e_c >= 0 what the
 * row's diagonal holds beyond its faces (the decoupled rows' small diagonal). A matrix-free
 * product reads 5 numbers per cell (three face arrays, the diagonal, x; y written) instead
 * of AIJ's 7 values, 7 column indices and a row pointer: about half the memory traffic of
 * the solve's dominant kernel. The product reads x where it lies, in the global vector; the
 * neighbours across the rank's faces come as those planes alone (nothing on one rank), by
 * persistent MPI requests set up once (PersistentRequests), and travel while the owned
 * cells are swept (the cross-rank terms added once they have arrived); a row's cells
 * outside its span of coupled cells (solid cells around a curved tank) take the diagonal
 * alone. (A PETSc
 * VecScatter of the same planes cost about 3 us per exchange in its start, packing and
 * completion; with the requests, box 32 x 16 x 32 on two ranks, four interleaved pairs:
 * pressure phase 2.67 -> 2.56 ms per step, and 3.06 -> 2.93 in a slower hour of this
 * machine; results bitwise the same.)
 *
 * Coarse levels (piecewise-constant prolongation P, children 2I, 2I+1 along each axis)
 * come from the level above by the Galerkin product, which for this stencil is again a
 * 7-point stencil (the Galerkin coarse-grid approximation; Wesseling, An Introduction to
 * Multigrid Methods, 1992):
 *   a_F = (sum of the 4 fine faces inside coarse face F) / s,
 *   e_C = (sum of the 8 children's e_c) / s,
 * s the over-correction factor (s = 1: P^T A P exactly). Each level lives on its own DMDA
 * (ghosted boundaries, star stencil, width 1) whose ownership ranges are half the finer
 * level's, so that a cell's children are all on its rank.
 */
#include <mpi.h>

#include <array>
#include <vector>

#include "Array3.hpp"
#include "Petsc.hpp"

namespace slosh6 {

/// Persistent point-to-point requests (MPI_Recv_init / MPI_Send_init) on a duplicate of a
/// communicator, so that their tags meet no other messages; requests and duplicate freed
/// with the object. The buffers must outlive it and stay in place.
class PersistentRequests {
 public:
  explicit PersistentRequests(MPI_Comm comm);
  PersistentRequests(const PersistentRequests&) = delete;
  PersistentRequests& operator=(const PersistentRequests&) = delete;
  ~PersistentRequests();
  void receive(double* buffer, int count, int from, int tag);
  void send(const double* buffer, int count, int to, int tag);
  [[nodiscard]] bool empty() const { return requests_.empty(); }
  /// Start every request / wait until all of them have completed.
  void start();
  void wait();

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  std::vector<MPI_Request> requests_;
};

class StencilOperator {
 public:
  /// ownership[d]: cells of each rank along axis d (the DMDA's lx, ly, lz).
  StencilOperator(MPI_Comm comm, const std::array<std::vector<PetscInt>, 3>& ownership);
  StencilOperator(const StencilOperator&) = delete;
  StencilOperator& operator=(const StencilOperator&) = delete;

  /// The level below this one, or an empty array when the ownership ranges or the cell
  /// counts do not halve into at least `minCells` cells per axis.
  [[nodiscard]] std::array<std::vector<PetscInt>, 3> coarseOwnership(int minCells) const;

  /// Owned cells (global indices) and the coefficients on them, for the finest level's
  /// owner to fill: face(d) on the owned box grown by one face along d (the low face of
  /// each owned cell and the high face of the last), i fastest.
  [[nodiscard]] const IndexBox& owned() const { return owned_; }
  [[nodiscard]] std::vector<double>& face(int d) { return face_[static_cast<std::size_t>(d)]; }
  /// The box of face(d): the owned box grown by one face along d.
  [[nodiscard]] IndexBox faceBox(int d) const {
    IndexBox box = owned_;
    ++box.size[static_cast<std::size_t>(d)];
    return box;
  }
  [[nodiscard]] std::vector<double>& excess() { return excess_; }
  /// d_c from the faces and the excess, and each row's span of coupled cells (after the
  /// coefficients changed).
  void updateDiagonal();
  /// This level's coefficients as the over-corrected Galerkin product of `fine`.
  void coarsen(const StencilOperator& fine, double correctionScale);

  /// A new MATSHELL applying this operator (it must outlive the matrix): y = A x,
  /// r = b - A x and the diagonal.
  [[nodiscard]] MatHandle createShell() const;
  /// The same operator assembled (AIJ on this level's DMDA), for a direct coarse solve:
  /// into `matrix`, created on the first call; later calls overwrite its values in the
  /// same pattern (every stencil entry, zeros included), so that PETSc keeps what depends on
  /// the pattern alone (the LU's ordering and symbolic factorization, the redundant copies'
  /// layout).
  void assemble(MatHandle& matrix) const;
  /// Piecewise-constant prolongation from `coarse` to this level.
  [[nodiscard]] MatHandle prolongationFrom(const StencilOperator& coarse) const;

  void multiply(Vec x, Vec y) const;
  void residual(Vec b, Vec x, Vec r) const;
  void diagonal(Vec d) const;

 private:
  /// Apply the stencil to x: out(c, (A x)_c) for each owned cell c, then add(c, t) for
  /// the terms t of the cells across other ranks' faces.
  template <class Out, class Add>
  void apply(Vec x, Out&& out, Add&& add) const;
  /// The stencil on the owned cells row by row (i fastest), zero across the owned box.
  template <class Out>
  void sweep(Vec x, Out&& out) const;
  /// The terms of the ghost planes (received_ filled): add(c, -a_f x_ghost) per face f.
  template <class Add>
  void addAcrossRanks(Add&& add) const;
  [[nodiscard]] std::size_t faceIndex(int d, int i, int j, int k) const;
  /// The faces of row (j, k) (local indices): x faces i and i + 1 at x[i], x[i + 1]; y faces
  /// at y[i], y[i + m]; z faces at z[i], z[i + m n].
  struct RowFaces {
    const double *x, *y, *z;
  };
  [[nodiscard]] RowFaces rowFaces(std::ptrdiff_t j, std::ptrdiff_t k) const;
  /// The persistent requests that bring x's values on the neighbouring ranks' cells
  /// across the owned box's faces into received_, plane by plane (ghostPlane_), and send
  /// this rank's planes to them (tag 2 d + side of the sending rank's face).
  void createPlaneExchange();
  /// This rank's planes of x next to its neighbours, into sent_.
  void packPlanes(Vec x) const;

  MPI_Comm comm_;
  std::array<std::vector<PetscInt>, 3> ownership_;
  DmHandle dm_;
  IndexBox owned_;
  std::array<std::vector<double>, 3> face_;
  std::vector<double> excess_, diagonal_;
  std::vector<int> spanBegin_, spanEnd_;  ///< per row (j, k) of the owned box
  /// Offset in received_ of the plane across face 2 d + side, or -1 where that face is the
  /// grid's boundary (no neighbour: the face's coefficients are 0). Planes: i fastest.
  std::array<std::ptrdiff_t, 6> ghostPlane_{-1, -1, -1, -1, -1, -1};
  mutable std::vector<double> received_;  ///< written by the exchange's receives
  mutable std::vector<double> sent_;      ///< the planes sent, face after face
  std::vector<std::ptrdiff_t> sentFrom_;  ///< each sent value's position in the owned box
  mutable PersistentRequests exchange_;   ///< receives, then sends
  std::vector<double> zeros_;  ///< a row of zeros, read in place of planes beyond the boundary
};

}  // namespace slosh6
