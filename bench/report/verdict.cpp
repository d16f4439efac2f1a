// The closing lines of compare and aggregate: figures, verdict, viewer command.
#include "bench/report/verdict.h"

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace skillseq::bench {
namespace {

// The paper's task's stages in words; runs of a task with another number of
// stages are named by number only (their names are in the task file).
constexpr const char* kStageNames[4] = {"drawer opened", "block grasped", "block in the drawer",
                                        "drawer closed over the block"};

int stagesOf(const ResultsRuns& runs) { return runs.variants.front().runs.front().num_stages; }

std::string stageName(const ResultsRuns& runs, int k) {
  return stagesOf(runs) == 4 ? std::string(" (") + kStageNames[k] + ")" : std::string();
}

double meanOf(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

std::string fixed2(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

struct Standing {
  std::size_t variant{0};
  int stage{-1};  ///< Furthest stage (0-based) with mean success > 0; -1 none.
  double success{0.0};  ///< Mean final success at that stage.
  double stage4{0.0};   ///< Mean final success of the last stage.
};

Standing standingOf(const ResultsRuns& runs, std::size_t i) {
  Standing s;
  s.variant = i;
  const int last = stagesOf(runs) - 1;
  s.stage4 = meanOf(finalValues(runs.variants[i], last));
  for (int k = last; k >= 0; --k) {
    const double m = meanOf(finalValues(runs.variants[i], k));
    if (m > 0.0) {
      s.stage = k;
      s.success = m;
      break;
    }
  }
  return s;
}

std::size_t bestVariant(const ResultsRuns& runs) {
  std::size_t best = 0;
  Standing b = standingOf(runs, 0);
  for (std::size_t i = 1; i < runs.variants.size(); ++i) {
    const Standing s = standingOf(runs, i);
    if (s.stage4 > b.stage4 || (s.stage4 == b.stage4 && (s.stage > b.stage || (s.stage == b.stage && s.success > b.success)))) {
      b = s;
      best = i;
    }
  }
  return best;
}

}  // namespace

std::string verdictLine(const ResultsRuns& runs) {
  if (runs.variants.empty()) return "verdict: no finished run yet";
  const std::size_t best = bestVariant(runs);
  const Standing b = standingOf(runs, best);
  const VariantRuns& v = runs.variants[best];
  const RunData& r0 = v.runs.front();
  std::string line = "verdict: ";
  if (b.stage4 > 0.0) {
    line += "best is " + v.name + ": stage " + std::to_string(stagesOf(runs)) + stageName(runs, stagesOf(runs) - 1) +
            " in " + fixed2(b.stage4) + " of the evaluation scenes";
  } else if (b.stage >= 0) {
    line += "no variant completed the task; furthest is " + v.name + ": stage " + std::to_string(b.stage + 1) +
            stageName(runs, b.stage) + " in " + fixed2(b.success) + " of the evaluation scenes";
  } else {
    line += "no variant reached even stage 1" + stageName(runs, 0);
  }
  line += " (greedy policy after " + std::to_string(r0.steps) + " steps, mean of " + std::to_string(v.runs.size()) +
          (v.runs.size() == 1 ? " seed, " : " seeds, ") + std::to_string(r0.eval_episodes) + " scenes each)";
  std::string others;
  for (std::size_t i = 0; i < runs.variants.size(); ++i) {
    if (i == best) continue;
    others += (others.empty() ? "" : ", ") + runs.variants[i].name + " " +
              fixed2(meanOf(finalValues(runs.variants[i], stagesOf(runs) - 1)));
  }
  if (!others.empty()) line += "; stage " + std::to_string(stagesOf(runs)) + " of the others: " + others;
  return line;
}

std::string closingLines(const std::string& results_dir, const ResultsRuns& runs, const std::string& exe) {
  std::string out = "figures: " + results_dir + "/figures/ (fig5.png success per stage, fig4.png reward, "
                    "fig6.png positive samples); tables in " + results_dir + "/summary.md\n";
  out += verdictLine(runs) + "\n";
  if (!runs.variants.empty()) {
    const RunData& r = runs.variants[bestVariant(runs)].runs.front();
    const std::string episode = results_dir + "/episode.json";
    out += "watch:   " + exe + " record --policy " + r.dir + " --seed " + std::to_string(r.eval_seed_base) + " --out " +
           episode + " && " + exe + " viewer " + episode + " --out " + results_dir +
           "/episode.html  # then open episode.html in a browser\n";
  }
  return out;
}

}  // namespace skillseq::bench
