# block_in_open_drawer: the drawer starts open; grasp the block and put it in.
base: ../task.yaml
description: put the block into the drawer that starts open (two skills)

objects:
  drawers:
    - {name: drawer, front_x: [0.74, 0.80], y: [-0.56, -0.48]}
  blocks:
    - {name: block, colour: green, x: [0.47, 0.65], y: [-0.22, -0.02], yaw: [-0.7853981634, 0.7853981634]}

init: [open(drawer)]

goal:
  - {name: block_grasped, when: [holding(block)], reward: 70}
  - {name: block_in_drawer, when: ["in(block, drawer)"], reward: 100}

skills: [grasp:block, put:drawer, push:drawer]

env:
  max_steps: 6
scene_overrides:
  drawer: {bottom: 0.08}   # a raised floor: a shorter drop, fewer blocks bouncing out (docs/results/tasks_expert)
