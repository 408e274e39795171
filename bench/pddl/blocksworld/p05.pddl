(define (problem bw-5) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 - block)
  (:init (ontable b1) (clear b1) (ontable b2) (clear b2) (ontable b4) (clear b4) (ontable b3) (clear b3) (ontable b5) (clear b5) (handempty))
  (:goal (and (on b1 b2) (on b5 b3))))
