// Bad input to `acda simulate` and `acda config`, end to end: exit status 2, a message naming the file, the
// key and the value, and no output file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "acda_process.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;

struct BadConfig {
  std::string name;     ///< the case, for the test's name
  std::string text;     ///< the config file
  std::string message;  ///< what stderr must hold besides "acda: error: bad.toml"
};

class BadConfigFile : public ::testing::TestWithParam<BadConfig> {
 protected:
  // Runs `acda <command> --config bad.toml ...`, bad.toml holding the case's text; checks what every such
  // run must show: exit status 2, nothing on stdout, the file and the case's message on stderr.
  void expect_rejected(const std::string& arguments) {
    write_text(sandbox_.work() / "bad.toml", GetParam().text);
    const AcdaResult result = sandbox_.run(arguments);
    EXPECT_EQ(result.exit_status, 2) << arguments;
    EXPECT_EQ(result.out, "") << arguments;
    EXPECT_THAT(result.err, HasSubstr("acda: error: bad.toml:")) << arguments;
    EXPECT_THAT(result.err, HasSubstr(GetParam().message)) << arguments;
  }
  AcdaSandbox sandbox_;
};

TEST_P(BadConfigFile, SimulateExits2NamingFileKeyValueAndWritesNothing) {
  expect_rejected("simulate --config bad.toml --out out");
  EXPECT_FALSE(std::filesystem::exists(sandbox_.work() / "out"));
}

TEST_P(BadConfigFile, ConfigCommandExits2AndPrintsNothing) {
  expect_rejected("config --config bad.toml");
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadConfigFile,
    ::testing::Values(
        BadConfig{"UnknownKey", "[uav2.mobility]\nspeed_minimum_mps = 12\n",
                  "2: uav2.mobility.speed_minimum_mps = 12: unknown key; did you mean "
                  "uav2.mobility.speed_min_mps?"},
        BadConfig{"WrongType", "duration_s = \"45 s\"\n", "1: duration_s = '45 s': must be a number"},
        BadConfig{"NegativeSpeed", "uav1.mobility.speed_min_mps = -3\n",
                  "1: uav1.mobility.speed_min_mps = -3: must be in (0, 300]"},
        BadConfig{"SpeedMinAboveMax", "[uav2.mobility]\nspeed_max_mps = 11\nspeed_min_mps = 12.5\n",
                  "3: uav2.mobility.speed_min_mps = 12.5"},
        BadConfig{"ZeroStep", "step_s = 0\n", "1: step_s = 0: must be in (0, 60]"},
        BadConfig{"NegativeStep", "step_s = -0.5\n", "1: step_s = -0.5: must be in (0, 60]"},
        BadConfig{"ZeroRssiNoise", "rssi_noise_std_db = 0.0\n",
                  "1: rssi_noise_std_db = 0: must be in (0, 30]"},
        BadConfig{"NegativeGpsNoise", "\n\nuav2.gps.noise_std_m = -1\n",
                  "3: uav2.gps.noise_std_m = -1: must be in (0, 1000]"},
        BadConfig{"MisspeltTable", "[uav1.mobilty]\nspeed_min_mps = 3\n",
                  "1: uav1.mobilty = a table: unknown table; did you mean [uav1.mobility]?"},
        BadConfig{"MalformedToml", "[uav1.mobility\nspeed_min_mps = 3\n", "1: TOML syntax error"},
        // Counts: a step count past the int range (it wrapped to 45 steps), an integer key past it, a sample
        // count past its backend's range, named by the key the user wrote.
        BadConfig{
            "StepCountPastTheIntegerRange", "duration_s = 1e7\nstep_s = 0.001\n",
            "1: duration_s = 10000000: is 10000000000 steps of step_s = 0.001: at most 2147483647 steps"},
        BadConfig{
            "IntegerKeyPastTheIntegerRange", "[estimation]\nparticle_count = 99999999999\n",
            "2: estimation.particle_count = 99999999999: must be an integer in [-2147483648, 2147483647]"},
        BadConfig{"MonteCarloPointsPastTheirRange", "[estimation]\nmonte_carlo_points = 2000000000\n",
                  "2: estimation.monte_carlo_points = 2000000000: must be in [1, 10^9]"},
        // Keys that contradict the flight, each message naming the key it contradicts.
        BadConfig{"StepLongerThanTheFlight", "step_s = 60.0\n",
                  "1: step_s = 60: must not exceed duration_s = 45"},
        BadConfig{
            "DeniedWindowAfterTheFlight", "[uav2.gps]\ndenied_windows = [[100.0, 200.0]]\n",
            "2: uav2.gps.denied_windows[0] = [100, 200]: needs begin_s < duration_s = 45: it begins after "
            "the flight ends"},
        BadConfig{
            "DeniedWindowAtNegativeTimes", "[uav1.gps]\ndenied_windows = [[-20.0, -10.0]]\n",
            "2: uav1.gps.denied_windows[0] = [-20, -10]: needs begin_s >= 0: the flight starts at t = 0 s"},
        BadConfig{
            "FixedShiftsNotPairs", "[network]\nfixed_shifts = [0.1, 0.0]\n",
            "2: network.fixed_shifts = [0.1, 0.0]: must be an array of [azimuth_rad, elevation_rad] pairs "
            "of numbers"},
        BadConfig{"FixedShiftsNotOnePerAntenna", "[network]\nfixed_shifts = [[0.1, 0.0]]\n",
                  "2: network.fixed_shifts = 1 shifts: one per antenna: 12, or none"},
        BadConfig{"BackendPointsPastTheBackendsRange",
                  "[control]\nbackend = \"monte-carlo\"\nbackend_points = 2000000000\n",
                  "3: control.backend_points = 2000000000: must be in [1, 10^9]"}),
    [](const ::testing::TestParamInfo<BadConfig>& info) { return info.param.name; });

