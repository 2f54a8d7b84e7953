# Clayey soil, thesis Table 4.3.
name: clayey_soil
n: 0.5
kc: 13200.0               # Pa/m^(n-1)
kphi: 692200.0            # Pa/m^n
cohesion_pa: 4140.0
friction_angle_deg: 13.0
shear_modulus_m: 0.01
unit_weight_n_m3: 17658.0 # not in the thesis: 1800 kg/m^3 x 9.81 m/s^2
a0: 0.4
a1: 0.1
lambda: 1.0
source: "thesis Table 4.3; unit weight assumed"
