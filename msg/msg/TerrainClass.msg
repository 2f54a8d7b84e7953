# Terrain under the rover: a soil label, or estimated soil parameters, plus geometry.
std_msgs/Header header
string soil                 # soil label such as dry_sand; empty or unknown when only parameters are known
float32 confidence          # label confidence, 0 to 1
float64 slope_deg           # slope along the heading (deg), positive uphill
float64 obstacle_height_m   # height of the next obstacle (m)
bool has_soil_parameters    # true when soil_parameters holds an estimate
SoilParameters soil_parameters
