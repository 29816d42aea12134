# semplan's English lexicon: words (and multi-word phrases) with their categories and meanings.
# A user lexicon (--lexicon FILE) has the same sections and extends or overrides these entries.
verbs:                     # word: [process type (a GUM key), value in the semspec (, its meaning with no place)]
  set: [dispositivematerialaction, set]
  set up: [dispositivematerialaction, set]
  lay: [dispositivematerialaction, set]
  move: [affectingspatialaction, move]
  bring: [affectingspatialaction, bring]
  fetch: [affectingspatialaction, bring, [dispositivematerialaction, pick]]   # "fetch the cup": get hold of it
  get: [affectingspatialaction, bring, [dispositivematerialaction, pick]]
  deliver: [affectingspatialaction, bring]
  give: [affectingspatialaction, bring]
  hand: [affectingspatialaction, bring]
  carry: [affectingspatialaction, carry]
  take: [affectingspatialaction, take, [dispositivematerialaction, pick]]   # "take the cup": pick it up
  transport: [affectingspatialaction, move]   # the English verb means moving (not the plan of that name)
  put: [affectingspatialaction, put]
  put down: [affectingspatialaction, put]
  set down: [affectingspatialaction, put]
  relocate: [affectingspatialaction, move]
  place: [affectingspatialaction, place]
  pick up: [dispositivematerialaction, pick]
  pick: [dispositivematerialaction, pick]
  lift: [dispositivematerialaction, pick]
  lift up: [dispositivematerialaction, pick]
  grasp: [dispositivematerialaction, grasp]
  grab: [dispositivematerialaction, grasp]
  take hold of: [dispositivematerialaction, grasp]
  find: [dispositivematerialaction, find]
  locate: [dispositivematerialaction, find]
  look for: [dispositivematerialaction, find]
  search for: [dispositivematerialaction, find]
  look at: [dispositivematerialaction, find]
  go to: [nonaffectingdirectedmotion, go]
  navigate to: [nonaffectingdirectedmotion, go]
  drive to: [nonaffectingdirectedmotion, go]
  move to: [nonaffectingdirectedmotion, go]
  come to: [nonaffectingdirectedmotion, go]
  head to: [nonaffectingdirectedmotion, go]
  approach: [nonaffectingdirectedmotion, go]
  go: [nonaffectingdirectedmotion, go]
nouns:                     # word: the object type it names (plural forms are derived: cups, mugs)
  cup: cup
  mug: cup
  tray: tray
  table: table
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
  both: [all, 2]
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
colours: [red, green, blue, yellow, white, black]
directions:                # where to: only the action's placement (not "the cups to the table")
  to: "on"                 # quoted: YAML would read a bare on as true
  onto: "on"
  into: in
prepositions:              # where: a placement, or where a thing is ("the cup on the tray")
  "on": "on"
  on top of: "on"
  inside: in
  in: in
  near: near
  next to: near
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
instruments: [using, with]   # "using the tray", "with the tray": a manner using it
manners:                   # adverbs: the manner they give
  gently: gently
  carefully: gently
pronouns: [it, them]
sources: [from, "off", off of, out of]   # where a thing is taken from (GUM-Space's source); quoted: a bare off is false
people: [me, us]           # who a thing is for: a recipient (the shipped scenes have nobody to give it to)
partitives: [of]           # "one of the cups", "all of the mugs"
conjunctions: [and, then, and then, after that, and after that]   # chain commands, in order
ignored:                   # requests and politeness carry no meaning for the plan
  [please, robot, could you, can you, would you, will you, could you please, can you please,
   would you please, i want you to, i would like you to, kindly, go ahead and, that is, which is,
   that are, which are, people, persons, guests, first, finally, up, down]   # "pick it up": the particle after the object
