"""acda.estimation from Python: the local UKF and the remote estimators stepped from Python on Table I's data
give Table I's own estimates bit for bit, the intention estimator finds the speed, the switches and the
durations of flights built in closed form, and bad input is refused naming it."""
import math

import numpy as np
import pytest

import acda
import acda.estimation as estimation


def step_all(estimator, inputs):
    """Steps a remote estimator over study_inputs' observations (a NaN fix is a denied one)."""
    estimator.initialize(inputs["initial_mean"], inputs["initial_covariance"])
    track = [estimator.state]
    for k in range(len(inputs["rssi_dbm"])):
        gps = inputs["gps_m"][k]
        estimator.step(None if np.isnan(gps).any() else gps, inputs["rssi_dbm"][k], inputs["local_position_m"][k],
                       inputs["local_antenna_heading_rad"][k], inputs["remote_antenna_heading_rad"][k])
        track.append(estimator.state)
    return np.array(track)


def test_the_local_filter_stepped_from_python_is_the_studys_track():
    config, seed = acda.Config(), 4
    inputs = estimation.study_inputs(config, seed=seed, local_gps=True)
    flight = acda.sim.simulate(config, seed=seed, controller="oracle")  # Table I's flight: oracle antennas
    np.testing.assert_array_equal(np.c_[flight["uav1_x_m"], flight["uav1_y_m"], flight["uav1_heading_rad"]],
                                  inputs["local_truth"])
    local = estimation.LocalFilter(step_s=config.step_s, gps_noise_std_m=1.0)
    local.initialize(inputs["local_truth"][0], np.diag([1.0, 1.0, 0.01]))
    track = [local.state]
    for k in range(1, config.step_count):
        gps = np.array([flight["uav1_gps_x_m"][k], flight["uav1_gps_y_m"][k]])
        local.step(flight["uav1_speed_mps"][k - 1], flight["uav1_curvature_per_m"][k - 1],
                   None if np.isnan(gps).any() else gps)
        track.append(local.state)
    np.testing.assert_array_equal(np.array(track), inputs["local_track"])
    assert local.covariance.shape == (3, 3) and "steps: " in local.report()


@pytest.mark.parametrize("name", ["mpcm-ukf paper", "particle filter"])
def test_a_remote_estimator_stepped_from_python_is_table_ones_row(name):
    config, seed = acda.config_from_dict({"estimation": {"particle_count": 500}}), 2
    table = acda.studies.table1(config, realizations=1, seed=seed)
    row = next(r for r in table["rows"] if r["estimator"] == name and r["mode"] == "fused")
    inputs = estimation.study_inputs(config, seed=seed, local_gps=True)
    track = step_all(estimation.remote_estimator(name, config, seed=seed), inputs)
    assert track.shape == row["traced_estimates"].shape == (config.step_count, 3)
    np.testing.assert_array_equal(track, row["traced_estimates"])
    errors = np.linalg.norm(track[1:, :2] - inputs["remote_truth"][1:, :2], axis=1)
    assert errors.mean() == pytest.approx(row["errors_m"][0], rel=1e-12)


def test_every_registered_remote_estimator_can_be_stepped():
    config = acda.config_from_dict({"estimation": {"particle_count": 200}})
    inputs = estimation.study_inputs(config, seed=1)
    for name in estimation.remote_estimators():
        estimator = estimation.remote_estimator(name, config, seed=1)
        track = step_all(estimator, inputs)
        assert np.isfinite(track).all(), name
        # Within 10 m of the truth on average with 1 m GPS: each estimator tracks.
        assert np.linalg.norm(track[1:, :2] - inputs["remote_truth"][1:, :2], axis=1).mean() < 10.0, name
        assert isinstance(estimator.report(), str)


def arc_flight(turn_rates, speed=10.0, dt=1.0):
    """States [x, y, heading] of a UAV flying exact arcs at `speed`, turn_rates[k] in force from k to k+1."""
    state = np.zeros(3)
    states = [state.copy()]
    for omega in turn_rates:
        h, turn = state[2], omega * dt
        if turn == 0.0:
            state[:2] += speed * dt * np.array([math.cos(h), math.sin(h)])
        else:
            r = speed / omega
            state[:2] += r * np.array([math.sin(h + turn) - math.sin(h), math.cos(h) - math.cos(h + turn)])
        state[2] = h + turn
        states.append(state.copy())
    return np.array(states)


def test_the_intention_estimator_finds_a_steady_speed_and_no_turn():
    intention = estimation.IntentionEstimator(step_s=1.0)
    intention.add_positions(arc_flight([0.0] * 50, speed=12.0)[:, :2])
    e = intention.estimate()
    assert e["speed_mean_mps"] == pytest.approx(12.0, rel=1e-12)
    assert e["speed_variance"] == pytest.approx(0.0, abs=1e-20)
    assert e["curvature_mean_per_m"] == pytest.approx(0.0, abs=1e-15)
    assert e["speed_samples"] == 50 and e["completed_maneuvers"] == 0


def test_the_intention_estimator_finds_the_switches_of_a_turn():
    # Straight for 20 steps, a 0.2 rad/s turn for 20, straight again: the turn rate of step 20 -> 21 and of
    # step 40 -> 41 departs from the maneuver's by 0.2 > 0.05; the turn is the one maneuver seen whole (20 s).
    states = arc_flight([0.0] * 20 + [0.2] * 20 + [0.0] * 20)
    intention = estimation.IntentionEstimator(step_s=1.0, turn_rate_threshold_radps=0.05)
    for state in states:
        intention.add_state(state)
    e = intention.estimate()
    assert intention.detected_switch_steps == [20, 40]
    assert e["completed_maneuvers"] == 1
    assert e["mean_duration_s"] == pytest.approx(20.0, rel=1e-12)
    assert e["speed_mean_mps"] == pytest.approx(10.0 * math.sin(0.1) / 0.1 * 20 / 60 + 10.0 * 40 / 60, rel=1e-12)


def test_a_denied_fix_is_a_gap_and_bad_inputs_are_refused():
    intention = estimation.IntentionEstimator(step_s=1.0)
    positions = arc_flight([0.0] * 10)[:, :2]
    positions[5] = np.nan
    intention.add_positions(positions)
    assert intention.estimate()["missing_steps"] == 1
    with pytest.raises(acda.InvalidArgument, match="step_s"):
        estimation.IntentionEstimator(step_s=0.0)
    config = acda.Config()
    with pytest.raises(ValueError, match="mpcm-ukf paper"):  # the message lists the known names
        estimation.remote_estimator("no such estimator", config)
    estimator = estimation.remote_estimator("mpcm-ukf paper", config)
    with pytest.raises(ValueError, match="covariance"):
        estimator.initialize(np.zeros(3), -np.eye(3))
    with pytest.raises(ValueError, match="mean"):
        estimator.initialize(np.array([0.0, math.nan, 0.0]), np.eye(3))


def test_no_reference_leaks_over_ten_thousand_steps():
    import gc
    import sys
    estimator = estimation.remote_estimator("raw gps", acda.Config(), seed=1)
    estimator.initialize(np.zeros(3), np.eye(3))
    gps, position = np.array([1.0, 2.0]), np.zeros(2)
    before = sys.getrefcount(gps), sys.getrefcount(position), sys.getrefcount(estimator)
    for _ in range(10000):
        estimator.step(gps, -50.0, position, 0.0, 0.0)
        estimator.state
    gc.collect()
    assert (sys.getrefcount(gps), sys.getrefcount(position), sys.getrefcount(estimator)) == before
