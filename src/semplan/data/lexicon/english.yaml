# semplan's English lexicon: words (and multi-word phrases) with their categories and meanings.
# A user lexicon (--lexicon FILE) has the same sections and extends or overrides these entries.
verbs: {}                  # single verbs: word: [process type (a GUM key), value in the semspec (, its
                           # meaning with no place)]; the shipped verbs are classes (verbs.yaml)
nouns:                     # word: the object type it names (singular and plural forms are derived: cups, mugs)
  cup: cup
  mug: cup
  teacup: cup
  tray: tray
  table: table
plurals: {person: people}  # plurals the morphology library does not give (it gives the regular ones)
clients: [person, guest, diner, visitor]   # whom a table is set for: "for two people" (their plurals derived)
generic: [thing, object, item, something, anything]   # nouns that name any movable thing: "the thing on the tray"
everything: [everything, all of it, all the things, all the stuff, all things, ones]   # every movable thing
exceptions: [except, except for, but, but not, other than, apart from, besides, excluding, not]   # "all the cups except the red one"
modifiers:                 # nouns and adjectives before a noun that say nothing semplan can tell apart
  [coffee, tea, drinking, ceramic, porcelain, plastic, serving, little old, service, whole, entire]
sizes:                     # size adjectives: measured from the models' sizes against others of their type
  {small: small, little: small, tiny: small, smaller: small, smallest: small, big: big, large: big,
   bigger: big, larger: big, biggest: big, largest: big, huge: big}
shapes:                    # shape adjectives: measured from the models' boxes against the other things meant
  {flat: flat, flatter: flat, flattest: flat, tall: tall, taller: tall, tallest: tall, low: low, lower: low,
   lowest: low, long: long, longer: long, longest: long, wide: wide, wider: wide, widest: wide, broad: wide,
   narrow: narrow, narrower: narrow, narrowest: narrow, thin: narrow}
sides:                     # where a thing is seen from the robot: "the right table", "the far table"
  {left: left, leftmost: left, left-hand: left, right: right, rightmost: right, right-hand: right,
   far: far, farther: far, farthest: far, further: far, furthest: far, nearest: near, closest: near,
   nearer: near, closer: near}
ordinals:                  # "the second cup": the scene's things of a type in the scene's order ("first"
                           # and "last" before anything but a noun phrase are steps: "first, pick up ...")
  {first: 1, second: 2, third: 3, fourth: 4, fifth: 5, sixth: 6, seventh: 7, eighth: 8, ninth: 9, tenth: 10,
   1st: 1, 2nd: 2, 3rd: 3, 4th: 4, 5th: 5, 6th: 6, last: -1}
sides-after:               # a side said after the noun: "the table on your right" is the right table
  {on your right: right, on the right: right, to your right: right, on your left: left, on the left: left,
   to your left: left, on the right-hand side: right, on the left-hand side: left, in front of you: front,
   ahead of you: front, behind you: back, on the left side: left, on the right side: right, to the left side: left,
   to the right side: right, on the far left: left, on the far right: right, on your left-hand side: left,
   on your right-hand side: right, nearest you: near, nearest to you: near, closest to you: near, closest you: near,
   nearer to you: near, closer to you: near, furthest from you: far, farthest from you: far, furthest away: far,
   farthest away: far, furthest away from you: far, farthest away from you: far}
parts:                     # parts of places, as location regions of a furniture's top (whole: the top itself)
  {side: side, end: end, head: end, foot: end, middle: middle, centre: middle, center: middle, edge: edge,
   corner: corner, far end: far-end, near end: near-end, other end: far-end, other side: far-side,
   far side: far-side, near side: near-side, left: left, right: right, left side: left, right side: right,
   left-hand side: left, right-hand side: right, surface: whole, top: whole, long side: side, short side: end,
   short end: end, left end: left, right end: right, far corner: corner, near corner: corner, long edge: edge,
   far edge: edge, near edge: edge, far left: left, far right: right, very end: end, centre part: middle,
   position: whole, location: whole, exact position: whole, exact location: whole}   # "the position of the cup": the cup
names: {}                  # phrases naming one thing: [type, scene name]; a scene adds its own names
                           # and aliases ("the dining table") when an instruction is read for it
