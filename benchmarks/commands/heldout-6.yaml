# Held-out commands written blind on 2026-12-25 (fifth stop), from the kitchen scene file and this format only.
# Styles: situated human requests (children, elderly, non-native, dictation, phone typing, polite, terse,
# British, American), plain template imperatives, and impossible requests.
# Nobody improving the reader read it before its figure was taken.
# The 43 commands that another split (dev*.yaml, heldout.yaml) also holds, word for word, were taken out.
commands:
- say: can you pick up the tray and hold it
  style: human
  possible: true
  expect:
  - holding:
      type: tray
- say: move the blue cup to the other table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: Move the blue mug, then the rest of them, to the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: can u find the blu mug
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: blue
- say: sing me a song while you work
  style: human
  possible: false
  lacks:
  - sing
  - song
  - speak
- say: Grab the red one.
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: red
- say: fill the green cup with water
  style: human
  possible: false
  lacks:
  - water
  - fill
- say: Could you pop the red mug on the dining table, ta.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: 'On the tray: yellow, blue. On the dining table: red.'
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: robot now drive to the other table vroom vroom
  style: human
  possible: true
  expect:
  - at: destination-table
- say: Whack the green cup on the end of the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: I need the blue mug over on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: Would you move two mugs, the red one and the yellow one, to the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: ROBOT! red mug, dining table, please!
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: Please, when you have a moment, bring the tray over to the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: put all the colours on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: could you wipe the dining table down
  style: human
  possible: false
  lacks:
  - wipe
- say: put the plates out on the dining table
  style: human
  possible: false
  lacks:
  - plate
  - plates
- say: The blue cup is in the wrong place, it belongs on the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: Would you mind moving the red and green mugs to the dining table, please?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: Take the cup closest to you to the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 1
- say: okay first the yellow cup goes on the tray then the tray goes to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
  - 'on':
      object:
        type: tray
      place: destination-table
- say: pick up the grren cup
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: green
- say: Where is being the red cup?
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: red
- say: Please hold the blue cup for a moment.
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: blue
- say: Show me you can put the green cup on the tray and carry the tray to the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: tray
  - 'on':
      object:
        type: tray
      place: destination-table
- say: can you carry the tray like a waiter
  style: human
  possible: true
  expect:
  - holding:
      type: tray
- say: robot give the kids their cups
  style: human
  possible: false
  lacks:
  - person
  - kids
  - children
- say: Please, the red cup, you move to other table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: put the blue cup on the on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
- say: Can you grab the green mug and set it down on the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: take the tray to the destination table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Pop the yellow mug on the tray, love.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
- say: Would you be so kind as to carry the tray over to the dining table, dear?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Would it be possible to move the tray to the other table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: open the fridge and get the milk out
  style: human
  possible: false
  lacks:
  - fridge
  - milk
  - open
- say: navigate to the other table
  style: template
  possible: true
  expect:
  - at: destination-table
- say: Let's see what you can do. Pick up the yellow mug.
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: yellow
- say: um can you uh take the green the green cup to the other table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: pour the juice into the red cup
  style: human
  possible: false
  lacks:
  - juice
  - pour
- say: put the red cup on the side of the dining table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: robot robot can you find the yellow cup its hiding
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: yellow
- say: Have a look for the blue mug, it's somewhere on the kitchen table.
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: blue
- say: The green one's mine, leave it, but take the others to the other table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: source-table
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 3
- say: What about taking the blue and the yellow cups to the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: move the tray to the other table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: go to kitchen tabel
  style: human
  possible: true
  expect:
  - at: source-table
- say: Four of us are having tea at the dining table - could you put out a mug for each of us?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Pick up the second tray.
  style: human
  possible: false
  lacks:
  - second tray
  - second
- say: Head over to the dining table.
  style: human
  possible: true
  expect:
  - at: destination-table
- say: Go ahead and put the yellow mug on the tray.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
- say: Would you mind fetching the tray for me and putting it on the dining table? My hands aren't what they used to be.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: mum says the green cup has to go on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: Cook dinner for us tonight.
  style: human
  possible: false
  lacks:
  - cook
  - dinner
- say: move one cup to the dining table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 1
- say: Hand the cups round to the guests.
  style: human
  possible: false
  lacks:
  - guest
  - guests
  - person
