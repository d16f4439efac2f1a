// Provenance of runs (learning/provenance.h): config.yaml records the git
// revision, the dirty flag and FNV-1a hashes of every input file; `compare`
// and `train --resume` refuse runs whose inputs or revision differ (naming
// what differs) unless --rerun-stale; `aggregate` refuses to mix unless
// --allow-mixed and states revisions and hashes in summary.md. The CLI runs use
// the toy environment (seconds).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#define BOOST_TEST_MODULE provenance_test
#include <boost/test/unit_test.hpp>

#include "learning/learner_config.h"
#include "tests/test_support.h"
#include "learning/provenance.h"
#include "learning/revision.h"
#include "skills/task_config.h"
#include "world/error.h"

namespace fs = std::filesystem;
namespace sl = skillseq::learning;

namespace {

using skillseq::test::slurp;

void writeFile(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc) << s;
}

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

void replaceIn(const fs::path& p, const std::string& from, const std::string& to) {
  std::string s = slurp(p);
  const auto at = s.find(from);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, from << " not in " << p);
  writeFile(p, s.replace(at, from.size(), to));
}

const std::string kCli = SKILLSEQ_CLI;

}  // namespace

BOOST_AUTO_TEST_CASE(differences_name_what_differs) {
  sl::Provenance a;
  a.git_revision = "abc";
  a.inputs = {{"learner", "/x/l.yaml", 1}, {"task", "/x/t.yaml", 2}};
  sl::Provenance b = a;
  BOOST_TEST(sl::provenanceDifference(a, b) == "");
  b.inputs[1].fnv1a = 3;
  const std::string d = sl::provenanceDifference(a, b);
  BOOST_TEST(d.find("task input /x/t.yaml: hash 0000000000000002 recorded, 0000000000000003 now") == 0u, d);
  b = a;
  b.git_dirty = true;
  BOOST_TEST(sl::provenanceDifference(a, b).find("git revision: abc recorded, abc (dirty tree) now") == 0u);
  b = a;
  b.inputs.pop_back();
  BOOST_TEST(sl::provenanceDifference(a, b).find("task input /x/t.yaml: recorded") == 0u);
  sl::Provenance old;  // a run from before provenance
  BOOST_TEST(sl::provenanceDifference(old, a).find("(not recorded)") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_task_learner_reads_four_hashed_files) {
  const sl::LearnerConfig c = sl::LearnerConfig::load(sl::defaultLearnerConfigPath());
  const sl::Provenance p = sl::currentProvenance(c);
  BOOST_TEST(p.git_revision == sl::gitRevision());
  BOOST_REQUIRE(p.inputs.size() == 4u);
  const char* roles[] = {"learner", "task", "scene", "urdf"};
  for (std::size_t i = 0; i < 4; ++i) {
    BOOST_TEST(p.inputs[i].role == roles[i]);
    BOOST_TEST(fs::exists(p.inputs[i].path));
    BOOST_TEST(p.inputs[i].fnv1a == sl::fileHash(p.inputs[i].path));
  }
  // FNV-1a 64 of "a" (the published test vector).
  const fs::path f = fs::temp_directory_path() / "skillseq_provenance_a.txt";
  writeFile(f, "a");
  BOOST_TEST(sl::hashHex(sl::fileHash(f.string())) == "af63dc4c8601ec8c");
  BOOST_CHECK_THROW(sl::fileHash("/no/such/file"), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(compare_train_and_aggregate_refuse_stale_or_mixed_runs) {
  const fs::path d = fs::temp_directory_path() / ("skillseq_provenance_test_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  fs::copy_file(fs::path(SKILLSEQ_SOURCE_DIR) / "data/experiments/toy.yaml", d / "toy.yaml");
  writeFile(d / "exp.yaml", "learner: toy.yaml\nsteps: 150\nseeds: [1, 2]\neval: {every: 75, episodes: 5}\n"
                            "methods: [improved, random]\n");
  const std::string out = (d / "out").string();
  const std::string compare = kCli + " compare --config " + (d / "exp.yaml").string() + " --no-plots --out " + out;
  BOOST_REQUIRE_EQUAL(run(compare + " > " + (d / "1.log").string() + " 2>&1"), 0);

  // config.yaml records the revision, the dirty flag and the learner's hash.
  const fs::path run1 = d / "out/runs/improved/seed1";
  const std::string cfg = slurp(run1 / "config.yaml");
  BOOST_TEST(cfg.find("  git_revision: " + sl::gitRevision() + "\n") != std::string::npos, cfg);
  BOOST_TEST(cfg.find("  git_dirty: ") != std::string::npos);
  const std::string learner_hash = sl::hashHex(sl::fileHash((d / "out/configs/improved.yaml").string()));
  BOOST_TEST(cfg.find("fnv1a: \"" + learner_hash + "\"") != std::string::npos, cfg);
  const std::string md = slurp(d / "out/summary.md");
  BOOST_TEST(md.find("Provenance") != std::string::npos);
  BOOST_TEST(md.find(sl::gitRevision()) != std::string::npos);
  BOOST_TEST(md.find("`" + learner_hash + "`") != std::string::npos, md);

  // Same inputs: everything is already done.
  BOOST_REQUIRE_EQUAL(run(compare + " > " + (d / "2.log").string() + " 2>&1"), 0);
  BOOST_TEST(slurp(d / "2.log").find("4 already done") != std::string::npos, slurp(d / "2.log"));

  // The base learner changes: every run is stale; compare refuses, naming the input.
  replaceIn(d / "toy.yaml", "epochs: 20", "epochs: 19");
  BOOST_TEST(run(compare + " > " + (d / "3.log").string() + " 2>&1") == 2);
  const std::string refused = slurp(d / "3.log");
  BOOST_TEST(refused.find("4 run(s) were made with another revision or other inputs") != std::string::npos, refused);
  BOOST_TEST(refused.find("learner input") != std::string::npos, refused);
  BOOST_TEST(refused.find("--rerun-stale") != std::string::npos);
  // --rerun-stale redoes them.
  BOOST_REQUIRE_EQUAL(run(compare + " --rerun-stale > " + (d / "4.log").string() + " 2>&1"), 0);
  BOOST_TEST(slurp(d / "4.log").find("is stale") != std::string::npos);
  BOOST_TEST(slurp(run1 / "config.yaml").find(learner_hash) == std::string::npos);  // the new config's hash

  // aggregate: one run from another revision is refused, unless --allow-mixed.
  replaceIn(run1 / "config.yaml", "  git_revision: " + sl::gitRevision(), "  git_revision: 0123456789abcdef");
  BOOST_TEST(run(kCli + " aggregate --no-plots " + out + " > " + (d / "5.log").string() + " 2>&1") == 2);
  BOOST_TEST(slurp(d / "5.log").find("git revision") != std::string::npos, slurp(d / "5.log"));
  BOOST_TEST(run(kCli + " aggregate --no-plots --allow-mixed " + out + " > " + (d / "6.log").string() + " 2>&1") == 0);
  const std::string mixed = slurp(d / "out/summary.md");
  BOOST_TEST(mixed.find("Mixed runs (--allow-mixed)") != std::string::npos);
  BOOST_TEST(mixed.find("0123456789abcdef") != std::string::npos);

  // train --resume of that run refuses; --rerun-stale starts it over.
  const std::string resume = kCli + " train --resume --quiet --out " + run1.string();
  BOOST_TEST(run(resume + " > " + (d / "7.log").string() + " 2>&1") == 2);
  BOOST_TEST(slurp(d / "7.log").find("is stale: git revision: 0123456789abcdef") != std::string::npos,
             slurp(d / "7.log"));
  BOOST_TEST(run(resume + " --rerun-stale > " + (d / "8.log").string() + " 2>&1") == 0, slurp(d / "8.log"));
  BOOST_TEST(slurp(run1 / "config.yaml").find("0123456789abcdef") == std::string::npos);
  fs::remove_all(d);
}
