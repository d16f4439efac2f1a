#include "learning/dataset.h"

#include <algorithm>
#include <limits>

#include "world/error.h"

namespace skillseq::learning {

SampleCounts SampleCounts::zeros(int num_stages) {
  const StageCounts z(static_cast<std::size_t>(num_stages), 0);
  return {z, z, z};
}

Dataset::Dataset(int num_stages)
    : counts_(SampleCounts::zeros(num_stages)), confirmed_(static_cast<std::size_t>(num_stages), 0) {}

void Dataset::add(Sample s) {
  SKILLSEQ_DEMAND(s.stage >= 1 && s.stage <= numStages());
  const auto k = static_cast<std::size_t>(s.stage - 1);
  ++counts_.total[k];
  counts_.theta_explored[k] += s.theta_explored ? 1 : 0;
  counts_.skill_explored[k] += s.skill_explored ? 1 : 0;
  confirmed_[k] += s.confirmed ? 1 : 0;
  samples_.push_back(std::move(s));
}

void Dataset::confirm(std::size_t i) {
  SKILLSEQ_DEMAND(i < samples_.size());
  Sample& s = samples_[i];
  if (s.confirmed) return;
  s.confirmed = true;
  ++confirmed_[static_cast<std::size_t>(s.stage - 1)];
}

void Dataset::clear() {
  samples_.clear();
  counts_ = SampleCounts::zeros(numStages());
  confirmed_.assign(confirmed_.size(), 0);
}

std::vector<std::size_t> confirmedPool(const Dataset& data, std::size_t min_confirmed) {
  std::vector<std::size_t> out;
  out.reserve(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Sample& s = data.samples()[i];
    const bool enough = data.confirmedCounts()[static_cast<std::size_t>(s.stage - 1)] >= min_confirmed;
    if (s.confirmed || !enough) out.push_back(i);
  }
  return out;
}

std::vector<std::size_t> undersample(const Dataset& data, Rng& rng, std::size_t floor) {
  return undersample(data, allIndices(data), rng, floor);
}

std::vector<std::size_t> undersample(const Dataset& data, const std::vector<std::size_t>& pool, Rng& rng,
                                     std::size_t floor) {
  std::vector<std::vector<std::size_t>> classes(static_cast<std::size_t>(data.numStages()));
  for (std::size_t i : pool) classes[static_cast<std::size_t>(data.samples()[i].stage - 1)].push_back(i);
  std::size_t m = std::numeric_limits<std::size_t>::max();
  for (const auto& c : classes)
    if (!c.empty()) m = std::min(m, c.size());
  m = std::max(m, floor);
  std::vector<std::size_t> out;
  for (auto& c : classes) {
    if (c.empty()) continue;
    if (c.size() > m) {
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t j = k + static_cast<std::size_t>(rng.below(c.size() - k));
        std::swap(c[k], c[j]);
      }
      c.resize(m);
    }
    out.insert(out.end(), c.begin(), c.end());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::size_t> allIndices(const Dataset& data) {
  std::vector<std::size_t> out(data.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = i;
  return out;
}

}  // namespace skillseq::learning
