// LevelSearch: the free-surface level at which a fill holds a volume, on model fills
// whose root is known: a linear fill (the secant is exact after its first step), the
// step function that a sampled fill is (plateaus of 1/16 of a cell), a nonlinear fill
// (a spherical cap) and a missing slope (bisection alone).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "LevelSearch.hpp"

namespace slosh6 {
namespace {

// A 1 m^2 surface over a cell of 1/64 m, the initial condition's search: bracket of one
// cell about the start, tolerance 2^-10 of a cell.
constexpr double area = 1.0, cell = 1.0 / 64.0, tolerance = cell / 1024.0;
constexpr int maxFills = 20;

TEST(LevelSearch, LinearFillIsExactAfterOneSecantStep) {
  const double root = 0.3 * cell, volume = 0.25;
  int calls = 0;
  const auto fill = [&](double level) {
    ++calls;
    return volume + area * (level - root);
  };
  // First slope 30 % low: the Newton step overshoots, the secant through two fills of a
  // linear function lands on the root (to round-off of the volume, 1e-16 / 1 m^2).
  const LevelFill r =
      levelForVolume(fill, volume, 0.0, 0.7 * area, {-0.5 * cell, 0.5 * cell}, tolerance, maxFills);
  EXPECT_NEAR(r.level, root, 1e-14);
  EXPECT_EQ(r.fills, 3);
  EXPECT_EQ(calls, r.fills);
  EXPECT_DOUBLE_EQ(r.filled, fill(r.level));
}

TEST(LevelSearch, SampledFillEndsOnTheRootsPlateau) {
  // Samples 1/16 of a cell apart: the fill steps by area * cell / 16 at each sample plane,
  // so no level holds the volume exactly; the level found must lie within one plateau of
  // the root, V(level) within one step of the volume, in a few fills.
  const double spacing = cell / 16.0, root = 0.37 * cell, volume = 0.25;
  const auto fill = [&](double level) {
    return volume + area * spacing * std::floor((level - root) / spacing + 0.5);
  };
  const LevelFill r =
      levelForVolume(fill, volume, 0.0, 1.1 * area, {-0.5 * cell, 0.5 * cell}, tolerance, maxFills);
  EXPECT_LE(std::abs(r.level - root), spacing);
  EXPECT_LE(std::abs(r.filled - volume), area * spacing);
  EXPECT_LE(r.fills, 4);
}

TEST(LevelSearch, SphericalCapConvergesInsideItsBracket) {
  // A sphere of radius R filled from its bottom to height z: V = pi z^2 (3R - z) / 3,
  // dV/dz = pi z (2R - z). Start one third of a cell off with the slope there.
  const double radius = 0.5, depth = 0.1;
  const auto cap = [&](double z) { return std::numbers::pi * z * z * (3.0 * radius - z) / 3.0; };
  const double start = depth - cell / 3.0;
  const double slope = std::numbers::pi * start * (2.0 * radius - start);
  const LevelFill r = levelForVolume(cap, cap(depth), start, slope,
                                     {start - 0.5 * cell, start + 0.5 * cell}, tolerance, maxFills);
  // Secant convergence (order 1.6) from a third of a cell: the step below the tolerance
  // leaves an error well under it.
  EXPECT_LE(std::abs(r.level - depth), tolerance);
  EXPECT_LE(r.fills, 5);
}

TEST(LevelSearch, WithoutASlopeItBisects) {
  // A fill flat across the bracket's lower half (the surface in a cell no sample sees)
  // gives no slope there: midpoints until a rise appears, never a step outside.
  const double root = 0.4 * cell, volume = 1.0;
  const auto fill = [&](double level) {
    return level < 0.0 ? volume - area * 0.4 * cell : volume + area * (level - root);
  };
  const LevelFill r = levelForVolume(fill, volume, -0.25 * cell, 0.0, {-0.5 * cell, 0.5 * cell},
                                     tolerance, maxFills);
  EXPECT_LE(std::abs(r.level - root), tolerance);
  // Bisection of one cell to 2^-10 takes 10 fills; one rise allows the secant to finish.
  EXPECT_LE(r.fills, 10);
}

}  // namespace
}  // namespace slosh6
