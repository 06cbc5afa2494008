#!/usr/bin/python3
"""The per-control-step overhead of springbok.Simulation (issue 30): the wall
time of sim.step(10) called 1,000 times, against one sim.step(10_000), on the
walking cube; medians of several repeats. The first includes everything a
Python controller pays per call on top of the steps: the call, the GIL
released and taken back, the signal check.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_control_overhead.py [--repeats 15]

Also times a control step that reads the positions and sets every spring's
rest length (what a closed-loop controller does). Prints the figures and the
CPU (bench/cpu_name.py: lscpu's model name). Not a pass/fail test.
"""
import argparse
import statistics
import time
from pathlib import Path

import springbok
from cpu_name import cpu_name  # bench/cpu_name.py, beside this script

STEPS, CHUNK = 10_000, 10


def timed(scene, control):
    sim = springbok.Simulation(scene)
    start = time.perf_counter()
    control(sim)
    elapsed = time.perf_counter() - start
    assert sim.steps == STEPS and sim.status == "ok"
    return elapsed


def one_call(sim):
    sim.step(STEPS)


def chunks(sim):
    for _ in range(STEPS // CHUNK):
        sim.step(CHUNK)


def chunks_with_actuation(sim):
    rest = sim.rest
    for _ in range(STEPS // CHUNK):
        z = sim.positions[:, 2]
        sim.set_actuation(rest=rest * (1.0 + 0.01 * (z.mean() > 0.05)))
        sim.step(CHUNK)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--scene", default=str(Path(__file__).resolve().parents[1] / "scenes/walking_cube.toml"))
    args = parser.parse_args()
    scene = springbok.Scene.from_file(args.scene)
    runs = {"step(10_000) once": one_call, "step(10) x 1,000": chunks,
            "step(10) x 1,000, reading positions and setting rest lengths": chunks_with_actuation}
    timed(scene, one_call)  # warm up: the kernels' first use, the caches
    medians = {name: statistics.median(timed(scene, f) for _ in range(args.repeats)) for name, f in runs.items()}
    base = medians["step(10_000) once"]
    sim = springbok.Simulation(scene)
    print(f"CPU: {cpu_name()}; SIMD target {sim.simd}; {sim.n_masses} masses, {sim.n_springs} springs, "
          f"{STEPS} steps; medians of {args.repeats} runs")
    for name, seconds in medians.items():
        extra = (seconds - base) / (STEPS // CHUNK) if seconds is not base else 0.0
        line = f"  {name:62s} {1e3 * seconds:8.3f} ms  {1e9 * seconds / STEPS:7.1f} ns/step"
        print(line + (f"  overhead {1e6 * extra:6.2f} us per control step" if extra else ""))


if __name__ == "__main__":
    main()
