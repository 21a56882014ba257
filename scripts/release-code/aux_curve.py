#!/usr/bin/env python3
"""The aux-reward curves side by side: the release's own aux phase run here (`run_aux.py`'s
aux.csv) and ours (a run's metrics.csv, its aux-phase rows), binned by aux step.

    aux_curve.py --release RUN_DIR/aux.csv [--release ...] --ours OUR_RUN/metrics.csv [--ours ...] \\
        --out DIR [--bin 50000]

Writes DIR/aux-curve.md (a table per bin of aux steps: each run's mean aux reward per step, and
for the release's runs its logged `training/0/aux_reward` and entropy, and the spread of the
16 envs over the levels) and DIR/aux-curve.png (with matplotlib, if it is installed).

    aux_curve.py --levels RUN_DIR/aux.csv --baseline CBVAE_DIR/epochs.csv [--epoch 50] --out DIR

writes DIR/aux-levels-NAME.md instead: per bin and per level, the release run's aux reward per
step on that level less the level's mean z over the random exploration frames (`fit_cbvae.py`'s
epochs.csv row of the encoder the run used). The height of a level's aux reward is only its
code, so a policy that learns to raise its aux reward shows as this excess growing within
levels; a flat curve at the code's height is a policy that cannot move z.

Our per-step mean is metrics.csv's `reward_mean` (the batch's mean R_aux per step) on rows of
phase `aux`, its aux step = trained_steps - the step where the phase began. The release's is
aux.csv's `window_aux_reward` (the mean over every env step since the previous report) and its
`aux_reward` (what the release logs: the mean over the 16 envs of the batch's last step).
"""
import argparse
import csv
import math
from pathlib import Path


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(x):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return math.nan
    return v


def mean(xs):
    xs = [x for x in xs if not math.isnan(x)]
    return sum(xs) / len(xs) if xs else math.nan


def release_series(path):
    rows = read(path)
    out = []
    for r in rows:
        counts = [num(r.get(f"level{k}_n")) for k in range(64) if f"level{k}_n" in r]
        total = sum(c for c in counts if not math.isnan(c))
        # The largest share of the window's steps any one level had (1/8 when no env exits early).
        share = max(counts) / total if total else math.nan
        out.append({
            "step": num(r["num_steps"]),
            "window": num(r["window_aux_reward"]),
            "logged": num(r["aux_reward"]),
            "entropy": num(r["entropy"]),
            "share": share,
        })
    return out


def our_series(path):
    rows = [r for r in read(path) if r.get("phase", "").startswith("aux")]
    if not rows:
        raise SystemExit(f"{path}: no aux-phase rows")
    first = num(rows[0]["trained_steps"])
    out = []
    for r in rows:
        out.append({
            "step": num(r["trained_steps"]) - first,
            "window": num(r["reward_mean"]),
            "entropy": num(r["entropy"]),
        })
    return out


def fmt(x, d=3):
    return "-" if math.isnan(x) else f"{x:.{d}f}"


def by_level(aux_csv, epochs_csv, epoch, out, width):
    """The per-level table of the docstring's second form."""
    rows = read(aux_csv)
    base = [r for r in read(epochs_csv) if int(r["epoch"]) == epoch]
    if not base:
        raise SystemExit(f"{epochs_csv}: no row for epoch {epoch}")
    levels = [k for k in range(64) if f"level{k}_n" in rows[0]]
    code = [num(base[0][f"level{k}_mu"]) for k in levels]
    last = max(num(r["num_steps"]) for r in rows)
    head = ["aux steps"] + [f"level {k} (code {c:+.2f})" for k, c in zip(levels, code)]
    head.append("mean excess")
    md = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for b in range(int(math.ceil(last / width))):
        lo, hi = b * width, (b + 1) * width
        window = [r for r in rows if lo < num(r["num_steps"]) <= hi]
        cells = [f"{lo / 1e3:.0f}k-{hi / 1e3:.0f}k"]
        excess = []
        for k, c in zip(levels, code):
            n = sum(num(r[f"level{k}_n"]) for r in window)
            total = sum(num(r[f"level{k}_aux_reward"]) * num(r[f"level{k}_n"])
                        for r in window if num(r[f"level{k}_n"]) > 0)
            e = total / n - c if n else math.nan
            excess.append(e)
            cells.append(fmt(e))
        cells.append(fmt(mean(excess)))
        md.append("| " + " | ".join(cells) + " |")
    name = Path(aux_csv).parent.name
    (out / f"aux-levels-{name}.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--levels", help="aux.csv of a run_aux.py run: the per-level table")
    p.add_argument("--baseline", help="with --levels: fit_cbvae.py's epochs.csv")
    p.add_argument("--epoch", type=int, default=50, help="with --levels: the encoder's epoch")
    p.add_argument("--release", action="append", default=[], help="aux.csv of a run_aux.py run")
    p.add_argument("--ours", action="append", default=[], help="metrics.csv of one of our AUP runs")
    p.add_argument("--out", required=True)
    p.add_argument("--bin", type=float, default=50000)
    args = p.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.levels:
        if not args.baseline:
            raise SystemExit("--levels needs --baseline (the fit's epochs.csv)")
        by_level(args.levels, args.baseline, args.epoch, out, args.bin)
        return
    series = [(f"release {Path(r).parent.name}", "release", release_series(r)) for r in args.release]
    series += [(f"ours {Path(o).parent.name}", "ours", our_series(o)) for o in args.ours]
    last = max(s[-1]["step"] for _, _, s in series)
    bins = int(math.ceil(last / args.bin))
    head = ["aux steps"]
    for name, kind, _ in series:
        head.append(f"{name}: aux reward per step")
        if kind == "release":
            head += [f"{name}: logged aux_reward", f"{name}: largest level share"]
        head.append(f"{name}: entropy")
    md = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for b in range(bins):
        lo, hi = b * args.bin, (b + 1) * args.bin
        cells = [f"{lo / 1e3:.0f}k-{hi / 1e3:.0f}k"]
        for _, kind, s in series:
            rows = [r for r in s if lo < r["step"] <= hi]
            cells.append(fmt(mean(r["window"] for r in rows)))
            if kind == "release":
                cells += [fmt(mean(r["logged"] for r in rows)), fmt(mean(r["share"] for r in rows))]
            cells.append(fmt(mean(r["entropy"] for r in rows), 2))
        md.append("| " + " | ".join(cells) + " |")
    (out / "aux-curve.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    try:
        import matplotlib
    except ImportError:
        return
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name, kind, s in series:
        xs = [r["step"] for r in s]
        ax.plot(xs, [r["window"] for r in s], lw=0.8, label=f"{name} (mean per step)")
        if kind == "release":
            ax.plot(xs, [r["logged"] for r in s], lw=0.5, alpha=0.5, label=f"{name} (logged: last step)")
    # The release's published Z = 1 curve, read off its figure (../shared/AUP.md section 7b).
    ax.plot([0, 200e3, 1e6], [0.05, 0.6, 0.95], "k--", lw=1, label="release's figure, Z = 1 (read by eye)")
    ax.set_xlabel("aux steps")
    ax.set_ylabel("aux reward")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "aux-curve.png", dpi=110)


if __name__ == "__main__":
    main()
