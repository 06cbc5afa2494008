#!/usr/bin/python3
"""A batch of 64 same-shape 3 x 3 x 3 robots (`springbok bench`'s) stepped
from Python with springbok.simulate_batch against the same batch from C++
(build/bench/fixed_run batch: evaluate_batch, as the bench times it), in turn
A B A B, one thread, on one SIMD target. Prints each side's median spring
evaluations per second, the ratio pair by pair, and the CPU.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py [--simd avx512] [--pairs 7] [--seconds 1.0]

Python's figure is the call's stepping (the GIL released around
core's run_batch); the whole call, which also resolves each scene's time step
and builds its model, is printed beside it. Not a pass/fail test.
"""
import argparse
import re
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import springbok
from cpu_name import cpu_name

BUILD = Path(__file__).resolve().parents[1] / "build"


def cpp_rate(fixed_run, simd, seconds):
    out = subprocess.run([str(fixed_run), "batch", simd, "0", str(seconds)], capture_output=True, text=True,
                         check=True).stdout
    return float(re.search(r"; ([0-9.e+]+) spring evaluations/s", out).group(1))


def python_rate(scenes, simd, seconds):
    start = time.perf_counter()
    batch = springbok.simulate_batch(scenes, duration=seconds, threads=1, simd=simd)
    whole = time.perf_counter() - start
    assert batch["status"] == ["ok"] * len(scenes), batch["cause"]
    evaluations = batch["spring_evals_per_s"] * batch["wall_s"]
    return batch["spring_evals_per_s"], evaluations / whole


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--simd", default="", help="SIMD target (default: the widest this CPU runs)")
    parser.add_argument("--pairs", type=int, default=7)
    parser.add_argument("--seconds", type=float, default=1.0, help="simulated seconds per trial")
    parser.add_argument("--fixed-run", default=str(BUILD / "bench/fixed_run"))
    a = parser.parse_args()
    simd = a.simd or springbok.simulate(springbok.Scene.from_toml(
        "[simulation]\ndt = 1e-3\nduration = 0\n[[mass]]\nposition = [0, 0, 0]\nmass = 1\n")).simd
    with tempfile.TemporaryDirectory() as folder:
        subprocess.run([a.fixed_run, "scenes", folder], check=True, capture_output=True)
        scenes = [springbok.Scene.from_file(str(p)) for p in sorted(Path(folder).glob("robot_*.toml"))]
    cpp, py, whole = [], [], []
    for _ in range(a.pairs):
        cpp.append(cpp_rate(a.fixed_run, simd, a.seconds))
        stepping, call = python_rate(scenes, simd, a.seconds)
        py.append(stepping)
        whole.append(call)
    ratios = [p / c for p, c in zip(py, cpp)]
    print(f"{cpu_name()}; {len(scenes)} robots, {scenes[0].n_springs} springs each, {a.seconds:g} s simulated, "
          f"1 thread, {simd}, {a.pairs} pairs")
    print(f"C++ (fixed_run batch)        {statistics.median(cpp) / 1e6:8.1f} M spring evaluations/s")
    print(f"Python (simulate_batch)      {statistics.median(py) / 1e6:8.1f} M spring evaluations/s")
    print(f"Python, whole call           {statistics.median(whole) / 1e6:8.1f} M spring evaluations/s")
    print(f"Python / C++ pair by pair    median {statistics.median(ratios):.3f}, "
          f"range {min(ratios):.3f} .. {max(ratios):.3f}")


if __name__ == "__main__":
    main()
