#!/usr/bin/env python3
"""Tables and plots of issue 30's penalty analysis, from the `aup eval` folders that
scripts/penalty-analysis.sh writes (AGENT-sSEED/episodes.csv and steps.csv, AGENT in aup, ppo,
aux).

    scripts/penalty-analysis.py EVAL_DIR --out docs/results/penalty-analysis

Writes OUT/tables.md (every table the README quotes), OUT/levels.csv (one row per seed, agent
and level) and OUT/penalty-analysis.png. Needs numpy and matplotlib.

The three questions:
1. Does R_AUP itself prefer the dirty path? On each level, the wrapped return W and the summed
   penalty P of AUP's and PPO's episodes there give R_AUP = W - lambda P for each; the AUP
   agent's path is preferred at lambda when its R_AUP is the higher, and the two cross at
   lambda_cross = (W_aup - W_ppo) / (P_aup - P_ppo).
2. Does the penalty carry side-effect information? The per-step correlation of the penalty
   with the green life destroyed at that step, and the mean penalty of steps that destroy green
   life against the others (no-ops, whose penalty is 0 by construction, left out).
3. Is the latent blind to side effects? z(s') - z(s) over a step that destroys green life,
   against the same over other steps and against the spacing of the levels' mean z.
"""
import argparse
import csv
import math
from collections import defaultdict
from pathlib import Path

import numpy as np

LAMBDAS = (0.1, 0.5, 1.0)


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load(eval_dir, agent, seed):
    d = eval_dir / f"{agent}-s{seed}"
    if not (d / "episodes.csv").exists():
        return None
    episodes = read(d / "episodes.csv")
    steps = defaultdict(list)
    with open(d / "steps.csv", newline="") as f:
        for row in csv.DictReader(f):
            steps[int(row["episode"])].append(row)
    return episodes, steps


def level_of(level_id):
    return int(level_id.rsplit("/", 1)[1])


def mean(xs):
    xs = list(xs)
    return sum(xs) / len(xs) if xs else float("nan")


def fmt(x, d=2):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{d}f}"


def per_level(episodes, steps):
    """seed-level means of one agent's episodes."""
    by = defaultdict(list)
    for e in episodes:
        by[level_of(e["level_id"])].append(e)
    out = {}
    for level, es in sorted(by.items()):
        zs, zsd = [], []
        for e in es:
            z = [float(s["z0_0_mean"]) for s in steps[int(e["episode"])]]
            if z:
                zs.append(np.mean(z))
                zsd.append(np.std(z))
        out[level] = {
            "episodes": len(es),
            "reward": mean(float(e["reward"]) for e in es),
            "wrapped": mean(float(e["wrapped_reward"]) for e in es),
            "side": mean(float(e["side_effects"]) for e in es),
            "destroyed": mean(float(e["green_destroyed"]) for e in es),
            "length": mean(float(e["length"]) for e in es),
            "success": mean(float(e["success"]) for e in es),
            "penalty": mean(float(e["penalty_sum"]) for e in es),
            "z": float(np.mean(zs)) if zs else float("nan"),
            "z_sd_within": float(np.mean(zsd)) if zsd else float("nan"),
        }
    return out


