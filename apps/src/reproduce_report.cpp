// report.md of `acda reproduce`, and its small CSVs (loop.csv, backends.csv, long_link.csv).
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fusion_output.hpp"
#include "gap_output.hpp"
#include "output_number.hpp"
#include "published_values.hpp"
#include "reproduce_results.hpp"
#include "table3_output.hpp"
#include "verdict_output.hpp"

namespace acda::app {

namespace {

using estimation::MeasurementMode;

std::string with_error(const sim::MeanWithError& value, const char* digits = "%.3f") {
  return format_text((std::string(digits) + " +- " + digits).c_str(), value.mean, value.standard_error);
}

std::string paper_cell(const std::optional<double>& value) {
  return value ? number_text(*value) : "-";
}

const char* holds(bool condition) {
  return condition ? "**holds**" : "**does not hold**";
}

const sim::ArmSummary& arm(const sim::ExperimentResult& result, const std::string& name) {
  return result.summaries.at(result.arm_index(name));
}

double error_m(const sim::EstimationStudyResult& result, const char* estimator, MeasurementMode mode) {
  return result.row({estimator, mode}).error_m.mean;
}

void parameters_section(std::ostringstream& md, const ReproduceResults& r) {
  const StudyRunOptions& o = r.options;
  md << "## How this was run\n\n"
     << "`acda reproduce" << (o.config_file.empty() ? "" : " --config " + o.config_file) << " --seed "
     << o.seed << " --realizations " << o.realizations << "`: " << o.realizations << " realisations, seeds "
     << o.seed << ".." << o.seed + static_cast<std::uint64_t>(o.realizations) - 1
     << " (every study and every estimator or controller on the same seeds; a realisation depends on its "
        "seed "
        "alone, not on `--jobs`). Every parameter is in `parameters.toml` (the embedded defaults are "
        "the values of papers/liu2020/README.md, each a config key: `acda config` explains them).\n\n"
     << "| part | time (s) |\n|---|---:|\n";
  double total = 0.0;
  for (const TimedPart& part : r.parts) {
    md << "| " << part.name << " | " << format_text("%.1f", part.seconds) << " |\n";
    total += part.seconds;
  }
  md << "| all | " << format_text("%.1f", total) << " |\n\n";
}

void table1_section(std::ostringstream& md, const ReproduceResults& r) {
  const sim::EstimationStudyResult& t = r.tables.table1;
  md << "## Table I: state estimation (mean distance error, m)\n\n"
     << "Both antennas on the oracle controller, as the paper's Table I assumes a well-aligned link. Ours: "
        "mean "
        "over realisations +- its standard error. Every row in `table1.md` / `table1.csv`, per-step "
        "estimates "
        "of the first seed in `estimates.csv` (Fig. 4).\n\n"
     << "| estimator | GPS only | RSSI only | fused | paper GPS | paper RSSI | paper fused |\n"
     << "|---|---:|---:|---:|---:|---:|---:|\n";
  const auto line = [&](const char* label, const char* estimator, bool paper) {
    md << "| " << label;
    for (MeasurementMode mode : {MeasurementMode::kGps, MeasurementMode::kRssi, MeasurementMode::kFused})
      md << " | " << with_error(t.row({estimator, mode}).error_m);
    for (const char* column : {"gps", "rssi", "fusion"})
      md << " | " << (paper ? paper_cell(published("I", "ukf", column)) : "-");
    md << " |\n";
  };
  line("MPCM-UKF, the paper's form (eq. 24, prior weights)", "mpcm-ukf paper", true);
  line("MPCM-UKF, moment-matched mixture, posterior weights", "mpcm-ukf moment-matched", false);
  line("the same with Monte Carlo new-maneuver points", "mpcm-ukf moment-matched monte carlo", false);
  line("the same with unscented new-maneuver points", "mpcm-ukf moment-matched unscented", false);
  line("IMM (constant velocity + coordinated turn)", "imm", false);
  line("particle filter (the accuracy ceiling)", "particle filter", false);
  md << "| raw GPS | " << with_error(t.row({"raw gps", MeasurementMode::kGps}).error_m) << " | | | "
     << paper_cell(published("I", "raw", "gps")) << " | | |\n"
     << "| local UAV's own filter, e1 | "
     << with_error(t.row({sim::kLocalFilterLabel, MeasurementMode::kGps}).error_m) << " | | | "
     << paper_cell(published("I", "e1", "local")) << " | | |\n\n";
  const char* best = "mpcm-ukf moment-matched";
  const double gps = error_m(t, best, MeasurementMode::kGps),
               raw = error_m(t, "raw gps", MeasurementMode::kGps);
  const auto verdict = [&](const char* claim) {
    return verdict_phrase(find_verdict(r.tables.verdicts, claim));
  };
  const double paper_gps = error_m(t, "mpcm-ukf paper", MeasurementMode::kGps);
  const double pf = error_m(t, "particle filter", MeasurementMode::kGps);
  md << "- The paper's ordering fusion < GPS only < raw GPS < RSSI only, for the moment-matched MPCM-UKF, "
        "link by link on the paired realisations of the verdicts below (mean differences in m): fused < GPS "
        "only "
     << verdict("fused < GPS only (moment-matched MPCM-UKF)") << "; GPS only < raw GPS "
     << verdict("GPS only < raw GPS (moment-matched MPCM-UKF)") << "; raw GPS < RSSI only "
     << verdict("raw GPS < RSSI only (moment-matched MPCM-UKF)") << ".\n"
     << "- The paper's own form of eq. (24) mixes only the branch covariances and leaves out the spread of "
        "the "
        "branch means (papers/liu2020/README.md): "
     << (paper_gps > raw ? format_text("it ends over-confident and loses to raw GPS (%.3f m against %.3f m)",
                                       paper_gps, raw)
                         : format_text("here it beats raw GPS (%.3f m against %.3f m)", paper_gps, raw))
     << ". The moment-matched mixture is the form we recommend.\n"
     << format_text(
            "- Against the particle filter's %.3f m (GPS only), the moment-matched MPCM-UKF is %+.1f %% "
            "off.\n",
            pf, 100.0 * (gps - pf) / pf)
     << "- Our numbers cannot match the paper's digit for digit: its GPS noise, RSSI noise and geometry are "
        "not "
        "given (our GPS noise of 1 m per axis is the one its raw-GPS 1.25 m implies). Fusion gains little "
        "over "
        "GPS alone here because one 2 dB RSSI value per step carries little position information at the "
        "ranges "
        "our UAVs reach.\n\n";
}

void table2_section(std::ostringstream& md, const ReproduceResults& r) {
  const sim::ExperimentResult& t = r.tables.table2;
  md << "## Table II: antenna control (mean noise-free RSSI, dBm; mean |antenna - optimal heading|, rad)\n\n"
     << "Every controller on the same seeds; learning phase with GPS, then (RSSI only) GPS denied. Per-step "
        "traces of the first seed in `steps.csv` (Figs. 5, 6, 8), every realisation in "
        "`realizations.csv`.\n\n"
     << "| controller | mean RSSI | angle error | paper RSSI | paper angle error "
        "|\n|---|---:|---:|---:|---:|\n";
  for (const sim::ArmSummary& s : t.summaries) {
    const char* row = table2_published_row(s.name);
    md << "| " << s.name << " | " << with_error(s.rssi_true_dbm, "%.2f") << " | "
       << with_error(s.antenna_error_both_rad) << " | "
       << (row ? paper_cell(published("II", row, "mean_rssi")) : "-") << " | "
       << (row ? paper_cell(published("II", row, "angle_error")) : "-") << " |\n";
  }
  const sim::ArmSummary &oracle = arm(t, "oracle"), &fused = arm(t, "learned-fused"),
                        &rssi = arm(t, "learned-rssi");
  const auto beats = [&](const std::string& name) {
    return "in RSSI " + verdict_phrase(find_verdict(r.tables.verdicts, name + " > gps-alignment")) +
           ", in angle error " + verdict_phrase(find_verdict(r.tables.verdicts, name + " < gps-alignment"));
  };
  md << "\n- Learned with fusion beats GPS alignment (paired realisations of the verdicts below): "
     << beats("learned-fused")
     << format_text("; on these seeds it is %.2f dB below the oracle.\n",
                    oracle.rssi_true_dbm.mean - fused.rssi_true_dbm.mean)
     << "- Learned with RSSI only (GPS denied) beats GPS alignment: " << beats("learned-rssi")
     << format_text("; on these seeds %.2f dB below the oracle.\n",
                    oracle.rssi_true_dbm.mean - rssi.rssi_true_dbm.mean)
     << "- After learning, our learned controllers go beyond the paper (each a config key of [control]): "
        "a particle filter tracks the remote (particle_filter_particles) and each UAV sends its antenna's "
        "aim over the link (remote_antenna = 'sent-aim'). The rows of the paper's tracker are in the "
        "backends section below.\n"
     << "- The paper's RSSI levels (-29 to -47 dBm) imply UAVs a few metres to tens of metres apart; ours "
        "start "
        "40 m apart and drift apart with their random maneuvers, so our absolute RSSI is lower. What carries "
        "over is the ordering and the size of the gaps.\n\n";
}

void table3_section(std::ostringstream& md, const ReproduceResults& r) {
  md << "## Table III: online intention estimation of the remote UAV (" << r.options.realizations
     << " flights of 10 min)\n\n"
     << "GPS positions (1 m noise) through a moving average into the estimator of Section IV. `table3.csv`; "
        "the first flight in `intention_trajectory.csv` (Fig. 10).\n\n"
     << table3_markdown(r.tables.table3) << "\n";
  using Quantity = sim::IntentionQuantity;
  const auto within = [](const sim::IntentionRow& row, double scale) {
    return std::abs(row.estimated.mean - row.true_value) <= 0.05 * scale;
  };
  const sim::IntentionRow& speed = r.tables.table3.row(Quantity::kSpeedMean);
  const sim::IntentionRow& duration = r.tables.table3.row(Quantity::kMeanDuration);
  md << "- Means within 5 %: speed " << holds(within(speed, speed.true_value))
     << "; curvature (within 5 % of its standard deviation, the mean being 0) "
     << holds(within(r.tables.table3.row(Quantity::kCurvatureMean),
                     std::sqrt(r.tables.table3.row(Quantity::kCurvatureVariance).true_value)))
     << "; mean maneuver duration by eq. (34) " << holds(within(duration, duration.true_value)) << ".\n"
     << "- The paper reads its lambda_2 of 2 as a rate and as a mean duration at once; it is a mean duration "
        "of "
        "2 s (papers/liu2020/README.md). Eq. (34) counts detected switches on the 1 s grid, where several "
        "switches of the "
        "continuous-time model can fall into one step: the grid-corrected rate -ln(1 - 1/g)/delta (g: the "
        "mean "
        "gap in steps) is the estimator of the continuous rate, eq. (34) the per-step switch frequency.\n"
     << "- Both depend on the turn-rate threshold, which the paper does not give. The sweep (same "
        "flights):\n\n"
     << threshold_sweep_markdown(r.tables.threshold_sweep) << "\n"
     << "- The paper's variances are biased up by GPS noise (6.3 against 2.1 for the speed): unsmoothed "
        "speeds "
        "carry twice the GPS variance (tests/sim check this in closed form). Our moving average over 2 fixes "
        "halves that noise but also averages across the 2 s maneuvers, which pulls the variance down: the "
        "two "
        "effects nearly cancel at our defaults.\n\n";
}

void uq_section(std::ostringstream& md, const ReproduceResults& r) {
  md << "## Uncertainty backends: MPCM against Monte Carlo, the unscented transform and others\n\n"
     << "Every backend on the paper's mappings of the remote UAV's new maneuver, against a 60x60 Gauss "
        "reference checked to 12 digits: `uq_compare.csv`, `uq_compare.md`, "
        "`figures/uq_error_vs_evaluations.png`. "
        "Evaluations for the same error (Monte Carlo's from its standard error, M = (s/e)^2):\n\n"
     << "| mapping | MPCM (1e-3) | Monte Carlo (1e-3) | ratio | MPCM (1e-6) | Monte Carlo (1e-6) | ratio |\n"
     << "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const studies::MappingResult& m : r.tables.backends) {
    md << "| " << m.mapping;
    for (int t = 0; t < 2; ++t) {
      const double monte_carlo = std::ceil(std::pow(m.largest_std / studies::kTargets[t], 2));
      const int n = m.mpcm_points_for[t];
      if (n == 0)
        md << " | > " << format_text("%.0f", std::pow(40.0, m.inputs)) << " | "
           << format_text("%.3g", monte_carlo) << " | -";
      else
        md << " | " << m.mpcm_evaluations_for(t) << " | " << format_text("%.3g", monte_carlo) << " | "
           << format_text("%.2g", monte_carlo / static_cast<double>(m.mpcm_evaluations_for(t)));
    }
    md << " |\n";
  }
  md << "\nThe backend's effect on Table II (learned controllers; `backends.csv`), new-maneuver points "
        "from MPCM 3x3 against as many Monte Carlo samples and the unscented transform; last, the paper's "
        "tracker after learning (the MPCM-UKF with the remote antenna taken on its optimum) instead of our "
        "default's (a particle filter, the remote's antenna aim sent over the link), to set beside Table "
        "II's "
        "GPS alignment on the same seeds:\n\n"
     << "| controller | mean RSSI | angle error |\n|---|---:|---:|\n";
  for (const sim::ArmSummary& s : r.tables.table2.summaries)
    if (s.name.rfind("learned", 0) == 0)
      md << "| " << s.name << " (mpcm) | " << with_error(s.rssi_true_dbm, "%.2f") << " | "
         << with_error(s.antenna_error_both_rad) << " |\n";
  for (const sim::ArmSummary& s : r.tables.table2_backends.summaries)
    md << "| " << s.name << " | " << with_error(s.rssi_true_dbm, "%.2f") << " | "
       << with_error(s.antenna_error_both_rad) << " |\n";
  md << "\nTheir effect on Table I is in its rows above (moment-matched MPCM-UKF with Monte Carlo and "
        "unscented "
        "points).\n\n";
}

void loop_section(std::ostringstream& md, const ReproduceResults& r) {
  const model::MobilityModel& m = r.tables.estimated_mobility;
  md << "## The loop of Fig. 3 closed: estimated remote pdfs\n\n"
     << format_text(
            "The estimators and controllers assume Table III's estimate instead of the true pdfs: speed "
            "U[%.2f, %.2f] m/s, curvature N(%.2g, %.3g^2) 1/m, switch rate %.3f /s (true: U[10, 15], "
            "N(0, 0.01^2), 0.5). `loop.csv`.\n\n",
            m.speed_min_mps, m.speed_max_mps, m.curvature_mean_per_m, m.curvature_std_per_m,
            m.switch_rate_per_s)
     << "| row | true pdfs | estimated pdfs |\n|---|---:|---:|\n";
  for (MeasurementMode mode : {MeasurementMode::kGps, MeasurementMode::kRssi, MeasurementMode::kFused})
    md << "| Table I, moment-matched MPCM-UKF, " << estimation::to_string(mode) << " (m) | "
       << with_error(r.tables.table1.row({"mpcm-ukf moment-matched", mode}).error_m) << " | "
       << with_error(r.tables.table1_estimated_pdfs.row({"mpcm-ukf moment-matched", mode}).error_m) << " |\n";
  for (const sim::ArmSummary& s : r.tables.table2_estimated_pdfs.summaries) {
    const std::string name = s.name.substr(0, s.name.find(' '));
    md << "| Table II, " << name << ", mean RSSI (dBm) | "
       << with_error(arm(r.tables.table2, name).rssi_true_dbm, "%.2f") << " | "
       << with_error(s.rssi_true_dbm, "%.2f") << " |\n";
  }
  md << "\n";
}

void long_link_section(std::ostringstream& md, const ReproduceResults& r) {
  const sim::ExperimentResult& t = r.tables.table2_long_link;
  md << format_text("## Table II on a %.0f-m link (ours)\n\n", r.spec.long_link_m)
     << "The same controllers and seeds with UAV 2 starting this far from UAV 1 instead of the default's "
        "distance: the long links of the paper's title, where the remote's bearing moves slowly. "
        "`long_link.csv`.\n\n"
     << "| controller | mean RSSI | angle error | RSSI - GPS alignment (paired, dB) "
        "|\n|---|---:|---:|---:|\n";
  const std::size_t gps_index = t.arm_index("gps-alignment");
  for (std::size_t a = 0; a < t.summaries.size(); ++a) {
    const sim::ArmSummary& s = t.summaries[a];
    md << "| " << s.name << " | " << with_error(s.rssi_true_dbm, "%.2f") << " | "
       << with_error(s.antenna_error_both_rad) << " | "
       << (a == gps_index ? std::string("-") : with_error(t.paired_rssi_difference(a, gps_index), "%.2f"))
       << " |\n";
  }
  const std::vector<studies::OrderingVerdict> verdicts = studies::table2_verdicts(t);
  md << "\n- The paper's ordering (RSSI: fusion > RSSI only > GPS alignment; angle error the reverse), "
        "judged "
        "on these paired realisations: learned-fused > learned-rssi in RSSI "
     << verdict_phrase(find_verdict(verdicts, "learned-fused > learned-rssi"))
     << "; against GPS alignment:\n";
  for (const char* name : {"learned-fused", "learned-rssi"})
    md << "  - " << name << ": in RSSI "
       << verdict_phrase(find_verdict(verdicts, std::string(name) + " > gps-alignment"))
       << ", in angle error "
       << verdict_phrase(find_verdict(verdicts, std::string(name) + " < gps-alignment")) << ".\n";
  md << "\n";
}

void verdicts_section(std::ostringstream& md, const ReproduceResults& r) {
  md << "## The orderings, judged on paired realisations\n\n"
     << "Every ordering of Tables I and II as a claim on the differences between two rows on the same seeds, "
        "with its 95 % interval (Student t): it **holds** when the interval lies on the claim's side of 0, "
        "is "
        "**reversed** when it lies on the other, and is **not resolved** when it covers 0; then the number "
        "of "
        "realisations that would resolve it at the measured spread. The tables above stand beside the "
        "paper's on its "
     << r.options.realizations << " realisations; these verdicts are on " << r.spec.verdict_run_realizations()
     << " (seeds " << r.options.seed << ".."
     << r.options.seed + static_cast<std::uint64_t>(r.spec.verdict_run_realizations()) - 1
     << ", `--verdict-realizations`). `verdicts.csv`.\n\n"
     << verdicts_markdown(r.tables.verdicts) << "\n";
}

void figures_section(std::ostringstream& md, const ReproduceResults& r) {
  md << "## Figures\n\n" << r.plots.message << ".\n\n";
  for (const std::string& figure : r.plots.figures)
    md << "![" << figure << "](figures/" << figure << ")\n\n";
}

}  // namespace

