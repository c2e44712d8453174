% Delta_est: hidden state the other files need (localisation good enough,
% where a moving vehicle counts as being for the planner, energy).
%
% Priority: after the observation mapping (its defaults must be settled
% first, e.g. ~usbl_was_captured for phi_loc), before safety and goals,
% which read these estimates.

% --- localisation: eqs. (8) and (9) ---------------------------------------
% (8) The vehicle is localised well enough to navigate, unless ...
d_loc   :: true :> localized.
% (9) ... it has never been geo-referenced, by USBL nor by GPS,
phi_loc :: ~usbl_was_captured, ~gps_was_captured -> ~localized.
% ... or its position error is now above the skill layer's threshold
% (e.g. USBL lost underwater, so the error grows without bound).
e_loc_imprecise :: localization_imprecise -> ~localized.

% --- the planner's view of a vehicle between waypoints --------------------
% While a move runs, `place` is in_transit. For planning, the vehicle still
% stands where the move started, so that the plan starts with that same move
% and the cycle lets it run instead of interrupting it. (A running transect
% gets the same treatment in 40_goals.pl, as long as it is still a goal.)
e_moving_from :: in_transit, skill(move_to(F, _), running) -> at(F).
% A move that succeeded while `place` still says in_transit: the status
% came before the resources that show the arrival (two topics, no order
% between them). The vehicle is at the destination; without this the plan
% would start from nowhere (go_home first) for that moment.
e_arrived_move     :: in_transit, skill(move_to(_, T), success) -> at(T).
e_arrived_transect :: in_transit, skill(do_transect(_, B), success) -> at(B).
e_arrived_home     :: in_transit, skill(go_home, success) -> at(home).
e_arrived_boat     :: in_transit, skill(go_boat, success) -> at(boat).
% placed: the vehicle is at a known waypoint (a dive starts at one).
e_placed      :: at(W) -> placed.

% --- energy -----------------------------------------------------------------
% The simulated AUV drains about 0.05 %/m while moving (0.02 %/s while not,
% 0.01 %/s more with the camera on). An action is affordable when the battery
% covers its own travel, the way back from its end to the support boat, and
% a reserve of 10 %: 5 % above the critical level (below), which pays the
% dive and ascent (about 0.5 %), the camera along a transect (about 1 %),
% a few minutes of waiting at the surface (0.02 %/s) and the error of
% straight-line distances.
f_drain    :: true -> drain_per_metre(0.05).
f_reserve  :: true -> energy_reserve(10).
f_critical :: true -> critical_battery(5).

% travel(Action, From, To): the planned action moves the vehicle From -> To.
e_travel_move     :: next_action(move_to(F, T)) -> travel(move_to(F, T), F, T).
e_travel_transect :: next_action(do_transect(A, B)) -> travel(do_transect(A, B), A, B).
e_travel_home     :: next_action(go_home), at(W) -> travel(go_home, W, home).
% A dive away from the transect to film is replaced by the move there
% (50_verification.pl): its travel is that move.
e_travel_dive     :: next_action(dive), at(W), goal(transect_done(S, _)), W \== S
                  -> travel(dive, W, S).

% The way is the straight line F -> T plus T -> boat, from the waypoints'
% coordinates (waypoint_at/4, one mission fact per waypoint).
e_energy_ok  :: travel(X, F, T), waypoint_at(F, Fx, Fy, Fz),
                waypoint_at(T, Tx, Ty, Tz), waypoint_at(boat, Bx, By, Bz),
                battery(B), drain_per_metre(K), energy_reserve(M),
                B >= (sqrt((Tx-Fx)**2 + (Ty-Fy)**2 + (Tz-Fz)**2)
                      + sqrt((Bx-Tx)**2 + (By-Ty)**2 + (Bz-Tz)**2)) * K + M
             -> enough_energy(X).
e_energy_low :: travel(X, F, T), waypoint_at(F, Fx, Fy, Fz),
                waypoint_at(T, Tx, Ty, Tz), waypoint_at(boat, Bx, By, Bz),
                battery(B), drain_per_metre(K), energy_reserve(M),
                B < (sqrt((Tx-Fx)**2 + (Ty-Fy)**2 + (Tz-Fz)**2)
                     + sqrt((Bx-Tx)**2 + (By-Ty)**2 + (Bz-Tz)**2)) * K + M
             -> ~enough_energy(X).

% Below the critical level the vehicle must get to the surface now.
e_battery_critical :: battery(B), critical_battery(C), B < C -> battery_critical.
