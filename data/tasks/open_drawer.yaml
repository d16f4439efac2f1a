# open_drawer: pull the drawer open: one skill, the shortest task of the family.
base: ../task.yaml
description: open the drawer (one skill)

objects:
  drawers:
    - {name: drawer, front_x: [0.74, 0.80], y: [-0.56, -0.48]}

init: [closed(drawer)]

goal:
  - {name: drawer_open, when: [open(drawer)], reward: 100}

skills: [pull:drawer, push:drawer]

env:
  max_steps: 4
