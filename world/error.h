// Error types and the always-on invariant check.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace skillseq {

/// A bad file, name or argument; the message says which and what was expected.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A bad configuration value or key; the message starts with `file:line:`.
struct ConfigError : Error {
  using Error::Error;
};

/// Throws ConfigError "field rule (got value)" unless ok.
template <typename T>
void requireThat(bool ok, std::string_view field, const T& value, std::string_view rule) {
  if (ok) return;
  std::ostringstream msg;
  msg << field << ' ' << rule << " (got " << value << ')';
  throw ConfigError(msg.str());
}

[[noreturn]] inline void demandFailed(const char* cond, const char* file, int line) {
  std::ostringstream msg;
  msg << "internal invariant failed: " << cond << " at " << file << ':' << line;
  throw std::logic_error(msg.str());
}

}  // namespace skillseq

/// Always-on check of an internal invariant (a bug if it fires, never bad input).
#define SKILLSEQ_DEMAND(cond) \
  ((cond) ? static_cast<void>(0) : ::skillseq::demandFailed(#cond, __FILE__, __LINE__))
