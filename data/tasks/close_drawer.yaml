# close_drawer: push an open drawer shut, with a block already inside.
base: ../task.yaml
description: close the open drawer that holds the block (one skill)

objects:
  drawers:
    - {name: drawer, front_x: [0.74, 0.80], y: [-0.56, -0.48]}
  blocks:
    - {name: block, colour: green, yaw: [-0.7853981634, 0.7853981634]}

init: [open(drawer), "in(block, drawer)"]

goal:
  - {name: drawer_closed, when: ["in(block, drawer)", closed(drawer)], reward: 100}

skills: [pull:drawer, push:drawer]

env:
  max_steps: 4
