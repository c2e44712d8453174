% A theory of the paper's size (section V: 44 rules, 17 defaults, 27 W
% formulas, 12 observed variables) after the AUV model, for the engine
% benchmark and as a multi-file test theory. W_obs uses the observation
% store's vocabulary (doc/skill_layer_contract.md, "From observations to W_obs"): the
% resources gps, usbl, localization, camera, vertical_mode, motors,
% temperature_sensor, pressure_sensor, water_ingress and place, the data
% battery and localization_precision, and the mission facts.
%
% This file: from observations to the theory's vocabulary.
% 8 W rules, 2 defaults.

w_gps        :: resource(gps, captured) -> gps_captured.
w_usbl       :: resource(usbl, captured) -> usbl_captured.
w_gps_was    :: was(gps, captured) -> gps_was_captured.
w_usbl_was   :: was(usbl, captured) -> usbl_was_captured.
w_surface    :: resource(vertical_mode, surface) -> on_surface.
w_underwater :: resource(vertical_mode, underwater) -> underwater.
w_at         :: resource(place, P), waypoint(P) -> at(P).
w_sensor_failure :: resource(S, failure), safety_sensor(S)
                    -> safety_sensor_failure(S).

% Never reported captured: assumed never captured.
d_usbl_never :: true :> ~usbl_was_captured.
d_gps_never  :: true :> ~gps_was_captured.
