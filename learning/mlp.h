// A small multilayer perceptron on Eigen (double): the paper's low-level
// parameter network (§IV-B: hidden layers 32-64-32), with exact backprop.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "world/rng.h"

namespace skillseq::learning {

enum class Activation { kRelu, kTanh };

std::string_view toString(Activation a);                    ///< "relu", "tanh".
Activation activationFromString(std::string_view name);     ///< @throws ConfigError.

/// Fully connected layers, `activation` on the hidden ones, a linear output.
/// All weights and biases live in one flat vector (layer by layer: W
/// column-major, then b), which is what Adam and checkpoints see.
class Mlp {
 public:
  Mlp() = default;
  Mlp(int inputs, std::vector<int> hidden, int outputs, Activation activation);

  /// Glorot-uniform weights (U(±sqrt(6 / (fan_in + fan_out))), the Keras default),
  /// zero biases, drawn from `rng` layer by layer.
  void initialize(Rng& rng);

  int inputs() const { return sizes_.front(); }
  int outputs() const { return sizes_.back(); }
  const std::vector<int>& layerSizes() const { return sizes_; }  ///< inputs, hidden..., outputs.
  Activation activation() const { return activation_; }
  int numLayers() const { return static_cast<int>(sizes_.size()) - 1; }
  Eigen::Index numParameters() const { return params_.size(); }
  Eigen::VectorXd& parameters() { return params_; }
  const Eigen::VectorXd& parameters() const { return params_; }
  /// Offset of layer l's weights in parameters() (its bias follows them).
  Eigen::Index layerOffset(int l) const { return offsets_[static_cast<std::size_t>(l)]; }

  /// One column per sample.
  Eigen::MatrixXd forward(const Eigen::MatrixXd& x) const;
  Eigen::VectorXd forward(const Eigen::VectorXd& x) const;

  /// J = mean over the columns of ||net(x) - y||^2 (the paper's eq. 2 per
  /// sample, averaged); writes dJ/dparameters into `grad`.
  double lossAndGradient(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, Eigen::VectorXd& grad) const;
  double loss(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) const;
  /// Backprop of an arbitrary output gradient: writes into `grad` dL/dparameters
  /// for L = sum_ij output_grad(i, j) * net(x)(i, j) (one column per sample; used
  /// by the PPO baselines, whose loss is not a squared error).
  void backward(const Eigen::MatrixXd& x, const Eigen::MatrixXd& output_grad, Eigen::VectorXd& grad) const;

 private:
  Eigen::Map<const Eigen::MatrixXd> weights(int l) const;
  Eigen::Map<const Eigen::VectorXd> bias(int l) const;
  std::vector<int> sizes_;
  std::vector<Eigen::Index> offsets_;
  Activation activation_{Activation::kRelu};
  Eigen::VectorXd params_;
};

}  // namespace skillseq::learning
