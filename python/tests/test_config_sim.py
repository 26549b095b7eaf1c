"""acda.Config and acda.sim from Python: the command line's keys, defaults and messages, and simulate() equal,
number for number, to `acda simulate`'s trajectory.csv (the command is the other path to the same flight)."""
import csv
import math
import tomllib

import numpy as np
import pytest

import acda


def test_the_defaults_are_the_papers_study_and_read_back():
    config = acda.Config()
    assert config.duration_s == 45.0 and config.step_s == 1.0 and config.step_count == 45
    text = config.to_toml()
    assert "duration_s = 45.0" in text
    assert acda.parse_config(text).to_toml() == text


def test_a_dict_sets_the_keys_of_the_config_file():
    config = acda.config_from_dict({"duration_s": 30, "uav2": {"mobility": {"speed_min_mps": 20.0, "speed_max_mps": 30.0}}})
    keys = tomllib.loads(config.to_toml())
    assert keys["duration_s"] == 30.0
    assert keys["uav2"]["mobility"]["speed_min_mps"] == 20.0
    assert keys["uav1"]["mobility"]["speed_min_mps"] == 10.0  # untouched: the default
    denied = acda.config_from_dict({"uav1": {"gps": {"denied_windows": [[10.0, 20.0]]}}})
    assert tomllib.loads(denied.to_toml())["uav1"]["gps"]["denied_windows"] == [[10.0, 20.0]]


def test_bad_keys_are_refused_with_the_command_lines_message():
    with pytest.raises(acda.InvalidArgument, match=r"<dict>:\d+: uav2.mobility.speed_min_mps = -1"):
        acda.config_from_dict({"uav2": {"mobility": {"speed_min_mps": -1.0}}})
    with pytest.raises(ValueError, match="duration_s"):
        acda.config_from_dict({"duration": 30.0})  # unknown: the message says what was meant
    with pytest.raises(acda.InvalidArgument, match="must be a bool, int, float, str, list or dict"):
        acda.config_from_dict({"duration_s": object()})
    with pytest.raises(acda.InvalidArgument, match="run.toml:2"):
        acda.parse_config("duration_s = 45.0\nstep_s = -1.0\n", "run.toml")


def test_simulate_gives_every_column_as_numpy_arrays_from_the_seed():
    config = acda.Config()
    flight = acda.sim.simulate(config, seed=3)
    assert flight.shape == (45,) and flight["time_s"].shape == (45,) and flight["time_s"].dtype == np.float64
    assert {"uav1_x_m", "uav2_gps_x_m", "rssi_true_dbm", "uav1_control_rate_radps"} <= set(flight.dtype.names)
    again = acda.sim.simulate(config, seed=3)
    for name in flight.dtype.names:
        np.testing.assert_array_equal(flight[name], again[name])
    assert not np.array_equal(flight["uav1_x_m"], acda.sim.simulate(config, seed=4)["uav1_x_m"])
    denied = acda.sim.simulate(acda.config_from_dict({"uav1": {"gps": {"denied_windows": [[10.0, 20.0]]}}}), seed=3)
    inside = (denied["time_s"] >= 10.0) & (denied["time_s"] < 20.0)
    assert np.isnan(denied["uav1_gps_x_m"][inside]).all() and not np.isnan(denied["uav1_gps_x_m"][~inside]).any()
    with pytest.raises(acda.InvalidArgument, match="must be one of .*oracle"):
        acda.sim.simulate(config, controller="psychic")


@pytest.mark.parametrize("controller,seed", [("oracle", 3), ("gps-alignment", 5), ("learned-fused", 2)])
def test_simulate_equals_the_command_lines_trajectory(tmp_path, run_acda, controller, seed):
    run_acda("simulate", "--seed", str(seed), "--controller", controller, "--out", str(tmp_path))
    with open(tmp_path / "trajectory.csv", newline="") as file:
        rows = list(csv.reader(file))
    header, body = rows[0], rows[1:]
    flight = acda.sim.simulate(acda.Config(), seed=seed, controller=controller)
    assert list(flight.dtype.names) == header
    for c, name in enumerate(header):
        expected = np.array([float(row[c]) if row[c] else math.nan for row in body])
        np.testing.assert_array_equal(flight[name], expected, err_msg=name)
