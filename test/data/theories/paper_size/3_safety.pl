% Safety (Delta_safety): 6 W rules, 4 defaults.

s_temperature :: true -> safety_sensor(temperature_sensor).
s_pressure    :: true -> safety_sensor(pressure_sensor).

d_shut         :: safety_sensor_failure(S) :> do_safe(shut_down).      % (12)
w_temp_no_shut :: safety_sensor_failure(temperature_sensor)
                  -> ~do_safe(shut_down).
w_temp_surface :: safety_sensor_failure(temperature_sensor), underwater
                  -> do_safe(surface).

d_motors_stop  :: ~motors_ok :> do_safe(shut_down).

% Water ingress: surface at once, then make for the boat.
w_leak_surface :: resource(water_ingress, detected), underwater
                  -> do_safe(surface).
d_leak_boat    :: resource(water_ingress, detected), on_surface
                  :> do_safe(go_boat).

d_battery_home :: ~battery_ok, on_surface :> do_safe(go_home).
w_battery_up   :: ~battery_ok, underwater -> do_safe(surface).
