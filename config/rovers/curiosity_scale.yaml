# A larger rover for the look-up table: the shipped rover (config/rover.yaml, thesis Table 4.1)
# scaled to the wheel size of the thesis's Curiosity scenario (Table 3.1 / Table 3.4: optimum
# r = 0.375 m, config/scenarios/curiosity.yaml). Scale factor k = 0.375 / 0.15 = 2.5 on every
# length; masses as k^3 (same densities), so the total is 57.42 kg * 15.625 = 897 kg, the
# 900 kg of Table 3.1; times and speeds as sqrt(k) (Froude scaling, same gravity), so the
# motion looks the same on a slope. Mars gravity as the shipped rover and the appendix.
# Build its table with
#   wheel-reconfig table build --rover config/rovers/curiosity_scale.yaml \
#     --grid config/rovers/curiosity_scale_grid.yaml --out config/rovers/curiosity_scale_table.yaml
geometry:
  design_radius_m: 0.375         # 0.15 * k: the Curiosity scenario's optimum radius
  wheelbase_rear_m: 1.125        # 0.45 * k
  wheelbase_front_m: 1.125       # 0.45 * k
  bogie_pivot_m: [0.9375, 1.125] # (0.375, 0.45) * k
  rocker_pivot_m: [1.375, 1.25]  # (0.55, 0.5) * k
  chassis_cg_m: [1.5, 1.25]      # (0.6, 0.5) * k
  chassis_gyration_m: 1.25       # 0.5 * k
masses:
  link_density_kg_per_m: 62.5    # 10 * k^2 (mass per length of a k-times thicker link)
  wheel_kg: 31.25                # 2 * k^3
  motor_kg: 31.25                # 2 * k^3
  chassis_kg: 468.75             # 30 * k^3; total 897 kg (Table 3.1: 900 kg)
gravity_mps2: 3.711              # Mars, as config/rover.yaml (Table 3.1 rounds it to 3.8)
wheel_spin_inertia_kgm2: 2.197   # 1/2 m r^2 of a 31.25 kg wheel at r = 0.375 m (0.0225 * k^5)
contact:
  damping_n_s_per_m: 14800.0     # 1500 * k^2.5 (force / speed), about critical as before
  rest_speed_mps: 0.005          # a threshold near zero speed, kept
  shear_damping_n_s_per_m: 2960.0  # 300 * k^2.5
joints:
  bogie_deg: [-30.0, 30.0]       # angles do not scale
  stop_stiffness_nm_per_rad: 195300.0  # 5000 * k^4 (torque = force k^3 * length k)
  stop_damping_nm_s_per_rad: 2470.0    # 100 * k^3.5
motor:                           # at the wheel shaft
  voltage_v: 24.0                # kept
  stall_torque_nm: 1172.0        # 30 * k^4: the same pull per weight on a k-times wheel
  no_load_speed_rpm: 31.6        # 50 / sqrt(k): ground speed 0.785 m/s * sqrt(k) at no load
  stall_current_a: 247.0         # 10 * k^3.5 (power k^3.5 at the same voltage)
  no_load_current_a: 0.0
  law: thesis
actuator:
  radius_min_m: 0.325            # 0.13 * k
  radius_max_m: 0.425            # 0.17 * k; 0.375 m (the scenario's optimum) in the middle
  rate_mps: 0.016                # 0.01 * sqrt(k)
  # coupling b = 0.875 - r: the shipped b = 0.35 - r scaled by k
  coupling_m: [[0.325, 0.55], [0.425, 0.45]]
