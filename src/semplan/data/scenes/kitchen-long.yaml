# The kitchen with tables that grow with the cups: 16 cups on tables four times as long, so that
# the cups start as densely and their goal places stand as far apart (0.3 m) as the kitchen's 4 do
# on its 1.5 x 1.0 m tables. The layout is the kitchen's stretched along the tables' length: the two
# tables end to end with the same 1.7 m between them, the same margins to the walls, every region
# four times as long, the robot in front of the source table's middle. It is what the 16-cup
# benchmark measures "linear in cups" on; the kitchen with cups: 16 measures a crowded table.
# The tables are sized for 16 cups: with fewer, the cups stand sparser than in the kitchen.
name: kitchen-long
parameters:
  cups: 16
  tray-scale: 1.0
settings:
  base-candidates: 10
  drive-weight: 1.0
  target-weight: 0.5
room:
  x: [-8.5, 8.5]
  y: [-3.0, 3.0]
furniture:
  - name: source-table
    type: table
    model: models/long-table.urdf           # next to this file: a 6.0 x 1.0 m table
    pose: [-3.85, 0.0, 0.0]
    aliases: [the source table, the kitchen table]
  - name: destination-table
    type: table
    model: models/long-table.urdf
    pose: [3.85, 0.0, 0.0]
    aliases: [the other table, the dining table, the destination table]
objects:
  - name: tray
    type: tray
    model: models/serving-tray.urdf
    scale: tray-scale
    holds: {cup: 3}
    on: source-table
    region: [[-2.2, 2.2], [-0.3, 0.3]]
  - repeat: cups
    name: cup-{i}
    type: cup
    model: objects/mug.urdf
    colors: [red, green, blue, yellow]
    on: source-table
    region: [[-2.6, 2.6], [-0.4, 0.4]]
    yaw: [0.0, 6.283]
robot:
  model: franka_panda/panda.urdf
  start: [-3.85, -1.4, 1.5708]
  footprint: [0.5, 0.5]
  arm-height: 0.45
locations:
  - repeat: cups
    name: cup-goal-{i}
    along: destination-table
    inset: 0.1
    spacing: 0.3
goal:
  - repeat: cups
    object: cup-{i}
    location: cup-goal-{i}
    tolerance: 0.03
