#pragma once
// The recurrence of a pdf with no classical family: discretised Stieltjes procedure (Gautschi).
// The pdf is discretised by composite Gauss-Legendre on panels adapted to its mass; the Stieltjes
// procedure runs on that discrete measure; all panels are halved until the coefficients change by less
// than the tolerance between two discretisations.
#include <functional>
#include <string>

#include <Eigen/Core>

#include "acda/uq/recurrence.hpp"

namespace acda::uq {

/// The discretisation and stopping rule of the discretised Stieltjes procedure.
struct StieltjesOptions {
  int initial_panels = 16;   ///< equal panels before adaptation, [1, 65536]
  int nodes_per_panel = 20;  ///< Gauss-Legendre nodes per panel, [2, 64]
  double tolerance = 1e-13;  ///< largest relative change of alpha, beta between refinements, (0, 1e-2]
  int max_refinements = 8;   ///< halvings of every panel before giving up, [0, 16]
  int max_panels = 1 << 16;  ///< cap of the adaptive panel count, [initial_panels, 2^20]
  /// Cap of the nodes a refinement may make, [2^14, 2^28]: a pdf whose masses never resolve (rounding noise)
  /// fills max_panels, and each halving after doubles its memory.
  int max_nodes = 1 << 23;
  /// Throws acda::InvalidArgument naming `prefix` + the field when out of range.
  void validate(const std::string& prefix = "stieltjes.") const;
};

/// What the procedure did. Not converged is not an error: the coefficients of the finest discretisation
/// are returned and `converged` says so.
struct StieltjesSummary {
  Eigen::Index discretisation_nodes = 0;  ///< nodes of the finest discretisation
  int refinements = 0;                    ///< halvings of all panels
  double last_change = 0.0;               ///< relative change at the last comparison
  bool converged = false;                 ///< the change fell below the tolerance
  bool stagnated =
      false;            ///< stopped because the change no longer halved: the rounding floor, above tolerance
  bool capped = false;  ///< stopped because another halving would pass max_nodes
  /// One line: the nodes, the refinements, the last change and whether (and why not) it converged.
  std::string report() const;
};

/// A discrete measure: nodes and positive weights (not necessarily summing to one). When it comes from
/// discretise_pdf, the nodes are grouped panel by panel (nodes_per_panel each) between `panel_edges`.
struct DiscreteMeasure {
  Eigen::VectorXd nodes;        ///< the nodes
  Eigen::VectorXd weights;      ///< positive, one per node
  Eigen::VectorXd panel_edges;  ///< from discretise_pdf: the panels' ends, increasing; else empty
};

/// A pdf (up to a constant factor) given as a function on a finite interval.
using PdfFunction = std::function<double(double)>;

/// Composite Gauss-Legendre discretisation of `pdf` on [lower, upper]: panels split where the pdf's mass
/// is not yet resolved. Throws acda::InvalidArgument when the pdf is negative or not finite somewhere, or
/// its mass is not positive.
DiscreteMeasure discretise_pdf(const PdfFunction& pdf, double lower, double upper,
                               const StieltjesOptions& options);

/// Stieltjes procedure on a discrete measure (normalised to mass 1 first): the first `count`
/// coefficients. Throws acda::InvalidArgument when count exceeds the measure's positive-weight nodes.
RecurrenceCoefficients stieltjes(const DiscreteMeasure& measure, int count);

/// The whole procedure: discretise, run Stieltjes, refine until converged.
RecurrenceCoefficients discretised_stieltjes(const PdfFunction& pdf, double lower, double upper, int count,
                                             const StieltjesOptions& options = {},
                                             StieltjesSummary* summary = nullptr);

}  // namespace acda::uq
