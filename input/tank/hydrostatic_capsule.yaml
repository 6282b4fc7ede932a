# Liquid at rest under a constant acceleration along the tank axis, capsule tank: the
# velocities must stay at round-off (balanced force) and the wall force equal -m f.
tank:
  shape: capsule
  radius: 0.3
  cylinder_length: 0.3
  liquid: {density: 1000.0, viscosity: 1.0e-3, surface_tension: 0.07}
  ullage: {density: 1.0, viscosity: 1.8e-5}
  fill: {fraction: 0.5}
  cfd:
    contact_angle: 90           # neutral: the theory compared with neglects capillarity
    cell_size: 0.05
    initial: {type: flat}
motion:
  specific_force: [0.0, 0.0, 2.0]
simulation:
  end_time: 0.5
  output_interval: 0.05
