# Written blind on 2026-12-24 from the kitchen scene file and the command format only (no code, grammar, lexicon or tests seen).
# Styles: about twenty imagined speakers (elderly, child, non-native, busy parent, terse engineer, chatty, voice dictation,
# texting with typos, British, American, Australian, polite, annoyed, explaining, step-by-step, result-only, need-based) plus plain templates.
# Nobody improving the reader read it before its figure was taken (it was the held-out split heldout-3.yaml then;
# since that figure it is a development split). The 26 commands that another split
# (dev*.yaml, heldout.yaml) also holds, word for word, were taken out.
commands:
  - say: "No, not that one. The green mug. Pick it up."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "All four cups on the dining table, at their places."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Go on over to the kitchen table."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "I'm clearing the kitchen table to cook, can you get the tray off it and onto the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Go to the kitchen table, look at the cups, and pick up the yellow one."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "nah put the red cup on the dining table instead"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Place the red mug at the first setting on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "The tray should end up on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "I want that the blue cup is on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "Put all cups on the dining table, one after other."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "I'm thirsty and I'll be sitting at the dining table, could you put a cup there for me?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "Put the green cup on the tray, would ya?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Navigate: source table."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Head over to the dining table and wait there."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Go back to the kitchen table. Now."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "My father always drinks from the red mug, so please put it on the dining table for him."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "So the dining table's looking a bit bare, could you set it with the cups?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "move the red and blue cups to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "can u put the blue mug on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "robot do a dance on the table!!"
    style: human
    possible: false
    lacks: [dance, climb]
  - say: "Oh hello there! So, I was thinking it'd be lovely if you took the green mug over to the dining table, if it's not too much trouble."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Would you mind just holding onto the green cup for a minute while I think about where it should go?"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "Could you pop all four mugs on the dining table, one by one?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Reckon you could take the tray over to the other table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Grab the tray."
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "Put the yellow cup on the tray, thanks."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "put five cups on the tray"
    style: template
    possible: false
    lacks: [five, "5", three, four]
  - say: "Can you set the table while I finish up here"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Feed the cat before you set the table."
    style: human
    possible: false
    lacks: [cat, feed]
  - say: "Robot, bring the tray to other table, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "No! The ORANGE mug, I said. Move the orange one."
    style: human
    possible: false
    lacks: [orange]
  - say: "Carry the tray over to the dining table with two cups on it, the red and the green."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "take 2 cups to dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "I think I'd like the green one on the tray... yes, the green cup on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Shove the blue and red mugs on the tray and take 'em to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "The blue cup is my son's and he'll sit at the dining table, so please take it over."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Would you lay the table for us, there are four of us tonight."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "pls bring the teapot to the dining tbale"
    style: human
    possible: false
    lacks: [teapot, tea]
  - say: "I'd love the tray to be on the dining table, it looks so nice there, you know?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "k now set the table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "In the end, the green cup should be on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Chuck a few snags on the barbie, would ya?"
    style: human
    possible: false
    lacks: [snag, snags, sausage, barbie, barbecue, grill]
  - say: "Load up the tray with the red, green, and blue cups and carry it over to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Take the fifth cup over to the dining table as well."
    style: human
    possible: false
    lacks: [fifth, five, four]
  - say: "Put the blue cup on the kitchen counter."
    style: human
    possible: false
    lacks: [counter]
  - say: "Since the dining table is empty, take the tray over there so we can carry things later."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "yo move the green cup to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Go to the kitchen table. Pick up the red cup. Go to the dining table. Put the red cup down on it."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "It's too far for me to walk to the dining table with the cups, could you do it?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "hold teh green cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "Be a dear and take the green mug to the other table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Only the green cup should be on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "The kitchen table needs to be free for cooking, so move the cups and the tray over to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Put the green cup on the sofa."
    style: human
    possible: false
    lacks: [sofa, couch]
  - say: "My hands are full, can you carry the tray to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "The dining table should have two cups on it, the red one and the blue one."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "Head back to the kitchen table, mate."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "You know what, let's just move everything, all four mugs, over to the dining table, and the tray as well while you're at it."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "can you put the red cup on the other table and the blue cup too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Please transport exactly two cups, the red and the yellow, to the destination table, and leave the others on the source table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 2}
      - on: {object: {type: cup, color: green}, place: source-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "Oh, actually, go to the dining table first."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Quick, cups on the dining table, all of them."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Hmm, the yellow cup, could you hold it for me? Not put it anywhere, just hold it."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "put all the mugs on the dinnig table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Put the yellow cup at the end of the dining table, please, that is where I sit."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Identify the position of the green cup on the source table."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "Might I ask you to light the candles on the dining table, please?"
    style: human
    possible: false
    lacks: [candle, candles, light]
  - say: "I'd like all the cups on the dining table before my grandchildren arrive."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Have a squiz for the yellow mug, would ya."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "Whereabouts is the green mug?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "Oh, and while you're at it, could you water the plants? They've been looking so sad lately."
    style: human
    possible: false
    lacks: [plant, plants, water]
  - say: "Check the kitchen table for the yellow mug."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "Cup 5 to dining table."
    style: human
    possible: false
    lacks: ["5", five, fifth, four]
  - say: "Put the cups in the dishwasher when you're done, ok?"
    style: human
    possible: false
    lacks: [dishwasher]
  - say: "Excuse me, would you kindly place the blue cup on the dining table? Thank you so much."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "cna you grab the blu mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "Righto, set the table for the four of us."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Put a wine glass at each setting."
    style: human
    possible: false
    lacks: [wine, glass]
  - say: "I want the red cup on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Fold the napkins and put them by each mug."
    style: human
    possible: false
    lacks: [napkin, napkins, fold]
  - say: "Transfer all cups to destination table, one at a time."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Put the red mug in the oven to dry."
    style: human
    possible: false
    lacks: [oven]
  - say: "put the tray in the middle of the kitchen table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: source-table}
  - say: "Pick up the yellow cup for me, okay?"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "Um, I'm not sure, maybe put the blue cup on the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Clear the cups from the kitchen table to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Locate blue cup."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "Okay so first thing, put the blue cup on the tray, and then, hmm, yeah, carry the whole tray over to the other table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Sorry, is there a spoon somewhere? Could you put it on the tray?"
    style: human
    possible: false
    lacks: [spoon]
  - say: "The yellow mug in your gripper, that's all."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "So that I can see you're working, drive over to the dining table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "can u play some music while ur doing that"
    style: human
    possible: false
    lacks: [music, play, speaker]
  - say: "go back to the kitchen table now"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Move all the cups across to the dining table, mate."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "lol can u like, put the red cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "Come on, take the green cup to the other table, it's not hard."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Vacuum around the dining table after."
    style: human
    possible: false
    lacks: [vacuum]
  - say: "drive to the dining table really fast"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Just set the damn table already."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "move ALL the cups to the dining table pleeease"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Can you at least get all the cups onto the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Could you make me a nice cup of tea, dear?"
    style: human
    possible: false
    lacks: [tea, kettle, make]
  - say: "Go dining table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Please give the blue cup to my grandson, he's at the dining table."
    style: human
    possible: false
    lacks: [grandson, person, people, nobody]
  - say: "robot come over to the kitchen table"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "I can't see very well anymore. Where is the yellow mug?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "Take the green cup to the dining table. Then go back and take the yellow cup to the dining table too."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Hey, can you grab the red mug and set it on the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "What I want is the tray on the dining table with the green cup on it."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "First go to the kitchen table, then pick up the tray, then turn around and go to the dining table and place the tray there."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "I spilled something on the kitchen table, could you move the red cup to the other table, out of the way?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Fetch the tray and put it at the end of the dining table, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "I'm sorry to trouble you, but could you put the green and yellow cups on the tray?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "put the green cup on the end of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "pick up the green mug"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "Grab the blue mug, I'll tell you where in a sec."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "Step one: open the cupboard. Step two: take out the plates."
    style: human
    possible: false
    lacks: [cupboard, open, plate, plates]
  - say: "dining table. go."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "My daughter only drinks from the yellow cup and she's at the dining table, can you take it there?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the red mug on the tray and then put the green mug on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Put the tray on the dining table and after put the yellow cup on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "I can't find my blue mug."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "bro where's the blue mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "Let's do two cups on the tray, the green and the blue, and leave the other two alone."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup}, place: tray, count: 2}
      - on: {object: {type: cup, color: red}, place: source-table}
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "put the green cup on the tray and the yellow cup on the tray too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "Climb up on the kitchen table and check the ceiling light."
    style: human
    possible: false
    lacks: [climb, ceiling, light]
  - say: "The red cup and the green cup must go on the tray, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Could you, like, possibly move the tray? To the dining table, I mean."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "I'm cold, can you fetch me a blanket?"
    style: human
    possible: false
    lacks: [blanket, me]
  - say: "locate the yellow cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "place the red mug on the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "robot turn on the lights in the kitchen"
    style: human
    possible: false
    lacks: [light, lights, switch]
  - say: "For the third time, put the blue cup on the tray!"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "place the blue mug in the middle of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Go to the sink, rinse the red cup, then put it on the dining table."
    style: human
    possible: false
    lacks: [sink, rinse, wash]
  - say: "carry the green mug to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "cna u put teh purple mug on the tray"
    style: human
    possible: false
    lacks: [purple]
  - say: "Weigh the tray with all four cups on it."
    style: human
    possible: false
    lacks: [weigh, scale]
  - say: "Put the red cup on the tray, then the green cup, then the blue cup, then take the tray to the dining table, and after that bring the yellow cup over by itself."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Please carry two cups to the dining table, which ones is not important."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "Pop the green mug on the tray, no worries."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Pick up the red cup from the kitchen table, drive to the dining table, and set it at one of the places."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Could you pop the blue mug on the tray, please?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "Go ahead and move the tray over to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "grab the blue cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "put the green and yellow cups on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "Service tray to the dining table, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Please search the green cup, I don't see it."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "find the green mug"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "Recharge at docking station."
    style: human
    possible: false
    lacks: [dock, docking, charger, station]
  - say: "Stop dawdling and go to the dining table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "set the table please robot"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Move to the table with the cups, grab the blue mug, carry it to the other table, and set it down."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Right, take the tray through to the dining table, would you?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Throw the green cup in the trash, it's chipped."
    style: human
    possible: false
    lacks: [trash, bin, throw]
  - say: "grab the yellow one fr"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "Load three cups on the tray and take it to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
      - on: {object: {type: tray}, place: destination-table}
  - say: "find the blue cup for me"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "Um, could you maybe find my keys? I had them a minute ago."
    style: human
    possible: false
    lacks: [keys, key]
  - say: "Walk to the kitchen table, take the green mug, and place it on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "I want the kitchen table clean and shiny."
    style: human
    possible: false
    lacks: [clean, wipe, polish]
  - say: "Go over to the kitchen table, would you."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Tray to destination table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "move all the cups to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "set the table for 4 people me and mum and dad and grandpa"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Ugh, where did the green mug go, find it"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "where's the green cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "um go to the dining table now"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "If it's not too much trouble, could you please bring the tray to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "move the blue cup onto the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "Just get the tray over to the dining table, the kids are coming."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "okay robot open the window please"
    style: human
    possible: false
    lacks: [window, open]
  - say: "put the tray on the third table"
    style: template
    possible: false
    lacks: [third]
  - say: "Would you be so kind as to bring my reading glasses from the bedroom, dear?"
    style: human
    possible: false
    lacks: [glasses, bedroom]
  - say: "Nip over to the dining table for me."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Pick up the red mug and hang on to it."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "Please you take the red cup and put on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Take the red cup off the kitchen table and put it on the other one."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "set teh table 4 cups"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Would you kindly pick up the blue mug and hold it? Many thanks."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "Hand the red cup to Sarah."
    style: human
    possible: false
    lacks: [sarah, person, people]
  - say: "We have six guests tonight, so please put six cups on the dining table."
    style: human
    possible: false
    lacks: [six, "6", four]
  - say: "Can you get the kids' juice boxes out of the fridge?"
    style: human
    possible: false
    lacks: [juice, fridge, box]
  - say: "Set the blue mug at the corner of the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "okay robot move the yellow cup to the dining table please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Ugh. Yellow cup, dining table. Now."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "can you get me a cookie"
    style: human
    possible: false
    lacks: [cookie, me, food]
  - say: "Go to the dining table, then come back to the kitchen table."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "go 2 the kitchn table"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "I said the RED cup. Put the red cup on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Relocate every cup from the source table to the destination table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Move the blue and yellow cups to the other table, please and thank you"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the yellow mug on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "deliver the yellow cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Bring the cups in the dish machine, please."
    style: human
    possible: false
    lacks: ["dish machine", dishwasher, machine]
  - say: "I'm hungry, can you make me a sandwich?"
    style: human
    possible: false
    lacks: [sandwich, food, make]
  - say: "perceive the tray"
    style: template
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "Pop the yellow one on the dining table, cheers."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Step one: put the yellow cup on the tray. Step two: put the blue cup on the tray. Step three: carry the tray to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Just wash the stupid cups, will you?"
    style: human
    possible: false
    lacks: [wash]
  - say: "Nothing left on the kitchen table, please: cups and tray all on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Can you tell me how many cups there are?"
    style: human
    possible: false
    lacks: [speak, talk, tell, say, voice]
  - say: "I'd like a drink at the dining table later, could you set out the green mug there?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Grab me a soda from the refrigerator, would ya?"
    style: human
    possible: false
    lacks: [soda, refrigerator, fridge, me]
  - say: "Could you fetch the biscuit tin from the cupboard?"
    style: human
    possible: false
    lacks: [biscuit, tin, cupboard]
  - say: "Put the kettle on, love."
    style: human
    possible: false
    lacks: [kettle]
  - say: "May I ask you to put the red cup on the tray, please?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "Maybe just set the table? If you can."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Heat the yellow mug up in the microwave."
    style: human
    possible: false
    lacks: [microwave, heat]
  - say: "move the blue mug n the green mug to the dining table thx"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Right, so my sister's coming over later and she always has the yellow cup, so could you pop that one on the dining table for her?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Have a look for the red mug, I think it's on the kitchen table somewhere."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "Could I trouble you to look for the red cup, please?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "put the rainbow cup on the tray"
    style: human
    possible: false
    lacks: [rainbow]
  - say: "I need two mugs on the dining table, any two."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "G'day mate, chuck the red mug on the dining table, would ya?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "We have four people coming for dinner at the dining table, we'll need the cups there."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Could you wander back over to the kitchen table for me? Thanks ever so much."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Take the tray out to the garden."
    style: human
    possible: false
    lacks: [garden]
  - say: "Seriously, find the yellow cup, it's right in front of you."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "put the red cup at the corner of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "1. find the red mug 2. pick it up 3. put it on the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "yellow cup on the tray n then tray to dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Can you set the table real quick?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Take the yellow cup over to the dining table, good on ya."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Because the yellow cup is the prettiest, put it in the middle of the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "I want to check the yellow cup for chips, so please pick it up and hold it."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "Stand by at the dining table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Shift the green mug across to the other table, ta."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Cups red, green on tray. Tray to dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Would you mind having a look for the blue cup? I've lost track of it."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "hey robot take the tray over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "take the red cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Use the tray to move three cups in one trip, then move the fourth one separately."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Set four covers at the dining table with the mugs."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "My guests like to sit on the long sides, so put the four cups at the places on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "place the yellow cup on the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Blue cup, dining table, far end."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "I think I left the green mug on the kitchen table, can you check whether it's there?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "yo go fetch me a soda"
    style: human
    possible: false
    lacks: [soda, me]
  - say: "Move the tray, with no cups on it, to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "take three cups over to the dining table using the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Please put the blue cup on the tray for me, my hands are shaking today."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "put the blue cup on the dining table no wait the green cup"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Put the green cup on the destination table near one of its ends."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "stack the cups on the tray"
    style: template
    possible: false
    lacks: [stack]
  - say: "Could you please locate the green cup for me? Thank you."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "Grab the green one and hang onto it for a bit."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "move tray to othr table thx"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "We're eating at the dining table tonight, so please move all the cups there."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Take the yellow mug in the hand and hold it."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "transport the tray to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Where's the blue mug got to?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "Please pick up the red cup and just hold it for a moment."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "Stack cups. Max height."
    style: human
    possible: false
    lacks: [stack]
  - say: "drive to the source table"
    style: template
    possible: true
    expect:
      - at: source-table
  - say: "Could you take two mugs, the blue one and the yellow one, over to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Bring a chair over to the dining table."
    style: human
    possible: false
    lacks: [chair]
  - say: "move the purple cup to the dining table"
    style: template
    possible: false
    lacks: [purple]
  - say: "Why is the tray still on the kitchen table? Move it to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "pick up the white cup"
    style: template
    possible: false
    lacks: [white]
  - say: "put 3 cups on the tray then take it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Thank you in advance: please carry the red cup to the dining table, and then the blue one."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Can you to go to the kitchen table?"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Take the blue cup to the other table, thanks a bunch."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "move the green cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "I honestly can't remember where I left the red mug, could you have a look around for it?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "The tray will make it faster, so put the blue and the green cups on it and carry it to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "I'd like the blue and yellow mugs on the dining table and the rest left where they are."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: source-table}
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "can u move the red n blue cups to the dining tbale"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Load the tray with the green, blue and yellow mugs and carry it to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "bring me the red cup thx"
    style: human
    possible: false
    lacks: [me, person, you]
  - say: "I need you to find the yellow mug."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "carry the red cup and the yellow cup to the dining table one at a time"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Make the table ready for four persons, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Move the bowl of fruit to the dining table."
    style: human
    possible: false
    lacks: [bowl, fruit]
  - say: "go back to the kitchen table i guess"
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Would you kindly pour some milk into the blue cup? Thank you."
    style: human
    possible: false
    lacks: [milk, pour]
  - say: "Measure the temperature of the red cup."
    style: human
    possible: false
    lacks: [temperature, thermometer, measure]
  - say: "pick up the green cup and hold it"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "take the tray to the other table its for my mom"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "When you're done, you should be standing at the dining table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Red one on the dining table, then green, go."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "pls put teh red cup on the dinning table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "move three cups to the dining table on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Where stands the blue mug?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "My wife is cold, so please close the door."
    style: human
    possible: false
    lacks: [door, close]
  - say: "look for the blue mug"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "The red one goes on the dining table, the blue one stays where it is, and the yellow one goes on the tray, does that make sense?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "Stick the red and green mugs on the tray and bring it through to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "lift up the tray like a waiter does"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "Sorry, can you find the red cup? I think it's there somewhere."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "Would you please be so kind as to go to the dining table?"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Relocate tray + 3 cups to dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "find the yellow cup its hiding"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "Place the yellow cup on the tray, and do not move the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: tray}, place: source-table}
  - say: "hold the red mug"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "I'm thirsty, can you get me a glass of water?"
    style: human
    possible: false
    lacks: [glass, water, me]
  - say: "Green mug onto tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Grasp yellow cup. Hold."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "Please, when you have a moment, move the yellow cup to the other table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "The dining table should have a plate and a fork at every place."
    style: human
    possible: false
    lacks: [plate, fork, cutlery]
  - say: "Find red."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "look at the red cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "Put the red cup in the drawer."
    style: human
    possible: false
    lacks: [drawer]
  - say: "grasp the green cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "put green cup on tray pls"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Serve the soup at the dining table."
    style: human
    possible: false
    lacks: [soup]
  - say: "Whack the tray on the dining table, cheers."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Grab us a beer from the esky, mate."
    style: human
    possible: false
    lacks: [beer, esky]
  - say: "Lay the table, there's a good chap."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Please you make the coffee for me."
    style: human
    possible: false
    lacks: [coffee, make]
  - say: "wheres the yelow cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "Would you be so kind as to carry the red cup over to the dining table, dear?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Where did I leave my phone?"
    style: human
    possible: false
    lacks: [phone]
  - say: "Could you fetch the tray from the kitchen table and set it down on the dining table, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "And then maybe put some biscuits on a plate, my sister loves biscuits, she really does."
    style: human
    possible: false
    lacks: [biscuit, biscuits, plate]
  - say: "Pick up the blue cup and keep it in the gripper when you finish."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "I would be most grateful if you could set the dining table with all four cups."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "robot get the red cup!!"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "Scoot over to the dining table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Position yourself adjacent to the destination table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Run the red mug out to the dining table on its own."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Turn to the kitchen table, find the blue cup, pick it up."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
      - holding: {type: cup, color: blue}
  - say: "Wipe down the kitchen table real quick, it's sticky."
    style: human
    possible: false
    lacks: [wipe, cloth]
