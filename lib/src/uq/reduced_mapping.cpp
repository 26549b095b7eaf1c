#include <string>
#include <utility>

#include "acda/error.hpp"
#include "acda/uq/mpcm.hpp"

namespace acda::uq {

namespace {
/// Phi_k at grid point j for all k, j: products of the 1-D orthonormal polynomials at the 1-D nodes.
Eigen::MatrixXd basis_at_grid(const TensorGaussGrid& grid) {
  std::vector<Eigen::MatrixXd> tables;  // tables[i](degree, node) = p_degree(node) of input i
  for (size_t i = 0; i < grid.sizes().size(); ++i) {
    const int n = grid.sizes()[i];
    Eigen::MatrixXd table(n, n);
    for (int node = 0; node < n; ++node)
      table.col(node) = orthonormal_polynomials(grid.recurrences()[i], grid.rules()[i].nodes[node], n);
    tables.push_back(std::move(table));
  }
  const Eigen::Index count = grid.points().size();
  Eigen::MatrixXd basis = Eigen::MatrixXd::Ones(count, count);  // basis(k, j)
  for (Eigen::Index j = 0; j < count; ++j) {
    const std::vector<int> node = grid.multi_index(j);
    for (Eigen::Index k = 0; k < count; ++k) {
      const std::vector<int> degree = grid.multi_index(k);
      for (size_t i = 0; i < node.size(); ++i)
        basis(k, j) *= tables[i](degree[i], node[i]);
    }
  }
  return basis;
}
}  // namespace

ReducedMapping::ReducedMapping(const TensorGaussGrid& grid, Eigen::MatrixXd values)
    : sizes_(grid.sizes()), recurrences_(grid.recurrences()) {
  const WeightedPoints& set = grid.points();
  if (values.cols() != set.size())
    throw InvalidArgument("reduced_mapping.values.cols", std::to_string(values.cols()),
                          "must equal the grid size " + std::to_string(set.size()));
  // Omega_k = sum_j W_j G(x_j) Phi_k(x_j): exact projection, since the Gauss rule integrates
  // Phi_k Phi_l (degree <= 2 n_i - 2 per input) exactly, so the Phi_k are orthonormal on the grid.
  coefficients_ = values * set.weights.asDiagonal() * basis_at_grid(grid).transpose();
}

Eigen::VectorXd ReducedMapping::evaluate(const Eigen::Ref<const Eigen::VectorXd>& point) const {
  if (point.size() != static_cast<Eigen::Index>(sizes_.size()))
    throw InvalidArgument("reduced_mapping.point.size", std::to_string(point.size()),
                          "must equal the number of inputs " + std::to_string(sizes_.size()));
  std::vector<Eigen::VectorXd> polynomials;
  for (size_t i = 0; i < sizes_.size(); ++i)
    polynomials.push_back(
        orthonormal_polynomials(recurrences_[i], point[static_cast<Eigen::Index>(i)], sizes_[i]));
  Eigen::VectorXd value = Eigen::VectorXd::Zero(coefficients_.rows());
  for (Eigen::Index k = 0; k < coefficients_.cols(); ++k) {
    double basis = 1.0;
    Eigen::Index rest = k;
    for (size_t i = 0; i < sizes_.size(); ++i) {
      basis *= polynomials[i][rest % sizes_[i]];
      rest /= sizes_[i];
    }
    value += basis * coefficients_.col(k);
  }
  return value;
}

Eigen::VectorXd ReducedMapping::variance() const {
  return coefficients_.rightCols(coefficients_.cols() - 1).rowwise().squaredNorm();
}

}  // namespace acda::uq
