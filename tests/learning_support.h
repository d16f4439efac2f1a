// Helpers shared by the learning test executables (header-only; include after
// <boost/test/unit_test.hpp>).
#pragma once

#include <filesystem>

#include "learning/agent.h"
#include "tests/test_support.h"

namespace skillseq::test {

/// The registry the `skillseq` program uses: every method, baselines included.
inline learning::AgentRegistry defaultRegistry() {
  learning::AgentRegistry r;
  learning::addDefaultAgents(r);
  return r;
}

/// A run directory's five output files are byte-identical in `a` and `b`.
inline void expectSameRunFiles(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* f : {"config.yaml", "episodes.csv", "eval.csv", "eval_scenes.csv", "sources.csv", "checkpoint.txt"}) {
    BOOST_TEST_INFO("file " << f);
    BOOST_TEST(std::filesystem::exists(a / f));
    BOOST_TEST((slurp(a / f) == slurp(b / f)));
  }
}

}  // namespace skillseq::test
