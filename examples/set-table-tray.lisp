;; Setting the table with the tray, written by hand the way section 4.1 describes it:
;; bring the tray near the cups, put cups on it until no place is left (the "on tray"
;; location cannot be resolved: container-full), carry it to the destination, unload, repeat.
(define-failure container-full high-level-failure)
(defvar *max-tray-load* nil)    ; stop loading after this many cups, as if the tray were full

(defun pick-place (obj loc)
  "Place OBJ at LOC; if LOC is out of reach from here, drive near it and try again."
  (with-retry-counters ((moves 2))
    (with-failure-handling
        ((manipulation-pose-unreachable (e)
           (do-retry moves
             (go-to (a location (near loc)))
             (retry))))
      (place obj loc))))

(defun fetch (obj)
  "Pick OBJ up; if it is out of reach from here, drive near it and try again."
  (with-retry-counters ((moves 2))
    (with-failure-handling
        ((manipulation-pose-unreachable (e)
           (do-retry moves
             (go-to (a location (near obj)))
             (retry))))
      (pick obj))))

(defun put-tray (spot)
  "Carry the tray to SPOT (already resolved), driving to where the arm reaches it."
  (let ((tray (an object (type tray))))
    (go-to (a location (near tray)))
    (fetch tray)
    (go-to (a location (near spot)))
    (pick-place tray spot)))

(defun bring-tray-near (obj)
  "Put the tray near OBJ, or anywhere on the table if there is no room next to OBJ; if the table
has no room at all, leave the tray where it stands."
  (let ((tray (an object (type tray)))
        (spot (a location (near obj))))
    (when (try-in-order
            (reference spot tray)
            (progn (setf spot (a location (on source-table)))
                   (reference spot tray))
            nil)
      (put-tray spot))))

(defun load-tray (objects)
  "Put OBJECTS on the tray; when no place is left, fail with container-full and how many fit."
  (let ((loaded 0))
    (dolist (o objects loaded)
      (let ((spot (a location (on (an object (type tray))))))
        ;; is there room for o on the tray? (asked before the cup is in the hand)
        (with-failure-handling
            ((desig-not-resolved (e)
               (fail container-full loaded)))
          (when (and *max-tray-load* (>= loaded *max-tray-load*))
            (fail desig-not-resolved 'max-tray-load))
          (reference spot o))
        (go-to (a location (near o)))
        (perceive o)
        (fetch o)
        (pick-place o spot)
        (setf loaded (1+ loaded))))))

(defun carry-tray-to (places)
  (let ((spot (a location (near places))))
    (reference spot (an object (type tray)))
    (put-tray spot)))

(defun unload (objects places)
  (mapcar (lambda (o l) (fetch o) (pick-place o l)) objects places))

(defun set-table (objects places)
  (with-failure-handling
      ((container-full (n)
         (when (= n 0)
           (fail manipulation-failure 'nothing-fits-on-the-tray))
         (carry-tray-to (subseq places 0 n))
         (unload (subseq objects 0 n) (subseq places 0 n))
         (setf objects (subseq objects n))
         (setf places (subseq places n))
         (retry)))
    (when objects
      (bring-tray-near (car objects))
      (load-tray objects)
      (carry-tray-to places)
      (unload objects places))))

(set-table (goal-objects) (goal-locations))
