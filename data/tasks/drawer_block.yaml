# drawer_block: the paper's task (§IV). Open the drawer, put the block into it
# and close it. The default task: the same task as data/task.yaml, whose skill,
# planner and motion settings it takes (base:), written out as objects, goal
# and skills (docs/tasks.md). Its four instances are in the paper's skill
# order, so runs on it equal runs on data/task.yaml bit for bit.
base: ../task.yaml
description: open the drawer, put the block into it and close it (the paper's task)

objects:
  drawers:
    - {name: drawer, front_x: [0.74, 0.80], y: [-0.56, -0.48]}
  blocks:
    - {name: block, colour: green, x: [0.47, 0.65], y: [-0.22, -0.02], yaw: [-0.7853981634, 0.7853981634]}

init: [closed(drawer)]

goal:
  - {name: drawer_open, when: [open(drawer)], reward: 60}
  - {name: block_grasped, when: [holding(block)], reward: 70}
  - {name: block_in_drawer, when: ["in(block, drawer)"], reward: 80}
  - {name: drawer_closed, when: ["in(block, drawer)", closed(drawer)], reward: 100}

skills: [pull:drawer, grasp:block, push:drawer, put:drawer]

# The paper's exploration regions (data/task.yaml's bounds), per skill instance:
# a task with objects: otherwise derives them from where its targets are sampled.
bounds:
  pull:drawer:  {x: [0.60, 0.80], y: [-0.64, -0.40]}
  grasp:block:  {x: [0.44, 0.68], y: [-0.26, 0.02]}
  push:drawer:  {x: [0.40, 0.62], y: [-0.64, -0.40]}
  put:drawer:   {x: [0.56, 0.76], y: [-0.64, -0.40]}
