"""A first study from Python: a scenario from a dict, Table II with a controller of your own beside acda's,
and a figure of the paired RSSI differences.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/first_study.py --out out/python-example

The remote flies faster than the paper's (U[15, 20] m/s). The controller of our own, "gps-lead", points the
antenna at where the remote's GPS fixes say it will be one step later; acda's GPS alignment points at the
last fix. Each realisation is paired: every controller flies the same seeds.
"""
import argparse
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import acda  # noqa: E402


class GpsLead:
    """Points the antenna at the remote's next position extrapolated from its last two GPS fixes."""

    def __init__(self):
        self.previous_remote = None

    def reset(self):
        self.previous_remote = None

    def command(self, input):
        turn = input.own_maneuver.turn_rate_radps
        own, remote = input.own_gps_m, input.remote_gps_m
        if own is None or remote is None:
            self.previous_remote = None
            return -turn  # hold the antenna's world heading
        ahead = remote if self.previous_remote is None else 2 * remote - self.previous_remote
        self.previous_remote = remote
        d = ahead - own
        error = math.remainder(math.atan2(d[1], d[0]) - input.antenna_heading_rad, 2 * math.pi)
        return error / input.step_s - turn


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/python-example", help="directory of the figure")
    parser.add_argument("--realizations", type=int, default=50, help="paired realisations (default 50)")
    arguments = parser.parse_args()

    config = acda.config_from_dict({"uav2": {"mobility": {"speed_min_mps": 15.0, "speed_max_mps": 20.0}}})
    acda.control.register_controller("gps-lead", "the remote's GPS, one step ahead", lambda uav: GpsLead())
    arms = ["gps-alignment", "gps-lead", "learned-fused", "oracle"]
    table = acda.studies.table2(config, realizations=arguments.realizations, seed=1, controllers=arms, jobs=2)

    reference = table["arms"]["gps-alignment"]["rssi_true_mean_dbm"]
    print(f"{arguments.realizations} paired realisations; mean RSSI minus GPS alignment's (dB, +- s.e.):")
    differences = {}
    for arm in arms[1:]:
        differences[arm] = table["arms"][arm]["rssi_true_mean_dbm"] - reference
        error = differences[arm].std(ddof=1) / math.sqrt(len(reference))
        print(f"  {arm:14s} {differences[arm].mean():+7.2f} +- {error:.2f}")

    out = pathlib.Path(arguments.out)
    out.mkdir(parents=True, exist_ok=True)
    figure, axes = plt.subplots(figsize=(6, 3.5))
    axes.axhline(0.0, color="grey", linewidth=0.8)
    axes.boxplot(list(differences.values()))
    axes.set_xticks(range(1, len(differences) + 1), list(differences))
    axes.set_ylabel("mean RSSI - GPS alignment (dB)")
    axes.set_title("Paired over the same seeds")
    figure.tight_layout()
    figure.savefig(out / "paired_rssi.png", dpi=120)
    print(f"-> {out / 'paired_rssi.png'}")


if __name__ == "__main__":
    main()
