; Every ADL construct the planner compiles: either types, constants,
; negative preconditions, equality, or, imply, exists, forall, when.
(define (domain LIGHTS)
  (:requirements :adl :typing)
  (:types switch lamp - device
          room)
  (:constants main - switch)
  (:predicates (on ?d - device) (in ?d - device ?r - room) (at ?r - room)
               (broken ?l - lamp) (connected ?a ?b - room) (lit ?r - room)
               (visited ?x - (either room device)))
  ;; Lights every working lamp of the room, if a switch there is on.
  (:action TOGGLE-ALL
    :parameters (?r - room)
    :precondition (and (at ?r)
                       (or (on main)
                           (exists (?s - switch) (and (in ?s ?r) (on ?s)))))
    :effect (forall (?l - lamp)
              (when (and (in ?l ?r) (not (broken ?l)))
                    (and (on ?l) (lit ?r)))))
  (:action flip
    :parameters (?s - switch ?r - room)
    :precondition (and (at ?r) (in ?s ?r) (not (on ?s)))
    :effect (on ?s))
  (:action go
    :parameters (?from ?to - room)
    :precondition (and (at ?from) (not (= ?from ?to))
                       (imply (not (connected ?from ?to))
                              (connected ?to ?from)))
    :effect (and (not (at ?from)) (at ?to) (visited ?to))))

;;; problem
(define (problem lights-1)
  (:domain lights)
  (:objects r1 r2 r3 - room s2 - switch l1 l2 l3 - lamp)
  (:init (at r1) (in s2 r2) (in l1 r2) (in l2 r2) (broken l2) (in l3 r3)
         (connected r2 r1) (connected r2 r3))
  (:goal (and (lit r2)
              (exists (?l - lamp) (and (on ?l) (in ?l r2)))
              (forall (?l - lamp) (imply (broken ?l) (not (on ?l))))
              (not (on l3)))))
