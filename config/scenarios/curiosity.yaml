# Optimisation scenario 2 of thesis Table 3.1: NASA's Curiosity (Mars Science Laboratory).
# Units SI. Weights from Table 3.3, soil from Table 3.2 (config/soils/mars_simulant.yaml).
name: curiosity
wheels: 6                  # Nw, independently driven wheels
speed_m_s: 0.01            # V_rover
efficiency: 0.9            # eta = eta_ampli * eta_motor * eta_gearbox of (3.7)
max_length_m: 3.0          # L_rover: bound on x1 + x2 + 2r
mass_kg: 900.0             # Table 3.1 "W_rover = 900 kg" is a mass
gravity_m_s2: 3.8          # g on Mars as Table 3.1 rounds it
slope_deg: 0.0             # flat ground (section 3.3.1), so R_g of (3.13) is 0
payload_power_w: 0.0       # P_payloads of (3.6), a constant that does not move the optimum
soil: mars_simulant        # built-in soil name, a soil YAML path, or an inline soil mapping
weights:                   # Table 3.3
  w_p: 1.0                 # W
  w_egp: 1000.0            # Pa
  w1: 0.5
trafficability:
  # Not printed in the thesis: obstacles of one wheel diameter (2r = 0.75 m at the optimum).
  step_height_m: 0.75      # vertical step of (3.1), Fig 3.8
  obstacle_height_m: 0.75  # obstacle of (3.2), Fig 3.9
  obstacle_width_m: 0.3    # w of (3.3); any w <= r keeps Table 3.4's x2 = 3r
  motor_mount_over_radius: 1.0   # c = r (Fig 3.7): wheel centres at least 2r + c apart
bounds:
  radius_m: [0.05, 1.0]
  width_m: [0.05, 1.0]
