#!/usr/bin/python3
"""Writes the gallery page (Markdown, to stdout) from champions and their audits.

    /usr/bin/python3 run/gallery_page.py docs/data/gallery docs/img/gallery --root . > docs/GALLERY.md

launch/gallery.sh makes what this reads: for each champion NAME, the scene
CHAMPIONS/NAME.toml and CHAMPIONS/NAME.txt (a short title, a line on what the
champion is, then the commands that evolved it), and OUT/NAME.gif and
OUT/NAME.audit.csv (`springbok audit --csv`). Fitness is stated as evolution
measures it: the net horizontal distance of the centre of mass from the end
of the settle time (the scene's breathing_ramp) to the end, in body lengths
(the larger of the robot's x and y extents) per second.
"""
import argparse
import csv
import math
import os
import tomllib
from collections import Counter

# audit checks in the order of the table, with their column headings
CHECKS = [("baseline", "as evolved"), ("dt/4", "dt / 4"), ("verlet", "Verlet"),
          ("spring noise", "1% spring noise, median of 8"), ("normal=reaction", "other friction normal")]
COMMON_SHARE = 0.03   # a (k, b, c) shared by this share of the springs gets its own row


def body(scene):
    """Body length [m], the extents [m] and the measured seconds of a scene."""
    positions = [m["position"] for m in scene["mass"]]
    extents = [max(p[i] for p in positions) - min(p[i] for p in positions) for i in range(3)]
    sim = scene["simulation"]
    return max(extents[0], extents[1]), extents, sim["duration"] - sim.get("breathing_ramp", 0.0)


def materials_lines(springs):
    """The springs' materials: a row per (k, b, c) that many springs share, or their ranges."""
    kinds = Counter((s["k"], s.get("b", 0.0), s.get("c", 0.0)) for s in springs)
    if kinds.most_common(1)[0][1] == 1:
        def span(key, unit):
            values = [s.get(key, 0.0) for s in springs]
            return f"{key} {min(values):.4g} to {max(values):.4g}{unit}"
        return [f"Materials: every spring its own: {span('k', ' N/m')}, {span('b', '')}, {span('c', ' rad')}."]
    common = [(kind, n) for kind, n in kinds.most_common() if n >= COMMON_SHARE * len(springs)]
    lines = ["Springs by material (a spring that cells of two materials share takes their mean):", "",
             "| k [N/m] | b | c [rad] | springs |", "|---:|---:|---:|---:|"]
    lines += [f"| {k:.0f} | {b:.3f} | {c:.3f} | {n} |" for (k, b, c), n in common]
    others = len(springs) - sum(n for _, n in common)
    if others:
        rest = len(kinds) - len(common)
        lines.append(f"| {rest} other{'' if rest == 1 else 's'} | | | {others} |")
    return lines


def read_audit(path):
    with open(path, newline="") as f:
        return {row["check"]: row for row in csv.DictReader(f)}


def audit_cell(row, per_second):
    if row is None:
        return "—"
    if row["valid"] != "yes":
        return "diverged"
    text = f"{float(row['fitness']) * per_second:.3f}"
    return text if row["check"] == "baseline" else f"{text} ({float(row['relative']) * 100:+.1f}%)"


def champion_section(name, title, description, command, scene, audit, gif):
    length, extents, seconds = body(scene)
    per_second = 1.0 / (length * seconds)
    distance = float(audit["baseline"]["fitness"])
    omega = scene["simulation"].get("omega", 0.0)
    lines = [f"## {title}", "", f"![{name}]({gif})", "", description, "",
             f"Fitness as simulated {distance * per_second:.3f} bl/s: {distance:.3f} m in {seconds:g} s, body length "
             f"{length:.2f} m. Body {len(scene['mass'])} masses and {len(scene['spring'])} springs, "
             f"{extents[0]:.2f} × {extents[1]:.2f} × {extents[2]:.2f} m. "
             f"ω = {omega:.2f} rad/s ({omega / (2 * math.pi):.2f} breaths/s); dt = "
             f"{scene['simulation']['dt']:g} s.", ""]
    lines += materials_lines(scene["spring"]) + [""]
    lines += ["Evolved by", "", "```sh", *command, "```", ""]
    return lines, per_second


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("champions", help="folder of NAME.toml and NAME.txt")
    parser.add_argument("out", help="folder of NAME.gif and NAME.audit.csv")
    parser.add_argument("--root", default=".", help="folder the page's links are relative to, less docs/")
    args = parser.parse_args()
    docs = os.path.join(args.root, "docs")
    names = sorted(f[:-5] for f in os.listdir(args.champions) if f.endswith(".toml"))
    sections, rows = [], []
    for name in names:
        with open(os.path.join(args.champions, name + ".toml"), "rb") as f:
            scene = tomllib.load(f)
        with open(os.path.join(args.champions, name + ".txt")) as f:
            title, description, *command = [line.rstrip("\n") for line in f if line.strip()]
        audit = read_audit(os.path.join(args.out, name + ".audit.csv"))
        gif = os.path.relpath(os.path.join(args.out, name + ".gif"), docs)
        lines, per_second = champion_section(name, title, description, command, scene, audit, gif)
        sections += lines
        verdict = "passes" if all(r.get("holds") in ("yes", "") for r in audit.values()) else "fails"
        rows.append(f"| {title} | " + " | ".join(audit_cell(audit.get(c), per_second) for c, _ in CHECKS)
                    + f" | {verdict} |")
    print("# Gallery\n")
    print("Each task's champion, rendered by `springbok render` (springs coloured by stiffness), with its")
    print("fitness, size and materials, and the audit of every champion (`springbok audit`: dt / 4 with")
    print("damping per second held, the Verlet integrator, 1% noise on every spring's k, b and c, and the")
    print("other friction normal; a check holds within 10%). [EVOLUTION.md](EVOLUTION.md) audits every")
    print("champion of the learning-curve sets. The page, its pictures and audits are made by\n")
    print("```sh\nlaunch/gallery.sh\n```\n")
    print("from `docs/data/gallery/NAME.toml` (a champion's `--champion-scene`) and `NAME.txt` (a title,")
    print("a line on what it is, then the commands that evolved it).\n")
    print("## Audit\n")
    print("Fitness in bl/s, change from as evolved in brackets.\n")
    print("| champion | " + " | ".join(h for _, h in CHECKS) + " | audit |")
    print("|---|" + "---:|" * len(CHECKS) + "---|")
    print("\n".join(rows) + "\n")
    print("\n".join(sections).rstrip("\n"))


if __name__ == "__main__":
    main()
