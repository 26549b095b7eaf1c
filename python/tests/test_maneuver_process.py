"""A maneuver process written in Python, registered by name: a config names it, the simulator flies its
maneuvers step by step, the studies run on it, the same seed gives the same flight, and a bad schedule is
refused naming the process."""
import numpy as np
import pytest

import acda
import acda.model as model


class Cruise:
    """One speed drawn per flight, and a slow circle from step 10 on (two maneuvers)."""

    def sample(self, mobility, steps, step_s, seed):
        low, high = mobility.maneuver_distribution.marginal(0).support
        speed = np.full(steps, np.random.default_rng(seed).uniform(low, high))
        curvature = np.where(np.arange(steps) >= 10, 0.01, 0.0)
        return speed, curvature


class Short:
    def sample(self, mobility, steps, step_s, seed):
        return np.zeros(steps - 1), np.zeros(steps - 1)


model.register_maneuver_process("py-cruise", "a drawn speed, a circle from step 10", lambda: Cruise())
model.register_maneuver_process("py-short", "one step short", lambda: Short())
model.register_maneuver_process("py-nothing", "no sample()", lambda: object())

CRUISE = {"uav2": {"mobility": {"process": "py-cruise"}}}


def test_the_simulator_flies_the_python_process():
    assert "py-cruise" in [name for name, _ in model.maneuver_processes()]
    config = acda.config_from_dict(CRUISE)
    assert config.to_dict()["uav2"]["mobility"]["process"] == "py-cruise"
    flight = acda.sim.simulate(config, seed=5, controller="oracle")
    speed = flight["uav2_speed_mps"]
    assert len(np.unique(speed)) == 1 and 10.0 <= speed[0] <= 15.0
    np.testing.assert_array_equal(flight["uav2_curvature_per_m"], np.where(np.arange(len(speed)) >= 10, 0.01, 0.0))
    # The seed the process gets comes from the realisation's stream: the same seed, the same flight.
    again = acda.sim.simulate(config, seed=5, controller="oracle")
    np.testing.assert_array_equal(again["uav2_x_m"], flight["uav2_x_m"])
    assert acda.sim.simulate(config, seed=6, controller="oracle")["uav2_speed_mps"][0] != speed[0]
    # The straight part of the flight moves at the drawn speed (paper Euler: |dx| = v delta).
    steps = np.hypot(np.diff(flight["uav2_x_m"][:10]), np.diff(flight["uav2_y_m"][:10]))
    np.testing.assert_allclose(steps, speed[0], rtol=1e-12)


def test_the_studies_run_on_the_python_process_from_their_threads():
    config = acda.config_from_dict(CRUISE)
    one = acda.studies.table2(config, realizations=4, controllers=["oracle", "gps-alignment"], jobs=1)
    two = acda.studies.table2(config, realizations=4, controllers=["oracle", "gps-alignment"], jobs=2)
    for arm in one["arms"]:
        np.testing.assert_array_equal(one["arms"][arm]["rssi_true_mean_dbm"], two["arms"][arm]["rssi_true_mean_dbm"])
    default = acda.studies.table2(acda.Config(), realizations=4, controllers=["oracle"])
    assert not np.array_equal(default["arms"]["oracle"]["rssi_true_mean_dbm"], one["arms"]["oracle"]["rssi_true_mean_dbm"])


def test_a_bad_process_is_refused_naming_it():
    with pytest.raises(ValueError, match="py-short"):
        acda.sim.simulate(acda.config_from_dict({"uav1": {"mobility": {"process": "py-short"}}}))
    with pytest.raises(ValueError, match="sample"):
        acda.config_from_dict({"uav1": {"mobility": {"process": "py-nothing"}}})
    with pytest.raises(ValueError, match="smooth-turn"):  # an unknown name: the known ones listed
        acda.config_from_dict({"uav1": {"mobility": {"process": "no-such-process"}}})
