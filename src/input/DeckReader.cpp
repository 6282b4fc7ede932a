#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/Errors.hpp"
#include "input/Deck.hpp"
#include "input/DeckSchema.hpp"

namespace slosh6 {
namespace {

using schema::Issue;
using schema::lineOf;

// ---- overrides ------------------------------------------------------------------------

struct Override {
  std::string path;
  std::string text;
};

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : path) {
    if (c == '.' || c == '[' || c == ']') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  if (!part.empty()) parts.push_back(part);
  return parts;
}

bool isIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

void assign(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
            const YAML::Node& value, const std::string& assignment) {
  const std::string& key = parts[i];
  const bool last = i + 1 == parts.size();
  if (node.IsSequence()) {
    bool matched = false;
    for (std::size_t k = 0; k < node.size(); ++k) {
      YAML::Node item = node[k];
      const bool byName = item.IsMap() && item["name"] && item["name"].Scalar() == key;
      if (key == "*" || byName || (isIndex(key) && std::stoul(key) == k)) {
        matched = true;
        if (last) {
          node[k] = YAML::Clone(value);
        } else {
          assign(item, parts, i + 1, value, assignment);
        }
      }
    }
    if (!matched) {
      throw InputError("--set " + assignment + ": no list item '" + key + "' (give its name, " +
                       "its index or *)");
    }
    return;
  }
  if (!node.IsMap() && node.IsDefined() && !node.IsNull()) {
    throw InputError("--set " + assignment + ": '" + key + "' is below a value that is not a map");
  }
  if (last) {
    node[key] = YAML::Clone(value);
    return;
  }
  YAML::Node child = node[key];
  if (!child || child.IsNull()) node[key] = YAML::Node(YAML::NodeType::Map);
  assign(node[key], parts, i + 1, value, assignment);
}

Override parseOverride(const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + assignment + ": expected key.path=value");
  }
  return {assignment.substr(0, eq), assignment.substr(eq + 1)};
}

/// The override an issue belongs to, if any (longest matching prefix, * matching items).
const Override* overrideOf(const std::string& issuePath, const std::vector<Override>& overrides) {
  const std::vector<std::string> p = splitPath(issuePath);
  const Override* best = nullptr;
  std::size_t bestLength = 0;
  for (const Override& o : overrides) {
    const std::vector<std::string> q = splitPath(o.path);
    if (q.size() > p.size() || q.size() < bestLength) continue;
    bool match = true;
    for (std::size_t i = 0; i < q.size() && match; ++i) match = q[i] == "*" || q[i] == p[i];
    if (match) {
      best = &o;
      bestLength = q.size();
    }
  }
  return best;
}

[[noreturn]] void raise(const std::string& file, const std::vector<Issue>& issues,
                        const std::vector<Override>& overrides) {
  std::ostringstream msg;
  for (std::size_t i = 0; i < issues.size(); ++i) {
    const Issue& is = issues[i];
    if (i > 0) msg << "\n";
    if (const Override* o = overrideOf(is.path, overrides)) {
      msg << "--set " << o->path << "=" << o->text;
    } else {
      msg << file << ":" << is.line;
    }
    msg << ": " << (is.path.empty() ? "(deck)" : is.path) << ": " << is.message;
  }
  throw InputError(msg.str());
}

// ---- typed reading ---------------------------------------------------------------------

Vec3 vec3(const YAML::Node& n) {
  return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
}

Quat quat(const YAML::Node& n) {
  return Quat(n[0].as<double>(), n[1].as<double>(), n[2].as<double>(), n[3].as<double>())
      .normalized();
}

Mat3 mat3(const YAML::Node& n) {
  Mat3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      m(i, j) = n[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].as<double>();
  }
  return 0.5 * (m + m.transpose());
}

