# Liquid at rest under a constant acceleration along a grid axis, interface on a grid
# plane: the discrete rest state is exact, so the velocities stay at the pressure solve's
# tolerance and the wall force is -m f, the moment c x F.
tank:
  shape: box
  size: [1.0, 0.5, 1.0]
  liquid: {density: 1000.0, viscosity: 1.0e-3, surface_tension: 0.07}
  ullage: {density: 1.0, viscosity: 1.8e-5}
  fill: {fraction: 0.5}
  cfd:
    contact_angle: 90           # neutral: the theory compared with neglects capillarity
    cell_size: 0.0625
    max_time_step: 0.01
    pressure_tolerance: 1.0e-12
    initial: {type: flat}
motion:
  specific_force: [0.0, 0.0, 9.81]
simulation:
  end_time: 0.5
  output_interval: 0.05
