(define (problem fork-nowhere)
  (:domain fork)
  (:init (start))
  (:goal (and (left) (nowhere))))
