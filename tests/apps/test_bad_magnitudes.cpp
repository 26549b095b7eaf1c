// Physically absurd magnitudes (issue 18), end to end: a value outside its key's range -- one case per family
// of keys -- exits 2 with a message naming the file, the key, the value and the range, and writes nothing;
// the range is the one `acda config` prints in the key's comment.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "acda_process.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;

struct BadMagnitude {
  std::string name;     ///< the case, for the test's name
  std::string command;  ///< the command that runs it
  std::string text;     ///< the config file
  std::string message;  ///< "<line>: <key> = <value>: must be in <range>"
};

class AbsurdMagnitude : public ::testing::TestWithParam<BadMagnitude> {};

TEST_P(AbsurdMagnitude, Exits2NamingKeyValueAndRangeAndWritesNothing) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "bad.toml", GetParam().text);
  const AcdaResult result = sandbox.run(GetParam().command + " --config bad.toml --out out");
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_EQ(result.out, "");
  EXPECT_THAT(result.err, HasSubstr("acda: error: bad.toml:" + GetParam().message));
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out"));
}

INSTANTIATE_TEST_SUITE_P(
    Families, AbsurdMagnitude,
    ::testing::Values(
        // Radio link.
        BadMagnitude{"TxPower", "simulate", "[link]\ntx_power_dbm = 1e308\n",
                     "2: link.tx_power_dbm = 1e+308: must be in [-50, 60]"},
        BadMagnitude{"CarrierFrequency", "estimate", "link.carrier_frequency_hz = 1e15\n",
                     "1: link.carrier_frequency_hz = 1000000000000000: must be in [1000000, 300000000000]"},
        BadMagnitude{"MinDistance", "simulate", "link.min_distance_m = 1e9\n",
                     "1: link.min_distance_m = 1000000000: must be in (0, 1000]"},
        BadMagnitude{"RssiNoise", "control", "rssi_noise_std_db = 1e308\n",
                     "1: rssi_noise_std_db = 1e+308: must be in (0, 30]"},
        // Time.
        BadMagnitude{"Duration", "simulate", "duration_s = 4294967341.0\n",
                     "1: duration_s = 4294967341: must be in (0, 10000000]"},
        BadMagnitude{"Step", "simulate", "duration_s = 1000.0\nstep_s = 100.0\n",
                     "2: step_s = 100: must be in (0, 60]"},
        BadMagnitude{"DeniedWindowEnd", "simulate", "[uav2.gps]\ndenied_windows = [[10.0, 1e308]]\n",
                     "2: uav2.gps.denied_windows[0].end_s = 1e+308: must be in [0, 10000000]"},
        // Positions and headings.
        BadMagnitude{"Position", "simulate", "[uav1]\ninitial_state = [1e308, 0.0, 0.0]\n",
                     "2: uav1.initial_state[0] = 1e+308: must be in [-100000, 100000]"},
        BadMagnitude{"Heading", "estimate", "[uav2]\ninitial_state = [40.0, 0.0, 1e20]\n",
                     "2: uav2.initial_state[2] = 1e+20: must be in [-4 pi, 4 pi]"},
        BadMagnitude{"AntennaHeading", "simulate", "uav1.antenna_initial_heading_rad = -1e20\n",
                     "1: uav1.antenna_initial_heading_rad = -1e+20: must be in [-4 pi, 4 pi]"},
        BadMagnitude{"AntennaRate", "simulate", "uav2.antenna_max_rate_radps = 1e6\n",
                     "1: uav2.antenna_max_rate_radps = 1000000: must be in (0, 10 pi]"},
        // Mobility.
        BadMagnitude{"Speed", "simulate", "[uav1.mobility]\nspeed_max_mps = 1e308\n",
                     "2: uav1.mobility.speed_max_mps = 1e+308: must be in (0, 300]"},
        BadMagnitude{"CurvatureSpread", "estimate", "[uav2.mobility]\ncurvature_std_per_m = 1e6\n",
                     "2: uav2.mobility.curvature_std_per_m = 1000000: must be in [0, 1]"},
        BadMagnitude{"CurvatureMean", "simulate", "uav1.mobility.curvature_mean_per_m = -5.0\n",
                     "1: uav1.mobility.curvature_mean_per_m = -5: must be in [-1, 1]"},
        BadMagnitude{"SwitchRate", "simulate",
                     "duration_s = 45.0\nstep_s = 0.001\nuav1.mobility.switch_rate_per_s = 1e3\n",
                     "3: uav1.mobility.switch_rate_per_s = 1000: must be in [0, 100]"},
        BadMagnitude{"SpeedPdfMean", "simulate", "uav2.mobility.speed_pdf = \"uniform:0,1e6\"\n",
                     "1: uav2.mobility.speed_pdf = uniform:0,1000000: its mean 500000 must be in (0, 300]"},
        BadMagnitude{"CurvaturePdfSpread", "simulate", "uav1.mobility.curvature_pdf = \"normal:0,1e6\"\n",
                     "1: uav1.mobility.curvature_pdf = normal:0,1000000: its standard deviation 1000000 "
                     "must be at most 1"},
        // Antenna.
        BadMagnitude{"ElementCount", "simulate", "[uav1.antenna]\nelement_count = 1000000000\n",
                     "2: uav1.antenna.element_count = 1000000000: must be in [1, 256]"},
        BadMagnitude{"ElementSpacing", "simulate", "uav2.antenna.element_spacing_wavelengths = 1e5\n",
                     "1: uav2.antenna.element_spacing_wavelengths = 100000: must be in (0, 2]"},
        BadMagnitude{"Gain", "control", "[uav2.antenna]\ngain_max_dbi = 1e308\n",
                     "2: uav2.antenna.gain_max_dbi = 1e+308: must be in [-50, 50]"},
        BadMagnitude{"EnvironmentShift", "simulate", "uav1.antenna.environment_shift_rad = 1e20\n",
                     "1: uav1.antenna.environment_shift_rad = 1e+20: must be in [-pi, pi]"},
        // Measurements and estimators.
        BadMagnitude{"GpsNoise", "estimate", "uav2.gps.noise_std_m = 1e308\n",
                     "1: uav2.gps.noise_std_m = 1e+308: must be in (0, 1000]"},
        BadMagnitude{"InitialPositionSpread", "estimate", "[estimation]\ninitial_position_std_m = 1e308\n",
                     "2: estimation.initial_position_std_m = 1e+308: must be in (0, 10000]"},
        BadMagnitude{"InitialHeadingSpread", "estimate", "[estimation]\ninitial_heading_std_rad = 1e20\n",
                     "2: estimation.initial_heading_std_rad = 1e+20: must be in (0, 2 pi]"},
        // Control.
        BadMagnitude{"ProbePeriod", "control", "[control]\nprobe_period_s = 1e308\n",
                     "2: control.probe_period_s = 1e+308: must be in (0, 10000000]"},
        BadMagnitude{"LobeAmplitude", "control", "[control]\nlobe_amplitude_rad = 2.0\n",
                     "2: control.lobe_amplitude_rad = 2: must be in [0, pi/2)"},
        BadMagnitude{"Sigmas", "control", "[control]\nsearch_spread_sigmas = 1e308\n",
                     "2: control.search_spread_sigmas = 1e+308: must be in [0, 100]"},
        BadMagnitude{"SearchFloor", "control", "[control]\nsearch_floor_m = 1e308\n",
                     "2: control.search_floor_m = 1e+308: must be in (0, 100000]"},
        BadMagnitude{"PriorSd", "control", "[control]\ngain_min_prior_sd_db = 1e308\n",
                     "2: control.gain_min_prior_sd_db = 1e+308: must be in [0, 100]"}),
    [](const ::testing::TestParamInfo<BadMagnitude>& info) { return info.param.name; });

