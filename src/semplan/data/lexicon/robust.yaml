# The robust reader's words (semplan/language/robust.py): what it may skip or rewrite when the strict
# grammar finds no reading. It never skips a content word (a noun, verb, adjective or colour the lexicon
# does not know): those stay refusals that name the word. Phrases are lower case, contractions expanded.
fillers:                   # hedges, discourse markers and politeness the lexicon's own list lacks
  [or something, or something like that, or whatever, or so, listen up, listen, yeah so, yeah,
   okey dokey, okie dokie, okey, let me think, let me see, you know what, here is what i need, alright listen,
   all right listen, if it is not too much trouble, if it is no trouble, if that is not too much trouble,
   when you get a second, when you have a second, when you get a sec, when you have a minute, when you can,
   when you are free, when you are ready, whenever you are ready, if you get a chance, if you have a moment,
   for me, for us, real quick, right quick, go on and, no worries, no problem, thanks in advance, cheers mate,
   be quick, quickly please, now please, before you do anything else, before anything else, first things first,
   first thing, to start, to start with, to begin with, start by, begin by, start off by, first off, for starters, do something for me and, do me a favour, do me a favor, do me a solid and,
   i need a hand, give me a hand, lend me a hand, any chance you could, any chance, time for you to, is it ok if you,
   i am asking you nicely, nicely, do not forget, nice and, take care of, and that is it, that is it, that is all,
   and that is all, that is all for now, i mean, with your gripper, with your hand, with your hands, with your arm,
   using your arm, using your gripper, using your hand, by hand, with one hand, with the gripper, using the gripper,
   with your robot arm, with your claw, does not matter which, does not matter which one, it does not matter which,
   it does not matter which one, no matter which, any one will do, any will do, whichever one, whichever you like,
   whichever you want, your choice, your pick, see if you can, see whether you can, check if you can, try and,
   be a star and, be a gem and, be an angel and, be a champ and, be a pal and, i reckon, i believe, i suppose,
   i feel like, i figure, i would say, i was thinking, i am thinking, i was thinking that, i think that, we were thinking,
   we are thinking, i was wondering whether, my thinking is, my idea is, i thought maybe, i thought,
   # hedges, intensifiers and swearing: nothing for the plan
   instead, honestly, seriously, literally, obviously, of course, anyway, anyways, already, at least, at the very least,
   lol, lmao, haha, hahaha, fr, for real, bro, bruh, dude, damn, darn, dang, bloody, freaking, frickin, flipping,
   goddamn, friggin, for the second time, for the third time, for the last time, for the hundredth time,
   for the umpteenth time, for the millionth time, for the fifth time, once again, yet again, one more time,
   come on, instead of that, rather than that, no pressure, no biggie, if that is cool, if that works,
   i suppose so, to be honest, tbh, ngl, imo, btw, by the way, just so you know, for the record,
   # degree: the plan does a thing or not, no more or less of it
   completely, totally, entirely, fully, absolutely, perfectly, utterly, properly, thoroughly, wholly,
   # arrangements semplan's placing does not make: said in the note, the things are put there
   in a row, in a line, in a neat row, side by side, next to each other, neatly, tidily, evenly, evenly spaced,
   in a circle, in a nice row, all together, in order, nice and neat,
   still, yet, by now, at all, across the room, across the kitchen, through the kitchen, across the floor,
   # ways of going that set no limit the plan could miss (trips and "at once" do: they stay read or refused)
   separately, individually, to save trips, to save a trip, to save time, to save steps, out of the way,
   thank you in advance,
   # speed: no plan of semplan's goes faster or slower for it
   fast, really fast, very fast, super fast, nice and fast, nice and quick, quick quick, swiftly, speedily, promptly,
   pronto, on the double, in a jiffy, in a hurry, in a flash, at speed, hurriedly, rapidly,
   # which one does not matter: any will do
   which one is not important, which ones is not important, which ones are not important, which one does not matter,
   which ones do not matter, which ones does not matter, i do not care which, i do not mind which,
   i do not care which one, i do not mind which one, whichever you prefer, whichever is easiest]
