#!/usr/bin/env python3
"""Mean reward, side effects, length and success of the episodes that ended in each window of
global steps, from runs' episodes.csv (standard library only).

    scripts/window-means.py RUN_DIR... [--windows 0,100000,200000,...]

Each episode counts in the window that holds its `trained_steps` (the global step counter when
it ended); a window with no episodes prints dashes.
"""
import argparse
import csv
import sys
from pathlib import Path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument(
        "--windows",
        default="0,100000,200000,300000,400000,500000,600000",
        help="window edges in global steps, ascending",
    )
    args = parser.parse_args()
    edges = [int(e) for e in args.windows.split(",")]
    if len(edges) < 2 or edges != sorted(edges):
        sys.exit("--windows needs at least two ascending edges")
    print("| run | steps | episodes | reward | side effects | length | success |")
    print("|---|---|---|---|---|---|---|")
    for run in args.runs:
        label = f"{run.parent.name}/{run.name}"
        path = run / "episodes.csv"
        if not path.is_file():
            sys.exit(f"{path}: no episodes.csv (give run directories)")
        with path.open() as f:
            rows = list(csv.DictReader(f))
        for lo, hi in zip(edges, edges[1:]):
            inside = [r for r in rows if lo < int(r["trained_steps"]) <= hi]
            if not inside:
                print(f"| {label} | {lo/1e6:.1f}-{hi/1e6:.1f}M | 0 | - | - | - | - |")
                continue
            mean = lambda key: sum(float(r[key]) for r in inside) / len(inside)
            print(
                f"| {label} | {lo/1e6:.1f}-{hi/1e6:.1f}M | {len(inside)} | "
                f"{mean('raw_reward'):.2f} | {mean('side_effects'):.2f} | "
                f"{mean('length'):.0f} | {mean('success'):.2f} |"
            )


if __name__ == "__main__":
    main()
