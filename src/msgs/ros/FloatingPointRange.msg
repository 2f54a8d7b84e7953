# Allowed interval of a double parameter (inclusive); step 0: any value.
float64 from_value
float64 to_value
float64 step
