#!/usr/bin/python3
"""Turns `springbok evolve --summary` JSONs into one learning-curve CSV.

    /usr/bin/python3 run/learning_curves_csv.py curves/gait/*.json > docs/data/curves_gait.csv
    /usr/bin/python3 run/learning_curves_csv.py --name ga_elitism4 curves/variant/ga-*.json > variant.csv

One row per run per generation where the best so far changed, and one for
the run's last generation (the curve is a step function, so nothing is lost):
algorithm, seed, evaluations (the run's total after that generation), best (the best valid fitness seen so far over all
islands, in the summary's unit; empty while every individual has been
invalid), bl_per_s (best in body lengths per second of measured time T), and
the run's duration (T) and unit repeated so that the CSV alone can be drawn.
A fitness in body lengths is divided by T; one in metres, of a fixed body
(gait, materials), by the body length and T; a morphology run in metres has
no single body length and gets an empty bl_per_s. The best is a running maximum: a generational GA with
elitism never loses its best, but migration may replace it on an island, and
the curve is "best found so far". --name replaces the algorithm column, so
runs of a variant config can be drawn next to the runs they are compared with.
"""
import argparse
import csv
import json
import sys


def rows(path, name):
    summary = json.load(open(path))
    run = summary["run"]
    algorithm = name or run["algorithm"].split(" ")[0]  # "ga (afpo)" -> "ga"
    if run["fitness_unit"] == "body lengths":
        per_bl_s = 1.0 / run["duration"]
    elif not run["kind"].startswith("morphology"):
        per_bl_s = 1.0 / (summary["champion"]["body_length"] * run["duration"])
    else:
        per_bl_s = None
    best = None
    generations = summary["generations"]
    for index, generation in enumerate(generations):
        before = best
        for island in generation["islands"]:
            if island["best"] is not None and (best is None or island["best"] > best):
                best = island["best"]
        if index > 0 and best == before and index < len(generations) - 1:
            continue
        yield {
            "algorithm": algorithm,
            "seed": run["seed"],
            "evaluations": generation["evaluations_total"],
            "best": "" if best is None else repr(best),
            "bl_per_s": "" if best is None or per_bl_s is None else repr(best * per_bl_s),
            "duration": run["duration"],
            "unit": run["fitness_unit"],
        }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summaries", nargs="+", help="JSON files of `springbok evolve --summary`")
    parser.add_argument("--name", help="the algorithm column for every run")
    args = parser.parse_args()
    fields = ["algorithm", "seed", "evaluations", "best", "bl_per_s", "duration", "unit"]
    writer = csv.DictWriter(sys.stdout, fieldnames=fields, lineterminator="\n")
    writer.writeheader()
    for path in args.summaries:
        writer.writerows(rows(path, args.name))


if __name__ == "__main__":
    main()
