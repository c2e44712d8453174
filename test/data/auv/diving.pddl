; The dive at the first transect is under way (vertical mode diving: neither
; on_surface nor underwater): the plan starts with dive again, so the cycle
; lets the running dive go on.
(define (problem nmr_cycle)
  (:domain auv)
  (:objects t1_start t1_end t2_start t2_end - waypoint)
  (:init
    (transect t1_start t1_end)
    (transect t2_start t2_end)
    (at t1_start)
    (placed))
  (:goal (and
    (transect_done t1_start t1_end))))