- say: The dining table has four places and no cups yet.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: okay so put the put the blue mug on the tray and then the yellow one too thanks
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
- say: Be a star and fetch the green mug over to the other table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: You put the wrong one on the tray last time. I want the BLUE mug on the tray, not the green one.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
  - 'on':
      object:
        type: cup
      place: tray
      count: 1
- say: warm the mugs up in the microwave
  style: human
  possible: false
  lacks:
  - microwave
- say: May I ask you to pick up the tray, please?
  style: human
  possible: true
  expect:
  - holding:
      type: tray
- say: find the yellow cup and pick it up
  style: template
  possible: true
  expect:
  - holding:
      type: cup
      color: yellow
  - perceived:
      type: cup
      color: yellow
- say: Can you take the tray over to the dining table real quick?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Put the mug furthest from you on the tray.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: tray
      count: 1
- say: Now then, robot, I'd like the blue and the green cups put out on the dining table, if you please.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: 'Test: look for the tray.'
  style: human
  possible: true
  expect:
  - perceived:
      type: tray
- say: Stick the tray at the corner of the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Just hold onto the green cup for now.
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: green
- say: hey robot get the spoons out
  style: human
  possible: false
  lacks:
  - spoon
  - spoons
  - cutlery
- say: Red to the dining table, green to the dining table, blue on the tray.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
- say: carry all the cups to the other table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: robot can you put the blue cup on the tray pleeease
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
- say: 'Let''s test you: go to the dining table.'
  style: human
  possible: true
  expect:
  - at: destination-table
- say: put the white mug on the tray
  style: human
  possible: false
  lacks:
  - white
- say: Stop moving the yellow one, I only asked for the green mug on the other table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
  - 'on':
      object:
        type: cup
        color: yellow
      place: source-table
- say: can you open the window its hot
  style: human
  possible: false
  lacks:
  - window
  - open
- say: Would you kindly set the table for four, using that tray?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Leave the red one but move every other mug to the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: source-table
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 3
- say: Tray. Dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: feed the cat pls
  style: human
  possible: false
  lacks:
  - cat
  - feed
- say: take the yellow cup
  style: template
  possible: true
  expect:
  - holding:
      type: cup
      color: yellow
- say: make the cups go to the other table!
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: k now take tray over to other table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: look for the yellow cup
  style: template
  possible: true
  expect:
  - perceived:
      type: cup
      color: yellow
- say: carry the fifth cup over to the other table
  style: human
  possible: false
  lacks:
  - fifth
  - five
- say: Hey, can you go ahead and set the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: grab the teapot
  style: human
  possible: false
  lacks:
  - teapot
- say: carry the yellow cup to the destination table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: Robot, the green cup put on tray, please.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: tray
- say: clean up the spilled milk by the dining table
  style: human
  possible: false
  lacks:
  - milk
  - clean
  - wipe
- say: move the green cup and the yellow cup to the destination table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: Could you please go to the dining table? Thank you.
  style: human
  possible: true
  expect:
  - at: destination-table
- say: Can you move the red cup to the dining table and then back to the kitchen table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: source-table
  - perceived:
      type: cup
      color: red
- say: Pass me the yellow mug, I'm right here.
  style: human
  possible: false
  lacks:
  - person
  - me
  - you
  - pass
- say: If it's not too much trouble, could you take the green cup to the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: water the plants on the windowsill
  style: human
  possible: false
  lacks:
  - plant
  - plants
  - water
  - windowsill
- say: Could you find my red mug? I can't see it from here.
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: red
- say: Take the red mug to the dining table, then the rest of them too.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: look 4 the red one
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: red
- say: put the mugs up on the shelf
  style: human
  possible: false
  lacks:
  - shelf
- say: Robot, please you take the brown cup to the other table.
  style: human
  possible: false
  lacks:
  - brown
- say: Move the blue mug onto the end of the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: could the red mug go on the other table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: the red one the red mug put it on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: tray
- say: Again? No. The red cup goes to the DINING table, not the kitchen table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: let's play restaurant! take the tray to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Take the yellow cup and set it down at the corner of the other table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: put the red cup and the blue cup on the tray
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: tray
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
- say: Right then, take the tray through to the dining table, would you?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Shift the red and blue mugs onto the dining table, cheers.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: my back's bad today so could you carry the mugs to the dining table for me, one at a time is fine
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Put the green cup in the drawer.
  style: human
  possible: false
  lacks:
  - drawer
