;; Section 3.1 of the paper: a function object with a keyword parameter, and the rule's
;; rewrite of it into DIV, which supplies (f /) and handles the new failure mode.
(defun op (a b &key (f +))
  (f a b))

(defun div (a b)
  (with-failure-handling
      ((zero-division-error (e)
         (print "Zero divisor!")
         (return)))
    (op a b :f /)))

(format t "op 3 4 = ~a~%" (op 3 4))
(format t "div 12 4 = ~a~%" (div 12 4))
(format t "div 1 0 = ~a~%" (div 1 0))
