(define (problem fork-both)
  (:domain fork)
  (:init (start))
  (:goal (and (left) (right))))
