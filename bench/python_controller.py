"""The cost of a controller written in Python against the library's own, per controller step: Table II of
R realisations with the library's "hold" and with a Python object that commands what it does (rate 0),
each timed REPEATS times, on one thread.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_controller.py [R] [REPEATS]
"""
import sys
import time

import acda


class Hold:
    def command(self, input):
        return 0.0


def main():
    realizations = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    acda.control.register_controller("py-hold", "Python: rate 0", lambda uav: Hold())
    config = acda.Config()
    acda.studies.table2(config, realizations=10, controllers=["hold"])  # warm-up: registries, solvers
    steps = realizations * config.step_count * 2  # both UAVs' controllers
    for name in ("hold", "py-hold"):
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            acda.studies.table2(config, realizations=realizations, controllers=[name], jobs=1)
            times.append((time.perf_counter() - start) / steps * 1e6)
        print(f"{name:8s} us per controller step: " + ", ".join(f"{t:.3f}" for t in times) + f" (min {min(times):.3f})")


if __name__ == "__main__":
    main()