- say: take the laptop off the dining table
  style: human
  possible: false
  lacks:
  - laptop
- say: Every cup except the yellow one to the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 3
  - 'on':
      object:
        type: cup
        color: yellow
      place: source-table
- say: let's play a game! put the red cup and the blue cup on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: tray
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
- say: fold the napkins and put them by the cups
  style: human
  possible: false
  lacks:
  - napkin
  - napkins
  - fold
- say: put a fifth place at the dining table
  style: human
  possible: false
  lacks:
  - fifth
  - five
- say: Can you put the yellow cup on the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: Is the green cup still on the kitchen table? Have a look for me, would you.
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: green
- say: Put the bottle on the tray, please.
  style: human
  possible: false
  lacks:
  - bottle
- say: Red, green, blue - those three on the tray, please.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: tray
  - 'on':
      object:
        type: cup
        color: green
      place: tray
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
- say: The cups red and yellow, please carry to the other table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: climb up onto the kitchen table
  style: human
  possible: false
  lacks:
  - climb
- say: Move cups on the tray, three pieces, and after carry tray to dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: tray
      count: 3
  - 'on':
      object:
        type: tray
      place: destination-table
- say: dance for me robot!
  style: human
  possible: false
  lacks:
  - dance
- say: Guests arriving, quick! Mugs to the dining table!
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Could the green mug go on the tray?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: tray
- say: Kindly carry the blue mug to the other table, thanks ever so much.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: Put all the cups on the dining table, okay?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: u can take all cups to the dinning table now
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Before I come down, please go to the kitchen table, put the red and green mugs on the tray, carry the tray to the dining table, then come back and fetch the blue mug too.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Ugh, just put the cups on the dining table, all of them this time.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Please put the cup of blue colour in middle of dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: You can pick the blue cup up, yes?
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: blue
- say: the yellow cup is sad it wants to go to the other table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: Could you put the red mug on the tray whilst I sort the rest?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: tray
- say: Put the wine glasses on the dining table.
  style: human
  possible: false
  lacks:
  - glass
  - glasses
  - wine
- say: Just two of us tonight, so two mugs on the dining table please, the red and the blue
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 2
- say: hey the dining table looks bare and the guests are here in ten minutes, can you set it with the four mugs
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: I'm not so steady on my feet these days. Could you fetch the yellow mug across to the dining table for me?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: robot, find the green cup! ready, go!
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: green
- say: Put my cup, the green one, by my place at the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: is the green cup on the kitchen table? if it is, carry it to the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: um put the cups in the sink
  style: human
  possible: false
  lacks:
  - sink
- say: Put the cups on the coffee table.
  style: human
  possible: false
  lacks:
  - coffee table
- say: Put the red cup inside the green cup.
  style: human
  possible: false
  lacks:
  - stack
  - inside
  - into
- say: move the cups to the dining table but leave the red one where it is
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 3
  - 'on':
      object:
        type: cup
        color: red
      place: source-table
- say: Walk over to the kitchen table. Pick up the yellow mug. Turn around and go to the dining table. Put the mug down.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: Last time you dropped it. Carry the yellow mug carefully to the other table this time.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: Can you spot the green mug anywhere?
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: green
- say: Sorry to bother you, could you put two cups on the tray?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: tray
      count: 2
- say: put the green cup in the middle of the dining table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: can the yellow cup go for a ride on the tray
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
- say: Would you be a dear and take the red cup over to the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: Cups on tray, three.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: tray
      count: 3
- say: cn u move the red cup 2 the dining tbl
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: Set the dining table for four, use the tray
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: locate the blue cup
  style: template
  possible: true
  expect:
  - perceived:
      type: cup
      color: blue
- say: Take two of the cups to the dining table, any two.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 2
- say: The tray should be over at the dining table, not here.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: find the green cup and uh pick it up
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: green
  - perceived:
      type: cup
      color: green
- say: the green mug should be on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: Grab the blue mug and put it on the dining table, would ya?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: can you set the table now
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: bring the napkins to the dining table
  style: human
  possible: false
  lacks:
  - napkin
  - napkins
- say: Hold the red and the blue mugs in your gripper at the same time.
  style: human
  possible: false
  lacks:
  - one
  - two
  - gripper
  - both
- say: Search the green mug please.
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: green
- say: Please you can bring the yellow cup on the other table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: Right, pop three of the mugs on the tray and take it through to the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: tray
      count: 3
  - 'on':
      object:
        type: tray
      place: destination-table
