# block_out_of_drawer: the block starts inside the closed drawer: open it, take
# the block out and set it down on a table region. The drawer has a raised
# floor (9 cm of bottom board: 7 cm deep inside) so that the gripper, whose
# base rides 9.5 cm above the tool point, reaches a block on it, and the grasp
# measures its heights from what the block rests on.
base: ../task.yaml
description: open the drawer, take the block out and put it on the table's left region (three skills)

objects:
  drawers:
    - {name: drawer, front_x: [0.74, 0.80], y: [-0.56, -0.48]}
  blocks:
    - {name: block, colour: green, x: [-0.04, -0.01], y: [-0.03, 0.03], yaw: [-0.7853981634, 0.7853981634]}
  regions:
    - {name: table_left, x: [0.46, 0.58], y: [-0.16, -0.04]}

init: [closed(drawer), "in(block, drawer)"]

goal:
  - {name: drawer_open, when: [open(drawer)], reward: 60}
  - {name: block_grasped, when: [holding(block)], reward: 70}
  - {name: block_on_region, when: ["at(block, table_left)"], reward: 100}

skills: [pull:drawer, grasp:block, put:drawer, put:table_left, push:drawer]

env:
  max_steps: 8
grasp: {height_from: support}
put: {place_clearance: 0.02}
scene_overrides:
  drawer: {bottom: 0.08}
