# Written blind on 2026-12-25 from the kitchen scene file and this format only (no parser, lexicon or other command sets seen).
# Styles: many speakers (child, elderly, hurried, guest, non-native, voice dictation, phone typing, polite, terse,
# reasons given, descriptions by look/place, thinking aloud, goals only, chains, self-corrections, UK/US), plus plain templates.
# Nobody improving the reader read it before its figure was taken.
# The 57 commands that another split (dev*.yaml, heldout.yaml) also holds, word for word, were taken out.
commands:
  - say: "hey robot could u grab the red mug for me and put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "robot can you put the blue cup on the other table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "pour me some coffee"
    style: human
    possible: false
    lacks: [coffee, pour]
  - say: "i want the yellow one. on the big table over there. the dining one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Would you be so kind as to carry the green mug over to the dining table, please?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "green cup. dining table. now."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "get me a glass of water"
    style: human
    possible: false
    lacks: [water, glass]
  - say: "um so like can you uh take the the blue cup to the the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "pls move the yelow cup to the dinning table thx"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Excuse me, I'm a guest here, what do you call it... the table with the cups on it? Could you drive over there?"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Robot, please you take cup red and put on other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "bring the red cup to me"
    style: human
    possible: false
    lacks: [person, me, you]
  - say: "I'm setting up for dinner so we'll need all four cups on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "the crimson mug, could you move it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "can you put the purple cup on the dining table"
    style: human
    possible: false
    lacks: [purple]
  - say: "first put the red cup on the tray, then the blue cup, then take the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "where's the blue mug?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "can the robot put the yellow cup on the tray for me please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "take the big flat thing over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Mummy says put the green cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "i want all the cups over on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "go to the dining table and wait there"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "quick, tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Pardon me, robot. Would you mind terribly fetching the yellow cup and placing it on the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "robot pick up the red cup hold it"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "hey can u look for the green mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "put the fifth cup on the tray"
    style: human
    possible: false
    lacks: [fifth, five, "5"]
  - say: "OK so. The red cup. Put it on the tray. Then bring the tray to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the red mug on the tray and the blue mug on the tray too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "I'd like the blue cup at the end of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "place the yellow cup on the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "you're a robot right? move the green cup to that other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Please bring the tray to the dining table with the red, green and blue cups on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "we have four people coming so set the dining table with the cups please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "can you put the cup closest to the edge on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray}
  - say: "take the tray to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "i need a cup on the dining table. any cup. the red one is fine"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "robot put the blu cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "Could you perhaps find the tray for me? I can't remember where I left it."
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "hmm I think the yellow cup should go on the dining table... yeah, do that"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "bring the red cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "I want to drink from the green one later at dinner, so put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "ok google move the red cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "give me the tray"
    style: human
    possible: false
    lacks: [person, me, you]
  - say: "3 of the cups on the tray pls, any 3"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
  - say: "grab the mug on the left"
    style: human
    possible: true
    expect:
      - holding: {type: cup}
  - say: "Move. Blue cup. Other table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "robot could you, um, could you go over to the kitchen table"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "the blue and the yellow cups go to the dining table, the red one stays where it is"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "Please would you be good enough to take the tray across to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "yo robot grab the yellow"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "I'm in a rush, just get all the cups onto the dining table, use the tray if it's faster"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "can you please put the green cup in the middle of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "the cup that's like the colour of the sky, put it on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "ahm, robot, the red, how you say, the red mug, to the table for eating please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "set the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the yellow cup on the tray then carry the tray to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "go to the kitchen sink"
    style: human
    possible: false
    lacks: [sink]
  - say: "robot pick up the tray"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "move the blue cup to the dining table and then come back to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - at: source-table
  - say: "i said the GREEN cup on the dining table not the red one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "could you find the blue cup and pick it up"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "put all five cups on the dining table"
    style: human
    possible: false
    lacks: [five, "5", fifth]
  - say: "hi robot! can you put the yellow cup on the dining table? it's my favourite"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "thx robot, now the red one on the tray too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "the mug the colour of a banana, move it onto the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "fetch the green cup from the kitchen table and put it on the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "i'd like the red and green cups on the tray please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "put the blue cup in the dishwasher"
    style: human
    possible: false
    lacks: [dishwasher]
  - say: "put cups on dining table all of them"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Hey. Tray. Other table. Go."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "could you have a look around the kitchen table for the yellow cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "Robot, I am an old woman and I do not know how these things work. Please, would you take the red cup to the other table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "wipe the dining table"
    style: human
    possible: false
    lacks: [wipe]
  - say: "the yellow mug, put it down at the corner of the dining table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "So what I need is, um, the green cup and the blue cup both on the dining table, on the same side if you can"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "move blue mug to dining tbl"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Kindly convey the tray to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "can you pour water into the red cup"
    style: human
    possible: false
    lacks: [pour, water]
  - say: "put the red one on the tray. and the yellow. then take it all over"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Where is the red cup?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "Señor robot, please to bring the cup green to the table of dinner"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "take the blue cup from the kitchen table and set it down on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the cups on the chairs"
    style: human
    possible: false
    lacks: [chair, chairs]
  - say: "pick the green cup up and keep holding it"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "i want the tray on the dining table with nothing on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "robot move the red cup to the kitchen uh sorry the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Honestly just put the yellow cup on the other table, I don't care where"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the knives and forks on the dining table"
    style: human
    possible: false
    lacks: [knife, knives, fork, forks, cutlery]
  - say: "hey robot bring the blue mug over to the dining table, we're eating in five minutes"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "c'mon, green cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "carry the yellow cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Could you please, if it is no trouble, go and stand by the dining table?"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "find the mug that's red"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "First the red cup on the dining table, then the green, then the blue, then the yellow"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "I need the cups on the dining table for the party, all four"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the blue cup onto the tray and then pick up the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - holding: {type: tray}
  - say: "bring the black cup to the dining table"
    style: human
    possible: false
    lacks: [black]
  - say: "robot robot the red cup the red cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Lift the blue mug for me"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "put the green and the yellow on the tray, leave the others"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: red}, place: source-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "i'm making the table look nice so put the red cup at one end of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "excuse my english, where the yellow cup is, please look"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "would you move the tray to the dining table and then put the red cup on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "pls pick up the green one"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "the cup on the far right, move it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "pop the red mug on the tray would you love"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "robot move the read cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the blew cup on the try"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "can u take the grn cup to the othr table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "I'm going to sit at the dining table, so could you bring the yellow cup over there for me to use"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Let me think... the tray first, then the cups? No, just take the red cup to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "go go go to the other table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Righto, fetch the green mug across to the dining table, there's a good robot"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "give the blue cup to my son"
    style: human
    possible: false
    lacks: [son, person]
  - say: "Would you mind putting the blue and red cups on the tray and bringing it to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "yellow on tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "move the one that's nearest to you onto the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 1}
  - say: "grab the red cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "uhh put the the green the green cup on uh the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put a sixth cup on the dining table"
    style: human
    possible: false
    lacks: [sixth, six, "6"]
  - say: "I can never find anything. Robot, where is the green mug?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "could you set the table for four please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "robot i am from germany, you must bring the blue cup on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "the dining table needs the red and yellow cups, thanks"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the yellow cup in the microwave"
    style: human
    possible: false
    lacks: [microwave]
  - say: "I'm in the other room so just do it yourself: all cups to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Put the tray down on the dining table, one of the ends would be nice"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "carry the yellow and green cups on the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "okay robot step one go to the kitchen table step two pick up the red cup step three put it on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "move the cup on the left to the dining table please and thank you"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "Put the bright red mug at the side of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "nah not that one, the yellow one, hold the yellow one"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "I would like you to put the green cup on the tray, if you please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "put all the cups on the tray at once"
    style: human
    possible: false
    lacks: [four, "4", three, "3", room, space, capacity, fit]
  - say: "can you move the blue cup to the dinner table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "just the tray. move it over. dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "i'm thirsty and i'll be at the dining table, so the red mug should be there"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "pick up the yellow cup and put it on the dining table then pick up the green cup and put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "ROBOT PUT THE GREEN CUP ON THE TRAY"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "can you put the bloo cup on the big table pleeeease"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "I want my yellow cup on the tray. Yellow is my favourite colour!"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "Young man... I mean, robot... could you carry the tray over to the other table for me, please?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "put eight cups on the dining table"
    style: human
    possible: false
    lacks: [eight, "8"]
  - say: "Thinking out loud here: the tray can hold three, so put red, green and blue on it and bring it to the dining table, then come back for the yellow one"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "robot do me a favour and look for the yellow mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "Sorry to bother you, but could you pick up the red cup?"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "put the teapot on the dining table"
    style: human
    possible: false
    lacks: [teapot]
  - say: "the mug that is not red, not blue, not yellow — put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "ok the tray, fill it with the red and yellow cups"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "hey there can you place the blue cup near the middle of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put da red cup on da dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Could you set the dining table? Four cups, one at each place."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "robot, the cups, the dining table, all of them, now"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the green cup on the dining table comma then the blue cup on the tray period"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "fill the green cup with milk"
    style: human
    possible: false
    lacks: [milk, fill, pour]
  - say: "I'd like to see you find the red mug, go on"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "So we're eating at the dining table tonight and I want the blue cup there, and the tray too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "move the grene mug to the dinig table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "hand me the green mug"
    style: human
    possible: false
    lacks: [person, me, you, hand]
  - say: "Please take the yellow cup and the red cup to the dining table, using the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "robot... could you... hmm... take the blue... no, the green cup... to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "Hi! Im Lily and Im 6. Put the red cup on the tray!!"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "can u plz go 2 the kitchen table"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Mate, chuck the blue mug on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "put the cups on the kitchen counter"
    style: human
    possible: false
    lacks: [counter]
  - say: "I wonder where the tray is. Find it for me, would you?"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "Could you arrange all four mugs around the dining table, two on each side?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the mug that's farthest from you on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "put the pink mug on the tray"
    style: human
    possible: false
    lacks: [pink]
  - say: "take the yellow cup to the other table and leave it there"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "the big flat thing next to the cups, bring it over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Je voudrais... the blue cup, please put on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Hey, quick one, put the green mug on the tray and the tray on the dining table, ta"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "put the red cup in the bin"
    style: human
    possible: false
    lacks: [bin]
  - say: "robot pick up red cup put red cup on dining table pick up blue cup put blue cup on dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "i'd really appreciate it if you could look for the blue cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "set the table for eight people"
    style: human
    possible: false
    lacks: [eight, "8"]
  - say: "the golden-yellow mug, move it over to the dining table for me"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Could you go over to the kitchen table? The one with all the mugs on it."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "so I'm thinking the green cup should be held ready, just pick it up and hold it"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "go to the kitchen and get the coffee"
    style: human
    possible: false
    lacks: [coffee]
  - say: "Good evening. I should be most grateful if you would place the red cup upon the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "no no no the yellow cup goes on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "put the cup closest to the tray onto the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 1}
  - say: "Bring over the red mug to the dining table, would ya"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "move the red cup and the blue cup to the dining table, oh and the tray too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "robot hello please you go to other table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "play some music"
    style: human
    possible: false
    lacks: [music, play]
  - say: "lemme think, red on the tray, green on the tray, then the tray on the dining table, yeah"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "ok so dinner is in 10 mins and I need every single cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "hey can you find me the yellow one"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "The grass-green mug, onto the tray please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "I am from China. Please take blue cup, put dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "would u mind taking the tray to the dining tbl"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "throw the cups away"
    style: human
    possible: false
    lacks: [bin, trash, rubbish, throw]
  - say: "can you put the red cup down at the near corner of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "move the blue cup to the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "Look for the cups on the kitchen table"
    style: human
    possible: true
    expect:
      - perceived: {type: cup}
  - say: "just put yellow mug somewhere on dining table tks"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "take the cups to the kitchen table in the other house"
    style: human
    possible: false
    lacks: [house]
  - say: "Robot, would you be so good as to move all four cups to the dining table? Thank you ever so much."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "drive over to the dining table please"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "the red mug - on the other table - thanks!"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "move the green cup to the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "my daughter wants the green mug on the dining table for her juice"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "hey siri put the yellow cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "Please, robot-san, the red cup, to the dining table, carefully please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the cups on the coffee table"
    style: human
    possible: false
    lacks: ["coffee table", coffee]
  - say: "take yellow cup on dining table, da?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "drive to the kitchen table"
    style: template
    possible: true
    expect:
      - at: source-table
  - say: "ok so the thing is my mum is coming over and she always uses the blue cup so could you put that one on the dining table and maybe the red one as well for me"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "use your other arm to carry the tray"
    style: human
    possible: false
    lacks: [arm, "two arms", "second arm"]
  - say: "tray dining table thanks"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Sir robot, kindly move the green cup to the dining table, I am requesting"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put the blue cup on the sofa"
    style: human
    possible: false
    lacks: [sofa]
  - say: "y'all mind putting the red cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "can you plese bring the yelow mug to the othe table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "carry the green cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "I don't really know what the robot can do but I'd love it if the yellow and blue mugs ended up on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "bring me my phone"
    style: human
    possible: false
    lacks: [phone]
  - say: "the crimson one and the emerald one, both onto the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Alexa uh robot put the blue cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the red cup on the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the yellow cup on the window sill"
    style: human
    possible: false
    lacks: [window, sill]
  - say: "Could you please go to the kitchen table, find the green cup, pick it up, drive to the dining table, and put it down on the long side nearest you?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "what I want is the tray on the dining table with the blue cup on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "Per favore, the green cup on the dining table, grazie"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "fix the wobbly table leg"
    style: human
    possible: false
    lacks: [fix, repair]
  - say: "grab the yellow cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "oi robot, yellow mug, tray, now"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "Lift the tray up and hold it for a moment"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "put the cups on the dining table and then tidy the living room"
    style: human
    possible: false
    lacks: ["living room", room]
  - say: "hey r u able to find the red cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "I need to check my cups are all there, could you look for the blue one first"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "put the yellow cup on the floor next to the dog"
    style: human
    possible: false
    lacks: [dog]
  - say: "Honey, could you - I mean robot - could you put the red cup on the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "for the photo I want the green mug alone on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "heat up the red cup"
    style: human
    possible: false
    lacks: [heat, warm]
  - say: "Right, so, lay the table, four mugs, dining table, off you go"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "pick up the tray from the kitchen table"
    style: template
    possible: true
    expect:
      - holding: {type: tray}
  - say: "put the yellow cup on the red cup"
    style: human
    possible: false
    lacks: [stack, stacking]
  - say: "move the green cup to the dining table and the yellow cup onto the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "Mister robot I am Arjun from India, kindly place blue mug on the tray only"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "place the blue cup on the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the cup on the right on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 1}
  - say: "sweep the floor under the dining table"
    style: human
    possible: false
    lacks: [sweep, broom, floor]
  - say: "yeah so uh can you um go over to the uh dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Sorry, I'm just visiting - that flat carrying thing, the one for cups, could you take it to the table where we'll eat?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "what's that, a platter? put the blue mug on it"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "the table across the room with nothing on it yet, please go there"
    style: human
    possible: true
    expect:
      - at: destination-table
