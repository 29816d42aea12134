# Written blind on 2026-12-24 from the kitchen scene file and this format only (no parser, lexicon or tests seen).
# Styles: transcribed speech (fillers, restarts, self-corrections, run-ons), typed chat (typos, txt-speak, caps),
# RoboCup@Home GPSR-style paraphrases, result descriptions, plain template imperatives, and impossible requests.
# The 17 commands that the held-out split (heldout.yaml) also holds, word for word, were taken out.
commands:
  - say: "uhh grab the purple mug no wait the orange one"
    style: human
    possible: false
    lacks: ["orange", "purple"]
  - say: "take out the trash"
    style: human
    possible: false
    lacks: ["trash"]
  - say: "put the plates on the dining table"
    style: template
    possible: false
    lacks: ["plate"]
  - say: "take the yellow cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "throw the red cup to me"
    style: human
    possible: false
    lacks: ["throw", "me", "person"]
  - say: "the green mug should be on the tray and the tray should be on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "move the blue cup onto the tray and the tray onto the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "hey max, put the blue mug on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "place the green cup at the corner of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put the green cup on the tray... gently, it's my favourite"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "stack the cups on top of each other"
    style: human
    possible: false
    lacks: ["stack"]
  - say: "i think the green cup is on the kitchen table, can you check"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "is the yellow cup still on the kitchen table? have a look"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "grab the orange mug"
    style: human
    possible: false
    lacks: ["orange"]
  - say: "move the green mug to the other table... the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "it would be nice to have the green and yellow mugs on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "uh pick up the uh the the yellow cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "bring the green cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "move the red cup to the tray and the tray to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the red cup in the fridge"
    style: human
    possible: false
    lacks: ["fridge"]
  - say: "put the red cup and the green cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "RED CUP TO THE DINING TABLE NOW"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "move the red cup to the kitchen counter"
    style: human
    possible: false
    lacks: ["counter"]
  - say: "hand me the yellow cup"
    style: human
    possible: false
    lacks: ["person", "me", "you"]
  - say: "I need the blue and the yellow cups on the other table, thanks"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the blue cup on the dining table at the far end"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put a cup at each place on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the green cup on the tray, er, i mean on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "pls move the bowl to the dining table"
    style: human
    possible: false
    lacks: ["bowl"]
  - say: "carry the green mug to the dining table but dont put it down, just hold it"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
      - at: destination-table
  - say: "mov the red cup to the dining tbale"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the cups on the dining table, all of them"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "take the red—sorry, the yellow mug to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "mve the gren mug onto teh tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "pick up the blue cup and then go to the dining table"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
      - at: destination-table
  - say: "carry the tray to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "locate the red cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "so um basically like the tray needs to end up on the dining table you know with the blue cup on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "um where did the green cup go"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "take every cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "could u find the green mug for me"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "the cups belong on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the green mug on the table in the hallway"
    style: human
    possible: false
    lacks: ["hallway"]
  - say: "gimme the grean cup pls"
    style: human
    possible: false
    lacks: ["me", "person", "you"]
  - say: "move the yellow one, correction, the red one to the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "wash the green mug in the sink"
    style: human
    possible: false
    lacks: ["wash", "sink"]
  - say: "yo buddy grab that blue mug and drop it off on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "do you see the blue mug anywhere"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "hey robbie can you pick up the tray"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "move the third table next to the window"
    style: human
    possible: false
    lacks: ["third", "window"]
  - say: "put the red cup, no, the silver cup on the tray"
    style: human
    possible: false
    lacks: ["silver"]
  - say: "we're having three people over so could you put three of the mugs out on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "look around for the yellow mug on the kitchen table"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "hey, can you find the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "ok robot listen put the red cup on the tray then put the blue cup on the tray then take the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "i'd like you to locate the green cup and then place it on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "find the green cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "Go to the dining table, then go to the kitchen table and find the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
      - at: source-table
  - say: "can you set the table with the red, blue and green cups"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "now the tray onto the dining table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "i was thinking, maybe, um, you could move two of the cups, like, the red and the green, to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put the blue mug on the other table pls"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put all 4 cups on the tray"
    style: human
    possible: false
    lacks: ["three", "3", "four", "4", "fit", "capacity", "room", "space"]
  - say: "hold the tray"
    style: template
    possible: true
    expect:
      - holding: {type: tray}
  - say: "so then uh then take the red cup to the the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "carry the trya to the othr table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "go to the kitchen table and pick up the red cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "take the blue mug to one of the places on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "i want the tray over on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "set thr table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "I'd appreciate it if the red mug ended up on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "could you put the blue cup in the middle of the other table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Go to the kitchen table, grasp the blue mug, and place it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "pick up th bkue mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "ok next, blue cup onto the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "can you please take the red cup to the other table, thank you so much"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "bring me the red cup"
    style: human
    possible: false
    lacks: ["person", "me", "you"]
  - say: "take the red cup to the dining table. with the tray if you want"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "grasp the blue cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "Look for the green mug at the kitchen table, then put it on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - perceived: {type: cup, color: green}
  - say: "robot: move green cup to dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "yellow mug on tray pls"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "fetch the blue mug from the kitchen table and set it down at the corner of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "pick up the yellow cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "WHERE IS THE RED MUG"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "move the red cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "ok so um what i need you to do robot is go over to the kitchen table grab the red mug and the green mug put them both on the tray and then take the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "drive to the dining table"
    style: template
    possible: true
    expect:
      - at: destination-table
  - say: "can u put the blu cup on the dinning table plz"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "set two places with the red and yellow mugs"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "everything on the kitchen table to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "take the tray over to the dining table, empty"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "bring the blue cup to the dining table, scratch that, the green cup"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "open the window"
    style: human
    possible: false
    lacks: ["window", "open"]
  - say: "move red cup to dining table k thx"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "um could you pour some water into the blue mug"
    style: human
    possible: false
    lacks: ["pour", "water"]
  - say: "take the grene cup to the dinning table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Get the yellow mug from the source table and put it on the destination table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "fill the tray with sandwiches"
    style: human
    possible: false
    lacks: ["sandwich", "food"]
  - say: "grab the grren cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "take the sixth mug"
    style: human
    possible: false
    lacks: ["sixth", "six"]
  - say: "get the red mug onto the dining tabel asap"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "wake up the kids and tell them dinner is ready"
    style: human
    possible: false
    lacks: ["kid", "person", "people", "tell", "speak"]
  - say: "grab the blue mug, the one on the kitchen table"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "put the red cup in the dishwasher"
    style: template
    possible: false
    lacks: ["dishwasher"]
  - say: "move cups 2 dining table w/ tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "take the blue mug to the dining table and then bring me the tray"
    style: human
    possible: false
    lacks: ["me", "person", "you"]
  - say: "pick up the yellow cup and hold it"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "take the yellow mug across to the dining table, the one over there"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "go to the source table find the red mug and place it on the destination table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "tray -> other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "transport the blue cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "take the tray to the dining table and then put the green cup on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "set the table for four"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "moove the redd mug to the dinning tabel"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "i'd like the red and green mugs over on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "carry the tray with two mugs on it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "put the red cup on the chair"
    style: human
    possible: false
    lacks: ["chair"]
  - say: "let me rephrase, put both the blue and the yellow cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "red cup. dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "can u climb up on the table and look around"
    style: human
    possible: false
    lacks: ["climb"]
  - say: "set teh table for 4 ppl"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "pick the red cup up off the kitchen table"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "carry five mugs over to the other table"
    style: human
    possible: false
    lacks: ["five", "5"]
  - say: "put the pink cup on the dining table next to the red one"
    style: human
    possible: false
    lacks: ["pink"]
  - say: "put the green cup on the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "buddy, tray, dining table, go"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "green cup other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "robot, go to the dining table and wait there"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "get the salt"
    style: template
    possible: false
    lacks: ["salt"]
  - say: "go to the dining table"
    style: template
    possible: true
    expect:
      - at: destination-table
  - say: "check where the tray is then bring it to the dining table"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "go to the dining table and look for the... no wait the cups are on the kitchen table, go there and find the blue one"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "the yellow mug goes on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "hey robot fetch the second tray"
    style: human
    possible: false
    lacks: ["second", "another", "one tray", "only one"]
  - say: "after you put the red cup on the dining table go back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - at: source-table
  - say: "put the yellow cup on the corner of the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "go to tge dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "could you possibly, if it's not too much trouble, bring the yellow cup over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "pick up the green no no the red cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "go to the dining table and then back to the kitchen table"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "buddy go over to the dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "take the tray to the living room"
    style: human
    possible: false
    lacks: ["living room", "living"]
  - say: "take the blue mug to the dining table and uh, actually no, take the green one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "grab the tray and drive it over to the dining table and set it down"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "heat up the blue mug in the microwave"
    style: human
    possible: false
    lacks: ["microwave", "heat"]
  - say: "hold the red mug for a sec"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "hey buddy can you wash up the mugs after dinner"
    style: human
    possible: false
    lacks: ["wash"]
  - say: "i need you to go and look at the cups on the kitchen table"
    style: human
    possible: true
    expect:
      - perceived: {type: cup}
  - say: "pls pls pls set the table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "i want the yellow cup sitting on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "put the red cup at the end of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "move all the cups onto the dining table one by one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "set the table for two"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "hey robot whats up, so um, could you, like, move the blue cup over there to the dining table, that'd be great"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "whre is the blue cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "grab the green cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "carry the yellow mug over to the other table and then come back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - at: source-table
  - say: "alright so the plan is you grab the yellow cup you drive it over to the dining table you set it down and then you come back"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - at: source-table
  - say: "feed the cat"
    style: human
    possible: false
    lacks: ["cat"]
  - say: "Navigate to the source table, pick up the yellow cup, navigate to the destination table and put it down"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "why is the red cup still on the kitchen table? put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "so what i want is um all the cups on the tray except the yellow one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup}, place: tray, count: 3}
  - say: "go look at the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "set the table for six"
    style: human
    possible: false
    lacks: ["six", "6"]
  - say: "Find the red cup in the kitchen and deliver it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "grab the green one, the green cup i mean"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "make the dining table ready for four"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "give the blue mug to grandma"
    style: human
    possible: false
    lacks: ["grandma", "person"]
  - say: "move the red cup to the side of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the black mug on the tray"
    style: human
    possible: false
    lacks: ["black"]
  - say: "plz tkae the blue cup to teh dinign table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "bring the red cup over to the dining table. oh and the yellow one as well"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "go upstairs and get the yellow mug"
    style: human
    possible: false
    lacks: ["upstairs", "stairs"]
  - say: "TAKE ALL THE MUGS TO THE OTHER TABLE PLEASE"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "UM CAN YOU MAKE COFFEE"
    style: human
    possible: false
    lacks: ["coffee", "make"]
  - say: "grab teh tray"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "move the yellow cup to the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "grab the mug thats red"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "look for the blue cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "dinner's at the other table tonight so the mugs need to be over there"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the green cup on the shelf"
    style: template
    possible: false
    lacks: ["shelf"]
  - say: "move two cups to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "thx, now move the green cup to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "uh the blue mug should go to the dining table, and, uh, the red one to the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "move everything over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the red cup on the dining table and pour milk in it"
    style: human
    possible: false
    lacks: ["pour", "milk"]
  - say: "look for the tray"
    style: template
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "so like i need the red cup on the dining table and uh the blue one too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "just move one mug over to the dining table, doesnt matter which"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table}
  - say: "put the red mug at the end of the other table and the blue mug at the other end"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "u can set the table now"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "uh robot um the tray can you like grab it"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "OK GO TO THE DINING TABLE"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "grab the remote"
    style: human
    possible: false
    lacks: ["remote"]
  - say: "bring the blue mug to the guest"
    style: human
    possible: false
    lacks: ["guest", "person"]
  - say: "pls move yelow mug 2 other table thx"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "move the red mug to the dining table and the green mug to the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "can you set the table for 4 w/ the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "where's the white cup"
    style: human
    possible: false
    lacks: ["white"]
  - say: "take the yellow mug to mom in the living room"
    style: human
    possible: false
    lacks: ["mom", "person", "living room"]
  - say: "put 3 mugs on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
  - say: "can you make it so the green cup is on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "hey hey robot, the red cup, take it, dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the cups in the cupboard"
    style: template
    possible: false
    lacks: ["cupboard"]
  - say: "move the mugs except the blue one to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "load the red and yellow mugs onto the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "SET UP THE DINING TABLE FOR 2"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "move the red cup to the end of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "pick up the tray"
    style: template
    possible: true
    expect:
      - holding: {type: tray}
  - say: "put the green cup on the tray no sorry the yellow cup"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "carry the blue cup and the yellow cup to the dining table on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "man i'm tired, can you just set the table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "place the blue cup in the middle of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "uh pick up the red and the blue mug at the same time, one in each hand"
    style: human
    possible: false
    lacks: ["hand", "arm", "gripper", "two", "both"]
  - say: "mugs. dining table. now please."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "find the tray and put the green mug on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "the red mug is mine so put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the knife and fork next to the cups"
    style: human
    possible: false
    lacks: ["knife", "fork", "cutlery"]
  - say: "set the table for three people"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "pls put red mug on tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "this is kind of a mess, can you carry the tray over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the red and blue cups on the tray, carry them over to the dining table and then put the cups on the table itself"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "move the cups to the dining table two at a time on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "find the yelow cup pls"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "perceive the yellow cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "cup red dining table pls"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Navigate to the kitchen table, locate the green cup and deliver it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "pik up the grean mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "PUT THE TRAY ON THE OTHER TABLE"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "can you can you pick up the blue cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "PICK UP THE GREEN CUP PLEASE"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "put the yellow cup on the coffee table"
    style: human
    possible: false
    lacks: ["coffee table"]
  - say: "u there? grab the yellow mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "go to the kitchen table, sorry, the dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "get the bottle of water from the fridge"
    style: human
    possible: false
    lacks: ["bottle", "fridge", "water"]
  - say: "put tray on dining tbl"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "load up the tray with as many mugs as it holds and take it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the yellow mug and the blue mug on the dining table and leave the others"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: source-table}
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "ok so first put the green mug on the tray and then uh carry the tray over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "wheres the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "take two cups to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "take the green mug, or rather the yellow one, to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "take a look at the yellow mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "only the red cup goes to the dining table, leave the rest where they are"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup}, place: source-table, count: 3}
  - say: "move the red cup, the green cup and the blue cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "navigate to the destination table"
    style: template
    possible: true
    expect:
      - at: destination-table
  - say: "place the red cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "get the dining table ready with two mugs"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "put the blue cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "yelow cup to dinig table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "set the table with plates and glasses"
    style: human
    possible: false
    lacks: ["plate", "glass"]
  - say: "wipe down the dining table"
    style: human
    possible: false
    lacks: ["wipe"]
  - say: "fill the tray with cups"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
  - say: "can you clear the mugs off the kitchen table onto the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "robot where's the yellow mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "where's the red cup at"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "put the red cup on the dining table on the left side"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "bring the tray to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "first the red one then the blue one then the green one all to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Locate the tray on the kitchen table and take it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "stick the yellow and red mugs on the tray and wheel it over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "open the drawer and get a spoon"
    style: human
    possible: false
    lacks: ["drawer", "open", "spoon"]
  - say: "put the yellow cup onto the tray and then pick up the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - holding: {type: tray}
  - say: "the blue cup is in the wrong spot, it should be on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "could you set the dining table with the cups please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "look for the red cup and then put it on the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "set the table for 8 ppl"
    style: human
    possible: false
    lacks: ["eight", "8"]
  - say: "Move the blue cup to the dining table, then the yellow cup to the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "put a mug on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray}
  - say: "put teh yelllow cup on teh tary"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "move the yellow cup to the dining table, carefully"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the red cup on the tray, oops, meant the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "the dining table needs all four mugs on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "i'm setting up for dinner and i'd like the cups on the dining table please, all four"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "move the blue mug to the tray hang on make that the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the the yellow cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "oh these mugs are cute, put the blue one on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Jarvis could you move the yellow mug to the dining table and the red one to the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "bring the glass to the dining table"
    style: human
    possible: false
    lacks: ["glass"]
  - say: "so the tray, yeah, it should go to the dining table, with the red cup on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "use the tray to bring three cups to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
      - on: {object: {type: tray}, place: destination-table}
  - say: "I want to see the kitchen table with nothing but the tray on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: source-table}
  - say: "grab a napkin and put it under the blue mug"
    style: human
    possible: false
    lacks: ["napkin"]
  - say: "hmm the dining table looks kind of empty, could you put the green and the blue mugs there and uh maybe the tray too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the red, no wait, the blue cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "dining table, blue mug, pls"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "set the table for 2 ppl thx"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "check the kitchen table for the blue cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "put the green cup on the side of the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "set the table but not with the yellow cup"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "lok for the red mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "can you spot the green cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "move the green cup to the dining table but keep the blue one here on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
