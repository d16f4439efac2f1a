# The paper's scene: a Baxter right arm, a table, a cabinet with a sliding
# drawer, and a block. World frame = Baxter base (torso) frame, 0.93 m above
# the floor; +x ahead, +y left, z up. Lengths m, masses kg, times s.
# Layout from shared/facts/workspace.md (reachability study of this arm);
# contact and solver settings from shared/facts/ode-contacts.md.
robot: ../robots/baxter/baxter_right_arm.urdf

table:
  top_z: -0.155          # 0.775 m above the floor (Gazebo cafe_table height)
  thickness: 0.04
  x: [0.35, 1.10]
  y: [-0.80, 0.10]

# Meta-World drawer case scaled 1.25x, opening toward the robot (-x).
cabinet:
  width: 0.295
  depth: 0.25
  height: 0.21
  side_wall: 0.02
  top: 0.02
  bottom: 0.035

drawer:
  width: 0.25
  depth: 0.225
  height: 0.15
  wall: 0.02
  bottom: 0.02
  centre_z: 0.1125       # inner floor at table + 0.0575, rims at table + 0.1875
  back_gap: 0.005
  travel: 0.20
  mass: 0.5
  damping: 2.0           # N s/m
  friction: 0.5          # N; a friction motor keeps Dantzig's LCP well posed

handle:
  radius: 0.01125        # bar diameter 22.5 mm: the slot-2 fingers close to 16 mm
  length: 0.125
  offset: 0.075
  mass: 0.06

block:
  size: 0.04             # slot-2 fingers open to 58 mm: 9 mm each side
  mass: 0.1

contact:
  stiffness: 20000.0     # per contact point, N/m
  damping: 50.0          # per contact point, N s/m
  mu_gripper: 1.0
  mu_default: 0.5
  max_contacts: 4

physics:
  dt: 0.004             # 2 ms gave the same oracle and tolerance results at twice the cost (docs/scene.md, Physics)
  stepper: dantzig
  quickstep_iterations: 50
  erp: 0.2
  cfm: 1.0e-5
  gravity: -9.81
  arm_gravity_compensation: true
  max_speed: 20.0
  max_solver_messages: 3   # an episode reaching this many ODE LCP messages counts as diverged (isolated ones are round-off)
  broad_phase: simple    # simple | hash | sap (README, Performance)
  arm: hybrid            # hybrid: kinematic arm on contact-free steps | dynamic | kinematic (breaks guarded moves)
  contact_dynamic_links: 3  # hybrid, contact steps outside guarded moves: dynamic arm links from the hand (3: the wrist; 7: all)
  auto_disable: true     # block and drawer sleep at rest
  free_motion: skip      # contact-free steps: kinematic arm and fingers, ODE not stepped, collision checks skipped while provably clear | step | dynamic
  carry: rigid           # a block held in the air, still in the hand: rides it kinematically until anything else touches | dynamic (ODE steps the friction grip)
  carry_settle_steps: 20 # steps the held block must be still in the hand first
  carry_still_speed: 0.002  # still: speed relative to the hand below this [m/s], at the block's centre and its faces

control:
  arm_gain: 20.0
  finger_gain: 20.0
  finger_max_speed: 0.1
  finger_force: 20.0
  mimic_gain: 50.0
  mimic_max_speed: 0.5
  mimic_force: 40.0
  finger_inset: 0.0005
  home: [0.177, -1.441, 0.024, 1.849, -0.003, 1.162, 0.203]

randomization:
  cabinet_front_x: [0.74, 0.80]
  cabinet_y: [-0.56, -0.48]
  block_x: [0.47, 0.65]
  block_y: [-0.22, -0.02]
  block_yaw: [-0.7853981634, 0.7853981634]

# Cabinet placements whose handle line (closed to open) this arm reaches:
# shared/facts/workspace.md 6.2 (all pull lines pass over this rectangle).
# A task's drawers must keep their front_x and y ranges inside it.
reach:
  cabinet_front_x: [0.50, 0.96]
  cabinet_y: [-0.72, -0.26]

stages:
  drawer_open: 0.15
  drawer_closed: 0.01
  lift_height: 0.05
  inside_margin: 0.002
  off_table_drop: 0.05
  rest_speed: 0.05       # m/s: stages 3 and 4 count only with the block at rest in the drawer
  support_tolerance: 0.01  # on(b, b2) and at(b, region): the block's bottom within this of the face below
  lift_from: table       # holding(b): lift_height above the table top (the paper's) | support (what it rests on)
