#include "learning/grid_head.h"

#include <algorithm>
#include <cmath>

#include "world/error.h"

namespace skillseq::learning {
namespace {

int axisCell(double u, int cells) {
  const int c = static_cast<int>(std::floor(0.5 * (u + 1.0) * cells));
  return std::clamp(c, 0, cells - 1);
}

// Column-wise log-softmax, shifted by each column's max so exp cannot overflow.
Eigen::MatrixXd logSoftmax(const Eigen::MatrixXd& logits) {
  Eigen::MatrixXd out(logits.rows(), logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const double m = logits.col(j).maxCoeff();
    const double lse = m + std::log((logits.col(j).array() - m).exp().sum());
    out.col(j) = logits.col(j).array() - lse;
  }
  return out;
}

double meanNegLog(const Eigen::MatrixXd& logp, const std::vector<int>& labels) {
  double sum = 0.0;
  for (std::size_t j = 0; j < labels.size(); ++j) sum -= logp(labels[j], static_cast<Eigen::Index>(j));
  return sum / static_cast<double>(labels.size());
}

void checkLabels(const Mlp& net, const Eigen::MatrixXd& x, const std::vector<int>& labels) {
  SKILLSEQ_DEMAND(static_cast<Eigen::Index>(labels.size()) == x.cols() && !labels.empty());
  for (int k : labels) SKILLSEQ_DEMAND(k >= 0 && k < net.outputs());
}

}  // namespace

int gridCell(double u, double v, int cells) {
  SKILLSEQ_DEMAND(cells >= 1);
  return axisCell(v, cells) * cells + axisCell(u, cells);
}

Eigen::Vector2d gridCentre(int k, int cells) {
  SKILLSEQ_DEMAND(cells >= 1 && k >= 0 && k < cells * cells);
  const auto centre = [cells](int c) { return -1.0 + (2.0 * c + 1.0) / cells; };
  return {centre(k % cells), centre(k / cells)};
}

int mostProbableCell(const Eigen::VectorXd& logits) {
  SKILLSEQ_DEMAND(logits.size() > 0);
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < logits.size(); ++i)
    if (logits[i] > logits[best]) best = i;
  return static_cast<int>(best);
}

double gridLossAndGradient(const Mlp& net, const Eigen::MatrixXd& x, const std::vector<int>& labels,
                           Eigen::VectorXd& grad) {
  checkLabels(net, x, labels);
  const Eigen::MatrixXd logp = logSoftmax(net.forward(x));
  // dJ/dlogits = (softmax - onehot(label)) / n per column.
  Eigen::MatrixXd g = logp.array().exp();
  for (std::size_t j = 0; j < labels.size(); ++j) g(labels[j], static_cast<Eigen::Index>(j)) -= 1.0;
  g /= static_cast<double>(labels.size());
  net.backward(x, g, grad);
  return meanNegLog(logp, labels);
}

double gridLoss(const Mlp& net, const Eigen::MatrixXd& x, const std::vector<int>& labels) {
  checkLabels(net, x, labels);
  return meanNegLog(logSoftmax(net.forward(x)), labels);
}

}  // namespace skillseq::learning