determiners:               # word: definite | indefinite | all
  the: definite
  a: indefinite
  an: indefinite
  some: indefinite
  any: indefinite
  all: all
  all the: all
  every: all
  every single: all
  each: all
  each of the: all
  each and every: all
  every one of the: all
  every last: all
  both: [all, 2]
  some of the: [plural, 2]   # a number only when the noun is plural ("some of the cups"; "some cup" is one)
  a few: [plural, 2]
  a few of the: [plural, 2]
  a couple of: [plural, 2]
  a couple of the: [plural, 2]
  several: [plural, 2]
  several of the: [plural, 2]
  this: demonstrative        # definite before a noun ("this cup"); alone, what was named last ("put this ...")
  that: demonstrative
  these: demonstrative
  those: demonstrative
  my: [possessive, speaker]  # possessives: the speaker's (the robot's: "your") where the scene says whose
  your: [possessive, listener]   # things are (objects' owner:, the scene's speaker:); else definite reference
  our: [possessive, speaker]
  his: definite
  her: definite
  their: definite
  its: definite
  the same: definite
numbers:
  one: 1
  two: 2
  three: 3
  four: 4
  five: 5
  six: 6
  seven: 7
  eight: 8
  nine: 9
  ten: 10
  eleven: 11
  twelve: 12
colours: [red, green, blue, yellow, white, black, grey, gray, orange, purple, pink, brown, silver, gold]
directions:                # where to: only the action's placement (not "the cups to the table")
  to: "on"                 # quoted: YAML would read a bare on as true
  over to: "on"
  towards: near
  toward: near
  onto: "on"
  into: in
  through to: "on"         # "take the tray through to the dining table": to it
  round to: "on"
  around to: "on"
  across to: "on"
  on to: "on"
prepositions:              # where: a placement, or where a thing is ("the cup on the tray")
  "on": "on"
  on top of: "on"
  inside: in
  in: in
  near: near
  by: near
  at: "on"                 # "leave the cup at the dining table"; going "at" a place is going near it
  nearby: near
  next to: near
  right next to: near
  right by: near
  right beside: near
  right in front of: infront
  right behind: behind
  beside: near
  close to: near
  in front of: infront
  behind: behind
  left of: leftof
  right of: rightof
  to the left of: leftof
  to the right of: rightof
  on the left of: leftof
  on the right of: rightof
  on the left side of: leftof
  on the right side of: rightof
  to the left side of: leftof
  to the right side of: rightof
instruments: [using, with, with the help of, by using, by means of, making use of]   # "using the tray", "with the tray": a manner using it
manners:                   # adverbs: the manner they give
  gently: gently
  carefully: gently
  slowly: gently
  softly: gently
  with care: gently
  careful: gently
  be careful and: gently
  be careful: gently
  be gentle and: gently
  be gentle: gently
  but be careful: gently
  and be careful: gently
  but carefully: gently
  but gently: gently
  firmly: firmly             # a firm grasp: holds what is heavy, may break what is fragile
  tightly: firmly
  with a firm grip: firmly
pronouns: [it, them, they, that one, this one, the one, the ones, both of them, all of them]
sources: [from, "off", off of, out of]   # where a thing is taken from (GUM-Space's source); quoted: a bare off is false
people:                    # who a thing is for: a recipient (the shipped scenes have nobody to give it to)
  [me, us, the guest, the guests, a guest, our guest, our guests, my guest, the visitor, the visitors, the person,
   the people, that person, this person, the man, the woman, the lady, the gentleman, the child, the kid,
   the boy, the girl, the host, the customer, the user, the owner, the family, everyone, everybody, somebody,
   someone]
here: [here, over here, right here, back here]   # where the speaker is: a recipient, as "to me"
there: [there, over there, right there, in there, on there, onto there]   # the place named last ("put it there")
partitives: [of]           # "one of the cups", "all of the mugs"
conjunctions: [and, then, and then, after that, and after that, afterwards, next, and next, later, also,
               and also, followed by, plus, as well as]   # chain commands, in order
times:                     # subordinate clauses of time: when the clause they join happens, as to it
  {after: after, after you: after, once: after, once you: after, when: after, when you: after,
   as soon as: after, as soon as you: after, then once you: after, before: before, before you: before}
goal-verbs:                # a declarative stating where a thing should end up: "the mug goes on the table"
  [goes, belongs, belong, should go, should be, must go, must be, needs to go, need to go,
   needs to be, need to be, has to go, have to go, has to be, have to be, is to go, are to go,
   should end up, should stay, ends up, end up, will go, can go, gets to go, is going to go,
   would go, should sit, needs to sit, be moved, be put, be placed, be taken, be brought, be carried,
   get moved, get put, made its way, makes its way, make its way, made their way, make their way, found its way,
   finds its way, would be better, would look better, would be nicer, would be best, is best, would go better,
   should really be, wants to go, want to go, wants to be, want to be, would like to be, would like to go,
   would love to be, would be happier, belongs on, could go, might go, may go, could really go, could maybe go,
   might as well go, could sit, might sit]
needs:                     # a place that needs things: "the dining table needs the red cup"
  [needs, need, should have, must have, needs to have, has to have, wants, is missing, is waiting for]
