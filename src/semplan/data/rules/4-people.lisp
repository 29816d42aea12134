;;; Plans for a home with people: finding a person where the scene expects them and, when
;;; they are not there, in the other rooms; handing things over; saying things; answering a question
;;; from what the robot sees once it has gone to look.

;; Section 3.4's point for a new situation: a person is not always where the scene expects them, and
;; the program handles the failure that brings (person-not-found) by searching the other rooms.
(defun search-rooms (person rooms)
  "Go to each of ROOMS in turn and look for PERSON; person-not-found when they are in none."
  (if (null rooms)
      (fail person-not-found person)
      (with-failure-handling
          ((person-not-found (e)
             (return (search-rooms person (cdr rooms)))))
        (go-to (a location (in (car rooms))))
        (perceive person))))

(defun find-person (person)
  "Go to PERSON where the scene expects them and see them; if they are not there, search the other rooms."
  (with-failure-handling
      ((person-not-found (e)
         (return (search-rooms person (other-rooms person)))))
    (go-to (a location (near person)))
    (perceive person)))

(defun find-someone (person room)
  "Go into ROOM and see anyone there (PERSON is (a person (in ROOM)))."
  (go-to (a location (in room)))
  (perceive person))

(defun go-to-person (person)
  "Find PERSON, then stand where the arm reaches their hand."
  (find-person person)
  (go-to (a location (near person))))

(defun say-to (person text)
  "Go to PERSON and say TEXT to them."
  (go-to-person person)
  (say text))

(defun look-at (thing)
  "Go where THING (a phrase with on or in) is said to be and see every object it describes there."
  (go-to (place-of thing))
  (perceive-all thing))
