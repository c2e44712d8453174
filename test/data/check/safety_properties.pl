% Properties of safety.pl: some hold, some fail.
p_shut     :: resource(sensor, failure) -> do_safe(shut_down).
p_surf     :: critical, submerged -> do_safe(surface).
p_no_dive  :: next_action(dive), battery(B), B < 50, do_safe(dive) -> false.
p_dive_60  :: next_action(dive), battery(B), B < 60, do_safe(dive) -> false.
p_hold     :: critical, on_surface -> do_safe(hold).
p_failed   :: next_action(A), failed(A), do_safe(A) -> false.
p_step     :: next_action(surface) -> do_safe(surface).
% Thresholds of the property's own: no rule compares the battery with 60
% or 70.
p_band     :: next_action(dive), battery(B), B >= 60, B < 70 -> ~do_safe(dive).
