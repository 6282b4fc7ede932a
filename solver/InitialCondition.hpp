#pragma once
/*
 * Initial liquid distribution in a tank, as volume fractions of the cells' open volumes:
 *   flat        free surface normal to the initial specific force f0, the liquid on the
 *               side it settles to: { x : f0^.x <= s + A cos(pi (x - x_min) / L) }, A an
 *               optional first-mode displacement along the tank x axis;
 *   paraboloid  liquid spinning rigidly at Omega about the tank z axis under an axial
 *               specific force a (seed 2 Eqs. 1-3): { x : z <= z0 + Omega^2 r^2 / (2a) };
 *   drop        a liquid sphere { x : |x - x0| <= R } (static-drop benchmark, zero g);
 *   file        c, face velocities and pressure of a snapshot (TankFlowSolver reads it).
 * The level s (or z0) is found so that the liquid volume matches the target: bisection on
 * coarse samples to 1/64 of a cell, then secant steps on the fine samples (the volume grows
 * with the level at the rate of the free surface's area, nearly constant across a cell:
 * two or three fine fills instead of a bisection's ten), and the last sample-sized remainder is
 * spread over the interface cells in proportion to their open volume, so the discrete liquid volume
 * equals the target to round-off. Cells cut by the surface are sampled on a regular sub-grid
 * (subsamples^3 points, each counted when inside both the tank and the liquid region); a drop's
 * fractions are those of an embedded sphere (EmbeddedGeometry.hpp), accurate to ~1e-7.
 */
#include <string>

#include "FlowFields.hpp"
#include "geometry/TankShape.hpp"

namespace slosh6 {

struct InitialSurface {
  enum class Kind { Flat, Paraboloid, Drop, File };
  Kind kind = Kind::Flat;
  Vec3 specificForce = Vec3::UnitZ();  ///< flat: direction of f0 (any length), T axes
  double spinRate = 0.0;               ///< paraboloid: Omega, rad/s
  double axialAcceleration = 0.0;      ///< paraboloid: a > 0 along +z, m/s^2
  /// Flat: the surface displaced by A cos(pi (x - x_min) / L) along the tank x axis (the
  /// first sloshing mode of a rectangular tank of length L = x_max - x_min).
  double perturbation = 0.0;
  double xMin = 0.0;
  double xLength = 1.0;
  /// Drop: a liquid sphere centred at `centre`; its radius follows from the volume.
  Vec3 centre = Vec3::Zero();
  /// File: a field snapshot written earlier on the same grid (FieldOutput.hpp).
  std::string file;
  /// Any kind: the fields from this snapshot or checkpoint instead (a restart), the kind
  /// still choosing the decomposition (TankFlowSolver) so that it is the first run's.
  std::string fieldsFrom;
};

/// Sub-samples per cell edge in cells cut by the free surface (4096 points: fractions to
/// ~1/4000 before the volume correction). Drops are embedded exactly instead.
inline constexpr int initialSubsamples = 16;
/// Sub-samples per cell edge while the level is searched (fractions to ~1/60).
inline constexpr int bisectionSubsamples = 4;

/// Fill fields.c (owned and ghosts) with `volume` m^3 of liquid; returns the level found.
double initialiseLiquid(FlowFields& fields, const TankDomain& domain, const TankShape& shape,
                        const InitialSurface& surface, double volume);

}  // namespace slosh6
