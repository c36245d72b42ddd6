"""Figures for docs/python.md: what a Python avoider costs per call, and protean.run
against the command line (both in this process's terms; whole-process timings of the
two are measured from outside, see docs/python.md).

    PYTHONPATH=build/python python3 tools/bench_python.py [--repeat 5]
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time

import protean

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORLD = os.path.join(REPO, "worlds", "paper_empty.yaml")
PROGRAM = os.path.join(REPO, "build", "bin", "protean")
# The avoider called at every physics step (240 Hz: the world's 120 Hz raised), so that its
# calls weigh.
# The workspace is widened so that the 50 s drive, 12.5 m, stays inside it.
SETTINGS = {"duration_s": 50, "fto.enabled": False, "output.render": False, "mission.waypoints_m": [[1, 1], [1, 15]],
            "workspace.max_m": [12, 16], "physics.physics_hz": 240, "controller.rate_hz": 240}


def timed(function):
    start = time.perf_counter()
    result = function()
    return time.perf_counter() - start, result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        out = os.path.join(scratch, "run")
        calls = int(SETTINGS["duration_s"] * SETTINGS["controller.rate_hz"])
        straight = lambda pose, scan, goal, t_s: (0.25, 0.0)  # noqa: E731 (as cheap as a Python function gets)
        builtin, python, cli, module = [], [], [], []
        for _ in range(args.repeat):
            # The same 50 s of driving straight at a far waypoint, decided by C++ and by Python.
            builtin.append(timed(lambda: protean.run(WORLD, out=out, overwrite=True,
                                                     set={**SETTINGS, "controller.avoider": "go_to_goal"}))[0])
            python.append(timed(lambda: protean.run(WORLD, out=out, overwrite=True, avoider=straight,
                                                    set=SETTINGS))[0])
            # One default lap with its FTO-free baseline: the command line, then the module.
            cli.append(timed(lambda: subprocess.run([PROGRAM, "run", WORLD, "--quiet", "--no-render", "--overwrite",
                                                     "--out", out], check=True))[0])
            module.append(timed(lambda: protean.run(WORLD, out=out, overwrite=True, set={"output.render": False}))[0])
    per_call_us = (statistics.median(python) - statistics.median(builtin)) / calls * 1e6
    print(f"50 s driving straight, {calls} control ticks (median of {args.repeat}):")
    print(f"  C++ avoider {statistics.median(builtin):.3f} s, Python avoider {statistics.median(python):.3f} s:"
          f" {per_call_us:.1f} us a call")
    print(f"one lap of paper_empty with its baseline (median of {args.repeat}):")
    print(f"  protean run (a process) {statistics.median(cli):.3f} s, protean.run {statistics.median(module):.3f} s:"
          f" ratio {statistics.median(module) / statistics.median(cli):.3f}")


if __name__ == "__main__":
    main()
