; Written by the decision cycle's ProblemWriter for the paper's first cycle
; (Fig. 2): at home at the surface, GPS captured. One transect at a time,
; in mission order. test/unit/theory/auv_cycle_test.cpp checks that the
; cycle writes exactly this from the theory, and ffplan's first step.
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
