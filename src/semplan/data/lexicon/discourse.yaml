# The discourse layer's word classes (semplan/language/discourse.py): what tells a clause that gives
# context (a reason, a feeling, a plan, a time, who it is for) from a clause that asks the robot to act.
# Closed classes and a few open ones (person, time and event nouns), lower case, contractions expanded.
# A clause is context only where these classes say so; any other clause is a request and is read (or
# refused) as it is said.
person-pronouns: [i, we, he, she]       # a clause whose subject is a person other than the robot
listener: [you]                          # the robot: a clause of its own verbs is a request
expletives: [it, this, that, there, here] # "it is late", "this is a mess", "there are four of us", "here is the plan"
possessives: [my, our, his, her, their, your]
persons:                                 # person nouns (their plurals are derived): "my father", "the kids"
  [father, mother, dad, daddy, mum, mummy, mom, mommy, mama, papa, son, daughter, kid, child, children, baby,
   wife, husband, partner, brother, sister, sibling, grandma, grandpa, granny, grandmother, grandfather,
   grandparent, grandson, granddaughter, grandchild, grandkid, stepson, stepdaughter, stepmother, stepfather, aunt, uncle, cousin, nephew, niece, parent, friend, buddy, mate,
   guest, visitor, neighbour, neighbor, roommate, flatmate, housemate, colleague, boss, family, folks,
   boyfriend, girlfriend, fiance, fiancee, teenager, toddler, everyone, everybody, someone, somebody, nobody,
   people, person, man, woman, lady, gentleman, boy, girl, host, company, team, doctor, nurse, teacher]
events:                                  # what happens at a time: "dinner is at eight", "before the party"
  [dinner, lunch, breakfast, brunch, supper, tea, dessert, meal, party, meeting, game, movie, film, show,
   visit, date, birthday, dinnertime, lunchtime, teatime, bedtime]
time-words:                              # a time said alone: "set the table tonight"
  [tonight, today, tomorrow, yesterday, soon, later, now, nowadays, currently, meanwhile, afterwards, beforehand,
   tonite, tmrw, asap]