TEST(BadInput, MissingConfigFileIsNamed) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("simulate --config missing.toml --out out");
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_THAT(result.err, HasSubstr("acda: error: --config = missing.toml: must name a readable TOML file"));
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out"));
}

// A seed is a decimal integer in [0, 2^64 - 1] on every command: a sign, another base, a fraction, an
// exponent or a value past the range is refused before anything runs (a wrapped or saturated seed ran another
// flight).
TEST(BadInput, SeedsOutsideTheirRangeOrNotDecimalAreRefusedOnEveryCommand) {
  AcdaSandbox sandbox;
  for (const char* command : {"simulate", "control", "estimate", "reproduce", "long-flight"})
    for (const char* seed :
         {"-1", "18446744073709551616", "99999999999999999999999", "0x10", "1e3", "+5", "1.5"}) {
      const AcdaResult result = sandbox.run(std::string(command) + " --seed " + seed + " --out out");
      EXPECT_EQ(result.exit_status, 2) << command << " --seed " << seed;
      EXPECT_THAT(result.err, HasSubstr(std::string("--seed: ") + seed +
                                        " is not a decimal integer in [0, 18446744073709551615]"))
          << command;
      EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out")) << command << " --seed " << seed;
    }
  const AcdaResult largest = sandbox.run("simulate --seed 18446744073709551615 --out out");
  ASSERT_EQ(largest.exit_status, 0) << largest.err;
  EXPECT_THAT(largest.out, HasSubstr("seed 18446744073709551615,"));
}

// A block of seeds that would wrap past 2^64 - 1 (realisation r has seed + r) is refused, naming --seed.
TEST(BadInput, SeedBlocksThatWouldWrapAreRefused) {
  AcdaSandbox sandbox;
  for (const char* command : {"estimate", "control", "reproduce"}) {
    const AcdaResult result =
        sandbox.run(std::string(command) + " --seed 18446744073709551615 --realizations 2 --out out");
    EXPECT_EQ(result.exit_status, 2) << command;
    EXPECT_THAT(result.err, HasSubstr("--seed = 18446744073709551615: with 2 realisations the last seed "
                                      "would pass 2^64 - 1 = 18446744073709551615: at most "
                                      "18446744073709551614"))
        << command;
    EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out")) << command;
  }
}