std::string reproduce_report(const ReproduceResults& results) {
  std::ostringstream md;
  md << "# Liu et al. 2020, Section V, reproduced by acda\n\n"
     << "Liu, Wan, Li, Lewis, Fu, *Learning and Uncertainty-Exploited Directional Antenna Control for Robust "
        "Long-Distance and Broad-Band Aerial Communication*, IEEE TVT 69(1), 2020. The paper's numbers are "
        "those of `papers/liu2020/published.toml` (each with its line in the text); the damaged equations "
        "are implemented as papers/liu2020/README.md corrects them, and the values the paper leaves out are "
        "our defaults, each a parameter. What the study shows, what was tried and not kept, and the command "
        "behind each table and figure: papers/liu2020/FINDINGS.md (in acda's repository).\n\n";
  parameters_section(md, results);
  table1_section(md, results);
  fusion_bound_section(md, results.tables, results.spec.fusion_sweep);
  table2_section(md, results);
  gap_section(md, results.tables.gap_sweep);
  table3_section(md, results);
  uq_section(md, results);
  loop_section(md, results);
  long_link_section(md, results);
  verdicts_section(md, results);
  figures_section(md, results);
  return md.str();
}

std::string loop_csv(const ReproduceResults& results) {
  std::ostringstream csv;
  csv << "table,row,metric,true_pdfs,true_pdfs_se,estimated_pdfs,estimated_pdfs_se\n";
  for (MeasurementMode mode : {MeasurementMode::kGps, MeasurementMode::kRssi, MeasurementMode::kFused}) {
    const sim::MeanWithError a = results.tables.table1.row({"mpcm-ukf moment-matched", mode}).error_m;
    const sim::MeanWithError b =
        results.tables.table1_estimated_pdfs.row({"mpcm-ukf moment-matched", mode}).error_m;
    csv << "I,mpcm-ukf moment-matched " << estimation::to_string(mode) << ",mean_error_m,"
        << number_text(a.mean) << ',' << number_text(a.standard_error) << ',' << number_text(b.mean) << ','
        << number_text(b.standard_error) << '\n';
  }
  for (const sim::ArmSummary& s : results.tables.table2_estimated_pdfs.summaries) {
    const std::string name = s.name.substr(0, s.name.find(' '));
    const sim::ArmSummary& truth = arm(results.tables.table2, name);
    csv << "II," << name << ",rssi_mean_dbm," << number_text(truth.rssi_true_dbm.mean) << ','
        << number_text(truth.rssi_true_dbm.standard_error) << ',' << number_text(s.rssi_true_dbm.mean) << ','
        << number_text(s.rssi_true_dbm.standard_error) << '\n'
        << "II," << name << ",angle_error_rad," << number_text(truth.antenna_error_both_rad.mean) << ','
        << number_text(truth.antenna_error_both_rad.standard_error) << ','
        << number_text(s.antenna_error_both_rad.mean) << ','
        << number_text(s.antenna_error_both_rad.standard_error) << '\n';
  }
  return csv.str();
}

