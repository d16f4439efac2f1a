#include "planning/validity_cache.h"

#include <cstring>

namespace skillseq::planning {

std::size_t ValidityCache::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (std::uint64_t w : k) {  // splitmix64 finaliser per word: cheap, well mixed
    h ^= w + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ULL;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBULL;
    h ^= h >> 31;
  }
  return static_cast<std::size_t>(h);
}

ValidityCache::Key ValidityCache::keyOf(const world::Vector7d& q, double finger_q) {
  Key k{};
  for (int i = 0; i < 7; ++i) {
    const double v = q[i];
    std::memcpy(&k[static_cast<std::size_t>(i)], &v, sizeof v);
  }
  std::memcpy(&k[7], &finger_q, sizeof finger_q);
  return k;
}

}  // namespace skillseq::planning
