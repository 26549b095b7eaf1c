"""A remote estimator written in Python, registered by name: Table I runs it beside the library's on the same
realisations (an estimator that holds the last fix is raw GPS's row to the bit), and a bad registration or a
bad estimate is refused naming it."""
import numpy as np
import pytest

import acda
import acda.estimation as estimation


class LastFix:
    """The remote held at its last GPS fix; its heading as first estimated."""

    def initialize(self, mean, covariance):
        self.state = np.array(mean, dtype=float)
        self.covariance = np.array(covariance, dtype=float)
        self.steps = 0

    def step(self, gps_m, rssi_dbm, local_position_m, local_antenna_heading_rad, remote_antenna_heading_rad):
        self.steps += 1
        if gps_m is not None:
            self.state = np.array([gps_m[0], gps_m[1], self.state[2]])

    def report(self):
        return "steps: %d" % self.steps


class Broken:
    """While on, what the bad estimators' factories make is bad; off, they make LastFix (the registry is the
    process's: a suite that steps every registered estimator, test_estimation.py, must meet no bad one)."""
    on = False


class NoState(LastFix):
    """An estimator whose state is not three numbers while Broken is on."""

    def initialize(self, mean, covariance):
        super().initialize(mean, covariance)
        if Broken.on:
            self.state = "nowhere"


estimation.register_remote_estimator("py-last-fix", "the last fix, held (a test's)", lambda seed: LastFix(),
                                     modes=["gps"])
estimation.register_remote_estimator("py-no-step", "no step() while broken (a test's)",
                                     lambda seed: object() if Broken.on else LastFix(), modes=["gps"])
estimation.register_remote_estimator("py-no-state", "no state while broken (a test's)", lambda seed: NoState(),
                                     modes=["gps"])


def test_a_python_estimator_runs_in_table_one_beside_the_librarys():
    assert "py-last-fix" in estimation.remote_estimators()
    table = acda.studies.table1(acda.Config(), realizations=6, seed=3, jobs=2, estimators=["raw gps", "py-last-fix"])
    rows = {(r["estimator"], r["mode"]): r for r in table["rows"]}
    assert set(rows) == {("raw gps", "gps"), ("py-last-fix", "gps"), ("local ukf", "own gps"), ("local ukf", "no gps")}
    # The raw fix is the estimate of both: the same errors, realisation by realisation, to the bit.
    np.testing.assert_array_equal(rows[("py-last-fix", "gps")]["errors_m"], rows[("raw gps", "gps")]["errors_m"])
    np.testing.assert_array_equal(rows[("py-last-fix", "gps")]["traced_estimates"][:, :2],
                                  rows[("raw gps", "gps")]["traced_estimates"][:, :2])
    assert rows[("py-last-fix", "gps")]["description"] == "py-last-fix"


def test_bad_registrations_and_estimates_are_refused_naming_them():
    with pytest.raises(acda.InvalidArgument, match=r"modes\[0\].*gps, rssi, fused"):
        estimation.register_remote_estimator("py-bad-modes", "", lambda seed: LastFix(), modes=["radar"])
    with pytest.raises(acda.InvalidArgument, match="modes"):
        estimation.register_remote_estimator("py-no-modes", "", lambda seed: LastFix(), modes=[])
    with pytest.raises(ValueError):  # a name already registered
        estimation.register_remote_estimator("py-last-fix", "again", lambda seed: LastFix())
    Broken.on = True
    try:
        with pytest.raises(acda.InvalidArgument, match="step"):
            acda.studies.table1(acda.Config(), realizations=1, estimators=["py-no-step"])
        with pytest.raises(acda.InvalidArgument, match='remote estimator "py-no-state".*state'):
            acda.studies.table1(acda.Config(), realizations=1, estimators=["py-no-state"])
    finally:
        Broken.on = False
    with pytest.raises(acda.InvalidArgument, match=r"remote_estimators\[0\]"):
        acda.studies.table1(acda.Config(), realizations=1, estimators=["no-such-estimator"])