std::string show(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::optional<double> maybe(const YAML::Node& n, const char* key) {
  if (n[key]) return n[key].as<double>();
  return std::nullopt;
}

/// Gathers the relational problems of a validated deck.
class Reader {
 public:
  Reader(std::string file, std::vector<Issue>& issues) : file_(std::move(file)), issues_(issues) {}

  void fail(const YAML::Node& at, const std::string& path, const std::string& why) {
    issues_.push_back({lineOf(at), path, why});
  }

  /// Number of dt in `interval`, which must be a whole multiple.
  std::int64_t multipleOf(double dt, const YAML::Node& at, const std::string& path) {
    const double interval = at.as<double>();
    const double n = std::round(interval / dt);
    constexpr double relativeTolerance = 1e-9;
    if (n < 1.0 || std::abs(interval - n * dt) > relativeTolerance * interval) {
      fail(at, path, "must be a whole multiple of simulation.dt = " + show(dt) + " s");
      return 1;
    }
    return static_cast<std::int64_t>(n);
  }

  void simulation(const YAML::Node& s, Deck& d) {
    d.dt = s["dt"].as<double>();
    d.startTime = s["start_time"].as<double>();
    d.endTime = s["end_time"].as<double>();
    if (!(d.endTime > d.startTime)) {
      fail(s["end_time"], "simulation.end_time", "must be later than simulation.start_time");
    }
    d.seed = s["seed"].as<std::uint64_t>();
    d.gravity = vec3(s["gravity"]);
    d.maxBodyRate = s["max_body_rate"].as<double>();
  }

  void vehicle(const YAML::Node& root, Deck& d) {
    const YAML::Node v = root["vehicle"];
    d.dry.mass = v["dry_mass"].as<double>();
    d.dry.com = vec3(v["dry_com"]);
    d.dry.inertia = mat3(v["dry_inertia"]);
    const YAML::Node s = root["initial_state"];
    d.initial.position = vec3(s["position"]);
    d.initial.velocity = vec3(s["velocity"]);
    d.initial.attitude = quat(s["attitude"]);
    d.initial.omega = vec3(s["body_rate"]);
  }

  TankShape shape(const YAML::Node& t) {
    const std::string kind = t["shape"].Scalar();
    if (kind == "capsule") {
      return TankShape::capsule(t["radius"].as<double>(), t["cylinder_length"].as<double>());
    }
    if (kind == "sphere") return TankShape::sphere(t["radius"].as<double>());
    if (kind == "cylinder") {
      return TankShape::cylinder(t["radius"].as<double>(), t["length"].as<double>());
    }
    return TankShape::box(vec3(t["size"]));
  }

  void model(const YAML::Node& m, const std::string& path, TankDeck& tank) {
    tank.modelType = m["type"].Scalar();
    tank.modelLocation = {file_, lineOf(m), path};
    if (tank.modelType == "frozen" || tank.modelType == "cfd") return;
    const auto correlation = m["damping_correlation"].Scalar() == "stephens"
                                 ? DampingCorrelation::Stephens
                                 : DampingCorrelation::Mikishev;
    if (tank.modelType == "spinning") {
      SpinningAnalogConfig& c = tank.spinning;
      c.designAcceleration = m["design_acceleration"].as<double>();
      c.correlation = correlation;
      c.nominalSpinRate = m["spin_rate"].as<double>();
      c.axialFrequency = m["axial_frequency"].as<double>();
      c.nutationFrequency = maybe(m, "nutation_frequency");
      c.nutationDampingRatio = maybe(m, "nutation_damping_ratio");
      c.nutationArm = maybe(m, "nutation_arm");
      c.spinCouplingTime = maybe(m, "spin_coupling_time");
      c.axialDampingRatio = maybe(m, "axial_damping_ratio");
      initialState(m["initial_state"], {"axial", "spin", "nutation"}, tank);
      return;
    }
    LateralAnalogConfig& c = tank.lateral;
    c.designAcceleration = m["design_acceleration"].as<double>();
    c.correlation = correlation;
    c.overrides.frequency = maybe(m, "frequency");
    c.overrides.sloshMass = maybe(m, "slosh_mass");
    c.overrides.sloshHeight = maybe(m, "slosh_height");
    c.overrides.dampingRatio = maybe(m, "damping_ratio");
    c.overrides.pendulumLength = maybe(m, "pendulum_length");
    if (tank.modelType == "pendulum") {
      initialState(m["initial_state"], {"swing_x", "swing_y"}, tank);
    } else {
      initialState(m["initial_state"], {"slosh_x", "slosh_y"}, tank);
    }
  }

  static void initialState(const YAML::Node& s, const std::vector<std::string>& names,
                           TankDeck& tank) {
    for (const std::string& n : names) tank.initialState.push_back(s[n].as<double>());
    for (const std::string& n : names) tank.initialState.push_back(s[n + "_rate"].as<double>());
  }

  /// Liquid properties, ullage and fill of a tank map; returns the liquid mass.
  double contents(const YAML::Node& t, const std::string& path, const TankShape& shape,
                  LiquidProperties& liquid, std::optional<GasProperties>& ullage) {
    const YAML::Node l = t["liquid"];
    liquid = {l["density"].as<double>(), l["viscosity"].as<double>(),
              l["surface_tension"].as<double>()};
    if (const YAML::Node u = t["ullage"]) {
      ullage = GasProperties{u["density"].as<double>(), u["viscosity"].as<double>()};
    }
    const YAML::Node fill = t["fill"];
    const double capacity = liquid.density * shape.volume();
    if (fill["fraction"].IsDefined() == fill["mass"].IsDefined()) {
      fail(fill, path + ".fill", "give exactly one of fraction or mass");
      return 0.0;
    }
    if (fill["fraction"]) return fill["fraction"].as<double>() * capacity;
    const double mass = fill["mass"].as<double>();
    if (mass > capacity) {
      fail(fill["mass"], path + ".fill.mass",
           "exceeds the tank's capacity of " + show(capacity) + " kg");
    }
    return mass;
  }

  CfdDeck cfd(const YAML::Node& m, const std::string& path) {
    CfdDeck c;
    if (m["cell_size"].IsDefined() == m["cells"].IsDefined()) {
      fail(m, path, "give exactly one of cell_size or cells");
    }
    if (m["cell_size"]) c.cellSize = m["cell_size"].as<double>();
    if (m["cells"]) c.cells = m["cells"].as<long>();
    c.courant = m["courant"].as<double>();
    if (m["max_time_step"]) c.maxTimeStep = m["max_time_step"].as<double>();
    c.pressureTolerance = m["pressure_tolerance"].as<double>();
    if (m["preconditioner_rebuild"]) c.rebuildFactor = m["preconditioner_rebuild"].as<double>();
    c.contactAngle = m["contact_angle"].as<double>();
    c.wallShear = m["wall_shear"].Scalar();
    const YAML::Node init = m["initial"];
    c.initial = init["type"].Scalar();
    if (init["perturbation"]) c.perturbation = init["perturbation"].as<double>();
    if (init["spin_rate"]) c.spinRate = init["spin_rate"].as<double>();
    if (init["path"]) c.file = init["path"].Scalar();
    if (init["centre"]) c.dropCentre = vec3(init["centre"]);
    return c;
  }

  void tank(const YAML::Node& t, const std::string& path, Deck& d) {
    TankDeck tank;
    tank.name = t["name"].Scalar();
    tank.shape = shape(t);
    tank.mount.name = tank.name;
    tank.mount.origin = vec3(t["position"]);
    const Vec3 z = vec3(t["orientation"]["z_axis"]);
    const Vec3 x = vec3(t["orientation"]["x_axis"]);
    if (z.cross(x).norm() <= 1e-6 * z.norm() * x.norm()) {
      fail(t["orientation"]["x_axis"], path + ".orientation.x_axis",
           "must not be parallel to z_axis");
    } else {
      tank.mount.rotationBodyFromTank = frameFromAxes(z, x);
    }
    tank.liquidMass = contents(t, path, tank.shape, tank.liquid, tank.ullage);
    model(t["model"], path + ".model", tank);
    if (tank.modelType == "cfd") {
      tank.cfd = cfd(t["model"], path + ".model");
      if (!tank.ullage) fail(t, path + ".ullage", "the cfd model needs the ullage gas properties");
    }
    d.tanks.push_back(std::move(tank));
  }

  void tankRun(const YAML::Node& root, TankRunDeck& d) {
    const YAML::Node t = root["tank"];
    d.shape = shape(t);
    std::optional<GasProperties> gas;
    d.liquidMass = contents(t, "tank", d.shape, d.liquid, gas);
    if (gas) {
      d.gas = *gas;
    } else {
      fail(t, "tank.ullage", "the CFD tank needs the ullage gas properties");
    }
    d.cfd = cfd(t["cfd"], "tank.cfd");
    const YAML::Node m = root["motion"];
    TankMotionDeck& mo = d.motion;
    mo.specificForce = vec3(m["specific_force"]);
    mo.type = m["type"].Scalar();
    if (m["axis"]) mo.axis = vec3(m["axis"]).normalized();
    for (const auto& [key, value] : {std::pair{"amplitude", &mo.amplitude},
                                     {"frequency", &mo.frequency},
                                     {"rate", &mo.rate},
                                     {"ramp_time", &mo.rampTime},
                                     {"delta_v", &mo.deltaV},
                                     {"duration", &mo.duration}}) {
      if (m[key]) *value = m[key].as<double>();
    }
    const YAML::Node s = root["simulation"];
    d.endTime = s["end_time"].as<double>();
    d.outputInterval = s["output_interval"].as<double>();
    d.fieldInterval = s["field_interval"].as<double>();
    d.progressInterval = s["progress_interval"].as<double>();
    d.checkpointInterval = s["checkpoint_interval"].as<double>();
  }

  ThrustSource thrustSource(const YAML::Node& n, const std::string& path, const Deck& d) {
    ThrustSource s;
    s.name = n["name"].Scalar();
    s.position = vec3(n["position"]);
    s.direction = vec3(n["direction"]).normalized();
    s.thrust = n["thrust"].as<double>();
    s.isp = n["isp"].as<double>();
    double total = 0.0;
    const YAML::Node feeds = n["feeds"];
    for (std::size_t i = 0; i < feeds.size(); ++i) {
      const std::string tankName = feeds[i]["tank"].Scalar();
      const double fraction = feeds[i]["fraction"].as<double>();
      total += fraction;
      bool found = false;
      for (std::size_t k = 0; k < d.tanks.size(); ++k) {
        if (d.tanks[k].name != tankName) continue;
        s.feeds.push_back({k, fraction});
        found = true;
      }
      if (!found) {
        fail(feeds[i]["tank"], path + ".feeds." + std::to_string(i) + ".tank",
             "no tank named '" + tankName + "'");
      }
    }
    constexpr double sumTolerance = 1e-9;
    if (feeds.size() > 0 && std::abs(total - 1.0) > sumTolerance) {
      fail(feeds, path + ".feeds", "fractions sum to " + show(total) + ", not 1");
    }
    return s;
  }

  void propulsion(const YAML::Node& root, Deck& d) {
    const YAML::Node ts = root["thrusters"];
    for (std::size_t i = 0; i < ts.size(); ++i) {
      d.thrusters.push_back(thrustSource(ts[i], schema::itemPath("thrusters", ts[i], i), d));
      d.thrusterGroups.push_back(ts[i]["group"].Scalar());
    }
    const YAML::Node es = root["engines"];
    for (std::size_t i = 0; i < es.size(); ++i) {
      d.engines.push_back(thrustSource(es[i], schema::itemPath("engines", es[i], i), d));
    }
  }

  void sensors(const YAML::Node& s, Deck& d) {
    const YAML::Node g = s["gyro"];
    d.gyro = {vec3(g["bias"]), g["noise_density"].as<double>(), g["quantization"].as<double>()};
    const YAML::Node a = s["attitude"];
    d.attitude.bias = vec3(a["bias"]);
    d.attitude.noise = a["noise"].as<double>();
    d.attitude.quantization = a["quantization"].as<double>();
    d.attitude.everySteps =
        a["interval"] ? multipleOf(d.dt, a["interval"], "sensors.attitude.interval") : 1;
  }

  GuidanceSegment segment(const YAML::Node& n, const std::string& path, const Deck& d) {
    GuidanceSegment s;
    const std::string type = n["type"].Scalar();
    s.type = type == "roll"   ? GuidanceSegment::Type::Roll
             : type == "slew" ? GuidanceSegment::Type::Slew
                              : GuidanceSegment::Type::Hold;
    s.start = n["start"].as<double>();
    if (n["rate"]) s.rate = n["rate"].as<double>();
    if (n["axis"]) s.axis = vec3(n["axis"]).normalized();
    if (n["target_attitude"]) {
      s.hasTarget = true;
      s.target = quat(n["target_attitude"]);
    }
    if (n["rotation"]) {
      s.hasRotation = true;
      s.rotation = vec3(n["rotation"]);
    }
    if (s.type == GuidanceSegment::Type::Slew && s.hasTarget == s.hasRotation) {
      fail(n, path, "a slew needs exactly one of target_attitude or rotation");
    }
    if (n["max_rate"]) s.maxRate = n["max_rate"].as<double>();
    if (n["max_acceleration"]) s.maxAcceleration = n["max_acceleration"].as<double>();
    const YAML::Node settling = n["settling"];
    for (std::size_t i = 0; i < settling.size(); ++i) {
      const std::string name = settling[i].Scalar();
      bool found = false;
      for (std::size_t e = 0; e < d.engines.size(); ++e) {
        if (d.engines[e].name == name) {
          s.engines.push_back(e);
          found = true;
        }
      }
      if (!found) fail(settling[i], path + ".settling", "no engine named '" + name + "'");
    }
    return s;
  }

  void fsw(const YAML::Node& f, Deck& d) {
    FswDeck& out = d.fsw;
    if (const YAML::Node mp = f["mass_properties"]) {
      out.com = vec3(mp["com"]);
      out.inertia = mat3(mp["inertia"]);
    }
    const YAML::Node acs = f["acs"];
    out.acsLocation = {file_, lineOf(acs), "fsw.acs"};
    const std::string group = acs["thruster_group"].Scalar();
    for (std::size_t i = 0; i < d.thrusterGroups.size(); ++i) {
      if (d.thrusterGroups[i] == group) out.acsThrusters.push_back(i);
    }
    if (out.acsThrusters.empty()) {
      fail(acs["thruster_group"], "fsw.acs.thruster_group",
           "no thruster belongs to group '" + group + "'");
    }
    const Vec3 deadband = vec3(acs["deadband"]), hysteresis = vec3(acs["hysteresis"]);
    const Vec3 rateLimit = vec3(acs["rate_limit"]), rateGain = vec3(acs["rate_gain"]);
    const double minimumOnTime = acs["minimum_on_time"].as<double>();
    if (minimumOnTime > d.dt) {
      fail(acs["minimum_on_time"], "fsw.acs.minimum_on_time", "must not exceed simulation.dt");
    }
    for (int a = 0; a < 3; ++a) {
      if (hysteresis[a] >= deadband[a]) {
        fail(acs["hysteresis"], "fsw.acs.hysteresis",
             "must be smaller than the deadband on every axis");
        break;
      }
    }
    for (int a = 0; a < 3; ++a) {
      out.gains[static_cast<std::size_t>(a)] = {deadband[a], hysteresis[a], rateLimit[a],
                                                rateGain[a], minimumOnTime};
    }
    out.estimatorGain = f["estimator"]["attitude_gain"].as<double>();
    const YAML::Node tl = f["timeline"];
    for (std::size_t i = 0; i < tl.size(); ++i) {
      const std::string path = "fsw.timeline." + std::to_string(i);
      out.timeline.push_back(segment(tl[i], path, d));
      const double start = out.timeline.back().start;
      if (i == 0 && start < d.startTime) {
        fail(tl[i]["start"], path + ".start", "is before simulation.start_time");
      }
      if (i > 0 && !(start > out.timeline[i - 1].start)) {
        fail(tl[i]["start"], path + ".start",
             "goes back in time: segments must start at increasing times (previous starts at " +
                 show(out.timeline[i - 1].start) + " s)");
      }
    }
  }

  void output(const YAML::Node& o, Deck& d) {
    d.output.everySteps = o["interval"] ? multipleOf(d.dt, o["interval"], "output.interval") : 1;
    d.output.flushInterval = o["flush_interval"].as<double>();
    d.output.progressInterval = o["progress_interval"].as<double>();
    if (o["label"]) d.output.label = o["label"].Scalar();
  }

  void read(const YAML::Node& root, Deck& d) {
    simulation(root["simulation"], d);
    vehicle(root, d);
    const YAML::Node tanks = root["tanks"];
    for (std::size_t i = 0; i < tanks.size(); ++i) {
      tank(tanks[i], schema::itemPath("tanks", tanks[i], i), d);
    }
    propulsion(root, d);
    sensors(root["sensors"], d);
    fsw(root["fsw"], d);
    output(root["output"], d);
  }

 private:
  std::string file_;
  std::vector<Issue>& issues_;
};

YAML::Node parseFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the deck (" + std::strerror(errno) + ")");
  try {
    return YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
}

}  // namespace

