# Martian soil simulant, thesis Table 3.2 (printed in kPa; stored here in Pa).
name: mars_simulant
n: 0.67
kc: 67280.0               # 67.28 kPa/m^(n-1)
kphi: 680.0               # 0.68 kPa/m^n
cohesion_pa: 1330.0       # 1.33 kPa
friction_angle_deg: 29.48
shear_modulus_m: 0.018    # not in Table 3.2: typical Mars simulant value (assumed)
unit_weight_n_m3: 540.0   # the thesis's gamma = 540 used as a weight density (SPEC 2.2)
a0: 0.4
a1: 0.1
lambda: 1.0
kpc: 20.68                # Terzaghi factors as printed in Table 3.2
kpgamma: 52.61
source: "thesis Table 3.2; K assumed"
