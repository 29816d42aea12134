# Commands to a home robot in the kitchen scene: the HELD-OUT split. Written blind on 2026-12-24 by someone
# who had read only the kitchen scene file and the format below (no grammar, lexicon, tests, docs or other
# command sets), before that day's reader work; nobody improving the reader has read it. The 20 of its 317
# commands that the development splits (dev.yaml, dev-2.yaml, dev-3.yaml) also hold, word for word, were
# taken out, so what is left is only what the reader was not developed on.
# Format: as benchmarks/commands/dev.yaml says (say, style, possible, expect | lacks).
commands:
  - say: "um can you uh take the red cup over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "okay so, the blue mug, put it on the other table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "could you bring me the red cup"
    style: human
    possible: false
    lacks: [person, me, you]
  - say: "put the green cup on the uh the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "go get the yellow one no wait the blue one and put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "i'd like the yellow mug over on the other table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the purple cup on the dining table"
    style: human
    possible: false
    lacks: [purple]
  - say: "Would you mind moving the green mug onto the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "where's the yellow cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "turn around, drive to the kitchen table, pick up the red mug, then head to the dining table and put it down"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "so I need you to like set the table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "pour some water into the red mug"
    style: human
    possible: false
    lacks: [water, pour]
  - say: "go to the kitchen table"
    style: template
    possible: true
    expect:
      - at: source-table
  - say: "can u find the blu cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "first go to the kitchen table then grab the tray"
    style: human
    possible: true
    expect:
      - at: source-table
      - holding: {type: tray}
  - say: "put the red and the green cup on the tray and bring the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "where's the black mug"
    style: human
    possible: false
    lacks: [black]
  - say: "take two cups to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "put the red cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "pls put teh yellow cup on dinning table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "i spilled something on the kitchen table, can you move the cups to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "give me the blue mug"
    style: human
    possible: false
    lacks: [person, me, you]
  - say: "mv red cup 2 other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "grab green mug thx"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "red cup -> dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put a plate at each place on the dining table"
    style: human
    possible: false
    lacks: [plate, plates]
  - say: "Walk over to the table with the cups on it. Pick up the blue cup. Carry it to the other table and set it down at the near end."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "pick up the yellow mug and hold it"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "head over to the other table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "move the white cup to the other table"
    style: human
    possible: false
    lacks: [white]
  - say: "drive over to the dining table and wait there"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "move the blue cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "use the tray to take three cups to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "The kitchen table's a mess, could you clear the cups off it onto the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "grab the green cup and bring it to me"
    style: human
    possible: false
    lacks: [person, me, you]
  - say: "go to the kitchen table and look for the green cup"
    style: human
    possible: true
    expect:
      - at: source-table
      - perceived: {type: cup, color: green}
  - say: "I want all four mugs on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "could you bring the tray over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "open the fridge and get the milk"
    style: human
    possible: false
    lacks: [fridge, milk, open]
  - say: "bring the blue cup to the dining table, would you?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "the green one should be on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "wash the cups"
    style: human
    possible: false
    lacks: [wash, washing]
  - say: "put the yellow cup in the middle of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "place the red mug at the end of the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "can you put the blue cup near the corner of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "stack the mugs on top of each other"
    style: human
    possible: false
    lacks: [stack, stacking]
  - say: "set the green cup down on the far side of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "look for the yellow mug"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "move the tray to the middle of the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: source-table}
  - say: "take the red cup, then the blue cup, to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "make me a cup of tea"
    style: human
    possible: false
    lacks: [tea, make, cook]
  - say: "red and yellow to the other table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "move every cup except the green one to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "leave the blue mug where it is and take the others to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: source-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "bring the tray to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "wipe down the kitchen table"
    style: human
    possible: false
    lacks: [wipe, wiping, clean]
  - say: "see the green mug? take it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "pick up the red cup. put it on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "grab the blue and yellow cups, put them on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "find the grey cup"
    style: human
    possible: false
    lacks: [grey, gray]
  - say: "find the tray and put the red cup on it"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "set the table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "find the yellow mug and bring it to the other table"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "get the green cup, no sorry, the yellow one, onto the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "climb onto the dining table"
    style: human
    possible: false
    lacks: [climb, climbing]
  - say: "put the red, sorry, the blue mug on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "ok so the yellow cup... actually take the tray too, put the yellow cup on the tray and bring both to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "can you get the cups ready on the dining table for dinner"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "tell grandma dinner is ready"
    style: human
    possible: false
    lacks: [grandma, person, tell, speak]
  - say: "we've got four people coming, put a cup at each place on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "lay the table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "take the coloured mugs over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "turn on the lights"
    style: human
    possible: false
    lacks: [light, lights, switch]
  - say: "move the yellow cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "fetch the red mug to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Fetch the tray and carry it to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "could you take the tray across to the dining table with the green and red mugs on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "close the door behind you"
    style: human
    possible: false
    lacks: [door]
  - say: "load the tray with the blue cup and the yellow cup"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "carry the tray to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "load up the tray with three mugs"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
  - say: "i need a cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "move the fifth cup to the dining table"
    style: human
    possible: false
    lacks: [fifth, five, "5"]
  - say: "any cup will do, just put one on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "put whichever cup is closest to you on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "move the cups that are on the kitchen table to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "set the table for six people"
    style: human
    possible: false
    lacks: [six, "6"]
  - say: "go look at the cups on the kitchen table"
    style: human
    possible: true
    expect:
      - at: source-table
      - perceived: {type: cup}
  - say: "have a look at the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "is the blue cup on the kitchen table? check for me"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "put the mugs in the dishwasher"
    style: human
    possible: false
    lacks: [dishwasher]
  - say: "where did the red cup go"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "can you see the yellow cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "spot the blue mug for me"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "rinse the red cup in the sink"
    style: human
    possible: false
    lacks: [sink, rinse, wash]
  - say: "search the kitchen table for the red cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "Please go over to the dining table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "move all cups to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "robot, come to the kitchen table"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "bring five mugs over to the dining table"
    style: human
    possible: false
    lacks: [five, "5"]
  - say: "drive to the dining table then come back to the kitchen table"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "take the red cup to the dining table and then go back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - at: source-table
  - say: "pick up the blue cup and carry it to the dining table but don't put it down"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
      - at: destination-table
  - say: "put the second red cup on the tray"
    style: human
    possible: false
    lacks: [second, another]
  - say: "take the green cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "grab the yellow cup and go to the other table"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
      - at: destination-table
  - say: "pick up the red cup, then put the cup you're holding on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the red cup on the dining table and the blue cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "take the cups to the third table"
    style: human
    possible: false
    lacks: [third]
  - say: "green to the tray, yellow to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "move the tray to the dining table first then put the red cup on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "take the tray to the dining table and then bring each cup over and put it at its place"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the yellow mug on the kitchen counter"
    style: human
    possible: false
    lacks: [counter]
  - say: "Could you take the mugs across to the other table, please? Use the tray if it helps."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "I'd love it if the yellow and green mugs were on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "it would be great to have the red cup over on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "carry the red cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the tray on the shelf"
    style: human
    possible: false
    lacks: [shelf]
  - say: "the blue mug needs to go to the dining room table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "can you move the red cup from the kitchen table to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "take the green mug off the kitchen table and put it on the other one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put the blue cup in the cupboard"
    style: human
    possible: false
    lacks: [cupboard]
  - say: "set table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "look for the green cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "grab tray"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "hmm, let's see... put the yellow cup on the tray. and the red. and then the whole thing over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "take the blue cup over to the dining table and uh come back for the green one and take that over too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "please move the red mug then the green mug then the blue mug to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "move 3 cups onto the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "take the mugs to the coffee table"
    style: human
    possible: false
    lacks: [coffee table]
  - say: "just the two cups please, the red and the yellow, to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put both the blue and green cups on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "get a couple of mugs over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "put the napkins next to the cups"
    style: human
    possible: false
    lacks: [napkin, napkins]
  - say: "carry the blue cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put a mug at every place on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "there are four places on the dining table, fill them with the cups"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the red cup at the first place on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "heat up the green mug in the microwave"
    style: human
    possible: false
    lacks: [microwave, heat]
  - say: "put the blue mug on the other side of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "go to the source table"
    style: template
    possible: true
    expect:
      - at: source-table
  - say: "the tray, put it at the end of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "can you carry the tray over to the dining table with the red cup on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "fill the mugs with juice"
    style: human
    possible: false
    lacks: [juice, fill]
  - say: "please put the yellow cup onto the tray and then pick up the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - holding: {type: tray}
  - say: "im thirsty can you put a cup on the dining table for me"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "My tea's going to be served at the dining table, so could you move the green mug there"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "take the yellow cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "give the red cup to my son"
    style: human
    possible: false
    lacks: [son, person]
  - say: "we're eating in the dining room tonight, take the cups to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "when you get a chance, move the blue cup to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "whenever ur free pls take the tray to the dining tbl"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "hey can u get me a mug of coffee"
    style: human
    possible: false
    lacks: [coffee, me]
  - say: "could you possibly pop the red mug on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "bring the red cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "would you be so kind as to carry the yellow mug over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "right, I need the cups moved over to the other table, cheers"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "ask Anna if she wants the blue cup"
    style: human
    possible: false
    lacks: [Anna, person, ask]
  - say: "Shift the green mug to the dining table, ta"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "pick the red one up"
    style: human
    possible: true
    expect:
      - holding: {color: red}
  - say: "bring the green mug to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "pick up the mug, the blue one"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "throw the red mug in the bin"
    style: human
    possible: false
    lacks: [bin, trash, throw]
  - say: "grab a cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup}
  - say: "pick up a mug, doesn't matter which"
    style: human
    possible: true
    expect:
      - holding: {type: cup}
  - say: "pick up the tray and put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the flowers in the middle of the dining table"
    style: human
    possible: false
    lacks: [flower, flowers, vase]
  - say: "put the tray on the other table and then put the green cup next to it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "look for the cups"
    style: human
    possible: true
    expect:
      - perceived: {type: cup}
  - say: "find the red cup and the blue cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
      - perceived: {type: cup, color: blue}
  - say: "sing me a song while you set the table"
    style: human
    possible: false
    lacks: [sing, song, singing]
  - say: "look around for the yellow mug then pick it up"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
      - holding: {type: cup, color: yellow}
  - say: "put the blue cup on the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Go to the kitchen table, find the green mug, pick it up, drive to the dining table, and put it down at one of the places."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Walk to the kitchen table. Pick up the tray. Walk to the dining table. Put the tray down."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "put all four cups on the tray at once and carry it over"
    style: human
    possible: false
    lacks: [three, "3", capacity, fit, room, space]
  - say: "approach the kitchen table and pick up the blue mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "Head to the dining table, wait, first grab the yellow mug from the kitchen table, then head to the dining table and set it down"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "take the green cup to the dining table. actually no, put it back on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "place the red cup on the end of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "pick up the red cup and the blue cup at the same time, one in each hand"
    style: human
    possible: false
    lacks: [hand, hands, arm, arms, gripper]
  - say: "move the red mug to the dining table and then move it back"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "take the tray over to the dining table, then bring it back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: source-table}
  - say: "put the tray with 2 cups on it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "take the teapot to the dining table"
    style: human
    possible: false
    lacks: [teapot]
  - say: "red yellow green on tray pls"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "place the green cup in the middle of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "tray to dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "all cups on the other table asap"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the sugar bowl on the tray"
    style: human
    possible: false
    lacks: [sugar, bowl]
  - say: "cn u mve the blue mug 2 the dinin table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "plz pick up teh tray"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "put the blue cup on the corner of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "wheres the grean cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "go 2 the dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "put yelow cup on tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "tkae the red cup to the other tabel"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the cup on the windowsill"
    style: human
    possible: false
    lacks: [windowsill, window]
  - say: "put the yellow cup on the side of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Can you put the mugs on the dining-table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Please lay out the cups on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "set the table for 4 ppl"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the red mug on the sofa"
    style: human
    possible: false
    lacks: [sofa, couch]
  - say: "Robot! Red mug. Dining table. Now."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "the blue cup. on the tray. thanks"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "I'd like you to put the yellow mug on the other table and then the green one on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "bring the eight cups to the dining table"
    style: human
    possible: false
    lacks: [eight, "8"]
  - say: "so basically what I want is for the tray to end up on the dining table with the red and blue mugs on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "can you move the cups to the dining table, and if you can, use the tray so you don't drive back and forth so much"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "grab the serving tray"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "put the keys on the tray"
    style: human
    possible: false
    lacks: [keys, key]
  - say: "take the mug that's yellow to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "move the cup coloured green to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "the colour of the cup i want is red, put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "open the drawer and take out a spoon"
    style: human
    possible: false
    lacks: [drawer, open, spoon]
  - say: "could you help me set the table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "move three cups to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "Before dinner, could you set the dining table with the four mugs?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "first the red cup then the green cup, both to the dining table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "hand the green cup to the guest at the dining table"
    style: human
    possible: false
    lacks: [guest, person]
  - say: "take the mugs to the dining table two at a time on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put two cups on the tray and carry them over to the dining table, then come back for the other two"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "cook dinner"
    style: human
    possible: false
    lacks: [cook, cooking]
  - say: "move the red cup and the blue cup to the dining table, but leave the others on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: source-table}
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "put the green mug on the tray and leave it on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: source-table}
  - say: "dry the cups with a towel"
    style: human
    possible: false
    lacks: [towel, dry]
  - say: "drive to the kitchen table and pick up whatever cup you see first"
    style: human
    possible: true
    expect:
      - holding: {type: cup}
  - say: "look at the red cup, then the green one"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
      - perceived: {type: cup, color: green}
  - say: "set the table with the red plates"
    style: human
    possible: false
    lacks: [plate, plates]
  - say: "You see the tray on the kitchen table? Put the blue cup on it."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "the yellow mug should go on the tray, and the tray should go on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "put a cup on the sixth place at the dining table"
    style: human
    possible: false
    lacks: [sixth, six, "6"]
  - say: "can you move the green mug, it's on the kitchen table, to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "take the cup next to the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "where's the green glass"
    style: human
    possible: false
    lacks: [glass]
  - say: "I think the red cup is on the kitchen table, could you check"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "could you find out where the tray is"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "mv purple mug 2 dining tbl"
    style: human
    possible: false
    lacks: [purple]
  - say: "put the red cup on the dining table, then the green cup on the dining table, then the blue cup on the dining table, then the yellow cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "perceive the blue cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "move the blue and the yellow mugs onto the tray then take the tray over to the dining table and leave it there"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "um could you like bring me the yellow one"
    style: human
    possible: false
    lacks: [person, me, you]
  - say: "Ok robot. First, go to the kitchen table. Second, pick up the green mug. Third, put it on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "pick up the red cup, wait no, pick up the tray"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "put the red cup on the tray and then give the tray to me"
    style: human
    possible: false
    lacks: [person, me, you]
  - say: "move the yellow cup er I mean the green cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "locate the tray"
    style: template
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "take the blue... the blue mug, yeah, take it to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "walk to the fridge"
    style: human
    possible: false
    lacks: [fridge]
  - say: "put the the red cup on on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "can you- could you move the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the jug of milk on the dining table"
    style: human
    possible: false
    lacks: [jug, milk]
  - say: "move the tray to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "uh the green one goes uh on the dining table yeah"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "bring the red and green mugs over to the dining table and put the yellow one on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "put the mugs away in the cabinet"
    style: human
    possible: false
    lacks: [cabinet]
  - say: "put three mugs on the tray and take it across to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
      - on: {object: {type: tray}, place: destination-table}
  - say: "make sure the red cup ends up on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "go upstairs and get my phone"
    style: human
    possible: false
    lacks: [upstairs, stairs, phone]
  - say: "set the table with the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "I want to see the blue cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "get the green cup onto the dining table without using the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "pour the water out of the blue cup"
    style: human
    possible: false
    lacks: [pour, water]
  - say: "mugs → dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Could you take the yellow mug across to the dining table and then come back to the kitchen table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - at: source-table
  - say: "move the red cup and the blue cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the salt and pepper on the dining table"
    style: human
    possible: false
    lacks: [salt, pepper]
  - say: "go over to the kitchen table and look at the yellow mug"
    style: human
    possible: true
    expect:
      - at: source-table
      - perceived: {type: cup, color: yellow}
  - say: "put two mugs on each side of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "cut the cake"
    style: human
    possible: false
    lacks: [cake, cut]
  - say: "put the red and the blue cup on the near side of the dining table and the other two on the far side"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "set the table but keep the tray on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: source-table}
  - say: "put the green cup on the tray and move the tray to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "let the cat out"
    style: human
    possible: false
    lacks: [cat, door]
  - say: "hey can you set the table real quick"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "robot set the table for dinner there's four of us"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the cups upside down in the dish rack"
    style: human
    possible: false
    lacks: [rack, dish rack]
  - say: "yo put the yellow mug on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "dining table. blue cup. go."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "say hello to everyone"
    style: human
    possible: false
    lacks: [speak, say, talk, people, everyone]
  - say: "find the green cup, and once you've found it, put it on the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "grab the tray then drive to the dining table"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
      - at: destination-table
  - say: "take the cups to the kitchen sink"
    style: human
    possible: false
    lacks: [sink]
  - say: "Take the red mug and the tray to the other table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "move the cups to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "carry the tray over to the dining table, it's empty"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the tray in the oven"
    style: human
    possible: false
    lacks: [oven]
  - say: "what I need you to do is go over to the kitchen table and put the red cup and the green cup on the tray and then carry the whole tray over to the dining table and leave it there"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "so the guests are sitting at the dining table and I'd like you to give each of them one of the mugs from the kitchen table"
    style: human
    possible: false
    lacks: [guest, guests, person, people]
  - say: "Could you be a dear and move the blue mug and the yellow mug over to the dining table, one after the other, and then park yourself next to the kitchen table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - at: source-table
  - say: "bring a glass of water to the dining table"
    style: human
    possible: false
    lacks: [glass, water]
  - say: "pick up the blue mug"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "set the table using the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "set the table, one cup at a time"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the red cup on top of the blue cup"
    style: human
    possible: false
    lacks: [stack, stacking, top]
  - say: "could you put the yellow mug and the blue mug on the tray for me please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "move the blue colored mug onto the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
