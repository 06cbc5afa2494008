"""A closed-loop controller: the walking cube walks to a goal and stops there.

Every control step (10 ms) the controller reads the masses' positions, takes
the cube's centre along x (equal masses: their mean) and scales the gait's
breathing amplitudes by how far the goal still is: the whole gait within
GOAL - x >= 3 cm, none once there. A proportional controller, with the gait's
own phases. Open loop, the same gait walks straight past the goal.

    PYTHONPATH=build/python python3 docs/examples/closed_loop.py [scene.toml]
"""
import sys
from pathlib import Path

import numpy as np

import springbok

GOAL = 0.30          # where to stop, along x [m]
SLOW_DOWN = 0.03     # distance over which the gait fades out [m]
CONTROL_STEPS = 100  # simulation steps per control step (dt = 0.1 ms: 10 ms)
DURATION = 10.0      # [s]

path = sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "scenes/walking_cube.toml"
scene = springbok.Scene.from_file(str(path))
gait = scene.b       # each spring's breathing amplitude [-]

sim = springbok.Simulation(scene)
track = []                                   # x at each control step [m]
while sim.t < DURATION:
    x = sim.x.mean()                         # sensor: a view of the state, no copy
    sim.set_actuation(b=gait * np.clip((GOAL - x) / SLOW_DOWN, 0.0, 1.0))
    sim.step(CONTROL_STEPS)
    track.append(x)
last_second = abs(track[-1] - track[-100])   # 100 control steps [m]

open_loop = springbok.Simulation(scene)
open_loop.step(sim.steps)
print(f"closed loop: stopped at x = {sim.com[0]:.3f} m (goal {GOAL:.3f} m) after {sim.t:.1f} s, "
      f"{1000 * last_second:.1f} mm in the last second")
print(f"open loop:   x = {open_loop.com[0]:.3f} m")
