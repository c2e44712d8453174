; A robot on a road map, for the planner-session tests.
(define (domain roads)
  (:requirements :strips :typing)
  (:types place)
  (:predicates (at ?p - place) (road ?from ?to - place))
  (:action drive
    :parameters (?from ?to - place)
    :precondition (and (at ?from) (road ?from ?to))
    :effect (and (at ?to) (not (at ?from)))))