wishes: [i want, i need, i would like, we want, we need, we would like, i wish, i would love, i prefer,
         we are missing, i am missing, we are still missing, i am still missing, we still need, i still need,
         i would rather have, we would rather have, i would much rather have,
         i would prefer, i am going to need, i will need, we will need, i would really like, i really want,
         i really need, can i have, could i have, may i have, can i get, could i get, can we have, could we have,
         i want to see, i would like to see, i need to see, i would love to see, we want to see, we would like to see,
         i want to have, i would like to have, i would like there to be, i want there to be, i need there to be,
         going to need, i am going to want, will need, i could use, i could really use, we could use,
         it would be nice to have, it would be great to have, i would love to have, i would like to get]   # "I want the red cup on the dining table": a goal the speaker states
assurances: [make sure, make sure that, ensure, ensure that, see that, see to it that, can, could, let, make it so,
             make it so that, see to it, arrange it so that, arrange things so that, fix it so that]   # "make sure the cup is on ..."
existentials: [there is, there are, here is, here are, you will find, there should be]
copulas: [is, are, is now, are now, is still, are still, be]   # "the cup is on the kitchen table": where it is
contractions:              # read before any word is looked up (an apostrophe-less spelling too, where
                           # it is not itself a word): the reading says so
  {"that's": that is, thats: that is, "let's": let us, "i'd": i would, "i'm": i am, im: i am,
   "you're": you are, youre: you are, "it's": it is, "there's": there is, theres: there is,
   "here's": here is, heres: here is, "what's": what is, whats: what is, "don't": do not, dont: do not,
   "can't": cannot, cant: cannot, "won't": will not, wont: will not, wanna: want to, gonna: going to,
   gotta: have to, gimme: give me, lemme: let me, goto: go to, ontop: on top, infront: in front,
   "you've": you have, youve: you have, "i've": i have, ive: i have, "we'd": we would, "we're": we are,
   "they're": they are, "you'll": you will, "it'll": it will, "i'll": i will, "cup's": cup is,
   "mug's": mug is, "tray's": tray is, pickup: pick up, putdown: put down, u: you, ur: your, ya: you,
   lets: let us, pleas: please, plse: please, "it'd": it would, itd: it would, "you'd": you would,
   "we'll": we will, "they'll": they will, "there'll": there will, "isn't": is not, "aren't": are not,
   "shouldn't": should not, "couldn't": could not, "wouldn't": would not, "needn't": need not,
   "y'all": you all, dunno: do not know, kinda: kind of, sorta: sort of, "c'mon": come on,
   cmon: come on, "ma'am": madam, "where's": where is, wheres: where is, "doesn't": does not, doesnt: does not,
   "that'd": that would, thatd: that would, "what'd": what would, "how's": how is, "who's": who is,
   "'em": them, "'im": him, "'er": her, n: and, thx: thanks, ty: thank you, tho: though, rn: right now}
