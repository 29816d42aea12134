;; CRAM control forms: try-in-order stops at the first branch that succeeds; a retry
;; counter bounds how often a handler retries; par runs every branch.
(define-failure flaky-grasp manipulation-failure)

(defvar *attempts* 0)

(defun flaky-pick (o)
  (setf *attempts* (1+ *attempts*))
  (when (< *attempts* 3)
    (fail flaky-grasp o *attempts*))
  o)

(defun pick-with-retries (o)
  (with-retry-counters ((tries 5))
    (with-failure-handling
        ((manipulation-failure (obj n)
           (format t "attempt ~a on ~a failed~%" n obj)
           (do-retry tries (retry))))
      (flaky-pick o))))

(list (try-in-order (fail perception-object-not-found 'spoon)
                    (pick-with-retries 'cup))
      (par (+ 1 2) (* 3 4)))
