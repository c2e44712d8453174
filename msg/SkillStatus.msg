# The execution status of the skill started by the trigger with the same id.
uint8 RUNNING=1       # started and still executing
uint8 SUCCESS=2       # finished, postconditions reached
uint8 FAILURE=3       # refused or failed; reason says why
uint8 INTERRUPTED=4   # stopped by a newer trigger

std_msgs/Header header
uint64 id
string skill
string[] args
uint8 status
string reason     # empty unless FAILURE or INTERRUPTED
