(define (problem bw-7) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 - block)
  (:init (ontable b6) (on b7 b6) (on b1 b7) (on b4 b1) (on b3 b4) (clear b3) (ontable b5) (on b2 b5) (clear b2) (handempty))
  (:goal (and (on b7 b4) (on b3 b7) (on b1 b3) (on b5 b1) (on b6 b5) (on b2 b6))))