- say: red + blue on the other table thx
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: Make the table ready, four cups on the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Take the mugs through, all of them, there's a good robot.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Go to the fridge.
  style: human
  possible: false
  lacks:
  - fridge
- say: Please take the empty tray over to the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: I've got my arm in a sling, so you'll have to carry the yellow and blue mugs to the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: move the chairs up to the dining table
  style: human
  possible: false
  lacks:
  - chair
  - chairs
- say: I can't get up right now - could you carry the red mug over to the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: I can't reach the kitchen table from my wheelchair; could you move the red mug over to the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: I'm setting up breakfast for one, I just need a single mug at the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 1
- say: pls put yellow mug on tray thx
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
- say: 1) red mug on tray 2) blue mug on tray 3) tray to dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: tray
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
  - 'on':
      object:
        type: tray
      place: destination-table
- say: hand me the tray would ya
  style: human
  possible: false
  lacks:
  - person
  - me
  - you
  - hand
- say: Just the yellow one on the tray, dear, nothing else.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
  - 'on':
      object:
        type: cup
      place: tray
      count: 1
- say: pick up the yellow cup and put it on the dining table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
- say: carry the cups into the living room
  style: human
  possible: false
  lacks:
  - living room
- say: put the cups away in the cupboard
  style: human
  possible: false
  lacks:
  - cupboard
- say: 'Okay, plan for this morning: four of us for breakfast, so I''d like all four mugs out on the dining table, two on each side, and use the tray so it''s fewer trips, thanks.'
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: move the red mug to the other table and the green mug also to the other table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: Please go over to the kitchen table and wait there.
  style: human
  possible: true
  expect:
  - at: source-table
- say: set the table 4 four ppl pls
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Take the tray and put him on the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Robot, please you take blue cup and put on dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: robot put the red cup on the dining table period
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: now pick up the red one and hold it up high
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: red
- say: take the tray to the kitchen counter
  style: human
  possible: false
  lacks:
  - counter
- say: where did the tray go?
  style: human
  possible: true
  expect:
  - perceived:
      type: tray
- say: tray w/ 2 cups to dining table pls
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
  - 'on':
      object:
        type: cup
      place: tray
      count: 2
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 2
- say: race to the dining table!
  style: human
  possible: true
  expect:
  - at: destination-table
- say: put green mug on dining tbl pls
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: Can you lay the table for four? Use the tray if you like.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Put the red cup on the third table.
  style: human
  possible: false
  lacks:
  - third
  - third table
- say: lay out the forks and knives for four
  style: human
  possible: false
  lacks:
  - fork
  - knife
  - knives
  - cutlery
- say: All cups, other table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: put all eight cups on the tray
  style: human
  possible: false
  lacks:
  - eight
  - '8'
- say: Put the cup nearest to you on the tray.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: tray
      count: 1
- say: 'Three things: go to the kitchen table, pick up the green mug, take it to the dining table.'
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: Find yellow.
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: yellow
- say: Put the orange mug next to the blue one.
  style: human
  possible: false
  lacks:
  - orange
- say: Yellow and red, dining table, go.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: call mum and tell her dinner's ready
  style: human
  possible: false
  lacks:
  - call
  - phone
  - speak
  - mum
  - person
- say: Blue cup, tray.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
- say: er where is the yellow mug
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: yellow
- say: Locate the blue cup on the kitchen table and place it on the dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: Could you load two mugs onto the tray and bring it to the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: tray
      count: 2
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Green to tray.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: tray
- say: put the pink cup away
  style: human
  possible: false
  lacks:
  - pink
- say: 'For the third time: pick up the tray.'
  style: human
  possible: true
  expect:
  - holding:
      type: tray
- say: simon says pick up the blue cup
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: blue
- say: Is there a red mug? Can you find it?
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: red
- say: Okay, now drive back to the kitchen table.
  style: human
  possible: true
  expect:
  - at: source-table
- say: throw the yellow cup away
  style: human
  possible: false
  lacks:
  - throw
  - bin
  - trash
- say: I want the red cup on the big table where we eat
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: um so can you like move the blue mug to the um the other table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: I'm sitting at the dining table and I don't have a mug.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 1
- say: Pick up the tray and hang on to it a sec.
  style: human
  possible: true
  expect:
  - holding:
      type: tray
