#include "plot_runner.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <utility>

#include "embedded_files.hpp"

namespace acda::app {

namespace {

/// `text` as one single-quoted word of sh.
std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// The exit status of `command` run by sh (-1 when it could not run or was killed).
int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status))
    return -1;
  return WEXITSTATUS(status);
}

bool has_matplotlib(const std::string& python) {
  return run_shell(shell_quoted(python) + " -c 'import numpy, matplotlib' >/dev/null 2>&1") == 0;
}

/// The paper's order: "fig4_..." before "fig10_...", the others after the numbered figures, by name.
bool figure_order(const std::string& a, const std::string& b) {
  const auto number = [](const std::string& name) {
    return name.rfind("fig", 0) == 0 ? std::atoi(name.c_str() + 3) : 1000;
  };
  return std::make_pair(number(a), a) < std::make_pair(number(b), b);
}

}  // namespace

std::vector<std::string> python_candidates() {
  std::vector<std::string> candidates;
  if (const char* chosen = std::getenv("ACDA_PYTHON"); chosen != nullptr && *chosen != '\0')
    candidates.emplace_back(chosen);
  candidates.emplace_back("/usr/bin/python3");
  candidates.emplace_back("python3");
  return candidates;
}

PlotOutcome run_plot_script(const std::filesystem::path& out_dir) {
  PlotOutcome outcome;
  const std::filesystem::path script = out_dir / "plot_figures.py";
  {
    std::ofstream file(script, std::ios::binary);
    file << plot_script();
    if (!file) {
      outcome.message = "could not write " + script.string() + ": no figures";
      return outcome;
    }
  }
  for (const std::string& python : python_candidates()) {
    if (!has_matplotlib(python))
      continue;
    outcome.interpreter = python;
    break;
  }
  if (outcome.interpreter.empty()) {
    outcome.message =
        "no Python 3 with numpy and matplotlib (tried $ACDA_PYTHON, /usr/bin/python3, python3): "
        "tables written, figures not. Install Debian's python3-matplotlib (sudo apt-get install "
        "python3-matplotlib), then run: /usr/bin/python3 " +
        script.string() + " " + out_dir.string();
    return outcome;
  }
  const std::filesystem::path figures = out_dir / "figures";
  std::filesystem::create_directories(figures);
  for (const auto& entry : std::filesystem::directory_iterator(figures))  // none left from an earlier run
    if (entry.path().extension() == ".png")
      std::filesystem::remove(entry.path());
  const std::filesystem::path log = figures / "plot.log";
  outcome.ran = true;
  outcome.exit_status =
      run_shell(shell_quoted(outcome.interpreter) + " " + shell_quoted(script.string()) + " " +
                shell_quoted(out_dir.string()) + " >" + shell_quoted(log.string()) + " 2>&1");
  for (const auto& entry : std::filesystem::directory_iterator(figures))
    if (entry.path().extension() == ".png")
      outcome.figures.push_back(entry.path().filename().string());
  std::sort(outcome.figures.begin(), outcome.figures.end(), figure_order);
  outcome.message = std::to_string(outcome.figures.size()) + " figures by " + outcome.interpreter +
                    (outcome.exit_status == 0 ? ""
                                              : " (the script exited " + std::to_string(outcome.exit_status) +
                                                    ": see " + log.string() + ")");
  return outcome;
}

}  // namespace acda::app
