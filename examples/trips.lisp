;; Section 4.1 of the paper without a robot: a tray that holds three objects. The preparation turns
;; the low-level desig-not-resolved ("no place left on the tray") into container-full N, and the
;; circumstance handles that by delivering the N objects on the tray and retrying with the rest.
(define-failure container-full high-level-failure)
(defvar *tray-capacity* 3)

(defun load-tray (objects)
  (let ((picked 0))
    (with-failure-handling
        ((desig-not-resolved (e)
           (fail container-full picked)))
      (mapcar (lambda (o)
                (when (>= picked *tray-capacity*)
                  (fail desig-not-resolved o))
                (setf picked (1+ picked))
                o)
              objects))))

(defun deliver (objects places)
  (format t "trip: ~a -> ~a~%" objects places)
  (length objects))

(defun use-tray (&key actee placement)
  (let ((trips nil))
    (with-failure-handling
        ((container-full (n)
           (setf trips (cons (deliver (subseq actee 0 n) (subseq placement 0 n)) trips))
           (setf actee (subseq actee n))
           (setf placement (subseq placement n))
           (retry)))
      (load-tray actee)
      (setf trips (cons (deliver actee placement) trips)))
    (reverse trips)))

(use-tray :actee '(cup-1 cup-2 cup-3 cup-4)
          :placement '(goal-1 goal-2 goal-3 goal-4))
