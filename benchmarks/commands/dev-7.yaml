# Written blind on 2026-12-24 from the kitchen scene file and this format only (no parser, grammar, lexicon or tests read).
# Styles: situational human commands (laying the table, hosting, tidying, asking, teaching, correcting, long, goal-only,
# back-reference, indirect, questions, voice transcripts, typos, non-native, terse), template imperatives, impossible requests.
# Nobody improving the reader read it before its figure was taken (a held-out split at one stop; a development
# split since).
# The 38 commands that another split (dev*.yaml, heldout.yaml) also holds, word for word, were taken out.
commands:
  - say: "let me teach you how we do it here: you take a cup, you put it on the tray, and when the tray has three cups you carry it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "please you take the red cup and put on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "next step is easy: just put the red cup on the tray, nothing else"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "put the bread on the tray too"
    style: human
    possible: false
    lacks: ["bread", "food"]
  - say: "the dining table should be completely empty when you're done, everything back on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {}, place: source-table, count: all}
  - say: "stop, the green cup goes on the tray, not on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "vacuum under the dining table"
    style: human
    possible: false
    lacks: ["vacuum"]
  - say: "put all cups on the kitchen table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "look at the green cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "start setting the table, yellow cup first"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "fnd the yelow cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "put the green cup at the end of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "bring the blue cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "when you're done, every mug should be on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "can you go to the dining table?"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "take the blue cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "actually use the tray for the cups, don't carry them one by one. set the table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "pls set table 4 dinner"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "I want all four cups on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "could you check where the tray is"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "after the dinner you bring back the mugs on kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "put the cups up on the shelf"
    style: human
    possible: false
    lacks: ["shelf"]
  - say: "fold the napkins nicely"
    style: human
    possible: false
    lacks: ["napkin", "fold"]
  - say: "the tray goes in the middle of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "use the tray to move the red, green and yellow mugs to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "move the tray to the source table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: source-table}
  - say: "set the green cup on the corner of the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "mind picking up the tray?"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "I'd like the dining table to have the blue and the yellow mugs on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put five cups on the dining table"
    style: template
    possible: false
    lacks: ["five", "5", "four", "4"]
  - say: "after the meal: return every cup to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "put the red cup on the windowsill"
    style: human
    possible: false
    lacks: ["windowsill", "window"]
  - say: "could you first look for the tray, then load two cups onto it, any two, and bring it to the dining table"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "set the blue cup down on the kitchen table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "move whatever cups are on the dining table back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "make the table ready for eat, please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "right so the green mug goes uh back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "take the empty tray over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "throw away the broken cup"
    style: human
    possible: false
    lacks: ["broken", "throw"]
  - say: "set the table with knives and forks too"
    style: human
    possible: false
    lacks: ["knife", "knives", "fork", "cutlery"]
  - say: "do you think you could take the red cup back to the kitchen table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "wash the cups after dinner"
    style: human
    possible: false
    lacks: ["wash"]
  - say: "which table is the red cup on? go find it"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "take the yellow cup to the other table. when that one's done, take the red one the same way"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "would you be able to take two cups to the dining table, the red and the blue?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "go see if the yellow cup is on the kitchen table"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "put the red cup on the dining table, no wait, the blue one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "could you put the mugs in the dishwasher when we're done"
    style: human
    possible: false
    lacks: ["dishwasher"]
  - say: "put it put the blue cup on the tray yeah on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "open the door for the guests"
    style: human
    possible: false
    lacks: ["door", "open"]
  - say: "move the black mug to the kitchen table"
    style: template
    possible: false
    lacks: ["black"]
  - say: "go 2 kitchen tbl"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "no no, the kitchen table! take the red mug to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "so uh first the red cup then uh the green cup both to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "first put the green mug on the tray, then the blue mug, then carry the tray to the other table and leave it there, and after that go back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
      - at: source-table
  - say: "take the red cup over to the dining table and put it at the end of the table and then take the blue one and put it in the middle"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "you can search the blue cup?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "the tray should end up on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "grab the blue one"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "green mug on tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "is the tray still over there? check please"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "the kitchen table is getting crowded, move the red and green mugs to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "robot, the cups, all of them, to carry on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "blue mug over there, the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "give me the blue mug please"
    style: human
    possible: false
    lacks: ["person", "me", "you"]
  - say: "put the blue cup on the tray and the red cup on the dining table and then pick up the yellow cup and hold it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: red}, place: destination-table}
      - holding: {type: cup, color: yellow}
  - say: "grab the tray, put it on the dining table, then put the red mug next to it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "could you grab the blue mug?"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "if you don't mind, the yellow mug could go on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "sorry, I meant the other table, move the blue cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the yellow cup on the source table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "the guests are sitting down, is the blue mug on the dining table already? if not put it there"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "could you put out the cups on the dining table, we're eating soon"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "find the blue cup and once you have it take it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "no, pick up the blue one, not the green one"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "empty the cups into the sink"
    style: human
    possible: false
    lacks: ["sink", "empty"]
  - say: "make it so that the blue cup is on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "find the tray for me"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "put the orange cup on the tray"
    style: human
    possible: false
    lacks: ["orange"]
  - say: "move the white mug to the tray"
    style: template
    possible: false
    lacks: ["white"]
  - say: "put the red cup back on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "guests are coming at seven, make sure there's a cup at every place on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "take the tray"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "before the doorbell rings could you put three cups on the tray and carry it over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "ok so here's the plan for tonight, you go over to the kitchen table, find the four mugs, put three of them on the tray, take the tray over to the dining table, and then go back for the last mug"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "the red one goes on the dining table, and the other one, the yellow one, goes on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "um could you like move all the cups over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "is it possible for you to find the green cup?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "time to set the table robot"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put grn cup on tray pls"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "hold on, leave the yellow cup where it is and only take the red and blue ones to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "tell me where the red cup is"
    style: human
    possible: false
    lacks: ["tell", "speak", "talk", "say"]
  - say: "play some music while you set the table"
    style: human
    possible: false
    lacks: ["music", "play"]
  - say: "look around the kitchen table and find all the cups"
    style: human
    possible: true
    expect:
      - perceived: {type: cup}
  - say: "put the green cup on the tray and the blue one in the same place"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "go to table of kitchen and take the green mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "wipe the dining table before you set it"
    style: human
    possible: false
    lacks: ["wipe"]
  - say: "tidy up the toys on the floor"
    style: human
    possible: false
    lacks: ["toy"]
  - say: "hand the yellow mug to my son"
    style: human
    possible: false
    lacks: ["son", "person", "hand"]
  - say: "find yellow mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "I want that you put the blue cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "let's have the yellow cup in your gripper at the end"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "pick up the green mug and put that one on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "lay out the placemats first, then the cups"
    style: human
    possible: false
    lacks: ["placemat"]
  - say: "red+blue mugs on dining tbl pls"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "our friends will be here any minute, quickly get the cups over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "make us some tea"
    style: human
    possible: false
    lacks: ["tea", "cook"]
  - say: "oops, I said red but I meant yellow: yellow cup on the dining table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "to the kitchen table."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "uh bring me a cup of coffee"
    style: human
    possible: false
    lacks: ["coffee", "me", "person"]
  - say: "move the yellow cup and the green cup to the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "my hands are full, could you take the blue mug over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "I can't see the dining table from the hallway, go and make sure the green cup made it there, and if not take it over"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "hand-carry the green mug to the dining table, don't use the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "we have one guest coming so the dining table needs two cups, the red one and the yellow one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "red cup, dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "while you're at the kitchen table could you put the yellow cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "take the blue cup to the dining table, and then the remaining cups to the same table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "I can't see from here, is there a red cup on the kitchen table? have a look"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "can you get the dining table ready, a cup for everybody"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "first you put the red cup and the green cup on the tray, then you take the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "pull a chair up to the dining table"
    style: human
    possible: false
    lacks: ["chair"]
  - say: "leave the tray at the end of the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: source-table}
  - say: "lay the table for four please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the red cpu on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "first go to the kitchen table. then pick up the red cup. then drive to the dining table and put it down."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "grab the tray"
    style: template
    possible: true
    expect:
      - holding: {type: tray}
  - say: "end state: you next to the dining table, holding the red cup"
    style: human
    possible: true
    expect:
      - at: destination-table
      - holding: {type: cup, color: red}
  - say: "dining table, go"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "place the tray at the end of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "let the dog out"
    style: human
    possible: false
    lacks: ["dog", "door"]
  - say: "look for the yellow cup and when you see it, pick it up"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
      - holding: {type: cup, color: yellow}
  - say: "by the time I get back the dining table should be set"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "how about putting the green mug on the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "hey robot set the the table for four um using the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "search for the blue mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "perceive the red cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "go to the the kitchen table um and pick up the green mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "can you uh can you set the table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "it's just me tonight, one cup on the dining table is enough, the blue one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "we're missing a cup on the dining table, the green one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "hmm the tray is empty, maybe put the blue cup on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "grab the yellow cup and keep holding it until I say so"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "put the red cup on the dining table and then the other ones too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the bottle of water on the dining table"
    style: human
    possible: false
    lacks: ["bottle", "water"]
  - say: "turn on the lights over the dining table"
    style: human
    possible: false
    lacks: ["light", "switch", "turn on"]
  - say: "I need you to grab the yellow mug from the kitchen table, take it to the dining table, then come back for the tray and bring the tray to the dining table as well"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "put three cups on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
  - say: "carry the red cup over to the dining table and do the same for the rest"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "please to carry the tray at the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "go to the kitchen table, put the red, green and blue cups on the tray, carry the tray to the dining table, then go back and get the yellow cup and put it on the dining table too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "do we still have a blue cup somewhere? look for it"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "cn u take the tray to the dinig table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "set the table but use the tray, it's faster"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "serve the soup at the dining table"
    style: human
    possible: false
    lacks: ["soup", "serve", "food"]
  - say: "this is how we set the table here. each cup goes to the dining table, one at a time. start with red, then green, then blue, then yellow"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "okay robot um I need the tray on the dining table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "can u put the yellow one on the tray?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "get the fifth cup"
    style: human
    possible: false
    lacks: ["fifth", "five", "5", "four", "4"]
  - say: "put the red and blue cups on the same side of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put all four cups on the tray and carry it over in one go"
    style: human
    possible: false
    lacks: ["three", "3", "capacity", "four", "4"]
  - say: "bring the tray back to the kitchen table when you get a chance"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: source-table}
  - say: "nobody has a cup at the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "hey, come back to the kitchen table"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "goal: green cup on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "um put the uh red cup on the on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "would it be possible to set the table with the tray?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "pls put teh red cup on dinning table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "can you tidy up, all the mugs go back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "search for the red cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "could you please move all the mugs to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "carry two cups to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "take for me the tray in your hand"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "we're done eating, collect the cups on the tray and put it on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: source-table}
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "wait, don't leave the tray on the dining table, put it back on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: source-table}
  - say: "would you mind carrying the tray to the other table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "take the green mug back where it came from, the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "ask the guests what they'd like to drink"
    style: human
    possible: false
    lacks: ["ask", "guest", "person", "drink"]
  - say: "can you put the red cup on the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "hold the red and the blue cup at the same time, one in each hand"
    style: human
    possible: false
    lacks: ["hand", "gripper", "arm"]
  - say: "one more guest than I thought, add the green cup to the dining table as well"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put the green mug away in the cupboard"
    style: human
    possible: false
    lacks: ["cupboard"]
  - say: "stack the cups on top of each other to save space"
    style: human
    possible: false
    lacks: ["stack"]
  - say: "I'm on the sofa and can't see, can you spot the green mug from where you are"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "put the sixth mug on the tray"
    style: human
    possible: false
    lacks: ["sixth", "six", "four", "4"]
  - say: "fill the cups with water"
    style: human
    possible: false
    lacks: ["water", "fill"]
  - say: "call my wife and ask if she wants tea"
    style: human
    possible: false
    lacks: ["call", "phone", "wife", "person"]
  - say: "the dining table needs cups"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the yellow mug on the tray, then put that tray on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "the red mug belongs on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "tray. dining table. now."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "light the candles on the dining table"
    style: human
    possible: false
    lacks: ["candle", "light"]
  - say: "pick up teh tray"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "move the blue cup to the dining table, then do the same with the green one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "yellow on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "put the red and the blue mug on the dining table for my wife and me"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "watch how it's done: go to the kitchen table, look for the yellow mug, pick it up, and then put it on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "bring the tray to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "cook dinner while I'm out"
    style: human
    possible: false
    lacks: ["cook"]
  - say: "we're only two tonight so just put two mugs on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "push the kitchen table closer to the window"
    style: human
    possible: false
    lacks: ["window", "push"]
  - say: "my mom always sits at the end of the table, put her red mug there on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "take the yellow cup from the kitchen table to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "place the blue cup at the corner of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "not that one, the yellow cup, put the yellow cup on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put two cups on the dining table, the red and the green ones, please make"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "have a look at the cups on the kitchen table"
    style: human
    possible: true
    expect:
      - perceived: {type: cup}
  - say: "wrong cup! I wanted the green one on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "take the blue cup to the uh no the yellow cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "there's no red cup on the dining table yet"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put a cup on the dining table for each of the eight guests"
    style: human
    possible: false
    lacks: ["eight", "8", "four", "4"]
  - say: "climb on the kitchen table and look around"
    style: human
    possible: false
    lacks: ["climb"]
  - say: "I want the tray on the dining table with the green cup on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "please move the yellow cup to the dining table, move the green cup onto the tray, and then wait at the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: tray}
      - at: source-table
  - say: "place the blue mug in the middle of the dining table, where everyone can reach it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the red cup on the coffee table"
    style: human
    possible: false
    lacks: ["coffee table"]
  - say: "where's the yellow mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "ok I'll show you once. you go up to the kitchen table, you take the blue mug by the handle, you drive over to the dining table and you put it down at one of the places"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "set teh tabel"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put one cup at each place on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "lift the green cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "can u get me the pink mug"
    style: human
    possible: false
    lacks: ["pink", "me", "person"]
  - say: "put the red cup in the drawer"
    style: template
    possible: false
    lacks: ["drawer"]
  - say: "change of plan: only two cups on the dining table, not four, the red one and the green one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "could you carry the cups to the dining table one by one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "cups on tray, three, and tray go to dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
      - on: {object: {type: tray}, place: destination-table}
  - say: "er grab the grab the red one the red mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "put the wine glasses on the dining table"
    style: human
    possible: false
    lacks: ["glass", "wine"]
  - say: "the guests like colour, give each place on the dining table a different mug"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "say hello to the guests when they come in"
    style: human
    possible: false
    lacks: ["say", "speak", "talk", "guest", "person"]
  - say: "bring the tray over to grandma"
    style: human
    possible: false
    lacks: ["grandma", "person"]
  - say: "it would be great if the tray were over at the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "please set the table for three"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "I'd love it if the cups were on the dining table before dinner"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "clean up the dining table please, the cups belong on the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "1. drive to the kitchen table 2. grab the green cup 3. drive to the dining table 4. put the cup down"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "the yellow cup, you put it on dining table, yes?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "could you maybe put the blue cup on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "bring the cups out to the guests in the garden"
    style: human
    possible: false
    lacks: ["garden", "guest", "person"]
  - say: "move the blue cup to the kitchen table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "uh find the yellow mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "transport the green cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "the kids are eating with us, so set all four places"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "go to the dining table. now come back to the kitchen table. good, now pick up the yellow cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
      - at: source-table
  - say: "put the yellow cup on the far side of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "carry the red cup and the blue cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "lesson one: pick up the tray. lesson two: put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "mv yellow cup 2 dining tbl"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "I think the green mug would look nice on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "listen, first find the blue cup, then put it on the tray, then bring the tray to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the cups on the third table"
    style: human
    possible: false
    lacks: ["third", "two tables"]
  - say: "carry the second tray to the dining table"
    style: human
    possible: false
    lacks: ["second", "one tray", "only one"]
  - say: "the yellow cup is in the wrong place, it should be on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the cups in the sink"
    style: template
    possible: false
    lacks: ["sink"]
  - say: "all cups -> dining table asap"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "my sister and her husband are coming over for dinner with us, so put three cups on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "cups back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "pour some coffee into the red cup"
    style: human
    possible: false
    lacks: ["coffee", "pour"]
  - say: "at the end the red cup should be on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "dinner's in ten minutes, can you set the table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "dinner's over, clear the cups off the dining table and take them back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "grab blu mug thx"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "step one: find the green mug. step two: grab it. step three: put it on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - perceived: {type: cup, color: green}
  - say: "put the teapot next to the cups"
    style: human
    possible: false
    lacks: ["teapot"]
