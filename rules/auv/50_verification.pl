% Verification of the plan's first step: the cycle adds next_action(A) and
% the extension must hold the do_safe that is really executed.
%
% Priority: after safety and goals (a reactive order or a goal change is
% settled before a planned step is accepted), before the fallback.

% (17) The planned step is executed, unless ...
v_next          :: next_action(A) :> do_safe(A).
% ... it has failed before (the skill layer refused it or it failed while
% running): the same step would fail again, and a planner that knows no
% better would order it every cycle. Without a verified step the cycle
% falls back (60_fallback.pl): the vehicle holds at the surface.
v_failed        :: next_action(A), failed(A) -> ~do_safe(A).
% (18) ... it is not affordable: abort to the boat instead.
v_energy        :: next_action(A), ~enough_energy(A) -> do_safe(go_boat).
v_energy_not_a  :: next_action(A), ~enough_energy(A) -> ~do_safe(A).
% ... or it is a dive away from the start of the transect to film: travel
% there first, at the surface, where the GPS keeps the position precise
% (underwater out of the USBL's range the error would grow on the way).
% The move is checked for energy as the dive's travel (20_estimation.pl).
v_dive_there    :: next_action(dive), at(W), goal(transect_done(S, _)), W \== S
                -> ~do_safe(dive).
% nmr_lint: allow(do_safe_conflict) next_action is added only when the
% extension without it holds no do_safe (a safety order is executed before
% any plan), and never with decision_failure; d_wait_fix needs the vehicle
% at the transect's start, this default away from it.
d_go_there      :: next_action(dive), at(W), goal(transect_done(S, _)), W \== S
                :> do_safe(move_to(W, S)).
v_go_there_low  :: next_action(dive), ~enough_energy(dive), at(W),
                   goal(transect_done(S, _))
                -> ~do_safe(move_to(W, S)).
% ... or it is a dive at the transect's start without a GPS fix: the dead
% reckoning underwater would start from a stale position. Hold at the
% surface until the fix is back (if it never comes, the position error
% grows, ~localized drops the transects and the vehicle goes home).
v_no_fix_dive   :: next_action(dive), on_surface, ~gps_captured, at(S),
                   goal(transect_done(S, _))
                -> ~do_safe(dive).
d_wait_fix      :: next_action(dive), on_surface, ~gps_captured, at(S),
                   goal(transect_done(S, _))
                :> do_safe(hold).