std::int64_t Deck::steps() const {
  // A run of exactly n steps must not gain one from round-off in (end - start)/dt.
  constexpr double roundOff = 1e-9;
  return static_cast<std::int64_t>(std::ceil((endTime - startTime) / dt - roundOff));
}

std::string DeckLocation::describe() const {
  return file + ":" + std::to_string(line) + ": " + path;
}

void applyOverride(YAML::Node& root, const std::string& assignment) {
  const Override o = parseOverride(assignment);
  YAML::Node value;
  try {
    value = YAML::Load(o.text);
  } catch (const YAML::ParserException& e) {
    throw InputError("--set " + assignment + ": value is not valid YAML: " + e.msg);
  }
  const std::vector<std::string> parts = splitPath(o.path);
  if (parts.empty()) throw InputError("--set " + assignment + ": empty key path");
  assign(root, parts, 0, value, assignment);
}

namespace {

/// Parse, apply overrides, validate against `spec`, then read with `read`.
template <class Out, class ReadFn>
Out load(const std::string& file, const std::vector<std::string>& overrides,
         const schema::Spec& spec, ReadFn read) {
  YAML::Node root = parseFile(file);
  if (!root.IsMap()) throw InputError(file + ": the deck must be a YAML map of sections");
  std::vector<Override> applied;
  for (const std::string& a : overrides) {
    applyOverride(root, a);
    applied.push_back(parseOverride(a));
  }
  std::vector<Issue> issues;
  spec.validate(root, "", issues);
  if (!issues.empty()) raise(file, issues, applied);
  Out out;
  out.file = file;
  Reader reader(file, issues);
  read(reader, root, out);
  if (!issues.empty()) raise(file, issues, applied);
  YAML::Emitter emitted;
  emitted << root;
  out.resolvedYaml = emitted.c_str();
  return out;
}

}  // namespace

