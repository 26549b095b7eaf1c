// The config loader and printer, called directly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "acda/control/antenna_controller.hpp"
#include "acda/sim/simulator.hpp"
#include "acda_process.hpp"
#include "config_equality.hpp"
#include "config_error.hpp"
#include "config_file.hpp"

namespace acda::app {
namespace {

using ::testing::HasSubstr;

// The ConfigFileError that parsing `text` (named "test.toml") throws; fails the test if none is thrown.
ConfigFileError parse_error_of(const std::string& text) {
  try {
    parse_config(text, "test.toml");
  } catch (const ConfigFileError& error) {
    return error;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ConfigFileError("", std::nullopt, InvalidArgument("", "", ""));
}

TEST(ConfigFile, EmptyDocumentGivesTheEmbeddedDefaults) {
  const Config config = parse_config("", "empty.toml");
  test::expect_same_config(Config{}, config);
  EXPECT_EQ(config.scenario.duration_s, 45.0);
  EXPECT_EQ(config.scenario.uavs[1].antenna.environment_shift_rad, -0.2);
}

TEST(ConfigFile, KeysSetTheirFieldsInTablesAndDottedForm) {
  const Config config = parse_config(R"(
duration_s = 10          # an integer is taken as a number of seconds
uav2.mobility.speed_min_mps = 11.5
[uav1]
initial_state = [1, -2.5, 0.25]
[uav1.gps]
denied_windows = [[5, 10.5], [8, 30]]
[uav1.antenna]
element_count = 6
)",
                                     "set.toml");
  const sim::Scenario& scenario = config.scenario;
  EXPECT_EQ(scenario.duration_s, 10.0);
  EXPECT_EQ(scenario.uavs[1].mobility.speed_min_mps, 11.5);
  EXPECT_EQ(scenario.uavs[0].mobility.speed_min_mps, sim::Scenario{}.uavs[0].mobility.speed_min_mps);
  EXPECT_EQ(scenario.uavs[0].initial_state, model::UavState(1.0, -2.5, 0.25));
  ASSERT_EQ(scenario.uavs[0].gps.denied_windows.size(), 2u);
  EXPECT_EQ(scenario.uavs[0].gps.denied_windows[0].begin_s, 5.0);
  EXPECT_EQ(scenario.uavs[0].gps.denied_windows[0].end_s, 10.5);
  EXPECT_EQ(scenario.uavs[0].gps.denied_windows[1].end_s, 30.0);
  EXPECT_TRUE(scenario.uavs[1].gps.denied_windows.empty());
  EXPECT_EQ(scenario.uavs[0].antenna.pattern.element_count, 6);
}

// A valid value other than the default, written as TOML, for the field of `key`.
std::string other_value_text(const ConfigKey& key) {
  // Names (strings) and the values whose "+ 0.25" would leave their range.
  static const std::map<std::string, std::string> special = {
      {"control.fitter", "\"newton\""},
      {"control.optimizer", "\"golden_section\""},
      {"control.backend", "\"unscented\""},
      {"control.covariance_mixing", "\"paper\""},
      {"control.branch_weighting", "\"prior\""},
      {"control.discount", "0.8"},
      {"control.control_phase_fit", "\"frozen\""},
      {"control.environment_parameters", "\"true\""},
      {"control.window_policy", "\"held\""},
      {"control.remote_antenna", "\"optimum\""},
      {"control.preset", "\"paper\""},
      {"uav1.mobility.speed_pdf", "\"beta:2,5,10,15\""},
      {"uav2.mobility.speed_pdf", "\"beta:2,5,10,15\""},
      {"uav1.mobility.process", "\"gauss-markov\""},
      {"uav2.mobility.process", "\"gauss-markov\""},
      {"uav1.mobility.curvature_pdf", "\"normal:0,0.02\""},
      {"uav2.mobility.curvature_pdf", "\"normal:0,0.02\""},
      {"network.mobility.speed_pdf", "\"beta:2,5,10,15\""},
      {"network.mobility.curvature_pdf", "\"normal:0,0.02\""},
      {"network.vertical.climb_rate_pdf", "\"normal:0,2\""},
      {"network.antenna.tilt_max_rad", "1.0"},
      {"network.fixed_shifts",  // one per antenna of the default swarm, 4 UAVs of 3
       "[[0.25, -0.05], [0.2, 0.0], [0.1, 0.05], [0.0, 0.0], [-0.1, 0.0], [-0.2, 0.01], [0.05, 0.0], [0.0, "
       "0.02], "
       "[0.0, 0.0], [0.0, 0.0], [0.3, 0.0], [-0.3, -0.1]]"}};
  if (const auto found = special.find(key.name); found != special.end())
    return found->second;
  Config config;
  std::ostringstream text;
  text.precision(17);
  std::visit(
      [&](const auto& value) {
        using Value = std::remove_pointer_t<std::decay_t<decltype(value)>>;
        if constexpr (std::is_same_v<Value, double>)
          text << *value + 0.25;
        if constexpr (std::is_same_v<Value, int>)
          text << *value + 1;
        if constexpr (std::is_same_v<Value, model::UavState>)
          text << "[" << (*value)[0] + 0.25 << ", " << (*value)[1] + 0.25 << ", " << (*value)[2] + 0.25
               << "]";
        if constexpr (std::is_same_v<Value, std::vector<model::TimeWindow>>)
          text << "[[1.5, 2.5]]";
      },
      key.field(config));
  return text.str();
}

TEST(ConfigFile, EveryKeySetsItsOwnFieldAndNoOther) {
  for (const ConfigKey& key : config_keys()) {
    if (key.name == "control.preset")
      continue;  // it sets what the other [control] keys start from: the next test
    const Config config = parse_config(key.name + " = " + other_value_text(key), "one_key.toml");
    for (const ConfigKey& other : config_keys())
      EXPECT_EQ(test::same_key_value(other, Config{}, config), other.name != key.name)
          << "setting " << key.name << ", field of " << other.name;
  }
}

TEST(ConfigFile, AManeuverProcessIsNamedFromItsRegistryAndWrittenBack) {
  const Config config = parse_config("[uav2.mobility]\nprocess = \"gauss-markov\"", "process.toml");
  EXPECT_EQ(config.scenario.uavs[1].maneuver_process->name(), "gauss-markov");
  EXPECT_EQ(config.scenario.uavs[0].maneuver_process->name(), "smooth-turn");  // the default
  EXPECT_THAT(format_config(config), ::testing::HasSubstr("process = 'gauss-markov'"));
  try {
    parse_config("[uav1.mobility]\nprocess = \"levy-flight\"", "bad.toml");
    FAIL() << "an unknown process was accepted";
  } catch (const ConfigFileError& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("uav1.mobility.process"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr("smooth-turn"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr("gauss-markov"));
  }
}

TEST(ConfigFile, ThePresetIsWhatTheOtherControlKeysStartFromWhereverItStands) {
  const studies::ControlSettings paper = studies::control_preset(studies::ControlPreset::kPaper);
  for (const char* text : {"[control]\npreset = \"paper\"\nbackend_points = 5",
                           "[control]\nbackend_points = 5\npreset = \"paper\""}) {
    const Config config = parse_config(text, "preset.toml");
    EXPECT_EQ(config.control.preset, studies::ControlPreset::kPaper);
    EXPECT_EQ(config.control.fitter, paper.fitter);
    EXPECT_EQ(config.control.covariance_mixing, paper.covariance_mixing);
    EXPECT_EQ(config.control.particle_filter_particles, paper.particle_filter_particles);
    EXPECT_EQ(config.control.backend_points, 5);  // the file's own key over the preset's
  }
  EXPECT_EQ(parse_config("", "none.toml").control.preset, studies::ControlPreset::kRecommended);
  EXPECT_THROW(parse_config("[control]\npreset = \"ours\"", "bad.toml"), ConfigFileError);
}

TEST(ConfigFile, ABetaSpeedPdfOfTheRemoteFlowsToTheSimulatorsDraws) {
  const Config config = parse_config("[uav2.mobility]\nspeed_pdf = \"beta:2,5,10,15\"", "beta.toml");
  ASSERT_NE(config.scenario.uavs[1].mobility.speed_pdf, nullptr);
  EXPECT_EQ(config.scenario.uavs[1].mobility.speed_pdf->describe(), "beta:2,5,10,15");
  EXPECT_EQ(config.scenario.uavs[0].mobility.speed_pdf, nullptr);  // UAV 1 keeps U[10, 15]
  // The remote's maneuvers over many flights (each flight's first maneuver and every change): their speeds'
  // mean is the beta's, 10 + 5 * 2/7 m/s, within 5 standard errors (sd 0.80 m/s), not U[10, 15]'s 12.5.
  control::HoldHeadingController hold[2];
  std::vector<double> speeds;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const sim::Realization flight = sim::simulate(config.scenario, seed, {&hold[0], &hold[1]});
    for (std::size_t k = 0; k < flight.steps.size(); ++k)
      if (k == 0 || flight.steps[k].maneuver[1].speed_mps != flight.steps[k - 1].maneuver[1].speed_mps)
        speeds.push_back(flight.steps[k].maneuver[1].speed_mps);
  }
  double mean = 0.0;
  for (const double v : speeds)
    mean += v / static_cast<double>(speeds.size());
  const double sd = std::sqrt(25.0 * 10.0 / (49.0 * 8.0));
  EXPECT_NEAR(mean, 10.0 + 10.0 / 7.0, 5.0 * sd / std::sqrt(static_cast<double>(speeds.size())));
  EXPECT_GT(speeds.size(), 500u);
}

TEST(ConfigFile, PrintedDefaultsLoadBackToTheSameScenario) {
  test::expect_same_config(Config{}, parse_config(format_config(Config{}), "printed.toml"));
}

TEST(ConfigFile, PrintedValuesLoadBackBitForBit) {
  Config config;
  config.scenario.rssi_noise_std_db = 0.1 + 0.2;  // not the shortest decimal 0.3
  config.scenario.link.carrier_frequency_hz = 2.4e9;
  config.scenario.uavs[0].initial_state = model::UavState(1.0 / 3.0, -1e-300, -3.0);
  config.scenario.uavs[1].gps.denied_windows = {{0.1, 7.0 / 3.0}, {40.0, 44.5}};
  config.scenario.uavs[1].antenna.pattern.element_count = 12;
  config.scenario.validate();
  test::expect_same_config(config, parse_config(format_config(config), "printed.toml"));
}

TEST(ConfigFile, PrintsEveryKeyOnceUnderItsTableWithItsDocAbove) {
  const std::string printed = format_config(Config{});
  for (const ConfigKey& key : config_keys()) {
    const std::string table_header = "[" + key.table() + "]\n";
    const std::size_t table_at = key.table().empty() ? 0 : printed.find(table_header);
    ASSERT_NE(table_at, std::string::npos) << key.name;
    const std::string line = "# " + key.doc + "\n" + key.leaf() + " = ";
    EXPECT_NE(printed.find(line, table_at), std::string::npos) << key.name;
  }
  EXPECT_THAT(printed, HasSubstr("\nstep_s = 1.0\n"));
  EXPECT_THAT(printed, HasSubstr("\ninitial_state = [40.0, 0.0, 0.0]\n"));
  EXPECT_THAT(printed, HasSubstr("\nenvironment_shift_rad = 0.3\n"));
}

TEST(ConfigFile, UnknownKeySuggestsTheClosestSpelling) {
  const ConfigFileError error = parse_error_of("\n[uav1.mobility]\nsped_min_mps = 3\n");
  EXPECT_EQ(error.field(), "uav1.mobility.sped_min_mps");
  EXPECT_EQ(error.file(), "test.toml");
  EXPECT_EQ(error.line(), 3);
  EXPECT_EQ(error.value(), "3");
  EXPECT_THAT(error.what(),
              HasSubstr("test.toml:3: uav1.mobility.sped_min_mps = 3: unknown key; did you mean "
                        "uav1.mobility.speed_min_mps?"));
}

TEST(ConfigFile, KeyInTheWrongTableSuggestsWhereItBelongs) {
  const ConfigFileError error = parse_error_of("speed_min_mps = 3.5");
  EXPECT_EQ(error.field(), "speed_min_mps");
  EXPECT_THAT(error.allowed(), HasSubstr("uav1.mobility.speed_min_mps or uav2.mobility.speed_min_mps"));
}

TEST(ConfigFile, UnknownKeyFarFromAnyHasNoSuggestion) {
  const ConfigFileError error = parse_error_of("[weather]\nwind_mps = 3");
  EXPECT_EQ(error.field(), "weather");
  EXPECT_THAT(error.allowed(), Not(HasSubstr("did you mean")));
}

struct WrongType {
  std::string text, field, value, allowed;
  friend std::ostream& operator<<(std::ostream& out, const WrongType& c) { return out << c.text; }
};

class ConfigFileWrongType : public ::testing::TestWithParam<WrongType> {};

TEST_P(ConfigFileWrongType, NamesKeyValueAndExpectedKind) {
  const ConfigFileError error = parse_error_of(GetParam().text);
  EXPECT_EQ(error.field(), GetParam().field);
  EXPECT_EQ(error.value(), GetParam().value);
  EXPECT_THAT(error.allowed(), HasSubstr(GetParam().allowed));
  EXPECT_EQ(error.line(), 1);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ConfigFileWrongType,
    ::testing::Values(
        WrongType{"duration_s = \"long\"", "duration_s", "'long'", "must be a number"},
        WrongType{"step_s = true", "step_s", "true", "must be a number"},
        WrongType{"uav1.antenna.element_count = 8.5", "uav1.antenna.element_count", "8.5",
                  "must be an integer"},
        WrongType{"uav2.initial_state = [1, 2]", "uav2.initial_state", "[1, 2]", "array of 3 numbers"},
        WrongType{"uav1.gps.denied_windows = [[1]]", "uav1.gps.denied_windows", "[[1]]",
                  "[begin_s, end_s] pairs"},
        WrongType{"uav1.gps.denied_windows = 5", "uav1.gps.denied_windows", "5", "[begin_s, end_s] pairs"},
        WrongType{"link = 5", "link", "5", "must be a table"}));

struct OutOfRange {
  std::string text, field;
  int line;
  friend std::ostream& operator<<(std::ostream& out, const OutOfRange& c) { return out << c.text; }
};

class ConfigFileOutOfRange : public ::testing::TestWithParam<OutOfRange> {};

TEST_P(ConfigFileOutOfRange, IsRejectedByValidateWithFileAndLine) {
  const ConfigFileError error = parse_error_of(GetParam().text);
  EXPECT_EQ(error.field(), GetParam().field);
  EXPECT_EQ(error.file(), "test.toml");
  EXPECT_EQ(error.line(), GetParam().line);
  EXPECT_THAT(error.what(),
              HasSubstr("test.toml:" + std::to_string(GetParam().line) + ": " + GetParam().field));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ConfigFileOutOfRange,
    ::testing::Values(
        OutOfRange{"duration_s = 45\n[uav2.mobility]\nspeed_min_mps = -1", "uav2.mobility.speed_min_mps", 3},
        OutOfRange{"[uav1.mobility]\nspeed_min_mps = 14\nspeed_max_mps = 12", "uav1.mobility.speed_min_mps",
                   2},
        OutOfRange{"step_s = 0", "step_s", 1}, OutOfRange{"step_s = -1.0", "step_s", 1},
        OutOfRange{"rssi_noise_std_db = 0", "rssi_noise_std_db", 1},
        OutOfRange{"\nuav2.gps.noise_std_m = -0.5", "uav2.gps.noise_std_m", 2},
        OutOfRange{"uav1.initial_state = [0, nan, 0]", "uav1.initial_state[1]", 1},
        OutOfRange{"uav1.gps.denied_windows = [[1, 2],\n [5, inf]]", "uav1.gps.denied_windows[1].end_s", 2},
        OutOfRange{"[control]\nlobe_amplitude_rad = 2", "control.lobe_amplitude_rad", 2},
        OutOfRange{"[control]\nlobe_bearing_sigmas = -1", "control.lobe_bearing_sigmas", 2},
        OutOfRange{"[control]\nopening_lobe_steps = -1", "control.opening_lobe_steps", 2},
        OutOfRange{"[control]\nopening_lobe_amplitude_rad = 1.6", "control.opening_lobe_amplitude_rad", 2},
        OutOfRange{"[control]\nprobe_amplitude_rad = 2", "control.probe_amplitude_rad", 2},
        OutOfRange{"[control]\nparticle_filter_particles = -1", "control.particle_filter_particles", 2},
        OutOfRange{"[control]\nenvironment_parameters = \"guessed\"", "control.environment_parameters", 2}));

TEST(ConfigFile, OutOfRangeDefaultNamedWithoutLineWhenTheUserDidNotWriteIt) {
  // speed_max below the default speed_min: validate names speed_min_mps, which the file does not hold.
  const ConfigFileError error = parse_error_of("uav1.mobility.speed_max_mps = 5");
  EXPECT_EQ(error.field(), "uav1.mobility.speed_min_mps");
  EXPECT_EQ(error.line(), std::nullopt);
  EXPECT_THAT(error.what(), HasSubstr("test.toml: uav1.mobility.speed_min_mps = 10"));
}

TEST(ConfigFile, SyntaxErrorNamesFileLineAndText) {
  const ConfigFileError error = parse_error_of("duration_s = 45\nstep_s = = 1\n");
  EXPECT_EQ(error.line(), 2);
  EXPECT_THAT(error.what(), HasSubstr("test.toml:2: TOML syntax error: "));
  EXPECT_THAT(error.what(), HasSubstr("in `step_s = = 1`"));
}

TEST(ConfigFile, MissingFileIsNamed) {
  try {
    load_config_file("/nonexistent/acda.toml");
    FAIL() << "no error";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "--config");
    EXPECT_EQ(error.value(), "/nonexistent/acda.toml");
  }
}

TEST(ConfigFile, LoadsAFileAndNamesItInMessages) {
  test::AcdaSandbox sandbox;
  const std::string path = (sandbox.work() / "run.toml").string();
  test::write_text(path, "step_s = 0.5\n");
  EXPECT_EQ(load_config_file(path).scenario.step_s, 0.5);
  test::write_text(path, "step_s = 0.0\n");
  try {
    load_config_file(path);
    FAIL() << "no error";
  } catch (const ConfigFileError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_THAT(error.what(), HasSubstr(path + ":1: step_s = 0"));
  }
}

}  // namespace
}  // namespace acda::app
