(define (problem bw-4) (:domain blocksworld)
  (:objects b1 b2 b3 b4 - block)
  (:init (ontable b3) (on b4 b3) (clear b4) (ontable b1) (on b2 b1) (clear b2) (handempty))
  (:goal (and (on b4 b2) (on b1 b4))))