namespace {

constexpr const char* kArmRowsHeader =
    "controller,rssi_mean_dbm,rssi_se_db,angle_error_rad,angle_error_se_rad\n";

void arm_row(std::ostringstream& csv, const std::string& name, const sim::ArmSummary& s) {
  csv << name << ',' << number_text(s.rssi_true_dbm.mean) << ','
      << number_text(s.rssi_true_dbm.standard_error) << ',' << number_text(s.antenna_error_both_rad.mean)
      << ',' << number_text(s.antenna_error_both_rad.standard_error) << '\n';
}

}  // namespace

std::string backends_csv(const ReproduceResults& results) {
  std::ostringstream csv;
  csv << kArmRowsHeader;
  for (const sim::ArmSummary& s : results.tables.table2.summaries)
    if (s.name.rfind("learned", 0) == 0)
      arm_row(csv, s.name + " (mpcm)", s);
  for (const sim::ArmSummary& s : results.tables.table2_backends.summaries)
    arm_row(csv, s.name, s);
  return csv.str();
}

std::string long_link_csv(const ReproduceResults& results) {
  std::ostringstream csv;
  csv << kArmRowsHeader;
  for (const sim::ArmSummary& s : results.tables.table2_long_link.summaries)
    arm_row(csv, s.name, s);
  return csv.str();
}

}  // namespace acda::app
