#include "TankHistory.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

#include "output/Hdf5.hpp"

#ifndef SLOSH6_VERSION
#define SLOSH6_VERSION "unknown"
#endif

namespace slosh6 {
namespace {

struct SeriesSpec {
  const char* path;
  std::size_t columns;  ///< 0: one value per row
  const char* units;
  const char* names;
};

/// The series in the order row() sets them; the time first (HistoryWriter writes it last
/// in each flush, so its length counts the complete rows).
constexpr std::array<SeriesSpec, 16> series{{
    {"/tank/time", 0, "s", ""},
    {"/tank/force", 3, "N", "x,y,z"},
    {"/tank/moment", 3, "N m", "x,y,z"},
    {"/tank/liquid_com", 3, "m", "x,y,z"},
    {"/tank/liquid_volume", 0, "m^3", ""},
    {"/tank/fluid_mass", 0, "kg", ""},
    {"/tank/fluid_momentum", 3, "N s", "x,y,z"},
    {"/tank/kinetic_energy", 0, "J", ""},
    {"/tank/poisson_iterations", 0, "1", ""},
    {"/tank/dt", 0, "s", ""},
    {"/tank/max_cfl", 0, "1", ""},
    {"/tank/max_divergence", 0, "1/s", ""},
    {"/tank/steps", 0, "1", ""},
    {"/tank/specific_force", 3, "m/s^2", "x,y,z"},
    {"/tank/omega", 3, "rad/s", "x,y,z"},
    {"/tank/wall_elevation", 2, "m", "x_min,x_max"},
}};

/// Flush interval of tank.h5, s of wall time.
constexpr double flushInterval = 2.0;

}  // namespace

TankHistory::TankHistory(const std::string& path, const TankRunDeck& deck,
                         const TankFlowSolver& solver)
    : w_(path, flushInterval) {
  w_.setRootAttribute("deck", deck.resolvedYaml);
  w_.setRootAttribute("deck_file", deck.file);
  w_.setRootAttribute("slosh6_version", SLOSH6_VERSION);
  const UniformGrid& g = solver.grid();
  std::ostringstream grid;
  grid << g.n[0] << "x" << g.n[1] << "x" << g.n[2] << " cells of " << g.h << " m";
  w_.setRootAttribute("grid", grid.str());
  for (const SeriesSpec& s : series)
    ids_.push_back(w_.addSeries(s.path, s.columns, s.units, s.names));
}

EarlierRows TankHistory::readEarlier(const std::string& path, double until) {
  const h5::Handle file = h5::openFileReadOnlySwmr(path);
  EarlierRows out;
  std::size_t columns = 0;
  const std::vector<double> time = h5::readRows(file.id(), series[0].path, columns);
  while (out.rows < time.size() && time[out.rows] <= until) ++out.rows;
  for (const SeriesSpec& s : series) {
    std::vector<double> values = h5::readRows(file.id(), s.path, columns);
    if (columns != std::max<std::size_t>(s.columns, 1) || values.size() < out.rows * columns) {
      throw std::runtime_error(path + ": " + s.path + " does not hold the rows of its time");
    }
    values.resize(out.rows * columns);
    out.series.push_back(std::move(values));
  }
  return out;
}

double TankHistory::replay(const EarlierRows& earlier) {
  for (std::size_t r = 0; r < earlier.rows; ++r) {
    for (std::size_t i = 0; i < series.size(); ++i) {
      const std::size_t width = std::max<std::size_t>(series[i].columns, 1);
      w_.set(ids_[i], std::span<const double>(earlier.series[i].data() + r * width, width));
    }
    w_.endRow();
  }
  return earlier.rows > 0 ? earlier.series[0][earlier.rows - 1]
                          : -std::numeric_limits<double>::infinity();
}

void TankHistory::row(const TankKinematics& k, const TankFlowSolver& s, double meanIterations,
                      const std::array<double, 2>& elevation) {
  const TankIntegrals& q = s.integrals();
  const SolverStatistics& st = s.statistics();
  const auto vec = [](const Vec3& v) { return std::vector<double>{v.x(), v.y(), v.z()}; };
  const std::array<std::vector<double>, series.size()> values{{
      {k.time},
      vec(q.loads.force),
      vec(q.loads.moment),
      vec(q.liquidCom),
      {q.liquidVolume},
      {q.contents.mass},
      vec(q.contents.relativeMomentum),
      {q.kineticEnergy},
      {meanIterations},
      {st.lastDt},
      {st.maxCourant},
      {st.maxDivergence},
      {static_cast<double>(s.totalSteps())},
      vec(k.specificForce),
      vec(k.omega),
      {elevation[0], elevation[1]},
  }};
  for (std::size_t i = 0; i < series.size(); ++i) w_.set(ids_[i], values[i]);
  w_.endRow();
}

}  // namespace slosh6
