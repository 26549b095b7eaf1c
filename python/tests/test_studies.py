"""acda.studies from Python: the reproduction protocol, the solver and the backend comparisons give the command
line's tables (the same seeds, the same numbers; wall times aside), Table III's true column is the closed
form of the scenario's pdfs, and a user's own backend in the comparisons."""
import csv
import math

import numpy as np
import pytest

import acda
import acda.uq as uq


def read_csv(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


def as_float(cell):
    return math.nan if cell == "" else float(cell)


def test_reproduce_equals_the_command_lines_tables(tmp_path, run_acda):
    run_acda("reproduce", "--realizations", "1", "--verdict-realizations", "3", "--seed", "3", "--no-plots",
             "--quiet", "--out", str(tmp_path))
    parts = []
    tables = acda.studies.reproduce(acda.Config(), realizations=1, seed=3, verdict_realizations=3,
                                    progress=lambda title, seconds: parts.append((title, seconds)))
    assert len(parts) == 10 and all(seconds >= 0.0 for _, seconds in parts)
    verdicts = tables["verdicts"]
    for i, row in enumerate(read_csv(tmp_path / "verdicts.csv")):
        assert (verdicts["claim"][i], verdicts["verdict"][i]) == (row["claim"], row["verdict"])
        assert verdicts["realizations"][i] == int(row["realizations"]) == 3
        for column in ("mean_difference", "interval_low", "interval_high"):
            assert verdicts[column][i] == float(row[column])
    table3 = tables["table3"]
    for i, row in enumerate(read_csv(tmp_path / "table3.csv")):
        assert table3["quantity"][i] == row["quantity"] and table3["symbol"][i] == row["symbol"]
        for column in ("true_value", "estimated_value", "relative_error", "paper_estimated", "paper_real"):
            np.testing.assert_equal(table3[column][i], as_float(row[column]))
    table1 = tables["table1"]["rows"]
    for python, command in zip(table1, read_csv(tmp_path / "table1.csv"), strict=True):
        assert (python["estimator"], python["mode"]) == (command["estimator"], command["mode"])
        assert python["mean_error_m"] == float(command["mean_error_m"])
    rows = [r for r in read_csv(tmp_path / "uq_compare.csv") if r["mapping"] == "discounted-rssi"]
    backends = tables["backends"]["discounted-rssi"]
    assert backends["backend"] == [r["backend"] for r in rows]
    np.testing.assert_array_equal(backends["evaluations"], [int(r["evaluations"]) for r in rows])
    np.testing.assert_array_equal(backends["absolute_error"], [float(r["absolute_error"]) for r in rows])
    for arm, row in zip(tables["table2_long_link"]["arms"].values(), read_csv(tmp_path / "long_link.csv")):
        assert arm["rssi_true_mean_dbm"].mean() == float(row["rssi_mean_dbm"])


def test_table3_has_the_closed_form_truth_and_one_estimate_per_realisation():
    table = acda.studies.table3(acda.Config(), realizations=3, seed=2, jobs=2)
    np.testing.assert_array_equal(table["seeds"], [2, 3, 4])
    truth = dict(zip(table["symbol"], table["true_value"]))
    assert truth["mu_v"] == 12.5 and truth["sigma_v^2"] == pytest.approx(25.0 / 12.0, rel=1e-15)
    assert truth["1/lambda_2"] == 2.0
    per = table["per_realization"]
    assert per["speed_mean_mps"].shape == (3,)
    assert table["estimated_value"][0] == pytest.approx(per["speed_mean_mps"].mean(), rel=1e-14)


def test_the_solver_comparison_equals_the_command_lines(tmp_path, run_acda):
    run_acda("compare-solvers", "--samples", "20", "--repetitions", "2", "--look-ahead-steps", "1,5", "--backends",
             "mpcm", "--start-fractions", "0,0.5", "--no-plots", "--out", str(tmp_path))
    tables = acda.studies.compare_solvers(acda.Config(), samples=20, repetitions=2, jobs=2, look_ahead_steps=[1, 5],
                                          backends=["mpcm"], start_fractions=[0.0, 0.5])
    fitters, rows = tables["fitters"], read_csv(tmp_path / "fitters.csv")
    assert fitters["fitter"] == [r["fitter"] for r in rows] and fitters["data"] == [r["data"] for r in rows]
    for column in ("gain_max_error_dbi", "environment_shift_error_rad", "iterations_per_update",
                   "estimator_gain_min_error_dbi", "solver_gain_min_error_dbi", "median_reciprocal_condition"):
        np.testing.assert_array_equal(fitters[column], [float(r[column]) for r in rows])
    assert list(fitters["solved"]) == [int(r["solved"]) for r in rows]
    for name in ("optimizers", "optimizers_by_set"):
        # The command line's optimisers: a test may have registered Python ones in this process besides.
        optimizers, rows = tables[name], read_csv(tmp_path / (name + ".csv"))
        known = {r["optimizer"] for r in rows}
        kept = [i for i, o in enumerate(optimizers["optimizer"]) if o in known]
        assert [optimizers["optimizer"][i] for i in kept] == [r["optimizer"] for r in rows]
        np.testing.assert_array_equal(np.asarray(optimizers["mean_rate_error_radps"])[kept],
                                      [float(r["mean_rate_error_radps"]) for r in rows])
        assert [optimizers["wrong_answers"][i] for i in kept] == [int(r["wrong_answers"]) for r in rows]
    assert tables["optimizers_by_set"]["problems"][0] == "random geometry; N = 1; mpcm"
    with pytest.raises(ValueError, match="samples"):
        acda.studies.compare_solvers(acda.Config(), samples=2)
    with pytest.raises(ValueError, match="look_ahead_steps"):
        acda.studies.compare_solvers(acda.Config(), look_ahead_steps=[0])


class GridOptimizer:
    """A policy optimiser in Python: the value on 401 evenly spaced rates, nothing else."""

    def __init__(self, options):
        self.options = options

    def maximize(self, value, rate_limit, initial_rate):
        for i in range(401):
            value(-rate_limit + 2.0 * rate_limit * i / 400)


class BrokenOptimizer:
    def __init__(self, options):
        pass

    def maximize(self, value, rate_limit, initial_rate):
        raise RuntimeError("broken on purpose")


def test_a_python_optimizer_runs_in_the_solver_comparison_beside_the_librarys():
    acda.control.register_optimizer("py-grid", "Python: 401 rates", GridOptimizer)
    tables = acda.studies.compare_solvers(acda.Config(), samples=8, repetitions=2, look_ahead_steps=[1],
                                          backends=["mpcm"], start_fractions=[0.0, 0.5], jobs=2)
    rows = tables["optimizers"]
    grid, library = rows["optimizer"].index("py-grid"), rows["optimizer"].index("dense_grid")
    assert rows["calls"][grid] == rows["calls"][library] == 2 * 2 * 2  # 2 problems x 2 sets x 2 starts
    assert rows["evaluations_per_call"][grid] == 401 and rows["failures"][grid] == 0
    by_set = tables["optimizers_by_set"]
    assert sum(c for o, c in zip(by_set["optimizer"], by_set["calls"]) if o == "py-grid") == 8
    acda.control.register_optimizer("py-broken", "Python: raises", BrokenOptimizer)
    with pytest.raises(RuntimeError, match="broken on purpose"):
        acda.studies.compare_solvers(acda.Config(), samples=8, repetitions=1, look_ahead_steps=[1],
                                     backends=["mpcm"], start_fractions=[0.0])
    with pytest.raises(ValueError):
        acda.control.register_optimizer("py-grid", "again", GridOptimizer)


def test_a_python_backend_in_the_paper_mappings_comparison_is_mpcm_there():
    # py-tensor-gauss (test_python_backend.py) makes MPCM's points: its rows are MPCM's at the same size.
    import test_python_backend  # noqa: F401  (registers it)
    tables = acda.studies.compare_backends(mpcm_max_points=4, monte_carlo_max_exponent=2, sobol_max_exponent=4,
                                           smolyak_max_level=2, extra_backends=[("py-tensor-gauss", 4)])
    assert sorted(rows["inputs"] for rows in tables.values()) == [2, 2, 2, 2, 3, 3]  # and the 3-D twins
    for rows in tables.values():
        assert rows["backend"][-1] == "py-tensor-gauss" and rows["size"][-1] == 4
        mpcm = rows["backend"].index("x".join(["mpcm 4"] + ["4"] * (rows["inputs"] - 1)))
        assert rows["absolute_error"][-1] == rows["absolute_error"][mpcm]
        assert rows["evaluations"][-1] == 4 ** rows["inputs"]
    with pytest.raises(ValueError, match=r"extra_backends\[0\]"):
        acda.studies.compare_backends(extra_backends=[("no-such-backend", 3)])


def test_the_comparison_on_a_python_callable():
    # f(v, k) = (v^3, v k^2): the n x n Gauss rule is exact for degree <= 2n - 1 in each input, so 2x2 is
    # exact; Monte Carlo's mean absolute error over replicates is sqrt(2/pi) sigma / sqrt(N) for large N.
    joint = uq.JointDistribution([uq.Uniform(10.0, 15.0), uq.Normal(0.0, 0.01)])
    exact = np.array([(15.0**4 - 10.0**4) / (4 * 5.0), 12.5 * 1e-4])

    def f(x):
        return np.c_[x[:, 0] ** 3, x[:, 0] * x[:, 1] ** 2]

    rows = uq.compare(f, joint, [("mpcm", 1), ("mpcm", 2), ("monte-carlo", 400)], replicates=60, min_seconds=0.0)
    np.testing.assert_allclose(rows["reference"], exact, rtol=1e-13)
    assert rows["absolute_error"][1] <= 1e-12 * exact[0] and rows["absolute_error"][0] > 1.0
    np.testing.assert_array_equal(rows["evaluations"], [1, 4, 400])
    np.testing.assert_array_equal(rows["replicates"], [1, 1, 60])
    values = np.random.default_rng(1).uniform(10.0, 15.0, 10**6) ** 3
    sigma = values.std()  # the larger output's spread; it dominates the max over the outputs
    expected, spread = math.sqrt(2 / math.pi) * sigma / 20.0, math.sqrt(1 - 2 / math.pi) * sigma / 20.0
    assert abs(rows["absolute_error"][2] - expected) < 5 * spread / math.sqrt(60)
    with pytest.raises(ValueError, match=r"backends\[0\]"):
        uq.compare(f, joint, [("no-such-backend", 3)])
    with pytest.raises(ValueError, match="replicates"):
        uq.compare(f, joint, [("mpcm", 2)], replicates=0)
