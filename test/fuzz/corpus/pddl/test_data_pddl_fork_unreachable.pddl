; From the start one can go left or right, never both: (and left right) is
; reachable when deletes are ignored, yet no plan reaches it. (nowhere) is a
; fluent, but only a key nobody has opens the way there.
(define (domain fork)
  (:requirements :strips)
  (:predicates (start) (left) (right) (nowhere) (key))
  (:action go-left :parameters () :precondition (start)
    :effect (and (not (start)) (left)))
  (:action go-right :parameters () :precondition (start)
    :effect (and (not (start)) (right)))
  (:action go-nowhere :parameters () :precondition (and (left) (key))
    :effect (nowhere)))

;;; problem
(define (problem fork-nowhere)
  (:domain fork)
  (:init (start))
  (:goal (and (left) (nowhere))))
