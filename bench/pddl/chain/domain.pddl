(define (domain chain-assembly)
  (:requirements :strips :typing)
  (:types part fixture)
  (:predicates (on-table ?p - part) (located ?p - part) (holding ?p - part) (handempty)
               (available ?f - fixture) (fixtured ?p - part ?f - fixture) (mounted ?p - part)
               (mated ?p - part ?q - part))
  (:action locate
    :parameters (?p - part)
    :precondition (on-table ?p)
    :effect (located ?p))
  (:action pickup
    :parameters (?p - part)
    :precondition (and (located ?p) (on-table ?p) (handempty))
    :effect (and (holding ?p) (not (on-table ?p)) (not (located ?p)) (not (handempty))))
  (:action fixture
    :parameters (?p - part ?f - fixture)
    :precondition (and (holding ?p) (available ?f))
    :effect (and (fixtured ?p ?f) (mounted ?p) (handempty) (not (holding ?p))
                 (not (available ?f))))
  (:action assemble
    :parameters (?p - part ?q - part)
    :precondition (and (mounted ?q) (holding ?p))
    :effect (and (mated ?p ?q) (mounted ?p) (handempty) (not (holding ?p)))))
