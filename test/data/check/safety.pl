% A small safety theory over small_contract.yaml: a sensor failure shuts
% down, a critical battery underwater surfaces, a planned step runs unless
% it failed before or the battery is too low for a dive, and a failed
% decision holds.
o_fail   :: resource(sensor, failure) -> sensor_failed.
d_ok     :: true :> ~sensor_failed.
o_sub    :: resource(mode, underwater) -> submerged.
o_surf   :: resource(mode, surface) -> on_surface.
o_bat    :: data(battery, B) -> battery(B).
e_crit   :: battery(B), B < 20 -> critical.
f_r1     :: true -> outranks(shut_down, surface).
f_r2     :: true -> outranks(surface, hold).
f_r3     :: true -> outranks(shut_down, hold).
s_prec   :: do_safe(A), outranks(A, B) -> ~do_safe(B).
d_shut   :: sensor_failed :> do_safe(shut_down).
d_surf   :: critical, submerged :> do_safe(surface).
d_wait   :: critical, on_surface :> do_safe(hold).
v_next   :: next_action(A) :> do_safe(A).
v_failed :: next_action(A), failed(A) -> ~do_safe(A).
v_low    :: next_action(dive), battery(B), B < 50 -> ~do_safe(dive).
f_hold   :: decision_failure(C) :> do_safe(hold).
f_surf   :: decision_failure(C), submerged :> do_safe(surface).
