(define (problem chain-3) (:domain chain-assembly)
  (:objects p1 p2 p3 - part jig - fixture)
  (:init (on-table p1) (on-table p2) (on-table p3) (handempty) (available jig))
  (:goal (and (fixtured p1 jig) (mated p2 p1) (mated p3 p2))))
