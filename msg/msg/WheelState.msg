# Measured state of each wheel; all arrays have one entry per name.
# Default names: front_left, middle_left, rear_left, front_right, middle_right, rear_right.
uint8 IDLE=0
uint8 MOVING=1
uint8 FAULT=2
std_msgs/Header header
string[] name
float64[] radius_m                # current wheel radius (m)
float64[] width_m                 # current wheel width (m)
float64[] angular_velocity_rad_s  # wheel angular velocity (rad/s)
float64[] motor_current_a         # drive motor current (A)
float64[] duty_cycle              # applied PWM duty (percent, -100 to 100)
uint8[] actuator_status           # reconfiguration actuator: IDLE, MOVING or FAULT
