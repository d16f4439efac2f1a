# The paper's learner (Li et al., §III and §IV-B). Every key is optional and shown
# with its default; `skillseq train --config FILE` reads one like this, and each
# run writes its resolved copy to RUN/config.yaml. Checked on load: an unknown
# key or a bad value stops with file:line.
method: improved            # traditional | improved | improved-literal | random | ppo | schema (--method overrides)

environment:
  kind: task                # task: the ODE/OMPL drawer task; toy: the 2-D stand-in (tests)
  task: ../task.yaml        # task file, relative to this file
  toy:                      # only for kind: toy
    tolerance: 0.05
    travel: 0.2
    max_steps: 10
    rewards: {stage: [60, 70, 80, 100], invalid: -2, collision: -8}

high_level:                 # Q-learning over skill histories, eq. (1)
  epsilon: 0.15             # paper §IV-B
  learning_rate: 0.1        # lr of eq. (1) (the paper gives no value)
  gamma: 0.9                # (the paper gives no value)
  history: 0                # n of h_x(n, t); 0 = the whole episode so far
  terminal: bootstrap       # bootstrap: eq. (1) as written at the last step too; zero: no max term there
  state: skills             # skills: the paper's skill history; skills_outcomes: each skill also marks
                            #   whether it finished a stage (ablation of the history's aliasing)

low_level:                  # the parameter MLP, eq. (2)
  epsilon: 0.15             # P(theta from the exploratory draw, see exploration) (paper §IV-B); 0.5 is
                            #   the best-known value with the object frame (claims/best_lowexp.yaml)
  hidden: [32, 64, 32]      # paper §IV-B
  activation: relu
  shared: true              # one network with a skill one-hot; false: one per skill (ablation)
  adam: {learning_rate: 1.0e-4, beta1: 0.9, beta2: 0.999, epsilon: 1.0e-8}   # lr: paper §IV-B
  batch_size: 32
  epochs: 20                # passes over the (under-sampled) data after each episode
  undersample: true         # random under-sampling, §III-D (false: the ablation)
  undersample_floor: 0      # classes are cut to max(smallest class, this); 0 = the paper's rule
  steps_per_update: 0       # Adam steps per update: 0 = `epochs` passes (compute grows with the data);
                            #   K = exactly K steps on batch_size samples drawn from the training set
                            #   (equal compute with and without under-sampling)
  exploration: uniform      # the draw taken with probability epsilon: uniform in the skill's box, or
                            #   gaussian: clip(net(o) + N(0, noise^2)) to the box
  noise: 0.2                # gaussian std in the box mapped to [-1, 1] (1 = half the box width)
  scarce_samples: 0         # > 0: while the next stage has n < this many positive samples, explore with
                            #   probability epsilon + (scarce_epsilon - epsilon) * (1 - n / scarce_samples); 0 = off
  scarce_epsilon: 0.9
  confirm_stages: 0         # > 0: a positive sample of stage s is confirmed once its episode reaches s + this
                            #   (or the last stage); a stage with >= confirm_min confirmed samples trains on
                            #   those alone (a put that left room for the next put); 0 = off
  confirm_min: 5
  parameter_frame: world    # world: theta in the world frame; object: the network outputs (and learns)
                            #   theta relative to the skill's reference point in the observation, in
                            #   the relative box of task.yaml's relative_bounds (the skill gets world x, y)
  input_bounds: workspace   # network input normalisation: workspace (the table's extents) or
                            #   randomization (the ranges the scene samples: block x/y, handle x/y
                            #   from cabinet x/y and the drawer opening)
  input: observation        # what the network reads: observation (every object's state, the paper's)
                            #   or target (the skill instance's target and a skill one-hot: one size for every task)
                            #   or target_contents (the target and up to 3 blocks already inside it)
  grid_skills: []           # skills (pull, grasp, push, put) whose theta is the most probable cell of a grid
                            #   head over the box (cross-entropy on the positives' cells), not a regression
  grid_cells: 15            # cells per side of that grid

exploration:                # Algorithm 2 (improved, improved-literal)
  coin: 0.5                 # P(an episode takes the low-exploring branch)
  high_updates: paper       # paper: no Q update after a low-exploring episode; always: Q every episode

eval:
  every: 500                # env steps between greedy evaluations (0: only at the end)
  episodes: 10              # scenes
  seed_base: 1000000000     # scene seeds seed_base, seed_base+1, ... (training seeds have bit 63 set)

ppo:                        # the baselines ppo (H-PPO) and schema (task schema); docs/baselines.md
  rollout_steps: 128        # CleanRL/SB3: 2048; a run is 10 000 skill calls, so 128 (78 updates, not 4)
  minibatch_size: 64        # SB3 batch_size (2 minibatches per rollout)
  epochs: 10                # CleanRL update_epochs / SB3 n_epochs
  gamma: 0.99
  gae_lambda: 0.95
  clip: 0.2
  entropy_coef: 0.01        # CleanRL (discrete) ent_coef
  value_coef: 0.5
  max_grad_norm: 0.5
  normalize_advantages: true
  normalize_observations: true   # running mean/std (gym NormalizeObservation), then clipped
  clip_observations: 10
  normalize_rewards: true        # / running std of the discounted return (gym NormalizeReward), then clipped
  clip_rewards: 10
  log_std_init: 0           # std 1 in the skill's box mapped to [-1, 1] (CleanRL actor_logstd 0)
  hidden: [32, 64, 32]      # the paper's MLP, shared trunk
  activation: tanh          # CleanRL's PPO networks
  adam: {learning_rate: 3.0e-4, beta1: 0.9, beta2: 0.999, epsilon: 1.0e-5}   # CleanRL
  schema_learning_rate: 1.0e-2   # schema logits only: at 3e-4 Adam moves a free logit < 1 per 10 000 steps

checkpoint:
  every: 10                 # episodes

progress:
  every: 10                 # episodes per progress line on stderr
