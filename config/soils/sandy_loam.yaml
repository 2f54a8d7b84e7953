# Sandy loam, thesis Table 4.3.
name: sandy_loam
n: 0.7
kc: 5300.0                # Pa/m^(n-1)
kphi: 1515000.0           # Pa/m^n
cohesion_pa: 1700.0
friction_angle_deg: 29.0
shear_modulus_m: 0.025
unit_weight_n_m3: 14715.0 # not in the thesis: 1500 kg/m^3 x 9.81 m/s^2
a0: 0.4
a1: 0.1
lambda: 1.0
source: "thesis Table 4.3; unit weight assumed"
