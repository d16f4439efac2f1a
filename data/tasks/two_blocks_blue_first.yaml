# two_blocks_blue_first: two_blocks' objects and skill instances with the
# order reversed (blue, then red): the same skill set needs a different
# sequence, so a policy must read the history of skills, not just the set.
base: two_blocks.yaml
description: open the drawer, put the blue block and then the red block into it, and close it

goal:
  - {name: drawer_open, when: [open(drawer)], reward: 40}
  - {name: blue_grasped, when: [holding(blue)], reward: 40}
  - {name: blue_in_drawer, when: ["in(blue, drawer)"], reward: 50}
  - {name: red_grasped, when: [holding(red)], reward: 50}
  - {name: red_in_drawer, when: ["in(red, drawer)", "in(blue, drawer)"], reward: 60}
  - {name: drawer_closed, when: ["in(red, drawer)", "in(blue, drawer)", closed(drawer)], reward: 100}
grasp: {other_axis: true}   # a neighbouring block can leave the aligned axis no free pre-grasp
scene_overrides:
  drawer: {bottom: 0.08}   # a raised floor: a shorter drop, fewer blocks bouncing out (docs/results/tasks_expert)
