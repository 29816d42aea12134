# Commands to a home robot in the kitchen scene: the third development split, written by the robust
# reader's engineer in styles the first two splits have little of (purpose and time clauses, run-ons,
# self-corrections, relative clauses, politeness frames, digits, addressing the robot by name).
# Same format as dev.yaml (see there for the keys).
commands:
- say: alright listen up, I need the red cup over on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: &id001
        type: cup
        color: red
      place: destination-table
- say: the blue cup, could you take it over to the dining table for me
  style: human
  possible: true
  expect:
  - 'on':
      object: &id002
        type: cup
        color: blue
      place: destination-table
- say: grab the green one off the kitchen table and drop it onto the tray
  style: human
  possible: true
  expect:
  - 'on':
      object: &id003
        type: cup
        color: green
      place: tray
- say: I'd really appreciate it if the yellow cup ended up on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: &id004
        type: cup
        color: yellow
      place: destination-table
- say: take the red cup to the dining table before you put the blue cup on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object: *id001
      place: destination-table
  - 'on':
      object: *id002
      place: tray
- say: after you have picked up the green cup, bring it to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id003
      place: destination-table
- say: put the blue cup on the dining table after you move the red cup there
  style: human
  possible: true
  expect:
  - 'on':
      object: *id002
      place: destination-table
  - 'on':
      object: *id001
      place: destination-table
- say: first grab the tray next put it on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: &id005
        type: tray
      place: destination-table
- say: pick up the yellow cup put it on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object: *id004
      place: tray
- say: hmm let me think, yeah, move the green cup to the other table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id003
      place: destination-table
- say: the cup that is red should be moved to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id001
      place: destination-table
- say: the cup which is blue goes on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object: *id002
      place: tray
- say: bring over the yellow cup to the dining table, would you
  style: human
  possible: true
  expect:
  - 'on':
      object: *id004
      place: destination-table
- say: would you mind taking the red mug to the dining table when you get a second
  style: human
  possible: true
  expect:
  - 'on':
      object: *id001
      place: destination-table
- say: put the red, no wait, the green cup on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object: *id003
      place: tray
- say: move the blue cup, sorry I mean the yellow cup, to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id004
      place: destination-table
- say: take the red cup to the dining table. actually make that the blue cup
  style: human
  possible: true
  expect:
  - 'on':
      object: *id002
      place: destination-table
- say: could you please just quickly grab the tray for me
  style: human
  possible: true
  expect:
  - holding: *id005
- say: I was hoping you could find the green cup
  style: human
  possible: true
  expect:
  - perceived: *id003
- say: look for the yellow mug on the kitchen table
  style: human
  possible: true
  expect:
  - perceived: *id004
- say: robot can you go on over to the dining table
  style: human
  possible: true
  expect:
  - at: destination-table
- say: go on and put the red cup on the tray then
  style: human
  possible: true
  expect:
  - 'on':
      object: *id001
      place: tray
- say: kindly place the blue mug atop the tray
  style: human
  possible: true
  expect:
  - 'on':
      object: *id002
      place: tray
- say: the green cup is on the kitchen table, bring it to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id003
      place: destination-table
- say: so basically what I want is the red cup on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object: *id001
      place: tray
- say: please pick up the yellow cup from the kitchen table and then place it on the other table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id004
      place: destination-table
- say: move 2 cups to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 2
- say: put all four cups on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: set the table for 2 people please
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 2
- say: 'Robot: bring the blue cup to the dining table.'
  style: human
  possible: true
  expect:
  - 'on':
      object: *id002
      place: destination-table
- say: Tiago, could you grab the red cup and put it on the tray, thanks!
  style: human
  possible: true
  expect:
  - 'on':
      object: *id001
      place: tray
- say: can the green cup go on the dining table please
  style: human
  possible: true
  expect:
  - 'on':
      object: *id003
      place: destination-table
- say: the tray needs to end up on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id005
      place: destination-table
- say: okey dokey, take the blue cup to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id002
      place: destination-table
- say: pick the red cup up and set it on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object: *id001
      place: tray
- say: pls move the yellow cup 2 the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id004
      place: destination-table
- say: I'd like you to go ahead and put the green cup on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id003
      place: destination-table
- say: if it isn't too much trouble, bring the red cup to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id001
      place: destination-table
- say: walk over to the dining table
  style: human
  possible: true
  expect:
  - at: destination-table
- say: go and fetch the blue cup
  style: human
  possible: true
  expect:
  - holding: *id002
- say: take that red cup on the kitchen table and move it to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object: *id001
      place: destination-table
- say: carry the tray over to the other table, carefully
  style: human
  possible: true
  expect:
  - 'on':
      object: *id005
      place: destination-table
- say: hey, uh, could you maybe put the yellow cup onto the tray or something
  style: human
  possible: true
  expect:
  - 'on':
      object: *id004
      place: tray
- say: move the green cup to the dining table
  style: template
  possible: true
  expect:
  - 'on':
      object: *id003
      place: destination-table
- say: put the tray on the dining table
  style: template
  possible: true
  expect:
  - 'on':
      object: *id005
      place: destination-table
- say: pick up the blue cup
  style: template
  possible: true
  expect:
  - holding: *id002
- say: bring the yellow cup to the other table
  style: template
  possible: true
  expect:
  - 'on':
      object: *id004
      place: destination-table
- say: could you grab the purple cup and put it on the tray
  style: human
  possible: false
  lacks: purple
- say: please wash the red cup
  style: human
  possible: false
  lacks: wash
- say: put the plate on the dining table for me
  style: human
  possible: false
  lacks: plate
- say: go to the bedroom and get the blue cup
  style: human
  possible: false
  lacks: bedroom
- say: pour some water into the green cup
  style: human
  possible: false
  lacks:
  - pour
  - water
- say: hey robot, open the fridge please
  style: human
  possible: false
  lacks: fridge
- say: put the red cup in the dishwasher after you pick it up
  style: human
  possible: false
  lacks: dishwasher
- say: the spoon should go on the tray
  style: human
  possible: false
  lacks: spoon
- say: bring me the teapot from the kitchen table
  style: human
  possible: false
  lacks: teapot
- say: can you throw the blue cup to me
  style: human
  possible: false
  lacks: throw
- say: I want the silver cup on the dining table
  style: human
  possible: false
  lacks: silver
- say: first go to the dining table then wipe it
  style: human
  possible: false
  lacks: wipe
- say: grab the napkins and put them on the dining table
  style: human
  possible: false
  lacks: napkin
- say: move the green cup onto the shelf
  style: human
  possible: false
  lacks: shelf
- say: fill the yellow cup with coffee
  style: human
  possible: false
  lacks:
  - fill
  - coffee
- say: robot, stack the cups on the sofa
  style: human
  possible: false
  lacks:
  - stack
  - sofa