time-nouns:                              # the head of a time phrase: "for a minute", "this afternoon", "in a bit"
  [minute, min, mins, second, sec, secs, moment, bit, while, hour, hr, day, morning, afternoon, evening, night,
   weekend, week, month, year, o'clock, pm, am, noon, midnight, time, sec, jiffy, tick, instant]
time-heads:                              # what may begin a time phrase before its noun
  [for, in, at, by, before, after, until, till, during, within, this, that, tomorrow, tonight, every, each,
   next, later, later this, early, earlier, around, about, later in the, in the, for the, over the]
time-fillers:                            # what may stand between a time phrase's head and its noun
  [a, an, the, one, two, few, couple, of, little, few more, more, some, short, quick, little, half, an hour,
   this, that, next, my, our, his, her, their, its]
reasons:                                 # a clause they begin gives a reason, a condition or a contrast
  [since, because, cause, "'cause", cos, coz, as, while, whilst, although, though, even though, now that,
   given that, seeing as, seeing that, considering, in case, whereas]
times:                                   # a clause they begin says when something else happens
  [when, whenever, once, before, after, until, till, by the time]
purposes:                                # a clause they begin says what something else is for
  [so, so that, in order that, such that]
joiners:                                 # what joins two clauses and carries nothing once one of them is context
  [and, but, so, and so, so then, and then, or, yet, plus]
interjections:                           # what may open a clause and carries nothing: "man, I'm tired"
  [oh, ah, aw, aww, ahh, man, wow, ugh, hmm, hm, mm, well, gosh, geez, jeez, phew, whew, boy, honestly, look,
   listen, ok, okay, alright, right, so, yeah, yes, um, uh, erm, er, hey, anyway, anyways, also, and, oops,
   ooh, oof, huh, sigh, lol, haha, god, omg, damn, dang, darn, seriously, basically, like, just, see]
copulas: [am, is, are, was, were, be, been, being]
auxiliaries:                             # between a subject and its verb
  [will, would, shall, should, can, could, may, might, must, do, does, did, have, has, had, going, gonna, to,
   not, never, always, usually, often, sometimes, really, just, still, also, already, probably, definitely,
   actually, finally, kind, kinda, sort, sorta, of, about, ever, all]
wishes:                                  # verbs (lemmas) by which a person asks for something: a request, not context
  [want, need, like, love, wish, prefer, require, fancy, use, appreciate]
wish-after:                              # "like", "love", "use" ask only after these ("I would like", "I could use")
  [would, could, "'d", d]
rhetorical: [why, how come]              # "why is the red cup still here?": a question that asks for nothing
beneficiaries:                           # "for him", "for my son": who a thing is for, where the scene has no person
  [me, us, him, her, them, you, everyone, everybody, someone, somebody, the family, the kids, the guests]
thing-markers:                           # before a noun the lexicon lacks, mark it a thing: "we are out of napkins"
  [of, no, any, more, some, enough, spare, extra, clean, fresh, new, other, few, many, much]
referring:                               # a request's words that name a thing only as one said before it
  [one, it, them, some, any, those, these, ones]
frames: [could, can, would, will]       # before "you", the frame of a request: "while you're there could you ..."
sequence: [first, then, next, now, and, after, afterwards, finally, lastly, so]   # before "you" in a step: "then you take ..."
questions:                               # a question of the speaker's they begin, before a request: "is the tray free? ..."
  [which, where, what, who, whose, is, are, was, were, does, do, did, has, have, had, isn't, aren't]
# Segments that hold no request (set aside, and said so in the note): a segment with no action verb,
# thing or place of the lexicon's, shaped as social talk, an address, foreign or filler words.
greetings:                               # what greets, takes leave or thanks, alone: "good evening, ..."
  [hello, hi, hiya, howdy, hey, yo, bye, goodbye, cheers, cheerio, thanks, ta, greetings, welcome, sorry,
   please, pls, plz, kindly, ok, okay, alright, evening, morning, afternoon, night, day, again, all]
social-verbs:                            # verbs (lemmas) whose object is the speaker or the listener, never a thing
  [excuse, pardon, forgive, thank, bless, apologise, apologize, apology, greet, mind, bother, trouble,
   disturb, interrupt]
address:                                 # what a person is called by, to their face: "young man, ...", "..., love"
  [love, dear, darling, honey, hon, sweetie, sweetheart, sweetpea, babe, baby, pal, sir, madam, "ma'am", miss,
   chief, boss, buddy, bud, mate, dude, bro, chap, fellow, fella, lad, lass, kiddo, champ, friend, gov, guv,
   folks, guys, man, robot, machine, computer, assistant, helper]
speech-verbs:                            # verbs (lemmas) of saying and thinking: "how you say", "I mean"
  [say, mean, call, tell, think, guess, suppose, reckon, know, remember, forget, wonder, ask, repeat]
choice-leads:                            # what says which of the things asked for does not matter: "..., any cup"
  [any, whichever, either, whatever]
choice-verbs: [matter, mind]             # with "which": "it doesn't matter which", "I don't mind which one"
choice-words:                            # what else such a fragment holds: "any one will do", "doesn't matter which"
  [one, ones, of, them, those, these, will, would, do, does, did, is, are, be, fine, ok, okay, good, great, works,
   work, you, like, want, prefer, choose, pick, please, it, not, no, which, really, just, i, we, all, right,
   really, as, long, so, the, a, matter, mind, really, really]
start-leads: [go, start, begin, now, execute, engage, action]   # a last segment of these after fragments: the signal to start
start-words: [go, now, ahead, off, you, do, it, please, "let's", lets, ok, okay, right, and, then, so, on, three, two, one]
dictated:                                # punctuation said aloud, and the mark it is
  {comma: ",", period: ".", full stop: ".", question mark: "?", exclamation mark: "!",
   exclamation point: "!", colon: ":", semicolon: ";", semi colon: ";", new line: ".", new paragraph: ".",
   next line: "."}
