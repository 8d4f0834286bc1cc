(define (problem weather-1)
  (:domain weather)
  (:init (raining))
  (:goal (out)))
