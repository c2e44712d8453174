% Delta_goal: the mission objective, goal(X) with X a literal the planner
% knows (a predicate of pddl/auv_domain.pddl).
%
% Priority: after estimation (the goal exceptions read ~localized) and after
% safety: no goal default may ever block a safety default. No rule here reads
% or writes do_safe, so the two never meet; a goal rule reading do_safe(A)
% would be a mistake, since it would also meet v_next's do_safe(A) (tried
% later) and could block a verified step.

% --- transects: eqs. (15) and (16) -------------------------------------------
% (15) Every transect of the mission is to be filmed, unless ...
g_transect        :: transect(A, B) :> goal(transect_done(A, B)).
% (16) ... the localisation is too poor to film a transect,
g_not_localized   :: transect(A, B), ~localized -> ~goal(transect_done(A, B)).
% ... it is filmed already,
g_done            :: transect_done(A, B) -> ~goal(transect_done(A, B)).
% ... the camera has failed,
g_camera          :: camera_failed, transect(A, B) -> ~goal(transect_done(A, B)).
% ... it has failed once already (the store remembers that a skill failed,
% not how often, so a second attempt is not made),
g_transect_failed :: transect_failed(A, B) -> ~goal(transect_done(A, B)).
% ... the vehicle is going (or came) home after losing its localisation:
% what made it lose it is still there, so the mission is not resumed on its
% own when the GPS at the surface makes the localisation precise again,
g_lost_then_home  :: homebound, localization_was_lost, transect(A, B)
                  -> ~goal(transect_done(A, B)).
% ... or the mission ended at the boat (an abort, a failed sensor).
g_boat_transects  :: reached_boat, transect(A, B) -> ~goal(transect_done(A, B)).
% One transect at a time, in mission order: while one is a goal, no other
% is. The instances of g_transect are tried in the order of the transect/2
% facts, which the mission gives in mission order, so the priority extension
% takes the first transect left. (Without this, the planner may film them
% in any order.)
g_one_at_a_time   :: goal(transect_done(A, B)), transect(C, D),
                     transect_done(C, D) \== transect_done(A, B)
                  -> ~goal(transect_done(C, D)).

% --- the end of the mission: back home, at the surface -------------------
% Once no transect is left to film (done or dropped), the vehicle is to be
% home at the surface. While one is left, coming home is not yet a goal:
% the planner would otherwise take the vehicle home between two transects.
g_home            :: true :> goal(at(home)).
g_surface         :: true :> goal(on_surface).
g_home_later      :: goal(transect_done(A, B)) -> ~goal(at(home)).
g_surface_later   :: goal(transect_done(A, B)) -> ~goal(on_surface).
% After the mission ended at the boat, not home (low battery, failed sensor).
g_boat_home       :: reached_boat -> ~goal(at(home)).

% --- the planner's view of a running transect -------------------------------
% While a transect that is still a goal is filmed (`place` in_transit), the
% vehicle counts as at its start for planning, so that the plan starts with
% the same transect and it goes on. A transect no longer a goal (e.g. after
% ~localized) gets no such help: the vehicle is between waypoints and the
% plan starts with go_home, which interrupts it.
e_filming_from    :: in_transit, skill(do_transect(A, B), running),
                     goal(transect_done(A, B))
                  -> at(A).
