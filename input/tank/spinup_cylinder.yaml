# Spin-up to rigid rotation (seed 2 Eqs. 1-3): a cylinder of radius 0.2 m spun up to
# 6 rad/s in 0.5 s under g, 0.1 m of a glycerol-like liquid (nu = 8e-4 m^2/s: spin-up time
# depth / sqrt(nu Omega) = 1.4 s). At the end the free surface is the paraboloid
# z = z0 + Omega^2 r^2 / (2 g), vertex depth (Eq. 3) V/(pi R^2) - Omega^2 R^2/(4 g).
tank:
  shape: cylinder
  radius: 0.2
  length: 0.4
  liquid: {density: 1260.0, viscosity: 1.0, surface_tension: 0.063}
  ullage: {density: 1.0, viscosity: 1.8e-5}
  fill: {fraction: 0.25}
  cfd:
    contact_angle: 90           # neutral: the theory compared with neglects capillarity
    cell_size: 0.025
    initial: {type: flat}
motion:
  specific_force: [0.0, 0.0, 9.81]
  type: spin-up
  rate: 6.0
  ramp_time: 0.5
simulation:
  end_time: 5.0
  output_interval: 0.05
  field_interval: 5.0
