; Unsolvable: a transect to film with a failed camera (camera_on needs a
; camera that has not failed). The theory never writes it: g_camera drops
; the transects first.
(define (problem camera_failed_transect)
  (:domain auv)
  (:objects t1_start t1_end t2_start t2_end - waypoint)
  (:init
    (transect t1_start t1_end)
    (transect t2_start t2_end)
    (at t1_start)
    (placed)
    (underwater)
    (camera_failed))
  (:goal (and
    (transect_done t1_start t1_end))))
