# Zero-g meniscus: a viscous liquid half filling an upright cylinder, R = 10 mm, with a
# static contact angle of 60 degrees, released flat at rest. Its equilibrium is a
# spherical cap of radius R / cos(theta) (Concus & Finn; e.g. Myshkis et al., Low-gravity
# fluid mechanics, 1987): p_gas - p_liquid = 2 sigma cos(theta) / R = 7.0 Pa, and the
# surface rises by R (1 - sin(theta)) / cos(theta) = 2.68 mm from the axis to the wall.
# The liquid (mu = 0.1 Pa s, Ohnesorge number mu / sqrt(rho sigma R) = 0.12) settles in a
# few capillary times sqrt(rho R^3 / sigma) = 0.12 s.
tank:
  shape: cylinder
  radius: 0.01
  length: 0.04
  liquid: {density: 1000.0, viscosity: 0.1, surface_tension: 0.07}
  ullage: {density: 1.0, viscosity: 1.8e-5}
  fill: {fraction: 0.5}
  cfd:
    contact_angle: 60
    cell_size: 0.00125          # 8 cells per radius
    initial: {type: flat}
motion:
  specific_force: [0.0, 0.0, 0.0]
simulation:
  end_time: 0.5
  output_interval: 0.01
  field_interval: 0.25
