#pragma once
// MPCM (Lemma 1, eqs. 16-19; papers/liu2020/README.md "MPCM"): per input the n_i roots of its degree-n_i
// orthonormal polynomial, on their tensor grid, weighted by the products of the Christoffel (Gauss) weights.
// The mean is exact when G has degree <= 2 n_i - 1 in input i. The reduced mapping G' (eq. 17) interpolates
// G on that grid in the tensor basis of degree < n_i per input: a surrogate with the same mean.
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "acda/uq/expectation.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::uq {

/// The options of MPCM (MpcmBackend): the Gauss rule of each input.
struct MpcmOptions {
  std::vector<int> points_per_input;  ///< n_i, each in [1, kMaxRulePoints]; empty: default_points for all
  int default_points = 5;             ///< [1, kMaxRulePoints]
  /// Throws acda::InvalidArgument naming the field; `dimension` is the joint's number of inputs.
  void validate(Eigen::Index dimension) const;
  std::vector<int> sizes(Eigen::Index dimension) const;  ///< n_i for every input
};

/// The 1-D Gauss rules of every marginal (n_i points for input i).
std::vector<GaussRule> marginal_rules(const JointDistribution& joint,
                                      const std::vector<int>& points_per_input);

/// The tensor product of 1-D rules; input 0 varies fastest along the columns.
WeightedPoints tensor_product(const std::vector<GaussRule>& rules);

/// The MPCM collocation grid with what the surrogate needs: the recurrences and rules of every input.
class TensorGaussGrid {
 public:
  /// The grid of `joint`'s inputs with the sizes of `options` (validated for its dimension).
  TensorGaussGrid(const JointDistribution& joint, const MpcmOptions& options);
  /// n_i of each input.
  const std::vector<int>& sizes() const { return sizes_; }
  /// The recurrence of each input's orthonormal polynomials.
  const std::vector<RecurrenceCoefficients>& recurrences() const { return recurrences_; }
  /// The Gauss rule of each input.
  const std::vector<GaussRule>& rules() const { return rules_; }
  /// The tensor grid: prod n_i points with the products of the rules' weights.
  const WeightedPoints& points() const { return points_; }
  /// The multi-index (one entry per input) of grid point or basis function `index`.
  std::vector<int> multi_index(Eigen::Index index) const;

 private:
  std::vector<int> sizes_;
  std::vector<RecurrenceCoefficients> recurrences_;
  std::vector<GaussRule> rules_;
  WeightedPoints points_;
};

/// MPCM (the paper's multivariate probabilistic collocation): the tensor grid of Gauss rules.
class MpcmBackend final : public PointSetBackend {
 public:
  /// Throws acda::InvalidArgument unless default_points is in [1, kMaxRulePoints] (the sizes per input are
  /// checked against the joint's dimension when the set is generated).
  explicit MpcmBackend(MpcmOptions options = {});
  std::string name() const override;

 protected:
  WeightedPoints build(const JointDistribution& joint, std::string& details) const override;

 private:
  MpcmOptions options_;
};

/// G' of eq. (17) in the orthonormal tensor basis Phi_k(a) = prod_i p_{k_i}(a_i), k_i < n_i. Its
/// coefficients are the discrete projections Omega_k = sum_j W_j G(x_j) Phi_k(x_j) (papers/liu2020/README.md:
/// L^T diag(.) y), so G' interpolates G at the grid, E[G'] = Omega_0 and Var[G'] = sum_{k>0} Omega_k^2.
class ReducedMapping {
 public:
  /// `values`: outputs x grid size, column j = G at grid point j.
  ReducedMapping(const TensorGaussGrid& grid, Eigen::MatrixXd values);

  /// outputs x basis size; column k belongs to grid.multi_index(k).
  const Eigen::MatrixXd& coefficients() const { return coefficients_; }
  /// G'(point), one entry per output; `point` has one entry per input.
  Eigen::VectorXd evaluate(const Eigen::Ref<const Eigen::VectorXd>& point) const;
  /// E[G'] = Omega_0.
  Eigen::VectorXd mean() const { return coefficients_.col(0); }
  /// Var[G'] = sum_{k>0} Omega_k^2.
  Eigen::VectorXd variance() const;

 private:
  std::vector<int> sizes_;
  std::vector<RecurrenceCoefficients> recurrences_;
  Eigen::MatrixXd coefficients_;
};

/// Evaluates g (double or Eigen vector valued, per point or a batch mapping, as in expectation.hpp) on the
/// grid and fits G'.
template <class Function>
ReducedMapping fit_reduced_mapping(const Function& g, const TensorGaussGrid& grid) {
  using Value = detail::ValueOf<Function>;
  const WeightedPoints& set = grid.points();
  if constexpr (BatchMapping<Function>) {
    detail::BatchValuesMatrix<Value> values;
    detail::evaluate_batch(g, set.points, values);
    return ReducedMapping(grid, Eigen::MatrixXd(values));
  } else {
    Eigen::MatrixXd values;
    for (Eigen::Index j = 0; j < set.size(); ++j) {
      const Value y = g(set.points.col(j));
      if constexpr (std::is_arithmetic_v<Value>) {
        if (j == 0)
          values.resize(1, set.size());
        values(0, j) = y;
      } else {
        if (j == 0)
          values.resize(y.size(), set.size());
        values.col(j) = y;
      }
    }
    return ReducedMapping(grid, std::move(values));
  }
}

}  // namespace acda::uq
