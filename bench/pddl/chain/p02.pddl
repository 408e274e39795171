(define (problem chain-2) (:domain chain-assembly)
  (:objects p1 p2 - part jig - fixture)
  (:init (on-table p1) (on-table p2) (handempty) (available jig))
  (:goal (and (fixtured p1 jig) (mated p2 p1))))