tails:                     # words that end a command and add nothing there: "..., would you", "... then"
  [then, would you, will you, could you, can you, ok, okay, alright, thanks, thank you, please, right, yeah,
   if you would, for me, for me please, now, too, as well, and wait, and wait there, and wait here, then wait,
   and stay, and stay there, and stay here, at,
   any two, any three, any one, any of them, any ones, any of those, any two of them, any three of them,   # "..., any two,"
   nothing else, nothing more, and nothing else, and nothing more, nothing further, that is everything, only that]
function-words:            # closed-class words a request frame is made of ("I was hoping you could ...")
  [i, we, you, me, us, it, that, if, to, so, what, would, could, should, will, can, may, might, must, shall,
   do, does, did, am, is, are, was, were, be, been, being, have, has, had, really, just, very, too, much,
   also, maybe, perhaps, kindly, please, not, all, there, here, and, now, then, still, like, ever, actually,
   for, as, possible, able, willing, happy, glad, kind, ok, okay, probably, ready, free, going, by, nice, great,
   good, lovely, helpful, wonderful, awesome, grand, cool, brilliant, chance, some, grateful, thankful, a, lot,
   whether, most, ever, so, obliged, indebted, appreciative, pleased, delighted]   # "I'd be most obliged if you ..."
frame-verbs:               # lemmas of verbs that frame a request before its action verb
  [hope, wonder, want, need, like, love, wish, ask, think, guess, mind, appreciate, expect, request,
   require, prefer, tell, let, help, say, mean, suppose, bet, care, figure, wait, try, plan, intend, trust,
   attempt, manage, remember, proceed, begin, start, continue, insist, reckon, believe, feel, trouble, bother, oblige,
   said, thought, meant, told, felt, figured, hoped, wanted, needed, asked, wondered, began, let]   # irregular and past forms: no library needed
subordinators:             # a clause that begins so and names nothing the scene has is a condition of politeness
  [if, when, whenever, unless, as long as, in case, provided]
auxiliaries:               # before an action verb they add nothing: "after you have picked it up"
  [have, has, had, did, do, does, been, already, just, finally]
particles:                 # after a verb of motion and before a place: "go on over to the table"
  ["on", along, ahead, right, straight]
synonyms:                  # words said for a word the lexicon knows
  {atop: on top of, upon: "on", unto: onto, whichever: the, whatever: the,
   "that'd": that would, thatd: that would}
digits:                    # texting: a digit before a determiner is the word it sounds like ("2 the table")
  {"2": to, "4": for}
corrections:               # words that take back the noun phrase before them: "the red cup, sorry I mean the blue cup"
  [sorry i mean, sorry i meant, i mean, i meant, no wait, wait no, no sorry, actually make that, make that,
   actually no, actually, or rather, rather, scratch that, oops, whoops, correction, no no, "no", sorry,
   not that one, i said]
clefts:                    # "what I want is the cup on the tray": a cleft's frame, read as its wish
  [what i want is, what i need is, what i would like is, what we want is, what we need is,
   what we would like is, all i want is, all i need is, what i would really like is, what i really want is, what i want you to do is, what i need you to do is,
   the first thing i need is, the first thing i want is, the thing i need is, the thing i want is,
   the first thing i need you to do is, the first thing i want you to do is, the one thing i need is,
   what i need is for, what i want is for, what i would like is for, what we need is for]
modals:                    # before a verb stating a goal: "the tray needs to end up on the table"
  [needs to, need to, has to, have to, should, must, ought to, is to, are to, is going to, are going to,
   will, would, gets to, get to, got to, is supposed to, are supposed to]
