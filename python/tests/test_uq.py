"""acda.uq from Python: values against closed forms and published Gauss nodes, numpy shapes and dtypes, the
vectorised callable, the library's errors as Python exceptions, and no reference leak over 10^4 calls."""
import gc
import math
import sys

import numpy as np
import pytest

import acda
import acda.uq as uq


def test_gauss_hermite_nodes_of_the_standard_normal():
    # The probabilists' Gauss-Hermite rule of 3 points: nodes 0, +-sqrt(3), weights 2/3, 1/6, 1/6.
    nodes, weights = uq.gauss_rule(uq.Normal(0.0, 1.0), 3)
    np.testing.assert_allclose(nodes, [-math.sqrt(3.0), 0.0, math.sqrt(3.0)], atol=1e-13)
    np.testing.assert_allclose(weights, [1 / 6, 2 / 3, 1 / 6], rtol=1e-13)


def test_gauss_legendre_nodes_of_the_uniform():
    # Gauss-Legendre of 2 points on [-1, 1]: +-1/sqrt(3), weights 1/2 each; on [10, 15] mapped.
    nodes, weights = uq.gauss_rule(uq.Uniform(10.0, 15.0), 2)
    np.testing.assert_allclose(nodes, 12.5 + 2.5 * np.array([-1.0, 1.0]) / math.sqrt(3.0), rtol=1e-14)
    np.testing.assert_allclose(weights, [0.5, 0.5], rtol=1e-14)


def test_distributions_give_their_closed_form_moments_and_vectorised_pdfs():
    beta = uq.Beta(2.0, 5.0, 10.0, 15.0)
    assert beta.mean() == pytest.approx(10.0 + 5.0 * 2.0 / 7.0)
    assert beta.variance() == pytest.approx(25.0 * 2.0 * 5.0 / (49.0 * 8.0))
    assert beta.support == (10.0, 15.0)
    assert beta.describe() == "beta:2,5,10,15"
    x = np.linspace(-2.0, 2.0, 9)
    np.testing.assert_allclose(uq.Normal(0.0, 1.0).pdf(x), np.exp(-0.5 * x * x) / math.sqrt(2 * math.pi), rtol=1e-14)
    assert uq.Exponential(2.0).quantile(0.5) == pytest.approx(math.log(2.0) / 2.0)
    assert uq.parse_distribution("uniform:10,15").mean() == 12.5


def test_samples_are_seeded_and_have_the_moments():
    normal = uq.Normal(3.0, 2.0)
    a, b = normal.sample(20000, seed=4), normal.sample(20000, seed=4)
    assert a.shape == (20000,) and a.dtype == np.float64
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, normal.sample(20000, seed=5))
    # Mean within 5 standard errors of 3 (sd 2 / sqrt(20000)).
    assert abs(a.mean() - 3.0) < 5 * 2.0 / math.sqrt(20000)


def test_every_registered_backend_generates_a_checked_set_as_numpy_arrays():
    joint = uq.JointDistribution([uq.Uniform(10.0, 15.0), uq.Normal(0.0, 0.01)], ["speed_mps", "curvature_per_m"])
    assert joint.dimension == 2 and joint.names == ["speed_mps", "curvature_per_m"]
    # The library's own: the suite registers backends written in Python too ("py-..."), tested on their own.
    names = [name for name, _, available in uq.backends() if available and not name.startswith("py-")]
    assert {"mpcm", "unscented", "monte-carlo"} <= set(names)
    sampled = {"sobol", "monte-carlo"}  # random points: their mean is checked statistically
    for name in names:
        points = uq.backend(name, size=4096 if name in sampled else 3, seed=2).generate(joint)
        n = len(points)
        assert points.points.shape == (n, 2) and points.points.dtype == np.float64
        assert points.weights.shape == (n,)
        magnitude = np.abs(points.weights).sum()
        # The library's contract: weights sum to 1 within n eps of their magnitudes (generate checks it).
        assert abs(points.weights.sum() - 1.0) <= 1e-12 * n * magnitude
        mean = points.weights @ points.points
        if name in sampled:  # each input within 5 of its Monte Carlo standard errors (QMC does better)
            assert (np.abs(mean - [12.5, 0.0]) <= 5 * np.sqrt(np.array([25.0 / 12.0, 1e-4]) / n)).all(), (name, mean)
        else:  # every rule integrates the inputs themselves exactly, to rounding in its weights
            np.testing.assert_allclose(mean, [12.5, 0.0], atol=1e-12 * 15.0 * magnitude)


