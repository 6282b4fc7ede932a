#pragma once
/*
 * PLIC geometry of one cell and the geometric, direction-split VOF advection step.
 *
 * Geometry (unit cube, cell coordinates x in [0,1]^3)
 *   The interface in a cell is the plane n.x = alpha; the liquid is the side n.x <= alpha,
 *   n points from liquid to gas. The liquid volume fraction is
 *       c = V(n, alpha) = |{x in [0,1]^3 : n.x <= alpha}|.
 *   Negative components are removed by reflection (x_i -> 1 - x_i, alpha -> alpha - n_i),
 *   the components are scaled to m_1 <= m_2 <= m_3, m_1 + m_2 + m_3 = 1, and the central
 *   symmetry V(m, a) = 1 - V(m, 1 - a) restricts the formulas to a <= 1/2, where
 *   (Scardovelli & Zaleski, J. Comput. Phys. 164, 228-237, 2000)
 *       a <  m1:        V = a^3 / (6 m1 m2 m3)
 *       m1 <= a < m2:   V = (3 a^2 - 3 a m1 + m1^2) / (6 m2 m3)
 *       m2 <= a < m12:  V = (3 a^2 - 3 a m1 + m1^2) / (6 m2 m3)
 *                           - [(a - m2)^3 + max(a - m3, 0)^3] / (6 m1 m2 m3)
 *       m12 <= a:       V = (2 a - m12) / (2 m3)        (m12 = m1 + m2 <= 1/2 <= m3 here)
 *   The third line is the inclusion-exclusion form of S&Z's cubic ranges with the corner
 *   corrections written as ((a - m2) / m1) (a - m2)^2 with (a - m2) / m1 in [0, 1], so that
 *   no term is divided by a small m1 without being bounded (S&Z's expanded polynomial loses
 *   digits like eps / m1 when m1 -> 0). Every branch is reached only when its divisors are
 *   positive, so zero components (2D- and 1D-like planes) need no special case.
 *   The inverse alpha(c) is closed form in the first, second and last ranges (cube root,
 *   quadratic, linear); in the cubic range it is a Newton iteration safeguarded by
 *   bisection on the bracket [m2, min(m12, 1/2)], converged to a few ulps.
 *   Sub-box volumes map the box affinely onto the unit cube (n_i -> n_i (hi_i - lo_i),
 *   alpha -> alpha - n.lo). The interface polygon is the convex hull of the plane's
 *   intersections with the 12 cube edges, ordered by angle; its area and centroid follow
 *   from a triangle fan.
 *
 * Normals: Mixed Youngs-Centred (MYC), Aulisa, Manservisi, Scardovelli & Zaleski,
 *   J. Comput. Phys. 225, 2301-2319, 2007. On the 3x3x3 block around the cell:
 *   - Centred columns (CC) along each axis d: column heights H(a, b) = sum_{s=-1..1}
 *     c(cell + s e_d + a e_t1 + b e_t2); candidate m = (-dH/dt1, -dH/dt2, sigma) with
 *     centred differences and sigma = +1 when the layer below (along d) holds more liquid
 *     than the layer above. Of the three, the one with the largest |m_d| / |m|_1 is kept.
 *   - Youngs: m = -grad c, the average of the 8 vertex gradients (weights 1-2-1 x 1-2-1).
 *   - The CC normal is kept unless its dominant component is larger than Youngs' dominant
 *     component (both |.|_1-normalised): a CC normal that is more axis-aligned than Youngs
 *     has truncated heights (the interface leaves the 3-cell columns), the regime where
 *     Youngs is the better estimate.
 *   The result is normalised to |m_x| + |m_y| + |m_z| = 1; a uniform block gives 0.
 *   On exact planar fields (tests/solver/TestPlic.cpp) MYC is exact to round-off when
 *   max|n_t| + |n_t1| + |n_t2| <= |n_d| (d dominant; 2D-like: slope <= 1/2) and at 45
 *   degrees; in between it errs by up to 1.2e-2 in |.|_1 (0.6 degrees) for 2D-like
 *   planes and 2.1e-2 (1.3 degrees) in 3D.
 *
 * Advection: direction-split geometric VOF of Weymouth & Yue, J. Comput. Phys. 229,
 *   2853-2865, 2010. One sweep along d,
 *       c <- c - [ (F_{d+1/2} - F_{d-1/2}) - c_c (U_{d+1/2} - U_{d-1/2}) ] / V_open,
 *   F = A * (liquid volume of the upwind cell in the slab of width |u| dt / h next to the
 *   face, from that cell's PLIC plane), U = A u dt / h, A the face aperture, V_open the
 *   open cell volume fraction, c_c = 1 where c > 1/2 at the start of the whole step (all
 *   sweeps use the same c_c; the sweep order should alternate between steps). With a
 *   discretely divergence-free field, sum_d (U_{d+1/2} - U_{d-1/2}) = 0, so the three
 *   c_c terms of a step cancel and the liquid volume sum(c V_open) changes only by the
 *   fluxes F through the block boundary; each face flux is computed once and used by both
 *   of its cells, so the F-part telescopes exactly.
 *   CFL: W&Y state that the scheme is conservative and bounded (0 <= c <= 1) for
 *       max |u| dt / h <= 1/2 in each sweep
 *   (the same limit, CFL 0.5, is the documented default of Basilisk's implementation of
 *   this scheme, src/vof.h). In uniform flow (no c_c term) the flux limits of sweptFlux
 *   keep 0 <= c <= 1 up to |u| dt / h <= 1. In cut cells the update divides by V_open, so
 *   the effective limit is A |u| dt / h <= V_open / 2 (small-cell problem: the caller
 *   merges small cells or limits dt); c is never clipped here, clipping would break
 *   conservation.
 *
 * Ghosts: a sweep reads c on the interior grown by 2 cells along the sweep axis and 1
 *   across it, edge ghosts included (the donor of a boundary face is a ghost cell, and its
 *   MYC normal needs its own 3x3x3 block; with PETSc: a DMDA box stencil of width 2).
 *   Face fluxes at the block boundary are computed from the ghost data exactly as the
 *   neighbouring block computes them, so identical ghosts give bitwise identical boundary
 *   fluxes and global conservation.
 */
