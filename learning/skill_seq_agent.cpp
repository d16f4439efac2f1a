#include "learning/skill_seq_agent.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "world/error.h"

namespace skillseq::learning {

std::string_view toString(ExplorationScheme s) {
  switch (s) {
    case ExplorationScheme::kTraditional: return "traditional";
    case ExplorationScheme::kImproved: return "improved";
    case ExplorationScheme::kImprovedLiteral: return "improved-literal";
  }
  return "?";
}

namespace {

class SkillSeqPolicy final : public Policy {
 public:
  SkillSeqPolicy(const QTable& q, const ParameterPolicy& low, int history, bool outcomes)
      : q_(q), low_(low), n_(history), outcomes_(outcomes) {}
  void beginEpisode() override { h_.clear(); }
  Action act(const Observation& obs, Rng& rng) override {
    const SkillIndex s = q_.greedy(h_, rng);
    const auto p = low_.predict(obs, s);
    return {s, p[0], p[1]};
  }
  void observe(const Action& action, const EnvStep& step) override {
    h_ = extendHistory(h_, action.skill, n_, q_.numSkills(), outcomes_ && step.new_stage > 0);
  }

 private:
  const QTable& q_;
  const ParameterPolicy& low_;
  int n_;
  bool outcomes_;
  History h_;
};

}  // namespace

ParameterPolicy SkillSeqAgent::makeLowLevel(const LearnerConfig& c, const EnvSpec& spec, const Rng& rng) {
  Rng init = rng.fork("init");
  return ParameterPolicy(c.low_level, spec, init);
}

SkillSeqAgent::SkillSeqAgent(const LearnerConfig& config, const EnvSpec& spec, ExplorationScheme scheme, Rng rng)
    : config_(config),
      spec_(spec),
      scheme_(scheme),
      method_(toString(scheme)),
      coin_(rng.fork("coin")),
      explore_high_(rng.fork("explore-high")),
      explore_low_(rng.fork("explore-low")),
      undersample_(rng.fork("undersample")),
      train_(rng.fork("train")),
      q_(spec.num_skills),
      low_(makeLowLevel(config, spec, rng)),
      data_(spec.num_stages) {}

std::string SkillSeqAgent::beginEpisode() {
  ++episodes_;
  stage_ = 0;
  history_.clear();
  episode_.clear();
  unconfirmed_.clear();
  std::string label;
  // exploration.high_updates: always (an ablation) also updates Q after a low-exploring episode.
  const bool always_update_high = config_.exploration.high_updates == "always";
  switch (scheme_) {
    case ExplorationScheme::kTraditional:
      mode_ = {true, true, true, true};
      label = "both";
      break;
    case ExplorationScheme::kImproved:
      if (coin_.uniform01() < config_.exploration.coin) {
        mode_ = {false, true, always_update_high, true};
        label = "low";
      } else {
        mode_ = {true, false, true, true};
        label = "high";
      }
      break;
    case ExplorationScheme::kImprovedLiteral:
      if (coin_.uniform01() < config_.exploration.coin) {
        mode_ = {true, true, always_update_high, true};
        label = "both";
      } else {
        mode_ = {true, false, true, true};
        label = "high";
      }
      break;
  }
  return label;
}

Decision SkillSeqAgent::act(const Observation& obs) {
  Decision d;
  const SkillIndex skill = mode_.high_explores
                            ? q_.epsilonGreedy(history_, config_.high_level.epsilon, explore_high_, &d.skill_explored)
                            : q_.greedy(history_, explore_high_);
  const auto p = mode_.low_explores ? low_.sample(obs, skill, lowEpsilon(), explore_low_, &d.params_explored)
                                    : low_.predict(obs, skill);
  d.action = {skill, p[0], p[1]};
  return d;
}

double SkillSeqAgent::lowEpsilon() const {
  const LowLevelConfig& l = config_.low_level;
  if (l.scarce_samples <= 0 || l.scarce_epsilon <= l.epsilon || stage_ >= data_.numStages()) return l.epsilon;
  const double n = static_cast<double>(data_.counts()[static_cast<std::size_t>(stage_)]);  // the next stage's
  const double scarcity = std::max(0.0, 1.0 - n / static_cast<double>(l.scarce_samples));
  return l.epsilon + (l.scarce_epsilon - l.epsilon) * scarcity;
}

void SkillSeqAgent::observe(const Observation& obs, const Decision& decision, const EnvStep& step) {
  stage_ = step.stage;
  const History next = extendHistory(history_, decision.action.skill, config_.high_level.history, spec_.num_skills,
                                     outcomes() && step.new_stage > 0);
  episode_.push_back({history_, decision.action.skill, step.reward, next});
  history_ = next;
  // Algorithm 1/2: "if reward > 0: save (T_i, o, theta_i)", o being what theta came from.
  if (step.reward > 0.0 && step.new_stage > 0) {
    data_.add({step.new_stage, decision.action.skill, obs, decision.action.x, decision.action.y, episodes_,
               decision.params_explored, decision.skill_explored});
    if (config_.low_level.confirm_stages > 0) unconfirmed_.push_back(data_.size() - 1);
  }
  // low_level.confirm_stages L: a sample of stage s is confirmed once the
  // episode has reached s + L, or the last stage (nothing further to wait for).
  const int last = data_.numStages();
  const int wait = config_.low_level.confirm_stages;
  std::size_t kept = 0;
  for (std::size_t i : unconfirmed_) {
    if (step.stage == last || data_.samples()[i].stage + wait <= step.stage)
      data_.confirm(i);
    else
      unconfirmed_[kept++] = i;
  }
  unconfirmed_.resize(kept);
}

void SkillSeqAgent::endEpisode(bool truncated) {
  if (mode_.update_high) {
    const HighLevelConfig& h = config_.high_level;
    for (std::size_t t = 0; t < episode_.size(); ++t) {
      const Transition& tr = episode_[t];
      const bool terminal = t + 1 == episode_.size() && !truncated;
      const bool bootstrap = h.terminal == "bootstrap" || !terminal;
      q_.update(tr.h, tr.a, tr.r, tr.next, h.learning_rate, h.gamma, bootstrap);
    }
    ++high_updates_;
  }
  if (mode_.update_low) {
    // The data <- under_sample(data) line of Algorithms 1 and 2, as a view:
    // the archive keeps every sample, each update trains on a fresh balanced draw.
    const auto floor = static_cast<std::size_t>(config_.low_level.undersample_floor);
    const std::vector<std::size_t> pool =
        config_.low_level.confirm_stages > 0
            ? confirmedPool(data_, static_cast<std::size_t>(config_.low_level.confirm_min))
            : allIndices(data_);
    last_training_set_ = config_.low_level.undersample ? undersample(data_, pool, undersample_, floor) : pool;
    last_loss_ = last_training_set_.empty() ? 0.0 : low_.train(data_, last_training_set_, train_);
    ++low_updates_;
  }
  episode_.clear();
}

std::unique_ptr<Policy> SkillSeqAgent::greedyPolicy() const {
  return std::make_unique<SkillSeqPolicy>(q_, low_, config_.high_level.history, outcomes());
}

void SkillSeqAgent::describe(std::ostream& out) const {
  char buf[256];
  out << "agent: " << method_ << " (Q-learning over skill histories, n = "
      << (config_.high_level.history == 0 ? std::string("whole episode") : std::to_string(config_.high_level.history))
      << "; MLP";
  for (int w : low_.network(0).layerSizes()) out << ' ' << w;
  out << (low_.numNetworks() == 1 ? ", shared" : ", one per skill") << ")\n";
  out << "episodes " << episodes_ << ", Q updates in " << high_updates_ << ", network updates in " << low_updates_
      << ", Adam steps " << low_.optimizer(0).steps() << "\n";
  out << "positive samples per stage:";
  for (std::uint64_t v : data_.counts()) out << ' ' << v;
  out << "\n";
  const SampleCounts& src = data_.sourceCounts();
  out << "  of which theta explored:";
  for (std::uint64_t v : src.theta_explored) out << ' ' << v;
  out << "; skill explored:";
  for (std::uint64_t v : src.skill_explored) out << ' ' << v;
  out << "\n";

  // The greedy skill chain from the start, as if every step succeeded.
  out << "greedy chain: ";
  History h;
  for (int i = 0; i < spec_.max_steps && i < 12; ++i) {
    const QValues q = q_.values(h);
    if (!q_.entries().count(h)) break;
    const int best = static_cast<int>(std::max_element(q.begin(), q.end()) - q.begin());
    out << (i ? " > " : "") << spec_.skillName(best);
    h = extendHistory(h, best, config_.high_level.history, spec_.num_skills, outcomes());
  }
  out << "\n";

  std::vector<const std::pair<const History, QValues>*> rows;
  for (const auto& e : q_.entries()) rows.push_back(&e);
  std::stable_sort(rows.begin(), rows.end(), [](auto* a, auto* b) { return a->first.size() < b->first.size(); });
  out << "Q table (" << rows.size() << " histories; columns";
  for (const std::string& name : spec_.skill_names) out << ' ' << name;
  out << "):\n";
  for (const auto* e : rows) {
    const QValues& q = e->second;
    const double best = *std::max_element(q.begin(), q.end());
    std::string bests;
    for (int i = 0; i < spec_.num_skills; ++i) {
      if (q[static_cast<std::size_t>(i)] != best) continue;
      if (!bests.empty()) bests += '|';  // appended piecewise: GCC 12 -Wrestrict misfires on "|" + string&&
      bests += spec_.skillName(i);
    }
    out << ' ';
    for (double v : q) {
      std::snprintf(buf, sizeof buf, " %9.3f", v);
      out << buf;
    }
    std::snprintf(buf, sizeof buf, "  best %-12s  ", bests.c_str());
    out << buf << describeHistory(e->first, spec_.skill_names) << "\n";
  }
}

void SkillSeqAgent::save(CheckpointWriter& w) const {
  w.token("agent", method_);
  w.u64("episodes", episodes_);
  w.u64("high_updates", high_updates_);
  w.u64("low_updates", low_updates_);
  w.u64("rng_coin", coin_.state());
  w.u64("rng_explore_high", explore_high_.state());
  w.u64("rng_explore_low", explore_low_.state());
  w.u64("rng_undersample", undersample_.state());
  w.u64("rng_train", train_.state());
  w.u64("qtable", q_.size());
  for (const auto& [h, q] : q_.entries()) {
    auto& line = w.line("q");
    line << ' ' << historyToken(h);
    for (double v : q) line << ' ' << CheckpointWriter::hex(v);
    line << '\n';
  }
  w.u64("networks", static_cast<std::uint64_t>(low_.numNetworks()));
  for (int i = 0; i < low_.numNetworks(); ++i) {
    w.vec("weights", low_.network(i).parameters());
    w.vec("adam_m", low_.optimizer(i).firstMoment());
    w.vec("adam_v", low_.optimizer(i).secondMoment());
    w.u64("adam_t", low_.optimizer(i).steps());
  }
  w.u64("samples", data_.size());
  for (const Sample& s : data_.samples()) {
    auto& line = w.line("s");
    line << ' ' << s.stage << ' ' << s.skill << ' ' << s.episode << ' ' << CheckpointWriter::hex(s.x)
         << ' ' << CheckpointWriter::hex(s.y) << ' ' << s.observation.size();
    for (double v : s.observation) line << ' ' << CheckpointWriter::hex(v);
    line << ' ' << (s.theta_explored ? 1 : 0) << ' ' << (s.skill_explored ? 1 : 0);
    if (config_.low_level.confirm_stages > 0) line << ' ' << (s.confirmed ? 1 : 0);  // only then: old bytes kept
    line << '\n';
  }
}

void SkillSeqAgent::load(CheckpointReader& r) {
  const std::string m = r.token("agent");
  if (m != method_) r.fail("checkpoint is of method '" + m + "', not '" + method_ + "'");
  episodes_ = r.u64("episodes");
  high_updates_ = r.u64("high_updates");
  low_updates_ = r.u64("low_updates");
  coin_.setState(r.u64("rng_coin"));
  explore_high_.setState(r.u64("rng_explore_high"));
  explore_low_.setState(r.u64("rng_explore_low"));
  undersample_.setState(r.u64("rng_undersample"));
  train_.setState(r.u64("rng_train"));
  q_.clear();
  const std::uint64_t rows = r.u64("qtable");
  for (std::uint64_t i = 0; i < rows; ++i) {
    const auto f = r.line("q");
    if (f.size() != 1 + static_cast<std::size_t>(spec_.num_skills))
      r.fail("expected a history and " + std::to_string(spec_.num_skills) + " values (one per skill of the task)");
    History h;
    try {
      h = parseHistory(f[0], spec_.num_skills);
    } catch (const Error& e) {
      r.fail(e.what());
    }
    for (int a = 0; a < spec_.num_skills; ++a)
      q_.set(h, a, CheckpointReader::parseDouble(f[static_cast<std::size_t>(a) + 1], &r));
  }
  const std::uint64_t nets = r.u64("networks");
  if (nets != static_cast<std::uint64_t>(low_.numNetworks())) r.fail("network count differs from the config");
  for (int i = 0; i < low_.numNetworks(); ++i) {
    Eigen::VectorXd p = r.vec("weights");
    Eigen::VectorXd m1 = r.vec("adam_m");
    Eigen::VectorXd v = r.vec("adam_v");
    const std::uint64_t t = r.u64("adam_t");
    if (p.size() != low_.network(i).numParameters() || m1.size() != p.size() || v.size() != p.size())
      r.fail("network size differs from the config");
    low_.network(i).parameters() = p;
    low_.optimizer(i).restore(m1, v, t);
  }
  data_.clear();
  const std::uint64_t samples = r.u64("samples");
  for (std::uint64_t i = 0; i < samples; ++i) {
    const auto f = r.line("s");
    if (f.size() < 6) r.fail("short sample line");
    Sample s;
    s.stage = static_cast<int>(r.parseU64(f[0]));
    const std::uint64_t skill = r.parseU64(f[1]);
    if (s.stage < 1 || s.stage > spec_.num_stages || skill >= static_cast<std::uint64_t>(spec_.num_skills))
      r.fail("bad sample stage or skill");
    s.skill = static_cast<SkillIndex>(skill);
    s.episode = r.parseU64(f[2]);
    s.x = CheckpointReader::parseDouble(f[3], &r);
    s.y = CheckpointReader::parseDouble(f[4], &r);
    const std::uint64_t n = r.parseU64(f[5]);
    // Checkpoints before the sources flags end after the observation (flags false);
    // with confirm_stages on, a confirmed flag follows them.
    const bool confirm_field = config_.low_level.confirm_stages > 0;
    if (n != static_cast<std::uint64_t>(spec_.observation_size) ||
        (f.size() != 6 + n && f.size() != (confirm_field ? 9 : 8) + n))
      r.fail("sample observation size differs from the environment's");
    for (std::uint64_t k = 0; k < n; ++k) s.observation.push_back(CheckpointReader::parseDouble(f[6 + k], &r));
    if (f.size() >= 8 + n) {
      s.theta_explored = r.parseU64(f[6 + n]) != 0;
      s.skill_explored = r.parseU64(f[7 + n]) != 0;
    }
    if (confirm_field && f.size() == 9 + n) s.confirmed = r.parseU64(f[8 + n]) != 0;
    data_.add(std::move(s));
  }
  episode_.clear();
  history_.clear();
}

}  // namespace skillseq::learning
