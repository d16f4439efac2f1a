# sort_by_colour: two cabinets side by side (drawer_to_drawer.yaml's layout);
# the red block goes into the right drawer, the blue one into the left, both
# drawers end closed: eight skills.
base: ../task.yaml
description: open both drawers, red block into the right drawer, blue into the left, close both (eight skills)

objects:
  drawers:
    - {name: right, front_x: [0.74, 0.80], y: [-0.60, -0.59]}
    - {name: left, front_x: [0.74, 0.80], y: [-0.29, -0.28]}
  blocks:
    - {name: red, colour: red, x: [0.46, 0.50], y: [-0.07, -0.01], yaw: [-0.7853981634, 0.7853981634]}
    - {name: blue, colour: blue, x: [0.62, 0.66], y: [-0.07, -0.01], yaw: [-0.7853981634, 0.7853981634]}

init: [closed(right), closed(left)]

goal:
  - {name: right_open, when: [open(right)], reward: 30}
  - {name: left_open, when: [open(left)], reward: 30}
  - {name: red_grasped, when: [holding(red)], reward: 40}
  - {name: red_in_right, when: ["in(red, right)"], reward: 50}
  - {name: blue_grasped, when: [holding(blue)], reward: 50}
  - {name: blue_in_left, when: ["in(red, right)", "in(blue, left)"], reward: 60}
  - {name: right_closed, when: ["in(red, right)", "in(blue, left)", closed(right)], reward: 70}
  - {name: left_closed, when: ["in(red, right)", "in(blue, left)", closed(right), closed(left)], reward: 100}

skills: [pull:right, pull:left, grasp:red, grasp:blue, put:right, put:left, push:right, push:left]

env:
  max_steps: 14
scene_overrides:
  drawer: {bottom: 0.08}   # the raised floor of drawer_to_drawer: a shorter drop
grasp: {other_axis: true}   # a neighbouring block can leave the aligned axis no free pre-grasp
