#!/usr/bin/python3
"""Draws docs/img/throughput.png from the JSON of `springbok bench --json`.

    build/springbok bench --json > bench.json
    /usr/bin/python3 bench/plot_throughput.py bench.json            # -> docs/img/throughput.png
    build/springbok bench --json | /usr/bin/python3 bench/plot_throughput.py - --out chart.png

Spring evaluations per second against scene size (springs per step, log x), on
1 and 2 threads, the batch of 64 robots, the naive baseline, and reference lines
for the figures the course notes quote (1.5 M springs/s per C++ core, 600 M/s on
a GPU), the CUDA library's claimed 400 M/s and the project's 300 M/s target.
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
    (600e6, "notes: GPU, 600 M/s", "tab:purple", (0, (6, 3))),
    (400e6, "CUDA library's claim, 400 M/s", "tab:brown", (0, (2, 2))),
    (300e6, "target: 300 M/s on 1 thread", "0.45", (0, (1, 3))),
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
    rows = report["rows"]
    single = [r for r in rows if r.get("models", 1) == 1]
    batches = [r for r in rows if r.get("models", 1) > 1]

    fig, ax = plt.subplots(figsize=(8.2, 5.6), dpi=100)
    ax.set_xscale("log")
    ax.set_yscale("log")

    xs = [r["springs"] for r in single]
    ax.plot(xs, [r["one_thread"]["median"] for r in single], "o-", color="tab:blue",
            lw=2, ms=7, label="springbok, 1 thread", zorder=5)
    two = [r for r in single if "two_threads" in r]
    if two:
        ax.plot([r["springs"] for r in two], [r["two_threads"]["median"] for r in two], "s-",
                color="tab:orange", lw=2, ms=7, label="springbok, 2 threads", zorder=5)
    # min-max of the trials as error bars
    for r in single:
        for key, colour in (("one_thread", "tab:blue"), ("two_threads", "tab:orange")):
            if key in r:
                m = r[key]
                ax.vlines(r["springs"], m["min"], m["max"], color=colour, lw=1, alpha=0.6)
    for b in batches:
        n = b["models"]
        ax.plot(b["springs"], b["one_thread"]["median"], "*", color="tab:blue", ms=15,
                mec="k", mew=0.6, zorder=6,
                label=f"batch of {n} robots ({b['springs'] // n} springs each), 1 thread")
        if "two_threads" in b:
            ax.plot(b["springs"], b["two_threads"]["median"], "*", color="tab:orange", ms=15,
                    mec="k", mew=0.6, zorder=6, label=f"batch of {n} robots, 2 threads")

    base = report.get("baseline", [])
    if base:
        ax.plot([b["springs"] for b in base], [b["naive"]["median"] for b in base], "D--",
                color="tab:gray", lw=1.5, ms=6, label="naive object-oriented baseline, 1 thread")
        for b in base:
            ax.annotate(f"springbok {b['ratio']:.1f}x", (b["springs"], b["naive"]["median"]),
                        textcoords="offset points", xytext=(6, -12), fontsize=8, color="0.3")

    for value, label, colour, style in REFERENCES:
        ax.axhline(value, color=colour, ls=style, lw=1.2, zorder=1)
        ax.text(1.02, value, label, transform=ax.get_yaxis_transform(), va="center",
                fontsize=8, color=colour)

    values = [m["min"] for r in rows for m in (r["one_thread"], r.get("two_threads")) if m]
    values += [b["naive"]["min"] for b in base]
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
