# One decision cycle of the deliberation node (doc/design.md, "The Decision record").
# Literals are written as Prolog writes them, e.g. "~usbl_captured", "at(home)".
# The trace file (~trace_file) holds the same record as one JSON line per
# cycle, with these field names as keys and the header as "stamp" (seconds).

# Outcomes of a cycle. (A string constant takes the rest of its line as its
# value, so each comment sits on the line above.)
# the extension held do_safe(A)
string OUTCOME_SAFETY=safety
# a verified plan step was sent
string OUTCOME_PLAN=plan
# verifying the plan step derived another action (e.g. go_boat)
string OUTCOME_OVERRIDE=override
# the rule-defined fallback was sent (or none existed: action empty)
string OUTCOME_FALLBACK=fallback
# the decided skill is already running, has succeeded, or was just sent
string OUTCOME_CONTINUE=continue
# no goal, or every goal holds
string OUTCOME_MISSION_COMPLETE=mission_complete

std_msgs/Header header
uint64 cycle                 # cycle number, from 1
string[] observations        # W_obs of this cycle
bool inconsistent            # Cl(W_obs) was inconsistent: no extension
string conflict              # the clashing literals and their rules when inconsistent
string[] extension           # the extension of W_obs (priority order); empty if inconsistent
string[] applied_defaults    # applied default instances, "label: consequent", in order
BlockedDefault[] blocked_defaults
string[] goals               # G = {X | goal(X) in the extension}
string[] plan                # the plan, one "(action arg ...)" per step; empty if none
string outcome               # one of the OUTCOME_ constants
string action                # the skill triggered, or the running one; empty if none
string[] action_args
string reason                # why: the safety rule, the verified step, or the failure behind a fallback
string fallback_cause        # decision_failure(Cause) behind a fallback (e.g. "planner_timeout"), also when outcome is continue; empty otherwise
string[] action_extension    # the extension whose first do_safe gave the action: the first one, the verifying one or the fallback's
uint64 trigger_id            # id of the trigger sent this cycle, 0 if none
string unacknowledged        # a trigger with no status within ~status_timeout: "resent" (sent again this cycle, same id in trigger_id) or "given_up" (none after that either: fallback no_skill_status unless a safety action applies); empty otherwise
float64 extension_ms         # wall time of the first extension
float64 planning_ms          # wall time of problem writing and the planner process
float64 verification_ms      # wall time of the verifying extension
float64 fallback_ms          # wall time of the fallback extension, 0 if none
float64 total_ms             # wall time of the whole cycle
int64 inferences             # SWI-Prolog logical inferences of every extension of the cycle
string rules_hash            # hash of the loaded rule files
