# breakfast.yaml with a misspelt field, for the error it gives (docs/scenes.md)
name: breakfast
parameters:
  cups: 2
settings:
  base-candidates: 10
room:
  x: [-3.0, 3.0]
  y: [-3.0, 3.0]
furniture:
  - name: counter
    type: table
    model: table/table.urdf
    pose: [-1.2, 0.0, 0.0]
    aliases: [the counter]
  - name: breakfast-table
    type: table
    model: table/table.urdf
    pose: [1.2, 0.0, 0.0]
    yaw: 1.5708
    aliases: [the breakfast table]
objects:
  - repeat: cups
    name: cup-{i}
    type: cup
    model: objects/mug.urdf
    colors: [red, blue]
    on: counter
    region: [[-0.5, 0.5], [-0.3, 0.3]]
robot:
  model: franka_panda/panda.urdf
  start: [-1.2, -1.4, 1.5708]
  arm-hieght: 0.45
locations:
  - repeat: cups
    name: cup-goal-{i}
    along: breakfast-table
    inset: 0.1
    spacing: 0.3
goal:
  - repeat: cups
    object: cup-{i}
    location: cup-goal-{i}
