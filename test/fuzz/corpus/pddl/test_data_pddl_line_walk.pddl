; A robot on a line of places; (link) is static and compiled away.
(define (domain line)
  (:requirements :strips :typing)
  (:types place)
  (:predicates (at ?p - place) (link ?a ?b - place) (flag ?p - place)
               (c) (a) (b))
  (:action move :parameters (?from ?to - place)
    :precondition (and (at ?from) (link ?from ?to))
    :effect (and (not (at ?from)) (at ?to)))
  (:action plant :parameters (?p - place)
    :precondition (at ?p)
    :effect (flag ?p))
  ;; One shared step, then two goals: h_FF counts it once.
  (:action make-c :parameters () :precondition (and) :effect (c))
  (:action use-c-a :parameters () :precondition (c) :effect (a))
  (:action use-c-b :parameters () :precondition (c) :effect (b)))

;;; problem
(define (problem walk)
  (:domain line)
  (:objects p0 p1 p2 p3 island - place)
  (:init (at p0) (link p0 p1) (link p1 p2) (link p2 p3) (link p1 p0))
  (:goal (and (at p3))))
