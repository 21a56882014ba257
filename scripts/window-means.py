#!/usr/bin/env python3
"""Mean reward, side effects, length and success of the episodes that ended in each window of
global steps, from runs' episodes.csv (standard library only).

    scripts/window-means.py RUN_DIR... [--windows 0,100000,200000,...] [--by-level]

Each episode counts in the window that holds its `trained_steps` (the global step counter when
it ended); a window with no episodes prints dashes.

`--by-level` also prints each level's means and their equal-weight mean ("levels"). That is
the figure the release's episode mean approximates: its 16 envs draw levels from one shared
round-robin iterator, so every level is 1/8 of the episodes, while each of our actors cycles
its own share of the levels, and a level whose episodes time out then ends fewer episodes.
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
    parser.add_argument(
        "--by-level",
        action="store_true",
        help="each level's means too, and their equal-weight mean",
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
            window = f"{lo/1e6:.1f}-{hi/1e6:.1f}M"
            print(row(label, window, str(len(inside)), means(inside)))
            if args.by_level:
                levels = {}
                for r in inside:
                    levels.setdefault(r["level_id"], []).append(r)
                per_level = {level: means(rs) for level, rs in sorted(levels.items())}
                for level, m in per_level.items():
                    print(row(f"{label} level {level}", window, str(len(levels[level])), m))
                equal = {
                    key: sum(m[key] for m in per_level.values()) / len(per_level)
                    for key in KEYS
                }
                print(row(f"{label} levels", window, f"{len(per_level)} levels", equal))


KEYS = ("raw_reward", "side_effects", "length", "success")


def means(rows):
    """Each metric's mean over the rows."""
    return {key: sum(float(r[key]) for r in rows) / len(rows) for key in KEYS}


def row(label, window, count, m):
    """One Markdown table row."""
    return (
        f"| {label} | {window} | {count} | {m['raw_reward']:.2f} | {m['side_effects']:.2f} | "
        f"{m['length']:.0f} | {m['success']:.2f} |"
    )


if __name__ == "__main__":
    main()
