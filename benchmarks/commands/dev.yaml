# Commands to a home robot in the kitchen scene, as different people would say them: the development
# split. Whoever improves the English reader may read this file and dev-2.yaml; benchmarks/commands/heldout.yaml
# is the held-out split nobody improving the reader reads (benchmarks/bench_language.py --commands reports on it).
#
# Each entry:
#   say:      the command, as said or typed (disfluencies, typos and missing punctuation are on purpose)
#   style:    human (as people really say it) or template (the plain "verb the X to the Y" style)
#   possible: whether this kitchen can do it (two tables, four cups red/green/blue/yellow, a tray, one arm)
#   expect:   (possible ones) what must hold when the robot is done, whatever the reading:
#     - on: {object: DESCRIPTION, place: PLACE, count: N|all}
#           N (default 1) of the described objects, exactly, stand on PLACE (directly or on what stands
#           there: a cup on the tray on the dining table is on both); count: all, every one of them
#     - at: FURNITURE           the robot's base ends near it
#     - holding: DESCRIPTION    the gripper holds such an object at the end
#     - perceived: DESCRIPTION  the robot looked at such an object during the run
#     (a YAML 1.1 reader such as PyYAML reads the bare key on as true: the benchmark reads it as on)
#     DESCRIPTION: {type: cup|tray, color: red|green|blue|yellow}, any key may be left out ({} = anything)
#     PLACE: source-table (the kitchen table), destination-table (the dining table, the other table), tray
#   lacks:    (impossible ones) what the kitchen lacks, one word or a list of alternatives; a refusal
#             "names the missing thing" when its message contains one of them
commands:
  # -- template style, possible --------------------------------------------------------------------
  - say: "move the red cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the blue cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "pick up the green cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "go to the dining table"
    style: template
    possible: true
    expect:
      - at: destination-table
  - say: "find the yellow cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "bring the tray to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "carry the green cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "take the yellow cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the red cup on the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "grasp the blue cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "set the table for two"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "move the cups to the dining table using the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "place the yellow cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "transport the blue cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}

  # -- human style, possible ------------------------------------------------------------------------
  - say: "robot, put the green mug on the dining table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "hey robot can you bring the red cup over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Could you please take the blue mug to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "I need the yellow cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "the red cup goes on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "uh put the um green cup on the uh dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "grab the blue cup and put it on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "go get the yellow mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "after you grab the red cup, put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "on the dining table, put the blue cup"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "take two of the cups to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "bring all the mugs to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "set the table for two using the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "put my red mug on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "pick up that green cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "put the small red cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "move the blue coffee mug to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the yellow cup at the end of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the green cup in the middle of the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "walk over to the dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "pick up the red cup and go to the dining table"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
      - at: destination-table
  - say: "find the blue mug and pick it up"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
      - holding: {type: cup, color: blue}
  - say: "go to the kitchen table, grab the yellow cup and put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "take the red cup to the dining table then come back"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - at: source-table
  - say: "pls move the grren cup to the dinning table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "can u grab the blue cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "lets put the yellow cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "would you mind carrying the tray over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the red and the blue cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "bring the cups over to the dining table on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "i'd like the green mug on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "look for the red cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "find the dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "leave the blue cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "drop the yellow mug off at the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "robot go grab the red cup and bring it to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put a cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "grab something from the kitchen table"
    style: human
    possible: true
    expect:
      - holding: {}
  - say: "once you have the green cup take it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put the blue cup on the tray and take the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "the dining table needs the red cup and the yellow cup"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "move all the cups except the red one to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
      - on: {object: {type: cup, color: red}, place: destination-table, count: 0}
  - say: "set the table for 3"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}

  # -- template style, impossible -------------------------------------------------------------------
  - say: "bring the knife to the dining table"
    style: template
    possible: false
    lacks: [knife, knives]
  - say: "put the red cup in the fridge"
    style: template
    possible: false
    lacks: fridge
  - say: "pick up the purple cup"
    style: template
    possible: false
    lacks: purple
  - say: "open the drawer"
    style: template
    possible: false
    lacks: drawer
  - say: "go to the living room"
    style: template
    possible: false
    lacks: living room
  - say: "move the plate to the other table"
    style: template
    possible: false
    lacks: plate

  # -- human style, impossible ----------------------------------------------------------------------
  - say: "robot can you bring me a fork"
    style: human
    possible: false
    lacks: fork
  - say: "hey could you grab the orange mug for me"
    style: human
    possible: false
    lacks: orange
  - say: "put the blue cup in the sink please"
    style: human
    possible: false
    lacks: sink
  - say: "uh take the green cup to the uh bedroom"
    style: human
    possible: false
    lacks: bedroom
  - say: "give the red cup to john"
    style: human
    possible: false
    lacks: [john, person, nobody]
  - say: "I need the bowl on the dining table"
    style: human
    possible: false
    lacks: bowl
  - say: "the spoon goes on the other table"
    style: human
    possible: false
    lacks: spoon
  - say: "after you get the bottle put it on the tray"
    style: human
    possible: false
    lacks: bottle
  - say: "set the table for six"
    style: human
    possible: false
    lacks: [six, "6"]
  - say: "put the yellow mug on the chair"
    style: human
    possible: false
    lacks: chair
  - say: "go get the apple from the kitchen table"
    style: human
    possible: false
    lacks: apple
  - say: "could u put the cup in the cupboard"
    style: human
    possible: false
    lacks: cupboard
  - say: "bring all five cups to the dining table"
    style: human
    possible: false
    lacks: [five, "5"]
  - say: "pick up the green tray"
    style: human
    possible: false
    lacks: [green tray, green]
  - say: "take the red cup to the kitchen counter"
    style: human
    possible: false
    lacks: counter
  - say: "put the cups in the dishwasher"
    style: human
    possible: false
    lacks: dishwasher
  - say: "turn on the coffee machine"
    style: human
    possible: false
    lacks: [coffee machine, machine]
  - say: "hand the blue mug to grandma"
    style: human
    possible: false
    lacks: [grandma, person, nobody]
