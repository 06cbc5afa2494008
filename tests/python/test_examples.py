"""docs/PYTHON.md's examples run as the page shows them and do what it says
(the closed-loop controller's test is in test_simulation.py)."""
import os
import re
import subprocess
import sys


def run_example(source, name, *args, cwd=None):
    done = subprocess.run([sys.executable, str(source / "docs/examples" / name), *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, env=os.environ)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_the_energy_plot_is_drawn_and_its_ledger_balances(source, tmp_path):
    out = run_example(source, "energy_plot.py", source / "scenes/bouncing_cube.toml", tmp_path / "energy.png")
    image = (tmp_path / "energy.png").read_bytes()
    assert image.startswith(b"\x89PNG") and len(image) > 20_000
    drift = float(re.search(r"balance kept to ([0-9.e+-]+) of the initial", out).group(1))
    assert 0 < drift < 0.05


def test_the_evolution_strategy_climbs_and_counts_its_evaluations(source):
    out = run_example(source, "gait_es.py", 12, 8)
    best = [float(x) for x in re.findall(r"generation +\d+: ([0-9.]+) m", out)]
    assert len(best) == 12 and best == sorted(best)   # (1 + lambda): never worse
    assert best[-1] > best[0] > 0
    assert "after 97 evaluations" in out
