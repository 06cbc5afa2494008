#!/usr/bin/python3
"""Charts and an index.html of one or more run files (`springbok evolve --out`).

    /usr/bin/python3 run/report_runs.py --out DIR RUN.h5 [RUN.h5 ...] [--video champion.mp4]

What `springbok report` runs (which checks the files first and renders the
champion's video). Reads each run through its checkpoint's share of the
history (the rows RUN.h5's history_* attributes count) and writes in DIR:
  fitness.png      best so far and mean fitness against evaluations; several
                   runs of one algorithm drawn as mean +- standard error
                   (sample standard deviation / sqrt(runs)), algorithms side by side
  evaluations.png  every evaluation as a dot (invalid ones as crosses at the bottom)
  diversity.png    the mean pairwise genome distance of each island, per generation
  migrations.png   how many migrants went from each island to each other one
  index.html       the runs, these charts, and the video when given
The run files of every job of a split run (evolve --group) make one run:
their islands side by side, their evaluations in the order one job makes them.
Needs Debian's python3-matplotlib and python3-h5py.
"""
import argparse
import html
import math
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_learning_curves import COLOURS, at, mean_se, name, ordered  # noqa: E402


class Run:
    """What the charts need of one run file, cut to its checkpoint."""

    def __init__(self, path):
        self.path = path
        with h5py.File(path, "r") as f:
            a = f.attrs
            self.algorithm = a["algorithm"]
            self.kind = a["genome_kind"]
            self.seed = int(a["seed"])
            self.generation = int(a["generation"])
            self.complete = bool(a["complete"])
            self.unit = f["history/best"].attrs["units"]
            G, E, M = (int(a[k]) for k in ("history_generations", "history_evaluations", "history_migrations"))
            h = f["history"]
            self.evaluations_total = h["evaluations_total"][:G]
            self.best = h["best"][:G]              # (G, islands), after survival
            self.mean = h["mean"][:G]
            self.diversity = h["diversity"][:G]
            e = f["evaluations"]
            self.fitness = e["fitness"][:E]
            self.valid = e["valid"][:E].astype(bool)
            self.island = e["island"][:E]
            m = f["migrations"]
            self.migrations = (m["from"][:M], m["to"][:M])
            self.champion = (f["champion"].attrs["name"], float(f["champion"].attrs["fitness"]))
            self.run_id = int(a["run_id"])
            self.group = (int(a["group_index"]), int(a["group_count"]))
            self.generation_of, self.id_of = e["generation"][:E], e["id"][:E]
        self.islands = self.best.shape[1]

    @staticmethod
    def merged(parts):
        """The jobs of one split run, in group order, as one run."""
        run = parts[0]
        if len({p.generation for p in parts}) > 1:
            sys.exit("report: the jobs of split run " + " ".join(p.path for p in parts) +
                     " are at different generations (" + ", ".join(str(p.generation) for p in parts) + ")")
        run.path = " + ".join(p.path for p in parts)
        run.complete = all(p.complete for p in parts)
        run.evaluations_total = sum(p.evaluations_total for p in parts)
        for field in ("best", "mean", "diversity"):
            setattr(run, field, np.concatenate([getattr(p, field) for p in parts], axis=1))
        generation = np.concatenate([p.generation_of for p in parts])
        ids = np.concatenate([p.id_of for p in parts])
        order = np.lexsort((ids, generation))
        for field in ("fitness", "valid", "island"):
            setattr(run, field, np.concatenate([getattr(p, field) for p in parts])[order])
        run.migrations = tuple(np.concatenate([p.migrations[k] for p in parts]) for k in (0, 1))
        run.champion = max((p.champion for p in parts), key=lambda c: c[1])
        run.islands = run.best.shape[1]
        return run

    def population_mean(self):
        """[(evaluations, mean fitness of the valid members over all islands or None)], per generation."""
        with np.errstate(all="ignore"):
            means = np.nanmean(self.mean, axis=1)
        return [(int(x), None if np.isnan(m) else float(m), None) for x, m in zip(self.evaluations_total, means)]

    def best_so_far(self):
        """[(evaluations, best valid fitness so far or None)], one point per generation."""
        points, best = [], None
        for evaluations, row in zip(self.evaluations_total, self.best):
            finite = row[np.isfinite(row)]
            if finite.size:
                best = max(best, float(finite.max())) if best is not None else float(finite.max())
            points.append((int(evaluations), best, None))
        return points


