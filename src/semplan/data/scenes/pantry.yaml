# A manner's consequences in a small kitchen: a fragile vase and a heavy jug to carry to the other table.
# A grasp's force is the manner's strength times 1 +- 0.2 (world/simulation/grip.py): the default
# grasp (force 0.8-1.2) breaks the vase (fragility 0.65: it breaks above 1.05) in some runs and lets
# the jug (2 kg: it needs more than 1.0) slip in others; gently (half the strength) spares the vase
# but cannot hold the jug; firmly (1.5 times) holds the jug and breaks the vase (docs/scenes.md:
# mass and fragility; README: manners).
name: pantry
room:
  x: [-3.0, 3.0]
  y: [-2.5, 2.5]
furniture:
  - name: counter
    type: table
    model: table/table.urdf
    pose: [-1.2, 0.0, 0.0]
    aliases: [the counter]
  - name: dining-table
    type: table
    model: table/table.urdf
    pose: [1.2, 0.0, 0.0]
    aliases: [the dining table, the other table]
objects:
  - name: vase
    type: vase
    model: models/vase.urdf
    color: blue
    on: counter
    region: [[-0.5, 0.0], [-0.3, 0.3]]
    fragility: 0.65
    mass: 0.5
  - name: jug
    type: jug
    model: models/jug.urdf
    color: white
    on: counter
    region: [[0.1, 0.5], [-0.3, 0.3]]
    mass: 2.0
robot:
  model: franka_panda/panda.urdf
  start: [-1.2, -1.3, 1.5708]
  arm-height: 0.45
locations:
  - name: vase-place
    pose: [1.0, -0.3, 0.626]
    support: dining-table
  - name: jug-place
    pose: [1.4, -0.3, 0.626]
    support: dining-table
goal:
  - {object: vase, location: vase-place}
  - {object: jug, location: jug-place}
