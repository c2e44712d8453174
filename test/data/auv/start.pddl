; The paper's first cycle (Fig. 2): at home at the surface, GPS captured,
; both transects to film, then back home at the surface. Written as the
; decision cycle writes it: the domain's constants (home, boat) are not
; repeated among the objects; :init holds the extension's positive literals
; whose predicate the domain declares.
(define (problem nmr_cycle)
  (:domain auv)
  (:objects t1_start t1_end t2_start t2_end - waypoint)
  (:init
    (transect t1_start t1_end)
    (transect t2_start t2_end)
    (at home)
    (placed)
    (on_surface))
  (:goal (and
    (transect_done t1_start t1_end)
    (transect_done t2_start t2_end)
    (at home)
    (on_surface))))
