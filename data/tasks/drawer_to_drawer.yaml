# drawer_to_drawer: two cabinets side by side; the block starts in the right
# drawer and goes into the left one; both end closed. Both drawers have a
# raised floor (see block_out_of_drawer.yaml) so the gripper reaches a block on
# it. The cabinets' centres stay 0.30 m apart (cabinet width 0.295) inside the
# handle lines this arm reaches (scene reach:); at -0.64 the push's back-off
# snagged the right handle in a few scenes.
base: ../task.yaml
description: open both drawers, move the block from the right drawer into the left one, close both (six skills)

objects:
  drawers:
    - {name: right, front_x: [0.74, 0.80], y: [-0.60, -0.59]}
    - {name: left, front_x: [0.74, 0.80], y: [-0.29, -0.28]}
  blocks:
    - {name: block, colour: green, x: [-0.04, -0.01], y: [-0.03, 0.03], yaw: [-0.7853981634, 0.7853981634]}

init: [closed(right), closed(left), "in(block, right)"]

goal:
  - {name: right_open, when: [open(right)], reward: 40}
  - {name: left_open, when: [open(left)], reward: 40}
  - {name: block_grasped, when: [holding(block)], reward: 50}
  - {name: block_in_left, when: ["in(block, left)"], reward: 60}
  - {name: right_closed, when: ["in(block, left)", closed(right)], reward: 70}
  - {name: left_closed, when: ["in(block, left)", closed(right), closed(left)], reward: 100}

skills: [pull:right, pull:left, grasp:block, put:left, push:right, push:left]

env:
  max_steps: 12
grasp: {height_from: support}   # heights above the drawer floor the block rests on
scene_overrides:
  drawer: {bottom: 0.08}
