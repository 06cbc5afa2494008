#!/usr/bin/python3
"""Draws learning curves from a CSV of run/learning_curves_csv.py.

    /usr/bin/python3 run/plot_learning_curves.py docs/data/curves_gait.csv [MORE.csv ...] \\
        --title "Gait" --out docs/img/curves_gait.png --line 1.03 "published GA" > table.md

x: evaluations; y: best fitness so far in body lengths per second of measured
time; per algorithm the mean over seeds with a band of plus and minus one
standard error (sample standard deviation / sqrt(seeds)). Each run's curve is
a step function: after x evaluations a run has the best of its last
generation that ended at or before x. `--line VALUE LABEL` draws a reference
line (repeatable). Several CSVs are drawn together (a variant's runs, named
with learning_curves_csv.py --name, next to the set). Prints a markdown table of the runs' final values (mean,
SE, min, max per algorithm) to stdout. Needs Debian's python3-matplotlib.
"""
import argparse
import csv
import math
import statistics
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAMES = {"ga": "GA", "hill_climber": "hill climber", "random_search": "random search",
         "ga_elitism4": "GA, elitism 4", "ga_afpo": "GA, AFPO"}
COLOURS = {"ga": "tab:blue", "hill_climber": "tab:orange", "random_search": "tab:green",
           "ga_elitism4": "tab:purple", "ga_afpo": "tab:red"}
# for the names --name gives: each its own colour, in the order drawn
OTHER_COLOURS = ["tab:red", "tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray"]


def name(algorithm):
    return NAMES.get(algorithm, algorithm.replace("_", " "))


def ordered(runs):
    """Known algorithms in NAMES' order, then any others by name."""
    known = list(NAMES)
    return sorted(runs, key=lambda a: (known.index(a) if a in known else len(known), a))


def load(paths):
    """{algorithm: {seed: [(evaluations, bl_per_s or None, best or None)]}}, and the unit and T."""
    runs = defaultdict(lambda: defaultdict(list))
    unit = duration = None
    for row in (row for path in paths for row in csv.DictReader(open(path))):
        value = float(row["bl_per_s"]) if row["bl_per_s"] else None
        best = float(row["best"]) if row["best"] else None
        runs[row["algorithm"]][int(row["seed"])].append((int(row["evaluations"]), value, best))
        unit, duration = row["unit"], float(row["duration"])
    for seeds in runs.values():
        for points in seeds.values():
            points.sort()
    return runs, unit, duration


def at(points, x):
    """The run's best so far after x evaluations (None before its first generation ends)."""
    value = None
    for evaluations, v, _ in points:
        if evaluations > x:
            break
        value = v
    return value


def mean_se(values):
    m = statistics.fmean(values)
    se = statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else 0.0
    return m, se


def plot(runs, title, out, lines):
    budget = max(p[-1][0] for seeds in runs.values() for p in seeds.values())
    xs = [round(budget * i / 400) for i in range(401)]
    fig, ax = plt.subplots(figsize=(8, 5), dpi=100)
    others = iter(OTHER_COLOURS)
    for algorithm in ordered(runs):
        seeds = runs[algorithm]
        x_kept, means, lo, hi = [], [], [], []
        for x in xs:
            values = [at(points, x) for points in seeds.values()]
            if any(v is None for v in values):
                continue  # plotted only where every seed has a value
            m, se = mean_se(values)
            x_kept.append(x), means.append(m), lo.append(m - se), hi.append(m + se)
        colour = COLOURS.get(algorithm) or next(others, "black")
        ax.plot(x_kept, means, color=colour, label=f"{name(algorithm)} ({len(seeds)} seed{'' if len(seeds) == 1 else 's'})")
        ax.fill_between(x_kept, lo, hi, color=colour, alpha=0.25, linewidth=0)
    for value, label in lines:
        ax.axhline(value, color="0.4", linestyle=(0, (4, 3)), linewidth=1)
        # at the right end, under the curves' late plateaus rather than their early rise
        ax.annotate(label, (budget, value), xytext=(-4, 2), textcoords="offset points", ha="right",
                    fontsize=8, color="0.25")
    ax.set_xlim(0, budget)
    ax.set_ylim(0, ax.get_ylim()[1] * 1.05)  # room above the highest line's label
    ax.set_xlabel("evaluations")
    ax.set_ylabel("best fitness so far [body lengths / s]")
    ax.set_title(title + "\nmean \u00b1 standard error over seeds")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(out)


def table(runs, unit, duration):
    raw = "m" if unit == "m" else "body lengths"
    print(f"| algorithm | seeds | evaluations | mean [bl/s] | SE | min | max | mean [{raw} in {duration:g} s] |")
    print("|---|---|---|---|---|---|---|---|")
    for algorithm in ordered(runs):
        finals = [points[-1] for points in runs[algorithm].values()]
        values = [f[1] for f in finals]
        m, se = mean_se(values)
        counts = sorted({f[0] for f in finals})
        evaluations = ", ".join(f"{c:,}" for c in counts)
        raw_mean = statistics.fmean(f[2] for f in finals)
        print(f"| {name(algorithm)} | {len(finals)} | {evaluations} | {m:.3f} | {se:.3f} | "
              f"{min(values):.3f} | {max(values):.3f} | {raw_mean:.3f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--title", default="")
    parser.add_argument("--line", nargs=2, action="append", default=[], metavar=("VALUE", "LABEL"))
    args = parser.parse_args()
    runs, unit, duration = load(args.csv)
    plot(runs, args.title, args.out, [(float(v), label) for v, label in args.line])
    table(runs, unit, duration)


if __name__ == "__main__":
    main()
