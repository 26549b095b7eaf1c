"""acda from Python against OpenTURNS' Python module and plain numpy, in one run, as ratios:
  1. the mean of eq. (18)'s one-step prediction on a cached 5x5 MPCM set: acda's built-in mapping
     (uq.expectation(points, OneStepPrediction)) against OpenTURNS on the same nodes and weights (a
     SymbolicFunction, and a PythonFunction, evaluated on the Sample of nodes, then weighted);
  2. the expectation of a vectorised Python callable (uq.expectation(points, f)) against the same numpy code
     alone (weights @ f(nodes));
  3. one simulated realisation from Python (acda.sim.simulate, oracle controllers) against the C++ one
     (bench_simulate's BM_SimulateOracleRealisation, run here when its path is given).
Each time is the best of REPEATS timeit runs of NUMBER calls, per call.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_uq.py [--cpp-bench build/bench/bench/bench_simulate]
"""
import argparse
import json
import math
import platform
import subprocess
import timeit

import numpy as np

import acda
import acda.model as model
import acda.uq as uq

try:
    import openturns as ot
except ImportError:  # Debian: python3-openturns
    ot = None

STATE = (40.0, 0.0, 0.5)


def best_per_call(call, number, repeats):
    return min(timeit.repeat(call, number=number, repeat=repeats)) / number


def one_step(x):
    """eq. (18), paper Euler, delta = 1, on an (n, 2) array of (speed, curvature)."""
    x0, y0, h0 = STATE
    v, k = x[:, 0], x[:, 1]
    return np.c_[x0 + v * math.cos(h0), y0 + v * math.sin(h0), h0 + v * k]


def openturns_rows(number, repeats, nodes_acda, weights_acda, acda_mean):
    joint = ot.ComposedDistribution([ot.Uniform(10.0, 15.0), ot.Normal(0.0, 0.01)])
    nodes, weights = ot.GaussProductExperiment(joint, [5, 5]).generateWithWeights()
    # The same set as acda's (the order of the points aside).
    assert sorted(map(tuple, np.round(np.array(nodes), 12))) == sorted(map(tuple, np.round(nodes_acda, 12)))
    x0, y0, h0 = STATE
    symbolic = ot.SymbolicFunction(["v", "k"], [f"{x0} + v * cos({h0})", f"{y0} + v * sin({h0})", f"{h0} + v * k"])
    python = ot.PythonFunction(2, 3, lambda p: [x0 + p[0] * math.cos(h0), y0 + p[0] * math.sin(h0), h0 + p[0] * p[1]])
    w = np.array(weights)

    def mean_of(function):
        return w @ np.array(function(nodes))

    for function in (symbolic, python):
        np.testing.assert_allclose(mean_of(function), acda_mean, rtol=1e-12)
    return {"openturns_symbolic_us": best_per_call(lambda: mean_of(symbolic), number, repeats) * 1e6,
            "openturns_python_function_us": best_per_call(lambda: mean_of(python), number, repeats) * 1e6}


def cpp_realisation_us(bench):
    out = subprocess.run([bench, "--benchmark_filter=BM_SimulateOracleRealisation", "--benchmark_format=json",
                          "--benchmark_repetitions=5"], check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    return min(b["real_time"] for b in runs)  # its unit is us


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cpp-bench", help="bench_simulate of a release bench build (the C++ realisation)")
    parser.add_argument("--number", type=int, default=20000, help="calls per timeit run")
    parser.add_argument("--repeats", type=int, default=7, help="timeit runs; the best is kept")
    args = parser.parse_args()
    number, repeats = args.number, args.repeats

    joint = uq.JointDistribution([uq.Uniform(10.0, 15.0), uq.Normal(0.0, 0.01)])
    points = uq.MpcmBackend([5, 5]).generate(joint)  # cached: generated once
    nodes, weights = points.points, points.weights
    mapping = model.OneStepPrediction(np.array(STATE), step_s=1.0)
    built_in = uq.expectation(points, mapping)
    np.testing.assert_allclose(uq.expectation(points, one_step), built_in, rtol=1e-13)
    rows = {"built_in_mapping_us": best_per_call(lambda: uq.expectation(points, mapping), number, repeats) * 1e6,
            "python_callable_us": best_per_call(lambda: uq.expectation(points, one_step), number, repeats) * 1e6,
            "numpy_alone_us": best_per_call(lambda: weights @ one_step(nodes), number, repeats) * 1e6}
    if ot is not None:
        rows.update(openturns_rows(number, repeats, nodes, weights, built_in))

    config = acda.Config()
    acda.sim.simulate(config, seed=1, controller="oracle")
    seeds = iter(range(10**9))
    rows["python_realisation_us"] = best_per_call(
        lambda: acda.sim.simulate(config, seed=next(seeds), controller="oracle"), 2000, repeats) * 1e6
    if args.cpp_bench:
        rows["cpp_realisation_us"] = cpp_realisation_us(args.cpp_bench)

    print(f"CPU: {platform.processor() or platform.machine()}; {number} calls x {repeats} runs, best run per call")
    for name, value in rows.items():
        print(f"  {name:32s} {value:10.3f} us")
    print("ratios:")
    print(f"  built-in mapping / OpenTURNS SymbolicFunction  "
          f"{rows['built_in_mapping_us'] / rows['openturns_symbolic_us']:.3f}" if ot else "  (no OpenTURNS)")
    if ot:
        print(f"  built-in mapping / OpenTURNS PythonFunction    "
              f"{rows['built_in_mapping_us'] / rows['openturns_python_function_us']:.3f}")
    print(f"  Python callable / numpy alone                  {rows['python_callable_us'] / rows['numpy_alone_us']:.3f}")
    if args.cpp_bench:
        print(f"  Python realisation - C++ realisation           "
              f"{rows['python_realisation_us'] - rows['cpp_realisation_us']:.1f} us")


if __name__ == "__main__":
    main()
