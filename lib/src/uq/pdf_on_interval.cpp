#include <algorithm>
#include <cmath>
#include <utility>

#include "acda/error.hpp"
#include "acda/require.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/gauss_rule.hpp"

namespace acda::uq {

PdfOnInterval::PdfOnInterval(PdfFunction pdf, double lower, double upper, std::string name,
                             StieltjesOptions stieltjes)
    : pdf_(std::move(pdf)), lower_(lower), upper_(upper), name_(std::move(name)), stieltjes_(stieltjes) {
  measure_ = discretise_pdf(pdf_, lower_, upper_, stieltjes_);
  mass_ = measure_.weights.sum();
  measure_.weights /= mass_;
  const RecurrenceCoefficients first = recurrence(2);  // alpha_0 is the mean, beta_1 the variance
  mean_ = first.alpha[0];
  variance_ = first.beta[1];
  const Eigen::Index panels = measure_.panel_edges.size() - 1, q = stieltjes_.nodes_per_panel;
  panel_rule_ = golub_welsch(legendre_recurrence(stieltjes_.nodes_per_panel));
  panel_cdf_ = Eigen::VectorXd::Zero(panels + 1);
  for (Eigen::Index p = 0; p < panels; ++p)
    panel_cdf_[p + 1] = panel_cdf_[p] + measure_.weights.segment(p * q, q).sum();
}

std::string PdfOnInterval::describe() const {
  return name_ + " on [" + to_text(lower_) + ", " + to_text(upper_) + "]";
}

double PdfOnInterval::pdf(double x) const {
  return (x < lower_ || x > upper_) ? 0.0 : pdf_(x) / mass_;
}

double PdfOnInterval::quantile(double probability) const {
  if (!(probability > 0.0 && probability < 1.0))
    throw InvalidArgument("probability", to_text(probability), "must be in (0, 1)");
  const Eigen::Index panels = panel_cdf_.size() - 1;
  const double* begin = panel_cdf_.data();
  const Eigen::Index p = std::clamp<Eigen::Index>(
      std::upper_bound(begin, begin + panels + 1, probability) - begin - 1, 0, panels - 1);
  double a = measure_.panel_edges[p], b = measure_.panel_edges[p + 1];
  // Cdf inside the panel by a Gauss-Legendre rule on [panel start, x]; bisection safeguards Newton.
  const GaussRule& rule = panel_rule_;
  const double start = a;
  auto cdf = [&](double x) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < rule.size(); ++i)
      sum += rule.weights[i] * pdf(0.5 * (start + x) + 0.5 * (x - start) * rule.nodes[i]);
    return panel_cdf_[p] + (x - start) * sum;
  };
  double x = 0.5 * (a + b);
  for (int iteration = 0; iteration < 100 && b - a > 1e-15 * (std::abs(a) + std::abs(b)); ++iteration) {
    const double residual = cdf(x) - probability;
    if (residual == 0.0)
      break;
    (residual > 0.0 ? b : a) = x;
    const double density = pdf(x);
    const double newton = density > 0.0 ? x - residual / density : x;
    x = (newton > a && newton < b) ? newton : 0.5 * (a + b);
  }
  return x;
}

RecurrenceCoefficients PdfOnInterval::recurrence(int count, StieltjesSummary& summary) const {
  return discretised_stieltjes(pdf_, lower_, upper_, count, stieltjes_, &summary);
}

RecurrenceCoefficients PdfOnInterval::recurrence(int count) const {
  StieltjesSummary ignored;
  return recurrence(count, ignored);
}

}  // namespace acda::uq
