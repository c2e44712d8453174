% Estimated state (Delta_est): 6 W rules, 4 defaults.

d_loc       :: true :> localized.                                      % (8)
phi_loc     :: ~usbl_was_captured, ~gps_was_captured -> ~localized.    % (9)
w_imprecise :: data(localization_precision, P), P > 5 -> ~localized.
w_loc_state :: resource(localization, imprecise), underwater -> ~localized.

d_camera_ok   :: true :> camera_ok.
w_camera_fail :: resource(camera, failure) -> ~camera_ok.

d_motors_ok   :: true :> motors_ok.
w_motors_fail :: resource(motors, failure) -> ~motors_ok.

d_battery_ok  :: data(battery, B) :> battery_ok.
w_battery_low :: data(battery, B), B < 25 -> ~battery_ok.
