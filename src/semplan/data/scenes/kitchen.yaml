# The paper's Figure 3: cups and a tray on a source table, four goal places on a destination table,
# two on each long side, so that a robot carrying a third cup must usually drive around the table.
# What semplan measures here (semplan demo, 340 natural runs of "set the table for four using the tray"):
# the tray holds at most three cups and three only sometimes; 2+2 is the common pattern and drives less
# than 3+1 (14.3 vs 17.8 m, Welch p = 0.0014; the paper: 18.0 vs 20.4), because a 3+1 run usually goes
# around the destination table once more. Goal places near the table's ends can be reached from its end,
# so some 3+1 runs need no go-around: the size of the difference depends on that (benchmarks/RESULTS.md: how sensitive it is).
name: kitchen
parameters:
  cups: 4                 # scale the task: 8, 16 cups get as many goal places
  tray-scale: 1.0         # the tray's size (1.0: a 0.33 x 0.15 m floor, three cups at most)
settings:                 # how the base chooses where to stand (docs/scenes.md: parameters and settings)
  base-candidates: 10     # valid base poses ranked per go-to (1: the first valid sample)
  drive-weight: 1.0       # cost per metre driven
  target-weight: 0.5      # cost per metre from the targets
room:
  x: [-4.0, 4.0]
  y: [-3.0, 3.0]
furniture:
  - name: source-table
    type: table
    model: table/table.urdf
    pose: [-1.6, 0.0, 0.0]
    aliases: [the source table, the kitchen table]          # how instructions may name it
  - name: destination-table
    type: table
    model: table/table.urdf
    pose: [1.6, 0.0, 0.0]
    aliases: [the other table, the dining table, the destination table]
objects:
  - name: tray
    type: tray
    model: models/serving-tray.urdf        # next to this file
    scale: tray-scale
    holds: {cup: 3}                        # at most three cups fit on it (at tray-scale 1.0)
    on: source-table
    region: [[-0.55, 0.55], [-0.3, 0.3]]   # x and y ranges around the table's centre
  - repeat: cups
    name: cup-{i}
    type: cup
    model: objects/mug.urdf
    colors: [red, green, blue, yellow]
    on: source-table
    region: [[-0.65, 0.65], [-0.4, 0.4]]
    yaw: [0.0, 6.283]
robot:
  model: franka_panda/panda.urdf
  start: [-1.6, -1.4, 1.5708]             # x, y, yaw: in front of the source table
  footprint: [0.5, 0.5]
  arm-height: 0.45
locations:
  - repeat: cups
    name: cup-goal-{i}
    along: destination-table                # the first half on the -y side, the rest on the +y side
    inset: 0.1
    spacing: 0.3
goal:
  - repeat: cups
    object: cup-{i}
    location: cup-goal-{i}
    tolerance: 0.03
