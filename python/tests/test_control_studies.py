"""Controllers written in Python, registered by name and run in Table II beside the library's: a Python
controller that commands what the library's hold does gives its metrics bit for bit; Tables I and II equal
`acda estimate`'s and `acda control`'s files, the learned controller's trace its steps.csv; errors in Python
controllers come back as themselves."""
import csv
import math

import numpy as np
import pytest

import acda


class Hold:
    """What the library's "hold" does: rate 0, the antenna turns with its UAV."""

    def command(self, input):
        return 0.0


class PointAtRemoteGps:
    """Turns the antenna onto the remote's GPS bearing within a step (eq. 8 solved for the rate), holding
    its world heading without a fix."""

    def __init__(self):
        self.inputs = []

    def reset(self):
        self.inputs.clear()

    def command(self, input):
        self.inputs.append((input.step, input.time_s, input.own_gps_m is None))
        turn = input.own_maneuver.turn_rate_radps
        if input.own_gps_m is None or input.remote_gps_m is None:
            return -turn
        d = input.remote_gps_m - input.own_gps_m
        error = math.remainder(math.atan2(d[1], d[0]) - input.antenna_heading_rad, 2 * math.pi)
        return error / input.step_s - turn


class Broken:
    def command(self, input):
        raise RuntimeError("the user's controller failed")


made = []


def point_at_remote(uav):
    controller = PointAtRemoteGps()
    made.append(controller)
    return controller


acda.control.register_controller("py-hold", "Python: rate 0", lambda uav: Hold())
acda.control.register_controller("py-gps", "Python: onto the remote's GPS bearing", point_at_remote)
acda.control.register_controller("py-broken", "Python: raises", lambda uav: Broken())
acda.control.register_controller("py-nothing", "Python: no command()", lambda uav: object())


def test_a_python_controller_that_holds_is_the_librarys_hold_bit_for_bit():
    table = acda.studies.table2(acda.Config(), realizations=6, seed=11, controllers=["hold", "py-hold"], jobs=2)
    np.testing.assert_array_equal(table["seeds"], np.arange(11, 17))
    hold, python = table["arms"]["hold"], table["arms"]["py-hold"]
    assert python["rssi_measured_mean_dbm"].shape == (6, 2) and python["angle_error_rad"].dtype == np.float64
    for column in hold:
        np.testing.assert_array_equal(python[column], hold[column], err_msg=column)


def test_a_python_controller_sees_each_step_and_is_reset_per_realisation():
    made.clear()
    config = acda.config_from_dict({"uav1": {"gps": {"denied_windows": [[20.0, 25.0]]}}})
    acda.studies.table2(config, realizations=2, seed=1, controllers=["py-gps"])
    uav1 = made[0]  # the first realisation's UAV 1
    assert [step for step, _, _ in uav1.inputs] == list(range(45))
    assert all(time == float(step) for step, time, _ in uav1.inputs)
    assert [denied for step, _, denied in uav1.inputs] == [20 <= step < 25 for step in range(45)]


def test_pointing_at_the_gps_bearing_beats_holding_over_paired_realisations():
    table = acda.studies.table2(acda.Config(), realizations=20, seed=1, controllers=["hold", "py-gps"])
    difference = table["arms"]["py-gps"]["rssi_true_mean_dbm"] - table["arms"]["hold"]["rssi_true_mean_dbm"]
    standard_error = difference.std(ddof=1) / math.sqrt(len(difference))
    assert difference.mean() > 3 * standard_error


def test_errors_of_python_controllers_come_back():
    with pytest.raises(RuntimeError, match="the user's controller failed"):
        acda.studies.table2(acda.Config(), realizations=2, controllers=["py-broken"], jobs=2)
    with pytest.raises(acda.InvalidArgument, match="command"):
        acda.studies.table2(acda.Config(), realizations=1, controllers=["py-nothing"])
    with pytest.raises(acda.InvalidArgument, match="second registration"):
        acda.control.register_controller("py-hold", "again", lambda uav: Hold())
    with pytest.raises(acda.InvalidArgument, match="must be one of"):
        acda.studies.table2(acda.Config(), realizations=1, controllers=["nobody"])


def test_table2_equals_the_command_lines_realizations(tmp_path, run_acda):
    run_acda("control", "--realizations", "3", "--seed", "4", "--quiet", "--out", str(tmp_path))
    with open(tmp_path / "realizations.csv", newline="") as file:
        rows = list(csv.DictReader(file))
    table = acda.studies.table2(acda.Config(), realizations=3, seed=4)
    assert list(table["arms"]) == list(dict.fromkeys(row["controller"] for row in rows))
    for row in rows:
        arm = table["arms"][row["controller"]]
        r = int(row["seed"]) - 4
        assert arm["rssi_true_mean_dbm"][r] == float(row["rssi_true_mean_dbm"])
        assert arm["rssi_measured_mean_dbm"][r, 1] == float(row["uav2_rssi_measured_mean_dbm"])
        assert arm["angle_error_rad"][r, 0] == float(row["uav1_angle_error_rad"])


def test_table1_equals_the_command_lines_table(tmp_path, run_acda):
    run_acda("estimate", "--realizations", "3", "--seed", "2", "--quiet", "--out", str(tmp_path))
    with open(tmp_path / "table1.csv", newline="") as file:
        rows = list(csv.DictReader(file))
    table = acda.studies.table1(acda.Config(), realizations=3, seed=2, jobs=2)
    np.testing.assert_array_equal(table["seeds"], [2, 3, 4])
    assert [(row["estimator"], row["mode"]) for row in table["rows"]] == [(r["estimator"], r["mode"]) for r in rows]
    for python, command in zip(table["rows"], rows):
        assert python["mean_error_m"] == float(command["mean_error_m"])
        assert python["standard_error_m"] == float(command["standard_error_m"])
        assert python["diverged_realizations"] == int(command["diverged_realizations"])
        assert python["errors_m"].shape == (3,)
        assert python["errors_m"].mean() == pytest.approx(python["mean_error_m"], rel=1e-12)


def test_the_learned_trace_is_the_command_lines_steps(tmp_path, run_acda):
    run_acda("control", "--realizations", "1", "--seed", "5", "--quiet", "--out", str(tmp_path))
    with open(tmp_path / "steps.csv", newline="") as file:
        rows = [r for r in csv.DictReader(file) if r["controller"] == "learned-rssi"]
    config = acda.Config()
    traces = acda.control.learned_trace(config, seed=5, controller="learned-rssi")
    assert len(traces) == 2
    for uav, trace in enumerate(traces):
        command = [r for r in rows if r["uav"] == f"uav{uav + 1}"]
        assert len(trace["step"]) == len(command) == config.step_count
        np.testing.assert_array_equal(trace["learned_gain_max_dbi"], [float(r["learned_gain_max_dbi"]) for r in command])
        np.testing.assert_array_equal(trace["policy_iterations"], [int(r["policy_iterations"]) for r in command])
        np.testing.assert_array_equal(trace["learning"], [r["learning"] == "1" for r in command])
        assert trace["learning"].dtype == np.bool_ and trace["fit"][0] == "waiting_for_samples"
    # The commands are those the flight of the same seed applied, within the motor limit.
    flight = acda.sim.simulate(config, seed=5, controller="learned-rssi")
    applied = np.clip(traces[0]["commanded_rate_radps"], -np.pi / 2, np.pi / 2)
    np.testing.assert_array_equal(applied, flight["uav1_control_rate_radps"])
    with pytest.raises(ValueError, match="learned"):
        acda.control.learned_trace(config, controller="oracle")
