"""acda.model from Python: the gain pattern and the free-space term against their closed forms (eqs. 10-11),
the vectorised RSSI and optimal heading against the simulated flight's own columns, the maneuver mappings'
expectations against the closed form of eq. (18), errors, and no reference leak over 10^4 calls."""
import gc
import math
import sys

import numpy as np
import pytest

import acda
import acda.model as model
import acda.uq as uq


def test_the_gain_pattern_is_the_hansen_woodyard_closed_form():
    pattern = model.AntennaPattern(element_count=8, element_spacing_wavelengths=0.1, gain_max_dbi=13.0,
                                   gain_min_dbi=-10.0)
    offsets = np.linspace(-math.pi, math.pi, 721)
    n, kd = 8, 2 * math.pi * 0.1
    psi = kd * (np.cos(offsets) - 1.0) - math.pi / n
    af = math.sin(math.pi / (2 * n)) * np.sin(n * psi / 2) / np.sin(psi / 2)
    np.testing.assert_allclose(pattern.array_factor(offsets), af, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(pattern.gain_dbi(offsets), 23.0 * af - 10.0, rtol=1e-12, atol=1e-12)
    assert pattern.gain_dbi(0.0) == pytest.approx(13.0, abs=1e-12)
    assert pattern.gain_dbi(offsets).shape == (721,) and pattern.gain_dbi(offsets).dtype == np.float64


def test_the_free_space_term_is_friis_with_the_near_limit():
    link = model.LinkBudget(tx_power_dbm=20.0, carrier_frequency_hz=5.8e9, min_distance_m=1.0)
    wavelength = 299792458.0 / 5.8e9
    assert link.wavelength_m == pytest.approx(wavelength, rel=1e-12)
    d = np.array([0.1, 1.0, 40.0, 1000.0])
    expected = 20 * np.log10(wavelength / (4 * math.pi * np.maximum(d, 1.0)))
    np.testing.assert_allclose(link.free_space_gain_db(d), expected, rtol=1e-12)


def test_rssi_and_optimal_headings_over_a_flight_are_the_simulators():
    config = acda.Config()
    flight = acda.sim.simulate(config, seed=3, controller="gps-alignment")
    own = np.c_[flight["uav1_x_m"], flight["uav1_y_m"]]
    other = np.c_[flight["uav2_x_m"], flight["uav2_y_m"]]
    link, a1, a2 = model.link_of(config), model.antenna_of(config, 1), model.antenna_of(config, 2)
    rssi = model.rssi_dbm(link, a1, a2, own, flight["uav1_antenna_heading_rad"], other,
                          flight["uav2_antenna_heading_rad"])
    np.testing.assert_allclose(rssi, flight["rssi_true_dbm"], rtol=0, atol=1e-9)
    gamma = model.optimal_antenna_heading(own, other, a1.environment_shift_rad)
    np.testing.assert_allclose(gamma, flight["uav1_optimal_heading_rad"], rtol=0, atol=1e-12)
    # One position (2,) stands for every row; a scalar heading for every step.
    one = model.rssi_dbm(link, a1, a2, np.zeros(2), 0.3, other, math.pi - 0.2)
    loop = [model.rssi_dbm(link, a1, a2, np.zeros(2), 0.3, p, math.pi - 0.2)[0] for p in other]
    np.testing.assert_array_equal(one, loop)


def test_built_in_mappings_have_the_closed_form_means_of_eq_18():
    # Paper Euler step: x' = x + v cos(h), y' = y + v sin(h), h' = h + v kappa (delta = 1). With v ~ U[10, 15]
    # and kappa ~ N(0, 0.01^2) independent: E[x'] = x + 12.5 cos h, E[y'] = y + 12.5 sin h, E[h'] = h; the
    # 5x5 Gauss rule integrates these polynomials of degree 1 exactly.
    joint = uq.JointDistribution([uq.Uniform(10.0, 15.0), uq.Normal(0.0, 0.01)])
    points = uq.backend("mpcm", size=5, dimension=2).generate(joint)
    state = np.array([40.0, 0.0, 0.5])
    mean = uq.expectation(points, model.OneStepPrediction(state, step_s=1.0))
    np.testing.assert_allclose(mean, [40 + 12.5 * math.cos(0.5), 12.5 * math.sin(0.5), 0.5], rtol=1e-13)
    assert mean.shape == (3,)
    # The same mapping written in numpy, called once on the whole set, gives the same mean.
    def numpy_step(x):
        return np.c_[40 + x[:, 0] * math.cos(0.5), x[:, 0] * math.sin(0.5), 0.5 + x[:, 0] * x[:, 1]]
    np.testing.assert_allclose(uq.expectation(points, numpy_step), mean, rtol=1e-14)
    zero = uq.expectation(points, model.MultiStepPrediction(state, step_s=1.0, steps=0))
    np.testing.assert_allclose(zero, state, rtol=1e-15)


def test_bad_model_inputs_are_value_errors_naming_them():
    with pytest.raises(acda.InvalidArgument, match="element_count"):
        model.AntennaPattern(element_count=0)
    with pytest.raises(ValueError, match="position_a"):
        model.rssi_dbm(model.LinkBudget(), model.AntennaInEnvironment(), model.AntennaInEnvironment(),
                       np.zeros((3, 3)), 0.0, np.ones(2), 0.0)
    with pytest.raises(ValueError, match="heading_a"):
        model.rssi_dbm(model.LinkBudget(), model.AntennaInEnvironment(), model.AntennaInEnvironment(),
                       np.zeros((3, 2)), np.zeros(2), np.ones(2), 0.0)
    joint = uq.JointDistribution([uq.Normal(0.0, 1.0)])
    with pytest.raises(ValueError, match="2: speed"):
        uq.expectation(uq.backend("mpcm", size=3).generate(joint), model.OneStepPrediction(np.zeros(3)))
    with pytest.raises(ValueError, match="step_s"):
        model.OneStepPrediction(np.zeros(3), step_s=0.0)


def test_no_reference_leaks_over_ten_thousand_calls():
    joint = uq.JointDistribution([uq.Uniform(10.0, 15.0), uq.Normal(0.0, 0.01)])
    points = uq.backend("mpcm", size=5, dimension=2).generate(joint)
    mapping = model.OneStepPrediction(np.array([40.0, 0.0, 0.5]))
    pattern, offsets = model.AntennaPattern(), np.linspace(-1.0, 1.0, 8)
    before = sys.getrefcount(points), sys.getrefcount(mapping), sys.getrefcount(offsets)
    for _ in range(10000):
        uq.expectation(points, mapping)
        pattern.gain_dbi(offsets)
    gc.collect()
    assert (sys.getrefcount(points), sys.getrefcount(mapping), sys.getrefcount(offsets)) == before
