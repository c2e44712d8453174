# A request to execute a skill. The skill layer answers with SkillStatus
# messages carrying the same id. A trigger whose id differs from the running
# skill's interrupts that skill first.
std_msgs/Header header
uint64 id         # unique per trigger, increasing
string skill      # skill name, equal to the PDDL action name, e.g. "move_to"
string[] args     # skill arguments, lower case, e.g. ["home", "t1_start"]
