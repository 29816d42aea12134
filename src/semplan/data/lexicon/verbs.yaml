# semplan's verbs by meaning (after VerbNet's classes): each class names the GUM process type and the
# value its semspecs carry, and lists its members (base forms: "picks", "picked", "picking" are derived;
# a member may be a phrase, "pick up"). Optional per class:
#   alone:   [process type, value] the verb means with no place ("take the cup": pick it up), or
#            speaker: with no place the thing goes to the speaker ("bring the cup": to me)
#   places:  directional: only "to / onto / into / towards ..." give it a place ("take the cup on the
#            table" is the cup that is on the table); any (the default): every spatial preposition
#   object:  source: the verb's object is where things are taken from ("clear the table": all on it);
#            destination: where things go, its "with" phrase what goes there ("fill the tray with cups")
#   refuse:  the verb is understood but no plan does it: the refusal says why
# A user lexicon may add a `classes` section of the same form, or single `verbs` entries.
classes:
  set-table:                     # preparing the table for people (the paper's "set the table")
    process: dispositivematerialaction
    value: set
    members: [set, set up, lay, prepare, ready, get ready]
  put-9.1:                       # putting a thing somewhere
    process: affectingspatialaction
    value: put
    members: [put, put down, set down, lay down, sit, stand, leave, drop, drop off, rest, pop, stick, stash,
              store, stow, keep, deposit, dump, throw, toss, load, unload, return, put back, bring back,
              take back, plonk, plonk down, plop, plop down, chuck, place down, settle, plunk, plunk down, bung, lob,
              pile, heap, set out, put out, lay out, deposit down, park down, dump down, perch, nestle, tuck, add]
  place-9.1:
    process: affectingspatialaction
    value: place
    members: [place, position, arrange, line up]
  slide-11.2:                    # moving a thing to another place
    process: affectingspatialaction
    value: move
    members: [move, transport, relocate, transfer, shift, slide, push, switch, swap, rearrange, shove, nudge, budge,
              drag, pull, tug, scooch, scootch, inch, shunt, jostle, reposition, migrate, redistribute]
  bring-11.3:                    # bringing a thing to a place or a person
    process: affectingspatialaction
    value: bring
    alone: speaker
    places: directional
    members: [bring, deliver, give, hand, hand over, pass, serve, bring over]
  fetch-13.5.1:                  # getting a thing (and bringing it, when a place is said)
    process: affectingspatialaction
    value: bring
    alone: [dispositivematerialaction, pick]
    places: directional
    members: [fetch, get, retrieve, collect, obtain, go get, go fetch, go grab]
  carry-11.4:
    process: affectingspatialaction
    value: carry
    places: directional
    members: [carry, haul, lug, cart, ferry, convey, wheel, tote, shuttle, schlep, shlep, truck, tow]
  take-11.3:
    process: affectingspatialaction
    value: take
    alone: [dispositivematerialaction, pick]
    places: directional
    members: [take]
  pick-10.5:                     # picking a thing up (its own grasp, found in the scene first)
    process: dispositivematerialaction
    value: pick
    members: [pick up, pick, lift, lift up, raise, take out, grab up, scoop up, pick out, snag, nab, pluck, scoop,
              snatch up, scoop out, fish out, take hold]
  hold-15.1:                     # getting hold of a thing
    process: dispositivematerialaction
    value: grasp
    members: [grasp, grab, take hold of, get hold of, hold, hold onto, hold on to, seize, grip, clutch,
              catch, snatch, have, have got, keep hold of, hang on to, hang onto]
  clear-10.3:                    # taking everything off a place: its object is where they are
    process: affectingspatialaction
    value: move
    object: source
    members: [clear, clear off, empty, unload everything from]
  fill-9.8:                      # filling a place with things: its object is where they go
    process: affectingspatialaction
    value: put
    object: destination
    members: [fill, fill up, stock, load up]
  search-35.2:                   # looking for a thing: drive near it and perceive it
    process: dispositivematerialaction
    value: find
    members: [find, locate, look for, search for, look at, spot, seek, look around for, search around for,
              check on, inspect, detect, identify, scan for, look over, examine, hunt for, track down,
              see, search, check, search around, look around, look through, have a look at, take a look at,
              have a look for, take a look for, look out for, keep an eye out for, go find, go look for,
              go and find, peek at, glance at, check out, have a look around for, figure out where, perceive,
              observe, notice, recognise, recognize, watch, view, have a look around, take a look around,
              look around at, search through, have a squiz for, have a squiz at, take a squiz at, have a gander for,
              have a gander at, take a gander at, have a peek for, have a peek at, take a peek at, have a peep at,
              eyeball, suss out, scout out, scout for, find out, look about for, poke around for, rummage for,
              have a look, take a look, have a peek, take a peek, double check,
              verify, confirm]
  run-51.3.2:                    # going somewhere (the destination is near what is named)
    process: nonaffectingdirectedmotion
    value: go
    members: [go to, navigate to, drive to, move to, come to, head to, approach, go, walk, walk to, drive,
              navigate, head, travel, proceed, roll, wander, come, move towards, move toward, move over to,
              move near, move close to, move next to, move up to, go towards, go toward, head towards,
              head over to, go over to, come over to, park, park near, park by, park next to, visit,
              turn to, turn towards, face, reach, get to, make your way to, return to, go back to,
              come back to, head back to, stop at, stop by, stop near, wait at, wait by, wait near,
              position yourself near, position yourself at, get over to, get near, get close to, stand next to,
              stand near, stand by, stand at, stand beside, wait next to, go stand by, go stand next to,
              move yourself to, get yourself to, take yourself to, stand in front of, stand behind, wait in front of,
              stop in front of, park in front of, go stand in front of, get in front of, go in front of,
              run, run to, run over to, hurry, hurry to, hurry over to, rush, rush to, rush over to, dash, dash to,
              dash over to, scoot, scoot to, scoot over to, nip, nip to, nip over, nip over to, pop over, pop over to,
              hop, hop over, hop over to, zip over, zip over to, jog, jog over to, stroll,
              stroll over to, amble, amble over to, saunter, saunter over to, trot, trot over to, trundle, trundle over to,
              mosey, mosey over to, scurry, scurry over to, scamper, scamper over to, dart, dart over to,
              glide, glide over to, cruise, cruise over to, shoot over to, make tracks to, swing by, swing over to,
              duck over to, wander over to, roll over to, drive over to, walk over to, step over to, pull up at,
              pull up to, pull up next to, swing round to, come round to, go round to]
  return-51.1:                   # going back to where the robot started (near the furniture nearest its start)
    process: nonaffectingdirectedmotion
    value: go
    destination: start
    members: [come back, go back, head back, get back, come back here, go back home]
  refused-actions:               # actions of a kitchen that no plan of semplan's robot does
    process: dispositivematerialaction
    value: unsupported
    refuse: "semplan's robot can move, bring, carry, pick up, find and go to things, not this"
    members: [wash, clean, wipe, pour, refill, restock, cook, heat, open, close, stack, throw away,
              dispose of, break, cut, drink, eat, fold, shake, stir, rinse, dry, empty out, spin, rotate,
              flip, turn over, tidy, tidy up, sort, count, wait, stop, follow, push over, knock over, turn on,
              turn off, switch on, switch off, plug in, unplug, water, feed, make, brew, bake, boil, microwave,
              fry, wash up, do the dishes, vacuum, sweep, mop, dust, iron, repair, fix, build, paint]
