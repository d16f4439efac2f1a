# stack_blocks: put the red block on the blue one (Put onto a block).
base: ../task.yaml
description: stack the red block on the blue block (two skills)

objects:
  blocks:
    - {name: red, colour: red, x: [0.47, 0.53], y: [-0.22, -0.12], yaw: [-0.7853981634, 0.7853981634]}
    - {name: blue, colour: blue, x: [0.59, 0.65], y: [-0.12, -0.02], yaw: [-0.7853981634, 0.7853981634]}

goal:
  - {name: red_grasped, when: [holding(red)], reward: 70}
  - {name: red_on_blue, when: ["on(red, blue)"], reward: 100}

skills: [grasp:red, grasp:blue, "put:on:blue", "put:on:red"]

env:
  max_steps: 6

put: {place_clearance: 0.02}   # release 2 cm above the face below (the planner pads the held block by more than 5 mm)
grasp: {other_axis: true}   # a neighbouring block can leave the aligned axis no free pre-grasp
