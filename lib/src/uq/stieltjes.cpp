#include "acda/uq/stieltjes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "acda/error.hpp"
#include "acda/require.hpp"
#include "acda/uq/gauss_rule.hpp"

namespace acda::uq {

void StieltjesOptions::validate(const std::string& prefix) const {
  auto require_int = [&](const char* name, int value, int lo, int hi) {
    if (value < lo || value > hi)
      throw InvalidArgument(prefix + name, std::to_string(value),
                            "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  require_int("initial_panels", initial_panels, 1, 1 << 16);
  require_int("nodes_per_panel", nodes_per_panel, 2, 64);
  if (!(tolerance > 0.0 && tolerance <= 1e-2))
    throw InvalidArgument(prefix + "tolerance", to_text(tolerance), "must be in (0, 0.01]");
  require_int("max_refinements", max_refinements, 0, 16);
  require_int("max_panels", max_panels, initial_panels, 1 << 20);
  require_int("max_nodes", max_nodes, 1 << 14, 1 << 28);
}

std::string StieltjesSummary::report() const {
  std::ostringstream out;
  out << "discretised Stieltjes: " << discretisation_nodes << " nodes after " << refinements
      << " refinements, last relative change " << last_change
      << (converged ? ", converged" : ", NOT converged") << (stagnated ? " (rounding floor)" : "")
      << (capped ? " (node cap)" : "");
  return out.str();
}

namespace {

struct Panel {
  double lower, upper, mass;
};

/// Evaluates the pdf at the rule's nodes mapped to [lower, upper], checking every value.
class PanelIntegrator {
 public:
  PanelIntegrator(const PdfFunction& pdf, int nodes_per_panel)
      : pdf_(pdf), reference_(golub_welsch(legendre_recurrence(nodes_per_panel))) {}

  double mass(double lower, double upper) const {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < reference_.size(); ++i)
      sum += reference_.weights[i] * value(node(lower, upper, i));
    return (upper - lower) * sum;
  }
  double node(double lower, double upper, Eigen::Index i) const {
    return 0.5 * (lower + upper) + 0.5 * (upper - lower) * reference_.nodes[i];
  }
  double value(double x) const {
    const double p = pdf_(x);
    if (!std::isfinite(p) || p < 0.0)
      throw InvalidArgument("pdf(" + to_text(x) + ")", to_text(p), "must be finite and >= 0");
    return p;
  }
  const GaussRule& reference() const { return reference_; }

 private:
  const PdfFunction& pdf_;
  GaussRule reference_;
};

DiscreteMeasure measure_on_panels(const PanelIntegrator& integrator, const std::vector<double>& edges) {
  const Eigen::Index q = integrator.reference().size();
  const Eigen::Index panels = static_cast<Eigen::Index>(edges.size()) - 1;
  DiscreteMeasure m{Eigen::VectorXd(panels * q), Eigen::VectorXd(panels * q),
                    Eigen::Map<const Eigen::VectorXd>(edges.data(), panels + 1)};
  for (Eigen::Index p = 0; p < panels; ++p) {
    const double lower = edges[static_cast<size_t>(p)], upper = edges[static_cast<size_t>(p + 1)];
    for (Eigen::Index i = 0; i < q; ++i) {
      const double x = integrator.node(lower, upper, i);
      m.nodes[p * q + i] = x;
      m.weights[p * q + i] = (upper - lower) * integrator.reference().weights[i] * integrator.value(x);
    }
  }
  return m;
}

std::vector<double> halved(const Eigen::VectorXd& edges) {
  std::vector<double> finer;
  finer.reserve(static_cast<size_t>(2 * edges.size()));
  for (Eigen::Index p = 0; p + 1 < edges.size(); ++p) {
    finer.push_back(edges[p]);
    finer.push_back(0.5 * (edges[p] + edges[p + 1]));
  }
  finer.push_back(edges[edges.size() - 1]);
  return finer;
}

/// Panels split until each one's mass agrees with the sum of its halves' to 1e-3 tolerance * total mass.
std::vector<double> adapted_edges(const PanelIntegrator& integrator, double lower, double upper,
                                  const StieltjesOptions& options) {
  const double width = (upper - lower) / options.initial_panels;
  std::vector<Panel> pending;
  double total = 0.0;
  for (int p = 0; p < options.initial_panels; ++p) {
    const double a = lower + p * width,
                 b = (p + 1 == options.initial_panels) ? upper : lower + (p + 1) * width;
    pending.push_back({a, b, integrator.mass(a, b)});
    total += pending.back().mass;
  }
  if (!(total > 0.0) || !std::isfinite(total))
    throw InvalidArgument("pdf mass on [" + to_text(lower) + ", " + to_text(upper) + "]", to_text(total),
                          "must be > 0 and finite");
  std::vector<Panel> accepted;
  while (!pending.empty()) {
    const Panel panel = pending.back();
    pending.pop_back();
    const double middle = 0.5 * (panel.lower + panel.upper);
    Panel left{panel.lower, middle, integrator.mass(panel.lower, middle)};
    Panel right{middle, panel.upper, integrator.mass(middle, panel.upper)};
    // Masses resolved well below the tolerance of the coefficients, so that moments of every degree are.
    const bool resolved = std::abs(panel.mass - left.mass - right.mass) <= 1e-3 * options.tolerance * total;
    const bool full = static_cast<int>(accepted.size() + pending.size()) + 2 > options.max_panels;
    if (resolved || full || middle <= panel.lower || middle >= panel.upper) {
      accepted.push_back(panel);
    } else {
      pending.push_back(left);
      pending.push_back(right);
    }
  }
  std::sort(accepted.begin(), accepted.end(),
            [](const Panel& a, const Panel& b) { return a.lower < b.lower; });
  std::vector<double> edges;
  for (const Panel& panel : accepted)
    edges.push_back(panel.lower);
  edges.push_back(upper);
  return edges;
}

double relative_change(const RecurrenceCoefficients& coarse, const RecurrenceCoefficients& fine) {
  const double spread = fine.size() > 1 ? std::sqrt(fine.beta[1]) : 1.0;
  double change = 0.0;
  for (Eigen::Index k = 0; k < fine.size(); ++k) {
    change = std::max(change, std::abs(fine.alpha[k] - coarse.alpha[k]) / (std::abs(fine.alpha[k]) + spread));
    change = std::max(change, std::abs(fine.beta[k] - coarse.beta[k]) / fine.beta[k]);
  }
  return change;
}

}  // namespace

DiscreteMeasure discretise_pdf(const PdfFunction& pdf, double lower, double upper,
                               const StieltjesOptions& options) {
  options.validate();
  require_finite("pdf.lower", lower);
  require_finite("pdf.upper", upper);
  if (!(lower < upper))
    throw InvalidArgument("pdf.upper", to_text(upper), "must be > lower = " + to_text(lower));
  if (!pdf)
    throw InvalidArgument("pdf", "empty", "must be a function");
  const PanelIntegrator integrator(pdf, options.nodes_per_panel);
  return measure_on_panels(integrator, adapted_edges(integrator, lower, upper, options));
}

RecurrenceCoefficients stieltjes(const DiscreteMeasure& measure, int count) {
  require_point_count("points", count);
  const Eigen::Index support = (measure.weights.array() > 0.0).count();
  if (count > support)
    throw InvalidArgument(
        "points", std::to_string(count),
        "must be <= " + std::to_string(support) + ", the nodes of positive weight of the discrete measure");
  // Nodes of zero weight are left out: there the polynomials may overflow, and 0 * inf is NaN.
  Eigen::VectorXd x(support), w(support);
  for (Eigen::Index j = 0, kept = 0; j < measure.nodes.size(); ++j)
    if (measure.weights[j] > 0.0) {
      x[kept] = measure.nodes[j];
      w[kept++] = measure.weights[j];
    }
  w /= w.sum();
  const Eigen::Index size = support;
  RecurrenceCoefficients r{Eigen::VectorXd::Zero(count), Eigen::VectorXd::Zero(count)};
  // Orthonormal form of the Stieltjes procedure: p_{k+1} = ((x - alpha_k) p_k - sqrt(beta_k) p_{k-1}) /
  // sqrt(beta_{k+1}), beta_{k+1} = || (x - alpha_k) p_k - sqrt(beta_k) p_{k-1} ||^2; no overflow. One
  // fused pass per degree: p_{k-1} is overwritten by the unnormalised p_{k+1}.
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(size), current = Eigen::VectorXd::Ones(size);
  r.beta[0] = 1.0;
  r.alpha[0] = w.dot(x);
  for (int k = 0; k + 1 < count; ++k) {
    const double alpha = r.alpha[k], root_beta = std::sqrt(r.beta[k]);
    double norm = 0.0, moment = 0.0;
    for (Eigen::Index j = 0; j < size; ++j) {
      const double next = (x[j] - alpha) * current[j] - root_beta * previous[j];
      previous[j] = next;
      const double mass = w[j] * next * next;
      norm += mass;
      moment += mass * x[j];
    }
    if (!(norm > 0.0))
      throw NumericalFailure("stieltjes: beta_" + std::to_string(k + 1) +
                             " vanished: the discrete measure has too few points");
    r.beta[k + 1] = norm;
    r.alpha[k + 1] = moment / norm;
    previous *= 1.0 / std::sqrt(norm);
    previous.swap(current);
  }
  return r;
}

RecurrenceCoefficients discretised_stieltjes(const PdfFunction& pdf, double lower, double upper, int count,
                                             const StieltjesOptions& options, StieltjesSummary* summary) {
  require_point_count("points", count);
  DiscreteMeasure measure = discretise_pdf(pdf, lower, upper, options);
  const PanelIntegrator integrator(pdf, options.nodes_per_panel);
  while (measure.nodes.size() < 2 * count)
    measure = measure_on_panels(integrator, halved(measure.panel_edges));
  RecurrenceCoefficients coarse = stieltjes(measure, count);
  StieltjesSummary done;
  while (done.refinements < options.max_refinements) {
    if (2 * measure.nodes.size() > options.max_nodes) {
      done.capped = true;
      break;
    }
    measure = measure_on_panels(integrator, halved(measure.panel_edges));
    ++done.refinements;
    RecurrenceCoefficients fine = stieltjes(measure, count);
    const double previous_change = done.last_change;
    done.last_change = relative_change(coarse, fine);
    coarse = std::move(fine);
    if (done.last_change <= options.tolerance) {
      done.converged = true;
      break;
    }
    // Rounding in the procedure itself sets a floor (about 1e-12 at 128 points): stop at it.
    if (done.refinements > 1 && done.last_change > 0.5 * previous_change) {
      done.stagnated = true;
      break;
    }
  }
  done.discretisation_nodes = measure.nodes.size();
  if (summary)
    *summary = done;
  return coarse;
}

}  // namespace acda::uq
