# Grid for the Curiosity-scale rover's table (config/rovers/curiosity_scale.yaml): the shipped
# grid (config/table_grid.yaml) with its lengths scaled by k = 2.5, same size (396 runs).
soils:
  - dry_sand
  - sandy_loam
  - clayey_soil
  - mars_simulant
slopes_deg: [5, 10, 15, 20, 25, 30]         # angles do not scale
obstacles_m: [0.125, 0.25, 0.375, 0.5]     # 0.05..0.20 m * k
candidates:                 # the rover's actuator range, 9 radii as the shipped grid
  count: 9
  radius_min_m: 0.325
  radius_max_m: 0.425
weights:
  slip: 5.0
  egp: 1.0
  power: 1.0
run:
  duration_s: 10.0          # simulated time, s (as the shipped grid, to keep the build short)
  dt_s: 0.005               # plant step, s
  duty_pct: 50.0
