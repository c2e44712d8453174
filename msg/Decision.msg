# One decision cycle of the deliberation node (DESIGN.md, "Decision record").
# Literals are written as Prolog writes them, e.g. "~usbl_captured", "at(home)".

# Outcomes of a cycle.
string OUTCOME_SAFETY=safety                  # the extension held do_safe(A)
string OUTCOME_PLAN=plan                      # a verified plan step was sent
string OUTCOME_FALLBACK=fallback              # the rule-defined fallback was sent
string OUTCOME_CONTINUE=continue              # the decided skill is already running
string OUTCOME_MISSION_COMPLETE=mission_complete  # no goal holds

std_msgs/Header header
uint64 cycle                 # cycle number, from 1
string[] observations        # W_obs of this cycle
string[] extension           # the extension acted on (priority order)
string[] applied_defaults    # applied default instances, "label: consequent", in order
BlockedDefault[] blocked_defaults
string[] goals               # G = {X | goal(X) in the extension}
string[] plan                # the plan, one "(action arg ...)" per step; empty if none
string outcome               # one of the OUTCOME_ constants
string action                # the skill triggered, or the running one; empty if none
string[] action_args
string reason                # why: the safety rule, the verified step, or the failure behind a fallback
uint64 trigger_id            # id of the trigger sent this cycle, 0 if none
float64 extension_ms         # wall time of the first extension
float64 planning_ms          # wall time of problem writing and the planner process
float64 verification_ms      # wall time of the verifying extension
int64 inferences             # SWI-Prolog logical inferences of both extensions
string rules_hash            # hash of the loaded rule files
