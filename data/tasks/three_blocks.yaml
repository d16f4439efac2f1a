# three_blocks: open the drawer, put the red, blue and yellow blocks into it in
# that order and close it: eight skills.
base: ../task.yaml
description: open the drawer, put the red, the blue and the yellow block into it, and close it (eight skills)

objects:
  drawers:
    - {name: drawer, front_x: [0.74, 0.80], y: [-0.56, -0.48]}
  blocks:
    - {name: red, colour: red, x: [0.47, 0.53], y: [-0.22, -0.12], yaw: [-0.7853981634, 0.7853981634]}
    - {name: blue, colour: blue, x: [0.59, 0.65], y: [-0.10, -0.02], yaw: [-0.7853981634, 0.7853981634]}
    - {name: yellow, colour: yellow, x: [0.59, 0.65], y: [-0.24, -0.17], yaw: [-0.7853981634, 0.7853981634]}

init: [closed(drawer)]

goal:
  - {name: drawer_open, when: [open(drawer)], reward: 30}
  - {name: red_grasped, when: [holding(red)], reward: 30}
  - {name: red_in_drawer, when: ["in(red, drawer)"], reward: 40}
  - {name: blue_grasped, when: [holding(blue)], reward: 40}
  - {name: blue_in_drawer, when: ["in(red, drawer)", "in(blue, drawer)"], reward: 50}
  - {name: yellow_grasped, when: [holding(yellow)], reward: 50}
  - {name: yellow_in_drawer, when: ["in(red, drawer)", "in(blue, drawer)", "in(yellow, drawer)"], reward: 60}
  - {name: drawer_closed, when: ["in(red, drawer)", "in(blue, drawer)", "in(yellow, drawer)", closed(drawer)], reward: 100}

skills: [pull:drawer, grasp:red, grasp:blue, grasp:yellow, put:drawer, push:drawer]

env:
  max_steps: 14
grasp: {other_axis: true}   # a neighbouring block can leave the aligned axis no free pre-grasp
scene_overrides:
  drawer: {bottom: 0.08}   # a raised floor: a shorter drop, fewer blocks bouncing out (docs/results/tasks_expert)