def band(curves):
    """Mean and mean +- standard error over the runs' step curves, where every run has a value."""
    budget = max(c[-1][0] for c in curves)
    kept, means, lo, hi = [], [], [], []
    for x in (round(budget * i / 400) for i in range(401)):
        values = [at(c, x) for c in curves]
        if any(v is None for v in values):
            continue
        m, se = mean_se(values)
        kept.append(x), means.append(m), lo.append(m - se), hi.append(m + se)
    return kept, means, lo, hi


def fitness_chart(runs, out):
    fig, ax = plt.subplots(figsize=(8, 5), dpi=100)
    groups = {}
    for run in runs:
        groups.setdefault(run.algorithm, []).append(run)
    for algorithm in ordered(groups):
        members = groups[algorithm]
        colour = COLOURS.get(algorithm, "tab:red")
        if len(members) == 1:
            run = members[0]
            xs, ys = zip(*[(x, y) for x, y, _ in run.best_so_far()])
            ax.step(xs, [np.nan if y is None else y for y in ys], where="post", color=colour,
                    label=f"{name(algorithm)}: best so far")
            xs, ys = zip(*[(x, y) for x, y, _ in run.population_mean()])
            ax.plot(xs, [np.nan if y is None else y for y in ys], color=colour, linestyle=":",
                    label=f"{name(algorithm)}: mean")
            continue
        for curves, style, what in (([r.best_so_far() for r in members], "-", "best so far"),
                                    ([r.population_mean() for r in members], ":", "mean")):
            kept, means, lo, hi = band(curves)
            ax.plot(kept, means, color=colour, linestyle=style, label=f"{name(algorithm)}: {what} ({len(members)} runs)")
            ax.fill_between(kept, lo, hi, color=colour, alpha=0.2, linewidth=0)
    ax.set_xlabel("evaluations")
    ax.set_ylabel(f"fitness [{runs[0].unit}]")
    several = any(sum(r.algorithm == a for r in runs) > 1 for a in {r.algorithm for r in runs})
    ax.set_title("best and mean fitness" + ("\nmean \u00b1 standard error over runs" if several else ""))
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def evaluations_chart(runs, out):
    fig, ax = plt.subplots(figsize=(8, 5), dpi=100)
    offset = 0
    floor = min((float(r.fitness[r.valid].min()) for r in runs if r.valid.any()), default=0.0)
    for k, run in enumerate(runs):
        order = np.arange(offset, offset + run.fitness.size)
        colours = run.island if len(runs) == 1 else np.full(run.fitness.size, k)
        ax.scatter(order[run.valid], run.fitness[run.valid], c=colours[run.valid], cmap="tab10", vmin=0, vmax=9,
                   s=4, linewidths=0)
        if (~run.valid).any():
            ax.scatter(order[~run.valid], np.full((~run.valid).sum(), floor), marker="x", color="tab:red", s=12,
                       label="invalid" if k == 0 else None)
        offset += run.fitness.size
    ax.set_xlabel("evaluation, in the order made" + (" (runs one after another)" if len(runs) > 1 else ""))
    ax.set_ylabel(f"fitness [{runs[0].unit}]")
    ax.set_title("every evaluation" + (", coloured by island" if len(runs) == 1 else ", coloured by run"))
    ax.grid(alpha=0.3)
    if any((~r.valid).any() for r in runs):
        ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def diversity_chart(runs, out):
    shown = runs[:4]
    fig, axes = plt.subplots(1, len(shown), figsize=(4 * len(shown) + 2, 4), dpi=100, squeeze=False)
    for ax, run in zip(axes[0], shown):
        for i in range(run.islands):
            ax.plot(np.arange(run.diversity.shape[0]), run.diversity[:, i], label=f"island {i}")
        ax.set_title(os.path.basename(run.path), fontsize=9)
        ax.set_xlabel("generation")
        ax.set_ylim(0, 1)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("mean pairwise genome distance")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("diversity per island" + (f" (the first {len(shown)} runs)" if len(runs) > len(shown) else ""))
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def migrations_chart(runs, out):
    islands = max(r.islands for r in runs)
    counts = np.zeros((islands, islands), dtype=int)
    for run in runs:
        np.add.at(counts, run.migrations, 1)
    fig, ax = plt.subplots(figsize=(2 + 0.6 * islands, 1.5 + 0.6 * islands), dpi=100)
    ax.imshow(counts, cmap="Blues")
    for i in range(islands):
        for j in range(islands):
            ax.text(j, i, str(counts[i, j]), ha="center", va="center", fontsize=8)
    ax.set_xlabel("to island")
    ax.set_ylabel("from island")
    ax.set_xticks(range(islands))
    ax.set_yticks(range(islands))
    ax.set_title(f"migrants ({counts.sum()} in all)")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def index_html(runs, video, out):
    rows = "".join(
        f"<tr><td>{html.escape(r.path)}</td><td>{html.escape(name(r.algorithm))}</td><td>{html.escape(r.kind)}</td>"
        f"<td>{r.seed}</td><td>{r.generation}{'' if r.complete else ' (not complete)'}</td>"
        f"<td>{r.fitness.size}</td><td>{int((~r.valid).sum())}</td>"
        f"<td>{html.escape(r.champion[0])}: {r.champion[1]:.4f} {html.escape(r.unit)}</td></tr>"
        for r in runs)
    charts = "".join(f'<h2>{title}</h2><img src="{png}" alt="{title}">' for png, title in (
        ("fitness.png", "Fitness"), ("evaluations.png", "Every evaluation"), ("diversity.png", "Diversity"),
        ("migrations.png", "Migrations")))
    film = (f'<h2>The champion</h2><p>{html.escape(runs[0].champion[0])} of {html.escape(runs[0].path)}</p>'
            f'<video src="{html.escape(video)}" controls loop muted autoplay width="960"></video>') if video else ""
    with open(out, "w") as f:
        f.write("<!doctype html><meta charset=utf-8><title>springbok report</title>"
                "<style>body{font-family:sans-serif;margin:2em}td,th{padding:0.2em 0.8em;text-align:left}"
                "img{max-width:100%}</style><h1>springbok report</h1>"
                "<table><tr><th>run file</th><th>algorithm</th><th>genome</th><th>seed</th><th>generations</th>"
                f"<th>evaluations</th><th>invalid</th><th>champion</th></tr>{rows}</table>{charts}{film}\n")


