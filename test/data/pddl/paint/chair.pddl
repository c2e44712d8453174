(define (problem chair) (:domain paint)
  (:init (dry))
  (:goal (and (painted) (finished))))
