// `skillseq claims RESULTS_DIR...`: the paper's claims (§IV) checked against
// compare/sweep results directories (bench/claims.h, docs/claims.md).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/report/claims.h"
#include "bench/cli/commands.h"

namespace skillseq::bench {

void addClaimsCommands(CLI::App& app) {
  struct ClaimsCli {
    std::vector<std::string> dirs;
    std::string out;
  };
  auto c = std::make_shared<ClaimsCli>();
  CLI::App* cl = app.add_subcommand("claims", "Check the paper's claims against results directories (claims.md, claims.csv)");
  cl->add_option("dirs", c->dirs, "Results directories (each holds runs/), one regime per variant pair")->required();
  cl->add_option("--out", c->out, "Where claims.md and claims.csv go (default: the first results directory)");
  cl->callback([c] {
    const std::string out = c->out.empty() ? c->dirs.front() : c->out;
    const ClaimsTable t = evaluateClaims(c->dirs);
    writeClaims(t, out);
    for (const std::string& s : t.summaries) std::printf("%s\n", s.c_str());
    std::printf("claims: %zu rows (%d tested, Holm across them) -> %s/claims.md, %s/claims.csv\n", t.rows.size(),
                t.holm_m, out.c_str(), out.c_str());
  });
}

}  // namespace skillseq::bench
