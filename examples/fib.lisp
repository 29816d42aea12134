;; (fib 40), naively recursive: far more calls than a run may make (its task tree outgrows --limit tasks)
(defun fib (n)
  (if (< n 2)
      n
      (+ (fib (- n 1)) (fib (- n 2)))))

(fib 40)
