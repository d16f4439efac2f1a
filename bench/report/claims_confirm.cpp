// The confirmatory mode of `skillseq claims`: a pre-registration read, decided and written (claims_confirm.h).
#include "bench/report/claims_confirm.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "bench/report/aggregate.h"
#include "bench/report/claims.h"
#include "bench/report/plots.h"
#include "bench/report/report_text.h"
#include "bench/report/yaml_checks.h"
#include "world/error.h"

namespace fs = std::filesystem;

namespace skillseq::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

YAML::Node need(const std::string& file, const YAML::Node& map, const std::string& key,
                       const std::string& where) {
  if (!map[key]) failAt(file, map, "missing key '" + (where.empty() ? "" : where + ".") + key + "'");
  return map[key];
}

template <typename T>
T as(const std::string& file, const YAML::Node& n, const std::string& what) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    failAt(file, n, what);
  }
}

std::vector<std::string> stringOrList(const std::string& file, const YAML::Node& n, const std::string& key) {
  std::vector<std::string> out;
  if (n.IsScalar()) return {n.as<std::string>()};
  if (!n.IsSequence() || n.size() == 0) failAt(file, n, key + ": expected a name or a non-empty list of names");
  for (const auto& x : n) out.push_back(as<std::string>(file, x, key + ": expected names"));
  return out;
}

const std::set<std::string>& knownMetrics() {
  static const std::set<std::string> m = {"success_4", "success_2_4", "return_area", "samples_2", "samples_3",
                                          "samples_4"};
  return m;
}

double metricOf(const RunData& r, const std::string& metric) {
  if (metric == "success_4") return r.evals.back().success[3];
  if (metric == "success_2_4") {
    const auto& s = r.evals.back().success;
    return (s[1] + s[2] + s[3]) / 3.0;
  }
  if (metric == "return_area") return meanReturnArea(r);
  const int k = metric.back() - '1';  // samples_2 .. samples_4
  return r.episodes.empty() ? 0.0 : r.episodes.back().samples[static_cast<std::size_t>(k)];
}

ConfirmLeg leg(const VariantRuns& a, const VariantRuns& b, const std::string& metric, double sesoi,
               std::uint64_t seed) {
  ConfirmLeg l;
  l.b = b.name;
  l.metric = metric;
  std::vector<double> d;
  double wins = 0.0;
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    l.a_values.push_back(metricOf(a.runs[i], metric));
    l.b_values.push_back(metricOf(b.runs[i], metric));
    d.push_back(l.a_values.back() - l.b_values.back());
    wins += d.back() > 0 ? 1.0 : d.back() == 0 ? 0.5 : 0.0;
  }
  l.mean_a = moments(l.a_values).mean;
  l.mean_b = moments(l.b_values).mean;
  l.effect = moments(d).mean;
  l.t_ci = tInterval95(d);
  l.p_greater = signFlipPGreater(d);
  std::vector<double> neg(d.size()), up(d.size()), down(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    neg[i] = -d[i];
    up[i] = d[i] + sesoi;    // effect > -sesoi
    down[i] = sesoi - d[i];  // effect < sesoi
  }
  l.p_less = signFlipPGreater(neg);
  l.p_tost = std::max(signFlipPGreater(up), signFlipPGreater(down));
  BootstrapOptions bo;
  bo.seed = seed;
  l.iqm_a = interquartileMean(l.a_values);
  l.iqm_b = interquartileMean(l.b_values);
  l.iqm_a_ci = bootstrapIqmCi(l.a_values, bo);
  l.iqm_b_ci = bootstrapIqmCi(l.b_values, bo);
  l.improvement = wins / static_cast<double>(d.size());  // ties count half
  l.improvement_ci = wilsonIntervalHalves(wins, d.size());
  return l;
}

}  // namespace

