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


def lanes(m):
    s = m.get("side_by_side")
    return f"{s['share']:.0%} ({s['fill']:.0%} full)" if s else "—"


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    r = json.load(sys.stdin if sys.argv[1] == "-" else open(sys.argv[1]))
    m = r["machine"]
    print(f"Measured {r['date']} on {m['cpu']} ({m['logical_cpus']} cores; CPU flags {m['cpu_flags']}; "
          f"SIMD targets {m['simd_targets']}, default {r['simd']}), {m['os']}, {m['compiler']}, "
          f"{m['build_type']} `{m['build_flags']}`; median of {r['options']['trials']} interleaved trials "
          f"of ~{r['options']['target_trial_s']} s; 1-minute load {m['load_before']:.2f} before, "
          f"{m['load_after']:.2f} after; {r['total_wall_s']:.0f} s in all.\n")

    for t in r["tables"]:
        print(f"**{t['simd']}** ({t['lanes']} double{'s' if t['lanes'] > 1 else ''} per register)\n")
        print("| scene | springs | 1 thread | 2 threads | speed-up | vs naive | side by side | CPU share |")
        print("|---|---:|---:|---:|---:|---:|---|---|")
        for row in t["rows"]:
            one, two = row["one_thread"], row.get("two_threads")
            share = f"{one['cpu_share_median']:.2f}" + (f" / {two['cpu_share_median']:.2f}" if two else "")
            naive = f"{row['vs_naive']['ratio']:.1f}×" if "vs_naive" in row else "—"
            print(f"| {row['scene']} | {springs(row)} | {ms(one['median'])} M/s "
                  f"| {ms(two['median']) + ' M/s' if two else '—'} "
                  f"| {format(row['speedup'], '.2f') + '×' if two else '—'} | {naive} | {lanes(one)} | {share} |")
        print()

    if r["lanes"]:
        print("| target | batch of 64 same-shape 3×3×3 robots, 1 thread | rate |")
        print("|---|---|---:|")
        for t in r["tables"]:
            row = next(x for x in t["rows"] if x["scene"].startswith("batch of 64 same-shape"))
            for l in [x for x in r["lanes"] if x["simd"] == t["simd"]]:
                print(f"| {t['simd']} | {l['lanes']} lane{'s' if l['lanes'] > 1 else ''} "
                      f"| {ms(l['one_thread']['median'])} M/s |")
            if t["lanes"] > 1:
                print(f"| {t['simd']} | {t['lanes']} lanes | {ms(row['one_thread']['median'])} M/s |")
        print()

    print("| naive baseline, 1 thread | rate |")
    print("|---|---:|")
    for n in r["naive"]:
        print(f"| {n['name']} | {ms(n['median'])} M/s |")
    print()

    print(f"| `simulate` ({r['simd']}, 1 thread) | with the ledger | without | the ledger's cost | vs naive |")
    print("|---|---:|---:|---:|---:|")
    for l in r["ledger"]:
        print(f"| {l['scene']} | {ms(l['with_ledger']['median'])} M/s | {ms(l['without']['median'])} M/s "
              f"| {l['cost']:.0%} of a step | {l['vs_naive']:.1f}× |")
    print()

    print(f"| variant (10×10×10 lattice, {r['simd']}, 1 thread) | rate | rate / all on | time / all on |")
    print("|---|---:|---:|---:|")
    for f in r["features"]:
        print(f"| {f['description']} | {ms(f['measurement']['median'])} M/s "
              f"| {f['rate_vs_all_on']:.2f} | {f['time_vs_all_on']:.2f} |")
    print()

    if r["under_load"]["rows"]:
        print(f"| 10×10×10 lattice beside a busy core ({r['simd']}) | rate | CPU share |")
        print("|---|---:|---:|")
        for l in r["under_load"]["rows"]:
            who = {"default": "default threads (one or two, as the run goes)", "1": "1 thread",
                   "2": "2 threads"}[l["threads"]]
            print(f"| {who} | {ms(l['measurement']['median'])} M/s | {l['measurement']['cpu_share_median']:.2f} |")
        print()

    print("| scene | masses | springs | model B/mass | model B/spring | scratch B/mass "
          "| scratch B/spring | state B/mass | total |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for mem in r["memory"]:
        print(f"| {mem['scene']} | {mem['masses']:,} | {mem['springs']:,} "
              f"| {mem['model']['per_mass']:.1f} | {mem['model']['per_spring']:.1f} "
              f"| {mem['scratch']['per_mass']:.1f} | {mem['scratch']['per_spring']:.1f} "
              f"| {mem['state']['per_mass']:.1f} | {size(mem['total_bytes'])} |")
    print()

    print("| goal | measured | target | verdict |")
    print("|---|---|---|---|")
    for g in r["goals"]:
        print(f"| {g['what']} | {g['measured'] or '—'} | {g['target']} | {g['verdict']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
