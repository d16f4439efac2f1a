# two_blocks: open the drawer, put the red block and then the blue one into it,
# and close it: six skills (pull, grasp:red, put, grasp:blue, put, push). The
# paper's skill, planner and motion settings (base:); the two blocks share the
# paper's block range, split so that they never start in one place.
base: ../task.yaml
description: open the drawer, put the red block and then the blue block into it, and close it

objects:
  drawers:
    - {name: drawer, front_x: [0.74, 0.80], y: [-0.56, -0.48]}
  blocks:
    - {name: red, colour: red, x: [0.47, 0.53], y: [-0.22, -0.12], yaw: [-0.7853981634, 0.7853981634]}
    - {name: blue, colour: blue, x: [0.59, 0.65], y: [-0.12, -0.02], yaw: [-0.7853981634, 0.7853981634]}

init: [closed(drawer)]

goal:
  - {name: drawer_open, when: [open(drawer)], reward: 40}
  - {name: red_grasped, when: [holding(red)], reward: 40}
  - {name: red_in_drawer, when: ["in(red, drawer)"], reward: 50}
  - {name: blue_grasped, when: [holding(blue)], reward: 50}
  - {name: blue_in_drawer, when: ["in(red, drawer)", "in(blue, drawer)"], reward: 60}
  - {name: drawer_closed, when: ["in(red, drawer)", "in(blue, drawer)", closed(drawer)], reward: 100}

skills: [pull:drawer, grasp:red, grasp:blue, push:drawer, put:drawer]

env:
  max_steps: 12
grasp: {other_axis: true}   # a neighbouring block can leave the aligned axis no free pre-grasp
scene_overrides:
  drawer: {bottom: 0.08}   # a raised floor: a shorter drop, fewer blocks bouncing out (docs/results/tasks_expert)
