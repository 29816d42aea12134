;;; Knowledge the shipped rules use (paper section 3.1: auxiliary functions such as get-obj and
;;; get-loc), and the steps section 4.1 elides ("pick-place tray near objects, then"), written out.

(define-failure container-full high-level-failure)
;; the tray had room, but OBJ could not be put on it (no base pose, no reachable spot): not "tray full"
(define-failure object-not-loaded manipulation-failure)

(defvar *max-tray-load* nil)   ; stop loading the tray after this many objects, as if it were full
(defvar *grasp-strength* 1.0)  ; the gripper's force, scaled by manners such as gently (section 3.4)
(defvar *softness* 0.5)        ; how much gently scales it
(defvar *firmness* 1.5)        ; how much firmly scales it

;; Where the base stands (a location (near T1 T2 ...)): valid poses ranked as CRAM's costmaps rank
;; them; the scene's `settings`, --param and explore --vary may set these (docs/scenes.md).
(defvar *base-candidates* 10)  ; valid poses ranked per resolution (1: the first valid sample wins)
(defvar *drive-weight* 1.0)    ; cost per metre driven from where the robot stands
(defvar *target-weight* 0.5)   ; cost per metre between the pose and the targets it serves

;; "pick up the red cup on the table": the one object the phrase denotes in the scene (objects-for
;; answers which); the gripper holds one thing, so a phrase that denotes several is an error.
(defun one-object (objects phrase)
  (if (= (length objects) 1)
      (first objects)
      (fail designator-error
            (format nil "~a denotes ~a objects; the gripper holds one at a time" phrase (length objects)))))

;; Section 3.1: (get-obj tableset N) and (get-loc tableset N) answer from the scene's knowledge:
;; the first N objects the scene's goal mentions and their places (all of them for `all`).
(defun get-obj (what n)
  (let ((objects (goal-objects)))
    (if (numberp n) (subseq objects 0 (min n (length objects))) objects)))

(defun get-loc (what n)
  (let ((places (goal-locations)))
    (if (numberp n) (subseq places 0 (min n (length places))) places)))

;; The paper's plans name one target per step; a robot that drives as a robot would looks one step
;; ahead: a base pose for a step serves the step after it too, where one pose can do both.
(defun targets (this next)
  "THIS, or THIS and then NEXT when there is a next step."
  (if next (list this next) this))

(defun pick-place (obj loc &optional next)
  "Place OBJ at LOC; if LOC is out of reach from here, drive near it (and NEXT) and try again."
  (with-retry-counters ((moves 2))
    (with-failure-handling
        ((manipulation-pose-unreachable (e)
           (do-retry moves
             (go-to (a location (near (targets loc next))))
             (retry))))
      (place obj loc))))

(defun fetch (obj &optional next)
  "Pick OBJ up; if it is out of reach from here, drive near it (and NEXT) and try again."
  (with-retry-counters ((moves 2))
    (with-failure-handling
        ((manipulation-pose-unreachable (e)
           (do-retry moves
             (go-to (a location (near (targets obj next))))
             (retry))))
      (pick obj))))

(defun set-down-held ()
  "Put down what the gripper holds near where it is (on what it was taken from), so that the gripper
   is free for what comes next; true if there was something to put down."
  (let ((held (holding)))
    (when held
      (pick-place held (a location (near held)))
      t)))

(defun pack-toward (o holder end)
  "Put O, held, on HOLDER as near its END (near-end or far-end) as there is room: the best spot
   first, then from where the arm reaches it (desig-not-resolved when there is no room)."
  (let ((spot (a location (on holder) (part end))))
    (reference spot o)
    (go-to (a location (near spot)))
    (pick-place o spot)))

(defun end-or-aside (o holder end)
  "Pack O, held, toward HOLDER's END; with no room there, put it beside HOLDER. True if on it."
  (try-in-order
    (progn (pack-toward o holder end) t)
    (progn (pick-place o (a location (near holder))) nil)))

(defun fetch-turned (o holder)
  "Pick O up and turn it in the gripper so that its longer side (a cup's handle) lies across HOLDER:
   packed so, side by side, things take least of a narrow tray's length."
  (fetch o)
  (turn-held o holder))

