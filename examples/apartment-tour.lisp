;; A walk through the apartment: to the kitchen, to the bowl in the living room, then to Anna with it.
(go-to (a location (in kitchen)))
(go-to (a location (near (an object (type bowl) (in living-room)))))
(perceive (an object (type bowl) (in living-room)))
(pick (an object (type bowl) (in living-room)))
(go-to (a location (near anna)))
