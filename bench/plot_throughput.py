#!/usr/bin/python3
"""Draws docs/img/throughput.png from the JSON of `springbok bench --json`.

    build/springbok bench --json > bench.json
    /usr/bin/python3 bench/plot_throughput.py bench.json            # -> docs/img/throughput.png
    build/springbok bench --json | /usr/bin/python3 bench/plot_throughput.py - --out chart.png

Spring evaluations per second against scene size (springs per step, log x), one
line per SIMD target on 1 thread (the default target on 2 threads too), the
batches of 64 robots, the naive baseline, and reference lines for the figures
the course notes quote (1.5 M springs/s per C++ core, 600 M/s on a GPU), the
CUDA library's claimed 400 M/s and the AVX-512 batch goal.
Needs Debian's python3-matplotlib (apt-get install python3-matplotlib).
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

REFERENCES = [  # (springs/s, label, colour, style)
    (800e6, "goal on AVX-512: batch 800 M/s", "0.45", (0, (1, 3))),
    (600e6, "notes: GPU, 600 M/s", "tab:purple", (0, (6, 3))),
    (400e6, "CUDA library's claim, 400 M/s", "tab:brown", (0, (2, 2))),
    (1.5e6, "notes: C++, 1.5 M/s per core", "tab:red", (0, (6, 3))),
]


def rate_label(value, _pos=None):
    if value >= 1e9:
        return f"{value / 1e9:g} G/s"
    if value >= 1e6:
        return f"{value / 1e6:g} M/s"
    if value >= 1e3:
        return f"{value / 1e3:g} k/s"
    return f"{value:g}/s"


def size_label(value, _pos=None):
    return f"{value:,.0f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", help="output of `springbok bench --json` ('-' for stdin)")
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--out", default=os.path.join(here, "..", "docs", "img", "throughput.png"))
    args = parser.parse_args()

    report = json.load(sys.stdin if args.json == "-" else open(args.json))
    fig, ax = plt.subplots(figsize=(8.2, 5.6), dpi=100)
    ax.set_xscale("log")
    ax.set_yscale("log")

    colours = {"avx512": "tab:green", "avx2": "tab:blue", "sse4": "tab:cyan", "neon": "tab:cyan",
               "scalar": "tab:gray"}
    values = []
    for table in report["tables"]:
        colour = colours.get(table["simd"], "tab:blue")
        rows = table["rows"]
        single = [r for r in rows if r.get("models", 1) == 1]
        batches = [r for r in rows if r.get("models", 1) > 1]
        ax.plot([r["springs"] for r in single], [r["one_thread"]["median"] for r in single], "o-",
                color=colour, lw=2, ms=6, label=f"{table['simd']}, 1 thread", zorder=5)
        two = [r for r in single if "two_threads" in r]
        if two and table["simd"] == report["simd"]:
            ax.plot([r["springs"] for r in two], [r["two_threads"]["median"] for r in two], "s--",
                    color=colour, lw=1.5, ms=6, label=f"{table['simd']}, 2 threads", zorder=5)
        for r in single:
            m = r["one_thread"]
            ax.vlines(r["springs"], m["min"], m["max"], color=colour, lw=1, alpha=0.6)
            values.append(m["min"])
        for b in batches:
            marker = "*" if "same-shape" in b["scene"] else "P"
            ax.plot(b["springs"], b["one_thread"]["median"], marker, color=colour, ms=13, mec="k",
                    mew=0.6, zorder=6)
            values.append(b["one_thread"]["min"])
    ax.plot([], [], "*", color="w", mec="k", ms=13, label="batch of 64 same-shape 3x3x3 robots, 1 thread")
    ax.plot([], [], "P", color="w", mec="k", ms=13, label="batch of 64 morphologies of one grid, 1 thread")

    naive = report.get("naive", [])
    sizes = {"single cube": 28, "3x3x3 lattice": 468, "10x10x10 lattice": 14230}
    base = [(sizes[n["name"]], n["median"]) for n in naive if n["name"] in sizes]
    if base:
        ax.plot([b[0] for b in base], [b[1] for b in base], "D--", color="tab:red", lw=1.5, ms=6,
                label="naive object-oriented baseline, 1 thread")
        values += [b[1] for b in base]

    for value, label, colour, style in REFERENCES:
        ax.axhline(value, color=colour, ls=style, lw=1.2, zorder=1)
        ax.text(1.02, value, label, transform=ax.get_yaxis_transform(), va="center",
                fontsize=8, color=colour)

    low = min([1e6] + [v for v in values if v > 0])
    ax.set_xlim(15, 2.5e5)
    ax.set_ylim(low / 1.5, 2e9)
    ax.xaxis.set_major_formatter(FuncFormatter(size_label))
    ax.yaxis.set_major_formatter(FuncFormatter(rate_label))
    ax.set_xlabel("scene size: springs per step (the batch: all 64 robots)")
    ax.set_ylabel("spring evaluations per second")
    machine = report.get("machine", {})
    ax.set_title(
        f"springbok throughput (median of {report['options']['trials']} interleaved trials)\n"
        f"{machine.get('cpu', '?')}, {machine.get('logical_cpus', '?')} cores, "
        f"{machine.get('compiler', '?')}, {report.get('date', '')[:10]}", fontsize=10)
    ax.grid(True, which="major", alpha=0.3)
    ax.grid(True, which="minor", alpha=0.08)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, fontsize=8,
              frameon=False)
    fig.subplots_adjust(left=0.1, right=0.74, top=0.9, bottom=0.23)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=100)
    size = os.path.getsize(args.out)
    print(f"wrote {args.out} ({size / 1024:.0f} KB)")
    if size > 200 * 1024:
        print("warning: larger than 200 KB", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