questions:                 # a question that asks for a thing to be found: read as the request it makes (after
                           # "where", "if", "whether" the copula after the thing goes: "check where the cup is")
  {where is: find, where are: find, where is my: find my, do you see: find, can you see: find,
   could you see: find, can you spot: find, do you know where: find, where did i put: find, where did i leave: find,
   check where: find, see where: find, find out where: find, look where: find, check if: find, see if: find,
   check whether: find, see whether: find, find out if: find, find out whether: find, tell me where: find,
   whereabouts is: find, whereabouts are: find, whereabouts is my: find my, i cannot find: find, i cannot find my: find my,
   i can not find: find, we cannot find: find, we cannot find my: find my, i cannot see: find, i cannot see my: find my,
   have you seen: find, have you seen my: find my, i have lost: find, i have lost my: find my, i lost: find,
   i lost my: find my, i am looking for: find, i am looking for my: find my, we are looking for: find,
   any idea where: find, i do not know where: find, i wonder where: find,
   i am trying to find: find, i am trying to find my: find my, help me find: find, help me find my: find my,
   is the: find the, are the: find the, is my: find my, are my: find my, is your: find your, are there any: find,
   is there a: find a, is there any: find, are any of the: find any of the, is one of the: find one of the,
   where did: find, where has: find, where have: find, check that: find, verify that: find, confirm that: find, double check that: find, make sure you know where: find}   # "is the cup on the tray?": look
closeness:                 # "the cup closest to you": a side said after the noun, seen from the robot
  [to you, to the robot, to yourself, from you, to me]
openers:                   # a sentence's first word set off by a comma that only opens it: "Right, so, take ..."
  [right, now, so, well, look, see, listen, alright, okay, ok, good, great, fine, then, and, also, righto, right-o,
   rightio, yup, yep, honestly, seriously, anyway, anyways, instead, come on, oh well, oh and, lol, bro, dude, man,
   in the end, at the end, at the end of the day, in the end then, eventually, ultimately, by the end, when all is done,
   at the end of it all, once you are finished, once and for all, for now, for the moment, this time, next,
   first thing, first things first, to be honest, to be clear, just so you know, for the record, for real,
   hold on, hang on, wait, wait a second, wait a sec, wait a minute, one sec, one second, hold up, actually wait]
asides:                    # marks that set off an aside as commas do: "the cup - the red one - ...", "(the one on X)"
  ["-", "(", ")", "[", "]", "--", "\u2013", "\u2014"]
infinitives:               # "I'd like the red cup to be on the tray", "move it so that it is on the tray": after the
                           # thing, before its place, they add nothing
  [to be, to go, to end up, to sit, to stand, to stay, so that it is, so that they are, so it is, so they are,
   so that it ends up, so it ends up, so that they end up, so they end up, so that it sits, so it sits,
   so that it will be, so it will be, so that they will be, so they will be, until it is, until they are]
repeats:                   # "... and do the same with the blue cup": the command before, for another thing
  [do the same with, do the same for, do the same to, the same with, the same for, same with, same for,
   same goes for, same thing with, same thing for, same again with, followed by, repeat that with, repeat with,
   repeat for, do that again with, do it again with, again with]
reasons:                   # a clause giving the command's reason or purpose, after it (to the clause's end): nothing to do
  [because, since, as we, as i, so i can, so that i can, so we can, so that we can, so i could, so that i could,
   so they can, so that they can, so you can, so that you can, in order to, for when, so i will, so we will,
   so it is ready, so that it is ready, for later, for dinner, for breakfast, for lunch]
sequels:                   # a clause saying the step before is done: "when you're done with that, put ..." is "then put ..."
  [when you are done with that, when you are done with it, when you are done, when you are finished with that,
   when you are finished, once you are done with that, once you are done, once you are finished, once that is done,
   after you are done, after that is done, when that is done, when done, once done, after that is finished]
markers:                   # a list's markers before a step: "Step one, pick up ...", "Task: put ...", "1. pick up ..."
  [your next task, your task, your first task, next task, first task, the task, task, step one, step two, step three,
   step four, step 1, step 2, step 3, step 4, first step, next step, final step, last step, the first step,
   the next step, the last step, number one, number two, part one, part two, your job, the job, job, your chore,
   chore, your mission, mission, the plan, plan, your orders, orders, request, the request, the plan is, here is the plan,
   so the plan is, the plan is that, my plan is, the idea is, here is the idea, the idea is that]
subjects:                  # a clause that begins so and asks for nothing states a context: "We're having guests soon, ..."
  [i, we, you, it, they, he, she, there, everyone, everybody, someone, dinner, lunch, breakfast, the food]
