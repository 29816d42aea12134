# Commands to a home robot in the kitchen scene, as different people would say them: the second
# development split. It was written as the held-out split (by someone who had not seen the grammar), but
# once its misses had been listed (bench_language.py --list) it was no longer held out, so it became
# development data that whoever improves the English reader may read, as dev.yaml. The held-out split is
# benchmarks/commands/heldout.yaml, written blind and added by the lead; nobody improving the reader reads
# it. The entries' format is described at the top of dev.yaml.
commands:
  # -- template style, possible -----------------------------------------------------------------------
  - say: "move the blue cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "move the green cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "move the yellow cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the green cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "put the yellow cup on the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "put the tray on the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "pick up the yellow cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "pick up the tray"
    style: template
    possible: true
    expect:
      - holding: {type: tray}
  - say: "pick up the blue cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "go to the other table"
    style: template
    possible: true
    expect:
      - at: destination-table
  - say: "go to the destination table"
    style: template
    possible: true
    expect:
      - at: destination-table
  - say: "find the red cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "find the green cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "find the tray"
    style: template
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "bring the blue cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "bring the green cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "carry the red cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "carry the tray to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "take the green cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "take the blue cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "place the red cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "place the green cup on the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "grasp the yellow cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "grasp the red cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "set the table for four"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "set the table for three using the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "move the cups to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put the blue cup on the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "transport the yellow cup to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "bring the cups to the dining table using the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "move the tray to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "move the red cup to the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "put the red cup on the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "put the yellow cup on the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "pick up the red cup"
    style: template
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "find the blue cup"
    style: template
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "bring the yellow cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "carry the blue cup to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "take the tray to the other table"
    style: template
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "set the table for four using the tray"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "move two cups to the dining table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "grasp the tray"
    style: template
    possible: true
    expect:
      - holding: {type: tray}
  - say: "transport the red cup to the destination table"
    style: template
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}

  # -- human style, possible --------------------------------------------------------------------------
  - say: "robot fetch the red mug and set it down on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "hey there could you shift the blue cup over to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "yo robot snag the green cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "please fetch the yellow mug and deliver it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "ok so um take the uh the red cup and uh put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "so like can you move the green mug to the other table thanks"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "the yellow mug should be on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "I want the blue cup on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "it'd be great if you could put the red cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "would you kindly carry the green cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "mind putting the blue mug on the serving tray?"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "excuse me robot, the yellow cup needs to go to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "robot, be a dear and put the yellow mug on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "okay robot, time to set the table for two"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "let's get the red cup onto the dining table shall we"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "Pepper, move the blue cup to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "hey tiago go to the dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "what I need you to do is take the blue cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "don't forget to put the blue cup on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "you're gonna take the green cup to the dining table ok"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "i wanna see the red cup on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "could ya bring the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "red cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "red mug, dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "blue cup on tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "tray to other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "grab yellow cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "Go to the dining table."
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "PUT THE GREEN CUP ON THE DINING TABLE"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "Put the Red Cup onto the Dining Table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "could you go over to the other table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "head over to the dining table please"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "drive to the other table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "make your way to the dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "navigate to the destination table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "go to the kitchen table then to the dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "go over to the dining table and wait there"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "go to the table on your right"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "look at the green mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "have a look at the yellow cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
  - say: "locate the blue cup on the kitchen table"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
  - say: "try to spot the red mug"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: red}
  - say: "search for the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: tray}
  - say: "check on the green cup"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: green}
  - say: "find the yellow mug then grab it"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: yellow}
      - holding: {type: cup, color: yellow}
  - say: "look for the blue cup and when you find it put it on the tray"
    style: human
    possible: true
    expect:
      - perceived: {type: cup, color: blue}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "hold the green cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "lift the blue mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "get hold of the yellow cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "take the red cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "collect the green mug from the kitchen table"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "retrieve the blue cup from the source table"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "pick the yellow mug up"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "pick up the red cup off the kitchen table"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "grab the blue cup on the kitchen table and hold on to it"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: blue}
  - say: "stick the blue cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "pop the yellow mug onto the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "plonk the green cup down on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "set the red mug down on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "drop the blue cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "relocate the yellow cup to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "ferry the tray over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "load the red and blue cups onto the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "fill the tray with two cups"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 2}
  - say: "haul all four cups over to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "fetch two mugs and put them on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "put a couple of cups on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "take three of the mugs to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "move every cup to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "bring both the green and yellow cups to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "carry the red one and the blue one to the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put one cup on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 1}
  - say: "move a mug onto the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 1}
  - say: "put two cups on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 2}
  - say: "take the cups over to the dining table one at a time"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "clear all the cups off the kitchen table onto the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "carry all the cups to the other table on the serving tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "use the tray to bring the mugs to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "with the help of the tray move the cups to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "bring the blue cup to the dining table using the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "set the dining table for two people"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "lay the table for three"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 3}
  - say: "set up the dining table for four"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "set the table for two please and use the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "prepare the table for two"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: 2}
  - say: "after picking up the green cup, bring it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "when you've got the yellow mug, put it on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "first grab the red cup, then take it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "grab the blue cup then go to the dining table and put it there"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "go to the kitchen table pick up the green cup go to the dining table and put it down"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "take the red cup to the dining table and then bring the blue one there too"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the yellow cup on the tray and the green cup on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "move the red cup to the dining table, move the blue cup to the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - on: {object: {type: cup, color: blue}, place: tray}
  - say: "pick up the blue cup. put it on the dining table."
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "go fetch the green mug"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: green}
  - say: "come grab the red cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}
  - say: "go and get the yellow cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "go put the blue mug on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the green cup on the tray, then carry the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
      - on: {object: {type: tray}, place: destination-table}
  - say: "bring the red cup to the dining table and come back"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
      - at: source-table
  - say: "put the blue cup on the dining table and then return to the kitchen table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
      - at: source-table
  - say: "bring the green cup and the tray to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
      - on: {object: {type: tray}, place: destination-table}
  - say: "onto the tray, the green cup please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: tray}
  - say: "to the dining table, take the yellow mug"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "over to the other table with the red cup, please"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "there's a green cup on the kitchen table, bring it to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "you see the yellow mug? put it on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "the red cup, put it on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "move the green cup from the kitchen table to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "take the yellow mug off the kitchen table and put it on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "move the red cup from the source table over to the destination table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "my blue mug needs to go on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put your tray on the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "this green cup goes on the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "those cups need to go to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "take that yellow one to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "the large tray should go to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: tray}, place: destination-table}
  - say: "move the little blue cup to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the tea cup that is red on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: tray}
  - say: "bring the coffee cups to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
  - say: "put a coffee mug on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: tray, count: 1}
  - say: "put the green cup on the left side of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "put the yellow cup at the far end of the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: destination-table}
  - say: "set the red cup down at the edge of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "place the blue mug in the centre of the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "put the green mug on the corner of the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "take the red cup to the table on the right"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "grab the cup on the left"
    style: human
    possible: true
    expect:
      - holding: {type: cup}
  - say: "pick up the thing next to the tray"
    style: human
    possible: true
    expect:
      - holding: {}
  - say: "move one of the objects on the kitchen table to the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {}, place: destination-table, count: 1}
  - say: "grab an item off the source table"
    style: human
    possible: true
    expect:
      - holding: {}
  - say: "put the objects on the kitchen table onto the dining table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup}, place: destination-table, count: all}
      - on: {object: {type: tray}, place: destination-table}
  - say: "pick up teh yellow cup"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: yellow}
  - say: "put the blu cup on the dinning table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: blue}, place: destination-table}
  - say: "move the red cup to the dinig table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: red}, place: destination-table}
  - say: "bring the green cup ot the other table"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: green}, place: destination-table}
  - say: "goto the dining table"
    style: human
    possible: true
    expect:
      - at: destination-table
  - say: "can you put the yellow cpu on the tray"
    style: human
    possible: true
    expect:
      - on: {object: {type: cup, color: yellow}, place: tray}
  - say: "grab the red cup its on the kitchen table"
    style: human
    possible: true
    expect:
      - holding: {type: cup, color: red}

  # -- template style, impossible ---------------------------------------------------------------------
  - say: "bring the fork to the dining table"
    style: template
    possible: false
    lacks: fork
  - say: "put the green cup in the microwave"
    style: template
    possible: false
    lacks: microwave
  - say: "pick up the knife"
    style: template
    possible: false
    lacks: knife
  - say: "move the black cup to the other table"
    style: template
    possible: false
    lacks: black
  - say: "go to the bathroom"
    style: template
    possible: false
    lacks: bathroom
  - say: "put the bowl on the tray"
    style: template
    possible: false
    lacks: bowl
  - say: "take the glass to the dining table"
    style: template
    possible: false
    lacks: glass
  - say: "find the bottle"
    style: template
    possible: false
    lacks: bottle
  - say: "open the fridge"
    style: template
    possible: false
    lacks: fridge
  - say: "carry the pink cup to the dining table"
    style: template
    possible: false
    lacks: pink
  - say: "put the red cup on the shelf"
    style: template
    possible: false
    lacks: shelf
  - say: "set the table for eight"
    style: template
    possible: false
    lacks: [eight, "8"]
  - say: "move the chair to the dining table"
    style: template
    possible: false
    lacks: chair
  - say: "bring the spoon to the other table"
    style: template
    possible: false
    lacks: spoon
  - say: "put the blue cup in the sink"
    style: template
    possible: false
    lacks: sink
  - say: "pick up the plate"
    style: template
    possible: false
    lacks: plate
  - say: "move the white cup to the dining table"
    style: template
    possible: false
    lacks: white
  - say: "go to the office"
    style: template
    possible: false
    lacks: office
  - say: "put the yellow cup in the cupboard"
    style: template
    possible: false
    lacks: cupboard

  # -- human style, impossible ------------------------------------------------------------------------
  - say: "robot can you fetch me a spoon"
    style: human
    possible: false
    lacks: spoon
  - say: "uh put the red cup in the um the fridge"
    style: human
    possible: false
    lacks: fridge
  - say: "could you open the cupboard"
    style: human
    possible: false
    lacks: cupboard
  - say: "take the blue cup to the kitchen sink"
    style: human
    possible: false
    lacks: sink
  - say: "bring the green mug to the living room"
    style: human
    possible: false
    lacks: living room
  - say: "go to the bedroom"
    style: human
    possible: false
    lacks: bedroom
  - say: "put the yellow cup in the dishwasher please"
    style: human
    possible: false
    lacks: dishwasher
  - say: "the purple mug goes on the dining table"
    style: human
    possible: false
    lacks: purple
  - say: "I need the white cup on the other table"
    style: human
    possible: false
    lacks: white
  - say: "grab the orange cup off the kitchen table"
    style: human
    possible: false
    lacks: orange
  - say: "pls bring the sugar bowl to the dining table"
    style: human
    possible: false
    lacks: [sugar, bowl]
  - say: "give the blue cup to mom"
    style: human
    possible: false
    lacks: [mom, person, nobody]
  - say: "hand the tray to the guest"
    style: human
    possible: false
    lacks: [guest, person, nobody]
  - say: "take the red mug to Sarah"
    style: human
    possible: false
    lacks: [sarah, person, nobody]
  - say: "pour some water into the red cup"
    style: human
    possible: false
    lacks: [water, pour]
  - say: "make me a cup of coffee"
    style: human
    possible: false
    lacks: coffee
  - say: "wash the green cup"
    style: human
    possible: false
    lacks: [wash, sink, water]
  - say: "turn off the lights"
    style: human
    possible: false
    lacks: light
  - say: "close the drawer"
    style: human
    possible: false
    lacks: drawer
  - say: "put the plates on the dining table"
    style: human
    possible: false
    lacks: plate
  - say: "set the table with knives and forks"
    style: human
    possible: false
    lacks: [knife, knives, fork]
  - say: "after you get the napkins put them on the table"
    style: human
    possible: false
    lacks: napkin
  - say: "bring the teapot over to the dining table"
    style: human
    possible: false
    lacks: teapot
  - say: "put the blue cup on the stove"
    style: human
    possible: false
    lacks: stove
  - say: "move the red cup to the coffee table"
    style: human
    possible: false
    lacks: coffee table
  - say: "go to the kitchen counter"
    style: human
    possible: false
    lacks: counter
  - say: "fetch the remote from the sofa"
    style: human
    possible: false
    lacks: [remote, sofa]
  - say: "put the cups in the cabinet"
    style: human
    possible: false
    lacks: cabinet
  - say: "set the table for ten people"
    style: human
    possible: false
    lacks: [ten, "10"]
  - say: "bring all six mugs to the dining table"
    style: human
    possible: false
    lacks: [six, "6"]
  - say: "take the fifth cup to the other table"
    style: human
    possible: false
    lacks: [fifth, "5"]
  - say: "pick up the second tray"
    style: human
    possible: false
    lacks: [second, "2"]
  - say: "put the red cup on the third table"
    style: human
    possible: false
    lacks: [third, "3"]
  - say: "go to the garage and get the toolbox"
    style: human
    possible: false
    lacks: [garage, toolbox]
  - say: "carry the laptop to the dining table"
    style: human
    possible: false
    lacks: laptop
  - say: "put the green cup in the box"
    style: human
    possible: false
    lacks: box
  - say: "open the door"
    style: human
    possible: false
    lacks: door
  - say: "hey robot put the yellow cup on the window sill"
    style: human
    possible: false
    lacks: [window, sill]
  - say: "throw the red cup in the trash"
    style: human
    possible: false
    lacks: trash
  - say: "put the flowers on the dining table"
    style: human
    possible: false
    lacks: flower
  - say: "the vase needs to go on the other table"
    style: human
    possible: false
    lacks: vase
  - say: "could u grab the salt and pepper"
    style: human
    possible: false
    lacks: [salt, pepper]
  - say: "robot, follow me"
    style: human
    possible: false
    lacks: [me, person, nobody, follow]
  - say: "bring the brown mug to the dining table"
    style: human
    possible: false
    lacks: brown
  - say: "put the glass of milk on the tray"
    style: human
    possible: false
    lacks: [glass, milk]
  - say: "go to the hallway"
    style: human
    possible: false
    lacks: hallway
  - say: "hey can you grab me the ketchup"
    style: human
    possible: false
    lacks: ketchup
  - say: "put the green mug next to the toaster"
    style: human
    possible: false
    lacks: toaster
  - say: "um bring the red cup to the uh the sofa"
    style: human
    possible: false
    lacks: sofa
  - say: "set the table for two with the plates"
    style: human
    possible: false
    lacks: plate
  - say: "put the broken cup in the bin"
    style: human
    possible: false
    lacks: [bin, broken]
  - say: "take the grey mug to the other table"
    style: human
    possible: false
    lacks: [grey, gray]
