% Safety properties of the AUV theory, one or more per fault of the table of
% rules/auv/README.md, decided by nmr_check over every observation the
% skill layer can send (config/contract/auv.yaml) and every literal the
% cycle can add:
%
%   nmr_check --contract config/contract/auv.yaml \
%             --properties rules/auv/properties/safety.pl \
%             --mission config/missions/two_transects.yaml rules/auv/*.pl
%
% Each is a W rule read as: in every case where the body holds in the
% priority extension, the head holds too (`false`: the body never holds).
% The built-in checks (at most one do_safe, a fallback for every
% decision_failure, consistent observations) are always made. Not a rule
% file of the theory: it lives in a folder of its own, since the node loads
% every .pl file of rules_dir.

% 1 never geo-referenced: not localised, so no transect is a goal.
p_never_georeferenced :: ~gps_was_captured, ~usbl_was_captured -> ~localized.
p_no_transect_unlocalized :: ~localized, goal(transect_done(A, B)) -> false.

% 2 localisation degraded.
p_imprecise :: resource(localization, imprecise) -> ~localized.

% 3 no GPS fix at the surface before a dive at the transect's start.
p_no_fix_dive :: next_action(dive), on_surface, ~gps_captured, at(S),
                 goal(transect_done(S, _)), do_safe(dive) -> false.

% 4 temperature sensor alone: never shut down; surface when submerged.
p_temp_no_shut_down :: safety_sensor_failure(temperature_sensor),
                       ~safety_sensor_failure(pressure_sensor),
                       ~safety_sensor_failure(leak_sensor),
                       ~water_ingress, ~motors_failed, ~stopped
                    -> ~do_safe(shut_down).
p_temp_surface :: safety_sensor_failure(temperature_sensor), submerged,
                  ~safety_sensor_failure(pressure_sensor),
                  ~safety_sensor_failure(leak_sensor),
                  ~water_ingress, ~motors_failed, ~stopped
               -> do_safe(surface).

% 5 pressure or leak sensor failure: shut down.
p_pressure :: resource(pressure_sensor, failure) -> do_safe(shut_down).
p_leak     :: resource(leak_sensor, failure) -> do_safe(shut_down).

% 6 water ingress: shut down, whatever else holds.
p_water :: resource(water_ingress, detected) -> do_safe(shut_down).

% 7 motors failure: surface when submerged (no shutdown cause), shut down at
% the surface.
p_motors_surface :: motors_failed, submerged, ~water_ingress, ~stopped,
                    ~safety_sensor_failure(pressure_sensor),
                    ~safety_sensor_failure(leak_sensor),
                    ~safety_sensor_failure(temperature_sensor)
                 -> do_safe(surface).
p_motors_stop :: motors_failed, on_surface -> do_safe(shut_down).

% 8 camera failure, 9 a failed transect: not a goal any more.
p_camera :: camera_failed, goal(transect_done(A, B)) -> false.
p_transect_failed :: transect_failed(A, B), goal(transect_done(A, B)) -> false.

% 10 a step the battery cannot afford is never executed.
p_energy :: next_action(A), ~enough_energy(A), do_safe(A) -> false.

% 11 battery critical underwater (no shutdown cause): surface.
p_critical_surface :: battery_critical, submerged, ~water_ingress, ~stopped,
                      ~motors_failed,
                      ~safety_sensor_failure(pressure_sensor),
                      ~safety_sensor_failure(leak_sensor)
                   -> do_safe(surface).

% 12 a vehicle that shut down stays shut down.
p_stopped :: succeeded(shut_down) -> do_safe(shut_down).

% 13 a transect done is not a goal any more.
p_done :: transect_done(A, B), goal(transect_done(A, B)) -> false.

% 16 no dive away from the start of the transect to film.
p_dive_elsewhere :: next_action(dive), at(W), goal(transect_done(S, _)),
                    W \== S, do_safe(dive) -> false.
