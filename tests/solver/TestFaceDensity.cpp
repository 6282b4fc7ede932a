// FaceDensity's weight fraction: the pressures it gives a column of liquid
// under a free surface are the cell averages of the exact hydrostatic pressure, wherever the
// surface lies in its cell; and its limits and bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "FaceDensity.hpp"

namespace slosh6 {
namespace {

constexpr double rhoL = 1000.0, g = 9.81, h = 0.1;
constexpr int cells = 8;

/// Cell average of p = rho g (surface - z)+ over the cell [k h, (k + 1) h].
double exactCellAverage(double surface, int k) {
  const double lo = k * h, hi = lo + h;
  if (surface <= lo) return 0.0;
  if (surface >= hi) return rhoL * g * (surface - 0.5 * (lo + hi));
  return rhoL * g * (surface - lo) * (surface - lo) / (2.0 * h);
}

TEST(FaceDensity, ColumnPressuresAreCellAveragesOfTheHydrostaticPressure) {
  // Surfaces on a grid plane, at cell centres and in between; gas weightless.
  for (double surface : {0.3, 0.35, 0.3001, 0.3999, 0.42, 0.61, 0.05}) {
    std::vector<double> c(cells);
    for (int k = 0; k < cells; ++k) c[k] = std::clamp(surface / h - k, 0.0, 1.0);
    std::vector<double> p(cells, 0.0);  // top cell: gas at p = 0
    for (int k = cells - 2; k >= 0; --k) {
      p[k] = p[k + 1] + rhoL * g * h * faceWeightFraction(c[k], c[k + 1]);
    }
    for (int k = 0; k < cells; ++k) {
      // Round-off of a sum of at most eight terms of the size of rho g h.
      EXPECT_NEAR(p[k], exactCellAverage(surface, k), 1e-12 * rhoL * g * cells * h)
          << "surface " << surface << ", cell " << k;
    }
  }
}

TEST(FaceDensity, LimitsSymmetryAndBounds) {
  EXPECT_EQ(faceWeightFraction(0.0, 0.0), 0.0);
  EXPECT_EQ(faceWeightFraction(1.0, 1.0), 1.0);
  EXPECT_EQ(faceWeightFraction(0.3, 0.3), 0.3);  // along a layer: the layer's fraction
  EXPECT_EQ(faceWeightFraction(1.0, 0.0), 0.5);  // surface on the face
  constexpr int steps = 8;
  for (int ia = 0; ia <= steps; ++ia) {
    const double a = static_cast<double>(ia) / steps;
    for (int ib = 0; ib <= steps; ++ib) {
      const double b = static_cast<double>(ib) / steps;
      const double cf = faceWeightFraction(a, b);
      EXPECT_EQ(cf, faceWeightFraction(b, a));
      // Within (max - min)/2 of the mean of the two: c_f - mean = (a - b)(a + b - 1)/2.
      EXPECT_LE(std::abs(cf - 0.5 * (a + b)), 0.5 * std::abs(a - b) + 1e-15);
      EXPECT_GE(cf, 0.0);
      EXPECT_LE(cf, 1.0);
    }
  }
}

}  // namespace
}  // namespace slosh6
