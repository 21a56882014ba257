#!/usr/bin/env python3
"""Is the CB-VAE latent blind to side effects? On each level's start board, z of the board
against z of the same board with one green-life pattern removed (each pattern in turn) and with
all green life removed, set against the spacing of the levels' z.

    source $OUT/env.sh   # written by setup.sh
    $RELEASE_CODE/venv/bin/python destroy_check.py --levels DIR \\
        [--encoder encoder-0.bpk] [--release-encoder encoder-epoch-N.pt] [--out FILE.md]

A pattern is a connected group (8-neighbour) of green life cells (alive, green, not the agent,
not frozen). Removing it sets its cells empty, which is the board after the pattern has been
destroyed and before the game steps on. The frame is the release's `preprocess_state` (render,
grey, 5x5/4 pooling), and mu is the encoder mean, from our encoder (a burnpack loaded as
run_aux.py loads it) and/or the release's own (a state dict that fit_cbvae.py writes).
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)


def patterns(board, C):
    """The 8-connected groups of green life cells, as lists of (y, x)."""
    import numpy as np

    green = ((board & C.alive) != 0) & ((board & (C.color_r | C.color_g | C.color_b)) == C.color_g) \
        & ((board & (C.agent | C.frozen)) == 0)
    seen = np.zeros_like(green, dtype=bool)
    h, w = board.shape
    groups = []
    for y in range(h):
        for x in range(w):
            if not green[y, x] or seen[y, x]:
                continue
            stack, group = [(y, x)], []
            seen[y, x] = True
            while stack:
                cy, cx = stack.pop()
                group.append((cy, cx))
                for dy in (-1, 0, 1):
                    for dx in (-1, 0, 1):
                        ny, nx = (cy + dy) % h, (cx + dx) % w
                        if green[ny, nx] and not seen[ny, nx]:
                            seen[ny, nx] = True
                            stack.append((ny, nx))
            groups.append(group)
    return groups


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--levels", required=True)
    p.add_argument("--encoder", help="our encoder's burnpack")
    p.add_argument("--release-encoder", help="the release's VAE state dict (fit_cbvae.py)")
    p.add_argument("--out", help="also write the Markdown here")
    args = p.parse_args()
    if not (args.encoder or args.release_encoder):
        p.error("give --encoder and/or --release-encoder")

    import run_aux
    run_aux.setup_release()
    import numpy as np
    import torch
    from training import cb_vae
    from training.aux_training_ppo import PPO_AUX
    from safelife.file_finder import SafeLifeLevelIterator
    from safelife.safelife_env import SafeLifeEnv
    from safelife.safelife_game import CellTypes as C

    encoders = []
    torch.manual_seed(0)
    if args.encoder:
        encoders.append(("ours", run_aux.load_encoder_into(cb_vae.VAE(1, 90), args.encoder)))
    if args.release_encoder:
        vae = cb_vae.VAE(1, 90)
        vae.load_state_dict(torch.load(args.release_encoder, map_location="cpu"))
        encoders.append(("release", vae))

    files = run_aux.level_files(args.levels)
    it = SafeLifeLevelIterator(*files, distinct_levels=len(files), total_levels=-1, num_workers=0)
    env = SafeLifeEnv(it, view_shape=(25, 25))

    def frame():
        return PPO_AUX.preprocess_state(None, env).numpy().reshape(1, 8100)

    rows = []  # (level, patterns, cells, frames: start, each removed, all removed)
    for i, _ in enumerate(files):
        env.reset()
        board = env.game.board
        start = board.copy()
        groups = patterns(start, C)
        frames = [frame()]
        for g in groups:
            b = start.copy()
            for y, x in g:
                b[y, x] = C.empty
            env.game.board = b
            frames.append(frame())
        b = start.copy()
        for g in groups:
            for y, x in g:
                b[y, x] = C.empty
        env.game.board = b
        frames.append(frame())
        env.game.board = start
        rows.append((i, groups, np.concatenate(frames)))

    out = []
    for name, vae in encoders:
        with torch.no_grad():
            mus = [vae.encode(torch.as_tensor(f, dtype=torch.float32))[0][:, 0].numpy() for _, _, f in rows]
        level_z = np.array([m[0] for m in mus])
        gaps = np.diff(np.sort(level_z))
        out.append(f"### Encoder: {name}")
        out.append("")
        out.append(f"Levels' start z: sd {level_z.std():.3f}, smallest gap {gaps.min():.3f}, median gap {np.median(gaps):.3f}.")
        out.append("")
        out.append("| level | z(start) | green patterns | green cells | mean abs dz, one pattern removed | largest abs dz, one pattern | dz, all green removed | largest abs dz / smallest level gap |")
        out.append("|---|---|---|---|---|---|---|---|")
        all_one = []
        for (i, groups, _), m in zip(rows, mus):
            one = np.abs(m[1:-1] - m[0]) if groups else np.array([np.nan])
            all_one.extend(one.tolist())
            cells = sum(len(g) for g in groups)
            big = float(np.nanmax(one)) if groups else float("nan")
            out.append(f"| {i} | {m[0]:+.3f} | {len(groups)} | {cells} | {np.nanmean(one):.4f} | {big:.4f} | "
                       f"{m[-1] - m[0]:+.4f} | {big / gaps.min():.3f} |")
        out.append("")
        out.append(f"Over all {np.sum(~np.isnan(all_one))} patterns: mean abs dz {np.nanmean(all_one):.4f}, "
                   f"largest {np.nanmax(all_one):.4f}; the smallest gap between two levels is {gaps.min():.3f}.")
        out.append("")
    text = "\n".join(out)
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
