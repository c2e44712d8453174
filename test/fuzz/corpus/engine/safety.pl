% The safety-sensor default of equation (12) and its exception: a failed
% safety sensor shuts the vehicle down, except the internal temperature
% sensor, whose failure makes the vehicle surface instead.

s_temperature :: true -> safety_sensor(temperature_sensor).
s_pressure    :: true -> safety_sensor(pressure_sensor).
s_leak        :: true -> safety_sensor(leak_sensor).
w_sensor_failure :: resource(S, failure), safety_sensor(S)
                    -> safety_sensor_failure(S).

d_shut :: safety_sensor_failure(S) :> do_safe(shut_down).        % (12)

% The exception, one negative and one positive formula.
w_temperature_no_shut :: safety_sensor_failure(temperature_sensor)
                         -> ~do_safe(shut_down).
w_temperature_surface :: safety_sensor_failure(temperature_sensor)
                         -> do_safe(surface).