// Counts whose memory exceeds the machine's are refused before the run, naming the key and the memory (each
// case needs far more than a test machine has: it is skipped on one that could hold it).
TEST(BadInput, CountsBeyondTheMachinesMemoryAreRefusedNamingTheKey) {
  const double memory =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  struct Case {
    const char* text;
    const char* message;
    double bytes;  ///< a lower bound of what the count needs
  };
  const Case cases[] = {
      {"duration_s = 1e7\nstep_s = 0.005\n",
       "1: duration_s = 10000000: a realisation's step records and traces (2000000000 steps) would take "
       "about",
       2e9 * 200.0},
      {"[estimation]\nparticle_count = 2000000000\n",
       "2: estimation.particle_count = 2000000000: the particle filter's particles would take about",
       2e9 * 120.0},
      {"[control]\nparticle_filter_particles = 2000000000\n",
       "2: control.particle_filter_particles = 2000000000: the hand-over particle filter's particles would "
       "take "
       "about",
       2e9 * 120.0}};
  AcdaSandbox sandbox;
  for (const Case& c : cases) {
    if (memory >= c.bytes)
      GTEST_SKIP() << "this machine could hold " << c.text;
    write_text(sandbox.work() / "big.toml", c.text);
    const AcdaResult result = sandbox.run("config --config big.toml");
    EXPECT_EQ(result.exit_status, 2) << c.text;
    EXPECT_THAT(result.err, HasSubstr(c.message)) << c.text;
    EXPECT_THAT(result.err, HasSubstr("of memory")) << c.text;
  }
}

// Table II's keys that contradict the flight are refused when Table II runs on it (other commands do not use
// them): no step left to average, no step left for the learned controllers' control phase.
TEST(BadInput, TableTwoKeysThatContradictTheFlightAreRefused) {
  AcdaSandbox sandbox;
  const std::pair<const char*, const char*> cases[] = {
      {"[control]\nmetrics_from_step = 45\n",
       "control.metrics_from_step = 45: must be below the flight's 45 steps (duration_s = 45, step_s = 1)"},
      {"duration_s = 10.0\n",
       "control.learning_duration_s = 15: must be at most the last step's time, 9 s (duration_s = 10): a "
       "learned controller's control phase would never run"}};
  for (const auto& [text, message] : cases) {
    write_text(sandbox.work() / "bad.toml", text);
    const AcdaResult result = sandbox.run("control --config bad.toml --realizations 2 --out out");
    EXPECT_EQ(result.exit_status, 2) << text;
    EXPECT_THAT(result.err, HasSubstr(message)) << text;
    EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out")) << text;
  }
  write_text(sandbox.work() / "short.toml", "duration_s = 10.0\n");  // no learned controller: it runs
  EXPECT_EQ(sandbox.run("estimate --config short.toml --realizations 1 --out out").exit_status, 0);
}

// --config on what is not a regular file is refused before it is opened: a FIFO used to block for ever, a
// directory given to uq compare was ignored.
TEST(BadInput, ConfigThatIsNotARegularFileIsRefused) {
  AcdaSandbox sandbox;
  ASSERT_EQ(mkfifo((sandbox.work() / "fifo").c_str(), 0600), 0);
  std::filesystem::create_directory(sandbox.work() / "directory");
  for (const char* path : {"fifo", "directory"})
    for (const char* command : {"simulate", "uq compare"}) {
      const AcdaResult result = sandbox.run(std::string(command) + " --config " + path + " --out out");
      EXPECT_EQ(result.exit_status, 2) << command << " " << path;
      EXPECT_THAT(result.err, HasSubstr(std::string("--config = ") + path +
                                        ": must name a readable TOML file (a regular file)"))
          << command;
      EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out")) << command << " " << path;
    }
}

TEST(BadInput, FailedRunLeavesEarlierOutputUntouched) {
  AcdaSandbox sandbox;
  ASSERT_EQ(sandbox.run("simulate --out out").exit_status, 0);
  const std::string trajectory = read_text(sandbox.work() / "out/trajectory.csv");
  const std::string summary = read_text(sandbox.work() / "out/summary.json");
  write_text(sandbox.work() / "bad.toml", "step_s = 0\n");
  EXPECT_EQ(sandbox.run("simulate --config bad.toml --seed 9 --out out").exit_status, 2);
  EXPECT_EQ(read_text(sandbox.work() / "out/trajectory.csv"), trajectory);
  EXPECT_EQ(read_text(sandbox.work() / "out/summary.json"), summary);
  // The two files and the mark that says which command wrote the directory (output_directory.hpp).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(sandbox.work() / "out"), {}), 3);
}

TEST(BadInput, UnwritableOutputDirectoryIsNamed) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "blocker", "a file, not a directory");
  const AcdaResult result = sandbox.run("simulate --out blocker/run");
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_THAT(result.err, HasSubstr("acda: error: --out = blocker/run: must be a writable directory"));
}

