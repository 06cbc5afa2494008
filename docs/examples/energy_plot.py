"""Simulate a scene and plot its energy ledger.

    PYTHONPATH=build/python /usr/bin/python3 docs/examples/energy_plot.py [SCENE.toml] [OUT.png]

The bouncing cube drops and bounces: kinetic and gravitational energy trade
places, the ground's penalty spring stores some at each impact, the springs
ring after it (the scene has no damping) and friction takes a step of energy
at each landing. The ledger's balance, total +
dissipated - actuation, stays at the initial energy; the last line printed
says how closely.
"""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")   # files, no window
import matplotlib.pyplot as plt

import springbok

here = Path(__file__).resolve().parents[2]
scene_path = sys.argv[1] if len(sys.argv) > 1 else str(here / "scenes/bouncing_cube.toml")
out = sys.argv[2] if len(sys.argv) > 2 else "energy.png"

scene = springbok.Scene.from_file(scene_path)
result = springbok.simulate(scene, duration=1.5, every=10)
ledger = result.ledger
balance = ledger["total"] + ledger["dissipated"] - ledger["actuation"]

fig, ax = plt.subplots(figsize=(10, 4.5))
for term in ("kinetic", "gravity", "spring", "ground", "dissipated"):
    ax.plot(result.times, ledger[term], label=term)
ax.plot(result.times, balance, "k--", label="total + dissipated - actuation")
ax.set_xlabel("time [s]")
ax.set_ylabel("energy [J]")
ax.set_title(f"{Path(scene_path).name}: {result.n_masses} masses, {result.integrator}, dt = {result.dt:g} s")
ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5))
fig.tight_layout()
fig.savefig(out, dpi=120)

drift = abs(balance - balance[0]).max() / abs(balance[0])
print(f"{result.steps} steps at {result.spring_evals_per_s / 1e6:.0f} M spring evaluations/s; wrote {out}")
print(f"ledger balance kept to {drift:.2e} of the initial {balance[0]:.4f} J")