Prereg readPrereg(const std::string& path) {
  const YAML::Node root = loadYamlFile(path, "cannot read the pre-registration");
  checkKeys(path, root, "", {"study", "alpha", "sequence", "test", "intervals", "hypotheses"});
  Prereg p;
  p.path = path;
  p.study = (fs::path(path).parent_path() / as<std::string>(path, need(path, root, "study", ""), "study: expected a file name")).string();
  p.alpha = as<double>(path, need(path, root, "alpha", ""), "alpha: expected a number");
  if (!(p.alpha > 0.0 && p.alpha < 0.5)) failAt(path, root["alpha"], "alpha: expected a number in (0, 0.5)");
  const std::string test = as<std::string>(path, need(path, root, "test", ""), "test: expected a name");
  if (test != "sign_flip_one_sided") failAt(path, root["test"], "test: the only test is 'sign_flip_one_sided'");
  const YAML::Node iv = need(path, root, "intervals", "");
  checkKeys(path, iv, "intervals", {"difference", "iqm", "improvement", "bootstrap_seed"});
  const std::map<std::string, std::string> fixed = {
      {"difference", "paired_t"}, {"iqm", "stratified_bootstrap"}, {"improvement", "wilson"}};
  for (const auto& [key, value] : fixed)
    if (as<std::string>(path, need(path, iv, key, "intervals"), "intervals." + key + ": expected a name") != value)
      failAt(path, iv[key], "intervals." + key + ": the only choice is '" + value + "'");
  p.bootstrap_seed = as<std::uint64_t>(path, need(path, iv, "bootstrap_seed", "intervals"),
                                       "intervals.bootstrap_seed: expected an integer >= 0");
  const YAML::Node hs = need(path, root, "hypotheses", "");
  if (!hs.IsSequence() || hs.size() == 0) failAt(path, hs, "hypotheses: expected a non-empty list");
  std::set<int> claims;
  for (const YAML::Node& h : hs) {
    checkKeys(path, h, "hypotheses[]", {"claim", "figure", "statement", "metric", "a", "b", "direction", "sesoi", "status"});
    PreregHypothesis x;
    x.claim = as<int>(path, need(path, h, "claim", "hypotheses[]"), "hypotheses[].claim: expected 1..5");
    if (x.claim < 1 || x.claim > 5 || !claims.insert(x.claim).second)
      failAt(path, h["claim"], "hypotheses[].claim: expected 1..5, each once");
    x.figure = as<std::string>(path, need(path, h, "figure", "hypotheses[]"), "hypotheses[].figure: expected text");
    x.statement = as<std::string>(path, need(path, h, "statement", "hypotheses[]"), "hypotheses[].statement: expected text");
    x.metrics = stringOrList(path, need(path, h, "metric", "hypotheses[]"), "hypotheses[].metric");
    for (const std::string& m : x.metrics)
      if (!knownMetrics().count(m))
        failAt(path, h["metric"], "hypotheses[].metric: unknown metric '" + m +
                                      "'; known: return_area, samples_2, samples_3, samples_4, success_2_4, success_4");
    x.a = as<std::string>(path, need(path, h, "a", "hypotheses[]"), "hypotheses[].a: expected a variant name");
    x.b = stringOrList(path, need(path, h, "b", "hypotheses[]"), "hypotheses[].b");
    if (as<std::string>(path, need(path, h, "direction", "hypotheses[]"), "hypotheses[].direction") != "greater")
      failAt(path, h["direction"], "hypotheses[].direction: the claims are all 'greater' (a above b)");
    x.sesoi = as<double>(path, need(path, h, "sesoi", "hypotheses[]"), "hypotheses[].sesoi: expected a number > 0");
    if (!(x.sesoi > 0.0)) failAt(path, h["sesoi"], "hypotheses[].sesoi: expected a number > 0");
    const std::string status = as<std::string>(path, need(path, h, "status", "hypotheses[]"), "hypotheses[].status");
    if (status != "primary" && status != "underpowered")
      failAt(path, h["status"], "hypotheses[].status: expected 'primary' or 'underpowered'");
    x.underpowered = status == "underpowered";
    p.hypotheses.push_back(x);
  }
  const YAML::Node seq = need(path, root, "sequence", "");
  if (!seq.IsSequence()) failAt(path, seq, "sequence: expected a list of claim numbers");
  std::set<int> primaries, listed;
  for (const PreregHypothesis& h : p.hypotheses)
    if (!h.underpowered) primaries.insert(h.claim);
  for (const YAML::Node& c : seq) {
    const int claim = as<int>(path, c, "sequence: expected claim numbers");
    if (!primaries.count(claim) || !listed.insert(claim).second)
      failAt(path, c, "sequence: claim " + std::to_string(claim) + " is not a primary hypothesis, or listed twice");
    p.sequence.push_back(claim);
  }
  if (listed != primaries) failAt(path, seq, "sequence: must list every primary hypothesis exactly once");
  return p;
}

