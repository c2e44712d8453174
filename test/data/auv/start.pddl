; Written by the decision cycle's ProblemWriter for the paper's first cycle
; (Fig. 2): at home at the surface, GPS captured. One transect at a time,
; in mission order. ffplan puts the dive first; verification (v_dive_there,
; d_go_there) turns it into move_to(home,t1_start). Checked by
; test/unit/theory/auv_cycle_test.cpp, which rewrites it from the theory.
(define (problem nmr_cycle)
  (:domain auv)
  (:objects t1_start t1_end t2_start t2_end - waypoint)
  (:init
    (transect t1_start t1_end)
    (transect t2_start t2_end)
    (at home)
    (on_surface)
    (placed))
  (:goal (and
    (transect_done t1_start t1_end))))
