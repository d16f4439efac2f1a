// Configuration of a learning run; field names are the keys of
// data/experiments/learner.yaml (every key optional, defaults below).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learning/adam.h"
#include "learning/ppo_config.h"
#include "learning/toy_env.h"
#include "world/config_reader.h"

namespace skillseq::learning {

/// `environment:` which task the agent learns.
struct EnvironmentConfig {
  std::string kind{"task"};  ///< "task" (skills::TaskEnv, ODE/OMPL) or "toy" (ToyEnv).
  std::string task;          ///< Task file for kind "task"; relative to the config file; "" = data/task.yaml.
  ToyConfig toy;             ///< `toy:` settings for kind "toy".
};

/// `high_level:` tabular Q-learning over skill histories (paper §III-B, eq. 1).
struct HighLevelConfig {
  double epsilon{0.15};        ///< Exploration rate of epsilon-greedy; in [0, 1] (paper §IV-B: 0.15).
  double learning_rate{0.1};   ///< lr of eq. 1; in (0, 1].
  double gamma{0.9};           ///< Discount of eq. 1; in [0, 1].
  int history{0};              ///< n of h_x(n, t): skills remembered; 0 = the whole episode; in [0, 1000].
  /// "bootstrap": eq. 1 as written, also after the last step of an episode;
  /// "zero": the max term is dropped when the episode ended by itself (not on a budget cut).
  std::string terminal{"bootstrap"};
  /// "skills": the paper's state, the skill history; "skills_outcomes": each
  /// remembered skill also says whether it finished a stage (an ablation: a
  /// failed and a successful Pull are then different states).
  std::string state{"skills"};
};

/// `low_level:` the parameter network (paper §III-B eq. 2, §IV-B).
struct LowLevelConfig {
  double epsilon{0.15};             ///< P(theta uniform in the skill's bounds); in [0, 1].
  std::vector<int> hidden{32, 64, 32};  ///< Hidden layer widths; each in [1, 4096].
  std::string activation{"relu"};   ///< "relu" or "tanh" (hidden layers; the output is linear).
  bool shared{true};                ///< One network with a skill one-hot input; false: one per skill.
  AdamConfig adam;                  ///< `adam:` optimizer (learning_rate 1e-4 as the paper).
  int batch_size{32};               ///< Minibatch size; in [1, 100000].
  int epochs{20};                   ///< Passes over the training set per update; in [0, 100000].
  bool undersample{true};           ///< Random under-sampling of older meta-tasks (§III-D).
  int undersample_floor{0};         ///< Classes are cut to max(smallest, this); 0 = the paper's rule.
  /// Adam steps per update: 0 = `epochs` passes over the training set (so the
  /// compute grows with the data); K > 0 = exactly K steps, each on batch_size
  /// samples drawn without replacement from the training set (fewer if it is
  /// smaller), per network; in [0, 1000000].
  int steps_per_update{0};
  /// The exploratory draw taken with probability `epsilon`: "uniform" (theta
  /// uniform in the box) or "gaussian" (theta = clip(net(o) + N(0, noise^2))).
  std::string exploration{"uniform"};
  /// Std of the gaussian draw, in the box mapped to [-1, 1] (the network's output
  /// units: 1 = half the box width); in (0, 10].
  double noise{0.2};
  /// Exploring where samples are scarce: while the stage an episode is at next
  /// has n < scarce_samples positive samples, the exploratory draw's
  /// probability is epsilon + (scarce_epsilon - epsilon) * (1 - n / scarce_samples)
  /// (when scarce_epsilon > epsilon), so a stage that exploration rarely finishes
  /// (a third put into a full drawer) is explored hardest until it has data.
  /// 0 = off (epsilon throughout); in [0, 1000000].
  int scarce_samples{0};
  double scarce_epsilon{0.9};  ///< In [0, 1].
  /// Training on what came next: a positive sample of stage s is confirmed
  /// once its episode reaches stage s + confirm_stages (or the task's last
  /// stage), and a stage with at least confirm_min confirmed samples trains on
  /// those alone; one with fewer trains on all of its samples, as the paper's.
  /// So a put that got its own block in but left no room for the next one (a
  /// second block dropped against the first) stops being a target once enough
  /// puts are known to have left room. 0 = off (every sample trains); in [0, 64].
  int confirm_stages{0};
  int confirm_min{5};  ///< In [1, 1000000].

