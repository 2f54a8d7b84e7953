# clayey_soil made looser (kphi x 0.7, Janosi K x 1.4): a synthetic soil for
# config/table_grid_large.yaml (the scale-out example of deploy/); not a measured soil.
name: clayey_soil_loose
n: 0.5
kc: 13200.0               # Pa/m^(n-1)
kphi: 484540.0            # Pa/m^n
cohesion_pa: 4140.0
friction_angle_deg: 13.0
shear_modulus_m: 0.014
unit_weight_n_m3: 17658.0 # not in the thesis: 1800 kg/m^3 x 9.81 m/s^2
a0: 0.4
a1: 0.1
lambda: 1.0
source: "synthetic looser (kphi x 0.7, Janosi K x 1.4) variant of clayey_soil, for the scale-out example grid; not measured"
