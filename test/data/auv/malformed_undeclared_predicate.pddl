; Malformed: `localized` is a literal of the theory, not a predicate of the
; domain (the cycle leaves such literals out of :init).
(define (problem undeclared)
  (:domain auv)
  (:objects t1_start t1_end t2_start t2_end - waypoint)
  (:init
    (at home)
    (placed)
    (on_surface)
    (localized))
  (:goal (and
    (transect_done t1_start t1_end))))
