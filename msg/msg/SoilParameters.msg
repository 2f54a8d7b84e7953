# Bekker-Wong and Janosi soil parameters (thesis eqs. 4.1-4.14), SI units.
std_msgs/Header header
float64 n                   # sinkage exponent (-)
float64 kc                  # cohesive modulus (N/m^(n+1))
float64 kphi                # frictional modulus (N/m^(n+2))
float64 cohesion_pa         # cohesion c (Pa)
float64 friction_angle_deg  # internal friction angle phi (deg)
float64 shear_modulus_m     # shear deformation modulus K (m)
float64 unit_weight_n_m3    # unit weight gamma (N/m^3)
