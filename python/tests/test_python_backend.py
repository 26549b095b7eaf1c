"""A backend written in Python, registered by name: its point set is checked as every backend's is, and a
learned controller given it by name (control.backend) flies exactly as with the library's MPCM when it makes
MPCM's points (the tensor Gauss rule of the inputs' pdfs, first input fastest)."""
import itertools

import numpy as np
import pytest

import acda
import acda.uq as uq


class TensorGauss:
    """MPCM's points (Lemma 1) in Python: the tensor product of each input's Gauss rule."""

    def __init__(self, size):
        self.size = size

    def build(self, joint):
        rules = [uq.gauss_rule(joint.marginal(i), self.size) for i in range(joint.dimension)]
        points, weights = [], []
        for index in itertools.product(*[range(self.size)] * joint.dimension):
            point = index[::-1]  # the first input varies fastest
            points.append([rules[i][0][point[i]] for i in range(joint.dimension)])
            weights.append(np.prod([rules[i][1][point[i]] for i in range(joint.dimension)]))
        return np.array(points), np.array(weights)


class DoubledWeights(TensorGauss):
    def build(self, joint):
        points, weights = super().build(joint)
        return points, 2.0 * weights


uq.register_backend("py-tensor-gauss", "MPCM's points, in Python; size: per input",
                    lambda size, seed, dimension: TensorGauss(size))
uq.register_backend("py-doubled", "weights summing to 2", lambda size, seed, dimension: DoubledWeights(size))
uq.register_backend("py-nothing", "no build()", lambda size, seed, dimension: object())

JOINT = uq.JointDistribution([uq.Uniform(10.0, 15.0), uq.Normal(0.0, 0.01)])


def test_a_python_backend_makes_mpcms_points():
    python = uq.backend("py-tensor-gauss", size=3).generate(JOINT)
    library = uq.backend("mpcm", size=3, dimension=2).generate(JOINT)
    np.testing.assert_array_equal(python.points, library.points)
    np.testing.assert_array_equal(python.weights, library.weights)
    assert "py-tensor-gauss" in [name for name, _, _ in uq.backends()]


def test_a_learned_controller_flies_on_a_python_backend_as_on_mpcm():
    table = {}
    for backend in ("mpcm", "py-tensor-gauss"):
        config = acda.config_from_dict({"control": {"backend": backend, "backend_points": 3}})
        table[backend] = acda.studies.table2(config, realizations=2, seed=7, controllers=["learned-fused"], jobs=2)
    mpcm, python = table["mpcm"]["arms"]["learned-fused"], table["py-tensor-gauss"]["arms"]["learned-fused"]
    # The same points, bit for bit: the same flights.
    for column in mpcm:
        np.testing.assert_array_equal(python[column], mpcm[column], err_msg=column)


def test_a_python_backends_output_is_checked_naming_it():
    with pytest.raises(acda.InvalidArgument, match='backend "py-doubled".*sum to 1'):
        uq.backend("py-doubled").generate(JOINT)
    with pytest.raises(acda.InvalidArgument, match="build"):
        uq.backend("py-nothing")
    with pytest.raises(acda.InvalidArgument, match="must be in"):
        JOINT.marginal(2)
