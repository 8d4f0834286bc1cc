; Briefcase world (Pednault 1988): moving the briefcase moves what is in it.
(define (domain briefcase)
  (:requirements :strips :typing :conditional-effects)
  (:types location portable)
  (:predicates (at-bc ?l - location) (at ?p - portable ?l - location)
               (in ?p - portable))
  (:action move
    :parameters (?from ?to - location)
    :precondition (at-bc ?from)
    :effect (and (at-bc ?to) (not (at-bc ?from))
                 (forall (?p - portable)
                   (when (in ?p) (and (at ?p ?to) (not (at ?p ?from)))))))
  (:action put-in
    :parameters (?p - portable ?l - location)
    :precondition (and (at ?p ?l) (at-bc ?l))
    :effect (in ?p))
  (:action take-out
    :parameters (?p - portable)
    :precondition (in ?p)
    :effect (not (in ?p))))
