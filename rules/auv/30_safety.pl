% Delta_safety: do_safe(A) orders action A at once, without planning.
%
% Priority: after estimation (the rules read submerged, battery_critical,
% ...), before goals (a safety default must never be blocked by a goal
% default), verification and fallback (a reactive order outranks any planned
% or fallback action).
%
% At most one do_safe per extension: a more severe action excludes the less
% severe ones (s_precedence), and the defaults below come in decreasing
% severity, so the most severe applicable one is applied first and blocks
% the others.

% --- severity order: shut_down > surface > go_boat > hold -----------------
f_rank_shut_surface :: true -> outranks(shut_down, surface).
f_rank_shut_boat    :: true -> outranks(shut_down, go_boat).
f_rank_shut_hold    :: true -> outranks(shut_down, hold).
f_rank_surface_boat :: true -> outranks(surface, go_boat).
f_rank_surface_hold :: true -> outranks(surface, hold).
f_rank_boat_hold    :: true -> outranks(go_boat, hold).
s_precedence :: do_safe(A), outranks(A, B) -> ~do_safe(B).

% --- shut down --------------------------------------------------------------
% A vehicle that has shut down stays shut down (every later skill fails).
s_stopped :: stopped -> do_safe(shut_down).
% Water inside the hull: shut down at once, whatever else holds.
s_water   :: water_ingress -> do_safe(shut_down).
% (12) A failed safety sensor: shut down, unless an exception says otherwise.
d_shut    :: safety_sensor_failure(S) :> do_safe(shut_down).
% Exception pair to (12): with only the temperature sensor lost (no other
% sensor failed, no water, motors working, not already shut down) the
% vehicle is not shut down (a shutdown underwater lets it rise uncontrolled,
% and it could no longer be brought back): it surfaces under control, ...
s_temp_no_shut :: safety_sensor_failure(temperature_sensor),
                  ~safety_sensor_failure(pressure_sensor),
                  ~safety_sensor_failure(leak_sensor),
                  ~water_ingress, ~motors_failed, ~stopped
               -> ~do_safe(shut_down).
s_temp_surface :: safety_sensor_failure(temperature_sensor), submerged,
                  ~safety_sensor_failure(pressure_sensor),
                  ~safety_sensor_failure(leak_sensor),
                  ~water_ingress, ~motors_failed, ~stopped
               -> do_safe(surface).
% Motors failed at the surface: nothing can move; shut down and wait for
% recovery.
d_motors_stop :: motors_failed, on_surface :> do_safe(shut_down).

% --- surface ----------------------------------------------------------------
% Motors failed underwater: the surface skill still rises by buoyancy.
d_motors_surface   :: motors_failed, submerged :> do_safe(surface).
% Battery below the critical level underwater: up before it runs out.
d_critical_surface :: battery_critical, submerged :> do_safe(surface).

% --- go to the boat -----------------------------------------------------------
% ... then, at the surface, ends the mission at the support boat, where the
% sensor can be replaced (not again once there).
d_temp_boat      :: safety_sensor_failure(temperature_sensor), on_surface,
                    ~reached_boat
                 :> do_safe(go_boat).
% Battery critical at the surface: to the support boat, the nearest
% recovery (not again once there).
d_critical_boat  :: battery_critical, on_surface, ~reached_boat :> do_safe(go_boat).
% An abort to the boat (eq. (18)) is carried on until the boat is reached,
% not undone by the next cycle's plan.
d_abort_continue :: skill(go_boat, running) :> do_safe(go_boat).