(defun pack-all (things holder first other)
  "Take THINGS, which stand beside HOLDER, onto it packed against its FIRST end, each turned across it
   (fetch-turned); what finds no room there goes, last, against its OTHER end. True when all are on it;
   what is left stays beside it."
  (let ((left nil) (still nil))
    (dolist (o things)
      (fetch-turned o holder)
      (unless (end-or-aside o holder first)
        (setf left (append left (list o)))))
    (dolist (o left)
      (fetch-turned o holder)
      (unless (end-or-aside o holder other)
        (setf still (append still (list o)))))
    (null still)))

(defun make-room (obj loc)
  "LOC puts things on a movable thing (the tray) and had no free spot left for OBJ, which the robot
   holds: where the things already there were put leaves no room between them. Put OBJ and them down
   beside it and pack them all onto it against its near end, each turned across it (pack-all); if
   one is still left, take them off again and pack them in the other order. True when all are on it (else desig-not-resolved
   for LOC: there is no room); nil when LOC is not on such a thing or nothing stands on it."
  (let ((holder (holder-of loc)))
    (when holder
      (let ((there (things-on holder)))
        (when there
          (pick-place obj (a location (near holder)))
          (dolist (o there)
            (fetch o)
            (pick-place o (a location (near holder))))
          (let ((all (append there (list obj))))
            (unless (pack-all all holder 'near-end 'far-end)
              (dolist (o (things-on holder))
                (fetch o)
                (pick-place o (a location (near holder))))
              (unless (pack-all (reverse all) holder 'near-end 'far-end)
                (fail desig-not-resolved loc))))
          t)))))

(defun place-reaching (o l)
  "Place O at L; when every spot found there is out of reach from where the base stands, choose the
   spot first (reference) and drive where the arm reaches it, then place O there, at most twice."
  (with-retry-counters ((moves 2))
    (with-failure-handling
        ((manipulation-pose-unreachable (e)
           (do-retry moves
             (reference l o)
             (go-to (a location (near l)))
             (retry))))
      (place o l))))

(defun place-or-make-room (o l)
  "Place O at L (the default manner's follow-up). A place on the tray with no free spot left is made
   room on (make-room); a thing that tips where it was let go is taken again to L's next spot."
  (with-retry-counters ((tips 2))
    (with-failure-handling
        ((desig-not-resolved (e)
           (when (make-room o l)
             (return o)))
         (object-unstable (e)
           (do-retry tips
             (fetch o)
             (setf l (next-solution l))
             (retry))))
      (place o l))))

(defun tray ()
  (an object (type tray)))

(defun bring-tray-near (objects)
  "Pick-place the tray near OBJECTS (the first of them first), else anywhere on their table; with no
   room at all, leave it where it is."
  (let ((spot (a location (near objects))))
    (when (try-in-order
            (reference spot (tray))
            (progn (setf spot (a location (on (support-of (car objects)))))
                   (reference spot (tray)))
            nil)
      (go-to (a location (near (list (tray) spot))))
      (fetch (tray) spot)
      (go-to (a location (near spot)))
      (pick-place (tray) spot))))

(defun put-on-tray (obj)
  "Pick-place OBJ on the tray, from a pose that reaches both OBJ and its spot on the tray.
   The spot is resolved first, before OBJ is picked: desig-not-resolved there is the one failure that
   means the tray is full (section 4.1). Any later failure to resolve a location is not about the
   tray's room, so it is signalled as object-not-loaded."
  (let ((spot (a location (on (tray)))))
    (reference spot obj)
    (with-failure-handling
        ((desig-not-resolved (d)
           (fail object-not-loaded obj)))
      (go-to (a location (near (list obj spot))))
      (perceive obj)
      (fetch obj spot)
      (pick-place obj spot))))

(defun put-tray-near (places)
  "Put the tray the robot holds down among PLACES: where the arm reaches from here if it can, as near
   all the places as it can, so the cups on it stay reachable from where the robot unloads them."
  (let ((spot (a location (near places))))
    (reference spot (tray))
    (go-to (a location (near spot)))
    (pick-place (tray) spot)))

(defun unload-tray (objects places)
  "Take each of OBJECTS from the tray to its place; a drive to a place serves the next object too."
  (when objects
    (fetch (car objects) (car places))
    (pick-place (car objects) (car places) (second objects))
    (unload-tray (cdr objects) (cdr places))))
