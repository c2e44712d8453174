% Verifying the planned action, equations (17) and (18): the plan's first
% action is executed unless the battery cannot afford it; then the vehicle
% goes back to the boat instead.

d_next :: next_action(A) :> do_safe(A).                          % (17)

% Energy: an action is affordable unless the battery (percent) is below
% what it needs.
d_energy     :: next_action(A) :> enough_energy(A).
w_low_energy :: next_action(A), energy_needed(A, E), data(battery, B), B < E
                -> ~enough_energy(A).
w_energy     :: next_action(A), ~enough_energy(A)
                -> do_safe(go_boat).                             % (18)
w_energy_abort :: next_action(A), ~enough_energy(A), A \== go_boat
                  -> ~do_safe(A).

e_t1   :: true -> energy_needed(do_transect(t1_start, t1_end), 30).
e_t2   :: true -> energy_needed(do_transect(t2_start, t2_end), 30).
e_move :: true -> energy_needed(move_to(home, t1_start), 10).
