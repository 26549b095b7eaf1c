#!/usr/bin/env python3
"""The estimators beside their anchors, interleaved: R rounds, each running an anchor and then acda's benchmark
of the same work for a short while, so that both see the same state of a noisy machine. Prints per work the
minimum times, the ratio of the minima, and the per-round ratios' minimum, 25th percentile and median.

  /usr/bin/python3 bench/anchor_ratios.py --bench-dir build/bench/bench --rounds 10 \\
      --pf-anchor ../shared/anchors/pf_numpy.py --ukf-anchor /path/to/ukf_anchor_bench

--pf-anchor is the numpy particle filter (it needs numpy: run this with an interpreter that has it); --ukf-anchor
is mherb/kalman's UKF built from ../shared/anchors/ukf_anchor_bench.cpp. Either may be left out.
"""
import argparse
import importlib.util
import json
import os
import statistics
import subprocess
import sys


def run_benchmark(command, min_time):
    """{name: cpu time in ns} of a Google Benchmark program's run."""
    out = subprocess.run(command + [f"--benchmark_min_time={min_time}", "--benchmark_format=json"],
                         capture_output=True, text=True, check=True).stdout
    # A program may print a line of its own before the JSON.
    return {b["name"]: b["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
            for b in json.loads(out[out.index("{"):])["benchmarks"]}


def summary(name, numerator, denominator, ratio_name):
    """A line of the minimum times and the per-round ratios numerator / denominator."""
    ratios = sorted(a / b for a, b in zip(numerator, denominator))
    return (f"{name}: min {min(numerator) / 1e3:.2f} us against {min(denominator) / 1e3:.2f} us; {ratio_name}: "
            f"of the minima {min(numerator) / min(denominator):.2f}, per round min {ratios[0]:.2f}, "
            f"p25 {ratios[len(ratios) // 4]:.2f}, median {statistics.median(ratios):.2f}")


def record(results, name, numerator, denominator, ratio_name):
    entry = results.setdefault(name, ([], [], ratio_name))
    entry[0].append(numerator)
    entry[1].append(denominator)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench-dir", required=True, help="where ./scripts/build bench put bench_<name>")
    parser.add_argument("--rounds", type=int, default=10)
    parser.add_argument("--min-time", type=float, default=0.15, help="seconds per acda benchmark per round")
    parser.add_argument("--pf-anchor", help="pf_numpy.py")
    parser.add_argument("--ukf-anchor", help="the mherb/kalman UKF benchmark program")
    args = parser.parse_args()
    if args.rounds < 1:
        parser.error("--rounds must be >= 1")
    if not (args.pf_anchor or args.ukf_anchor):
        parser.error("give --pf-anchor, --ukf-anchor or both")
    results = {}
    pf_numpy = None
    if args.pf_anchor:
        spec = importlib.util.spec_from_file_location("pf_numpy", args.pf_anchor)
        pf_numpy = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(pf_numpy)
    pf_bench = [os.path.join(args.bench_dir, "bench_estimation_particle_filter")]
    ukf_bench = [os.path.join(args.bench_dir, "bench_estimation_ukf")]
    for round_index in range(args.rounds):
        print(f"round {round_index + 1} of {args.rounds}", file=sys.stderr)
        if pf_numpy:
            for n in (2000, 10000):
                anchor = pf_numpy.bench(n, steps=44, reps=3) * 1e9
                times = run_benchmark(pf_bench + [f"--benchmark_filter=ParticleFilterStep/rssi(_anchor_model)?/{n}$"],
                                      args.min_time)
                for name, acda in times.items():
                    record(results, f"{name}, pf_numpy.py against it", anchor, acda, "acda faster by")
        if args.ukf_anchor:
            anchor = run_benchmark([args.ukf_anchor, "--benchmark_filter=MherbKalmanUkf"], 0.1)
            anchor = next(iter(anchor.values()))
            times = run_benchmark(ukf_bench + ["--benchmark_filter=LocalUkfPredictUpdate/0|SwitchingStepMpcm3x3Gps/0"],
                                  args.min_time)
            local, switching = times["BM_LocalUkfPredictUpdate/0"], times["BM_SwitchingStepMpcm3x3Gps/0"]
            record(results, "local UKF step against mherb/kalman's", local, anchor, "acda / mherb")
            record(results, "switching step against acda's local step", switching, local, "multiple")
    for name, (numerator, denominator, ratio_name) in results.items():
        print(summary(name, numerator, denominator, ratio_name))


if __name__ == "__main__":
    main()
