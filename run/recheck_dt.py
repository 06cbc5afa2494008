#!/usr/bin/python3
"""Re-simulates an evolved champion at a finer time step, damping per second held fixed.

    build/springbok evolve --config launch/configs/gait.toml ... --champion-scene champ.toml
    /usr/bin/python3 run/recheck_dt.py champ.toml --factor 4 [--springbok build/springbok]

The scene's damping d is applied once per step, so `simulate --dt` alone
would change the damping per second; at dt / n the scene gets d^(1/n) per
step, the same d^(1/dt) per second. Fitness is measured as in evolution: the
net horizontal distance of the centre of mass from the end of the settle
time (the scene's breathing_ramp, as --champion-scene writes it) to the end.
The settle state comes from a second run that stops at the settle time (the
runs are deterministic, so it is the state the full run passes through).
Prints the fitness at dt and at dt / n, in m, body lengths and body lengths
per second, and the relative change.
"""
import argparse
import json
import math
import os
import re
import subprocess
import tempfile
import tomllib


def with_step(text, dt, damping):
    """The scene text with [simulation] dt and damping replaced."""
    head, sep, rest = text.partition("[simulation]")
    end = re.search(r"^\[", rest, flags=re.M)
    section, tail = (rest[: end.start()], rest[end.start():]) if end else (rest, "")
    section = re.sub(r"^dt = .*$", f"dt = {dt!r}", section, flags=re.M)
    section = re.sub(r"^damping = .*$", f"damping = {damping!r}", section, flags=re.M)
    if "damping = " not in section:  # the scene default is 1.0: nothing to rescale
        section = f"\ndamping = {damping!r}" + section
    return head + sep + section + tail


def com_end(springbok, scene, duration):
    out = subprocess.run([springbok, "simulate", scene, "--duration", repr(duration), "--json"],
                         check=True, capture_output=True, text=True).stdout
    summary = json.loads(out)
    if summary["status"] != "ok":
        raise SystemExit(f"{scene}: diverged: {summary.get('cause')}")
    return summary["com_end"], summary["steps"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", help="champion scene from `springbok evolve --champion-scene`")
    parser.add_argument("--factor", type=int, default=4, help="dt is divided by this")
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--springbok", default=os.path.join(here, "..", "build", "springbok"))
    args = parser.parse_args()

    text = open(args.scene).read()
    scene = tomllib.loads(text)
    sim = scene["simulation"]
    dt, damping = sim["dt"], sim.get("damping", 1.0)
    settle, duration = sim.get("breathing_ramp", 0.0), sim["duration"]
    xs = [m["position"][0] for m in scene["mass"]]
    ys = [m["position"][1] for m in scene["mass"]]
    length = max(max(xs) - min(xs), max(ys) - min(ys))
    measured = duration - settle

    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in (1, args.factor):
            path = os.path.join(tmp, f"dt_{n}.toml")
            open(path, "w").write(with_step(text, dt / n, damping ** (1.0 / n)))
            start, _ = com_end(args.springbok, path, settle)
            end, steps = com_end(args.springbok, path, duration)
            distance = math.hypot(end[0] - start[0], end[1] - start[1])
            results.append(distance)
            print(f"dt = {dt / n:.6g} s, damping {damping ** (1.0 / n):.9g} per step ({steps} steps): "
                  f"{distance:.4f} m = {distance / length:.4f} body lengths in {measured:g} s = "
                  f"{distance / length / measured:.4f} body lengths/s")
    change = (results[1] - results[0]) / results[0]
    print(f"body length {length:.4f} m; change at dt / {args.factor}: {100 * change:+.1f} %")


if __name__ == "__main__":
    main()
