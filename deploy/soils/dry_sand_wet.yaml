# dry_sand made wetter (kphi x 0.85, cohesion x 0.6, friction angle - 4 deg): a synthetic soil for
# config/table_grid_large.yaml (the scale-out example of deploy/); not a measured soil.
name: dry_sand_wet
n: 1.1                    # sinkage exponent
kc: 900.0                 # Pa/m^(n-1)
kphi: 1294890.0           # Pa/m^n
cohesion_pa: 600.0
friction_angle_deg: 26.0
shear_modulus_m: 0.025    # Janosi K
unit_weight_n_m3: 15696.0 # not in the thesis: 1600 kg/m^3 x 9.81 m/s^2 (typical dry sand)
a0: 0.4                   # theta_m = (a0 + a1 s) theta_f (4.10); a1 = 0.1 as in the thesis code
a1: 0.1
lambda: 1.0               # rear/front sinkage ratio (4.8); 1 on flat ground at zero slip
source: "synthetic wetter (kphi x 0.85, cohesion x 0.6, friction angle - 4 deg) variant of dry_sand, for the scale-out example grid; not measured"