ignored:                   # requests, greetings, hesitations and politeness carry no meaning for the plan
  [please, pls, plz, robot, could you, can you, would you, will you, could you please, can you please,
   would you please, would you kindly, i want you to, i would like you to, i would like for you to,
   i need you to, i would love for you to, i would love it if you could, kindly,
   go ahead and, that is sitting, that are sitting, that sits,
   sitting, standing, lying, which sits, you see, you can see, firstly,
   first of all, finally, lastly, up, down, back, over, away, again, as well, too, now, right now, just,
   quickly, real quick, hey, hi, hello, yo, ok, okay, alright, all right, so, okay so, ok so, um, umm,
   uh, uhh, er, erm, uhm, hmm, well, oh, ah, thanks, thank you, thank you very much, thx, cheers,
   if you can, if you could, if possible, when you can, when you get a chance, at some point, let us,
   let me see, you can, you should, you need to, you have to, you must, you will, try to, be sure to,
   make sure to, remember to, do not forget to, would you mind, do you mind, could you maybe, maybe, possibly, would you be so kind as to, turn around and, turn around,
   turn right and, turn left and, turn right, turn left, forward, forwards, straight, help me, help me to, help us, can you help me,
   right so, right then, thanks a lot, thank you so much, thanks so much, many thanks, much appreciated,
   hey there, hi there, hello there, mind, do me a favor and, do me a favour and, could you do me a favor and,
   shall we, how about you, how about we, why do not you, why not, can we, could we, we should, you could,
   really, definitely, as quickly as possible, as fast as you can, asap, as soon as possible, one by one, one after another, one after the other,
   perhaps, for a second, for a moment, buddy, pal, mate, friend, dear, dude, one after other, how about, what about,
   any chance of, is there any chance of, oi, over yonder, yonder, quick one, quick question, one more thing,
   one last thing, next up, another thing, darling, sweetie, honey, actually,
   basically, like, i think, i guess, you know, in here, i am asking you to,
   it would be great if you could, would it be possible to, is it possible to, could i ask you to,
   is there any way you could, is there a way you could, is there any way you can, is there any chance you could,
   is there any chance you can, any way you could, do you think you could, do you think you can, think you could,
   you think you could, do you reckon you could, reckon you could, would you be willing to, are you willing to,
   could you manage to, can you manage to, would it be too much trouble to, would it be too much to ask to,
   would it be a problem to, is it ok if you, is it okay if you, would you care to, care to,
   can i ask you to, i would appreciate it if you could, the robot, your job is to, your task is to,
   the task is to, we need you to, go and, come and,
   excuse me, pardon me, sorry to bother you, be a dear and, be a sweetheart and, be a love and,
   be so kind as to, be kind and, if you would, if you would be so kind, time to, it is time to, now it is time to,
   what i need you to do is, what i want you to do is, what you need to do is, what i would like you to do is,
   all i need you to do is, all you need to do is, the thing is, here is the thing, i want you to go ahead and,
   you are going to, you are gonna, you are to, you will need to, you will want to, you need to go ahead and,
   i am going to need you to, i am gonna need you to, i will need you to, i would like it if you, could you possibly,
   can you possibly, would you be able to, are you able to, will you be able to, could you go ahead and,
   can you go ahead and, please go ahead and, i would be grateful if you could, i would appreciate it if you,
   could i get you to, can i get you to, can you do me a favor and, can you do me a favour and, for me please,
   on your way, while you are at it, when you get a minute, in a minute, at once, immediately, straight away,
   right away, hurry up and, quick, quickly now, now then, um so, uh so, so um, so uh, ok um, okay um,
   ok then, okay then, alright then, all right then, good, great, cool, nice, awesome, perfect, sure,
   hm, mm, mhm, uh huh, ehm, eh, hmmm, umm so, yeah, "yes", yep, oh and, and um, and uh, er so,
   kind of, sort of, like maybe, if that is ok, if that is okay, if that is alright, if you do not mind,
   coloured, colored, in colour, in color,
   whenever you can, when you have a moment, when you have time, when you get time, when you have a second,
   when you have a minute, whenever you have time, in your own time, in a bit, in a sec, no rush, no hurry, ok robot, okay robot, hey you,
   stay there, wait there, wait over there, stay over there, and wait there, and stay there, stay put,
   if you want, if you like, if you want to, if you like to, thanks a bunch, thanks a million, ta, k, kk, k thanks, k thx,
   ok thx, for a sec, for a bit, for a minute, for a while, what is up, whats up, sup, any two will do, any one will do,
   any of them will do, either will do, either one will do, in one go, in one trip, all in one go, hang on, hold on a sec,
   anywhere, somewhere, around here, in the kitchen somewhere, only, just the one, itself, themselves, by itself,
   by themselves, on its own, on their own, all by itself, out]   # "set two mugs out on the table"
corrections:               # words that take back what was just said: "the red, no, the blue cup"
  ["no", sorry, i mean, i meant, no wait, wait no, oh wait, or rather, rather, make that, scratch that, oops,
   whoops, correction, no no, no sorry, sorry i mean, i mean to say, not that, er i mean, uh i mean, um i mean, meant,
   oops meant, sorry meant, hang on, hang on a sec, wait a sec, wait a second, on second thought, on second thoughts,
   not that one, not this one, not that one please, not the one, not those, not those ones, not these, not these ones,
   not them, not it, not that cup, not that mug, not this cup, not this mug, the wrong one, wrong one, that is the wrong one,
   that is not the one, that is not it, that is not the right one, not the right one, nope, nah, no no no, uh uh]
relatives:                 # a relative clause's start: "the cup that is red" is the red cup
  [that is, which is, that are, which are, who is, that is colored, that is coloured, which is colored,
   which is coloured, that are colored, that are coloured, that looks, that look, which looks]
uses:                      # "use the tray to bring ...": the manner of the command it goes with
  [use, make use of, take advantage of, employ, utilise, utilize]   # "pick it up": the particle after the object
others:                    # the things not named before: "leave the others where they are"
  [the rest, the others, the other ones, the other one, the rest of them, all the others, all the rest, the remaining ones,
   the remaining, the other, the others too, everything else, anything else, all the other, another, another one]
stays:                     # staying as it is: "leave the tray where it is", "the tray stays here"
  [where it is, where they are, where it was, where they were, where it stands, where they stand, as it is,
   as they are, alone, in place, stay, stays, remain, remains, stay put, stays put,
   untouched, as is]
settings:                  # the places a table is set with: "set two places", "one of the settings on the table"
  [settings, place settings, place setting, spots, seats, covers, table settings, table setting]
