# Dry sand, thesis Table 4.3 (after Iagnemma, ref. [9]); the soil of the sample simulation (Table 4.1).
name: dry_sand
n: 1.1                    # sinkage exponent
kc: 900.0                 # Pa/m^(n-1)
kphi: 1523400.0           # Pa/m^n
cohesion_pa: 1000.0
friction_angle_deg: 30.0
shear_modulus_m: 0.025    # Janosi K
unit_weight_n_m3: 15696.0 # not in the thesis: 1600 kg/m^3 x 9.81 m/s^2 (typical dry sand)
a0: 0.4                   # theta_m = (a0 + a1 s) theta_f (4.10); a1 = 0.1 as in the thesis code
a1: 0.1
lambda: 1.0               # rear/front sinkage ratio (4.8); 1 on flat ground at zero slip
source: "thesis Table 4.3; unit weight assumed"
