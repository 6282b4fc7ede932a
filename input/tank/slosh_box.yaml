# Rectangular-tank slosh (the benchmark case of jobs/bench): a 1.0 x 0.5 x 1.0 m box,
# water 0.5 m deep under air, g = 9.81 m/s^2 along -z, released at rest from the first
# mode z = 0.5 + 0.01 cos(pi x / 1.0) (tank frame centred: x from -0.5 to 0.5).
# Theory: omega^2 = (pi g / L) tanh(pi h / L), T = 1.18182 s.
tank:
  shape: box
  size: [1.0, 0.5, 1.0]
  liquid: {density: 1000.0, viscosity: 1.0e-3, surface_tension: 0.07}
  ullage: {density: 1.0, viscosity: 1.8e-5}
  fill: {fraction: 0.5}
  cfd:
    contact_angle: 90           # neutral: the theory compared with neglects capillarity
    cell_size: 0.03125          # 32 x 16 x 32 cells
    max_time_step: 0.005
    initial: {type: flat, perturbation: 0.01}
motion:
  specific_force: [0.0, 0.0, 9.81]
simulation:
  end_time: 3.0
  output_interval: 0.005
