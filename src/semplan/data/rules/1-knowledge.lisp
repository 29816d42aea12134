;;; Knowledge the shipped rules use (paper section 3.1: auxiliary functions such as get-obj and
;;; get-loc), and the steps section 4.1 elides ("pick-place tray near objects, then"), written out.

(define-failure container-full high-level-failure)

(defvar *max-tray-load* nil)   ; stop loading the tray after this many objects, as if it were full
(defvar *grasp-strength* 1.0)  ; the gripper's force, scaled by manners such as gently (section 3.4)
(defvar *softness* 0.5)        ; how much gently scales it

;; Section 3.1: (get-obj tableset N) and (get-loc tableset N) answer from the scene's knowledge:
;; the first N objects the scene's goal mentions and their places (all of them for `all`).
(defun get-obj (what n)
  (let ((objects (goal-objects)))
    (if (numberp n) (subseq objects 0 (min n (length objects))) objects)))

(defun get-loc (what n)
  (let ((places (goal-locations)))
    (if (numberp n) (subseq places 0 (min n (length places))) places)))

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

(defun tray ()
  (an object (type tray)))

(defun bring-tray-near (obj)
  "Pick-place the tray near OBJ, else anywhere on OBJ's table; with no room at all, leave it."
  (let ((spot (a location (near obj))))
    (when (try-in-order
            (reference spot (tray))
            (progn (setf spot (a location (on (support-of obj))))
                   (reference spot (tray)))
            nil)
      (go-to (a location (near (tray))))
      (fetch (tray))
      (go-to (a location (near spot)))
      (pick-place (tray) spot))))

(defun put-on-tray (obj)
  "Pick-place OBJ on the tray; desig-not-resolved (before OBJ is picked) when no place is left."
  (let ((spot (a location (on (tray)))))
    (reference spot obj)
    (go-to (a location (near obj)))
    (perceive obj)
    (fetch obj)
    (pick-place obj spot)))

(defun put-tray-near (places)
  "Put the tray the robot holds down near PLACES, where the arm reaches it."
  (let ((spot (a location (near places))))
    (reference spot (tray))
    (go-to (a location (near spot)))
    (pick-place (tray) spot)))
