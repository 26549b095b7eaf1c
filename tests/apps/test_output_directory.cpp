// All-or-nothing output, end to end (apps/src/output_directory.hpp): an interrupted run (SIGINT, SIGTERM)
// leaves nothing of itself and an older run untouched; a second writer of the same directory is refused;
// a streamed file cut by a file-size limit is an error; a bad --out is refused before the work; standard
// output on a full disk is an error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "acda_process.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// The names in `directory`, hidden ones included.
std::set<std::string> entries(const fs::path& directory) {
  std::set<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory))
    names.insert(entry.path().filename().string());
  return names;
}

// Every file under `directory` with its content.
std::map<std::string, std::string> contents(const fs::path& directory) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(directory))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), directory).string()] = read_text(entry.path());
  return files;
}

// Waits (at most two minutes) until `directory` holds an entry whose name starts with `prefix`: the run has
// opened its output directory and is working.
bool appears(const fs::path& directory, const std::string& prefix) {
  for (int tick = 0; tick < 12000; ++tick) {
    std::error_code ignored;
    for (const fs::directory_entry& entry : fs::directory_iterator(directory, ignored))
      if (entry.path().filename().string().rfind(prefix, 0) == 0)
        return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Ends a background run by `signal`, which must be what ended it.
void interrupt(const AcdaSandbox& sandbox, pid_t run, int signal) {
  ASSERT_EQ(::kill(run, signal), 0);
  const int status = AcdaSandbox::finish(run);
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status << ": " << sandbox.captured_stderr();
  EXPECT_EQ(WTERMSIG(status), signal);
}

TEST(OutputDirectory, InterruptedReproduceLeavesNothingNotEvenTheDirectoriesItMade) {
  AcdaSandbox sandbox;
  const pid_t run = sandbox.start("reproduce --realizations 50 --no-plots --quiet --out results/liu2020");
  ASSERT_TRUE(appears(sandbox.work() / "results", ".liu2020.acda-"));
  interrupt(sandbox, run, SIGINT);
  EXPECT_EQ(entries(sandbox.work()), std::set<std::string>{});  // results/ was made by the run: removed
}

TEST(OutputDirectory, InterruptedRunLeavesTheOlderRunUntouched) {
  AcdaSandbox sandbox;
  ASSERT_EQ(sandbox.run("estimate --realizations 2 --quiet --out out").exit_status, 0);
  const auto before = contents(sandbox.work() / "out");
  ASSERT_TRUE(before.count("table1.csv"));
  const pid_t run = sandbox.start("estimate --realizations 100000 --quiet --out out");
  ASSERT_TRUE(appears(sandbox.work(), ".out.acda-"));
  interrupt(sandbox, run, SIGTERM);
  EXPECT_EQ(contents(sandbox.work() / "out"), before);
  EXPECT_EQ(entries(sandbox.work()), std::set<std::string>{"out"});  // no staging directory, no lock
}

TEST(OutputDirectory, ASecondWriterOfTheSameDirectoryIsRefusedNamingTheFirst) {
  AcdaSandbox sandbox;
  const pid_t first = sandbox.start("long-flight --hours 24 --out out");
  ASSERT_TRUE(appears(sandbox.work(), ".out.lock"));
  const AcdaResult second = sandbox.run("simulate --out out");
  EXPECT_EQ(second.exit_status, 2);
  EXPECT_EQ(second.out, "");
  EXPECT_THAT(second.err,
              HasSubstr("acda: error: --out = out: is being written by another acda run (process " +
                        std::to_string(first) + ")"));
  interrupt(sandbox, first, SIGTERM);
  EXPECT_EQ(entries(sandbox.work()), std::set<std::string>{});
  EXPECT_EQ(sandbox.run("simulate --out out").exit_status, 0);  // the lock went with the first run
}

TEST(OutputDirectory, ARunReplacesAnEarlierRunOfTheSameCommandWhole) {
  AcdaSandbox sandbox;
  ASSERT_EQ(sandbox.run("simulate --out out").exit_status, 0);
  write_text(sandbox.work() / "out/left-from-an-older-run.csv", "x\n");
  ASSERT_EQ(sandbox.run("simulate --seed 2 --out out").exit_status, 0);
  EXPECT_FALSE(fs::exists(sandbox.work() / "out/left-from-an-older-run.csv"));
  EXPECT_TRUE(fs::exists(sandbox.work() / "out/trajectory.csv"));
  EXPECT_EQ(entries(sandbox.work()), std::set<std::string>{"out"});
}

TEST(OutputDirectory, ADirectoryHoldingTheWorkingDirectoryIsNeverReplacedWhole) {
  AcdaSandbox sandbox;
  ASSERT_EQ(sandbox.run("simulate --out out").exit_status, 0);
  fs::create_directories(sandbox.work() / "out/sub");
  write_text(sandbox.work() / "out/sub/notes.txt", "mine\n");
  ASSERT_EQ(sandbox.run_under("cd out/sub &&", "simulate --seed 2 --out ..").exit_status, 0);
  EXPECT_EQ(read_text(sandbox.work() / "out/sub/notes.txt"),
            "mine\n");  // the shell's directory is still there
  EXPECT_TRUE(fs::exists(sandbox.work() / "out/trajectory.csv"));
}

TEST(OutputDirectory, ADirectoryTheUserMadeKeepsItsOtherFiles) {
  AcdaSandbox sandbox;
  fs::create_directory(sandbox.work() / "mine");
  write_text(sandbox.work() / "mine/notes.txt", "my notes\n");
  ASSERT_EQ(sandbox.run("simulate --out mine").exit_status, 0);
  ASSERT_EQ(sandbox.run("simulate --seed 2 --out mine").exit_status, 0);
  EXPECT_EQ(read_text(sandbox.work() / "mine/notes.txt"), "my notes\n");
  EXPECT_EQ(entries(sandbox.work() / "mine"),
            (std::set<std::string>{"notes.txt", "summary.json", "trajectory.csv"}));
}

TEST(OutputDirectory, AStreamedFileCutByTheFileSizeLimitIsAnErrorAndLeavesNothing) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run_under(
      "ulimit -f 64;",
      "long-flight --hours 0.2 --controllers oracle --estimators 'raw gps' --steps-csv --out new/lf");
  EXPECT_EQ(result.exit_status, 1);
  EXPECT_THAT(result.err, HasSubstr("acda: failed: cannot write new/lf/estimator_steps.csv: File too large"));
  EXPECT_EQ(entries(sandbox.work()), std::set<std::string>{});
}

TEST(OutputDirectory, AnOutputUnderARegularFileIsRefusedBeforeTheWork) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "blocker", "a file\n");
  const AcdaResult under = sandbox.run("estimate --realizations 100000 --out blocker/sub");
  EXPECT_EQ(under.exit_status, 2);
  EXPECT_EQ(under.err, "acda: error: --out = blocker/sub: must be a writable directory (" +
                           (sandbox.work() / "blocker").string() + " is a file)\n");  // no progress line
  const AcdaResult itself = sandbox.run("estimate --realizations 100000 --out blocker");
  EXPECT_EQ(itself.exit_status, 2);
  EXPECT_EQ(itself.err, "acda: error: --out = blocker: must be a directory: it is a file\n");
  EXPECT_EQ(entries(sandbox.work()), std::set<std::string>{"blocker"});
}

TEST(OutputDirectory, StandardOutputOnAFullDiskIsAnError) {
  AcdaSandbox sandbox;
  for (const char* arguments : {"config", "uq rule --dist uniform:0,1 --points 3", "list backends"}) {
    const AcdaResult result = sandbox.run_to("", arguments, "/dev/full");
    EXPECT_EQ(result.exit_status, 1) << arguments;
    EXPECT_THAT(result.err, HasSubstr("acda: failed: cannot write standard output: No space left on device"))
        << arguments;
  }
}

}  // namespace
}  // namespace acda::test