- say: move the blue cup to the end of the dining table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: hey robot set the dining table please thank you
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Take your time, but would you carry the cups to the dining table one by one?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: give the blue mug to grandma please
  style: human
  possible: false
  lacks:
  - person
  - grandma
- say: 'Morning plan: first go to the kitchen table, pick up the red mug and put it on the tray, then do the same with the green one, then take the tray to the dining table and put both mugs at their places
    there'
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
  - 'on':
      object:
        type: cup
        color: green
      place: destination-table
- say: carry the black cup to the dining table
  style: human
  possible: false
  lacks:
  - black
- say: go to the dining table comma then come back to the kitchen table
  style: human
  possible: true
  expect:
  - at: source-table
- say: I want that you move all cups to dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Put all four cups on the tray at once and carry it over.
  style: human
  possible: false
  lacks:
  - three
  - capacity
  - fit
  - four
- say: I'd be grateful if you could set the dining table with all the cups.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: Move one of the cups to the other table, whichever is easiest.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 1
- say: Show me you can pick up the tray.
  style: human
  possible: true
  expect:
  - holding:
      type: tray
- say: pls grab the tray
  style: human
  possible: true
  expect:
  - holding:
      type: tray
- say: hey! grab the blue cup!
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: blue
- say: dinner's done, we only need the tray over at the dining table to start clearing
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: The yellow one goes on the dining table, the others stay here on the kitchen table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
  - 'on':
      object:
        type: cup
      place: source-table
      count: 3
- say: Go to the kitchen table, pick up the tray, carry it to the dining table and set it down at the end.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Blue one, dining table.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
- say: move yelow cup to tray
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
- say: Quick, go to the dining table!
  style: human
  possible: true
  expect:
  - at: destination-table
- say: hold the red cup
  style: template
  possible: true
  expect:
  - holding:
      type: cup
      color: red
- say: Make me a cup of tea, love.
  style: human
  possible: false
  lacks:
  - tea
  - make
- say: Pick up red.
  style: human
  possible: true
  expect:
  - holding:
      type: cup
      color: red
- say: Could you pop the green mug on the tray, please?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: green
      place: tray
- say: Please could you look for the yellow cup on the kitchen table?
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: yellow
- say: can you put the purple mug on the dining table
  style: human
  possible: false
  lacks:
  - purple
- say: Can you see the blue mug?
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: blue
- say: place the blue cup on the tray
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
- say: put both trays on the dining table
  style: human
  possible: false
  lacks:
  - trays
  - second
  - both
- say: put the sixth mug next to the others
  style: human
  possible: false
  lacks:
  - sixth
  - six
- say: wash the cups pls
  style: human
  possible: false
  lacks:
  - wash
- say: the blue and the yellow mugs, on the tray, then the tray on the dining table, thank you kindly
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: tray
  - 'on':
      object:
        type: cup
        color: yellow
      place: tray
  - 'on':
      object:
        type: tray
      place: destination-table
- say: put the tray at the corner of the dining table
  style: template
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: no not the green one, I said the BLUE cup goes on the dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: blue
      place: destination-table
  - 'on':
      object:
        type: cup
        color: green
      place: source-table
- say: Please go at the dining table.
  style: human
  possible: true
  expect:
  - at: destination-table
- say: turn on the lights in here
  style: human
  possible: false
  lacks:
  - light
  - lights
  - switch
  - turn on
- say: Red mug. Dining table. Now.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: destination-table
- say: take the tray to the dining table no wait actually just pick it up
  style: human
  possible: true
  expect:
  - holding:
      type: tray
- say: look for the red cup please
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: red
- say: Can you check if the blue cup is on the kitchen table?
  style: human
  possible: true
  expect:
  - perceived:
      type: cup
      color: blue
- say: I should like all four cups set out on the dining table before my daughter arrives.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: all
- say: srry i meant the yellow one not the red one, yellow to dining table
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: yellow
      place: destination-table
  - 'on':
      object:
        type: cup
        color: red
      place: source-table
- say: from over here - can you get the tray to the dining table?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Try moving three cups to the other table in one go with the tray.
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
      place: destination-table
      count: 3
  - 'on':
      object:
        type: tray
      place: destination-table
- say: Would you please place the red mug on the tray?
  style: human
  possible: true
  expect:
  - 'on':
      object:
        type: cup
        color: red
      place: tray
