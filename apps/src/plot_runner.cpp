#include "plot_runner.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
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

/// The exit status of `command` run by sh (-1 when it could not run or was killed). The child starts with
/// no signal blocked, whatever this process blocks (interrupt_cleanup.hpp), so an interrupt reaches it.
int run_shell(const std::string& command) {
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  const char* arguments[] = {"sh", "-c", command.c_str(), nullptr};
  pid_t child = 0;
  const int error =
      posix_spawn(&child, "/bin/sh", nullptr, &attributes, const_cast<char* const*>(arguments), environ);
  posix_spawnattr_destroy(&attributes);
  if (error != 0)
    return -1;
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
    if (errno != EINTR)
      return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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

PlotOutcome run_plot_script(const std::filesystem::path& out_dir, const std::filesystem::path& shown_dir) {
  PlotOutcome outcome;
  const std::filesystem::path script = out_dir / "plot_figures.py";
  {
    std::ofstream file(script, std::ios::binary);
    file << plot_script();
    if (!file) {
      outcome.message = "could not write " + (shown_dir / "plot_figures.py").string() + ": no figures";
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
        (shown_dir / "plot_figures.py").string() + " " + shown_dir.string();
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
  outcome.message =
      std::to_string(outcome.figures.size()) + " figures by " + outcome.interpreter +
      (outcome.exit_status == 0 ? ""
                                : " (the script exited " + std::to_string(outcome.exit_status) + ": see " +
                                      (shown_dir / "figures" / "plot.log").string() + ")");
  return outcome;
}

}  // namespace acda::app
