; Universal pre-condition: the door may be locked only when every light is off.
(define (domain lights)
  (:requirements :strips :typing :universal-preconditions :negative-preconditions)
  (:types light room)
  (:predicates (on ?l - light) (in ?l - light ?r - room) (locked ?r - room)
               (robot-in ?r - room))
  (:action switch-off
    :parameters (?l - light ?r - room)
    :precondition (and (on ?l) (in ?l ?r) (robot-in ?r))
    :effect (not (on ?l)))
  (:action go
    :parameters (?from ?to - room)
    :precondition (robot-in ?from)
    :effect (and (robot-in ?to) (not (robot-in ?from))))
  (:action lock
    :parameters (?r - room)
    :precondition (and (robot-in ?r) (forall (?l - light) (not (on ?l))))
    :effect (locked ?r)))
