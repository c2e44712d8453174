% Goals (Delta_goal): 3 W rules, 4 defaults.

d_transect      :: transect(A, B) :> goal(transect_done(A, B)).        % (15)
w_transect_done :: succeeded(do_transect(A, B))
                   -> ~goal(transect_done(A, B)).
w_no_transect   :: ~localized, transect(A, B)
                   -> ~goal(transect_done(A, B)).                      % (16)
w_no_camera     :: ~camera_ok, transect(A, B)
                   -> ~goal(transect_done(A, B)).

d_home           :: ~localized :> goal(at(home)).
d_home_no_camera :: ~camera_ok :> goal(at(home)).
d_home_surface   :: goal(at(home)) :> goal(on_surface).
