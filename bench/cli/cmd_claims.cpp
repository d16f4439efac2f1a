// `skillseq claims RESULTS_DIR...`: the paper's claims (§IV) checked against
// compare/sweep results directories (bench/claims.h, docs/claims.md), or with
// --confirm PREREG decided as a pre-registration says (bench/claims_confirm.h).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/report/claims.h"
#include "bench/report/claims_confirm.h"
#include "bench/cli/commands.h"
#include "world/error.h"

namespace skillseq::bench {

void addClaimsCommands(CLI::App& app) {
  struct ClaimsCli {
    std::vector<std::string> dirs;
    std::string out;
    std::string confirm;
    bool no_plots{false};
  };
  auto c = std::make_shared<ClaimsCli>();
  CLI::App* cl = app.add_subcommand("claims", "Check the paper's claims against results directories (claims.md, claims.csv)");
  cl->add_option("dirs", c->dirs, "Results directories (each holds runs/), one regime per variant pair")->required();
  cl->add_option("--out", c->out, "Where claims.md and claims.csv go (default: the first results directory)");
  cl->add_option("--confirm", c->confirm,
                 "Confirmatory mode: decide the hypotheses of this pre-registration file on the one results directory "
                 "(confirm.md, confirm.csv, figures/)");
  cl->add_flag("--no-plots", c->no_plots, "With --confirm: write the figures' data and .gp scripts, not the PNGs");
  cl->callback([c] {
    if (!c->confirm.empty()) {
      if (c->dirs.size() != 1) throw ConfigError("claims --confirm takes exactly one results directory");
      const std::string out = c->out.empty() ? c->dirs.front() : c->out;
      const ConfirmTable t = evaluateConfirm(readPrereg(c->confirm), c->dirs.front());
      writeConfirm(t, out, !c->no_plots);
      for (const ConfirmRow& r : t.rows)
        std::printf("claim %d (%s): %s: %s\n", r.h.claim, r.h.figure.c_str(), r.verdict.c_str(), r.reason.c_str());
      std::printf("claims --confirm: %zu hypotheses -> %s/confirm.md, %s/confirm.csv\n", t.rows.size(), out.c_str(),
                  out.c_str());
      return;
    }
    const std::string out = c->out.empty() ? c->dirs.front() : c->out;
    const ClaimsTable t = evaluateClaims(c->dirs);
    writeClaims(t, out);
    for (const std::string& s : t.summaries) std::printf("%s\n", s.c_str());
    std::printf("claims: %zu rows (%d tested, Holm across them) -> %s/claims.md, %s/claims.csv\n", t.rows.size(),
                t.holm_m, out.c_str(), out.c_str());
  });
}

}  // namespace skillseq::bench
