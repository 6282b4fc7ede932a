#pragma once
/*
 * Interface curvature from VOF volume fractions: height functions with a paraboloid-fit
 * fallback, on the uniform grid of cubic cells (edge h) of the tank CFD solver.
 *
 * Conventions
 *   c in [0, 1] is the liquid fraction of a cell (c = 1: liquid). n is the unit interface
 *   normal pointing from the liquid into the gas, n = -grad(c) / |grad(c)|, and
 *       kappa = div(n),
 *   so a liquid drop of radius R has kappa = +2/R, a gas bubble kappa = -2/R, and the
 *   balanced-force surface-tension force sigma * kappa * grad(c) pushes the interface
 *   towards the gas (pressure is higher on the concave side: inside a drop).
 *
 * Method (Cummins, Francois & Kothe, Computers & Structures 83, 2005; Popinet, J. Comput.
 * Phys. 228, 2009, "An accurate adaptive solver for surface-tension-driven interfacial
 * flows", sec. 2.3). Lengths below are in cells; kappa [1/m] = kappa_cells / h.
 *   1. Normal: Youngs' 3x3x3 weighted central differences, n = -grad(c) / |grad(c)|;
 *      no normal (invalid) where |grad(c)| < 1e-8 per cell (c uniform).
 *   2. Columns: along an axis d with orientation s_d = sign(n_d) (from liquid to gas), the
 *      column through the cell at transverse offset (a, b) walks from the cell's row at
 *      most 4 cells towards the liquid to the first full cell (t_f) and at most 4 cells
 *      towards the gas to the first empty cell (t_e): columns of up to 9 cells (Basilisk's
 *      heights.h reaches further still). The column is consistent when both ends exist,
 *      no solid cell is met and it reads full* mixed* empty from t_f to t_e. Its height,
 *      from the centre of the cell's row along s_d e_d,
 *          H(a, b) = t_f - 1/2 + sum_{t = t_f..t_e} c_t.
 *      Full/empty mean within 1e-6 of 1/0. With +-3 only 69 % of a sphere's interface
 *      cells at 8 cells per radius had complete 3x3 heights, with +-4 84 %; the others
 *      take the neighbours' mean (below), whose response to a local bump is not
 *      restoring: with +-3 a static drop at 16 cells per radius was unstable.
 *   3. Height functions: along the axis of the largest |n_d|, the 3x3 columns a, b in
 *      {-1, 0, 1} must all be consistent; with second-order central differences
 *          H_x = (H(1,0) - H(-1,0)) / 2,
 *          H_xx = [D(0) + f (D(1) + D(-1))] / (1 + 2 f),  D(b) = H(1,b) - 2 H(0,b) + H(-1,b),
 *          H_xy = (H(1,1) - H(1,-1) - H(-1,1) + H(-1,-1)) / 4     (and likewise in y),
 *      the interface is the graph z = H(x, y) with the liquid below, hence
 *          kappa = -(H_xx (1 + H_y^2) + H_yy (1 + H_x^2) - 2 H_xy H_x H_y)
 *                  / (h (1 + H_x^2 + H_y^2)^{3/2}).
 *      The second differences are filtered over the three rows with f = 0.2 (Basilisk,
 *      src/curvature.h, kappa_z: "necessary to avoid a numerical mode when the curvature
 *      is used to compute surface tension"). Unfiltered, a static drop at 8 cells per
 *      radius gained kinetic energy 1e-10 -> 2.5e-6 J in 0.3 s; filtered it stays near
 *      1e-10 J. The filter adds an O(h^2) error (a sphere's mean error doubles).
 *      If a column is inconsistent the other two axes are tried, by decreasing |n_d|.
 *      (Result::fromHeights is true only for this step.)
 *   4. Fallback, least-squares paraboloids (Popinet 2009, sec. 2.3), evaluated at x = y = 0:
 *          z = a0 x^2 + a1 y^2 + a2 x y + a3 x + a4 y + a5,
 *          kappa = -2 (a0 (1 + a4^2) + a1 (1 + a3^2) - a2 a3 a4) / (h (1 + a3^2 + a4^2)^{3/2}).
 *      a. Heights of neighbouring columns: per axis (by decreasing |n_d|) the consistent
 *         columns of the 5x5 block (|a|, |b| <= 2) that come in pairs symmetric about a
 *         centre column (x, y, z) = (a - ca, b - cb, H), weights 1 / (1 + r^2)^2, at least
 *         7 of them. Centres: the cell's own column, then its 4 edge and 4 corner
 *         neighbours (the curvature is then that of the interface a cell away). The
 *         symmetry keeps the cubic part of the heights out of the curvature, so this stays
 *         second order (a fit to heights of all three axes mixed is not: their column
 *         averages carry different O(h^2) offsets, measured ~40 % errors on spheres).
 *      b. PLIC centroids: the fragments of the mixed cells of the 3x3x3 block (Youngs
 *         normal, exact plane constant), weighted by their areas, in the frame with z along
 *         n; if that is rank deficient, the slope-free fit z = a0 x^2 + a1 y^2 + a2 x y + a5.
 *         First order at best; meant for under-resolved interfaces (< ~3 cells radius).
 *   5. Invalid if all of these fail.
 *   field() then takes, in this order (as Basilisk's curvature.h does): the cell's own
 *   height-function curvature; the mean of the height-function curvatures of its 3x3x3
 *   interface neighbours; its paraboloid fit; the mean of its neighbours' fits. Fits come
 *   last because their errors are not restoring: a probe of a sphere of radius 8 cells
 *   found d(kappa)/dc < 0 in fitted cells with c < 0.1, and with fits ahead of the
 *   neighbour mean a static drop's spurious currents reached 1e-2 m/s in 0.05 s instead
 *   of staying near 2e-4 m/s (8 cells per radius, 2 sigma/R = 11.2 Pa).
 *
 * Solid walls: cells with solid >= 1/2 stop columns (a column reaching one before its
 * full/empty end is inconsistent), carry no PLIC fragment and enter the normal estimate
 * with the centre cell's c. Contact angles (Afkhami & Bussmann, Int. J. Numer. Meth.
 * Fluids 57, 2008) are imposed by the caller: fill c in the solid ghost cells from the
 * angle and pass a null solid view, so the columns extend into the wall.
 *
 * Stencil: atCell reads c (and solid) on the cube (i, j, k) +- 4: ghost width 4. field()
 * averages over the 26 neighbours; with ghost width 5 it also evaluates the ring of cells
 * just outside `interior`, so its result does not depend on the domain decomposition.
 */
