# Static drop in zero g (Popinet 2009, sec. 5.1): a water drop of radius R = 12.5 mm in
# air, 16 cells per radius, in a box of 3 R (the gap to the walls, 0.5 R, keeps the drop
# clear of its wetting image across them). Laplace: p_inside - p_outside = 2 sigma / R =
# 11.2 Pa.
tank:
  shape: box
  size: [0.0375, 0.0375, 0.0375]
  liquid: {density: 1000.0, viscosity: 1.0e-3, surface_tension: 0.07}
  ullage: {density: 1.0, viscosity: 1.8e-5}
  fill: {mass: 8.1812308687e-3}          # 4/3 pi R^3 rho, R = 0.0125 m
  cfd:
    cell_size: 0.00078125
    initial: {type: drop}
motion:
  specific_force: [0.0, 0.0, 0.0]
simulation:
  end_time: 0.3
  output_interval: 0.005
  field_interval: 0.05
