// The claims table: each claim's pairs of variants, effect sizes, tests and verdicts.
#include "bench/report/claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <tuple>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "bench/report/report_text.h"
#include "world/error.h"

namespace fs = std::filesystem;

namespace skillseq::bench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kAlpha = 0.05;

bool isOurs(const std::string& m) { return m == "improved" || m == "improved-literal" || m == "traditional"; }
bool isBaseline(const std::string& m) { return m == "ppo" || m == "schema" || m == "random"; }
bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// ---- per-seed metrics ---------------------------------------------------------

double finalStage4(const RunData& r) { return r.evals.back().success[3]; }

double finalSamples234(const RunData& r) {
  if (r.episodes.empty()) return 0.0;
  const auto& s = r.episodes.back().samples;
  return s[1] + s[2] + s[3];
}

double finalSuccess234(const RunData& r) {
  const auto& s = r.evals.back().success;
  return (s[1] + s[2] + s[3]) / 3.0;
}

std::vector<double> perSeed(const VariantRuns& v, const std::function<double(const RunData&)>& metric) {
  std::vector<double> x;
  for (const RunData& r : v.runs) x.push_back(metric(r));
  return x;
}

// ---- configurations -----------------------------------------------------------

// Keys that name the run rather than the experiment: seeds, revisions, the learner
// file (one per variant) and input paths (their hashes stay).
bool ignoredKey(const std::string& key) {
  return key == "run.seed" || key == "run.git_revision" || key == "run.git_dirty" || key == "run.config" ||
         startsWith(key, "run.inputs.learner") ||
         (startsWith(key, "run.inputs.") && key.size() > 5 && key.compare(key.size() - 5, 5, ".path") == 0);
}

void flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      flatten(kv.second, prefix.empty() ? key : prefix + "." + key, out);
    }
    return;
  }
  YAML::Emitter e;
  e << YAML::Flow << node;
  if (!ignoredKey(prefix)) out[prefix] = e.c_str();
}

/// The first run's resolved configuration, flattened to dotted keys.
std::map<std::string, std::string> variantConfig(const VariantRuns& v) {
  const std::string path = v.runs.front().dir + "/config.yaml";
  std::map<std::string, std::string> out;
  try {
    flatten(YAML::LoadFile(path), "", out);
  } catch (const YAML::Exception& e) {
    throw Error(path + ": " + e.what());
  }
  return out;
}

