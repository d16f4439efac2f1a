// Config-file planner names -> OMPL planner factories whose own RNGs are seeded.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>


#include "planning/planner_config.h"

// Declared, not included: OMPL's headers stay inside planning/ (these are the
// classes behind ompl::base::PlannerPtr and SpaceInformationPtr).
namespace ompl::base {
class Planner;
class SpaceInformation;
}  // namespace ompl::base

namespace skillseq::planning {

/// Maps config-file names to OMPL planner factories. An explicit object, not a
/// singleton: main() and test fixtures build one and pass it on.
class PlannerRegistry {
 public:
  /// Builds a planner on `si` whose internal random streams are seeded from
  /// `seed` (the planner's `rng_` and any other RNG it owns). Samplers come from
  /// `si` and are seeded by whoever built it (planning::makeSetup).
  using Factory =
      std::function<std::shared_ptr<ompl::base::Planner>(const std::shared_ptr<ompl::base::SpaceInformation>& si,
                                                         std::uint64_t seed)>;

  struct Entry {
    Factory factory;
    /// Asymptotically (near-)optimal: would keep improving until the budget
    /// runs out unless PlannerConfig::stop_on_first_solution stops it.
    bool optimizing{false};
    std::string note;  ///< How it terminates / what was changed, for --help and docs.
  };

  /// @throws skillseq::Error if `name` is taken or the factory is empty.
  void add(const std::string& name, Factory factory, bool optimizing = false, std::string note = {});

  /// Builds config.planner, applies range, goal_bias (where the planner has
  /// them) and config.params through OMPL's ParamSet. Routes OMPL's log away
  /// from stdout if nobody chose a handler yet (see silenceOmplLogs()).
  /// @throws skillseq::ConfigError "unknown planner 'X'; known: A, B, ..." or
  ///   "planner 'X' has no parameter 'p'; known: ..." or a bad parameter value.
  std::shared_ptr<ompl::base::Planner> make(const std::shared_ptr<ompl::base::SpaceInformation>& si,
                                            const PlannerConfig& config, std::uint64_t seed) const;

  std::vector<std::string> names() const;  ///< Sorted; used by --help and tests.
  bool contains(const std::string& name) const;
  /// @throws skillseq::ConfigError for an unknown name (same message as make()).
  const Entry& entry(const std::string& name) const;

  /// Names of the ParamSet parameters of planner `name` (sorted), found by
  /// building it on a throwaway 7-D space. @throws like entry().
  std::vector<std::string> paramNames(const std::string& name) const;

 private:
  std::map<std::string, Entry> entries_;  // ordered: stable listings and errors
};

/// Registers every OMPL 1.5 geometric planner that plans deterministically on a
/// 7-D joint space under a check budget (see planner_registry.cpp for the list
/// and for the planners left out and why).
void addDefaultPlanners(PlannerRegistry& registry);

/// A new registry holding the default planners (not a shared instance).
PlannerRegistry defaultPlannerRegistry();

}  // namespace skillseq::planning