Deck loadDeck(const std::string& file, const std::vector<std::string>& overrides) {
  return load<Deck>(file, overrides, deckSchema(),
                    [](Reader& r, const YAML::Node& root, Deck& d) { r.read(root, d); });
}

TankRunDeck loadTankDeck(const std::string& file, const std::vector<std::string>& overrides) {
  return load<TankRunDeck>(
      file, overrides, tankDeckSchema(),
      [](Reader& r, const YAML::Node& root, TankRunDeck& d) { r.tankRun(root, d); });
}

std::string deckReference() {
  std::ostringstream out;
  out << "# slosh6 input deck reference\n\n"
         "Generated by `slosh6 keys` from the schema the parser validates against "
         "(src/input/DeckSchema.cpp); do not edit by hand.\n\n"
         "SI units throughout. Paths use the syntax of `--set`: list items by their `name` "
         "(or index), `[]` here. A key marked with a condition exists only for that variant.\n\n"
         "## Vehicle decks (`slosh6 run`, `slosh6 check`)\n\n"
         "| key | type | unit | required / default | constraint | meaning |\n"
         "| --- | --- | --- | --- | --- | --- |\n";
  deckSchema().document("", "", out);
  out << "\n## Tank decks (`slosh6 tank`)\n\n"
         "| key | type | unit | required / default | constraint | meaning |\n"
         "| --- | --- | --- | --- | --- | --- |\n";
  tankDeckSchema().document("", "", out);
  return out.str();
}

}  // namespace slosh6
