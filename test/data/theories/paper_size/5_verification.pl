% Verifying the planned action: 4 W rules, 3 defaults.

d_next   :: next_action(A) :> do_safe(A).                              % (17)
d_energy :: next_action(A) :> enough_energy(A).
w_low_transect :: next_action(do_transect(A, B)), distance(A, B, M),
                  data(battery, L), L < M / 4
                  -> ~enough_energy(do_transect(A, B)).
w_energy       :: next_action(A), ~enough_energy(A)
                  -> do_safe(go_boat).                                 % (18)
w_energy_abort :: next_action(A), ~enough_energy(A), A \== go_boat
                  -> ~do_safe(A).
w_no_blind_dive :: next_action(dive), ~localized -> ~do_safe(dive).

% When the cycle cannot decide, keep station.
d_fallback :: decision_failure(C) :> do_safe(hold).