evaluations:               # "..., it looks so nice there", "it's not hard": a remark on how a thing seems asks for nothing
  subjects: [it, that, this, they, these, those, it all, everything, the whole thing]
  verbs: [is, are, was, were, looks, look, looked, seems, seem, seemed, feels, feel, would be, will be, would look,
          will look, is going to be, is going to look, should be, should look, would seem, sounds, would sound, gets, is getting]
  seeming: [looks, look, looked, seems, seem, seemed, feels, feel, would look, will look, is looking, are looking,
            is getting, are getting, gets, get]   # after a thing named ("the table looks so bare")
  degrees: [so, very, really, too, not, much, more, a lot, kind of, sort of, pretty, quite, rather, super, a bit,
            a little, just, all, nice and, not that, not very, not too, way, totally, absolutely, soooo, a lot more, much more,
            more, less, even, still, actually, honestly, definitely, gonna be, going to be]
  after: [there, here, now, then, too, as well, enough, today, like that, that way, with it, with them, to me,
          for me, for us, you know, right, innit, though, anyway]
listener:                  # "you take a cup, you put it on the tray": the listener as the subject of a command
  before: [will, can, could, should, must, need to, have to, are going to, are to, just, then, first, now, also,
           simply, then just, next, go and, want to, will then, will just, will need to, are gonna, shall, might, may]
  after: [first, then, next, now, so, finally, afterwards, after that, and then, also, lastly, ok, okay, right,
          alright, then after that, so then, and now, next up]
  prefaces: [watch, listen, look, see, let, here, note, remember, okay, ok, so, next, lesson, goal, today]   # "watch how it is done: ..."
seemings:                  # "the mug would look nice on the table": before a place, a wish of where it should be
  modals: [would, will, should, might, could, would really, would just, would probably]
  verbs: [look, seem, appear]
  adjectives: [nice, good, great, lovely, better, best, perfect, nicer, right, fine, cool, neat, pretty, prettier,
               so nice, really nice, really good, much better, nice and neat, beautiful, wonderful, amazing]
holding:                   # "keep holding it", "the cup in your gripper": grasping a thing and keeping it
  keeps: [keep, keep on, continue, carry on, go on, just keep, stay]
  hands: [in your hand, in your hands, in your gripper, in the gripper, in the hand, in hand, in your claw,
          in your grip, in your grasp, in your arm, in your arms, in the claw, in its gripper, in your grabber]
summaries:                 # a chore said before the steps that are it: "tidy up, all the mugs go back to ..."
  places: [tidy, tidy up, clean up, clear, clear up, clear off, declutter, sort out, straighten up, neaten up,
           reset, clear away, tidy away]   # its object a place, or none: the steps after it say what to do
  things: [clear, clear away, tidy away, clear off]   # "clear the cups off the table and take them ...": take them
negations:                 # a step not to take: "don't put it down, just hold it"
  words: [do not, does not, did not, never, not, do not ever, please do not, dont, do not you, do not you dare, no need to,
          should not, must not, will not, shall not, would not, need not, ought not to]
  letting-go: [put down, put it down, put them down, set down, set it down, let go, let go of, drop, leave, release,
               put, place, set, let it go, lay down, put the, leave it, leave them]   # said beside what to do instead
  not-steps: [forget, mind, worry, hesitate, bother, panic, fret, rush, hurry, stress, matter]   # "don't forget to ...": asks it
  contingent: [otherwise, or else, failing that, if so, if yes, if that fails, if it fails, if that does not work,   # a step that hangs on
               if it does not work, if that does not, if not]                              # how another turned out: refused
  failing: [no, none, nothing, nowhere, fails, failed, missing, gone, cannot, can not, could not, empty]
  origins: [where it came from, where they came from, where it was, where they were, where it was before,   # "back where it came from": a place
            where they were before, where you found it, where you found them, where it lives, where they live,   # only when said after it
            where you got it, where you got them, where it started, where they started, from where it came]
  politeness: [mind, trouble, bother, problem, busy, hassle, much, inconvenient]   # "if you don't mind": no condition
  keeping: [move, touch, take, carry, pick up, lift, grab, disturb, shift, bring, fetch, handle, bother]   # "don't touch the tray": leave it as it is
