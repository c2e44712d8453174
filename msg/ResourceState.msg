# The current state of one resource of the skill layer. Resources are
# finite-state machines; see doc/skill_layer_contract.md for the
# resources the AUV publishes and the states each can take.
string name    # resource name, lower case, e.g. "gps", "usbl", "vertical_mode"
string state   # current state, lower case, e.g. "captured", "underwater"
