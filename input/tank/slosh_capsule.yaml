# The paper's tank shape: a capsule (cylinder with hemispherical ends) half full of water
# under air, shaken laterally near its first slosh frequency (SP-106 with the equivalent
# cylinder: about 7.2 rad/s at 9.81 m/s^2).
tank:
  shape: capsule
  radius: 0.3
  cylinder_length: 0.3
  liquid: {density: 1000.0, viscosity: 1.0e-3, surface_tension: 0.07}
  ullage: {density: 1.0, viscosity: 1.8e-5}
  fill: {fraction: 0.5}
  cfd:
    contact_angle: 90           # neutral: the theory compared with neglects capillarity
    cells: 32768
    max_time_step: 0.004
    initial: {type: flat}
motion:
  specific_force: [0.0, 0.0, 9.81]
  type: harmonic
  axis: [1, 0, 0]
  amplitude: 1.0
  frequency: 7.2
simulation:
  end_time: 3.0
  output_interval: 0.01
  field_interval: 0.5