  /// "world": theta in the world frame and the skill's world box; "object": the
  /// network outputs (and is trained on) theta minus the skill's reference point
  /// read from the observation, in the skill's relative box (EnvSpec::reference).
  std::string parameter_frame{"world"};
  /// Network input normalisation: "workspace" (the table's extents) or
  /// "randomization" (the ranges the scene samples; EnvSpec::sampled_low/high).
  std::string input_bounds{"workspace"};
  /// Network input: "observation" (the paper's: every object's state, plus a
  /// one-hot of the skill instance when shared) or "target" (the three
  /// coordinates of the instance's target, read where its reference point is,
  /// plus a one-hot of the skill, pull, grasp, push or put, when shared): the
  /// network's size then does not depend on how many objects the task has),
  /// or "target_contents" (the target, plus the blocks already inside it, up to
  /// three: a drawer's second and third Put then see where there is room).
  std::string input{"observation"};
  /// The skills (pull, grasp, push, put) whose theta comes from a grid head
  /// (learning/grid_head.h): a second network, same inputs, whose outputs are
  /// the logits of grid_cells x grid_cells cells over the skill's box, trained
  /// by cross-entropy on the cell of each positive sample; theta is the centre
  /// of the most probable cell (the gaussian draw is centred there). Empty: every
  /// skill regresses theta (the paper's eq. 2).
  std::vector<std::string> grid_skills;
  int grid_cells{15};  ///< Cells per side of the grid head; in [2, 64].
};

/// `exploration:` Algorithm 2's coin (methods improved and improved-literal).
struct ExplorationConfig {
  double coin{0.5};  ///< P(the episode takes the low-exploring branch); in [0, 1] (paper: 0.5).
  /// "paper": a low-exploring episode does not update Q (Algorithm 2);
  /// "always": Q is updated after every episode.
  std::string high_updates{"paper"};
};

/// `eval:` periodic greedy evaluation on fixed scenes.
struct EvalConfig {
  std::uint64_t every{500};              ///< Env steps between evaluations; 0 = only at the end.
  int episodes{10};                      ///< Scenes M; in [1, 100000].
  std::uint64_t seed_base{1000000000};   ///< Scene seeds seed_base .. seed_base+M-1 (< 2^63; training seeds have bit 63 set).
};

struct LearnerConfig {
  std::string source;              ///< The file this came from ("" for defaults).
  std::string method{"improved"};  ///< Agent name: traditional, improved, improved-literal, random, ppo, schema.
  EnvironmentConfig environment;
  HighLevelConfig high_level;
  LowLevelConfig low_level;
  ExplorationConfig exploration;
  EvalConfig eval;
  PpoConfig ppo;             ///< `ppo:` the baselines ppo and schema.
  int checkpoint_every{10};  ///< `checkpoint.every`: episodes between checkpoints; in [1, 1000000].
  int progress_every{10};    ///< `progress.every`: episodes per stderr progress line; in [1, 1000000].

  /// @throws ConfigError naming the first bad field and its value.
  void validate() const;
  /// Reads the keys of `map` over the defaults; `dir` resolves environment.task;
  /// `methods` (if not empty) are the accepted method names.
  static LearnerConfig read(ConfigMap& map, const std::string& dir, const std::vector<std::string>& methods = {});
  /// Reads a file and rejects unknown keys. @throws ConfigError "file:line:col: key: ...".
  static LearnerConfig load(const std::string& path, const std::vector<std::string>& methods = {});
  /// Every key with its resolved value (environment.task absolute), readable by read().
  std::string toYaml() const;
  /// The task file environment.task resolves to.
  std::string taskPath() const;
};

/// $SKILLSEQ_DATA/experiments/learner.yaml (or the source tree's).
std::string defaultLearnerConfigPath();

/// Shortest decimal text that reads back to exactly `v` (std::to_chars).
std::string formatNumber(double v);

}  // namespace skillseq::learning
