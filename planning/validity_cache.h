// Memoized validity checks: a collision check is a pure function of the
// posture, the finger opening and the collision model's state, and planners,
// path checks, IK restarts and line checks ask for the same postures again.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "world/world_state.h"

namespace skillseq::planning {

/// Results of validity checks keyed by the exact bits of (q, finger_q). The
/// owner calls clear() whenever the collision model changes (scene sync,
/// allowed contacts, attached object); lookups never iterate, so the cache
/// cannot change a result or its order, only skip recomputing it.
class ValidityCache {
 public:
  /// At most `capacity` entries; when full it starts over (a bound on memory).
  explicit ValidityCache(std::size_t capacity = 1 << 16) : capacity_(capacity) {}

  /// The cached result for (q, finger_q), or compute(q) stored and returned.
  template <typename Compute>
  bool get(const world::Vector7d& q, double finger_q, Compute&& compute) {
    const Key key = keyOf(q, finger_q);
    if (const auto it = map_.find(key); it != map_.end()) {
      ++hits_;
      return it->second;
    }
    const bool valid = compute(q);
    if (map_.size() >= capacity_) map_.clear();
    map_.emplace(key, valid);
    return valid;
  }

  void clear() { map_.clear(); }
  std::uint64_t hits() const { return hits_; }  ///< Since construction.
  std::size_t size() const { return map_.size(); }

 private:
  using Key = std::array<std::uint64_t, 8>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  static Key keyOf(const world::Vector7d& q, double finger_q);

  std::size_t capacity_;
  std::unordered_map<Key, bool, KeyHash> map_;
  std::uint64_t hits_{0};
};

}  // namespace skillseq::planning
