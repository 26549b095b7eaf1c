#include "network_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "acda/sim/experiment.hpp"
#include "acda/sim/paired_verdict.hpp"
#include "output_number.hpp"

namespace acda::app {
namespace {

using Metric = double (*)(const sim::NetworkMetrics&);

struct MetricColumn {
  const char* name;
  Metric value;
  const char* markdown_cell;  ///< printf of the mean and its standard error
};

const std::vector<MetricColumn>& metric_columns() {
  static const std::vector<MetricColumn> columns = {
      {"mean_rssi_dbm", [](const sim::NetworkMetrics& m) { return m.mean_rssi_dbm; }, " | %.2f +- %.2f"},
      {"worst_link_rssi_dbm", [](const sim::NetworkMetrics& m) { return m.worst_pair_mean_rssi_dbm; },
       " | %.2f +- %.2f"},
      {"all_links_up_fraction", [](const sim::NetworkMetrics& m) { return m.all_links_up_fraction; },
       " | %.3f +- %.3f"},
      {"connected_fraction", [](const sim::NetworkMetrics& m) { return m.connected_fraction; },
       " | %.3f +- %.3f"},
      {"served_fraction", [](const sim::NetworkMetrics& m) { return m.served_fraction; }, " | %.3f +- %.3f"},
      {"served_mean_rssi_dbm", [](const sim::NetworkMetrics& m) { return m.served_mean_rssi_dbm; },
       " | %.2f +- %.2f"},
  };
  return columns;
}

std::vector<double> column(const std::vector<sim::NetworkMetrics>& metrics, Metric value) {
  std::vector<double> values;
  for (const sim::NetworkMetrics& m : metrics)
    values.push_back(value(m));
  return values;
}

/// The mean and standard error of the finite values (a realisation that served no link has no served mean);
/// NaN for none.
sim::MeanWithError finite_mean(const std::vector<sim::NetworkMetrics>& metrics, Metric value) {
  std::vector<double> values;
  for (const double v : column(metrics, value))
    if (std::isfinite(v))
      values.push_back(v);
  return values.empty() ? sim::MeanWithError{NAN, NAN} : sim::mean_with_error(values);
}

std::string summary_csv(const studies::NetworkStudyResult& result) {
  std::ostringstream csv;
  csv << "predictor,realizations";
  for (const MetricColumn& c : metric_columns())
    csv << ',' << c.name << ',' << c.name << "_se";
  csv << '\n';
  for (std::size_t p = 0; p < result.predictors.size(); ++p) {
    csv << result.predictors[p] << ',' << result.seeds.size();
    for (const MetricColumn& c : metric_columns()) {
      const sim::MeanWithError e = finite_mean(result.metrics[p], c.value);
      csv << ',' << number_text(e.mean) << ',' << number_text(e.standard_error);
    }
    csv << '\n';
  }
  return csv.str();
}

std::string realizations_csv(const studies::NetworkStudyResult& result) {
  std::ostringstream csv;
  csv << "predictor,seed";
  for (const MetricColumn& c : metric_columns())
    csv << ',' << c.name;
  csv << '\n';
  for (std::size_t p = 0; p < result.predictors.size(); ++p)
    for (std::size_t r = 0; r < result.seeds.size(); ++r) {
      csv << result.predictors[p] << ',' << result.seeds[r];
      for (const MetricColumn& c : metric_columns())
        csv << ',' << number_text(c.value(result.metrics[p][r]));
      csv << '\n';
    }
  return csv.str();
}

std::string pairs_csv(const sim::NetworkScenario& scenario, const studies::NetworkStudyResult& result) {
  std::ostringstream csv;
  csv << "predictor,uav_a,uav_b,mean_rssi_dbm,mean_rssi_se_db\n";
  for (std::size_t p = 0; p < result.predictors.size(); ++p)
    for (int i = 0; i < scenario.uav_count; ++i)
      for (int j = i + 1; j < scenario.uav_count; ++j) {
        std::vector<double> values;
        for (const sim::NetworkMetrics& m : result.metrics[p])
          values.push_back(
              m.pair_mean_rssi_dbm[static_cast<std::size_t>(sim::pair_index(scenario.uav_count, i, j))]);
        const sim::MeanWithError e = sim::mean_with_error(values);
        csv << result.predictors[p] << ',' << i + 1 << ',' << j + 1 << ',' << number_text(e.mean) << ','
            << number_text(e.standard_error) << '\n';
      }
  return csv.str();
}

/// Every ordered pair of rows (p before q) on the mean RSSI, the worst link and the served links' RSSI: "p's
/// is larger".
std::string verdicts_csv(const studies::NetworkStudyResult& result) {
  std::ostringstream csv;
  csv << "first,second,metric,claim,realizations,mean_difference,interval_low,interval_high,verdict,"
         "realizations_to_resolve\n";
  for (std::size_t p = 0; p < result.predictors.size(); ++p)
    for (std::size_t q = p + 1; q < result.predictors.size(); ++q)
      for (const MetricColumn& c : {metric_columns()[0], metric_columns()[1], metric_columns()[5]}) {
        const std::vector<double> first = column(result.metrics[p], c.value);
        const std::vector<double> second = column(result.metrics[q], c.value);
        const auto finite = [](const std::vector<double>& v) {
          return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
        };
        if (!finite(first) || !finite(second))
          continue;  // a realisation that served no link: no claim on the served links' RSSI
        const sim::PairedVerdict v = sim::judge_paired(first, second, sim::ClaimDirection::kFirstLarger);
        csv << result.predictors[p] << ',' << result.predictors[q] << ',' << c.name << ",first larger,"
            << v.realizations << ',' << number_text(v.mean_difference) << ',' << number_text(v.interval_low)
            << ',' << number_text(v.interval_high) << ',' << sim::to_string(v.verdict) << ','
            << v.realizations_to_resolve << '\n';
      }
  return csv.str();
}

std::string markdown(const sim::NetworkScenario& scenario, const studies::NetworkStudyResult& result) {
  std::ostringstream md;
  md << "# A swarm with a link per pair\n\n"
     << scenario.uav_count << " UAVs, " << scenario.antennas_per_uav << " antennas each, "
     << scenario.pair_count() << " links; " << result.seeds.size() << " realisations, seeds "
     << result.seeds.front() << ".." << result.seeds.back()
     << " (every predictor on the same seeds); steps 1..K-1 scored; a link is up at "
     << number_text(scenario.link_threshold_dbm)
     << " dBm or more (noise-free RSSI). +- one standard error.\n\n"
     << "| predictor | mean RSSI (dBm) | worst link (dBm) | all links up | connected | served | served "
        "links' "
        "RSSI (dBm) |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (std::size_t p = 0; p < result.predictors.size(); ++p) {
    md << "| " << result.predictors[p];
    for (const MetricColumn& c : metric_columns()) {
      const sim::MeanWithError e = finite_mean(result.metrics[p], c.value);
      char text[64];
      std::snprintf(text, sizeof text, c.markdown_cell, e.mean, e.standard_error);
      md << text;
    }
    md << " |\n";
  }
  if (scenario.believed_mobility || scenario.believed_vertical) {
    const model::MobilityModel& h = scenario.assumed_mobility();
    const model::VerticalMobility& v = scenario.assumed_vertical();
    md << "\nThe tracking and learned predictors assumed every neighbour's pdfs to be speed U["
       << format_text("%.4g, %.4g", h.speed_min_mps, h.speed_max_mps) << "] m/s, curvature N("
       << format_text("%.3g, %.3g^2", h.curvature_mean_per_m, h.curvature_std_per_m) << ") 1/m switching at "
       << format_text("%.4g", h.switch_rate_per_s) << " /s, climb rate N("
       << format_text("%.3g, %.3g^2", v.climb_rate_mean_mps, v.climb_rate_std_mps) << ") m/s switching at "
       << format_text("%.4g", v.switch_rate_per_s) << " /s, not the true ones.\n";
  }
  return md.str();
}

std::string links_csv(const sim::NetworkScenario& scenario, const studies::NetworkStudyResult& result) {
  std::ostringstream csv;
  csv << "predictor,seed,step,time_s,uav_a,uav_b,distance_m,rssi_true_dbm,threshold_dbm,up,served\n";
  const int n = scenario.uav_count;
  for (std::size_t p = 0; p < result.predictors.size(); ++p) {
    const sim::NetworkRealization& r = result.first_realizations[p];
    for (int k = 0; k < r.steps; ++k)
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          const std::size_t cell =
              static_cast<std::size_t>(k * scenario.pair_count() + sim::pair_index(n, i, j));
          const double distance = (model::position_of(r.states[static_cast<std::size_t>(k * n + i)]) -
                                   model::position_of(r.states[static_cast<std::size_t>(k * n + j)]))
                                      .norm();
          const double rssi = r.rssi_true_dbm[cell];
          csv << result.predictors[p] << ',' << r.seed << ',' << k << ',' << number_text(k * r.step_s) << ','
              << i + 1 << ',' << j + 1 << ',' << number_text(distance) << ',' << number_text(rssi) << ','
              << number_text(scenario.link_threshold_dbm) << ','
              << (rssi >= scenario.link_threshold_dbm ? 1 : 0) << ',' << static_cast<int>(r.served[cell])
              << '\n';
        }
  }
  return csv.str();
}

}  // namespace

