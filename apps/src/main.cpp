// acda: the command line of the framework. Subcommands live in command_*.cpp (see commands.hpp).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "acda/error.hpp"
#include "acda/solvers/register.hpp"
#include "commands.hpp"
#include "interrupt_cleanup.hpp"
#include "processes.hpp"

namespace {

// Standard output flushed and checked: `acda config > f.toml` on a full disk must not exit 0.
int with_standard_output_checked(int status) {
  std::cout.flush();
  if (std::fflush(stdout) == 0 && !std::ferror(stdout) && std::cout)
    return status;
  std::cerr << "acda: failed: cannot write standard output: " << std::strerror(errno) << "\n";
  return status == 0 ? 1 : status;
}

int run(int argc, char** argv) {
  acda::solvers::register_solvers();  // the solver back-ends of this build, by name
  CLI::App app;
  acda::app::add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every command-line error exits 2, as a bad config does.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const acda::InvalidArgument& e) {
    std::cerr << "acda: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "acda: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const acda::app::InterruptWatcher interrupts;           // first: every later thread blocks the signals
  const acda::app::ProcessSession processes(argc, argv);  // MPI_Init when built with MPI
  return with_standard_output_checked(run(argc, argv));
}
