# Whether a set was applied, and why not.
bool successful
string reason
