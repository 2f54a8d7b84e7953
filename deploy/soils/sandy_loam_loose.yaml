# sandy_loam made looser (kphi x 0.7, Janosi K x 1.4): a synthetic soil for
# config/table_grid_large.yaml (the scale-out example of deploy/); not a measured soil.
name: sandy_loam_loose
n: 0.7
kc: 5300.0                # Pa/m^(n-1)
kphi: 1060500.0           # Pa/m^n
cohesion_pa: 1700.0
friction_angle_deg: 29.0
shear_modulus_m: 0.035
unit_weight_n_m3: 14715.0 # not in the thesis: 1500 kg/m^3 x 9.81 m/s^2
a0: 0.4
a1: 0.1
lambda: 1.0
source: "synthetic looser (kphi x 0.7, Janosi K x 1.4) variant of sandy_loam, for the scale-out example grid; not measured"
