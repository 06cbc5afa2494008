"""Your own optimiser on springbok's fitness: a (1 + lambda) evolution strategy
in numpy evolving the notes' cube gait (per-spring k, b, c) of
launch/configs/gait.toml, each generation's children scored in one batch by
the run's own fitness (the figure `springbok evolve` would record).

    PYTHONPATH=build/python /usr/bin/python3 docs/examples/gait_es.py [GENERATIONS] [LAMBDA]
"""
import sys
import tomllib
from pathlib import Path

import numpy as np

import springbok

config_path = Path(__file__).resolve().parents[2] / "launch/configs/gait.toml"
generations = int(sys.argv[1]) if len(sys.argv) > 1 else 30
children = int(sys.argv[2]) if len(sys.argv) > 2 else 16

config = springbok.load_config(config_path)
ranges = tomllib.loads(config_path.read_text())["genome"]     # k, b, c: [lo, hi] per spring
springs = (config.genome_length - 1) // 3                    # genome: k..., b..., c..., omega
lo = np.repeat([ranges["k"][0], ranges["b"][0], ranges["c"][0]], springs)
hi = np.repeat([ranges["k"][1], ranges["b"][1], ranges["c"][1]], springs)
rng = np.random.default_rng(1)

parent = config.random_genomes(1)[0]
scored = config.evaluate(parent[None])
best, body_length = scored["fitness"][0], scored["body_length"][0]
step, evaluations = 0.1, 1                                   # mutation step, as a fraction of each range
for generation in range(generations):
    brood = np.repeat(parent[None], children, axis=0)
    brood[:, :-1] += step * (hi - lo) * rng.standard_normal((children, 3 * springs))
    k_and_b, c = slice(0, 2 * springs), slice(2 * springs, 3 * springs)
    brood[:, k_and_b] = np.clip(brood[:, k_and_b], lo[k_and_b], hi[k_and_b])
    brood[:, c] = lo[c] + (brood[:, c] - lo[c]) % (hi[c] - lo[c])   # a phase wraps
    scored = config.evaluate(brood)
    evaluations += children
    fitness = np.where(scored["valid"], scored["fitness"], -np.inf)   # a diverged gait never wins
    if fitness.max() > best:
        parent, best, step = brood[fitness.argmax()], fitness.max(), min(step * 1.5, 0.3)
    else:
        step *= 0.8
    speed = best / body_length / config.duration
    print(f"generation {generation + 1:3d}: {best:.4f} {config.fitness_unit} in {config.duration:g} s, "
          f"{speed:.3f} body lengths/s, step {step:.3f}")
print(f"best gait: {speed:.3f} body lengths/s after {evaluations} evaluations")