#include "Array3.hpp"
#include "core/Conventions.hpp"

namespace slosh6::plic {

/// Volume fraction of the unit cube [0,1]^3 lying on the side n.x <= alpha of the plane.
/// A zero normal gives 1 for alpha >= 0 and 0 otherwise.
double cubeVolume(const Vec3& n, double alpha);

/// Inverse: alpha such that cubeVolume(n, alpha) == c, for c in [0,1] (c=0 and c=1 give the
/// extreme alphas, c outside [0,1] is clamped). A zero normal gives 0.
double cubeAlpha(const Vec3& n, double c);

/// Volume (as a fraction of the unit cube) of the part of the axis-aligned sub-box [lo, hi]
/// of the unit cube with n.x <= alpha. An empty box (hi_i <= lo_i) gives 0.
double boxVolume(const Vec3& n, double alpha, const Vec3& lo, const Vec3& hi);

/// Centroid (unit-cube coordinates) of the polygon where the plane n.x = alpha cuts the unit
/// cube. Where the plane misses the cube (or n = 0) it is the cube vertex nearest the plane.
Vec3 interfaceCentroid(const Vec3& n, double alpha);

/// Area of that polygon (unit cube: 1 for a plane parallel to a face, sqrt(2) for the
/// diagonal plane x = y); 0 where the plane misses the cube.
double interfaceArea(const Vec3& n, double alpha);

/// Both at once (one polygon).
struct InterfacePolygon {
  Vec3 centroid = Vec3::Zero();
  double area = 0.0;
};
InterfacePolygon interfacePolygon(const Vec3& n, double alpha);

/// Interface normal in cell (i,j,k) from the 3x3x3 neighbourhood of volume fractions c,
/// Mixed Youngs-Centred (Aulisa et al. 2007). Points from liquid (c=1) towards gas (c=0),
/// n ~ -grad c, normalised so |n_x|+|n_y|+|n_z| = 1; zero where c is uniform on the block.
/// Reads c(i-1..i+1, j-1..j+1, k-1..k+1).
Vec3 mycNormal(const Array3<const double>& c, int i, int j, int k);

/// Geometric flux for direction-split advection (Weymouth & Yue 2010): the liquid volume,
/// as a fraction of the cell volume, of the donor cell with fraction c and normal n that
/// crosses its face along `axis` in one sweep: courant = u dt / h (|courant| <= 1; > 0:
/// through the high face, < 0: through the low face). Returns the magnitude, in
/// [max(0, c - 1 + |courant|), min(c, |courant|)]; the direction is the sign of courant.
/// c <= 0 gives 0, c >= 1 gives |courant|, a zero normal gives c |courant|.
double sweptFlux(double c, const Vec3& n, int axis, double courant);

/// ccFlag = 1 where c > 1/2, else 0, on `box`: the c_c of Weymouth & Yue 2010, to be taken
/// once before the first sweep of a step and passed unchanged to its sweeps.
void fillCcFlag(Array3<const double> c, Array3<double> ccFlag, const IndexBox& box);

/// One direction-split sweep along `axis`: c <- c - (F_high - F_low) + cc * (U_high - U_low)
/// (each divided by cellVolume), where F are geometric fluxes (sweptFlux from the donor cell
/// with its MYC normal from the current c, times the face aperture) and U = aperture * u dt/h
/// are the face Courant numbers; cc is ccFlag (see fillCcFlag). Updates c on the cells of
/// `interior`. Reads c on interior grown by 2 (ghosts filled by the caller; see "Ghosts"
/// above), ccFlag and cellVolume on interior, u and aperture on the faces of interior along
/// `axis` (indices start..start+size along `axis`). u(i,j,k) is the velocity on the low
/// face of cell (i,j,k) along `axis`; aperture likewise (0 closed, 1 open). cellVolume is
/// the open volume fraction of each cell (0..1); cells with zero open volume are skipped,
/// so every face of such a cell must be closed. Requires |u| dt / h <= 1 on open faces
/// (1/2 for boundedness).
void advectSweep(Array3<double> c, Array3<const double> ccFlag, Array3<const double> u,
                 Array3<const double> aperture, Array3<const double> cellVolume, int axis,
                 double dt, double h, const IndexBox& interior);

}  // namespace slosh6::plic
