# Grid for `wheel-reconfig table build` (thesis 4.6).
# Every candidate wheel is simulated on every cell: soils x (flat, each slope, each obstacle).
soils:                      # built-in soil names or soil YAML files
  - dry_sand                # thesis Table 4.3
  - sandy_loam              # thesis Table 4.3
  - clayey_soil             # thesis Table 4.3
  - mars_simulant           # thesis Table 3.2
slopes_deg: [5, 10, 15, 20, 25, 30]       # upward slopes; flat (0) is always a cell
obstacles_m: [0.05, 0.10, 0.15, 0.20]     # sinusoidal obstacle heights on flat ground
candidates:                 # radii evenly spread; width from the rover's coupling curve
  count: 9
  radius_min_m: 0.13
  radius_max_m: 0.17
weights:                    # goodness weights (Table 4.5 needs slip 5, EGP 1, power 1)
  slip: 5.0
  egp: 1.0
  power: 1.0
run:                        # each candidate's run on each cell
  duration_s: 10.0          # simulated time, s
  dt_s: 0.005               # plant step, s (passes the plant's halving-the-step check)
  duty_pct: 50.0            # constant PWM duty of all wheels (Table 4.1)