/// Keys whose values differ between two flattened configurations (sorted).
std::vector<std::string> differingKeys(const std::map<std::string, std::string>& a,
                                       const std::map<std::string, std::string>& b) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    if (it == b.end() || it->second != v) keys.push_back(k);
  }
  for (const auto& [k, v] : b)
    if (a.find(k) == a.end()) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::string joined(const std::vector<std::string>& v, const std::string& sep = ", ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// ---- one row --------------------------------------------------------------------

ClaimRow compareVariants(int claim, const std::string& dir, const VariantRuns& a, const VariantRuns& b,
                         const std::function<double(const RunData&)>& metric) {
  ClaimRow row;
  row.claim = claim;
  row.results_dir = dir;
  row.variant_a = a.name;
  row.method_a = a.method;
  row.variant_b = b.name;
  row.method_b = b.method;
  row.per_seed_a = perSeed(a, metric);
  row.per_seed_b = perSeed(b, metric);
  row.n_a = static_cast<int>(a.runs.size());
  row.n_b = static_cast<int>(b.runs.size());
  row.mean_a = moments(row.per_seed_a).mean;
  row.mean_b = moments(row.per_seed_b).mean;
  row.effect = row.mean_a - row.mean_b;
  row.paired = sameDesign(a, b);
  row.p = kNaN;
  row.holm_p = kNaN;
  row.test = "none";
  if (row.paired) {
    std::vector<double> d;
    for (std::size_t i = 0; i < row.per_seed_a.size(); ++i) d.push_back(row.per_seed_a[i] - row.per_seed_b[i]);
    row.ci = bootstrapMeanCi(d);
    if (row.n_a >= 2) {
      row.test = "sign-flip (paired)";
      row.p = signFlipTest(row.per_seed_a, row.per_seed_b).p;
    }
  } else {
    row.ci = bootstrapMeanDifferenceCi(row.per_seed_a, row.per_seed_b);
    if (row.n_a >= 2 && row.n_b >= 2) {
      row.test = "Welch";
      row.p = welchTTest(row.per_seed_a, row.per_seed_b).p;
    }
  }
  return row;
}

ClaimRow notApplicable(int claim, const std::string& dir, const std::string& why) {
  ClaimRow row;
  row.claim = claim;
  row.results_dir = dir;
  row.applicable = false;
  row.verdict = "n/a";
  row.test = "none";
  row.p = row.holm_p = row.effect = row.mean_a = row.mean_b = kNaN;
  row.ci = {kNaN, kNaN};
  row.reason = why;
  return row;
}

void decide(ClaimRow& row) {
  if (!row.applicable) return;
  const std::string ci = "[" + formatG(row.ci.lo) + ", " + formatG(row.ci.hi) + "]";
  if (row.n_a < 2 || row.n_b < 2) {
    // One seed has no spread: its bootstrap "interval" is the value itself.
    row.verdict = "inconclusive";
    row.reason = "fewer than 2 seeds in a variant: no test";
  } else if (row.holm_p < kAlpha && row.effect > 0.0) {
    row.verdict = "holds";
    row.reason = "Holm p = " + formatG(row.holm_p, 3) + " < 0.05, effect > 0";
  } else if (row.ci.hi <= 0.0) {
    row.verdict = "does not hold";
    row.reason = row.ci.lo == 0.0 && row.ci.hi == 0.0 ? "no difference in any seed (CI " + ci + ")"
                                                     : "95 % CI " + ci + " excludes the claimed direction";
  } else if (row.effect < 0.0) {
    row.verdict = "does not hold";
    row.reason = "effect in the wrong direction (CI " + ci + " still reaches the claimed side: not a significant reversal)";
  } else {
    row.verdict = "inconclusive";
    row.reason = "Holm p = " + formatG(row.holm_p, 3) + (row.effect > 0.0 ? " >= 0.05" : ", effect 0");
  }
}

/// "DIR: a vs b, c vs d; DIR2: e vs f", in row order.
std::string regimeList(const std::vector<const ClaimRow*>& rows) {
  std::vector<std::pair<std::string, std::vector<std::string>>> by_dir;
  for (const ClaimRow* r : rows) {
    if (by_dir.empty() || by_dir.back().first != r->results_dir) by_dir.push_back({r->results_dir, {}});
    by_dir.back().second.push_back(r->variant_a + " vs " + r->variant_b);
  }
  std::vector<std::string> parts;
  for (const auto& [dir, pairs] : by_dir) parts.push_back(dir + ": " + joined(pairs));
  return joined(parts, "; ");
}

std::string summarise(int claim, const std::vector<ClaimRow>& rows) {
  std::vector<const ClaimRow*> holds, fails, unsure;
  for (const ClaimRow& r : rows) {
    if (r.claim != claim || !r.applicable) continue;
    (r.verdict == "holds" ? holds : r.verdict == "does not hold" ? fails : unsure).push_back(&r);
  }
  const std::size_t n = holds.size() + fails.size() + unsure.size();
  const std::string head = "Claim " + std::to_string(claim) + " (" + claimFigure(claim) + "): ";
  if (n == 0) return head + "not evaluated (no results dir has the variants it needs)";
  const std::string all = " (all " + std::to_string(n) + " regime" + (n == 1 ? "" : "s") + ")";
  if (holds.size() == n) return head + "holds" + all;
  if (fails.size() == n) return head + "does not hold" + all;
  if (unsure.size() == n) return head + "inconclusive" + all;
  std::string s = head;
  if (!holds.empty()) s += "holds only in " + regimeList(holds);
  if (!fails.empty()) s += std::string(holds.empty() ? "" : ". ") + "Does not hold in " + regimeList(fails);
  if (!unsure.empty()) s += std::string(". ") + "Inconclusive in " + regimeList(unsure);
  return s;
}

// ---- regimes of one results dir ------------------------------------------------------

void claimsOfDir(const std::string& dir, const ResultsRuns& res, std::vector<ClaimRow>& out) {
  const auto& vs = res.variants;
  std::vector<std::map<std::string, std::string>> configs;
  for (const VariantRuns& v : vs) configs.push_back(variantConfig(v));
  const auto methods = [&]() {
    std::vector<std::string> m;
    for (const VariantRuns& v : vs) m.push_back(v.name + " (" + v.method + ")");
    return joined(m);
  }();

  for (int claim = 1; claim <= 5; ++claim) {
    const std::size_t before = out.size();
    for (std::size_t i = 0; i < vs.size(); ++i)
      for (std::size_t j = 0; j < vs.size(); ++j) {
        if (i == j) continue;
        const VariantRuns &a = vs[i], &b = vs[j];
        const std::vector<std::string> diff = differingKeys(configs[i], configs[j]);
        ClaimRow row;
        if ((claim == 1 || claim == 3) && isOurs(a.method) && isBaseline(b.method)) {
          row = compareVariants(claim, dir, a, b, claim == 1 ? finalStage4 : meanReturnArea);
          if (claim == 1)
            row.note = std::string(row.mean_a > 0.0 ? "" : "the method never reaches stage 4; ") +
                       (row.mean_b == 0.0 ? "the baseline never does" : "the baseline reaches stage 4 too");
          else
            row.note = "final mean return " + formatG(moments(finalValues(a, 4)).mean) + " vs " +
                       formatG(moments(finalValues(b, 4)).mean);
        } else if (claim == 2 && (a.method == "improved" || a.method == "improved-literal") &&
                   b.method == "traditional" && startsWith(a.name, "improved") && startsWith(b.name, "traditional") &&
                   a.name.substr(8) == b.name.substr(11)) {
          row = compareVariants(claim, dir, a, b, finalSamples234);
          std::string stages;
          for (int k = 1; k < 4; ++k) {
            const auto stage = [k](const RunData& r) {
              return r.episodes.empty() ? 0.0 : r.episodes.back().samples[static_cast<std::size_t>(k)];
            };
            stages += std::string(k > 1 ? ", " : "") + "s" + std::to_string(k + 1) + " " +
                      formatG(moments(perSeed(a, stage)).mean) + " vs " + formatG(moments(perSeed(b, stage)).mean);
          }
          std::vector<std::string> other;
          for (const auto& k : diff)
            if (k != "method") other.push_back(k);
          row.note = "per stage " + stages + (other.empty() ? "" : "; configs also differ in " + joined(other));
        } else if (claim == 4 && diff.size() == 1 && diff[0] == "low_level.undersample" &&
                   configs[i].at("low_level.undersample") == "true") {
          row = compareVariants(claim, dir, a, b, meanReturnArea);
          row.note = "final mean return " + formatG(moments(finalValues(a, 4)).mean) + " vs " +
                     formatG(moments(finalValues(b, 4)).mean);
        } else if (claim == 5 && a.method == "schema" && b.method == "ppo") {
          row = compareVariants(claim, dir, a, b, finalSuccess234);
          std::string stages;
          for (int k = 1; k < 4; ++k)
            stages += std::string(k > 1 ? ", " : "") + "s" + std::to_string(k + 1) + " " +
                      formatG(moments(finalValues(a, k)).mean) + " vs " + formatG(moments(finalValues(b, k)).mean);
          row.note = "per stage " + stages;
        } else {
          continue;
        }
        std::map<std::string, int> revisions;
        for (const VariantRuns* v : {&a, &b})
          for (const RunData& r : v->runs) ++revisions[r.git_revision + (r.git_dirty ? " (dirty)" : "")];
        if (revisions.size() > 1) {
          std::vector<std::string> revs;
          for (const auto& [rev, n] : revisions) revs.push_back((rev.empty() ? "(not recorded)" : rev) + " x" + std::to_string(n));
          row.note += "; mixed git revisions: " + joined(revs);
        }
        out.push_back(std::move(row));
      }
    if (out.size() == before) {
      static const char* const kNeeds[] = {
          "",
          "a variant of method improved, improved-literal or traditional and one of ppo, schema or random",
          "improvedSUFFIX (method improved or improved-literal) and traditionalSUFFIX (method traditional)",
          "a variant of method improved, improved-literal or traditional and one of ppo, schema or random",
          "two variants whose configs differ only in low_level.undersample",
          "a variant of method schema and one of method ppo"};
      out.push_back(notApplicable(claim, dir, std::string("needs ") + kNeeds[claim] + "; has " + methods));
    }
  }
}

std::string seedList(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ";") + formatG(x, 6);
  return s;
}

}  // namespace