// 2^32 + 5 must not wrap to steps = 5 in an int: it is out of range, refused before anything runs.
TEST(BadInput, UqCompareSettingOutsideTheIntegerRangeIsRefused) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "big.toml", "steps = 4294967301\n");
  const AcdaResult result = sandbox.run("uq compare --config big.toml --out out");
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_THAT(result.err, HasSubstr("steps"));
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out"));
}

// Writes `text` into `file` and runs `arguments`: exit status 2, nothing on standard output, `message` on
// standard error.
void expect_refused(const AcdaSandbox& sandbox, const std::string& file, const std::string& text,
                    const std::string& arguments, const std::string& message) {
  write_text(sandbox.work() / file, text);
  const AcdaResult result = sandbox.run(arguments);
  EXPECT_EQ(result.exit_status, 2) << arguments;
  EXPECT_EQ(result.out, "") << arguments;
  EXPECT_THAT(result.err, HasSubstr(message)) << arguments;
}

// The remote estimators' pdfs of a new maneuver too narrow for a Gauss rule, named by the keys that made
// them.
TEST(BadInput, NewManeuverPdfTooNarrowForItsGaussRuleNamesTheKey) {
  AcdaSandbox sandbox;
  expect_refused(
      sandbox, "narrow.toml", "[uav2.mobility]\ncurvature_std_per_m = 1e-13\n",
      "estimate --config narrow.toml --realizations 1 --out out",
      "acda: error: narrow.toml:2: uav2.mobility.curvature_std_per_m = 1e-13: the remote estimators' "
      "pdf of a new maneuver: normal.sigma = 1e-13: sigma = 1e-13 must be in [1e-12, 1e100]");
  expect_refused(sandbox, "narrow.toml",
                 "[uav1.mobility]\nspeed_min_mps = 12.0\nspeed_max_mps = 12.000000000001\n",
                 "control --config narrow.toml --realizations 1 --out out",
                 "acda: error: narrow.toml:3: uav1.mobility.speed_max_mps = 12.000000000001: the remote "
                 "estimators' pdf of a new maneuver: uniform.[lower, upper]");
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out"));
}

// --hours replaces duration_s: a duration out of range is named by the option that set it.
TEST(BadInput, LongFlightHoursOutOfRangeNameTheOption) {
  AcdaSandbox sandbox;
  const AcdaResult steps = sandbox.run("long-flight --hours 3000 --out lf");
  EXPECT_EQ(steps.exit_status, 2);
  EXPECT_THAT(steps.err,
              HasSubstr("acda: error: --hours = 3000: duration_s = 10800000: must be in (0, 10000000]"));
  for (const char* hours : {"inf", "nan", "-2"}) {
    const AcdaResult bad = sandbox.run(std::string("long-flight --hours ") + hours + " --out lf");
    EXPECT_EQ(bad.exit_status, 2) << hours;
    EXPECT_THAT(bad.err, HasSubstr("must be a positive number of hours")) << hours;
  }
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "lf"));
}

// Messages in the words the user typed: the distribution text first, then which of its parameters.
TEST(BadInput, UqRuleOnParametersOutOfDoublePrecisionNamesTheTextTyped) {
  AcdaSandbox sandbox;
  const AcdaResult shape = sandbox.run("uq rule --dist beta:1e300,1");
  EXPECT_EQ(shape.exit_status, 2);
  EXPECT_EQ(shape.out, "");
  EXPECT_EQ(
      shape.err,
      "acda: error: --dist = beta:1e300,1: beta.a = 1.0000000000000001e+300: must be in [1e-6, 1e12]\n");
  const AcdaResult width = sandbox.run("uq rule --dist uniform:-1e308,1e308");
  EXPECT_EQ(width.exit_status, 2);
  EXPECT_THAT(width.err,
              HasSubstr("acda: error: --dist = uniform:-1e308,1e308: uniform.lower = -1e+308: must be "
                        "in [-1e100, 1e100]"));
}

TEST(BadInput, UqCompareSettingsErrorsNameTheFileAndLine) {
  AcdaSandbox sandbox;
  expect_refused(sandbox, "settings.toml", "steps = 3\nsped = \"uniform:1,2\"\n",
                 "uq compare --config settings.toml --out out",
                 "acda: error: settings.toml:2: sped = 'uniform:1,2': unknown key; allowed: speed,");
  expect_refused(sandbox, "settings.toml", "\nsteps = -3\n", "uq compare --config settings.toml --out out",
                 "acda: error: settings.toml:2: steps = -3: must be in [0, 1000]");
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out"));
}

}  // namespace
}  // namespace acda::test
