// The low-level policy's training data, (T_i, o, theta_i) per success, and the
// paper's random under-sampling (§III-D).
#pragma once

#include <cstdint>
#include <vector>

#include "learning/environment.h"
#include "world/rng.h"

namespace skillseq::learning {

/// One positive sample: a step that finished meta-task `stage`.
struct Sample {
  int stage{1};               ///< The meta-task T_i it finished, 1..the task's stages (its class).
  SkillIndex skill{0};        ///< The skill instance that finished it.
  Observation observation;    ///< o: what the parameters were chosen from (before the step).
  double x{0.0}, y{0.0};      ///< theta_i [env units].
  std::uint64_t episode{0};   ///< Training episode it came from (1-based).
  bool theta_explored{false};  ///< theta came from an exploratory draw (else from the network).
  bool skill_explored{false};  ///< The skill came from exploration (else from the greedy Q).
  bool confirmed{false};       ///< Its episode got low_level.confirm_stages further (Dataset::confirm).
};

/// Samples per stage.
using StageCounts = std::vector<std::uint64_t>;

/// Samples per class (index 0 = stage 1), in total and by where their action came from.
struct SampleCounts {
  StageCounts total;
  StageCounts theta_explored;  ///< total - these = theta from the network.
  StageCounts skill_explored;  ///< total - these = skill from the greedy Q.
  /// All zero for `num_stages` stages.
  static SampleCounts zeros(int num_stages);
};

/// Every positive sample ever saved, in arrival order (never thinned).
class Dataset {
 public:
  explicit Dataset(int num_stages = 0);
  void add(Sample s);
  const std::vector<Sample>& samples() const { return samples_; }
  std::size_t size() const { return samples_.size(); }
  int numStages() const { return static_cast<int>(counts_.total.size()); }
  /// Samples per class (index 0 = stage 1).
  const StageCounts& counts() const { return counts_.total; }
  /// The same split by the source of theta and of the skill.
  const SampleCounts& sourceCounts() const { return counts_; }
  /// Confirmed samples per class (index 0 = stage 1).
  const StageCounts& confirmedCounts() const { return confirmed_; }
  /// Marks sample i confirmed (once; again is a no-op).
  void confirm(std::size_t i);
  void clear();

 private:
  std::vector<Sample> samples_;
  SampleCounts counts_;
  StageCounts confirmed_;
};

/// The samples that train (low_level.confirm_min): per class, its confirmed
/// samples when it has at least `min_confirmed` of them, else all of it.
/// Indices into data.samples(), ascending.
std::vector<std::size_t> confirmedPool(const Dataset& data, std::size_t min_confirmed);

/// Random under-sampling: every non-empty class is cut to m, the size of the
/// smallest non-empty class, by drawing m of its samples uniformly without
/// replacement (a partial Fisher-Yates over the class's indices in arrival
/// order, one rng.below() per kept sample, classes in stage order); classes of
/// size m are kept whole and draw nothing. As each stage can only be finished
/// after the earlier ones, m is the newest meta-task's count: the older ones
/// are reduced to it. With floor > 0 the cut is max(m, floor) instead: classes
/// smaller than that are kept whole (floor 0 is the paper's rule). Returns
/// indices into data.samples(), ascending.
std::vector<std::size_t> undersample(const Dataset& data, Rng& rng, std::size_t floor = 0);
/// The same over the samples data[pool] only (pool ascending): classes are
/// formed, cut and drawn from as above, so undersample(data, allIndices(data),
/// ...) draws exactly what undersample(data, ...) does.
std::vector<std::size_t> undersample(const Dataset& data, const std::vector<std::size_t>& pool, Rng& rng,
                                     std::size_t floor = 0);

/// 0 .. data.size()-1 (the `undersample: false` ablation).
std::vector<std::size_t> allIndices(const Dataset& data);

}  // namespace skillseq::learning
