// Settings for one joint-space planning query (OMPL planner, budget, simplification).
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace skillseq {
class ConfigMap;
}

namespace skillseq::planning {

/// Settings for one planning query. Field names are the config-file keys.
/// Budgets are counts (deterministic); `time_limit` is the only wall-clock
/// stop and is off unless a user asks for it.
struct PlannerConfig {
  std::string planner{"RRTConnect"};  ///< Key in PlannerRegistry (OMPL class name).
  double range{0.0};                  ///< Max extension per step [rad]; 0 = OMPL's default; >= 0.
  double goal_bias{0.05};             ///< Goal-sampling probability, for planners that have one; in [0, 1].
  std::uint64_t max_checks{5000};     ///< State-validity checks the planner may spend; > 0.
  std::uint64_t max_iterations{0};    ///< Termination-condition evaluations (~planner iterations); 0 = no limit.
  double time_limit{0.0};             ///< Wall-clock limit [s]; 0 = none. Makes results timing-dependent.
  double check_resolution{0.005};     ///< Motion-check step as a fraction of the space's extent; in (0, 1].
  bool simplify{true};                ///< Shortcut the solution (seeded PathSimplifier).
  /// Validity checks simplification may spend (OMPL's simplify() under a
  /// check-count termination condition, deterministic); 0 = simplifyMax, no limit.
  std::uint64_t simplify_max_checks{300};
  bool try_direct{true};              ///< Return the straight joint-space line when it is valid.
  bool stop_on_first_solution{true};  ///< Optimizing planners return their first exact solution.
  /// OMPL planner parameters (ParamSet names, e.g. "intermediate_states": "1"),
  /// applied after `range` and `goal_bias`. Unknown names fail in PlannerRegistry::make.
  std::map<std::string, std::string> params;

  /// Throws skillseq::ConfigError naming the first bad field and its value.
  void validate() const;

  /// Reads a config section (keys as the field names; `params` is a mapping of
  /// parameter names to scalars, or a string "name=value, name=value") and validates it.
  /// A mapping's keys are matched against the parameters of the default planners;
  /// other keys stay unread, so `finish()` reports them.
  /// @throws skillseq::ConfigError with file:line.
  static PlannerConfig read(ConfigMap& map, const PlannerConfig& defaults);
  static PlannerConfig read(ConfigMap& map);  ///< Over the built-in defaults.
};

}  // namespace skillseq::planning
