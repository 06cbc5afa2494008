#!/usr/bin/python3
"""Charts of a springbok accuracy study: work-precision per scene, stability
limits measured against theory, and fitness fidelity across dt. Reads the CSV
tables `springbok study --out DIR` wrote and writes PNGs next to them.

    /usr/bin/python3 study/plot_study.py DIR

Uses Debian's python3-matplotlib (run it with /usr/bin/python3).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402

DPI = 100
METHODS = ["explicit_euler", "symplectic_euler", "verlet", "rk4", "implicit_euler"]
COLOURS = {"explicit_euler": "#d62728", "symplectic_euler": "#1f77b4", "verlet": "#2ca02c",
           "rk4": "#9467bd", "implicit_euler": "#ff7f0e"}


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text not in ("", None) else math.nan


def work_precision(d):
    points = rows(os.path.join(d, "work_precision.csv"))
    orders = {(r["scene"], r["method"]): r for r in rows(os.path.join(d, "orders.csv"))}
    scenes = list(dict.fromkeys(p["scene"] for p in points))
    fig, axes = plt.subplots(len(scenes), 3, figsize=(15, 4.2 * len(scenes)), dpi=DPI, squeeze=False)
    for row, scene in zip(axes, scenes):
        for method in METHODS:
            mine = [p for p in points if p["scene"] == scene and p["method"] == method]
            if not mine:
                continue
            ok = [p for p in mine if p["status"] == "ok" and number(p["error"]) > 0]
            diverged = sum(1 for p in mine if p["status"] == "diverged")
            o = orders.get((scene, method))
            label = method
            if o and o["fitted"] == "yes":
                label += f"  (order {float(o['order']):.2f})"
            if diverged:
                label += f"  [{diverged} diverged]"
            err = [number(p["error"]) for p in ok]
            for ax, key in zip(row, ("dt", "force_evaluations", "wall_s")):
                ax.loglog([number(p[key]) for p in ok], err, "o-", color=COLOURS.get(method), markersize=4,
                          linewidth=1.3, label=label if key == "dt" else method)
        row[0].set_xlabel("dt [s]")
        row[1].set_xlabel("force evaluations")
        row[2].set_xlabel("wall time [s] (median of repeats)")
        measure = ("COM horizontal displacement error [m]" if scene.startswith("walking")
                   else "max position error [m]")
        row[0].set_ylabel(f"{scene}\n{measure}")
        for ax in row:
            ax.grid(True, which="both", alpha=0.3)
        row[0].legend(fontsize=8, frameon=False)
    fig.suptitle("work-precision (damping per second held fixed across dt; diverged runs left out)", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.985))
    out = os.path.join(d, "work_precision.png")
    fig.savefig(out)
    plt.close(fig)
    return out


def stability(d):
    table = rows(os.path.join(d, "stability.csv"))
    scenes = list(dict.fromkeys(r["scene"] for r in table))
    fig, axes = plt.subplots(1, len(scenes), figsize=(5.5 * len(scenes), 4.5), dpi=DPI, squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        mine = [r for r in table if r["scene"] == scene]
        x = range(len(mine))
        measured = [number(r["measured_dt"]) for r in mine]

        def limit(key):
            return [v if v > 0 and math.isfinite(v) else math.nan for v in (number(r[key]) for r in mine)]

        bars = [(measured, "measured (bisection)", "#1f77b4"),
                (limit("theory_dt"), "theory, ω_max at the start", "#aaaaaa")]
        if any(math.isfinite(v) for v in limit("theory_contact_dt")):
            bars.append((limit("theory_contact_dt"), "theory, largest ω_max along the run", "#555555"))
        if "theory_bound_dt" in mine[0] and limit("theory_bound_dt") != limit("theory_dt"):
            bars.append((limit("theory_bound_dt"), "theory, K_G on every node (scene check)", "#000000"))
        width = 0.8 / len(bars)
        for k, (values, label, colour) in enumerate(bars):
            ax.bar([i + (k - (len(bars) - 1) / 2) * width for i in x], values, width=width, label=label, color=colour)
        for i, r in enumerate(mine):
            if r["stable_everywhere"] == "yes":
                ax.annotate("stable to\nthe largest\ndt tried", (i - 0.4, measured[i]), fontsize=7, va="bottom")
        ax.set_yscale("log")
        ax.set_xticks(list(x))
        ax.set_xticklabels([r["method"].replace("_", "\n") for r in mine], fontsize=8)
        ax.set_title(scene)
        ax.set_ylabel("largest stable dt [s]")
        ax.grid(True, axis="y", which="both", alpha=0.3)
        ax.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    out = os.path.join(d, "stability.png")
    fig.savefig(out)
    plt.close(fig)
    return out


def fidelity(d):
    table = rows(os.path.join(d, "fidelity.csv"))
    gaits = rows(os.path.join(d, "fidelity_gaits.csv"))
    sweep = [r for r in table if r["within"] in ("yes", "no")]
    floor = [r for r in table if r["within"] == "floor"]
    dt = [number(r["dt"]) for r in sweep]
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(16, 4.5), dpi=DPI)
    a.semilogx(dt, [number(r["spearman"]) for r in sweep], "o-", color="#1f77b4")
    a.axhline(0.99, color="#999999", linestyle="--", label="0.99")
    top = max((number(r["noise"]) for r in floor), default=0.0)
    floor = [r for r in floor if number(r["noise"]) == top]  # the saturated level
    for i, r in enumerate(floor):
        a.axhline(number(r["spearman"]), color="#2ca02c", linestyle=":",
                  label=f"chaos floor ({top:g} spring noise)" if i == 0 else None)
    a.set_xlabel("dt [s]")
    a.set_ylabel("Spearman rank correlation vs reference")
    a.legend(frameon=False)
    b.loglog(dt, [max(number(r["median_rel_error"]), 1e-12) for r in sweep], "o-", color="#d62728")
    b.axhline(0.01, color="#999999", linestyle="--", label="1%")
    for i, r in enumerate(floor):
        b.axhline(number(r["median_rel_error"]), color="#2ca02c", linestyle=":",
                  label=f"chaos floor ({top:g} spring noise)" if i == 0 else None)
    b.set_xlabel("dt [s]")
    b.set_ylabel("median relative fitness error")
    b.legend(frameon=False)
    reference = [number(g["reference"]) for g in gaits]
    for column in [k for k in gaits[0] if k.startswith("dt=")]:
        values = [number(g[column]) for g in gaits]
        pairs = [(r, v) for r, v in zip(reference, values) if math.isfinite(r) and math.isfinite(v)]
        c.plot([p[0] for p in pairs], [p[1] for p in pairs], ".", markersize=4, label=column)
    lo = min(reference) if reference else 0.0
    hi = max(reference) if reference else 1.0
    c.plot([lo, hi], [lo, hi], color="black", linewidth=0.8)
    c.set_xlabel("fitness at the reference dt [m]")
    c.set_ylabel("fitness at dt [m]")
    c.legend(fontsize=7, frameon=False)
    for ax in (a, b, c):
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"fitness fidelity of {len(gaits)} random gaits (reference dt = {number(table[0]['dt']):g} s)", fontsize=12)
    fig.tight_layout()
    out = os.path.join(d, "fidelity.png")
    fig.savefig(out)
    plt.close(fig)
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_study.py DIR")
    d = sys.argv[1]
    parts = [("work_precision.csv", work_precision), ("stability.csv", stability), ("fidelity.csv", fidelity)]
    made = [plot(d) for name, plot in parts if os.path.exists(os.path.join(d, name))]
    if not made:
        sys.exit(f"plot_study.py: {d}: no study tables (work_precision.csv, stability.csv, fidelity.csv)")
    print("charts " + " ".join(made))


if __name__ == "__main__":
    main()
