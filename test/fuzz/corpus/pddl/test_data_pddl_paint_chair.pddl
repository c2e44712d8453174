; Painting too early: finishing needs the chair sanded, and sanding removes
; the paint. The case of added-goal deletion (search_test.cpp says why;
; ffplan_test.cpp runs it with and without -G).
(define (domain paint)
  (:requirements :strips)
  (:predicates (dry) (painted) (sanded) (finished))
  (:action paint :parameters () :precondition (dry) :effect (painted))
  (:action sand :parameters () :precondition (and)
    :effect (and (sanded) (not (painted)) (not (dry))))
  (:action dry-off :parameters () :precondition (and) :effect (dry))
  (:action finish :parameters () :precondition (sanded)
    :effect (finished)))

;;; problem
(define (problem chair) (:domain paint)
  (:init (dry))
  (:goal (and (painted) (finished))))
