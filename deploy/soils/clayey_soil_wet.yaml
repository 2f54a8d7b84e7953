# clayey_soil made wetter (kphi x 0.85, cohesion x 0.6, friction angle - 4 deg): a synthetic soil for
# config/table_grid_large.yaml (the scale-out example of deploy/); not a measured soil.
name: clayey_soil_wet
n: 0.5
kc: 13200.0               # Pa/m^(n-1)
kphi: 588370.0            # Pa/m^n
cohesion_pa: 2484.0
friction_angle_deg: 9.0
shear_modulus_m: 0.01
unit_weight_n_m3: 17658.0 # not in the thesis: 1800 kg/m^3 x 9.81 m/s^2
a0: 0.4
a1: 0.1
lambda: 1.0
source: "synthetic wetter (kphi x 0.85, cohesion x 0.6, friction angle - 4 deg) variant of clayey_soil, for the scale-out example grid; not measured"
