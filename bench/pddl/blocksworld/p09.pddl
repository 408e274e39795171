(define (problem bw-9) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 - block)
  (:init (ontable b4) (on b5 b4) (on b6 b5) (on b8 b6) (clear b8) (ontable b7) (on b9 b7) (on b3 b9) (clear b3) (ontable b1) (clear b1) (ontable b2) (clear b2) (handempty))
  (:goal (and (on b6 b9) (on b1 b5) (on b7 b1) (on b3 b8))))
