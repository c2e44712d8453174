;; The AUV's skills as PDDL actions (README.md, "Skill layer contract").
;; One action per skill, with the skill's name, so that a plan step maps to a
;; skill trigger by name: move_to(From,To), dive, surface, camera_on,
;; camera_off, do_transect(A,B), go_home, go_boat, shut_down, hold.
;;
;; Predicates carry the names of the AUV theory's literals (rules/auv/): the
;; decision cycle writes :init from the extension's positive literals whose
;; predicate is declared here, and :goal from its goal(X) literals.
;;
;; Preconditions and effects follow the skill table, with deliberate
;; differences, each making the domain stricter than the skill layer (so that
;; every plan is one the simulated AUV runs), but for a dive under way:
;;  - dive requires "not underwater" rather than "on_surface", so that while
;;    a dive is in progress (vertical mode diving: neither literal) the plan
;;    still starts with dive and the cycle lets the running dive go on; and
;;    it requires a known waypoint (placed);
;;  - camera_on requires the vehicle underwater: the camera films the sea
;;    floor, and is not left running (0.01 %/s) on the way to a transect;
;;  - shut_down does not bring the vehicle to the surface (it floats up
;;    slowly, uncontrolled): no plan uses a shutdown as a way up.
;;
;; go_home and go_boat take no parameter (their names are the skills'), so in
;; plain STRIPS they cannot delete the vehicle's previous (at ?w): after them a
;; plan could carry on from the stale waypoint. The theory makes that useless:
;; being home is a goal only once no transect is left (rules/auv/40_goals.pl),
;; so going home ends a plan, or starts one from between two waypoints, where
;; there is no stale (at ?w).
(define (domain auv)
  (:requirements :strips :typing :negative-preconditions)
  (:types waypoint)
  (:constants home boat - waypoint)
  (:predicates
    (at ?w - waypoint)
    (on_surface)
    (underwater)
    (camera_on)
    (camera_failed)
    (motors_failed)
    (stopped)
    (placed)
    (transect ?a ?b - waypoint)
    (transect_done ?a ?b - waypoint))

  ;; Declaration order matters to ffplan's choice among equally good steps:
  ;; with the vertical skills and go_home/go_boat declared before move_to, a
  ;; plan moves before it dives and ends with go_home rather than move_to and
  ;; surface. The theory does not rely on it (v_dive_there in
  ;; rules/auv/50_verification.pl replaces a dive away from the transect).
  (:action dive
    :parameters ()
    :precondition (and (placed) (not (underwater)) (not (stopped)))
    :effect (and (not (on_surface)) (underwater)))

  (:action surface
    :parameters ()
    :precondition (and (underwater) (not (stopped)))
    :effect (and (not (underwater)) (on_surface)))

  ;; Surfaces if needed, then travels at the surface.
  (:action go_home
    :parameters ()
    :precondition (and (not (motors_failed)) (not (stopped)))
    :effect (and (at home) (placed) (on_surface) (not (underwater))))

  (:action go_boat
    :parameters ()
    :precondition (and (not (motors_failed)) (not (stopped)))
    :effect (and (at boat) (placed) (on_surface) (not (underwater))))

  (:action move_to
    :parameters (?from ?to - waypoint)
    :precondition (and (at ?from) (not (motors_failed)) (not (stopped)))
    :effect (and (not (at ?from)) (at ?to)))

  (:action camera_on
    :parameters ()
    :precondition (and (underwater) (not (camera_on)) (not (camera_failed))
                       (not (stopped)))
    :effect (camera_on))

  (:action camera_off
    :parameters ()
    :precondition (and (camera_on) (not (stopped)))
    :effect (not (camera_on)))

  (:action do_transect
    :parameters (?a ?b - waypoint)
    :precondition (and (at ?a) (underwater) (camera_on) (transect ?a ?b)
                       (not (stopped)))
    :effect (and (not (at ?a)) (at ?b) (transect_done ?a ?b)))

  ;; Stops motors and camera; every later skill fails. The vehicle then floats
  ;; up, slowly and uncontrolled: not modelled, so that no plan ever uses a
  ;; shutdown as a way to the surface.
  (:action shut_down
    :parameters ()
    :effect (and (stopped) (not (camera_on))))

  ;; Keeps station until interrupted: no effect the planner could use.
  (:action hold
    :parameters ()
    :precondition (not (stopped))
    :effect (and)))
