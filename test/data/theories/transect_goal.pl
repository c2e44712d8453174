% Goal reasoning, equations (15) and (16): every transect of the mission is
% a goal by default, and no transect is a goal while the vehicle is not
% localized; then the vehicle heads home. The mission facts transect(A, B)
% are part of W_obs. (16) is written range-restricted: the transect(A, B)
% literal binds the variables of its head.

d_loc   :: true :> localized.                                    % (8)
phi_loc :: ~usbl_was_captured, ~gps_was_captured -> ~localized.  % (9)

d_transect    :: transect(A, B) :> goal(transect_done(A, B)).    % (15)
w_no_transect :: ~localized, transect(A, B)
                 -> ~goal(transect_done(A, B)).                  % (16)
w_go_home     :: ~localized -> goal(at(home)).
