;; One cup to its goal place: drive near it, pick it up, drive near the goal place, put it there.
(go-to (a location (near (an object (type cup) (name cup-1)))))
(pick (an object (name cup-1)))
(go-to (a location (near (a location (name cup-goal-1)))))
(place (an object (name cup-1)) (a location (name cup-goal-1)))