std::vector<OutputFile> network_files(const sim::NetworkScenario& scenario,
                                      const studies::NetworkStudyResult& result) {
  return {{"network_summary.csv", summary_csv(result)},
          {"network_realizations.csv", realizations_csv(result)},
          {"network_pairs.csv", pairs_csv(scenario, result)},
          {"network_verdicts.csv", verdicts_csv(result)},
          {"network.md", markdown(scenario, result)},
          {"network_links.csv", links_csv(scenario, result)}};
}

std::string network_result_text(const studies::NetworkStudyResult& result) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const std::vector<sim::NetworkMetrics>& row : result.metrics) {
    nlohmann::json cells = nlohmann::json::array();
    for (const sim::NetworkMetrics& m : row)
      cells.push_back({m.pair_mean_rssi_dbm, m.mean_rssi_dbm, m.worst_pair_mean_rssi_dbm,
                       m.all_links_up_fraction, m.connected_fraction, m.served_fraction,
                       m.served_mean_rssi_dbm});
    metrics.push_back(cells);
  }
  // Doubles as JSON numbers round-trip exactly (nlohmann writes the shortest representation).
  return nlohmann::json{{"predictors", result.predictors}, {"seeds", result.seeds}, {"metrics", metrics}}
      .dump();
}

studies::NetworkStudyResult network_result_from_text(const std::string& text) {
  const nlohmann::json json = nlohmann::json::parse(text);
  studies::NetworkStudyResult result;
  result.predictors = json.at("predictors").get<std::vector<std::string>>();
  result.seeds = json.at("seeds").get<std::vector<std::uint64_t>>();
  for (const nlohmann::json& row : json.at("metrics")) {
    result.metrics.emplace_back();
    for (const nlohmann::json& cell : row) {
      sim::NetworkMetrics m;
      m.pair_mean_rssi_dbm = cell.at(0).get<std::vector<double>>();
      m.mean_rssi_dbm = cell.at(1).get<double>();
      m.worst_pair_mean_rssi_dbm = cell.at(2).get<double>();
      m.all_links_up_fraction = cell.at(3).get<double>();
      m.connected_fraction = cell.at(4).get<double>();
      m.served_fraction = cell.at(5).get<double>();
      m.served_mean_rssi_dbm = cell.at(6).is_null() ? NAN : cell.at(6).get<double>();  // JSON has no NaN
      result.metrics.back().push_back(std::move(m));
    }
  }
  result.first_realizations.resize(result.predictors.size());
  return result;
}

studies::NetworkStudyResult merge_network_results(std::vector<studies::NetworkStudyResult> parts) {
  studies::NetworkStudyResult merged = std::move(parts.front());
  for (std::size_t part = 1; part < parts.size(); ++part) {
    merged.seeds.insert(merged.seeds.end(), parts[part].seeds.begin(), parts[part].seeds.end());
    for (std::size_t p = 0; p < merged.metrics.size(); ++p)
      merged.metrics[p].insert(merged.metrics[p].end(), parts[part].metrics[p].begin(),
                               parts[part].metrics[p].end());
  }
  return merged;
}

}  // namespace acda::app
