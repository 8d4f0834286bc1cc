; Existential pre-condition: a door opens with any key that fits it (the key is not
; a parameter of the action).
(define (domain keys)
  (:requirements :strips :typing :existential-preconditions)
  (:types key door)
  (:predicates (has ?k - key) (fits ?k - key ?d - door) (open ?d - door)
               (lying ?k - key))
  (:action pick
    :parameters (?k - key)
    :precondition (lying ?k)
    :effect (and (has ?k) (not (lying ?k))))
  (:action open-door
    :parameters (?d - door)
    :precondition (exists (?k - key) (and (has ?k) (fits ?k ?d)))
    :effect (open ?d)))