ConfirmTable evaluateConfirm(const Prereg& prereg, const std::string& results_dir) {
  const ResultsRuns res = readFinishedRuns(results_dir);
  requireStages(res, 4, results_dir, "the paper's claims are about its four-stage task (drawer_block)");
  if (res.skipped > 0)
    throw Error(results_dir + ": " + std::to_string(res.skipped) + " unfinished runs; the confirmatory decision needs every run");
  std::map<std::string, const VariantRuns*> by_name;
  for (const VariantRuns& v : res.variants) by_name[v.name] = &v;
  const auto variant = [&](const std::string& name) -> const VariantRuns& {
    const auto it = by_name.find(name);
    if (it == by_name.end()) throw Error(results_dir + ": no finished runs of variant '" + name + "' (" + prereg.path + ")");
    return *it->second;
  };
  ConfirmTable t;
  t.prereg = prereg;
  t.results_dir = results_dir;
  std::set<std::string> revisions;
  for (const VariantRuns& v : res.variants)
    for (const RunData& r : v.runs) revisions.insert(r.git_revision + (r.git_dirty ? " (dirty)" : ""));
  t.revisions.assign(revisions.begin(), revisions.end());
  for (const PreregHypothesis& h : prereg.hypotheses) {
    ConfirmRow row;
    row.h = h;
    const VariantRuns& a = variant(h.a);
    for (const RunData& r : a.runs) row.seeds.push_back(r.seed);
    row.n = static_cast<int>(a.runs.size());
    for (const std::string& bn : h.b) {
      const VariantRuns& b = variant(bn);
      if (!sameDesign(a, b))
        throw Error(results_dir + ": '" + h.a + "' and '" + bn + "' do not share their seeds and evaluation scenes");
      for (const std::string& m : h.metrics) row.legs.push_back(leg(a, b, m, h.sesoi, prereg.bootstrap_seed));
    }
    row.p_superiority = 0.0;  // intersection-union: the largest p of its tests
    for (const ConfirmLeg& l : row.legs) row.p_superiority = std::max(row.p_superiority, l.p_greater);
    double p_not = 1.0;
    for (const ConfirmLeg& l : row.legs) p_not = std::min(p_not, std::min(l.p_less, l.p_tost));
    row.p_not = std::min(1.0, p_not * static_cast<double>(row.legs.size()));
    t.rows.push_back(row);
  }
  // Superiority, in the pre-registered order; the first that fails stops it.
  std::map<int, ConfirmRow*> rows;
  for (ConfirmRow& r : t.rows) rows[r.h.claim] = &r;
  int stopped_at = 0;
  for (int claim : prereg.sequence) {
    ConfirmRow& r = *rows.at(claim);
    if (stopped_at == 0 && r.p_superiority <= prereg.alpha) {
      r.verdict = "holds";
      r.reason = "one-sided sign-flip p " + formatG(r.p_superiority, 3) + " <= " + formatG(prereg.alpha) +
                 (r.legs.size() > 1 ? " in every one of its " + std::to_string(r.legs.size()) + " tests" : "");
      continue;
    }
    if (stopped_at == 0) stopped_at = claim;
  }
  // "Does not hold": reversal or equivalence, Holm over the primaries that did not hold.
  std::vector<ConfirmRow*> rest;
  for (int claim : prereg.sequence)
    if (rows.at(claim)->verdict.empty()) rest.push_back(rows.at(claim));
  std::vector<double> ps;
  for (ConfirmRow* r : rest) ps.push_back(r->p_not);
  const std::vector<double> holm = holmAdjust(ps);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    ConfirmRow& r = *rest[i];
    r.tested_not = true;
    r.holm_p_not = holm[i];
    const std::string gate = r.h.claim == stopped_at
                                 ? "superiority p " + formatG(r.p_superiority, 3) + " > " + formatG(prereg.alpha)
                                 : "the sequence stopped at claim " + std::to_string(stopped_at);
    if (r.holm_p_not <= prereg.alpha) {
      r.verdict = "does not hold";
      r.reason = gate + "; reversal or equivalence within +-" + formatG(r.h.sesoi) + ": Holm p " + formatG(r.holm_p_not, 3);
    } else {
      r.verdict = "inconclusive";
      r.reason = gate + "; neither a reversal nor equivalence within +-" + formatG(r.h.sesoi) + " (Holm p " +
                 formatG(r.holm_p_not, 3) + ")";
    }
  }
  for (ConfirmRow& r : t.rows) {
    if (!r.h.underpowered) continue;
    r.verdict = "underpowered";
    r.reason = "declared underpowered in the pre-registration: effect and interval reported, no verdict";
    r.holm_p_not = kNaN;
  }
  return t;
}

