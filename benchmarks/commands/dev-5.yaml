# Written blind on 2026-12-24 from the kitchen scene file and this format only (no other project files read).
# Styles: ALFRED-style step-by-step directions, SayCan-style needs, polite/indirect, British and American phrasing,
# numbered lists and paragraphs; plain template imperatives; impossible requests, mixed through the file.
# The 4 commands that the held-out split (heldout.yaml) also holds, word for word, were taken out.
commands:
  - say: "Walk forward to the kitchen table, pick up the blue mug on your left, then turn around, carry it to the dining table and set it down near the end."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "I need the green cup over on the dining table, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Could you pour some tea into the red mug?"
    style: human
    possible: false
    lacks: [tea, pour]
  - say: "move the yellow cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Set the table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "I'm setting the table for dinner, could you bring the cups across to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Would you be so kind as to fetch the tray over to the other table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Grab the purple mug off the kitchen table."
    style: human
    possible: false
    lacks: [purple]
  - say: "Find the yellow cup."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "pick up the tray"
    style: template
    possible: true
    expect:
      - holding: {type: tray}
  - say: "Pick up the red one and just hold on to it for a sec"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "1. Go to the kitchen table.\n2. Put the red cup on the tray.\n3. Put the blue cup on the tray.\n4. Carry the tray to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Bring me the blue mug, I'm on the sofa."
    style: human
    possible: false
    lacks: [me, person, you, sofa]
  - say: "Where's the green mug?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "Could you possibly move two of the cups to the dining table? Any two will do."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "Turn right, drive over to the dining table and wait there."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Put the cups in the dishwasher when you're done."
    style: human
    possible: false
    lacks: [dishwasher]
  - say: "Lay the table for four, would you?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Take the cup nearest to you and put it on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 1}
  - say: "Put a couple of mugs on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 2}
  - say: "put the green cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Could you grab whichever cup is furthest to the right and move it over to the other table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "Set the table for six people."
    style: human
    possible: false
    lacks: [six, "four cups", "only four"]
  - say: "Face the kitchen table. Look at the cups. Pick up the yellow one."
    style: human
    possible: true
    expect:
      - at: source-table
      - holding: {type: cup, color: yellow}
  - say: "Move every mug to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Take the red and the green cups over to the dining table and leave the other two where they are."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "Wash the mugs and dry them."
    style: human
    possible: false
    lacks: [wash, dry]
  - say: "carry the blue cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Pop the blue mug in the middle of the dining table, cheers."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "I'd like the tray on the dining table with the red and yellow cups on it."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "Put the green cup at the far end of the kitchen table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "Put the mugs on the kitchen counter."
    style: human
    possible: false
    lacks: [counter]
  - say: "Go over to the kitchen table and have a look for the tray."
    style: human
    possible: true
    expect:
      - at: source-table
      - perceived: {type: tray}
  - say: "The red cup goes on the dining table, the blue cup goes on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "find the red cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "Could you please carry all four cups to the dining table one by one?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Open the fridge and take out the milk."
    style: human
    possible: false
    lacks: [fridge, milk, open]
  - say: "Mugs to the dining table, please - all of them."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Please put the yellow mug beside the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "Grab the tray and bring it to the dining table, then go back to the kitchen table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - at: source-table
  - say: "go to the dining table"
    style: template
    possible: true
    expect:
      - at: destination-table
  - say: "First take the blue cup over to the dining table. Then do the same with the green one. The last two can stay where they are."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: source-table}
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "Hand me the green cup."
    style: human
    possible: false
    lacks: [me, person, you, hand]
  - say: "Could you check whether the blue mug is on the kitchen table?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "Put both the red and the blue cups on the tray, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "Would you mind terribly putting the green mug in the corner of the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Put the white cup on the tray."
    style: human
    possible: false
    lacks: [white]
  - say: "place the red cup on the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "I'm laying the table for two. Could you put two mugs on the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "Turn left, go to the kitchen table, pick up the green mug, turn around, walk to the dining table and put the mug down on the near side."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Load three of the cups onto the tray and take it to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "Put all four cups on the tray and carry it over in one go."
    style: human
    possible: false
    lacks: [three, "at most", capacity, fit]
  - say: "Move the red cup to the dining table first, then bring the rest of the cups over too."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Can you pick up the yellow mug and keep hold of it?"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "pick up the blue cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "Drive to the other table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Grab a mug."
    style: human
    possible: true
    expect:
      - holding: {type: cup}
  - say: "Stack the cups on top of each other."
    style: human
    possible: false
    lacks: [stack]
  - say: "Find the tray."
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "Can you move the tray to the dining table and put the blue cup next to it?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Put the cup on the left end of the kitchen table onto the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 1}
  - say: "move the tray to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Put the red mug in the microwave for a minute."
    style: human
    possible: false
    lacks: [microwave]
  - say: "I need all the cups at the dining table before the guests arrive."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Please take the first cup on the left and set it at the end of the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "Every cup on the dining table, please, and the tray stays here."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: source-table}
  - say: "Step 1: go to the kitchen table. Step 2: find the green cup. Step 3: pick it up. Step 4: take it to the dining table and put it down."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Bring the cups to the living room."
    style: human
    possible: false
    lacks: ["living room", living]
  - say: "Could you put the yellow and the green mugs on the serving tray?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Move the blue cup over to the other table, and then the red one."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Put the red cup down in the centre of the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Throw the yellow cup into the bin."
    style: human
    possible: false
    lacks: [bin, throw]
  - say: "Take the tray with two cups on it over to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: tray, count: 2}
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "Hey, go look for the red mug on the kitchen table."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "Whichever cup is closest, put it on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "put the yellow cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "Could you go to the dining table please?"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Make me a cup of coffee."
    style: human
    possible: false
    lacks: [coffee, cook]
  - say: "Pick the tray up and hold onto it."
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "Put the blue mug on the tray and leave the tray where it is."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: tray}, place: source-table}
  - say: "Bring the cups over to the dining table in two trips with the tray, two at a time."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Fill the red mug with water."
    style: human
    possible: false
    lacks: [water, fill]
  - say: "The guests are coming at seven. Could you set four places at the dining table with the mugs?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Put the green cup on the side of the dining table nearest the kitchen table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "grasp the yellow cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "Take the last cup on the right to the other table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "I could really use the blue mug on the dining table, if it's no trouble."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Put a plate at each place on the dining table."
    style: human
    possible: false
    lacks: [plate, plates]
  - say: "Look for a cup."
    style: human
    possible: true
    expect:
      - perceived: {type: cup}
  - say: "Go to the source table, pick up the red cup, and place it on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "Take all of the mugs over except the yellow one."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "transport the green cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Turn on the lights, please."
    style: human
    possible: false
    lacks: [light, lights, switch]
  - say: "Put one cup on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 1}
  - say: "Could you carry the tray over to the dining table, and then put the four cups round it?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Fetch the yellow mug and pop it on the dining table, ta."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Please move the green cup, then the blue cup, to the destination table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Put the blue mug on the chair next to the dining table."
    style: human
    possible: false
    lacks: [chair]
  - say: "Walk to the kitchen table. Face the tray. Put the green mug on it. Then go to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - at: destination-table
  - say: "Can you see the red cup? Go and look for it."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "put the red cup on the end of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Move both the yellow and the green mug to the other table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Put the fifth cup on the tray."
    style: human
    possible: false
    lacks: [fifth, "four cups", "only four"]
  - say: "I'm setting the table. Could you put the red mug and the blue mug at the dining table, one on each side?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Carry each cup to the dining table separately, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Put the tray in the middle of the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Put the cups in the cupboard above the sink."
    style: human
    possible: false
    lacks: [cupboard, sink]
  - say: "hold the green cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "Please place the yellow mug in front of the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: source-table}
  - say: "Could you kindly locate the blue cup for me?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "Take the cups over to the dining table, the red one first and the yellow one last."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Please bring a glass of water to the dining table."
    style: human
    possible: false
    lacks: [glass, water]
  - say: "Put the red mug on the tray, then take the tray to the dining table, then put the red mug on the table next to it."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Go to the kitchen table and pick up the cup on your right."
    style: human
    possible: true
    expect:
      - at: source-table
      - holding: {type: cup}
  - say: "Put two mugs on the dining table and the other two on the tray here."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
      - on: {object: {type: cup}, place: tray, count: 2}
      - on: {object: {type: tray}, place: source-table}
  - say: "drive to the destination table"
    style: template
    possible: true
    expect:
      - at: destination-table
  - say: "Please lay the table with all four mugs, using the tray to save trips."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Give the red cup to my daughter."
    style: human
    possible: false
    lacks: [daughter, person, people]
  - say: "Pick up any cup you like and put it at a corner of the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "Um, could you maybe take the green mug off the kitchen table and put it on the tray? Thanks!"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Move the red cup to the far end of the dining table and the blue cup to the near end."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Wipe down the dining table before you set it."
    style: human
    possible: false
    lacks: [wipe]
  - say: "Look at the yellow mug."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "take the tray to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "I'm going to have breakfast at the dining table. Could you bring one cup over there?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "Please make sure every cup ends up on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Put the green one on the tray and carry the tray over to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Climb onto the kitchen table and get the tray."
    style: human
    possible: false
    lacks: [climb]
  - say: "Grab the tray, would you?"
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "Go to the kitchen table. Then find the blue mug. Then pick it up and hold it."
    style: human
    possible: true
    expect:
      - at: source-table
      - perceived: {type: cup, color: blue}
      - holding: {type: cup, color: blue}
  - say: "Could you carry three of the four cups to the dining table and leave the fourth one on the kitchen table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
      - on: {object: {type: cup}, place: source-table, count: 1}
  - say: "Open the door to the garden."
    style: human
    possible: false
    lacks: [door, garden, open]
  - say: "I want the dining table ready for four. Start with the tray: put three cups on it and take it over. Then fetch the last cup by hand."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Move the yellow mug next to the red mug on the kitchen table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: source-table}
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "Set the red cup down on the corner of the kitchen table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "Put the blue cup on the third table."
    style: human
    possible: false
    lacks: ["third table", third, "two tables"]
  - say: "place the blue cup in the corner of the kitchen table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "Please put the cups on the dining table in this order: yellow, blue, green, red."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Go and stand by the dining table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "Stick the red mug on the tray, will you?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "Heat up the soup and put it on the dining table."
    style: human
    possible: false
    lacks: [soup, heat, cook]
  - say: "Pick the green mug up, carry it round to the far side of the dining table and put it down there."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put the green cup next to the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "My mum's coming over this afternoon. Could you put two mugs on the dining table for us?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "Put as many cups on the tray as will fit."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 3}
  - say: "Put the green mug under the tap."
    style: human
    possible: false
    lacks: [tap, faucet, sink]
  - say: "Can you drive over to the kitchen table and look at the tray?"
    style: human
    possible: true
    expect:
      - at: source-table
      - perceived: {type: tray}
  - say: "Put the mug that's nearest the tray onto the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "Please move the tray to the dining table, leaving the cups where they are."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: source-table, count: all}
  - say: "move all cups to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Bring the cups to the table in the hallway."
    style: human
    possible: false
    lacks: [hallway]
  - say: "The blue cup - dining table, please."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Take the yellow cup from the kitchen table and put it down at the end of the other table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Could you look for the green cup and the blue cup?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
      - perceived: {type: cup, color: blue}
  - say: "Put the orange mug next to the red one."
    style: human
    possible: false
    lacks: [orange]
  - say: "Take the red mug to the dining table. Put it at one of the places on the left side."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "navigate to the source table"
    style: template
    possible: true
    expect:
      - at: source-table
  - say: "Put the blue and yellow cups on the tray and leave the other two on the table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: red}, place: source-table}
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "Lift the tray."
    style: human
    possible: true
    expect:
      - holding: {type: tray}
  - say: "Sweep the floor under the table."
    style: human
    possible: false
    lacks: [sweep, floor, broom]
  - say: "I need a cup on the dining table for each of the four places."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Could you pick up the cup at the end of the kitchen table?"
    style: human
    possible: true
    expect:
      - holding: {type: cup}
  - say: "Take the green mug to the dining table and then come back to the kitchen table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - at: source-table
  - say: "put the red cup in the middle of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "After you've moved the tray over to the dining table, put the red and green cups on it."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "Put the cups on the table in the garden."
    style: human
    possible: false
    lacks: [garden]
  - say: "Put the yellow cup on the dining table, then put the blue cup right beside it."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Move the mugs to the dining table two at a time."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Take the one on the far left to the dining table and the one on the far right onto the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
      - on: {object: {type: cup}, place: tray, count: 1}
  - say: "Cut the bread on the kitchen table."
    style: human
    possible: false
    lacks: [bread, cut, knife]
  - say: "Please can you go and find the red mug for me?"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "Put the tray down at the end of the dining table, then put the green mug beside it."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Hold the red cup."
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "Right, here's the plan. Go to the kitchen table. Put the blue cup and the green cup on the tray. Carry the tray over to the dining table. Then go back for the red cup and bring it over too."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Put the tray in the oven."
    style: human
    possible: false
    lacks: [oven]
  - say: "Could you move any three cups onto the dining table, using the tray?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Don't touch the tray. Just move the red cup to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: tray}, place: source-table}
  - say: "Put the green mug on the dining table, in the middle of the long side."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put the blue cup on the side of the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Tell me how many cups are on the kitchen table."
    style: human
    possible: false
    lacks: [tell, speak, talk]
  - say: "Set the table using the tray: three cups first, then the last one on its own."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Could you check what's on the kitchen table? Look at each cup."
    style: human
    possible: true
    expect:
      - perceived: {type: cup}
  - say: "After you've put the red mug on the tray, drive to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - at: destination-table
  - say: "Put the red mug in the drawer."
    style: human
    possible: false
    lacks: [drawer]
  - say: "Please take two mugs, the red and the yellow, and put them on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Stick all the mugs over on the other table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "move the green cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Find the cup on the left end of the kitchen table."
    style: human
    possible: true
    expect:
      - perceived: {type: cup}
  - say: "Water the plants."
    style: human
    possible: false
    lacks: [plants, plant, water]
  - say: "Please could you take the yellow mug to the dining table and place it in front of one of the chairs?"
    style: human
    possible: false
    lacks: [chair, chairs]
  - say: "Take the red cup to the dining table and place it on the corner nearest the kitchen table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Put the tray on the dining table, then fill it with as many cups as it can hold."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup}, place: tray, count: 3}
  - say: "Bring the yellow mug to me in the bedroom."
    style: human
    possible: false
    lacks: [me, person, bedroom, you]
  - say: "I'd like the kitchen table cleared - take all the cups to the dining table, and the tray too."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "Move the cups to the dining table, except leave the red and blue ones."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: source-table}
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "go to the source table and pick up the tray"
    style: template
    possible: true
    expect:
      - at: source-table
      - holding: {type: tray}
  - say: "Could you put the blue one in the centre of the kitchen table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: source-table}
  - say: "Sing a song while you set the table."
    style: human
    possible: false
    lacks: [sing, song]
  - say: "Get the tray and put the green and blue mugs on it."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "Could you be a dear and move the red mug to the other table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Put the two cups nearest you on the tray."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 2}
  - say: "Put the cups on both trays."
    style: human
    possible: false
    lacks: [trays, "second tray", "one tray"]
  - say: "put the yellow cup on the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Go stand in front of the kitchen table."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Okay so first grab the green cup, then put it down on the dining table, and then go back and get the yellow one and do the same."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "Serve the cake on the dining table."
    style: human
    possible: false
    lacks: [cake]
  - say: "Set just two places at the dining table, using the red and the green cups."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "I'm about to lay the table - could you start by bringing the tray over to the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "take the red cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Put five cups on the dining table."
    style: human
    possible: false
    lacks: [five, "four cups", "only four"]
  - say: "Move the green mug a bit closer to the edge of the kitchen table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: source-table}
  - say: "Pick up the cup on the far right and keep holding it while you drive to the dining table."
    style: human
    possible: true
    expect:
      - holding: {type: cup}
      - at: destination-table
  - say: "Put the spoons next to the cups."
    style: human
    possible: false
    lacks: [spoon, spoons, cutlery]
  - say: "Put the mugs on the dining table, two on each side."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Please take one of the cups to the dining table and leave the rest."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
      - on: {object: {type: cup}, place: source-table, count: 3}
  - say: "find the green cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "Put the red cup on the tray, then close the lid."
    style: human
    possible: false
    lacks: [lid, close]
  - say: "Switch on the kettle."
    style: human
    possible: false
    lacks: [kettle, switch]
  - say: "Red mug on the tray, blue mug on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Carry all four mugs in your gripper at once."
    style: human
    possible: false
    lacks: [gripper, "at once", "one at a time", "one object"]
  - say: "Tray to the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "Go upstairs and fetch the spare mugs."
    style: human
    possible: false
    lacks: [upstairs, stairs, spare]
  - say: "Set table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "Find cups."
    style: human
    possible: true
    expect:
      - perceived: {type: cup}
  - say: "Wake up my husband."
    style: human
    possible: false
    lacks: [husband, person]
  - say: "Okay robot, here's what I need: go over to the kitchen table, put the red and blue mugs on the tray, take the tray to the dining table, then come back and fetch the green one by itself."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "My sister and I are having a chat at the dining table later; could you put two cups out for us, the yellow one and the blue one?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "If you wouldn't mind, pop the tray on the dining table and put the red cup on it."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "Turn around. Walk toward the table with the mugs on it. Pick up the red mug closest to the tray. Turn around again, go to the other table and put the mug down on the corner."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Walk across the room to the dining table, turn to face it, then come back to the kitchen table."
    style: human
    possible: true
    expect:
      - at: source-table
  - say: "Pick up the green mug from beside the tray, turn around, walk to the dining table, and set the mug on the edge closest to you."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Move the red cup to the blue table."
    style: template
    possible: false
    lacks: ["blue table"]
  - say: "pick up the glass bowl"
    style: template
    possible: false
    lacks: [glass, bowl]
  - say: "open the window"
    style: template
    possible: false
    lacks: [window, open]
  - say: "Gonna need the yellow and red mugs on the dining table, thanks a bunch."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Could you take the blue cup, the one nearest the tray, and leave it at the far corner of the dining table?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "Feed the cat, would you?"
    style: human
    possible: false
    lacks: [cat, feed]
  - say: "Please take the other three cups to the dining table but keep the red one here on the kitchen table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
      - on: {object: {type: cup, color: red}, place: source-table}
  - say: "Have a look around the kitchen table for the green mug and then pick it up."
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
      - holding: {type: cup, color: green}
  - say: "Put the eight mugs on the dining table."
    style: human
    possible: false
    lacks: [eight, "four cups", "only four"]
  - say: "Shift the tray over to the dining table, love."
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
