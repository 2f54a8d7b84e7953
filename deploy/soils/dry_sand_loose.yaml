# dry_sand made looser (kphi x 0.7, Janosi K x 1.4): a synthetic soil for
# config/table_grid_large.yaml (the scale-out example of deploy/); not a measured soil.
name: dry_sand_loose
n: 1.1                    # sinkage exponent
kc: 900.0                 # Pa/m^(n-1)
kphi: 1066380.0           # Pa/m^n
cohesion_pa: 1000.0
friction_angle_deg: 30.0
shear_modulus_m: 0.035    # Janosi K
unit_weight_n_m3: 15696.0 # not in the thesis: 1600 kg/m^3 x 9.81 m/s^2 (typical dry sand)
a0: 0.4                   # theta_m = (a0 + a1 s) theta_f (4.10); a1 = 0.1 as in the thesis code
a1: 0.1
lambda: 1.0               # rear/front sinkage ratio (4.8); 1 on flat ground at zero slip
source: "synthetic looser (kphi x 0.7, Janosi K x 1.4) variant of dry_sand, for the scale-out example grid; not measured"
