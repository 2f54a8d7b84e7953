# Rover side of the thesis's sample simulation (Table 4.1 and the MATLAB appendix).
# Frame: x forward, y up, origin on the ground below the rear wheel's rear tangent.
# Unknown keys are rejected; errors name the key and its line.
geometry:
  design_radius_m: 0.15          # wheel centres sit this high on flat ground (linkage drawn for r = 0.15)
  wheelbase_rear_m: 0.45         # l1: rear (1) to middle (2) wheel
  wheelbase_front_m: 0.45        # l2: middle (2) to front (3) wheel
  bogie_pivot_m: [0.375, 0.45]   # B = (l5, l3)
  # A = (l6, l4). Table 4.1 prints (0.5, 0.5); the appendix code uses l6 = 0.55, the value
  # that gives the 57.42 kg total of Table 4.1, so we use 0.55.
  rocker_pivot_m: [0.55, 0.5]
  chassis_cg_m: [0.6, 0.5]       # (l7, l8)
  chassis_gyration_m: 0.5        # l9, about the chassis centre of mass
masses:
  link_density_kg_per_m: 10.0    # rho
  wheel_kg: 2.0
  motor_kg: 2.0
  chassis_kg: 30.0
gravity_mps2: 3.711              # Mars (appendix)
wheel_spin_inertia_kgm2: 0.0225  # 1/2 m r^2 of a 2 kg wheel at r = 0.15 m; constant when reshaping
contact:
  damping_n_s_per_m: 1500.0      # plastic soil: normal damping, no pull-down (about critical)
  rest_speed_mps: 0.005          # below this speed the rolling shear fades to the rest shear
  shear_damping_n_s_per_m: 300.0 # soil damping along the ground at rest (about critical)
joints:                          # bogie stops (rocker and chassis are one body in this model)
  bogie_deg: [-30.0, 30.0]       # relative to the rocker, nose-up positive
  stop_stiffness_nm_per_rad: 5000.0
  stop_damping_nm_s_per_rad: 100.0
motor:                           # at the wheel shaft
  voltage_v: 24.0
  stall_torque_nm: 30.0
  no_load_speed_rpm: 50.0
  stall_current_a: 10.0          # appendix
  no_load_current_a: 0.0
  law: thesis                    # thesis (4.25-4.27) or armature
actuator:
  radius_min_m: 0.13
  radius_max_m: 0.17
  rate_mps: 0.01                 # radius change rate
  # (radius_m, width_m) coupling curve: the thesis sets lie on b = 0.35 - r
  coupling_m: [[0.13, 0.22], [0.17, 0.18]]