void writeConfirm(const ConfirmTable& t, const std::string& out_dir, bool plots) {
  const fs::path out(out_dir);
  fs::create_directories(out / "figures");
  std::ostringstream md, csv;
  md << "# Confirmatory claims (pre-registered: `" << fs::path(t.prereg.path).filename().string() << "`)\n\n"
     << "`skillseq claims --confirm " << t.prereg.path << " " << t.results_dir << "`. Unit: the training seed; "
     << "every variant at every seed on the same evaluation scenes, so every test pairs. Superiority: exact one-sided "
     << "sign-flip tests in the fixed order";
  for (std::size_t i = 0; i < t.prereg.sequence.size(); ++i) md << (i ? ", " : " ") << t.prereg.sequence[i];
  md << " at alpha " << formatG(t.prereg.alpha) << " each (a claim with several tests holds only if every one does); "
     << "*does not hold*: a significant reversal or equivalence within the smallest effect of interest (TOST), Holm "
     << "over the claims that did not hold. Intervals: paired t (95 %); IQM with a bootstrap over seeds "
     << "(seed " << t.prereg.bootstrap_seed << ", 10 000 resamples); P(improvement): the share of seeds where A is "
     << "above B, ties half, with a Wilson interval. Runs at revision";
  for (const std::string& r : t.revisions) md << " " << r;
  md << ".\n\n| claim | statement | verdict | effect (A − B) [95 % t] | n | p |\n|---|---|---|---|---|---|\n";
  for (const ConfirmRow& r : t.rows) {
    std::string effect;
    for (const ConfirmLeg& l : r.legs)
      effect += (effect.empty() ? "" : "; ") + (r.legs.size() > 1 ? l.metric + " vs " + l.b + " " : std::string()) +
                formatG(l.effect) + " [" + formatG(l.t_ci.lo) + ", " + formatG(l.t_ci.hi) + "]";
    md << "| " << r.h.claim << " (" << r.h.figure << ") | " << r.h.statement << " | **" << r.verdict << "** | " << effect
       << " | " << r.n << " | " << formatG(r.p_superiority, 3) << " |\n";
  }
  md << "\np: the claim's superiority p (the largest of its tests). Reasons:\n\n";
  for (const ConfirmRow& r : t.rows) md << "- claim " << r.h.claim << ": " << r.verdict << ": " << r.reason << "\n";
  md << "\n## Every test\n\n| claim | A | B | metric | mean A | mean B | effect [95 % t] | p > | p < | p TOST | IQM A [95 %] | IQM B [95 %] | P(A > B) [Wilson] |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "claim,figure,statement,verdict,reason,variant_a,variant_b,metric,n,mean_a,mean_b,effect,t_lo,t_hi,p_greater,"
         "p_less,p_tost,p_superiority,p_not,holm_p_not,iqm_a,iqm_a_lo,iqm_a_hi,iqm_b,iqm_b_lo,iqm_b_hi,improvement,"
         "improvement_lo,improvement_hi,seeds,per_seed_a,per_seed_b\n";
  const auto list = [](const auto& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ";") + formatG(static_cast<double>(x), 10);
    return s;
  };
  for (const ConfirmRow& r : t.rows)
    for (const ConfirmLeg& l : r.legs) {
      md << "| " << r.h.claim << " | " << r.h.a << " | " << l.b << " | " << l.metric << " | " << formatG(l.mean_a) << " | "
         << formatG(l.mean_b) << " | " << formatG(l.effect) << " [" << formatG(l.t_ci.lo) << ", " << formatG(l.t_ci.hi) << "] | "
         << formatG(l.p_greater, 3) << " | " << formatG(l.p_less, 3) << " | " << formatG(l.p_tost, 3) << " | " << formatG(l.iqm_a) << " ["
         << formatG(l.iqm_a_ci.lo) << ", " << formatG(l.iqm_a_ci.hi) << "] | " << formatG(l.iqm_b) << " [" << formatG(l.iqm_b_ci.lo)
         << ", " << formatG(l.iqm_b_ci.hi) << "] | " << formatG(l.improvement, 3) << " [" << formatG(l.improvement_ci.lo, 3) << ", "
         << formatG(l.improvement_ci.hi, 3) << "] |\n";
      std::vector<double> seeds(r.seeds.begin(), r.seeds.end());
      csv << r.h.claim << ',' << csvCell(r.h.figure) << ',' << csvCell(r.h.statement) << ',' << r.verdict << ','
          << csvCell(r.reason) << ',' << r.h.a << ',' << l.b << ',' << l.metric << ',' << r.n << ',' << formatG(l.mean_a, 10)
          << ',' << formatG(l.mean_b, 10) << ',' << formatG(l.effect, 10) << ',' << formatG(l.t_ci.lo, 10) << ','
          << formatG(l.t_ci.hi, 10) << ',' << formatG(l.p_greater, 10) << ',' << formatG(l.p_less, 10) << ',' << formatG(l.p_tost, 10)
          << ',' << formatG(r.p_superiority, 10) << ',' << formatG(r.p_not, 10) << ',' << formatG(r.holm_p_not, 10) << ','
          << formatG(l.iqm_a, 10) << ',' << formatG(l.iqm_a_ci.lo, 10) << ',' << formatG(l.iqm_a_ci.hi, 10) << ','
          << formatG(l.iqm_b, 10) << ',' << formatG(l.iqm_b_ci.lo, 10) << ',' << formatG(l.iqm_b_ci.hi, 10) << ','
          << formatG(l.improvement, 10) << ',' << formatG(l.improvement_ci.lo, 10) << ',' << formatG(l.improvement_ci.hi, 10)
          << ',' << list(seeds) << ',' << list(l.a_values) << ',' << list(l.b_values) << '\n';
    }
  writeText((out / "confirm.md").string(), md.str());
  writeText((out / "confirm.csv").string(), csv.str());

  // Figures: each claim's per-seed values (A and each B; the dots), and the
  // performance profile of final stage-4 success (share of runs >= tau).
  std::ostringstream dots;
  dots << "claim,leg,seed,a,b\n";
  std::map<std::string, std::vector<double>> final4;
  for (const ConfirmRow& r : t.rows)
    for (std::size_t li = 0; li < r.legs.size(); ++li) {
      const ConfirmLeg& l = r.legs[li];
      for (std::size_t i = 0; i < l.a_values.size(); ++i)
        dots << r.h.claim << ',' << li << ',' << r.seeds[i] << ',' << formatG(l.a_values[i], 10) << ','
             << formatG(l.b_values[i], 10) << '\n';
      if (l.metric == "success_4") {
        final4[r.h.a] = l.a_values;
        final4[l.b] = l.b_values;
      }
    }
  writeText((out / "figures" / "per_seed.csv").string(), dots.str());
  std::ostringstream prof, gp;
  prof << "tau";
  for (const auto& [name, v] : final4) prof << ',' << name;
  prof << '\n';
  for (int k = 0; k <= 50; ++k) {
    const double tau = k / 50.0;
    prof << formatG(tau, 4);
    for (const auto& [name, v] : final4) {
      int above = 0;
      for (double x : v) above += x >= tau - 1e-12 ? 1 : 0;
      prof << ',' << formatG(static_cast<double>(above) / static_cast<double>(v.size()), 6);
    }
    prof << '\n';
  }
  writeText((out / "figures" / "profile_success_4.csv").string(), prof.str());
  gp << "# Performance profile of final stage-4 success (share of runs at or above tau), per variant.\n"
     << "set terminal pngcairo size 800,500\nset output 'profile_success_4.png'\nset datafile separator ','\n"
     << "set key outside right\nset xlabel 'final stage-4 success tau'\nset ylabel 'share of runs >= tau'\n"
     << "set yrange [0:1.05]\nset xrange [0:1]\nplot";
  int col = 2;
  for (const auto& [name, v] : final4) {
    gp << (col > 2 ? "," : "") << " 'profile_success_4.csv' using 1:" << col << " with steps lw 2 title '" << name << "'";
    ++col;
  }
  gp << "\n";
  writeText((out / "figures" / "profile_success_4.gp").string(), gp.str());
  std::ostringstream dp;
  dp << "# Per-seed values of each claim's tests (A filled, B open), one panel per claim.\n"
     << "set terminal pngcairo size 1000," << 260 * t.rows.size() << "\nset output 'per_seed.png'\n"
     << "set datafile separator ','\nset multiplot layout " << t.rows.size() << ",1\nset key outside right\n";
  for (const ConfirmRow& r : t.rows) {
    dp << "set title 'claim " << r.h.claim << " (" << r.h.figure << "): " << r.verdict << "'\nset xlabel 'training seed'\nplot";
    for (std::size_t li = 0; li < r.legs.size(); ++li)
      dp << (li ? "," : "") << " 'per_seed.csv' using ($1==" << r.h.claim << " && $2==" << li << " ? $3 : 1/0):4 with points pt 7 title '"
         << r.h.a << " " << r.legs[li].metric << "', 'per_seed.csv' using ($1==" << r.h.claim << " && $2==" << li
         << " ? $3 : 1/0):5 with points pt 6 title '" << r.legs[li].b << "'";
    dp << "\n";
  }
  dp << "unset multiplot\n";
  writeText((out / "figures" / "per_seed.gp").string(), dp.str());
  if (!plots) return;
  runGnuplot((out / "figures").string(), "profile_success_4");
  runGnuplot((out / "figures").string(), "per_seed");
}

}  // namespace skillseq::bench
