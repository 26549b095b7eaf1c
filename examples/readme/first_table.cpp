#include <cstdio>

#include "acda/solvers/register.hpp"
#include "acda/studies/table2.hpp"

int main() {
  acda::solvers::register_solvers();  // Newton, Ceres and NLopt by name: the learned controllers use them
  acda::studies::Table2Spec table;    // acda control's study: Table II
  table.controllers = {"oracle", "learned-fused", "gps-alignment"};
  table.realizations = 10;
  const acda::sim::ExperimentResult result = acda::studies::run_table2(acda::sim::Scenario{}, table);
  for (const acda::sim::ArmSummary& arm : result.summaries)
    std::printf("%-14s %.2f dBm\n", arm.name.c_str(), arm.rssi_true_dbm.mean);
}
