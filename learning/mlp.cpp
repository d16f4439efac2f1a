#include "learning/mlp.h"

#include <cmath>

#include "world/error.h"

namespace skillseq::learning {

std::string_view toString(Activation a) { return a == Activation::kRelu ? "relu" : "tanh"; }

Activation activationFromString(std::string_view name) {
  if (name == "relu") return Activation::kRelu;
  if (name == "tanh") return Activation::kTanh;
  throw ConfigError("unknown activation '" + std::string(name) + "'; known: relu, tanh");
}

Mlp::Mlp(int inputs, std::vector<int> hidden, int outputs, Activation activation) : activation_(activation) {
  SKILLSEQ_DEMAND(inputs > 0 && outputs > 0);
  sizes_.push_back(inputs);
  for (int h : hidden) {
    SKILLSEQ_DEMAND(h > 0);
    sizes_.push_back(h);
  }
  sizes_.push_back(outputs);
  Eigen::Index n = 0;
  for (int l = 0; l < numLayers(); ++l) {
    offsets_.push_back(n);
    n += static_cast<Eigen::Index>(sizes_[l + 1]) * (sizes_[l] + 1);
  }
  params_ = Eigen::VectorXd::Zero(n);
}

Eigen::Map<const Eigen::MatrixXd> Mlp::weights(int l) const {
  return {params_.data() + offsets_[static_cast<std::size_t>(l)], sizes_[l + 1], sizes_[l]};
}

Eigen::Map<const Eigen::VectorXd> Mlp::bias(int l) const {
  return {params_.data() + offsets_[static_cast<std::size_t>(l)] + static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l],
          sizes_[l + 1]};
}

void Mlp::initialize(Rng& rng) {
  params_.setZero();
  for (int l = 0; l < numLayers(); ++l) {
    const double limit = std::sqrt(6.0 / (sizes_[l] + sizes_[l + 1]));
    const Eigen::Index off = offsets_[static_cast<std::size_t>(l)];
    const Eigen::Index count = static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l];
    for (Eigen::Index i = 0; i < count; ++i) params_[off + i] = rng.uniform(-limit, limit);
  }
}

namespace {

void activate(Activation a, Eigen::MatrixXd& z) {
  if (a == Activation::kRelu) z = z.cwiseMax(0.0);
  else z = z.array().tanh().matrix();
}

/// f'(z) given a = f(z).
Eigen::MatrixXd derivative(Activation a, const Eigen::MatrixXd& act) {
  if (a == Activation::kRelu) return (act.array() > 0.0).cast<double>().matrix();
  return (1.0 - act.array().square()).matrix();
}

}  // namespace

Eigen::MatrixXd Mlp::forward(const Eigen::MatrixXd& x) const {
  SKILLSEQ_DEMAND(x.rows() == inputs());
  Eigen::MatrixXd a = x;
  for (int l = 0; l < numLayers(); ++l) {
    Eigen::MatrixXd z = weights(l) * a;
    z.colwise() += bias(l);
    if (l + 1 < numLayers()) activate(activation_, z);
    a = std::move(z);
  }
  return a;
}

Eigen::VectorXd Mlp::forward(const Eigen::VectorXd& x) const {
  return forward(Eigen::MatrixXd(x)).col(0);
}

double Mlp::loss(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) const {
  return (forward(x) - y).squaredNorm() / static_cast<double>(x.cols());
}

double Mlp::lossAndGradient(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, Eigen::VectorXd& grad) const {
  SKILLSEQ_DEMAND(x.rows() == inputs() && y.rows() == outputs() && x.cols() == y.cols() && x.cols() > 0);
  const double n = static_cast<double>(x.cols());
  std::vector<Eigen::MatrixXd> acts;  // acts[l] = input of layer l
  acts.reserve(static_cast<std::size_t>(numLayers()) + 1);
  acts.push_back(x);
  for (int l = 0; l < numLayers(); ++l) {
    Eigen::MatrixXd z = weights(l) * acts.back();
    z.colwise() += bias(l);
    if (l + 1 < numLayers()) activate(activation_, z);
    acts.push_back(std::move(z));
  }
  const Eigen::MatrixXd err = acts.back() - y;
  const double j = err.squaredNorm() / n;

  grad.setZero(params_.size());
  Eigen::MatrixXd delta = (2.0 / n) * err;  // dJ/dz of the output layer
  for (int l = numLayers() - 1; l >= 0; --l) {
    const Eigen::Index off = offsets_[static_cast<std::size_t>(l)];
    Eigen::Map<Eigen::MatrixXd> gw(grad.data() + off, sizes_[l + 1], sizes_[l]);
    Eigen::Map<Eigen::VectorXd> gb(grad.data() + off + static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l],
                                   sizes_[l + 1]);
    const Eigen::MatrixXd& input = acts[static_cast<std::size_t>(l)];
    gw.noalias() = delta * input.transpose();
    gb = delta.rowwise().sum();
    if (l > 0) delta = (weights(l).transpose() * delta).cwiseProduct(derivative(activation_, input));
  }
  return j;
}

void Mlp::backward(const Eigen::MatrixXd& x, const Eigen::MatrixXd& output_grad, Eigen::VectorXd& grad) const {
  SKILLSEQ_DEMAND(x.rows() == inputs() && output_grad.rows() == outputs() && x.cols() == output_grad.cols());
  std::vector<Eigen::MatrixXd> acts;  // acts[l] = input of layer l
  acts.reserve(static_cast<std::size_t>(numLayers()));
  acts.push_back(x);
  for (int l = 0; l + 1 < numLayers(); ++l) {
    Eigen::MatrixXd z = weights(l) * acts.back();
    z.colwise() += bias(l);
    activate(activation_, z);
    acts.push_back(std::move(z));
  }
  grad.setZero(params_.size());
  Eigen::MatrixXd delta = output_grad;  // dL/dz of the output layer (linear)
  for (int l = numLayers() - 1; l >= 0; --l) {
    const Eigen::Index off = offsets_[static_cast<std::size_t>(l)];
    Eigen::Map<Eigen::MatrixXd> gw(grad.data() + off, sizes_[l + 1], sizes_[l]);
    Eigen::Map<Eigen::VectorXd> gb(grad.data() + off + static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l],
                                   sizes_[l + 1]);
    const Eigen::MatrixXd& input = acts[static_cast<std::size_t>(l)];
    gw.noalias() = delta * input.transpose();
    gb = delta.rowwise().sum();
    if (l > 0) delta = (weights(l).transpose() * delta).cwiseProduct(derivative(activation_, input));
  }
}

}  // namespace skillseq::learning
