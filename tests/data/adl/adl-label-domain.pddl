; Only the :adl label: quantified, disjunctive and conditional constructs together,
; and a goal with a quantifier.
(define (domain tidy)
  (:requirements :adl)
  (:types item box)
  (:predicates (loose ?i - item) (in ?i - item ?b - box) (closed ?b - box)
               (heavy ?i - item) (reinforced ?b - box))
  (:action pack
    :parameters (?i - item ?b - box)
    :precondition (and (loose ?i) (not (closed ?b)) (or (not (heavy ?i)) (reinforced ?b)))
    :effect (and (in ?i ?b) (not (loose ?i))))
  (:action reinforce
    :parameters (?b - box)
    :precondition (not (exists (?i - item) (in ?i ?b)))
    :effect (reinforced ?b))
  (:action close
    :parameters (?b - box)
    :precondition (exists (?i - item) (in ?i ?b))
    :effect (and (closed ?b)
                 (forall (?i - item) (when (heavy ?i) (not (loose ?i)))))))