def test_mpcm_3x3_is_the_tensor_gauss_rule():
    joint = uq.JointDistribution([uq.Uniform(10.0, 15.0), uq.Normal(0.0, 0.01)])
    points = uq.backend("mpcm", size=3, dimension=2).generate(joint)
    assert len(points) == 9
    speed_nodes, speed_weights = uq.gauss_rule(uq.Uniform(10.0, 15.0), 3)
    assert set(np.round(points.points[:, 0], 12)) == set(np.round(speed_nodes, 12))


def test_expectation_calls_the_callable_once_with_every_point():
    joint = uq.JointDistribution([uq.Normal(1.0, 2.0), uq.Uniform(0.0, 1.0)])
    points = uq.backend("mpcm", size=4, dimension=2).generate(joint)
    calls = []

    def f(x):
        calls.append(x.shape)
        return x[:, 0] ** 2 + x[:, 1]

    # E[X^2] = mu^2 + sigma^2 = 5, E[U] = 1/2; a 4-point Gauss rule is exact for both.
    assert uq.expectation(points, f) == pytest.approx(5.5, rel=1e-13)
    assert calls == [(16, 2)]
    both = uq.expectation(points, lambda x: np.stack([x[:, 0], x[:, 1] ** 2], axis=1))
    np.testing.assert_allclose(both, [1.0, 1.0 / 3.0], rtol=1e-13)


def test_a_users_own_point_set_is_checked():
    own = uq.WeightedPoints(np.array([[0.0], [2.0]]), np.array([0.5, 0.5]))
    assert uq.expectation(own, lambda x: x[:, 0]) == pytest.approx(1.0)
    with pytest.raises(acda.InvalidArgument, match="sum to 1"):
        uq.WeightedPoints(np.array([[0.0], [2.0]]), np.array([1.0, 1.0]))
    with pytest.raises(acda.InvalidArgument, match="one per row"):
        uq.WeightedPoints(np.array([[0.0], [2.0]]), np.array([1.0]))


def test_errors_are_value_errors_with_the_librarys_message():
    assert issubclass(acda.InvalidArgument, ValueError)
    with pytest.raises(ValueError, match="must be one of .*mpcm"):
        uq.backend("halton")
    with pytest.raises(acda.InvalidArgument, match="normal.sigma = -1: must be > 0"):
        uq.Normal(0.0, -1.0)
    with pytest.raises(acda.InvalidArgument, match="shape"):
        points = uq.backend("unscented").generate(uq.JointDistribution([uq.Normal(0.0, 1.0)]))
        uq.expectation(points, lambda x: np.zeros(len(x) + 1))
    with pytest.raises(acda.InvalidArgument, match="finite"):
        points = uq.backend("unscented").generate(uq.JointDistribution([uq.Normal(0.0, 1.0)]))
        uq.expectation(points, lambda x: np.full(len(x), np.nan))


def test_no_reference_leaks_over_ten_thousand_calls():
    points = uq.backend("mpcm", size=3, dimension=1).generate(uq.JointDistribution([uq.Normal(0.0, 1.0)]))

    def f(x):
        return x[:, 0]

    before = sys.getrefcount(f), sys.getrefcount(points)
    for _ in range(10000):
        uq.expectation(points, f)
    gc.collect()
    assert (sys.getrefcount(f), sys.getrefcount(points)) == before


def test_the_backend_classes_are_the_registrys_backends_with_their_own_options():
    joint = uq.JointDistribution([uq.Uniform(10.0, 15.0), uq.Normal(0.0, 0.01)])
    pairs = [(uq.MpcmBackend([3, 4]), None), (uq.MpcmBackend(default_points=3), ("mpcm", 3)),
             (uq.UnscentedBackend(), ("unscented", 1)), (uq.UnscentedBackend("merwe"), ("unscented-merwe", 1)),
             (uq.SmolyakBackend(level=4), ("smolyak", 4)), (uq.MpcmOffdBackend(1), ("mpcm-offd", 1)),
             (uq.SobolBackend(256, seed=3), ("sobol", 256)), (uq.MonteCarloBackend(100, seed=3), ("monte-carlo", 100))]
    for backend, (name, size) in [(b, r) for b, r in pairs if r is not None]:
        registered = uq.backend(name, size=size, seed=3).generate(joint)
        np.testing.assert_array_equal(backend.generate(joint).points, registered.points)
        np.testing.assert_array_equal(backend.generate(joint).weights, registered.weights)
    assert len(pairs[0][0].generate(joint)) == 12  # 3 x 4 points
    assert "Lemma 1" in uq.MpcmBackend.__doc__ and "Sobol" in uq.SobolBackend.__doc__
    with pytest.raises(ValueError, match="scheme"):
        uq.UnscentedBackend("cubature")
    with pytest.raises(ValueError, match="sample_count"):
        uq.MonteCarloBackend(0)
