// Helpers shared by the test executables (header-only; each test is its own program).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace skillseq::test {

/// Zero-configuration joint origins of the right arm, torso frame, from
/// shared/facts/baxter.md §1 "Zero-configuration geometry" (rounded to 10 µm).
inline const std::vector<std::pair<std::string, Eigen::Vector3d>>& zeroConfigurationOrigins() {
  static const std::vector<std::pair<std::string, Eigen::Vector3d>> rows = {
      {"right_upper_shoulder", {0.06403, -0.25903, 0.12963}},
      {"right_lower_shoulder", {0.11282, -0.30782, 0.39998}},
      {"right_upper_elbow", {0.18494, -0.37994, 0.39998}},
      {"right_lower_elbow", {0.37050, -0.56550, 0.33098}},
      {"right_upper_forearm", {0.44375, -0.63875, 0.33098}},
      {"right_lower_forearm", {0.63516, -0.83017, 0.32098}},
      {"right_wrist", {0.71717, -0.91217, 0.32098}},
      {"right_hand", {0.79746, -0.99246, 0.32098}},
      {"right_gripper_base", {0.81514, -1.01014, 0.32098}},
      {"right_gripper", {0.88231, -1.07732, 0.32098}},
  };
  return rows;
}

/// The whole file as bytes.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Writes `text` to `p`, creating its parent directories.
inline void writeText(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// A path under $TMP/<suite>/ that does not exist yet (its parent does).
inline std::filesystem::path freshDir(const std::string& suite, const std::string& name) {
  // Per process: two checkouts' test runs on one machine must not share directories.
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (suite + "." + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d.parent_path());
  return d;
}

}  // namespace skillseq::test