namespace {

struct ClaimInfo {
  const char* figure;
  const char* text;
  const char* metric;
};

const ClaimInfo& claimInfo(int claim) {
  static const ClaimInfo kClaims[] = {
      {"Fig. 5, stage 4", "the method completes stage 4 and the baselines do not", "final greedy stage-4 success"},
      {"Fig. 6", "improved exploration collects more positive samples than traditional in stages 2-4",
       "final positive samples, stages 2+3+4"},
      {"Fig. 4", "the method learns faster than the baselines (reward)", "mean greedy return over the run (area / steps)"},
      {"Fig. 7", "under-sampling raises the reward", "mean greedy return over the run (area / steps)"},
      {"Fig. 5, stages 2-4", "task schema beats PPO in stages 2-4", "final greedy success, mean of stages 2-4"}};
  if (claim < 1 || claim > 5) throw Error("no claim " + std::to_string(claim) + "; claims are 1..5");
  return kClaims[claim - 1];
}

}  // namespace

std::string claimFigure(int claim) { return claimInfo(claim).figure; }
std::string claimText(int claim) { return claimInfo(claim).text; }
std::string claimMetric(int claim) { return claimInfo(claim).metric; }

double meanReturnArea(const RunData& run) {
  if (run.evals.empty()) return kNaN;
  std::vector<std::pair<double, double>> pts;
  for (const RunData::Eval& e : run.evals)
    pts.emplace_back(static_cast<double>(nominalEvalStep(e.env_steps, run.eval_every, run.steps)), e.mean_return);
  if (pts.size() == 1 || pts.back().first <= pts.front().first) return pts.back().second;
  double area = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    area += (pts[i].first - pts[i - 1].first) * (pts[i].second + pts[i - 1].second) / 2.0;
  return area / (pts.back().first - pts.front().first);
}

