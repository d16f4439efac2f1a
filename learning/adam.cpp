#include "learning/adam.h"

#include <cmath>

#include "world/error.h"

namespace skillseq::learning {

void AdamConfig::validate() const {
  requireThat(learning_rate > 0.0 && learning_rate <= 1.0, "low_level.adam.learning_rate", learning_rate,
              "must be in (0, 1]");
  requireThat(beta1 >= 0.0 && beta1 < 1.0, "low_level.adam.beta1", beta1, "must be in [0, 1)");
  requireThat(beta2 >= 0.0 && beta2 < 1.0, "low_level.adam.beta2", beta2, "must be in [0, 1)");
  requireThat(epsilon > 0.0, "low_level.adam.epsilon", epsilon, "must be > 0");
}

Adam::Adam(const AdamConfig& config, Eigen::Index size)
    : config_(config), m_(Eigen::VectorXd::Zero(size)), v_(Eigen::VectorXd::Zero(size)) {}

void Adam::step(Eigen::VectorXd& params, const Eigen::VectorXd& grad) {
  SKILLSEQ_DEMAND(params.size() == m_.size() && grad.size() == m_.size());
  ++t_;
  const double b1 = config_.beta1, b2 = config_.beta2;
  m_ = b1 * m_ + (1.0 - b1) * grad;
  v_ = b2 * v_ + (1.0 - b2) * grad.cwiseProduct(grad);
  const double c1 = 1.0 - std::pow(b1, static_cast<double>(t_));
  const double c2 = 1.0 - std::pow(b2, static_cast<double>(t_));
  params.array() -= config_.learning_rate * (m_.array() / c1) / ((v_.array() / c2).sqrt() + config_.epsilon);
}

void Adam::restore(const Eigen::VectorXd& m, const Eigen::VectorXd& v, std::uint64_t t) {
  SKILLSEQ_DEMAND(m.size() == m_.size() && v.size() == v_.size());
  m_ = m;
  v_ = v;
  t_ = t;
}

}  // namespace skillseq::learning
