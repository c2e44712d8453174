; Camera failed at the start of the first transect, underwater: the transects
; are dropped and the vehicle goes home (go_home).
(define (problem nmr_cycle)
  (:domain auv)
  (:objects t1_start t1_end t2_start t2_end - waypoint)
  (:init
    (transect t1_start t1_end)
    (transect t2_start t2_end)
    (camera_failed)
    (at t1_start)
    (underwater)
    (placed))
  (:goal (and
    (at home)
    (on_surface))))
