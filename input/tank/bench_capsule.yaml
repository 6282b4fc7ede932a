# Benchmark capsule (jobs/bench): the paper's tank shape, R = 0.3 m, Lc = 0.3 m, half full
# of water under air, g = 9.81 m/s^2 along the axis, released from a first-mode
# displacement (0.01 m), 3 s with dt <= 0.005 s. The cell count is that of the bounding
# box (set by the job: 32^3, 64^3, 96^3).
tank:
  shape: capsule
  radius: 0.3
  cylinder_length: 0.3
  liquid: {density: 1000.0, viscosity: 1.0e-3, surface_tension: 0.07}
  ullage: {density: 1.0, viscosity: 1.8e-5}
  fill: {fraction: 0.5}
  cfd:
    contact_angle: 90           # neutral, as the peers of the benchmark
    cells: 32768
    max_time_step: 0.005
    initial: {type: flat, perturbation: 0.01}
motion:
  specific_force: [0.0, 0.0, 9.81]
simulation:
  end_time: 3.0
  output_interval: 0.005
