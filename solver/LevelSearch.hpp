#pragma once
/*
 * LevelSearch: the level L of a free surface at which a fill holds a given liquid volume,
 * V(L) = V*, for V increasing in L (the liquid region grows with its level).
 *
 * Near the solution dV/dL is the free surface's area A, nearly constant across a cell, so
 * secant steps
 *   L_{n+1} = L_n - (V(L_n) - V*) / s_n,   s_n = (V(L_n) - V(L_{n-1})) / (L_n - L_{n-1}),
 * from a first slope s_0 ~ A converge in two or three fills, where a bisection of a
 * bracket of one cell needs ten for 2^-10 of a cell. Each fill narrows the bracket (its
 * sign of V - V*), and a step that would leave the bracket (a slope <= 0, or a step
 * function's plateau) is replaced by the bracket's midpoint, so the search never does
 * worse than bisection (regula falsi safeguarded as in Dekker's method; Brent,
 * Algorithms for Minimization without Derivatives, 1973, ch. 4).
 */
#include <array>
#include <functional>

namespace slosh6 {

struct LevelFill {
  double level = 0.0;
  double filled = 0.0;  ///< V(level), m^3: the last fill evaluated
  int fills = 0;        ///< V evaluations made
};

/// The level at which `fillAt` holds `volume`, from `start` with `slope` (dV/dL, m^2) as
/// the first estimate, inside `bracket` (lower, upper): stops when the next step would be
/// at most `tolerance` (m), or the bracket is that narrow, or after `maxFills` fills.
LevelFill levelForVolume(const std::function<double(double)>& fillAt, double volume, double start,
                         double slope, std::array<double, 2> bracket, double tolerance,
                         int maxFills);

}  // namespace slosh6
