# semplan's words for a home: speech, questions and people. Read after english.yaml; a scene
# adds its rooms (as names of type room) and its people's names and aliases (as people) when an
# instruction is read for it.
classes:
  say-37.7:                      # saying something to someone (GUM's saying: an addressee and a verbiage)
    process: saying
    value: say
    members: [say, tell, announce, report, let know]
  greet-37.7:                    # greeting someone: saying hello to them
    process: saying
    value: greet
    members: [greet, welcome, salute]
person-pronouns: [him, her]     # the person named last ("find Anna and give her the cup"); "her cup" stays a determiner
persons: [person, someone, somebody, anyone, anybody, human, man, woman]   # a person, not one named
questions:                       # what a question asks of what the robot sees there
  {how many: how-many, what is: what, what are: what, what can you see: what, what do you see: what,
   what things are: what, which things are: what, what objects are: what, what stands: what,
   what is there: what}
sayings:                         # what may be said (after a saying verb only: elsewhere a greeting is dropped)
  [hello, hi, hey, good morning, good afternoon, good evening, good night, goodbye, bye, thank you, thanks,
   welcome, sorry, dinner is ready, lunch is ready, breakfast is ready, come to the kitchen,
   come to the dining room, the table is set, i am here, "yes", "no"]
