// `skillseq claims`: synthetic results directories (the trainer's CSV headers,
// learning/trainer.cpp) where each claim clearly holds, clearly does not, or
// lacks its variants; the verdicts, Holm across the table and the files written.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#define BOOST_TEST_MODULE claims_test
#include <boost/test/unit_test.hpp>

#include "bench/report/aggregate.h"
#include "bench/report/claims.h"
#include "bench/report/claims_confirm.h"
#include "bench/report/verdict.h"
#include "tests/test_support.h"
#include "world/error.h"

namespace fs = std::filesystem;
using namespace skillseq::bench;

namespace {

using skillseq::test::slurp;
using skillseq::test::writeText;

fs::path tempDir(const std::string& name) {
  const fs::path d = skillseq::test::freshDir("skillseq_claims_test", name);
  fs::create_directories(d);
  return d;
}

/// What a synthetic run ends with: budget 100, evaluations at 52 (nominal 50) and 100.
struct Synth {
  std::string method{"improved"};
  bool undersample{true};
  double epsilon{0.15};                        ///< low_level.epsilon (a config key that can differ).
  std::array<double, 4> success{1, 0, 0, 0};   ///< Final greedy success per stage.
  std::array<double, 4> samples{10, 0, 0, 0};  ///< Final cumulative positive samples per stage.
  double return_mid{10}, return_end{20};       ///< Greedy mean return at the two evaluations.
};

void synthRun(const fs::path& results, const std::string& variant, int seed, const Synth& s) {
  const fs::path dir = results / "runs" / variant / ("seed" + std::to_string(seed));
  writeText(dir / "config.yaml", "run:\n  seed: " + std::to_string(seed) +
                                     "\n  steps: 100\n  git_revision: abc\n  config: \"/x/" + variant +
                                     ".yaml\"\nmethod: " + s.method + "\nlow_level:\n  epsilon: " +
                                     std::to_string(s.epsilon) + "\n  hidden: [32, 64, 32]\n  undersample: " +
                                     (s.undersample ? "true" : "false") +
                                     "\neval:\n  every: 50\n  episodes: 20\n  seed_base: 1000000000\n");
  std::ostringstream e;
  e << "env_steps,episode,success_1,success_2,success_3,success_4,mean_return,mean_steps\n";
  e << "52,6,0.5,0,0,0," << s.return_mid << ",10\n";
  e << "100,10," << s.success[0] << "," << s.success[1] << "," << s.success[2] << "," << s.success[3] << ","
    << s.return_end << ",10\n";
  writeText(dir / "eval.csv", e.str());
  std::ostringstream p;
  p << "episode,env_steps,return,stage,explored,steps,invalid,collisions,end_reason,samples_1,samples_2,samples_3,"
       "samples_4,solver_messages,diverged\n";
  p << "1,50,10,1,high,50,0,0,step_limit,1,0,0,0,0,0\n";
  p << "2,100,30,2,low,50,0,0,budget," << s.samples[0] << "," << s.samples[1] << "," << s.samples[2] << ","
    << s.samples[3] << ",0,0\n";
  writeText(dir / "episodes.csv", p.str());
}

/// "paper": 10 shared seeds (paired), where claims 2-5 hold and claim 1 holds for
/// improved; traditional's stage 4 (6 of 10 seeds at 0.1) has raw p = 2/2^6 < 0.05
/// against each baseline, which Holm across the table does not keep.
fs::path paperDir(const fs::path& root) {
  const fs::path d = root / "paper";
  for (int seed = 1; seed <= 10; ++seed) {
    const double j = 0.01 * seed;  // seed-to-seed spread
    Synth improved;
    improved.success = {1, 0.9, 0.8, 0.3 + j};
    improved.samples = {200, 80.0 + seed, 60.0 + seed, 20.0 + seed};
    improved.return_mid = 50 + seed;
    improved.return_end = 150 + seed;
    synthRun(d, "improved", seed, improved);
    Synth no_us = improved;
    no_us.undersample = false;
    no_us.return_mid = 30 + seed;
    no_us.return_end = 100 + seed;
    synthRun(d, "improved-nous", seed, no_us);
    Synth trad = improved;
    trad.method = "traditional";
    trad.success = {1, 0.5, 0.2, seed <= 6 ? 0.1 : 0.0};
    trad.samples = {200, 10, 5, 0};
    trad.return_mid = 40;
    trad.return_end = 60;
    synthRun(d, "traditional", seed, trad);
    Synth ppo;
    ppo.method = "ppo";
    ppo.success = {1, 0.2 + j, 0, 0};
    ppo.return_mid = 20;
    ppo.return_end = 30 + j;
    synthRun(d, "ppo", seed, ppo);
    Synth schema = ppo;
    schema.method = "schema";
    schema.success = {0.8, 0.5 + 2 * j, 0.2, 0};
    schema.return_end = 35;
    synthRun(d, "schema", seed, schema);
  }
  return d;
}

/// "reversed": traditional collects more samples than improved (different seeds,
/// so Welch); no baselines and no under-sampling pair (claims 1, 3, 4, 5 n/a).
fs::path reversedDir(const fs::path& root) {
  const fs::path d = root / "reversed";
  for (int i = 0; i < 4; ++i) {
    Synth improved;
    improved.samples = {100, 5.0 + i, 2, 0};
    synthRun(d, "improved-eps0.3", 1 + i, improved);
    Synth trad;
    trad.method = "traditional";
    trad.samples = {100, 60.0 + 3 * i, 30, 10};
    synthRun(d, "traditional-eps0.3", 11 + i, trad);
  }
  return d;
}

const ClaimRow& rowOf(const ClaimsTable& t, int claim, const std::string& dir_tail, const std::string& a,
                      const std::string& b) {
  for (const ClaimRow& r : t.rows)
    if (r.claim == claim && r.applicable && r.variant_a == a && r.variant_b == b &&
        fs::path(r.results_dir).filename() == dir_tail)
      return r;
  BOOST_FAIL("no row for claim " + std::to_string(claim) + " " + dir_tail + ": " + a + " vs " + b);
  throw 0;
}

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

BOOST_AUTO_TEST_CASE(mean_return_area_is_the_trapezoid_over_nominal_steps) {
  RunData r;
  r.steps = 100;
  r.eval_every = 50;
  r.evals = {{52, {0, 0, 0, 0}, 10.0}, {100, {0, 0, 0, 0}, 30.0}};
  BOOST_TEST(meanReturnArea(r) == 20.0);
  r.evals.insert(r.evals.begin(), {26, {0, 0, 0, 0}, 10.0});
  r.eval_every = 25;  // nominal 25, 50, 100: (25·10 + 50·20) / 75
  BOOST_TEST(meanReturnArea(r) == (250.0 + 1000.0) / 75.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(verdicts_pairing_and_holm_across_the_table) {
  const fs::path root = tempDir("verdicts");
  const ClaimsTable t = evaluateClaims({paperDir(root).string(), reversedDir(root).string()});

  // Claim 1: improved reaches stage 4, ppo never does; paired sign-flip, all 10 seeds one way.
  const ClaimRow& c1 = rowOf(t, 1, "paper", "improved", "ppo");
  BOOST_TEST(c1.paired);
  BOOST_TEST(c1.test == "sign-flip (paired)");
  BOOST_TEST(c1.n_a == 10);
  BOOST_TEST(c1.mean_b == 0.0);
  BOOST_TEST(c1.effect == 0.355, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(c1.p == 2.0 / 1024.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST((c1.ci.lo > 0.3 && c1.ci.hi < 0.41));
  BOOST_TEST(c1.verdict == "holds");
  // Raw p = 2/64: the largest of the table's distinct tests, so Holm keeps it
  // at 2/64 (x 1) and it holds.
  const ClaimRow& c1t = rowOf(t, 1, "paper", "traditional", "ppo");
  BOOST_TEST(c1t.p == 2.0 / 64.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c1t.holm_p == 2.0 / 64.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c1t.verdict == "holds");

  // Claim 2: holds where improved samples more (paired), does not hold where
  // traditional does (different seeds: Welch; the CI excludes the claimed side).
  const ClaimRow& c2 = rowOf(t, 2, "paper", "improved", "traditional");
  BOOST_TEST(c2.verdict == "holds");
  BOOST_TEST(c2.note.find("s2 ") != std::string::npos);
  const ClaimRow& c2r = rowOf(t, 2, "reversed", "improved-eps0.3", "traditional-eps0.3");
  BOOST_TEST(!c2r.paired);
  BOOST_TEST(c2r.test == "Welch");
  BOOST_TEST(c2r.effect < 0.0);
  BOOST_TEST(c2r.ci.hi < 0.0);
  BOOST_TEST(c2r.verdict == "does not hold");
  BOOST_TEST(c2r.note.find("configs also differ") == std::string::npos);

  // Claims 3-5 hold in the paper dir; claim 4 pairs only the variants differing in low_level.undersample.
  BOOST_TEST(rowOf(t, 3, "paper", "improved", "schema").verdict == "holds");
  const ClaimRow& c4 = rowOf(t, 4, "paper", "improved", "improved-nous");
  BOOST_TEST(c4.effect == (150.0 + 50.0 - 100.0 - 30.0) / 2.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(c4.verdict == "holds");
  BOOST_TEST(rowOf(t, 5, "paper", "schema", "ppo").verdict == "holds");
  int claim4_rows = 0;
  for (const ClaimRow& r : t.rows) claim4_rows += r.claim == 4 && r.applicable ? 1 : 0;
  BOOST_TEST(claim4_rows == 1);

  // The reversed dir lacks the variants of claims 1, 3, 4 and 5: n/a rows, untested.
  for (int claim : {1, 3, 4, 5}) {
    int na = 0;
    for (const ClaimRow& r : t.rows)
      if (r.claim == claim && !r.applicable) {
        ++na;
        BOOST_TEST(fs::path(r.results_dir).filename() == "reversed");
        BOOST_TEST(r.verdict == "n/a");
        BOOST_TEST(std::isnan(r.p));
        BOOST_TEST(r.reason.find("needs ") == 0u);
      }
    BOOST_TEST(na == 1);
  }

  // Holm across the table's distinct tests: 3x2 + 1 + 3x2 + 1 + 1 tested rows
  // in paper, 1 in reversed; in claim 1 improved and improved-nous have the
  // same stage 4 and ppo and schema are both 0, so four of its six rows repeat
  // another's test exactly (same per-seed values): m = 16 - 4.
  std::vector<double> ps;
  std::vector<std::pair<std::vector<double>, std::vector<double>>> seen;
  int tested = 0;
  for (const ClaimRow& r : t.rows) {
    if (std::isnan(r.p)) continue;
    ++tested;
    const auto key = std::make_pair(r.per_seed_a, r.per_seed_b);
    if (r.claim == 1 && std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    if (r.claim == 1) seen.push_back(key);
    ps.push_back(r.p);
  }
  BOOST_TEST(tested == 16);
  BOOST_TEST(t.holm_m == 12);
  BOOST_TEST(t.duplicates == 4);
  BOOST_TEST(ps.size() == 12u);
  const std::vector<double> adjusted = holmAdjust(ps);
  for (const ClaimRow& r : t.rows) {
    if (std::isnan(r.p)) continue;
    const std::size_t i = static_cast<std::size_t>(std::find(ps.begin(), ps.end(), r.p) - ps.begin());
    BOOST_TEST(r.holm_p == adjusted[i]);  // equal p-values get equal Holm p
  }
  BOOST_TEST(rowOf(t, 1, "paper", "improved-nous", "schema").holm_p == c1.holm_p);
  // The reversed dir's Welch p is the smallest; the 10 distinct tests at 2/1024
  // come next, so their Holm p is (m - 1) · 2/1024 = 0.021.
  BOOST_TEST(c2r.p < 2.0 / 1024.0);
  BOOST_TEST(c1.holm_p == 11.0 * 2.0 / 1024.0, boost::test_tools::tolerance(1e-12));

  // One line per claim.
  BOOST_REQUIRE(t.summaries.size() == 5u);
  BOOST_TEST(t.summaries[1].find("Claim 2 (Fig. 6): holds only in") == 0u);
  BOOST_TEST(t.summaries[1].find("Does not hold in") != std::string::npos);
  BOOST_TEST(t.summaries[2].find("holds (all 6 regimes)") != std::string::npos);
  BOOST_TEST(t.summaries[3].find("holds (all 1 regime)") != std::string::npos);
  BOOST_TEST(t.summaries[0].find("holds (all 6 regimes)") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(configs_differing_beyond_the_claim_are_not_paired_for_undersampling) {
  // An under-sampling "pair" that also changes low_level.epsilon is not claim 4's regime;
  // claim 2's suffix pairing still matches it and says which keys differ.
  const fs::path d = tempDir("confounded");
  const double improved_s2[] = {5, 1, 0}, traditional_s2[] = {1, 4, 3};  // differences 4, -3, -3
  for (int seed = 1; seed <= 3; ++seed) {
    Synth a;
    a.samples = {10, improved_s2[seed - 1], 0, 0};
    synthRun(d, "improved-x", seed, a);
    Synth b;
    b.undersample = false;
    b.epsilon = 0.3;
    synthRun(d, "improved-y", seed, b);
    Synth c;
    c.method = "traditional";
    c.epsilon = 0.3;
    c.samples = {10, traditional_s2[seed - 1], 0, 0};
    synthRun(d, "traditional-x", seed, c);
  }
  const ClaimsTable t = evaluateClaims({d.string()});
  for (const ClaimRow& r : t.rows)
    if (r.claim == 4) BOOST_TEST(!r.applicable);
  const ClaimRow& c2 = rowOf(t, 2, "confounded", "improved-x", "traditional-x");
  BOOST_TEST(c2.note.find("configs also differ in low_level.epsilon") != std::string::npos);
  // A wrong-signed effect whose interval still reaches the claimed side: does not
  // hold, and the reason says it is not a significant reversal.
  BOOST_TEST(c2.effect == -2.0 / 3.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c2.ci.hi > 0.0);
  BOOST_TEST(c2.p == 1.0, boost::test_tools::tolerance(1e-12));  // 8 sign patterns, all as extreme or more
  BOOST_TEST(c2.verdict == "does not hold");
  BOOST_TEST(c2.reason.find("not a significant reversal") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(files_written_and_errors) {
  const fs::path root = tempDir("files");
  const fs::path paper = paperDir(root);
  const ClaimsTable t = evaluateClaims({paper.string(), reversedDir(root).string()});
  const fs::path out = root / "out";
  writeClaims(t, out.string());
  const std::string csv = slurp(out / "claims.csv"), md = slurp(out / "claims.md");
  BOOST_TEST(std::count(csv.begin(), csv.end(), '\n') == static_cast<long>(t.rows.size()) + 1);
  BOOST_TEST(csv.find("claim,figure,statement,results_dir,variant_a") == 0u);
  BOOST_TEST(csv.find(",sign-flip (paired),") != std::string::npos);
  BOOST_TEST(csv.find(",Welch,") != std::string::npos);
  for (const std::string& s : t.summaries) BOOST_TEST(md.find("- " + s + "\n") != std::string::npos);
  BOOST_TEST(md.find("Holm–Bonferroni across every distinct test of this table (m = 12; 4 rows repeat another row's test exactly") != std::string::npos);
  BOOST_TEST(md.find("| n/a |") != std::string::npos);
  BOOST_TEST(md.find("**does not hold**") != std::string::npos);

  // A missing dir, and a dir whose only run is unfinished, are errors.
  BOOST_CHECK_THROW(evaluateClaims({(root / "nope").string()}), skillseq::Error);
  const fs::path unfinished = root / "unfinished";
  synthRun(unfinished, "improved", 1, Synth{});
  writeText(unfinished / "runs/improved/seed1/eval.csv",
            "env_steps,episode,success_1,success_2,success_3,success_4,mean_return,mean_steps\n52,6,0,0,0,0,1,10\n");
  BOOST_CHECK_THROW(evaluateClaims({unfinished.string()}), skillseq::Error);

  // The command: --out, default to the first dir, non-zero exit on a bad dir.
  const std::string cli = SKILLSEQ_CLI;
  const fs::path out2 = root / "out2";
  BOOST_TEST(run(cli + " claims " + paper.string() + " --out " + out2.string() + " > /dev/null") == 0);
  BOOST_TEST(fs::exists(out2 / "claims.md"));
  BOOST_TEST(run(cli + " claims " + paper.string() + " > /dev/null") == 0);
  BOOST_TEST(fs::exists(paper / "claims.csv"));
  BOOST_TEST(run(cli + " claims " + (root / "nope").string() + " 2> /dev/null") != 0);
  BOOST_TEST(run(cli + " claims " + unfinished.string() + " 2> /dev/null") != 0);
}

// The closing lines of compare/aggregate: the best variant by stage 4, then the
// furthest stage when nobody closed the drawer; the others' stage 4 beside it.
BOOST_AUTO_TEST_CASE(verdict_names_the_variant_that_got_furthest) {
  const fs::path root = tempDir("verdict");
  const fs::path solved = root / "solved";
  Synth low, high, mid;
  low.success = {0.9, 0.1, 0.05, 0.05};
  high.success = {1, 0.95, 0.9, 0.85};
  mid.success = {1, 0.95, 0.9, 0.75};
  for (int seed : {1, 2}) {
    synthRun(solved, "improved", seed, low);
    synthRun(solved, "improved-best", seed, seed == 1 ? high : mid);
    synthRun(solved, "random", seed, Synth{});
  }
  const ResultsRuns runs = readFinishedRuns(solved.string());
  const std::string v = verdictLine(runs);
  BOOST_TEST_INFO(v);
  BOOST_TEST(v.find("verdict: best is improved-best: stage 4 (drawer closed over the block) in "
                    "0.80 of the evaluation scenes (greedy policy after 100 steps, mean of 2 seeds, 20 scenes each)") ==
             0u);
  BOOST_TEST(v.find("; stage 4 of the others: improved 0.05, random 0.00") != std::string::npos);

  const std::string lines = closingLines(solved.string(), runs, "build/bin/skillseq");
  BOOST_TEST_INFO(lines);
  BOOST_TEST(std::count(lines.begin(), lines.end(), '\n') == 3);
  BOOST_TEST(lines.find("figures: " + solved.string() + "/figures/") == 0u);
  BOOST_TEST(lines.find("\nverdict: best is improved-best:") != std::string::npos);
  BOOST_TEST(lines.find("\nwatch:   build/bin/skillseq record --policy " + solved.string() +
                        "/runs/improved-best/seed1 --seed 1000000000 --out " + solved.string() + "/episode.json && "
                        "build/bin/skillseq viewer " + solved.string() + "/episode.json --out ") != std::string::npos);

  // Nobody reached stage 4: the furthest stage, ties broken by its success.
  const fs::path unsolved = root / "unsolved";
  Synth two, one;
  two.success = {1, 0.3, 0, 0};
  one.success = {1, 0, 0, 0};
  synthRun(unsolved, "traditional", 1, one);
  synthRun(unsolved, "improved", 1, two);
  const std::string u = verdictLine(readFinishedRuns(unsolved.string()));
  BOOST_TEST_INFO(u);
  BOOST_TEST(u.find("verdict: no variant completed the task; furthest is improved: stage 2 (block grasped) in 0.30 "
                    "of the evaluation scenes (greedy policy after 100 steps, mean of 1 seed, 20 scenes each)") == 0u);
}


// ---- The confirmatory mode (claims --confirm): a pre-registration decided on a study.

namespace {

const char* kPrereg = R"(study: confirm.yaml
alpha: 0.05
sequence: [1, 3, 2, 5]
test: sign_flip_one_sided
intervals: {difference: paired_t, iqm: stratified_bootstrap, improvement: wilson, bootstrap_seed: 27}
hypotheses:
  - {claim: 1, figure: F5, statement: s1, metric: success_4, a: best, b: [ppo, schema, random], direction: greater, sesoi: 0.2, status: primary}
  - {claim: 3, figure: F4, statement: s3, metric: return_area, a: best, b: [ppo, schema, random], direction: greater, sesoi: 20, status: primary}
  - {claim: 2, figure: F6, statement: s2, metric: [samples_2, samples_3, samples_4], a: best, b: [trad], direction: greater, sesoi: 100, status: primary}
  - {claim: 5, figure: F5b, statement: s5, metric: success_2_4, a: schema, b: [ppo], direction: greater, sesoi: 0.05, status: primary}
  - {claim: 4, figure: F7, statement: s4, metric: return_area, a: best, b: [nous], direction: greater, sesoi: 5, status: underpowered}
)";

/// A synthetic confirmatory study of 8 paired seeds: best beats every baseline
/// on stage 4 and return; best collects more positives than trad in stage 2 and
/// 3, and in stage 4 as long as `trad_stage4` stays below it (best: 30 + seed);
/// schema and ppo are identical (claim 5 equivalent).
fs::path confirmStudy(const fs::path& root, const std::string& name, double trad_stage4) {
  const fs::path d = root / name;
  for (int seed = 1; seed <= 8; ++seed) {
    Synth best;
    best.success = {1, 0.9, 0.8, 0.7 + 0.01 * seed};
    best.samples = {300, 200.0 + 10 * seed, 150.0 + seed, 30.0 + seed};
    best.return_mid = 100 + seed;
    best.return_end = 250 + seed;
    synthRun(d, "best", seed, best);
    Synth nous = best;
    nous.undersample = false;
    nous.return_end = 245 + (seed % 3);
    synthRun(d, "nous", seed, nous);
    Synth trad = best;
    trad.method = "traditional";
    trad.samples = {300, 20.0 + seed, 10, trad_stage4};
    synthRun(d, "trad", seed, trad);
    Synth ppo;
    ppo.method = "ppo";
    ppo.success = {0.9, 0.1 * (seed % 2), 0, 0};
    ppo.return_mid = 20;
    ppo.return_end = 30 + seed;
    synthRun(d, "ppo", seed, ppo);
    Synth schema = ppo;
    schema.method = "schema";
    synthRun(d, "schema", seed, schema);
    Synth random = ppo;
    random.method = "random";
    random.success = {0.5, 0, 0, 0};
    synthRun(d, "random", seed, random);
  }
  return d;
}

const ConfirmRow& claimRow(const ConfirmTable& t, int claim) {
  for (const ConfirmRow& r : t.rows)
    if (r.h.claim == claim) return r;
  BOOST_FAIL("no row for claim " + std::to_string(claim));
  throw 0;
}

/// The message of the ConfigError that reading `text` as a pre-registration throws ("" if none).
std::string preregError(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "prereg.yaml";
  writeText(p, text);
  try {
    readPrereg(p.string());
  } catch (const skillseq::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

BOOST_AUTO_TEST_CASE(confirm_decides_in_the_declared_order) {
  const fs::path root = tempDir("confirm");
  writeText(root / "prereg.yaml", kPrereg);
  const Prereg p = readPrereg((root / "prereg.yaml").string());
  BOOST_TEST(p.sequence == (std::vector<int>{1, 3, 2, 5}));
  BOOST_TEST(p.study == (root / "confirm.yaml").string());

  // Claims 1, 3 and 2 hold (every leg at p = 2^-8); claim 5 stops the sequence
  // (identical variants: p 1) and does not hold by equivalence (TOST 2^-8);
  // claim 4 is reported, never decided.
  const ConfirmTable t = evaluateConfirm(p, confirmStudy(root, "good", 5).string());
  const double floor8 = 1.0 / 256.0;
  for (int claim : {1, 3, 2}) {
    const ConfirmRow& r = claimRow(t, claim);
    BOOST_TEST(r.verdict == "holds");
    BOOST_TEST(r.n == 8);
    BOOST_TEST(r.p_superiority == floor8);
  }
  BOOST_TEST(claimRow(t, 1).legs.size() == 3u);  // one per baseline
  BOOST_TEST(claimRow(t, 2).legs.size() == 3u);  // one per stage
  const ConfirmRow& c1 = claimRow(t, 1);
  BOOST_TEST(c1.legs[0].effect == 0.745, boost::test_tools::tolerance(1e-12));  // best's mean 0.745, ppo's stage 4 is 0
  BOOST_TEST(c1.legs[0].improvement == 1.0);
  BOOST_TEST(c1.legs[0].improvement_ci.hi == 1.0);
  BOOST_TEST(c1.legs[0].improvement_ci.lo < 1.0);
  const ConfirmRow& c5 = claimRow(t, 5);
  BOOST_TEST(c5.p_superiority == 1.0);
  BOOST_TEST(c5.legs[0].p_tost == floor8);
  BOOST_TEST(c5.verdict == "does not hold");
  BOOST_TEST(c5.holm_p_not == floor8);  // the only claim tested for "does not hold"
  BOOST_TEST(claimRow(t, 4).verdict == "underpowered");
  BOOST_TEST(std::isnan(claimRow(t, 4).holm_p_not));
  BOOST_TEST(t.revisions == (std::vector<std::string>{"abc"}));

  // Intersection-union: trad above best's stage-4 positives on five seeds (equal
  // on one) fails claim 2 although stages 2 and 3 pass; the
  // sequence stops there, so claim 5 is not decided for superiority either.
  const ConfirmTable u = evaluateConfirm(p, confirmStudy(root, "iut", 36).string());
  const ConfirmRow& c2 = claimRow(u, 2);
  BOOST_TEST(c2.legs[0].p_greater == floor8);
  BOOST_TEST(c2.legs[1].p_greater == floor8);
  BOOST_TEST(c2.legs[2].p_greater > 0.05);
  BOOST_TEST(c2.p_superiority == c2.legs[2].p_greater);
  BOOST_TEST(c2.verdict != "holds");
  BOOST_TEST(c2.tested_not);
  BOOST_TEST(claimRow(u, 5).verdict != "holds");
  BOOST_TEST(claimRow(u, 5).reason.find("the sequence stopped at claim 2") != std::string::npos);
  BOOST_TEST(claimRow(u, 1).verdict == "holds");

  // Files and the command.
  const fs::path out = root / "out";
  writeConfirm(t, out.string());
  const std::string md = slurp(out / "confirm.md"), csv = slurp(out / "confirm.csv");
  BOOST_TEST(md.find("| 5 (F5b) | s5 | **does not hold** |") != std::string::npos);
  BOOST_TEST(md.find("| 4 (F7) | s4 | **underpowered** |") != std::string::npos);
  BOOST_TEST(std::count(csv.begin(), csv.end(), '\n') == 1 + 3 + 3 + 3 + 1 + 1);  // header + every leg
  BOOST_TEST(fs::exists(out / "figures" / "per_seed.csv"));
  const std::string profile = slurp(out / "figures" / "profile_success_4.csv");
  BOOST_TEST(profile.find("tau,best,ppo,random,schema\n0,1,1,1,1\n") == 0u);
  const std::string cli = SKILLSEQ_CLI;
  const fs::path out2 = root / "out2";
  BOOST_TEST(run(cli + " claims --confirm " + (root / "prereg.yaml").string() + " " + (root / "good").string() +
                 " --out " + out2.string() + " > /dev/null") == 0);
  BOOST_TEST(slurp(out2 / "confirm.csv") == csv);
  BOOST_TEST(run(cli + " claims --confirm " + (root / "nope.yaml").string() + " " + (root / "good").string() +
                 " 2> /dev/null") != 0);
}

BOOST_AUTO_TEST_CASE(confirm_refuses_studies_that_do_not_pair_or_are_unfinished) {
  const fs::path root = tempDir("confirm_errors");
  writeText(root / "prereg.yaml", kPrereg);
  const Prereg p = readPrereg((root / "prereg.yaml").string());
  const fs::path study = confirmStudy(root, "s", 5);
  fs::remove_all(study / "runs" / "random");
  BOOST_CHECK_THROW(evaluateConfirm(p, study.string()), skillseq::Error);  // a variant is missing
  const fs::path other = confirmStudy(root, "seeds", 5);
  fs::rename(other / "runs" / "ppo" / "seed8", other / "runs" / "ppo" / "seed9");
  writeText(other / "runs/ppo/seed9/config.yaml",
            std::regex_replace(slurp(other / "runs/ppo/seed9/config.yaml"), std::regex("seed: 8"), "seed: 9"));
  BOOST_CHECK_THROW(evaluateConfirm(p, other.string()), skillseq::Error);  // seeds do not pair
  const fs::path unfinished = confirmStudy(root, "unfinished", 5);
  writeText(unfinished / "runs/best/seed3/eval.csv",
            "env_steps,episode,success_1,success_2,success_3,success_4,mean_return,mean_steps\n52,6,0,0,0,0,1,10\n");
  BOOST_CHECK_THROW(evaluateConfirm(p, unfinished.string()), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(a_bad_preregistration_is_an_error_naming_file_line_and_key) {
  const fs::path root = tempDir("prereg_errors");
  const std::string good = kPrereg;
  BOOST_TEST(preregError(root, good).empty());
  const auto with = [&](const std::string& from, const std::string& to) {
    const std::size_t at = good.find(from);
    BOOST_REQUIRE(at != std::string::npos);
    return preregError(root, good.substr(0, at) + to + good.substr(at + from.size()));
  };
  const std::string file = (root / "prereg.yaml").string() + ":";
  std::string e = with("alpha: 0.05", "alpha: 0.05\nalfa: 0.1");
  BOOST_TEST(e.find(file + "3:1: unknown key 'alfa'") == 0u, e);
  e = with("alpha: 0.05", "alpha: 0.7");
  BOOST_TEST(e.find(file + "2:8: alpha: expected a number in (0, 0.5)") == 0u, e);
  e = with("sequence: [1, 3, 2, 5]", "sequence: [1, 3, 2]");
  BOOST_TEST(e.find("sequence: must list every primary hypothesis exactly once") != std::string::npos, e);
  e = with("sequence: [1, 3, 2, 5]", "sequence: [1, 3, 2, 5, 4]");
  BOOST_TEST(e.find("sequence: claim 4 is not a primary hypothesis") != std::string::npos, e);
  e = with("metric: success_4", "metric: success_five");
  BOOST_TEST(e.find(file + "7:") == 0u, e);
  BOOST_TEST(e.find("unknown metric 'success_five'") != std::string::npos, e);
  e = with("sesoi: 0.2", "sesoi: 0");
  BOOST_TEST(e.find("hypotheses[].sesoi: expected a number > 0") != std::string::npos, e);
  e = with("{claim: 3,", "{claim: 1,");
  BOOST_TEST(e.find("hypotheses[].claim: expected 1..5, each once") != std::string::npos, e);
  e = with("test: sign_flip_one_sided", "test: welch");
  BOOST_TEST(e.find(file + "4:7: test: the only test is 'sign_flip_one_sided'") == 0u, e);
  e = with("status: underpowered", "status: maybe");
  BOOST_TEST(e.find("expected 'primary' or 'underpowered'") != std::string::npos, e);
  e = with("direction: greater, sesoi: 20", "direction: less, sesoi: 20");
  BOOST_TEST(e.find("hypotheses[].direction") != std::string::npos, e);
  BOOST_TEST(preregError(root, "alpha: [").find(file) == 0u);
  try {
    readPrereg((root / "absent.yaml").string());
    BOOST_FAIL("an absent file was read");
  } catch (const skillseq::ConfigError& ex) {
    BOOST_TEST(std::string(ex.what()).find("absent.yaml: cannot read the pre-registration") != std::string::npos);
  }
}
