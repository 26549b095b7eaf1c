#pragma once
// The figures of `acda reproduce`: the embedded papers/liu2020/plot_figures.py, written into the output
// directory (so it can be re-run by hand) and run by a Python 3 that has numpy and matplotlib. The first
// python3 on PATH may lack them (a pyenv or venv build); Debian's python3-matplotlib serves /usr/bin/python3.
#include <filesystem>
#include <string>
#include <vector>

namespace acda::app {

struct PlotOutcome {
  bool ran = false;                  ///< an interpreter with matplotlib was found and the script ran
  int exit_status = 0;               ///< the script's (0: every figure whose input exists was written)
  std::string interpreter;           ///< the one used
  std::vector<std::string> figures;  ///< file names written into out_dir/figures
  std::string message;               ///< what happened, one line, for the report and the terminal
};

/// The interpreters tried, in order: $ACDA_PYTHON if set, /usr/bin/python3, python3 on PATH.
std::vector<std::string> python_candidates();

/// Writes out_dir/plot_figures.py and runs it on out_dir with the first candidate that imports numpy and
/// matplotlib; its output goes to out_dir/figures/plot.log. Never throws for a missing Python: the outcome
/// says how to get the figures. Messages name `shown_dir` in place of out_dir: where the files will be
/// (out_dir is the staging directory of output_directory.hpp).
PlotOutcome run_plot_script(const std::filesystem::path& out_dir, const std::filesystem::path& shown_dir);

}  // namespace acda::app
