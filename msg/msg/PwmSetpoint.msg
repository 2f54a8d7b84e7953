# Drive motor PWM duty per wheel; duty_cycle has one entry per name.
std_msgs/Header header
string[] name
float64[] duty_cycle        # percent, -100 to 100