def whole_runs(files):
    """The runs, the jobs of a split run merged into one at the place of the first."""
    runs, split = [], {}
    for f in files:
        index, count = f.group
        if count <= 1:
            runs.append(f)
            continue
        key = (f.run_id, count)
        if key not in split:
            split[key] = {}
            runs.append(key)
        if index in split[key]:
            sys.exit(f"report: {f.path} and {split[key][index].path} are both group {index} of {count}")
        split[key][index] = f
    out = []
    for r in runs:
        if isinstance(r, Run):
            out.append(r)
            continue
        groups = split[r]
        missing = [g for g in range(r[1]) if g not in groups]
        if missing:
            first = next(iter(groups.values()))
            sys.exit(f"report: {first.path} is one of {r[1]} jobs of a split run: give the run file of every group "
                     f"(group {missing[0]} is missing)")
        out.append(Run.merged([groups[g] for g in range(r[1])]))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", required=True, help="folder to write into")
    parser.add_argument("--video", default="", help="the champion's video, a file name inside --out")
    args = parser.parse_args()
    runs = whole_runs([Run(p) for p in args.runs])
    units = {r.unit for r in runs}
    if len(units) > 1:
        sys.exit(f"report: the runs measure fitness in different units ({', '.join(sorted(units))})")
    os.makedirs(args.out, exist_ok=True)
    fitness_chart(runs, os.path.join(args.out, "fitness.png"))
    evaluations_chart(runs, os.path.join(args.out, "evaluations.png"))
    diversity_chart(runs, os.path.join(args.out, "diversity.png"))
    migrations_chart(runs, os.path.join(args.out, "migrations.png"))
    index_html(runs, args.video, os.path.join(args.out, "index.html"))


if __name__ == "__main__":
    main()