#include "Array3.hpp"

namespace slosh6::curvature {

struct Result {
  double kappa = 0.0;        ///< div(n), n from liquid into gas [1/m]
  bool fromHeights = false;  ///< from the 3x3 height functions (step 3), not a fit (step 4)
  bool valid = false;
};

/// Curvature at interface cell (i,j,k) (0 < c < 1, or a full/empty cell next to the
/// interface): height functions in the direction of the largest normal component (columns
/// of up to 9 cells, i.e. +-4, consistent heights required in a 3x3 stencil of columns);
/// if heights are not consistent, the other two directions; fallback: least-squares
/// paraboloids through the heights of neighbouring columns (symmetric sets in the 5x5
/// columns of one axis), then through the PLIC centroids of the 3x3x3 block (Popinet 2009
/// sec. 2.3); invalid if even that fails. `solid` (1 inside the solid/outside the tank, 0 in
/// the fluid; may be a null view) marks cells where columns stop. c must be valid on the
/// cells +-4 in every direction (ghost width 4).
Result atCell(const Array3<const double>& c, const Array3<const double>& solid, int i, int j, int k,
              double h);

struct FieldStats {
  long heights = 0;   ///< interface cells with curvature from the 3x3 height functions
  long fallback = 0;  ///< interface cells with curvature from a paraboloid fit
  long averaged = 0;  ///< cells given the mean of their neighbours (heights, else fits)
  long failed = 0;    ///< invalid cells without a valid neighbour (kappa = 0)
};

/// Curvature at every interface cell of `interior` (c more than 1e-6 from 0 and 1, or a
/// full fluid cell with an empty fluid face neighbour or vice versa, so that each face
/// across which c jumps by more than the tolerance has one); invalid cells get the average of their
/// valid interface neighbours (3x3x3, one pass), remaining ones 0; kappa is 0 away from the
/// interface and in solid cells. Only the cells of `interior` in `kappa` are written.
FieldStats field(const Array3<const double>& c, const Array3<const double>& solid,
                 Array3<double> kappa, const IndexBox& interior, double h);

}  // namespace slosh6::curvature
