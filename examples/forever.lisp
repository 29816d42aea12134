;; endless recursion: the stack runs out (--limit depth), and the handler, which runs at the point of
;; failure, ends the run with a value instead of a failure
(defun down (n) (down (+ n 1)))

(with-failure-handling ((stack-exhausted (e) (return 'stopped)))
  (down 0))
