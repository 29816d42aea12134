;; Section 3.4: parameters are dynamic variables, so a manner can rebind one around
;; a call without changing any signature.
(defvar *grasp-strength* 40)
(defvar *softness* 0.25)

(defun grasp (o)
  (format t "grasping ~a with strength ~a~%" o *grasp-strength*)
  *grasp-strength*)

(defun grasp* (o)
  (let ((*grasp-strength* (* *grasp-strength* *softness*)))
    (grasp o)))

(list (grasp* 'cup-1) (grasp 'cup-2))
