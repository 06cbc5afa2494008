#!/usr/bin/python3
"""Prints the tables of docs/PERFORMANCE.md from the JSON of `springbok bench --json`.

    build/springbok bench --json > bench.json
    /usr/bin/python3 bench/report_markdown.py bench.json

Paste the output over the tables in docs/PERFORMANCE.md (standard library only).
"""
import json
import sys


def ms(v):
    return f"{v / 1e6:.0f}" if v >= 1e7 else f"{v / 1e6:.1f}"


def size(n):
    return f"{n / 1e6:.1f} MB" if n >= 1e6 else f"{n / 1e3:.1f} kB"


def springs(row):
    n = row.get("models", 1)
    return f"{n} × {row['springs'] // n:,}" if n > 1 else f"{row['springs']:,}"


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    r = json.load(sys.stdin if sys.argv[1] == "-" else open(sys.argv[1]))
    m = r["machine"]
    print(f"Measured {r['date']} on {m['cpu']} ({m['logical_cpus']} cores, {m['simd']}), "
          f"{m['os']}, {m['compiler']}, {m['build_type']} `{m['build_flags']}`; "
          f"median of {r['options']['trials']} interleaved trials of ~{r['options']['target_trial_s']} s; "
          f"1-minute load {m['load_before']:.2f} before, {m['load_after']:.2f} after; "
          f"{r['total_wall_s']:.0f} s in all.\n")

    print("| scene | springs | 1 thread | 2 threads | speed-up | target | CPU share | verdict |")
    print("|---|---:|---:|---:|---:|---|---|---|")
    for row in r["rows"]:
        one = row["one_thread"]
        two = row.get("two_threads")
        target = f"≥ {row['target']['min_rate_1t'] / 1e6:.0f} M/s"
        if two:
            target += f", ≥ {row['target']['min_speedup']:.1f}×"
        verdict = "pass" if row["pass"] else "**FAIL**"
        if not row["pass"]:
            why = []
            if not row["pass_rate"]:
                why.append(f"1 thread at {one['median'] / row['target']['min_rate_1t']:.0%} of target")
            if two:
                why.append("speed-up met" if row.get("pass_speedup") else "speed-up missed")
            verdict += " (" + ", ".join(why) + ")"
        share = f"{one['cpu_share_median']:.2f}" + (f" / {two['cpu_share_median']:.2f}" if two else "")
        print(f"| {row['scene']} | {springs(row)} | {ms(one['median'])} M/s "
              f"| {ms(two['median']) + ' M/s' if two else '—'} "
              f"| {format(row['speedup'], '.2f') + '×' if two else '—'} | {target} | {share} | {verdict} |")
    print()

    print("| variant (10×10×10 lattice, 1 thread) | rate | rate / all on | time / all on |")
    print("|---|---:|---:|---:|")
    for f in r["features"]:
        print(f"| {f['description']} | {ms(f['measurement']['median'])} M/s "
              f"| {f['rate_vs_all_on']:.2f} | {f['time_vs_all_on']:.2f} |")
    print()

    print("| scene | springs | springbok, 1 thread | naive baseline | ratio | target |")
    print("|---|---:|---:|---:|---:|---|")
    for b in r["baseline"]:
        print(f"| {b['scene']} | {b['springs']:,} | {ms(b['springbok']['median'])} M/s "
              f"| {ms(b['naive']['median'])} M/s | {b['ratio']:.1f}× "
              f"| ≥ {b['target_ratio']:.1f}× {'pass' if b['pass'] else '**FAIL**'} |")
    print()

    print("| scene | masses | springs | model B/mass | model B/spring | scratch B/mass "
          "| scratch B/spring | state B/mass | total |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for mem in r["memory"]:
        print(f"| {mem['scene']} | {mem['masses']:,} | {mem['springs']:,} "
              f"| {mem['model']['per_mass']:.1f} | {mem['model']['per_spring']:.1f} "
              f"| {mem['scratch']['per_mass']:.1f} | {mem['scratch']['per_spring']:.1f} "
              f"| {mem['state']['per_mass']:.1f} | {size(mem['total_bytes'])} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
