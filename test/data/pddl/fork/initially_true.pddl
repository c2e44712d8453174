(define (problem fork-already-left)
  (:domain fork)
  (:init (start) (left))
  (:goal (left)))