ClaimsTable evaluateClaims(const std::vector<std::string>& results_dirs) {
  if (results_dirs.empty()) throw Error("claims: no results directory given");
  ClaimsTable t;
  for (const std::string& dir : results_dirs) {
    if (!fs::is_directory(dir)) throw Error(dir + ": no such results directory");
    const ResultsRuns res = readFinishedRuns(dir);
    requireStages(res, 4, dir, "the paper's claims are about its four-stage task (drawer_block)");
    claimsOfDir(dir, res, t.rows);
  }
  std::stable_sort(t.rows.begin(), t.rows.end(), [](const ClaimRow& a, const ClaimRow& b) { return a.claim < b.claim; });
  // A row repeating another row's test exactly (same claim, test and per-seed
  // values on both sides: the baselines all at 0, or one regime's pair in two
  // results directories) is one test, counted once in the Holm family; the
  // repeat takes the first instance's adjusted p.
  std::vector<double> ps;
  std::vector<std::size_t> family_index(t.rows.size(), 0);
  std::map<std::tuple<int, std::string, std::vector<double>, std::vector<double>>, std::size_t> first;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const ClaimRow& r = t.rows[i];
    if (std::isnan(r.p)) continue;
    const auto [it, fresh] = first.try_emplace({r.claim, r.test, r.per_seed_a, r.per_seed_b}, ps.size());
    if (fresh) ps.push_back(r.p);
    else ++t.duplicates;
    family_index[i] = it->second;
  }
  const std::vector<double> adjusted = holmAdjust(ps);
  t.holm_m = static_cast<int>(ps.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    ClaimRow& r = t.rows[i];
    if (!std::isnan(r.p)) r.holm_p = adjusted[family_index[i]];
    decide(r);
  }
  for (int c = 1; c <= 5; ++c) t.summaries.push_back(summarise(c, t.rows));
  return t;
}

