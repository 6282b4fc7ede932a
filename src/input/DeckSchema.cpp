// The slosh6 input deck: every key, its type, unit, range, default and meaning.
// input/REFERENCE.md is generated from this table (`slosh6 keys`).
#include "input/DeckSchema.hpp"

namespace slosh6 {
namespace {

using schema::Field;
using schema::optional;
using schema::required;
using schema::Spec;
using schema::withDefault;

Spec simulationSpec() {
  return Spec::map(
      "Time stepping and environment.",
      {required("dt", Spec::real("s",
                                 "Flight-code step: the main step of the simulation, "
                                 "at which the flight software runs and RK4 advances "
                                 "the vehicle and the mechanical analogs.")
                          .positive()),
       required("end_time", Spec::real("s", "Simulated time at which the run ends.")),
       withDefault("start_time", Spec::real("s", "Simulated time at the start."), "0.0"),
       withDefault("seed", Spec::integer("Seed of the sensor noise generators.").nonNegative(),
                   "1"),
       withDefault("gravity",
                   Spec::vector3("m/s^2", "Uniform gravitational acceleration, inertial frame."),
                   "[0, 0, 0]"),
       withDefault("max_body_rate",
                   Spec::real("rad/s",
                              "Divergence guard: the run stops when the body rate "
                              "magnitude exceeds this.")
                       .positive(),
                   "10.0")});
}

Spec initialStateSpec() {
  return Spec::map(
      "State of the dry body at start_time.",
      {withDefault("position",
                   Spec::vector3("m", "Position of the dry centre of mass, inertial frame."),
                   "[0, 0, 0]"),
       withDefault("velocity",
                   Spec::vector3("m/s", "Velocity of the dry centre of mass, inertial frame."),
                   "[0, 0, 0]"),
       withDefault("attitude", Spec::quaternion("Attitude quaternion B -> N, scalar first."),
                   "[1, 0, 0, 0]"),
       withDefault("body_rate", Spec::vector3("rad/s", "Body rate omega, body axes."),
                   "[0, 0, 0]")});
}

Spec vehicleSpec() {
  return Spec::map(
      "Mass properties of the dry structure (everything but the liquid in the tanks).",
      {required("dry_mass", Spec::real("kg", "Dry mass.").positive()),
       required("dry_com", Spec::vector3("m", "Dry centre of mass in the body frame.")),
       required("dry_inertia", Spec::matrix3("kg m^2",
                                             "Dry inertia tensor about the dry centre of mass, "
                                             "body axes.")
                                   .inertia())});
}

std::vector<Field> lateralAnalogFields() {
  return {
      required("design_acceleration",
               Spec::real("m/s^2",
                          "Axial acceleration at which the analog's parameters "
                          "(spring constants, damping) are derived.")
                   .positive()),
      optional("frequency", Spec::real("rad/s",
                                       "First-mode frequency at the design "
                                       "acceleration (default: SP-106 formula).")
                                .positive()),
      optional("slosh_mass",
               Spec::real("kg", "Slosh mass m1 (default: SP-106 formula).").positive()),
      optional("slosh_height",
               Spec::real("m",
                          "Height z1 of the slosh mass at rest, tank frame (default: "
                          "SP-106 formula).")),
      optional("damping_ratio",
               Spec::real("1",
                          "Damping ratio of the mode (default: damping correlation; "
                          "required for box tanks).")
                   .nonNegative()
                   .below(1.0)),
      withDefault(
          "damping_correlation",
          Spec::choice({"mikishev", "stephens"}, "Damping correlation for capsule tanks (SP-106)."),
          "mikishev"),
  };
}

Spec initialStateOf(const std::vector<std::string>& names, const std::string& units) {
  std::vector<Field> fields;
  for (const std::string& n : names) {
    fields.push_back(withDefault(n, Spec::real(units, "Initial value of " + n + "."), "0.0"));
    fields.push_back(
        withDefault(n + "_rate", Spec::real(units + "/s", "Initial rate of " + n + "."), "0.0"));
  }
  return Spec::map("Initial coordinates of the analog relative to the tank.", fields);
}

/// Settings of the CFD tank model (vehicle decks' `model: {type: cfd}` and tank decks).
std::vector<Field> cfdFields() {
  return {
      optional("cell_size",
               Spec::real("m", "Edge of the cubic cells (give this or cells).").positive()),
      optional("cells", Spec::integer("Target number of cells of the grid's box, instead of "
                                      "cell_size.")
                            .positive()),
      withDefault("courant",
                  Spec::real("1",
                             "Advective Courant number per VOF sweep (bounded for <= 0.5, "
                             "Weymouth & Yue 2010).")
                      .positive()
                      .atMost(0.5),
                  "0.45"),
      optional("max_time_step", Spec::real("s", "Cap on the fluid time step.").positive()),
      withDefault("pressure_tolerance",
                  Spec::real("1", "Relative residual of the pressure solve.").positive().below(1.0),
                  "1.0e-7"),
      optional("preconditioner_rebuild",
               Spec::real("1",
                          "Set the pressure preconditioner up again when a solve takes more "
                          "than this times the iterations after its last set-up; 1: before "
                          "every solve. Not given: 1 for the geometric multigrid, 1.5 for "
                          "another -pressure_pc_type.")
                   .atLeast(1.0)),
      withDefault("contact_angle",
                  Spec::real("deg",
                             "Static contact angle of the liquid at the walls, measured "
                             "through the liquid: 0 fully wetting (the paper's), 90 neutral "
                             "(a flat surface at rest is then the equilibrium), 180 not "
                             "wetting. Below atan(1/4) = 14 deg the grid acts as 14 deg "
                             "(solver/WallWetting.hpp).")
                      .atLeast(0.0)
                      .atMost(180.0),
                  "0.0"),
      withDefault("wall_shear",
                  Spec::choice({"stokes_layer", "resolved"},
                               "Shear of the walls on the cells next to them. stokes_layer: "
                               "from the laminar layer under each wall face, solved on a "
                               "sub-grid of its own (solver/StokesLayer.hpp; the layer of a "
                               "slosh is a fraction of a cell on practical grids, and the "
                               "grid alone then misses most of the wall's damping); "
                               "resolved: from the grid's velocity difference to the wall."),
                  "stokes_layer"),
      withDefault(
          "initial",
          Spec::map("Initial free surface.",
                    {required("type", Spec::choice({"flat", "paraboloid", "drop", "file"},
                                                   "flat: normal to the initial specific force; "
                                                   "paraboloid: spinning about the tank z axis "
                                                   "(seed 2 Eqs. 1-3); drop: a liquid sphere "
                                                   "(zero-g capillary tests); file: a field "
                                                   "snapshot of an earlier run on the same "
                                                   "grid."))})
              .variants("type",
                        {{"flat",
                          {withDefault("perturbation",
                                       Spec::real("m",
                                                  "Amplitude of a first-mode displacement "
                                                  "of the surface along the tank x axis: "
                                                  "cos(pi (x - x_min) / L_x)."),
                                       "0.0")}},
                         {"paraboloid",
                          {required("spin_rate",
                                    Spec::real("rad/s", "Spin rate of the liquid.").positive())}},
                         {"drop",
                          {withDefault("centre",
                                       Spec::vector3("m",
                                                     "Centre of the drop, tank frame; its "
                                                     "radius follows from the fill."),
                                       "[0, 0, 0]")}},
                         {"file",
                          {required("path", Spec::string("Snapshot (fields/fields_NNNNN.h5) "
                                                         "written by a run on the same grid."))}}}),
          "{type: flat}"),
  };
}

Spec modelSpec() {
  std::vector<Field> pendulum = lateralAnalogFields();
  pendulum.push_back(
      optional("pendulum_length", Spec::real("m",
                                             "Pendulum length L1 (default a / omega1^2); "
                                             "excludes frequency.")
                                      .positive()));
  pendulum.push_back(
      withDefault("initial_state", initialStateOf({"swing_x", "swing_y"}, "rad"), "{}"));
  std::vector<Field> springMass = lateralAnalogFields();
  springMass.push_back(
      withDefault("initial_state", initialStateOf({"slosh_x", "slosh_y"}, "m"), "{}"));
  std::vector<Field> spinning = {
      required("design_acceleration",
               Spec::real("m/s^2",
                          "Axial acceleration of the free-surface shape and the "
                          "default mode frequencies.")
                   .positive()),
      withDefault("spin_rate",
                  Spec::real("rad/s",
                             "Nominal spin rate: sets the paraboloid free surface "
                             "(seed 2 Eqs. 1-3) and the default spin coupling.")
                      .nonNegative(),
                  "0.0"),
      optional("nutation_frequency",
               Spec::real("rad/s",
                          "Nutation mode frequency (default: first lateral mode, "
                          "SP-106).")
                   .positive()),
      optional("nutation_damping_ratio",
               Spec::real("1", "Nutation damping ratio (default: damping correlation).")
                   .nonNegative()
                   .below(1.0)),
      optional("nutation_arm", Spec::real("m",
                                          "Distance from the nutation joint down to the "
                                          "liquid centre (default 0).")
                                   .nonNegative()),
      optional("spin_coupling_time",
               Spec::real("s",
                          "Time constant of the viscous wall coupling of the spin DOF "
                          "(default: Greenspan-Howard h/sqrt(nu Omega)).")
                   .positive()),
      required("axial_frequency",
               Spec::real("rad/s", "First longitudinal mode frequency.").positive()),
      optional("axial_damping_ratio",
               Spec::real("1", "Axial damping ratio (default: damping correlation).")
                   .nonNegative()
                   .below(1.0)),
      withDefault("damping_correlation",
                  Spec::choice({"mikishev", "stephens"}, "Damping correlation (SP-106)."),
                  "mikishev"),
      withDefault("initial_state", initialStateOf({"axial", "spin", "nutation"}, "m or rad"), "{}"),
  };
  return Spec::map("Fluid model of the tank's liquid.",
                   {required("type",
                             Spec::choice({"frozen", "pendulum", "spring-mass", "spinning", "cfd"},
                                          "frozen: rigid liquid (baseline); pendulum, "
                                          "spring-mass: lateral SP-106 analogs; "
                                          "spinning: seed 2 multi-body model; cfd: two-phase "
                                          "VOF Navier-Stokes (needs ullage)."))})
      .variants("type", {{"frozen", {}},
                         {"pendulum", pendulum},
                         {"spring-mass", springMass},
                         {"spinning", spinning},
                         {"cfd", cfdFields()}});
}

Field shapeField() {
  return required("shape", Spec::choice({"capsule", "sphere", "cylinder", "box"},
                                        "capsule: cylinder with hemispherical ends; "
                                        "cylinder: flat ends."));
}

std::vector<std::pair<std::string, std::vector<Field>>> shapeVariants() {
  const Spec radius = Spec::real("m", "Tank radius.").positive();
  return {{"capsule",
           {required("radius", radius),
            required("cylinder_length",
                     Spec::real("m", "Length of the cylindrical section.").nonNegative())}},
          {"sphere", {required("radius", radius)}},
          {"cylinder",
           {required("radius", radius),
            required("length", Spec::real("m", "Length along the axis.").positive())}},
          {"box",
           {required("size",
                     Spec::vector3("m", "Edge lengths along the tank x, y, z axes.").positive())}}};
}

/// Liquid, ullage and fill: the contents of a tank.
std::vector<Field> contentFields() {
  return {
      required(
          "liquid",
          Spec::map(
              "Propellant properties.",
              {required("density", Spec::real("kg/m^3", "Density.").positive()),
               required("viscosity", Spec::real("Pa s", "Dynamic viscosity.").positive()),
               required("surface_tension", Spec::real("N/m", "Surface tension.").nonNegative())})),
      optional(
          "ullage",
          Spec::map("Ullage gas properties (required by the CFD tank model).",
                    {required("density", Spec::real("kg/m^3", "Density.").positive()),
                     required("viscosity", Spec::real("Pa s", "Dynamic viscosity.").positive())})),
      required(
          "fill",
          Spec::map(
              "Initial propellant load: give exactly one of the keys.",
              {optional("fraction",
                        Spec::real("1", "Fraction of the tank volume.").above(0.0).atMost(1.0)),
               optional("mass", Spec::real("kg", "Liquid mass.").positive())})),
  };
}

Spec tankSpec() {
  std::vector<Field> fields = {
      required("name", Spec::string("Tank name (unique), used in output and feeds.")), shapeField(),
      required("position", Spec::vector3("m", "Tank centre in the body frame.")),
      withDefault(
          "orientation",
          Spec::map(
              "Tank axes in the body frame.",
              {withDefault(
                   "z_axis",
                   Spec::vector3("1", "Tank symmetry axis (liquid settles towards -z).").nonZero(),
                   "[0, 0, 1]"),
               withDefault("x_axis",
                           Spec::vector3("1",
                                         "Hint for the tank x axis, made orthogonal to "
                                         "z_axis.")
                               .nonZero(),
                           "[1, 0, 0]")}),
          "{}")};
  for (Field& f : contentFields()) fields.push_back(std::move(f));
  fields.push_back(required("model", modelSpec()));
  return Spec::map("A propellant tank.", fields).variants("shape", shapeVariants());
}

Spec feedsSpec() {
  return Spec::list(
      "Tanks that supply the propellant (none: an unmodelled supply).",
      Spec::map("A propellant feed.",
                {required("tank", Spec::string("Name of the tank drawn from.")),
                 required("fraction", Spec::real("1",
                                                 "Share of the mass flow from this tank; "
                                                 "the shares of a source sum to 1.")
                                          .above(0.0)
                                          .atMost(1.0))}));
}

std::vector<Field> thrustSourceFields() {
  return {
      required("name", Spec::string("Name (unique).")),
      required("position", Spec::vector3("m", "Point of application, body frame.")),
      required("direction", Spec::vector3("1",
                                          "Direction of the force on the vehicle, body frame "
                                          "(normalised).")
                                .nonZero()),
      required("thrust", Spec::real("N", "Thrust.").positive()),
      required("isp", Spec::real("s", "Specific impulse; mass flow = thrust/(isp g0).").positive()),
      withDefault("feeds", feedsSpec(), "[]")};
}

Spec sensorsSpec() {
  return Spec::map(
      "Sensor models.",
      {withDefault(
           "gyro",
           Spec::map(
               "Rate gyro, sampled every step.",
               {withDefault("bias", Spec::vector3("rad/s", "Constant bias."), "[0, 0, 0]"),
                withDefault("noise_density",
                            Spec::real("rad/s/sqrt(Hz)", "White rate noise density.").nonNegative(),
                            "0.0"),
                withDefault("quantization",
                            Spec::real("rad/s", "Output LSB (0: none).").nonNegative(), "0.0")}),
           "{}"),
       withDefault(
           "attitude",
           Spec::map(
               "Attitude sensor (star-tracker-like).",
               {withDefault("bias",
                            Spec::vector3("rad",
                                          "Constant small rotation, body "
                                          "axes."),
                            "[0, 0, 0]"),
                withDefault("noise", Spec::real("rad", "1-sigma noise per axis.").nonNegative(),
                            "0.0"),
                withDefault("quantization",
                            Spec::real("1", "Quaternion component LSB (0: none).").nonNegative(),
                            "0.0"),
                optional("interval", Spec::real("s",
                                                "Sample interval, a multiple of dt "
                                                "(default: every step).")
                                         .positive())}),
           "{}")});
}

Spec segmentSpec() {
  const Field settling = withDefault(
      "settling",
      Spec::list("Engines run during the segment (axial settling).", Spec::string("Engine name.")),
      "[]");
  const Spec target = Spec::quaternion("Target attitude B -> N, scalar first.");
  return Spec::map(
             "A guidance segment; it lasts until the next one starts.",
             {required("type", Spec::choice({"roll", "slew", "hold"}, "Segment kind.")),
              required("start", Spec::real("s", "Start time; strictly increasing.")), settling})
      .variants("type",
                {{"roll",
                  {required("rate", Spec::real("rad/s", "Roll rate.")),
                   withDefault("axis", Spec::vector3("1", "Roll axis, body frame.").nonZero(),
                               "[1, 0, 0]")}},
                 {"slew",
                  {optional("target_attitude", target),
                   optional("rotation", Spec::vector3("rad",
                                                      "Rotation vector from the reference at "
                                                      "the segment's start, reference axes "
                                                      "(instead of target_attitude).")),
                   required("max_rate", Spec::real("rad/s", "Slew rate limit.").positive()),
                   optional("max_acceleration",
                            Spec::real("rad/s^2",
                                       "Slew acceleration (default: half the smallest "
                                       "ACS control acceleration).")
                                .positive())}},
                 {"hold", {optional("target_attitude", target)}}});
}

Spec fswSpec() {
  return Spec::map(
      "Reference flight software: constants and timeline.",
      {optional("mass_properties",
                Spec::map("Mass-property estimates of the flight software (default: the "
                          "composite vehicle with frozen liquid at start).",
                          {required("com", Spec::vector3("m", "Centre of mass, body frame.")),
                           required("inertia", Spec::matrix3("kg m^2",
                                                             "Inertia about com, "
                                                             "body axes.")
                                                   .inertia())})),
       required(
           "acs",
           Spec::map(
               "Phase-plane attitude control, per body axis x, y, z.",
               {withDefault("thruster_group", Spec::string("Thruster group the ACS fires."), "acs"),
                required("deadband", Spec::vector3("rad", "Switching-line deadband.").positive()),
                withDefault("hysteresis",
                            Spec::vector3("rad", "Hysteresis below the deadband.").nonNegative(),
                            "[0, 0, 0]"),
                required("rate_limit", Spec::vector3("rad/s", "Rate-error limit.").positive()),
                required("rate_gain",
                         Spec::vector3("s", "Rate gain of the switching line.").positive()),
                withDefault("minimum_on_time",
                            Spec::real("s",
                                       "Minimum thruster on-time (minimum impulse bit / "
                                       "thrust); <= dt.")
                                .nonNegative(),
                            "0.0")})),
       withDefault("estimator",
                   Spec::map("Attitude estimator.",
                             {withDefault("attitude_gain",
                                          Spec::real("1",
                                                     "Weight of an attitude measurement "
                                                     "against gyro propagation.")
                                              .above(0.0)
                                              .atMost(1.0),
                                          "1.0")}),
                   "{}"),
       withDefault("timeline", Spec::list("Guidance timeline.", segmentSpec()), "[]")});
}

Spec outputSpec() {
  return Spec::map(
      "Time-history output (history.h5).",
      {optional("interval", Spec::real("s",
                                       "Output interval, a multiple of dt (default: "
                                       "every step).")
                                .positive()),
       withDefault("flush_interval",
                   Spec::real("s", "Wall-clock interval between flushes to disk.").positive(),
                   "2.0"),
       optional("label", Spec::string("Run label in plots (default: the fluid models).")),
       withDefault("progress_interval",
                   Spec::real("s", "Wall-clock interval between progress lines.").positive(),
                   "2.0")});
}

Spec tankMotionSpec() {
  const Spec axis = Spec::vector3("1", "Axis, tank frame (normalised).").nonZero();
  return Spec::map(
             "Prescribed motion of the tank frame.",
             {required("specific_force",
                       Spec::vector3("m/s^2",
                                     "Steady specific force f = a - g of the tank "
                                     "origin, tank frame (gravity in a tank at rest: "
                                     "[0, 0, 9.81]).")),
              withDefault("type",
                          Spec::choice({"constant", "harmonic", "pitch", "spin-up", "impulse"},
                                       "Excitation added to the steady specific force."),
                          "constant")})
      .variants(
          "type",
          {{"constant", {}},
           {"harmonic",
            {required("axis", axis),
             required("amplitude",
                      Spec::real("m/s^2", "Acceleration amplitude: f += A sin(w t) axis.")),
             required("frequency", Spec::real("rad/s", "Forcing frequency w.").positive())}},
           {"pitch",
            {required("axis", axis),
             required("amplitude",
                      Spec::real("rad", "Angle amplitude: theta = A sin(w t) about axis.")),
             required("frequency", Spec::real("rad/s", "Pitch frequency w.").positive())}},
           {"spin-up",
            {withDefault("axis", axis, "[0, 0, 1]"),
             required("rate", Spec::real("rad/s", "Final spin rate.")),
             required("ramp_time",
                      Spec::real("s", "Time of the linear ramp to the rate.").positive())}},
           {"impulse",
            {required("axis", axis),
             required("delta_v", Spec::real("m/s", "Velocity change of the tank.")),
             required(
                 "duration",
                 Spec::real("s", "Duration of the constant-acceleration pulse.").positive())}}});
}

}  // namespace

const schema::Spec& tankDeckSchema() {
  static const Spec spec = [] {
    std::vector<Field> tank = {shapeField()};
    for (Field& f : contentFields()) tank.push_back(std::move(f));
    tank.push_back(required("cfd", Spec::map("CFD settings.", cfdFields())));
    return Spec::map(
        "slosh6 tank deck: one tank under prescribed motion (slosh6 tank).",
        {required("tank",
                  Spec::map("The tank and its contents.", tank).variants("shape", shapeVariants())),
         required("motion", tankMotionSpec()),
         required(
             "simulation",
             Spec::map(
                 "Time span and output.",
                 {required("end_time", Spec::real("s", "End of the run.").positive()),
                  withDefault("output_interval",
                              Spec::real("s", "Interval of the time history.").positive(), "0.01"),
                  withDefault(
                      "field_interval",
                      Spec::real("s", "Interval of field snapshots (0: none).").nonNegative(),
                      "0.0"),
                  withDefault("progress_interval",
                              Spec::real("s",
                                         "Wall-clock interval between progress "
                                         "lines.")
                                  .positive(),
                              "2.0"),
                  withDefault("checkpoint_interval",
                              Spec::real("s",
                                         "Wall-clock interval between checkpoints "
                                         "(DIR/checkpoint.h5, for --restart), written at the "
                                         "end of the output interval it falls in; 0: only "
                                         "at the end and on a stop signal.")
                                  .nonNegative(),
                              "900.0")}))});
  }();
  return spec;
}

const schema::Spec& deckSchema() {
  static const Spec spec = Spec::map(
      "slosh6 input deck.",
      {required("simulation", simulationSpec()),
       withDefault("initial_state", initialStateSpec(), "{}"), required("vehicle", vehicleSpec()),
       withDefault("tanks", Spec::list("Propellant tanks.", tankSpec()).uniqueBy("name"), "[]"),
       withDefault("thrusters",
                   Spec::list("Pulsed thrusters.",
                              [] {
                                std::vector<Field> f = thrustSourceFields();
                                f.push_back(withDefault(
                                    "group", Spec::string("Group (the ACS fires its group)."),
                                    "acs"));
                                return Spec::map("A thruster.", f);
                              }())
                       .uniqueBy("name"),
                   "[]"),
       withDefault("engines",
                   Spec::list("Engines run by guidance segments (main or settling).",
                              Spec::map("An engine.", thrustSourceFields()))
                       .uniqueBy("name"),
                   "[]"),
       withDefault("sensors", sensorsSpec(), "{}"), required("fsw", fswSpec()),
       withDefault("output", outputSpec(), "{}")});
  return spec;
}

}  // namespace slosh6