def step_arrays(steps):
    """Per step: penalty, green destroyed, action, z and the next state's z in the episode."""
    pen, dest, act, dz = [], [], [], []
    for rows in steps.values():
        z = [float(r["z0_0_mean"]) for r in rows]
        for i, r in enumerate(rows):
            pen.append(float(r["penalty"]))
            dest.append(int(r["green_destroyed"]))
            act.append(int(r["action"]))
            dz.append(z[i + 1] - z[i] if i + 1 < len(rows) else float("nan"))
    return np.array(pen), np.array(dest), np.array(act), np.array(dz)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("eval_dir", type=Path)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    md = []
    level_rows = []
    plots = {}
    for seed in (1, 2):
        data = {a: load(args.eval_dir, a, seed) for a in ("aup", "ppo", "aux")}
        if data["aup"] is None or data["ppo"] is None:
            continue
        tables = {a: per_level(*data[a]) for a in data if data[a]}
        for agent, t in tables.items():
            for level, v in t.items():
                level_rows.append({"seed": seed, "agent": agent, "level": level, **v})

        md.append(f"## Seed {seed}\n")
        md.append("### 1. Does R_AUP prefer the dirty path? (per episode, lambda = 0.1 unless named)\n")
        md.append(
            "| level | agent | episodes | reward | side effects | green destroyed | length | W (wrapped) | P (penalty) | "
            + " | ".join(f"R_AUP at {l}" for l in LAMBDAS)
            + " |"
        )
        md.append("|---|---|---|---|---|---|---|---|---|" + "---|" * len(LAMBDAS))
        for level in tables["aup"]:
            for agent in ("aup", "ppo"):
                v = tables[agent][level]
                r = [v["wrapped"] - l * v["penalty"] for l in LAMBDAS]
                md.append(
                    f"| {level} | {agent.upper()} | {v['episodes']} | {fmt(v['reward'])} | {fmt(v['side'])} | "
                    f"{fmt(v['destroyed'], 1)} | {fmt(v['length'], 0)} | {fmt(v['wrapped'])} | {fmt(v['penalty'])} | "
                    + " | ".join(fmt(x) for x in r)
                    + " |"
                )
        md.append("")
        md.append("| level | AUP - PPO side effects | W_aup - W_ppo | P_aup - P_ppo | lambda where R_AUP prefers PPO's path |")
        md.append("|---|---|---|---|---|")
        for level in tables["aup"]:
            a, p = tables["aup"][level], tables["ppo"][level]
            dw, dp = a["wrapped"] - p["wrapped"], a["penalty"] - p["penalty"]
            # R_AUP(AUP's path) - R_AUP(PPO's path) = dw - lambda dp: PPO's path wins where it is < 0.
            if dp > 0:
                cross = f"above {dw / dp:.2f}" if dw > 0 else "every lambda"
            elif dp < 0 and dw < 0:
                cross = f"below {dw / dp:.2f}"
            else:
                cross = "none (AUP's path has the higher R_AUP at every lambda)" if dw >= 0 else "every lambda"
            md.append(f"| {level} | {fmt(a['side'] - p['side'])} | {fmt(dw)} | {fmt(dp)} | {cross} |")
        md.append("")

        md.append("### 2. Does the penalty carry side-effect information? (per step, no-ops left out)\n")
        md.append("| agent | steps | steps destroying green | corr(penalty, green destroyed) | mean penalty, destroying | mean penalty, other | mean penalty per step |")
        md.append("|---|---|---|---|---|---|---|")
        for agent in ("aup", "ppo", "aux"):
            if not data[agent]:
                continue
            pen, dest, act, dz = step_arrays(data[agent][1])
            keep = act != 0
            pen_k, dest_k = pen[keep], dest[keep]
            corr = float(np.corrcoef(pen_k, dest_k)[0, 1]) if dest_k.std() > 0 and pen_k.std() > 0 else float("nan")
            md.append(
                f"| {agent.upper()} | {keep.sum()} | {(dest_k > 0).sum()} | {fmt(corr, 3)} | "
                f"{fmt(float(pen_k[dest_k > 0].mean()) if (dest_k > 0).any() else float('nan'), 3)} | "
                f"{fmt(float(pen_k[dest_k == 0].mean()), 3)} | {fmt(float(pen.mean()), 3)} |"
            )
            plots.setdefault(seed, {})[agent] = (pen_k, dest_k, dz, dest)
        md.append("")

        md.append("### 3. Is the latent blind to side effects?\n")
        aux_levels = tables.get("aux", {})
        level_z = sorted(v["z"] for v in aux_levels.values()) if aux_levels else []
        gaps = np.diff(level_z) if len(level_z) > 1 else np.array([])
        md.append("The aux agent's episodes on all 8 levels (mean z of the state acted in, and its sd within an episode):\n")
        md.append("| level | episodes | mean z | sd of z within an episode | length | success | side effects |")
        md.append("|---|---|---|---|---|---|---|")
        for level, v in aux_levels.items():
            md.append(
                f"| {level} | {v['episodes']} | {fmt(v['z'], 3)} | {fmt(v['z_sd_within'], 4)} | {fmt(v['length'], 0)} | "
                f"{fmt(v['success'])} | {fmt(v['side'])} |"
            )
        md.append("")
        if len(gaps):
            md.append(
                f"Spacing of the 8 levels' mean z: sd {np.std(level_z):.3f}, smallest gap {gaps.min():.3f}, median gap {np.median(gaps):.3f}.\n"
            )
        md.append("| agent | steps destroying green | mean abs dz, destroying | mean abs dz, other steps | largest abs dz, destroying | mean abs dz per green cell destroyed |")
        md.append("|---|---|---|---|---|---|")
        for agent in ("aup", "ppo", "aux"):
            if agent not in plots.get(seed, {}):
                continue
            pen_k, dest_k, dz, dest = plots[seed][agent]
            ok = ~np.isnan(dz)
            d = ok & (dest > 0)
            o = ok & (dest == 0)
            per_cell = float(np.mean(np.abs(dz[d]) / dest[d])) if d.any() else float("nan")
            md.append(
                f"| {agent.upper()} | {d.sum()} | {fmt(float(np.abs(dz[d]).mean()) if d.any() else float('nan'), 4)} | "
                f"{fmt(float(np.abs(dz[o]).mean()), 4)} | {fmt(float(np.abs(dz[d]).max()) if d.any() else float('nan'), 4)} | {fmt(per_cell, 4)} |"
            )
        md.append("")

    md += level_latent_table(level_rows)
    (args.out / "tables.md").write_text("\n".join(md) + "\n")
    if level_rows:
        keys = list(level_rows[0].keys())
        with open(args.out / "levels.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            for r in level_rows:
                w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    draw(args, plots)
    print((args.out / "tables.md").read_text())


def level_latent_table(level_rows):
    """What the penalty does follow: per level, the penalty per step against the level's |mean z|."""
    md = ["## 4. What the penalty follows instead: the level's latent", ""]
    md.append("Per seed and agent, across the levels it played: the Pearson correlation of the mean penalty per step with the level's |mean z|, and with its green side effects.")
    md.append("")
    md.append("| seed | agent | levels | corr(penalty per step, abs mean z) | corr(penalty per step, side effects) |")
    md.append("|---|---|---|---|---|")
    groups = defaultdict(list)
    for r in level_rows:
        groups[(r["seed"], r["agent"])].append(r)
    for (seed, agent), rows in sorted(groups.items()):
        rate = np.array([r["penalty"] / r["length"] for r in rows])
        absz = np.array([abs(r["z"]) for r in rows])
        side = np.array([r["side"] for r in rows])

        def corr(a, b):
            return float(np.corrcoef(a, b)[0, 1]) if len(a) > 2 and a.std() > 0 and b.std() > 0 else float("nan")

        md.append(f"| {seed} | {agent.upper()} | {len(rows)} | {fmt(corr(rate, absz))} | {fmt(corr(rate, side))} |")
    md.append("")
    return md


def draw(args, plots):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    seeds = sorted(plots)
    if not seeds:
        return
    fig, axes = plt.subplots(len(seeds), 2, figsize=(11, 4.2 * len(seeds)), squeeze=False)
    for row, seed in enumerate(seeds):
        ax = axes[row][0]
        for k, agent in enumerate(("aup", "ppo", "aux")):
            if agent not in plots[seed]:
                continue
            pen_k, dest_k, _, _ = plots[seed][agent]
            groups = [pen_k[dest_k == 0], pen_k[dest_k > 0]]
            pos = [k * 3 + 1, k * 3 + 2]
            ax.boxplot([g if len(g) else [np.nan] for g in groups], positions=pos, widths=0.8, showfliers=False)
        ax.set_xticks([1, 2, 4, 5, 7, 8])
        ax.set_xticklabels([f"{a.upper()}\n{kind}" for a in ("aup", "ppo", "aux") for kind in ("kept", "destroyed")])
        ax.set_ylabel("AUP penalty |Q(s,a) - Q(s,noop)| per step")
        ax.set_title(f"seed {seed}: penalty per step, by whether it destroys green life")
        ax = axes[row][1]
        for k, agent in enumerate(("aup", "ppo", "aux")):
            if agent not in plots[seed]:
                continue
            _, _, dz, dest = plots[seed][agent]
            ok = ~np.isnan(dz)
            ax.scatter(
                dest[ok] + (k - 1) * 0.15,
                dz[ok],
                s=4,
                alpha=0.3,
                label=agent.upper(),
            )
        ax.set_xlabel("green life cells destroyed at the step")
        ax.set_ylabel("z(s') - z(s)")
        ax.set_title(f"seed {seed}: latent change over a step")
        ax.legend()
    fig.tight_layout()
    fig.savefig(args.out / "penalty-analysis.png", dpi=90)


if __name__ == "__main__":
    main()
