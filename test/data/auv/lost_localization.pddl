; Localisation lost while filming the second transect (USBL lost, position
; error above the threshold): ~localized drops the transect, the vehicle is
; between waypoints, and the goal is home at the surface: go_home.
(define (problem nmr_cycle)
  (:domain auv)
  (:objects t1_start t1_end t2_start t2_end - waypoint)
  (:init
    (transect t1_start t1_end)
    (transect t2_start t2_end)
    (camera_on)
    (underwater)
    (transect_done t1_start t1_end))
  (:goal (and
    (at home)
    (on_surface))))
