; Undeclared :typing and an (either ...) type (as miconic and zenotravel write them).
(define (domain fleet)
  (:requirements :strips)
  (:types truck plane city)
  (:predicates (at ?v - (either truck plane) ?c - city) (link ?a ?b - city))
  (:action drive
    :parameters (?t - truck ?a ?b - city)
    :precondition (and (at ?t ?a) (link ?a ?b))
    :effect (and (at ?t ?b) (not (at ?t ?a))))
  (:action fly
    :parameters (?p - plane ?a ?b - city)
    :precondition (at ?p ?a)
    :effect (and (at ?p ?b) (not (at ?p ?a)))))
