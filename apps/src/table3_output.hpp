#pragma once
// The files of Table III (intention estimation): table3.csv, the Markdown table, and the traced 10-minute
// flight for Fig. 10 (intention_trajectory.csv).
#include <optional>
#include <string>
#include <vector>

#include "acda/sim/intention_study.hpp"
#include "acda/studies/reproduce.hpp"

namespace acda::app {

/// The paper's (estimated, real) pair for a row of Table III, by the row's symbol; empty for rows the paper
/// does not print (the paper's lambda_2 is read as a mean duration, papers/liu2020/README.md).
struct PaperTable3Cell {
  std::optional<double> estimated, real;
};
PaperTable3Cell paper_table3(const sim::IntentionRow& row);
/// (estimated - true) / |true|; NaN for a true value of 0.
double relative_error(const sim::IntentionRow& row);

/// quantity,symbol,unit,true_value,estimated_value,standard_error,relative_error,paper_estimated,paper_real
std::string table3_csv(const sim::IntentionStudyResult& result);
/// The same as a Markdown table.
std::string table3_markdown(const sim::IntentionStudyResult& result);
/// step,time_s,uav,true_x_m,true_y_m,gps_x_m,gps_y_m,estimated_x_m,estimated_y_m (NaN cells empty)
std::string intention_trajectory_csv(const sim::IntentionTrace& trace);

/// The sweep of omega^thrd as a Markdown table, the truth last.
std::string threshold_sweep_markdown(const std::vector<studies::ThresholdSweepRow>& rows);

}  // namespace acda::app
