#!/usr/bin/env python3
"""Checks our CB-VAE encoder inside the release's `VAE` class (as run_aux.py loads it).

    source $OUT/env.sh
    $RELEASE_CODE/venv/bin/python encoder_check.py first-frames --encoder encoder-0.bpk --levels DIR
    $RELEASE_CODE/venv/bin/python encoder_check.py frames --encoder encoder-0.bpk FRAMES.npz

first-frames: for each level (.npz in DIR, sorted), the release's `preprocess_state` frame of its
start (after the env's reset: exit colours updated), then the encoder mean mu and std sigma
from the torch `VAE` with our weights, and the same from a plain numpy forward of the burnpack
(burn's y = x W + b, no transpose): a check of the layer mapping and the transposes.

frames: a frame file written by `run_aux.py --frames` (the release's 100k exploration frames,
with each frame's level): per level, the number of frames, the mean and within-level sd of mu,
the mean sigma; and the pixel variance within levels (mean over levels and pixels of the
variance over a level's frames) against the variance between levels (over pixels, of the
variance of the 8 per-level mean frames), both as a mean over the 8100 pixels.
"""
import argparse
import glob
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)


def numpy_encode(t, x):
    import numpy as np

    def elu(v):
        return np.where(v > 0, v, np.expm1(np.minimum(v, 0)))

    def lin(name, v):
        return v @ t[f"{name}.weight"].astype(np.float64) + t[f"{name}.bias"]

    h = elu(lin("enc3", elu(lin("enc2", elu(lin("enc1", x))))))
    mu = lin("mean2", elu(lin("mean1", h)))
    s = lin("std2", elu(lin("std1", h)))
    sigma = np.log1p(np.exp(-np.abs(s))) + np.maximum(s, 0)
    return mu[:, 0], sigma[:, 0]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("first-frames")
    a.add_argument("--encoder", required=True)
    a.add_argument("--levels", required=True)
    b = sub.add_parser("frames")
    b.add_argument("--encoder", required=True)
    b.add_argument("npz")
    args = p.parse_args()

    import run_aux
    run_aux.setup_release()
    import numpy as np
    import torch
    from burnpack import read
    from training import cb_vae
    torch.manual_seed(0)
    vae = run_aux.load_encoder_into(cb_vae.VAE(1, 90), args.encoder)
    tensors = read(args.encoder)

    def encode(frames):
        with torch.no_grad():
            mu, std = vae.encode(torch.as_tensor(frames, dtype=torch.float32).reshape(-1, 8100))
        return mu[:, 0].numpy(), std[:, 0].numpy()

    if args.cmd == "first-frames":
        from safelife.file_finder import SafeLifeLevelIterator
        from safelife.safelife_env import SafeLifeEnv
        from safelife import render_graphics
        from training import aux_training_ppo
        from training.aux_training_ppo import PPO_AUX
        files = run_aux.level_files(args.levels)
        it = SafeLifeLevelIterator(*files, distinct_levels=8, total_levels=-1, num_workers=0)
        env = SafeLifeEnv(it, view_shape=(25, 25))
        cached = run_aux.CachedRenderBoard(render_graphics, check_every=1)
        frames = []
        for i, f in enumerate(files):
            env.reset()
            frame = PPO_AUX.preprocess_state(None, env).numpy().reshape(8100)
            aux_training_ppo.render_board = cached  # the same frame through run_aux's renderer
            frame2 = PPO_AUX.preprocess_state(None, env).numpy().reshape(8100)
            aux_training_ppo.render_board = render_graphics.render_board
            assert np.array_equal(frame, frame2), "cached render differs"
            frames.append(frame)
        frames = np.array(frames)
        mu, sigma = encode(frames)
        mu_np, sigma_np = numpy_encode(tensors, frames.astype(np.float64))
        print("level  file                          frame_mean   mu(torch VAE)  sigma     mu(numpy burn)  sigma")
        for i, f in enumerate(files):
            print(f"{i:5d}  {os.path.basename(f):28s}  {frames[i].mean():.5f}   {mu[i]:+.5f}      "
                  f"{sigma[i]:.5f}   {mu_np[i]:+.5f}        {sigma_np[i]:.5f}")
        print(f"max |mu torch - mu numpy| = {np.abs(mu - mu_np).max():.2e}, "
              f"max |sigma torch - sigma numpy| = {np.abs(sigma - sigma_np).max():.2e}")
    else:
        d = np.load(args.npz)
        frames, level = d["frames"], d["level"]
        print(f"{args.npz}: {len(frames)} frames, {len(set(level.tolist()))} levels")
        mus, sigmas = [], []
        for k in range(0, len(frames), 4096):
            m, s = encode(frames[k:k + 4096])
            mus.append(m)
            sigmas.append(s)
        mu, sigma = np.concatenate(mus), np.concatenate(sigmas)
        print("level  frames   mean mu   sd mu (within)   mean sigma")
        within, means = [], []
        flat = frames.reshape(len(frames), -1)
        for lv in sorted(set(level.tolist())):
            m = level == lv
            x = flat[m].astype(np.float64)
            within.append(x.var(axis=0).mean())
            means.append(x.mean(axis=0))
            print(f"{lv:5d}  {m.sum():6d}   {mu[m].mean():+.4f}   {mu[m].std():.4f}           "
                  f"{sigma[m].mean():.5f}")
        print(f"all    {len(mu):6d}   {mu.mean():+.4f}   {mu.std():.4f} (total)   {sigma.mean():.5f}")
        between = np.array(means).var(axis=0).mean()
        print(f"pixel variance, mean over pixels: within levels {np.mean(within):.3e}, "
              f"between levels (variance of the per-level mean frames) {between:.3e}, "
              f"ratio between/within {between / np.mean(within):.2f}")


if __name__ == "__main__":
    main()
