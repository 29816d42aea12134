# An apartment: kitchen, dining room, living room, bedroom and a corridor between them; two people.
#
# The fields a home adds to a scene (docs/scenes.md: rooms and people):
#   rooms:      named axis-aligned rectangles inside `room` (they may share borders, not overlap);
#               `aliases` are how instructions name them. Walls stand on every border of a room
#               (shared or outer) except at doorways: base paths go through doorways, so a distance
#               across rooms is the length of the path the base drives.
#   doorways:   {between: [room, room], at: [x, y], width: m}: a gap in the wall the two rooms share,
#               centred at `at` (which must lie on that wall; width 0.9 m unless given).
#   people:     {name, aliases, pose: [x, y, yaw] | poses: [[x, y, yaw], ...], room, model}: `poses` lets
#               each seed choose where the person is; `room` is the room the instructions assume them
#               in (default: the room of the first pose); a person who is elsewhere in a run is not found
#               there (`person-not-found`). `model`: a URDF standing on its origin, z up (default
#               models/person.urdf, a simple body; pybullet_data's humanoid is y-up and would lie down).
#               People are bodies the base drives around and the camera sees, not objects or furniture.
#   speaker:    the person who gives the instructions ("me").
#   objects:    `mass` (kg) and `fragility` (0 unbreakable .. 1) besides the usual fields; left out,
#               they come from the object's type (scene.TYPE_DEFAULTS: a cup 0.25 kg and 0.6, a bottle
#               0.9 kg and 0.4, a box 1.2 kg and 0, ...). A grasp too weak for the mass slips while
#               carried (object-dropped); one too strong for the fragility breaks it (object-broken).
#   (The schema as first proposed, kept: rooms, doorways, people with pose and room, speaker; added:
#   `poses` for a seeded choice of where a person is, and `model`.)
# Language: the shipped lexicon reads "mug" as the type cup, so "the mug" denotes this scene's cups;
# the mugs here are of type mug (a scene or lexicon that tells them apart names them so).
name: apartment
parameters:
  cups: 4
settings:
  base-candidates: 10
  drive-weight: 1.0
  target-weight: 0.5
room:
  x: [-6.0, 6.0]
  y: [-4.0, 4.0]
rooms:
  - {name: kitchen, aliases: [the kitchen], x: [-6.0, -1.0], y: [0.0, 4.0]}
  - {name: dining-room, aliases: [the dining room], x: [-6.0, -1.0], y: [-4.0, 0.0]}
  - {name: corridor, aliases: [the corridor, the hall, the hallway], x: [-1.0, 1.0], y: [-4.0, 4.0]}
  - {name: living-room, aliases: [the living room, the lounge], x: [1.0, 6.0], y: [0.0, 4.0]}
  - {name: bedroom, aliases: [the bedroom], x: [1.0, 6.0], y: [-4.0, 0.0]}
doorways:
  - {between: [kitchen, dining-room], at: [-2.0, 0.0], width: 1.2}
  - {between: [kitchen, corridor], at: [-1.0, 2.6], width: 1.0}
  - {between: [dining-room, corridor], at: [-1.0, -2.0], width: 1.0}
  - {between: [living-room, corridor], at: [1.0, 2.0], width: 1.0}
  - {between: [bedroom, corridor], at: [1.0, -2.6], width: 1.0}
furniture:
  - name: counter
    type: counter
    model: models/counter.urdf
    pose: [-4.2, 3.6, 0.0]
    aliases: [the counter, the kitchen counter]
  - name: kitchen-table
    type: table
    model: table/table.urdf
    pose: [-3.8, 1.6, 0.0]
    aliases: [the kitchen table]
  - name: dining-table
    type: table
    model: table/table.urdf
    pose: [-3.6, -2.2, 0.0]
    aliases: [the dining table]
  - name: sofa
    type: sofa
    model: models/sofa.urdf
    pose: [3.8, 3.45, 0.0]
    yaw: 3.1416
    aliases: [the sofa, the couch]
  - name: coffee-table
    type: table
    model: table/table.urdf
    pose: [3.8, 1.5, 0.0]
    scale: 0.8
    aliases: [the coffee table, the living room table]
  - name: shelf
    type: shelf
    model: models/shelf.urdf
    pose: [5.75, 1.2, 0.0]
    yaw: 1.5708
    aliases: [the shelf, the bookshelf]
  - name: bed
    type: bed
    model: models/bed.urdf
    pose: [4.6, -2.8, 0.0]
    aliases: [the bed]
  - name: nightstand
    type: nightstand
    model: models/nightstand.urdf
    pose: [2.9, -3.7, 0.0]
    aliases: [the nightstand, the bedside table]
objects:
  - name: tray
    type: tray
    model: models/serving-tray.urdf
    holds: {cup: 3, mug: 3}
    on: kitchen-table
    region: [[-0.5, 0.5], [-0.3, 0.3]]
  - repeat: cups
    name: cup-{i}
    type: cup
    model: objects/mug.urdf
    colors: [red, green, blue, yellow]
    on: kitchen-table
    region: [[-0.6, 0.6], [-0.35, 0.35]]
    yaw: [0.0, 6.283]
  - name: mug-1
    type: mug
    model: objects/mug.urdf
    color: white
    on: counter
    region: [[-0.6, 0.0], [-0.15, 0.15]]
    yaw: [0.0, 6.283]
  - name: bowl-1
    type: bowl
    model: models/bowl.urdf
    color: white
    on: counter
    region: [[0.2, 0.6], [-0.15, 0.15]]
  - name: bottle-1
    type: bottle
    model: models/bottle.urdf
    color: green
    on: dining-table
    region: [[-0.5, 0.5], [-0.3, 0.3]]
  - name: bowl-2
    type: bowl
    model: models/bowl.urdf
    color: blue
    on: coffee-table
    region: [[-0.35, 0.35], [-0.2, 0.2]]
  - name: mug-2
    type: mug
    model: objects/mug.urdf
    color: black
    on: coffee-table
    region: [[-0.35, 0.35], [-0.2, 0.2]]
    yaw: [0.0, 6.283]
  - name: box-1
    type: box
    model: models/food-box.urdf
    color: brown
    on: shelf
    region: [[-0.3, 0.3], [-0.08, 0.08]]
  - name: bottle-2
    type: bottle
    model: models/bottle.urdf
    color: red
    on: nightstand
    region: [[-0.1, 0.1], [-0.1, 0.1]]
people:
  - {name: anna, aliases: [anna], pose: [2.4, 3.0, -1.5708], room: living-room}
  - {name: bob, aliases: [bob], poses: [[4.6, -1.3, 1.5708], [4.8, -1.4, 1.5708], [-4.8, -0.8, 0.0]],
     room: bedroom}
speaker: anna
robot:
  model: franka_panda/panda.urdf
  start: [0.0, 0.0, 1.5708]
  footprint: [0.5, 0.5]
  arm-height: 0.45
locations:
  - repeat: cups
    name: cup-goal-{i}
    along: dining-table
    inset: 0.1
    spacing: 0.3
goal:
  - repeat: cups
    object: cup-{i}
    location: cup-goal-{i}
    tolerance: 0.03
