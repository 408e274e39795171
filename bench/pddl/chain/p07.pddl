(define (problem chain-7) (:domain chain-assembly)
  (:objects p1 p2 p3 p4 p5 p6 p7 - part jig - fixture)
  (:init (on-table p1) (on-table p2) (on-table p3) (on-table p4) (on-table p5) (on-table p6) (on-table p7) (handempty) (available jig))
  (:goal (and (fixtured p1 jig) (mated p2 p1) (mated p3 p2) (mated p4 p3) (mated p5 p4) (mated p6 p5) (mated p7 p6))))
