// A classification head over a grid of cells covering a skill's box: where the
// successes of a skill form several clusters (a second block's put beside the
// first, left or right), a regression onto their mean aims between them; the
// most probable cell is one of them.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "learning/mlp.h"

namespace skillseq::learning {

/// Cell k = row * cells + column of a cells x cells grid over [-1, 1]^2 (the
/// box in network units): column from u, row from v; u = 1 or v = 1 fall in
/// the last column or row, values outside [-1, 1] in the nearest cell.
int gridCell(double u, double v, int cells);
/// The centre of cell k in network units.
Eigen::Vector2d gridCentre(int k, int cells);
/// The cell with the largest logit (the first one on a tie).
int mostProbableCell(const Eigen::VectorXd& logits);

/// J = mean over the columns of x of -log softmax(net(x))[label] (net's
/// outputs are the cells' logits); writes dJ/dparameters into `grad`.
double gridLossAndGradient(const Mlp& net, const Eigen::MatrixXd& x, const std::vector<int>& labels,
                           Eigen::VectorXd& grad);
/// J alone (finite-difference checks).
double gridLoss(const Mlp& net, const Eigen::MatrixXd& x, const std::vector<int>& labels);

}  // namespace skillseq::learning
