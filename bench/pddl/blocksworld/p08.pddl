(define (problem bw-8) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 - block)
  (:init (ontable b6) (on b1 b6) (clear b1) (ontable b7) (on b5 b7) (on b8 b5) (on b4 b8) (clear b4) (ontable b2) (on b3 b2) (clear b3) (handempty))
  (:goal (and (on b6 b5) (on b1 b6) (on b4 b1) (on b8 b7) (on b2 b3))))
