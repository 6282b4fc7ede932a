#pragma once
/*
 * TankHistory: the time history of `slosh6 tank` in DIR/tank.h5 (rank 0; HistoryWriter:
 * buffered, flushed, readable after a kill), one row per output interval:
 *   /tank/time, force, moment (about the tank origin), liquid_com, liquid_volume,
 *   fluid_mass, fluid_momentum, kinetic_energy, poisson_iterations (mean per step),
 *   dt, max_cfl, max_divergence, steps (since t = 0), specific_force, omega,
 *   wall_elevation (liquid height at the x_min and x_max walls).
 * A restarted run keeps the rows of the run it continues up to its checkpoint's time
 * (read back from the file that run left, then written anew) and appends its own.
 */
#include <array>
#include <string>
#include <vector>

#include "TankFlowSolver.hpp"
#include "input/Deck.hpp"
#include "output/HistoryWriter.hpp"

namespace slosh6 {

/// Rows of an earlier tank.h5, series by series in TankHistory's order.
struct EarlierRows {
  std::vector<std::vector<double>> series;
  std::size_t rows = 0;
};

class TankHistory {
 public:
  TankHistory(const std::string& path, const TankRunDeck& deck, const TankFlowSolver& solver);

  /// The rows of `path` (a history another run left, perhaps killed) up to time `until`.
  [[nodiscard]] static EarlierRows readEarlier(const std::string& path, double until);
  /// Write earlier rows ahead of this run's; returns the time of the last (or -inf).
  double replay(const EarlierRows& earlier);

  void row(const TankKinematics& k, const TankFlowSolver& s, double meanIterations,
           const std::array<double, 2>& elevation);
  void flush() { w_.flush(); }

 private:
  HistoryWriter w_;
  std::vector<std::size_t> ids_;
};

}  // namespace slosh6
