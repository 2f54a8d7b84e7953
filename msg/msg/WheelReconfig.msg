# Target wheel geometry chosen by the node; arrays have one entry per name.
uint8 TABLE=0
uint8 SIMULATED=1
uint8 FALLBACK=2
uint8 HOLD=3
std_msgs/Header header
string[] name
float64[] radius_m          # target wheel radius (m)
float64[] width_m           # target wheel width (m)
uint8 source                # TABLE, SIMULATED, FALLBACK or HOLD
string terrain_key          # key of the terrain the decision was made for
float64 expected_slip       # expected slip ratio (-)
float64 expected_power_w    # expected drive power (W)
float64 expected_egp_pa     # expected equivalent ground pressure (Pa)
string reason               # why this configuration was chosen
