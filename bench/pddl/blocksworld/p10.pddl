(define (problem bw-10) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 - block)
  (:init (ontable b6) (on b9 b6) (clear b9) (ontable b3) (on b7 b3) (clear b7) (ontable b8) (on b2 b8) (on b5 b2) (on b10 b5) (clear b10) (ontable b4) (clear b4) (ontable b1) (clear b1) (handempty))
  (:goal (and (on b2 b10) (on b7 b2) (on b6 b4) (on b5 b9) (on b8 b3))))
