% The observed surface situation of equation (7): at home, at the surface,
% a GPS fix and no USBL (acoustic) fix. Written here as static facts so that
% the theory alone states it; test/data/observations/surface_home.obs holds
% the same four literals as W_obs.
obs_at      :: true -> at(home).
obs_no_usbl :: true -> ~usbl_captured.
obs_gps     :: true -> gps_captured.
obs_surface :: true -> on_surface.

% A sensor captured now has been captured at least once.
w_gps_now   :: gps_captured -> gps_was_captured.
w_usbl_now  :: usbl_captured -> usbl_was_captured.
