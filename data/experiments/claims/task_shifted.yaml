# data/task.yaml with every relative box moved off its target (claims/best.yaml's
# improved-best-shifted), to measure how much of the object frame's gain is the
# prior of boxes centred on the oracle's aim points: each box keeps its size and
# is shifted by a quarter of its width in +x and +y, so an untrained network's
# output (about the box centre) misses the target by 2.5-3.5 cm per coordinate
# (Grasp's tolerance: 1.5-2 cm). Everything else must stay a copy of
# data/task.yaml (the code's defaults differ from it); learning_test checks that.
scene: ../../scenes/drawer.yaml

planner:                 # OMPL joint-space planning (see planning/planner_config.h)
  planner: RRTConnect    # any name from `skillseq plan-bench --list`
  range: 0.0             # 0 = OMPL's default extension
  goal_bias: 0.05
  max_checks: 5000       # the budget is validity checks: deterministic; 100/100 of plan-bench at 5000 (README, Performance)
  max_iterations: 0      # planner iterations (termination-condition evaluations), integer >= 0; 0 = no limit
  time_limit: 0.0        # wall-clock limit, 0 = none (only on request: breaks determinism)
  check_resolution: 0.001  # 0.012 rad between checked states (the joint box diagonal is 12.4 rad)
  simplify: true
  simplify_max_checks: 300 # validity checks shortcutting may spend (README, Performance); 0 = simplifyMax, no limit
  try_direct: true       # return the straight joint-space line when it is valid
  stop_on_first_solution: true  # optimizing planners (RRT*, ...) return their first exact solution
  params: {}             # OMPL ParamSet values, e.g. {intermediate_states: 1} or "name=value, ..."; none by default

ik:
  max_iterations: 100
  restarts: 24
  position_tolerance: 1.0e-4
  orientation_tolerance: 1.0e-3
  damping: 1.0e-4        # [0, 1000]: lambda = |e|^2 / 2 + damping in (J'J + lambda I) dq = J'e
  max_step: 0.4          # rad, [1e-9, 10]: clip of each step (max-norm)
  nullspace_gain: 0.1    # [0, 1]: fraction of (preferred - q) added per step in the null space; 0 = off

collision:
  padding: 0.01         # keeps planned motions 1 cm off obstacles (tracking deviates a little)

cartesian:
  step: 0.005
  rotation_step: 0.05    # rad, [1e-6, 3.2]: largest TCP rotation between points of a line
  max_joint_jump: 0.3

motion:
  velocity_scale: 0.85
  acceleration: 12.0
  line_speed: 0.4
  line_acceleration: 2.0
  contact_speed: 0.2
  settle_time: 0.02
  tracking_limit: 0.08
  guard_limit: 0.03
  gripper_close_time: 0.4
  gripper_open_time: 0.3
  gripper_settle: 0.04   # a gripper action ends once both fingers stay slower than
  gripper_still_speed: 0.002  #   this [m/s] for gripper_settle [s]; 0: wait the times above out
  return_home: false     # true: Pull, Push and Put end back at the home posture

pull:
  approach: 0.10
  stroke: 0.19
  back_off: 0.04
  lift: 0.10
  stroke_step_multiple: 2   # the stroke steps the physics at 2 x physics.dt (tolerance within 0.03; 1: every dt)

grasp:
  mode: friction         # friction | attach
  pregrasp_height: 0.12
  grasp_height: 0.02
  lift_height: 0.15
  yaw_search_radius: 0.06
  lift_step_multiple: 2     # the lift with the block at 2 x physics.dt (grasp and put curves unchanged; 1: every dt)

push:
  approach: 0.06
  stroke: 0.22
  back_off: 0.08
  stroke_step_multiple: 4   # the guarded stroke at 4 x physics.dt (tolerance curves unchanged; 1: every dt)

put:
  carry_height: 0.2875
  release_height: 0.2175
  carry_step_multiple: 1    # every dt: at 3 the oracle's stage 4 fell to 0.98 over 300 scenes (docs/performance.md)

# Exploration regions of each skill's (x, y) parameter.
bounds:
  pull:  {x: [0.60, 0.80], y: [-0.64, -0.40]}
  grasp: {x: [0.44, 0.68], y: [-0.26, 0.02]}
  push:  {x: [0.40, 0.62], y: [-0.64, -0.40]}
  put:   {x: [0.56, 0.76], y: [-0.64, -0.40]}

# The same regions relative to each skill's reference point, for the learner's
# low_level.parameter_frame: object (unused in the default world frame).
# Reference points, read from the observation (block xyz, handle xyz): grasp the
# block centre; pull and push the handle bar centre; put the drawer box centre
# (handle + handle.offset + drawer.depth / 2 along x: the oracle's put target,
# which the handle alone would place 0.19 m off). Centred where the oracle aims
# (push 2.1 cm in front of the bar), a few times each skill's tolerance wide.
# Caveat: centring them there is prior knowledge the world frame does not get
# (a freshly initialised network outputs about the box centre, i.e. near the
# oracle); shift a box off its target to measure how much of a gain that explains.
relative_bounds:
  pull:  {x: [-0.025, 0.075], y: [-0.03, 0.09]}
  grasp: {x: [-0.025, 0.075], y: [-0.025, 0.075]}
  push:  {x: [-0.05, 0.07], y: [-0.03, 0.09]}
  put:   {x: [-0.035, 0.105], y: [-0.035, 0.105]}

env:
  max_steps: 10
  rewards:
    stage: [60, 70, 80, 100]
    invalid: -2
    collision: -8
  observe_block_yaw: false  # true: the learner also observes the block's yaw, folded to [-pi/4, pi/4)
                            #   (a cube repeats every quarter turn); the paper observes positions only
