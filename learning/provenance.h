// Provenance of a training run: the git revision the binary was built from,
// whether the tree was dirty, and an FNV-1a content hash of every input file
// the run reads (learner config, task, scene, URDF). Recorded in RUN/config.yaml;
// `train --resume`, `compare` and `aggregate` refuse runs whose provenance
// differs from what they would run now (or from each other).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learning/learner_config.h"

namespace skillseq {
class ConfigMap;
}

namespace skillseq::learning {

struct InputFile {
  std::string role;         ///< "learner", "task", "scene" or "urdf".
  std::string path;         ///< As read (absolute where the config resolved it).
  std::uint64_t fnv1a{0};   ///< FNV-1a 64 of the file's bytes.
};

struct Provenance {
  std::string git_revision;  ///< "" if not recorded (runs from before provenance).
  bool git_dirty{false};     ///< The build's tree had uncommitted changes to tracked files.
  std::vector<InputFile> inputs;  ///< In role order learner, task, scene, urdf (those that apply).
};

/// FNV-1a 64 of a file's bytes. @throws Error if it cannot be read.
std::uint64_t fileHash(const std::string& path);
/// 16 lower-case hex digits.
std::string hashHex(std::uint64_t h);

/// This binary's revision and the hashes of the files `config` reads now:
/// config.source (if set), and for environment.kind "task" the task file, its
/// scene and the scene's URDF. @throws Error/ConfigError if one cannot be read.
Provenance currentProvenance(const LearnerConfig& config);

/// The lines of config.yaml's `run:` section after git_revision (two-space indent).
std::string provenanceYaml(const Provenance& p);
/// Reads git_revision, git_dirty and inputs from a config.yaml `run:` section.
Provenance readProvenance(ConfigMap& run);

/// "" if `recorded` and `now` agree, else what differs, e.g. "task input
/// /x/task.yaml: hash 0123... recorded, 4567... now". Compares the revision,
/// the dirty flag, and every role in either.
std::string provenanceDifference(const Provenance& recorded, const Provenance& now);

}  // namespace skillseq::learning
