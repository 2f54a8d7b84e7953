# sandy_loam made wetter (kphi x 0.85, cohesion x 0.6, friction angle - 4 deg): a synthetic soil for
# config/table_grid_large.yaml (the scale-out example of deploy/); not a measured soil.
name: sandy_loam_wet
n: 0.7
kc: 5300.0                # Pa/m^(n-1)
kphi: 1287750.0           # Pa/m^n
cohesion_pa: 1020.0
friction_angle_deg: 25.0
shear_modulus_m: 0.025
unit_weight_n_m3: 14715.0 # not in the thesis: 1500 kg/m^3 x 9.81 m/s^2
a0: 0.4
a1: 0.1
lambda: 1.0
source: "synthetic wetter (kphi x 0.85, cohesion x 0.6, friction angle - 4 deg) variant of sandy_loam, for the scale-out example grid; not measured"