// `acda config` states each key's range in its comment: the one that refused the values above.
TEST(AbsurdMagnitudes, ConfigCommandStatesTheRanges) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("config");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_THAT(result.out,
              HasSubstr("# dBm: P_t, the transmit power (eq. 10); in [-50, 60]\ntx_power_dbm = 20.0"));
  EXPECT_THAT(result.out, HasSubstr("x_m and y_m in [-100000, 100000], heading_rad in [-4 pi, 4 pi]\n"
                                    "initial_state = [0.0, 0.0, 0.0]"));
  EXPECT_THAT(result.out, HasSubstr("(eq. 11); in [1, 256]\nelement_count = 8"));
  EXPECT_THAT(result.out, HasSubstr("; in [0, 1]\ncurvature_std_per_m = 0.01"));
}

// A curvature spread of 0 flies, but the remote estimators need one: refused under the key the user wrote,
// saying why, on every command that validates the config (each UAV is the other's remote in [control]).
TEST(AbsurdMagnitudes, ZeroCurvatureSpreadIsRefusedUnderTheUsersKey) {
  AcdaSandbox sandbox;
  for (const char* uav : {"uav1", "uav2"})
    for (const char* command : {"estimate", "control"}) {
      write_text(sandbox.work() / "bad.toml",
                 std::string("[") + uav + ".mobility]\ncurvature_std_per_m = 0.0\n");
      const AcdaResult result = sandbox.run(std::string(command) + " --config bad.toml --out out");
      EXPECT_EQ(result.exit_status, 2) << uav << " " << command;
      EXPECT_THAT(result.err,
                  HasSubstr(std::string("bad.toml:2: ") + uav +
                            ".mobility.curvature_std_per_m = 0: must be > 0: the remote "
                            "estimators' pdf of a new maneuver (Theorem 1, Step 4) needs a spread"))
          << command;
      EXPECT_THAT(result.err, ::testing::Not(HasSubstr("remote_estimator")));
      EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out")) << uav << " " << command;
    }
}

}  // namespace
}  // namespace acda::test
