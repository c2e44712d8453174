; First transect filmed, underwater at its end with the camera on: the
; second transect is now the goal.
(define (problem nmr_cycle)
  (:domain auv)
  (:objects t1_start t1_end t2_start t2_end - waypoint)
  (:init
    (transect t1_start t1_end)
    (transect t2_start t2_end)
    (camera_on)
    (at t1_end)
    (underwater)
    (transect_done t1_start t1_end)
    (placed))
  (:goal (and
    (transect_done t2_start t2_end))))
