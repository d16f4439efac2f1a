// FNV-1a over raw bytes: the state and result hashes the determinism tests compare.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

namespace skillseq {

class FnvHash {
 public:
  void addBytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001B3ULL;
  }
  void add(double v) { addBytes(&v, sizeof v); }
  void add(std::uint64_t v) { addBytes(&v, sizeof v); }
  void add(std::string_view s) { addBytes(s.data(), s.size()); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ULL;
};

}  // namespace skillseq
