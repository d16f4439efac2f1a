// skillseq: the testbed's command-line program.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "bench/cli/commands.h"
#include "learning/run_lock.h"
#include "world/error.h"

int main(int argc, char** argv) {
  CLI::App app{"skillseq: a testbed for skill-sequence-dependent policies (Baxter, ODE, OMPL)"};
  app.require_subcommand(1);
  skillseq::bench::addWorldCommands(app);
  skillseq::bench::addRecordCommands(app);
  skillseq::bench::addViewerCommands(app);
  skillseq::bench::addSkillCommands(app);
  skillseq::bench::addPlanBenchCommands(app);
  skillseq::bench::addLearningCommands(app);
  skillseq::bench::addCompareCommands(app);
  skillseq::bench::addPerfCommands(app);
  skillseq::bench::addClaimsCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const skillseq::learning::RunTakenError& e) {
    // Not a failure: the run is in other hands (compare and sweep job lines skip it).
    std::fprintf(stderr, "skillseq: skipped: %s (--wait to wait for it)\n", e.what());
    return skillseq::learning::kRunTakenExitCode;
  } catch (const skillseq::Error& e) {
    std::fprintf(stderr, "skillseq: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skillseq: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
