% Localisation estimation, equations (8) and (9): the vehicle is assumed
% localized unless neither the USBL nor the GPS has ever been captured.

% Capture history. The observation store reports was(R, captured) once a
% resource has been captured; a sensor never reported captured is assumed
% never captured (two closed-world defaults, tried before d_loc so that the
% exception of (9) wins over the default of (8)).
d_usbl_never :: true :> ~usbl_was_captured.
d_gps_never  :: true :> ~gps_was_captured.
w_usbl_was   :: was(usbl, captured) -> usbl_was_captured.
w_gps_was    :: was(gps, captured) -> gps_was_captured.
w_usbl_now   :: usbl_captured -> usbl_was_captured.
w_gps_now    :: gps_captured -> gps_was_captured.

d_loc   :: true :> localized.                                    % (8)
phi_loc :: ~usbl_was_captured, ~gps_was_captured -> ~localized.  % (9)
