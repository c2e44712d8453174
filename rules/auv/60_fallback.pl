% Fallback: the cycle could not decide and adds decision_failure(Cause),
% Cause one of planner_failed, planner_timeout, unsolvable,
% inconsistent_observations (then W_obs is the mission facts only),
% no_verified_action, skill_layer_silent, no_skill_status. Every cause
% yields exactly one do_safe.
%
% Priority: last, so that any safety order in force (e.g. a shut-down
% vehicle, an abort to the boat) outranks the fallback.
%
% Without a decision the vehicle goes where it is safest to wait: the
% surface (GPS fix, radio, in sight of the boat, no energy spent on
% navigation). When the vertical mode is unknown (inconsistent or silent
% observations) it surfaces too: at the surface the skill is refused and
% nothing happens. Already at the surface it holds station, which is undone
% by the next cycle that can decide.

% A trigger that got no status, even sent twice (no_skill_status): whether
% the skill runs, and where it takes the vehicle, is unknown. Hold station
% wherever the vehicle is: hold interrupts whatever runs and needs no
% precondition, so its own status (or its absence) shows at once whether
% the skill layer hears triggers at all; surfacing would start a manoeuvre
% from a state the node no longer knows. The next cycle that can decide
% undoes it. A safety order in force still outranks it (s_precedence).
f_no_status      :: decision_failure(no_skill_status) :> do_safe(hold).
f_surface        :: decision_failure(C), C \== no_skill_status
                 :> do_safe(surface).
f_not_at_surface :: decision_failure(C), on_surface -> ~do_safe(surface).
f_hold           :: decision_failure(C), on_surface :> do_safe(hold).
