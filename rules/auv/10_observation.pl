% W_obs vocabulary of the AUV theory.
%
% The observation store knows nothing of the vehicle: it gives resource(R,S),
% was(R,S), data(D,V), data(position,X,Y,Z), skill(A,Status), succeeded(A)
% and failed(A), and the mission adds waypoint(W), transect(A,B) and
% waypoint_at(W,X,Y,Z). The W formulas below translate them into the literals the
% other files reason on; the defaults say what an absent observation means.
% A stale observation is absent, so a default speaks for it.
%
% Priority: this file comes first, so that "never captured", "no water",
% "sensor healthy" and "not shut down" are settled before any estimation,
% safety or goal default that depends on them is tried.

% --- static facts: the vehicle's safety sensors --------------------------
f_sensor_temperature :: true -> safety_sensor(temperature_sensor).
f_sensor_pressure    :: true -> safety_sensor(pressure_sensor).
f_sensor_leak        :: true -> safety_sensor(leak_sensor).

% --- geo-referencing sensors (eq. (7): the surface situation) -------------
o_gps_captured  :: resource(gps, captured) -> gps_captured.
o_gps_lost      :: resource(gps, not_captured) -> ~gps_captured.
% nmr_lint: allow(unread) the surface situation (7) in full: nmr_eval and
% the decision record show whether the USBL answers now, no rule needs it.
o_usbl_captured :: resource(usbl, captured) -> usbl_captured.
o_usbl_lost     :: resource(usbl, not_captured) -> ~usbl_captured.

% "Was ever captured" is memory the store keeps; without it, never captured.
o_gps_was    :: was(gps, captured) -> gps_was_captured.
o_usbl_was   :: was(usbl, captured) -> usbl_was_captured.
d_gps_never  :: true :> ~gps_was_captured.
d_usbl_never :: true :> ~usbl_was_captured.

% Localisation quality as judged by the skill layer (precision against its
% threshold), now and at any time since start.
o_imprecise     :: resource(localization, imprecise) -> localization_imprecise.
o_loc_lost_once :: was(localization, imprecise) -> localization_was_lost.

% --- where the vehicle is --------------------------------------------------
o_at         :: resource(place, W), waypoint(W) -> at(W).
o_in_transit :: resource(place, in_transit) -> in_transit.
o_surface    :: resource(vertical_mode, surface) -> on_surface.
o_underwater :: resource(vertical_mode, underwater) -> underwater.
% diving, underwater and surfacing: the vehicle is in the water column.
o_submerged  :: resource(vertical_mode, M), M \== surface -> submerged.

% --- payload, propulsion, safety sensors ----------------------------------
o_camera_on     :: resource(camera, on) -> camera_on.
o_camera_failed :: resource(camera, failure) -> camera_failed.
o_motors_failed :: resource(motors, failure) -> motors_failed.
d_motors_ok     :: true :> ~motors_failed.
o_sensor_failed :: resource(S, failure), safety_sensor(S) -> safety_sensor_failure(S).
% A safety sensor not reported in failure is taken as working.
d_sensor_ok     :: safety_sensor(S) :> ~safety_sensor_failure(S).
o_water         :: resource(water_ingress, detected) -> water_ingress.
d_dry           :: true :> ~water_ingress.

% --- data ------------------------------------------------------------------
o_battery :: data(battery, B) -> battery(B).

% --- what the skills achieved ----------------------------------------------
o_transect_done   :: succeeded(do_transect(A, B)) -> transect_done(A, B).
o_transect_failed :: failed(do_transect(A, B)) -> transect_failed(A, B).
o_going_home      :: skill(go_home, running) -> homebound.
o_home_reached    :: succeeded(go_home) -> homebound.
o_boat_reached    :: succeeded(go_boat) -> reached_boat.
d_not_at_boat     :: true :> ~reached_boat.
o_stopped         :: succeeded(shut_down) -> stopped.
d_not_stopped     :: true :> ~stopped.
