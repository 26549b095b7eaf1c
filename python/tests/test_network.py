"""The swarm from Python: acda.studies.network on the config's [network] table, a network predictor written in
Python registered by name and run in the study, its numbers bit for bit those of the library's predictor it
re-implements, and a bad prediction refused naming the predictor; Table III in 3-D, both halves, and the study
with the pdfs it estimates assumed by the filters; fixed shifts and the batch fit."""
import numpy as np
import pytest

import acda

SMALL = {"network": {"uav_count": 3, "antennas_per_uav": 2, "gps": {"denied_windows": [[10.0, 20.0]]}}}


class HoldLastFix:
    """GPS alignment holding the last fix (the library's "gps-alignment-hold"), written in Python."""

    def reset(self, uav, initial_states, step_s):
        self.last = initial_states[:, [0, 1, 3]].copy()  # x, y, altitude

    def predict(self, observation):
        fixes = observation["gps_m"]
        assert observation["neighbour_aims"].shape == (len(fixes), 2)  # what each neighbour sends
        seen = np.all(np.isfinite(fixes), axis=1)
        self.last[seen] = fixes[seen]
        return self.last.copy()


class WrongShape:
    def predict(self, observation):
        return np.zeros((2, 3))


acda.sim.register_network_predictor("py-hold", "the last fix, in Python", lambda: HoldLastFix())
acda.sim.register_network_predictor("py-wrong", "two rows too few", lambda: WrongShape())


def test_the_study_returns_every_metric_per_realisation():
    result = acda.studies.network(acda.config_from_dict(SMALL), realizations=3, seed=2)
    assert list(result["seeds"]) == [2, 3, 4]
    assert list(result["predictors"]) == ["learned", "tracking", "gps-alignment", "oracle"]
    for metrics in result["predictors"].values():
        assert metrics["mean_rssi_dbm"].shape == (3,)
        assert metrics["pair_mean_rssi_dbm"].shape == (3, 3)
        np.testing.assert_allclose(metrics["pair_mean_rssi_dbm"].mean(axis=1), metrics["mean_rssi_dbm"])
        assert np.all(metrics["served_fraction"] == 1.0)  # two antennas, two neighbours each


def test_a_python_predictor_equals_the_library_predictor_it_rewrites():
    assert "py-hold" in [name for name, _ in acda.sim.network_predictors()]
    result = acda.studies.network(acda.config_from_dict(SMALL), realizations=4, predictors=["py-hold", "gps-alignment-hold"],
                                  jobs=2)
    ours, theirs = result["predictors"]["py-hold"], result["predictors"]["gps-alignment-hold"]
    for metric in ("mean_rssi_dbm", "worst_link_rssi_dbm", "pair_mean_rssi_dbm", "connected_fraction"):
        np.testing.assert_array_equal(ours[metric], theirs[metric])


def test_a_prediction_of_the_wrong_shape_is_refused_naming_the_predictor():
    with pytest.raises(ValueError, match="py-wrong"):
        acda.studies.network(acda.Config(), realizations=1, predictors=["py-wrong"])


def test_the_vertical_intention_study_returns_each_flights_estimate_and_the_table():
    config = acda.config_from_dict({"network": {"vertical": {"climb_rate_std_mps": 2.0}}})
    result = acda.studies.climb_intention(config, realizations=5, seed=3, duration_s=300.0)
    assert list(result["seeds"]) == [3, 4, 5, 6, 7]
    for field in ("climb_rate_mean_mps", "climb_rate_variance", "switch_rate_per_s", "altitude_noise_variance_m2"):
        assert result[field].shape == (5,)
    table = result["table"]
    assert list(table["quantity"]) == ["climb rate mean", "climb rate variance", "climb switch rate",
                                       "altitude noise variance"]
    assert list(table["true_value"]) == [0.0, 4.0, 0.2, 4.0]  # the config's 2 m/s, the default 2-m GPS
    np.testing.assert_allclose(table["estimated"][1], np.nanmean(result["climb_rate_variance"]))
    again = acda.studies.climb_intention(config, realizations=5, seed=3, duration_s=300.0, jobs=2)
    np.testing.assert_array_equal(again["climb_rate_variance"], result["climb_rate_variance"])
    horizontal = result["horizontal_table"]  # Table III's rows, from the same flights' horizontal fixes
    assert list(horizontal["quantity"])[:2] == ["speed mean", "speed variance"]
    assert horizontal["true_value"][0] == 12.5


def test_the_study_with_estimated_pdfs_returns_them_and_only_the_filters_change():
    config = acda.config_from_dict({"network": {"uav_count": 2, "antennas_per_uav": 1}})
    plain = acda.studies.network(config, realizations=2)
    believed = acda.studies.network(config, realizations=2, estimated_pdfs=2)
    assert "estimated_pdfs" not in plain
    assert len(believed["estimated_pdfs"]["quantity"]) == 11  # seven horizontal rows, four vertical
    for name in ("oracle", "gps-alignment"):
        np.testing.assert_array_equal(plain["predictors"][name]["mean_rssi_dbm"],
                                      believed["predictors"][name]["mean_rssi_dbm"])
    assert not np.array_equal(plain["predictors"]["tracking"]["mean_rssi_dbm"],
                              believed["predictors"]["tracking"]["mean_rssi_dbm"])
    with pytest.raises(ValueError, match="estimated_pdf_flights"):
        acda.studies.network(config, realizations=1, estimated_pdfs=-1)


def test_fixed_shifts_and_the_batch_fit_from_python():
    # Fixed shifts override the drawn ones: the bounds they are drawn within no longer matter to the oracle.
    pair = {"uav_count": 2, "antennas_per_uav": 1, "fixed_shifts": [[0.2, 0.05], [-0.1, 0.0]]}
    narrow = acda.config_from_dict({"network": dict(pair, max_azimuth_shift_rad=0.25)})
    wide = acda.config_from_dict({"network": dict(pair, max_azimuth_shift_rad=0.5)})
    a = acda.studies.network(narrow, realizations=2, predictors=["oracle", "learned-fit"])
    b = acda.studies.network(wide, realizations=2, predictors=["oracle"])
    np.testing.assert_array_equal(a["predictors"]["oracle"]["mean_rssi_dbm"], b["predictors"]["oracle"]["mean_rssi_dbm"])
    fit = a["predictors"]["learned-fit"]["mean_rssi_dbm"]  # Ceres' 3-D fit, registered in the module
    assert fit.shape == (2,) and np.all(np.isfinite(fit))
