# Allowed interval of an integer parameter (inclusive); step 0: any value.
int64 from_value
int64 to_value
uint64 step
