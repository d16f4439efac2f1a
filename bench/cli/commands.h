// Subcommands of the skillseq program, one registration function per file.
#pragma once

namespace CLI {
class App;
}

namespace skillseq::bench {

void addWorldCommands(CLI::App& app);  // scene, sim
void addRecordCommands(CLI::App& app);  // record
void addViewerCommands(CLI::App& app);  // viewer
void addSkillCommands(CLI::App& app);   // oracle, tolerance
void addPlanBenchCommands(CLI::App& app);  // plan-bench
void addLearningCommands(CLI::App& app);  // train, eval, inspect
void addCompareCommands(CLI::App& app);   // compare, sweep, aggregate
void addPerfCommands(CLI::App& app);      // perf
void addClaimsCommands(CLI::App& app);    // claims

}  // namespace skillseq::bench