void writeClaims(const ClaimsTable& t, const std::string& out_dir) {
  fs::create_directories(out_dir);
  std::ostringstream csv, md;
  csv << "claim,figure,statement,results_dir,variant_a,method_a,variant_b,method_b,metric,n_a,n_b,mean_a,mean_b,effect,"
         "ci_lo,ci_hi,test,p,holm_p,holm_m,verdict,reason,note,per_seed_a,per_seed_b\n";
  for (const ClaimRow& r : t.rows)
    csv << r.claim << "," << csvCell(claimFigure(r.claim)) << "," << csvCell(claimText(r.claim)) << ","
        << csvCell(r.results_dir) << "," << r.variant_a << "," << r.method_a << "," << r.variant_b << "," << r.method_b
        << "," << csvCell(claimMetric(r.claim)) << "," << r.n_a << "," << r.n_b << "," << formatG(r.mean_a, 6) << ","
        << formatG(r.mean_b, 6) << "," << formatG(r.effect, 6) << "," << formatG(r.ci.lo, 6) << "," << formatG(r.ci.hi, 6) << ","
        << r.test << "," << formatG(r.p, 6) << "," << formatG(r.holm_p, 6) << "," << t.holm_m << "," << r.verdict << ","
        << csvCell(r.reason) << "," << csvCell(r.note) << "," << seedList(r.per_seed_a) << "," << seedList(r.per_seed_b)
        << "\n";

  const BootstrapOptions boot;
  char boot_seed[32];
  std::snprintf(boot_seed, sizeof boot_seed, "0x%016llx", static_cast<unsigned long long>(boot.seed));
  md << "# Claims of the paper (§IV) against the results\n\n";
  for (const std::string& s : t.summaries) md << "- " << s << "\n";
  md << "\nEach row compares two variants of one results directory (a regime) on the claim's metric, with the "
        "training seed as the unit. The effect is mean(A) − mean(B), A being the side the paper says is better, "
        "with a 95 % percentile bootstrap interval over seeds (B = "
     << boot.resamples << ", skillseq::Rng seeded " << boot_seed
     << "; of the per-seed differences when paired, otherwise each variant's seeds resampled on their own). "
        "When both variants ran the same training seeds on the same evaluation scenes the seeds pair up, and "
        "the p-value is the exact two-sided sign-flip permutation test on the per-seed differences (no normality "
        "assumption, which 5–10 seeds cannot check; its smallest p is 2/2^n). Otherwise it is Welch's "
        "unequal-variance t-test. The p-values are corrected by Holm–Bonferroni across every distinct test of "
        "this table (m = "
     << t.holm_m << "; " << t.duplicates
     << " rows repeat another row's test exactly, same claim, test and per-seed values, and share its p), so "
        "adding regimes costs power. Verdict: *holds* if the Holm p < 0.05 and the effect is in the "
        "claimed direction; *does not hold* if the interval excludes the claimed direction or the effect points "
        "the other way (the reason column says which: a wrong-signed effect whose interval still reaches the "
        "claimed side is not a significant reversal); *inconclusive* otherwise, and always with fewer than 2 seeds "
        "in a variant. The tests are two-sided, so *holds* is conservative for these one-sided claims.\n\n"
     << "| claim | figure | regime | metric | n A / B | mean A | mean B | effect [95 % CI] | test | p | Holm p | "
        "verdict | reason | note |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ClaimRow& r : t.rows) {
    md << "| " << r.claim << " | " << claimFigure(r.claim) << " | `" << r.results_dir << "`";
    if (r.applicable)
      md << ": " << r.variant_a << " (" << r.method_a << ") vs " << r.variant_b << " (" << r.method_b << ") | "
         << claimMetric(r.claim) << " | " << r.n_a << " / " << r.n_b << " | " << formatG(r.mean_a) << " | " << formatG(r.mean_b)
         << " | " << formatG(r.effect) << " [" << formatG(r.ci.lo) << ", " << formatG(r.ci.hi) << "] | " << r.test << " | "
         << formatG(r.p, 3) << " | " << formatG(r.holm_p, 3) << " | **" << r.verdict << "** | " << r.reason << " | " << r.note
         << " |\n";
    else
      md << " | " << claimMetric(r.claim) << " | | | | | | | | n/a | " << r.reason << " | |\n";
  }
  md << "\nClaims: 1 " << claimText(1) << "; 2 " << claimText(2) << "; 3 " << claimText(3) << "; 4 " << claimText(4)
     << "; 5 " << claimText(5) << ". Every seed's value: `claims.csv` (`per_seed_a`, `per_seed_b`, in seed order). "
        "How regimes are formed: docs/claims.md.\n";
  writeText(out_dir + "/claims.csv", csv.str());
  writeText(out_dir + "/claims.md", md.str());
}

}  // namespace skillseq::bench
