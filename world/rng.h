// The only source of randomness in skillseq.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace skillseq {

/// Deterministic random stream (splitmix64). Pass by reference; never global.
/// Samples come from raw engine bits, never from std:: distributions, so the
/// same seed gives the same numbers with every compiler and standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  /// Independent child stream; forking does not advance this stream.
  Rng fork(std::uint64_t stream) const { return Rng(mix(state_ ^ mix(stream + 1))); }
  Rng fork(std::string_view name) const { return fork(hash(name)); }

  std::uint64_t nextU64() { return mix(state_ += kGolden); }
  std::uint32_t nextU32() { return static_cast<std::uint32_t>(nextU64() >> 32); }
  /// Uniform in [0, 1).
  double uniform01() { return static_cast<double>(nextU64() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [0, n); n > 0. Lemire's multiply-shift, bias < 2^-64 * n.
  std::uint64_t below(std::uint64_t n) {
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(nextU64()) * n) >> 64);
  }
  bool bernoulli(double p) { return uniform01() < p; }
  /// Standard normal N(0, 1) from two uniform01() draws (Box-Muller, cosine branch).
  double normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]: log(u1) is finite
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

  std::uint64_t state() const { return state_; }          ///< For checkpoints.
  void setState(std::uint64_t state) { state_ = state; }  ///< Restores a checkpoint.

  static constexpr std::uint64_t hash(std::string_view s) {  // FNV-1a
    std::uint64_t h = 0xCBF29CE484222325ULL;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001B3ULL;
    return h;
  }

 private:
  static constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
  static constexpr std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

}  // namespace skillseq
