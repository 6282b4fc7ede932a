#pragma once
/*
 * Deck: the validated content of an input deck, in the types the simulation uses.
 * loadDeck() reads the YAML file, applies --set overrides, validates it against
 * deckSchema() (types, ranges, unknown and missing keys), fills in defaults, checks the
 * relations between keys, and throws InputError listing every problem as
 *   FILE:LINE: key.path: reason
 * (or "--set key.path=value: ..." for a problem in an override).
 */
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dynamics/DryBodyDynamics.hpp"
#include "fsw/Guidance.hpp"
#include "fsw/PhasePlaneController.hpp"
#include "geometry/TankShape.hpp"
#include "propulsion/Propulsion.hpp"
#include "sensors/Sensors.hpp"
#include "slosh/SpinningAnalog.hpp"
#include "slosh/SpringMassAnalog.hpp"

#include <yaml-cpp/yaml.h>

namespace slosh6 {

/// Where a deck item came from, for errors found after parsing.
struct DeckLocation {
  std::string file;
  int line = 0;
  std::string path;
  [[nodiscard]] std::string describe() const;
};

struct GasProperties {
  double density = 0.0;
  double viscosity = 0.0;
};

/// Settings of a CFD tank model (mapped onto the solver's CfdSettings).
struct CfdDeck {
  double cellSize = 0.0;  ///< 0: from cells
  long cells = 0;
  double courant = 0.45;
  double maxTimeStep = 0.0;  ///< 0: none
  double pressureTolerance = 1e-7;
  double rebuildFactor = 0.0;              ///< 0: by preconditioner
  double contactAngle = 0.0;               ///< degrees, through the liquid
  std::string wallShear = "stokes_layer";  ///< stokes_layer | resolved
  std::string initial = "flat";            ///< flat | paraboloid
  double perturbation = 0.0;               ///< flat: first-mode amplitude along the tank x axis, m
  double spinRate = 0.0;                   ///< paraboloid
  std::string file;                        ///< file: snapshot path
  Vec3 dropCentre = Vec3::Zero();          ///< drop
};

struct TankDeck {
  std::string name;
  TankShape shape = TankShape::sphere(1.0);
  TankMount mount;
  LiquidProperties liquid;
  std::optional<GasProperties> ullage;
  double liquidMass = 0.0;
  std::string modelType;
  LateralAnalogConfig lateral;
  SpinningAnalogConfig spinning;
  std::vector<double> initialState;
  CfdDeck cfd;
  DeckLocation modelLocation;
};

/// Prescribed motion of a tank (slosh6 tank): steady specific force plus an excitation.
struct TankMotionDeck {
  Vec3 specificForce = Vec3::Zero();
  std::string type = "constant";  ///< constant | harmonic | pitch | spin-up | impulse
  Vec3 axis = Vec3::UnitZ();
  double amplitude = 0.0;
  double frequency = 0.0;
  double rate = 0.0;
  double rampTime = 0.0;
  double deltaV = 0.0;
  double duration = 0.0;
};

/// A `slosh6 tank` deck: one tank with its contents and CFD settings under a motion.
struct TankRunDeck {
  std::string file;
  TankShape shape = TankShape::sphere(1.0);
  LiquidProperties liquid;
  GasProperties gas;
  double liquidMass = 0.0;
  CfdDeck cfd;
  TankMotionDeck motion;
  double endTime = 0.0;
  double outputInterval = 0.0;
  double fieldInterval = 0.0;
  double progressInterval = 0.0;
  double checkpointInterval = 0.0;  ///< s of wall time; 0: at the end and on a stop only
  std::string resolvedYaml;
};

/// Read, override, validate and convert a tank deck; throws InputError.
[[nodiscard]] TankRunDeck loadTankDeck(const std::string& file,
                                       const std::vector<std::string>& overrides);

struct FswDeck {
  std::optional<Vec3> com;
  std::optional<Mat3> inertia;
  std::vector<std::size_t> acsThrusters;
  std::array<PhasePlaneGains, 3> gains;
  double estimatorGain = 1.0;
  std::vector<GuidanceSegment> timeline;  ///< maxAcceleration 0: derive from ACS authority
  DeckLocation acsLocation;
};

struct OutputDeck {
  std::int64_t everySteps = 1;
  double flushInterval = 2.0;
  double progressInterval = 2.0;
  std::string label;  ///< empty: the fluid models
};

struct Deck {
  std::string file;
  double dt = 0.0;
  double startTime = 0.0;
  double endTime = 0.0;
  std::uint64_t seed = 1;
  Vec3 gravity = Vec3::Zero();
  double maxBodyRate = 0.0;
  RigidBodyState initial;
  DryBody dry;
  std::vector<TankDeck> tanks;
  std::vector<ThrustSource> thrusters;
  std::vector<std::string> thrusterGroups;
  std::vector<ThrustSource> engines;
  GyroConfig gyro;
  AttitudeSensorConfig attitude;
  FswDeck fsw;
  OutputDeck output;
  std::string resolvedYaml;  ///< the deck after overrides and defaults

  /// Number of flight-code steps: the run ends at the first step at or after end_time.
  [[nodiscard]] std::int64_t steps() const;
  /// Time of the last step, start_time + steps() dt.
  [[nodiscard]] double stopTime() const { return startTime + static_cast<double>(steps()) * dt; }
};

/// Read, override, validate and convert a deck; throws InputError.
[[nodiscard]] Deck loadDeck(const std::string& file, const std::vector<std::string>& overrides);

/// Apply "key.path=value" to a YAML tree (list items by name, index or *); throws
/// InputError for a malformed override.
void applyOverride(YAML::Node& root, const std::string& assignment);

/// The deck reference in Markdown, generated from the schema.
[[nodiscard]] std::string deckReference();

}  // namespace slosh6
