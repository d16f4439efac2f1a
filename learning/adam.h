// Adam (Kingma & Ba, "Adam: A Method for Stochastic Optimization", ICLR 2015).
#pragma once

#include <cstdint>

#include <Eigen/Dense>

namespace skillseq::learning {

/// Field names are the keys under `low_level.adam:`.
struct AdamConfig {
  double learning_rate{1e-4};  ///< Step size; in (0, 1] (paper §IV-B: 1e-4).
  double beta1{0.9};           ///< First-moment decay; in [0, 1).
  double beta2{0.999};         ///< Second-moment decay; in [0, 1).
  double epsilon{1e-8};        ///< Denominator guard; > 0.
  void validate() const;       ///< @throws ConfigError naming the field.
};

/// Bias-corrected Adam over a flat parameter vector.
class Adam {
 public:
  Adam() = default;
  Adam(const AdamConfig& config, Eigen::Index size);
  /// m = b1 m + (1-b1) g; v = b2 v + (1-b2) g^2; t += 1;
  /// p -= lr * (m / (1 - b1^t)) / (sqrt(v / (1 - b2^t)) + eps).
  void step(Eigen::VectorXd& params, const Eigen::VectorXd& grad);

  const Eigen::VectorXd& firstMoment() const { return m_; }
  const Eigen::VectorXd& secondMoment() const { return v_; }
  std::uint64_t steps() const { return t_; }
  /// Restores a checkpoint (sizes must match).
  void restore(const Eigen::VectorXd& m, const Eigen::VectorXd& v, std::uint64_t t);

 private:
  AdamConfig config_;
  Eigen::VectorXd m_, v_;
  std::uint64_t t_{0};
};

}  // namespace skillseq::learning
