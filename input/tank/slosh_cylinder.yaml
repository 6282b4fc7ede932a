# Lateral slosh in an upright flat-bottomed cylinder, R = 0.3 m, water 0.3 m deep under
# air, g = 9.81 m/s^2, released from a first-mode-like displacement along x.
# SP-106: omega^2 = (g xi / R) tanh(xi h / R), xi = 1.8412 -> omega = 7.563 rad/s.
tank:
  shape: cylinder
  radius: 0.3
  length: 0.9
  liquid: {density: 1000.0, viscosity: 1.0e-3, surface_tension: 0.07}
  ullage: {density: 1.0, viscosity: 1.8e-5}
  fill: {fraction: 0.33333333333}
  cfd:
    contact_angle: 90           # neutral: the theory compared with neglects capillarity
    cell_size: 0.0375
    max_time_step: 0.004
    initial: {type: flat, perturbation: 0.006}
motion:
  specific_force: [0.0, 0.0, 9.81]
simulation:
  end_time: 2.0
  output_interval: 0.004
