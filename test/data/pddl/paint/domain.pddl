; Painting too early: sanding removes the paint (search_test.cpp holds the
; same domain, and why it tests added-goal deletion).
(define (domain paint)
  (:requirements :strips)
  (:predicates (dry) (painted) (sanded) (finished))
  (:action paint :parameters () :precondition (dry) :effect (painted))
  (:action sand :parameters () :precondition (and)
    :effect (and (sanded) (not (painted)) (not (dry))))
  (:action dry-off :parameters () :precondition (and) :effect (dry))
  (:action finish :parameters () :precondition (sanded)
    :effect (finished)))
