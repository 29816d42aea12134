# The GUM-3 and GUM-Space concepts and relations semplan's rules use, with their sub-concept and
# sub-relation links. Written for semplan from the published structure of the Generalized Upper Model
# (Bateman et al.) and GUM-Space; the GUM OWL files themselves are not shipped (CC BY-NC-ND).
# Names are compared case- and hyphen-insensitively: DispositiveMaterialAction = dispositive-material-action.
# Each entry: name: [parents]. "thing" (GUMThing) is the top of everything.

concepts:
  thing: []
  element: [thing]
  configuration: [thing]
  doingandhappening: [configuration]
  affectingaction: [doingandhappening]
  nonaffectingaction: [doingandhappening]
  dispositivematerialaction: [affectingaction]
  creativematerialaction: [affectingaction]
  affectingspatialaction: [dispositivematerialaction]
  affectingdirectedmotion: [affectingspatialaction]
  nonaffectingspatialaction: [nonaffectingaction]
  nonaffectingdirectedmotion: [nonaffectingspatialaction]
  motion: [doingandhappening]
  directedmotion: [motion]
  orientationchange: [motion]
  mentalprocess: [configuration]
  perception: [mentalprocess]
  sayingandsensing: [configuration]
  saying: [sayingandsensing]   # "say hello to Anna", "tell me how many cups ..." (semplan.language)
  beingandhaving: [configuration]
  spatiallocating: [beingandhaving]
  simplething: [element]
  decomposableobject: [simplething]
  nondecomposableobject: [simplething]
  spatialobject: [simplething]
  quality: [element]
  spatialquality: [quality]
  mannerquality: [quality]

relations:
  relation: [thing]
  participant: [relation]
  actor: [participant]
  actee: [participant]
  senser: [participant]
  phenomenon: [participant]
  addressee: [participant]     # to whom a saying is said
  verbiage: [participant]      # what is said (text, or the question whose answer is said)
  beneficiary: [participant]
  client: [beneficiary]
  recipient: [beneficiary]
  circumstantial: [relation]
  generalizedmeans: [circumstantial]
  manner: [generalizedmeans]
  instrumental: [generalizedmeans]
  means: [generalizedmeans]
  accompaniment: [circumstantial]
  spatiotemporal: [circumstantial]
  spatiallocatingrelation: [spatiotemporal]
  placement: [spatiallocatingrelation]
  source: [spatiallocatingrelation]
  destination: [spatiallocatingrelation]
  route: [spatiallocatingrelation]
  direction: [spatiallocatingrelation]
  relatum: [relation]
  hasspatialmodality: [relation]
  quantity: [relation]
  cardinality: [quantity]
  attribute: [relation]
  colour: [attribute]
  processinconfiguration: [relation]

# Keys of semplan's own program semspecs (section 2.1: ":fn and :args" are non-GUM keys; the manner
# keys carry function objects). Known, so `semplan rules check` does not flag them, but outside GUM.
program:
  fn: [thing]
  args: [thing]
  precede: [thing]
  follow: [thing]
  circumstance: [thing]
  extent: [thing]          # "two at a time" (semplan.language)
  conjunction: [thing]     # "do this and that": the two commands are :first and :then
  first: [thing]
  then: [thing]
  query: [thing]           # a question the robot answers from what it sees: how-many, what
