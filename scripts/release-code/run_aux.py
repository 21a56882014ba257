#!/usr/bin/env python3
"""Trains the release's own auxiliary agent (`PPO_AUX` of neale/avoiding-side-effects @ 72ebc8c,
`training/aux_training_ppo.py`) on its own vendored SafeLife, built as its `train` script builds
it for `--algo aup` on append-still-easy, but with OUR fitted CB-VAE encoder (a burnpack file of
`nets::CbEncoder`) loaded into the release's `VAE` class, on OUR levels (.npz files), and logs
its aux reward.

    source $OUT/env.sh   # written by setup.sh
    $RELEASE_CODE/venv/bin/python run_aux.py RUN_DIR --seed 2 --encoder encoder-0.bpk \\
        --levels LEVEL_DIR [--steps 1e6] [--frames FRAMES.npz]
    # or with the release's own CB-VAE, fit by fit_cbvae.py on the release's exploration frames:
    $RELEASE_CODE/venv/bin/python run_aux.py RUN_DIR --seed 2 \\
        --release-encoder CBVAE_DIR/encoder-epoch-50.pt --levels LEVEL_DIR

As in `train` (aup, append-still-easy): 16 envs sharing one level iterator with 8 distinct levels
(`distinct_levels=8, total_levels=-1`: the 8 are played round robin, one per reset, in order);
the movement penalty and the exit bonus; the naive penalty at coefficient 0; min performance
0.01 -> 0.3 over [1M, 2M] GLOBAL steps (`MinPerformanceScheduler` at each wrapped reset);
`SafeLifePolicyNetwork`; `PPO_AUX(z_dim=1, n_rfn=1, buf_size=args.explore_steps, vae_epochs=50,
random_projection=False, aux_train_steps=1e6)` with its class defaults (16 x 20 steps per
batch, 3 epochs of 4 minibatches, entropy 0.1, lr 3e-4, gamma 0.97, lambda 0.95). Before the aux
phase, `PPO_AUX.__init__` runs the release's own `train_state_encoder` unchanged: 6,250 uniformly
random actions per env on the UNWRAPPED envs, one env after another, resetting on done; those
100k steps advance SafeLife's global counter (so the aux phase runs at global steps 0.1M-1.1M)
and leave the envs and the iterator where the release leaves them.

What differs from the release, and why:
- the levels: the .npz files in LEVEL_DIR (sorted by name, file index = level id), loaded by the
  release's own `SafeLifeLevelIterator` (static levels), not its procgen of
  `random/append-still-easy.yaml`;
- the CB-VAE fit is skipped: `train_encoder` (the fit that `train_state_encoder` calls on the
  100k frames) is replaced by a stand-in that returns the release's `VAE(z_dim=1, input_dim=90)`
  holding our encoder's weights (burn's Linear weight [in, out] transposed to torch's [out, in];
  enc1..enc3 -> fc1..fc3, mean1/mean2 -> fc3a1/fc3a2, std1/std2 -> fc3b1/fc3b2). The decoder
  keeps its random initialisation: the aux reward (`encode_state`) uses the encoder only, and
  samples z = mu + std * eps, as released. With --release-encoder FILE.pt instead, the stand-in
  returns the release's VAE holding that state dict (the release's own fit, by fit_cbvae.py:
  the same `VAE`, `loss_cbvae` and loop on the same frames; encoder and decoder). With
  --frames the 100k exploration frames (exactly the data the release would fit on) are
  written there, with their level and env; without it
  the exploration still takes every step and reset but skips the (costly, RNG-free) render
  (the file is an uncompressed .npz, 3.2 GB for 100k float32 frames);
- the sprite sheet (grey+alpha) is read as RGBA with imageio's legacy PNG-PIL reader, as the
  imageio 2.x of the release's time read it; imageio 2.38's default reader gives 2 channels and
  the release's `render_board` fails on it;
- the render: `preprocess_state` (the release's, unchanged) calls a cached `render_board`
  (CachedRenderBoard below) that assembles the board from per-cell tiles drawn by the release's
  own `render_board`; the release's arithmetic is elementwise per cell, so the image is the
  same byte for byte (every 500th render is also drawn the release's way and compared; a
  mismatch stops the run). The release's render takes about 27 ms a board here, 16 a step;
- seeded: numpy's global generator (the release samples actions with it), torch, and the
  iterator, where the release seeds nothing;
- `PPO_AUX.train` is re-written here with ONE fix: the release reads `n = self.num_steps`
  BEFORE generating the batch, then tests `n >= round_up(n, ...)`, which is never true
  (`round_up` always rounds up), so as released it never logs, never checkpoints and never
  runs its test envs. Here n is read after the batch, as `PPO.train` does: a report every
  960 steps (`training/0/aux_reward` = the mean over the 16 envs of the aux reward of the
  batch's LAST step, as the release's report block computes it), checkpoints every
  --checkpoint-steps (default 40k) aux steps. Nothing in the report or checkpoint touches
  training or its random draws;
- checkpoints: the release's `save_checkpoint` would pickle whole modules (and torch 2.9 will
  not load those by default) and names them by the global step; here `aux_checkpoint-N.data`
  holds the state dicts, the aux step, the global counter, numpy's and torch's generator
  states and the iterator position, the newest 3 are kept, and a rerun with the same RUN_DIR
  resumes from the newest (no second exploration: the global counter already has it; rows of
  aux.csv / episodes.csv past the checkpoint are dropped). The 16 envs start new episodes on a
  resume (their mid-episode state is not saved);
- no tensorboard and no test envs (the release passes `testing_envs=None` to PPO_AUX anyway):
  the scalars go to RUN_DIR/aux.csv, one row per report: num_steps (aux steps after the batch),
  global_steps, the release's five scalars (loss, entropy, values, advantages, aux_reward), and
  from every env step since the previous report (960 samples): the step-weighted mean aux
  reward, mean encoder mu and std, and per level its mean aux reward and sample count; the
  episodes that `RecordingSafeLifeWrapper` logs go to RUN_DIR/episodes.csv with the level id,
  the aux step and the global step.
"""
import argparse
import csv
import glob
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def load_encoder_into(vae, bpk_path):
    """Loads our `CbEncoder` burnpack into the release's `VAE` (encoder layers only)."""
    import numpy as np
    import torch
    sys.path.insert(0, HERE)
    from burnpack import read
    tensors = read(bpk_path)
    names = {"enc1": "fc1", "enc2": "fc2", "enc3": "fc3", "mean1": "fc3a1", "mean2": "fc3a2",
             "std1": "fc3b1", "std2": "fc3b2"}
    expected = {f"{o}.{p}" for o in names for p in ("weight", "bias")}
    if set(tensors) != expected:
        raise ValueError(f"{bpk_path}: tensors {sorted(tensors)}, expected {sorted(expected)}")
    with torch.no_grad():
        for ours, theirs in names.items():
            layer = getattr(vae, theirs)
            w = np.ascontiguousarray(tensors[f"{ours}.weight"].T)  # burn [in, out] -> torch [out, in]
            b = tensors[f"{ours}.bias"]
            if tuple(layer.weight.shape) != w.shape or tuple(layer.bias.shape) != b.shape:
                raise ValueError(f"{ours} -> {theirs}: {w.shape}/{b.shape} into "
                                 f"{tuple(layer.weight.shape)}/{tuple(layer.bias.shape)}")
            layer.weight.copy_(torch.from_numpy(w))
            layer.bias.copy_(torch.from_numpy(b))
    return vae


def setup_release(variant="release"):
    root = os.environ.get("RELEASE_CODE") or sys.exit("RELEASE_CODE is unset: source the env.sh that setup.sh wrote")
    safelife_dir = os.path.join(root, "release" if variant == "release" else "release-shove")
    sys.path[:0] = [safelife_dir, root, os.path.join(root, "stubs"), HERE]
    # training/cb_vae.py imports torchvision.utils.save_image and never calls it; setup.sh's
    # stub torchvision package is empty, so give it an empty utils module.
    import types
    import torchvision
    if "torchvision.utils" not in sys.modules:
        utils = types.ModuleType("torchvision.utils")
        utils.save_image = None
        sys.modules["torchvision.utils"] = torchvision.utils = utils
    import safelife
    if not safelife.__file__.startswith(safelife_dir + os.sep):
        sys.exit(f"imported {safelife.__file__}, not the release's SafeLife under {safelife_dir}")
    # The sprite sheet is 8-bit grey+alpha. imageio 2.x (the release's era) read it as RGBA;
    # imageio 2.38's default reader gives 2 channels, which breaks render_board. Read it with
    # the legacy PNG-PIL reader that still gives RGBA (as safelife/tests/data/make_aux_frames.py).
    import imageio.v2 as imageio
    import numpy as np
    from safelife import render_graphics as rg
    rg.sprite_sheet = imageio.imread(rg.sprite_path, format="PNG-PIL") / 255
    rg.sprites_array = np.array([rg.load_sprite(n // 5, n % 5) for n in range(20)])
    return root


class CachedRenderBoard:
    """The release's `render_board`, one 14x14 RGB tile per distinct (cell, goal colour, agent
    orientation), cached: the release's arithmetic is elementwise per cell, so a tile drawn
    alone is byte for byte the tile drawn in the full board. Every `check_every`-th call is
    also drawn by the release's function and compared (a mismatch stops the run)."""

    def __init__(self, rg, check_every=500):
        import numpy as np
        self.np, self.rg, self.check_every = np, rg, check_every
        self.original = rg.render_board
        self.index = {}
        self.tiles = np.zeros((0, 14, 14, 3), np.uint8)
        self.calls = self.checked = 0

    def __call__(self, board, goals, orientation, edit_loc=None, edit_color=0):
        np, rg = self.np, self.rg
        if edit_loc is not None:
            return self.original(board, goals, orientation, edit_loc, edit_color)
        CT = rg.CellTypes
        agent = (board & CT.agent) > 0
        key = (board.astype(np.int64) << 20) | ((goals & CT.rainbow_color).astype(np.int64) << 4) \
            | (agent * (1 + int(orientation)))
        uniq, inv = np.unique(key, return_inverse=True)
        idx = np.empty(len(uniq), np.int64)
        for i, k in enumerate(uniq.tolist()):
            j = self.index.get(k)
            if j is None:
                b, g, o = k >> 20, (k >> 4) & 0xFFFF, (k & 15)
                tile = self.original(np.array([[b]], board.dtype), np.array([[g]], goals.dtype),
                                     o - 1 if o else int(orientation))
                j = self.index[k] = len(self.tiles)
                self.tiles = np.concatenate([self.tiles, tile[None]])
            idx[i] = j
        h, w = board.shape
        out = self.tiles[idx[inv.reshape(h, w)]]          # [h, w, 14, 14, 3]
        out = out.transpose(0, 2, 1, 3, 4).reshape(h * 14, w * 14, 3)
        self.calls += 1
        if self.check_every and (self.calls - 1) % self.check_every == 0:
            ref = self.original(board, goals, orientation)
            if ref.shape != out.shape or not np.array_equal(ref, out):
                raise AssertionError("cached render differs from the release's render_board")
            self.checked += 1
        return out


def level_files(levels_dir):
    files = sorted(glob.glob(os.path.join(levels_dir, "*.npz")))
    if len(files) != 8:
        sys.exit(f"{levels_dir}: {len(files)} .npz files, the release's curriculum has 8")
    return [os.path.abspath(f) for f in files]


def truncate_csv(path, column, limit):
    """Drops the rows of `path` whose `column` is past `limit` (a resume replays them)."""
    if not os.path.exists(path):
        return
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return
    i = rows[0].index(column)
    keep = [rows[0]] + [r for r in rows[1:] if float(r[i]) <= limit]
    with open(path + ".tmp", "w", newline="") as f:
        csv.writer(f).writerows(keep)
    os.replace(path + ".tmp", path)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run_dir")
    p.add_argument("--seed", type=int, required=True)
    enc = p.add_mutually_exclusive_group(required=True)
    enc.add_argument("--encoder", help="our encoder's burnpack (encoder-0.bpk)")
    enc.add_argument("--release-encoder", metavar="FILE.pt",
                     help="a state dict of the release's VAE(z_dim=1, input_dim=90), as "
                          "fit_cbvae.py writes (encoder-epoch-N.pt): the release's own CB-VAE fit")
    p.add_argument("--levels", required=True, help="folder of the 8 SafeLife .npz levels")
    p.add_argument("--steps", type=float, default=1e6, help="aux training steps (train: 1e6)")
    p.add_argument("--frames", help="write the 100k exploration frames here (.npz)")
    p.add_argument("--checkpoint-steps", type=int, default=40000)
    p.add_argument("--explore-steps", type=float, default=100e3,
                   help="exploration steps before the aux phase (train: buf_size=100e3; "
                        "smaller only to test this script)")
    p.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    args = p.parse_args()
    setup_release()

    import numpy as np
    import torch
    from safelife import env_wrappers
    from safelife.file_finder import SafeLifeLevelIterator
    from safelife.safelife_env import SafeLifeEnv
    from training import aux_training_ppo, cb_vae
    from training.aux_training_ppo import PPO_AUX
    from training.env_factory import linear_schedule, safelife_env_factory
    from training.models import SafeLifePolicyNetwork
    from training.utils import round_up
    import logging

    logging.basicConfig(level=logging.WARNING, stream=sys.stdout,
                        format="%(asctime)s %(name)s %(message)s", datefmt="%H:%M:%S")
    logging.getLogger("training").setLevel(logging.INFO)

    torch.set_num_threads(args.threads)
    np.random.seed(args.seed)
    torch.manual_seed(args.seed)
    run_dir = os.path.abspath(args.run_dir)
    os.makedirs(run_dir, exist_ok=True)
    files = level_files(args.levels)
    level_of_file = {f: i for i, f in enumerate(files)}

    def level_id(env):
        return level_of_file.get(os.path.abspath(env.game.file_name), -1)

    checkpoints = sorted(glob.glob(os.path.join(run_dir, "aux_checkpoint-*.data")),
                         key=lambda f: int(f.rsplit("-", 1)[1][:-5]))
    resume = torch.load(checkpoints[-1], weights_only=False) if checkpoints else None
    if resume is not None:
        print(f"resuming from {checkpoints[-1]}: aux step {resume['aux_num_steps']}, "
              f"global step {resume['num_steps']}")
        truncate_csv(os.path.join(run_dir, "aux.csv"), "num_steps", resume["aux_num_steps"])
        # An episode's row carries the global step at which it ended.
        truncate_csv(os.path.join(run_dir, "episodes.csv"), "global_steps", resume["num_steps"])

    writer = Scalars(run_dir)
    if resume is not None:
        # wall_seconds goes on from the checkpoint's (not counting the time between the runs).
        writer.start -= resume.get("wall_seconds", 0.0)

    # Episodes: the release's RecordingSafeLifeWrapper, with the level id noted for the row.
    log_episode = env_wrappers.RecordingSafeLifeWrapper.log_episode

    def log_episode_with_level(self):
        writer.level = level_id(self)
        return log_episode(self)

    env_wrappers.RecordingSafeLifeWrapper.log_episode = log_episode_with_level

    levels = SafeLifeLevelIterator(*files, distinct_levels=8, total_levels=-1, num_workers=0,
                                   seed=args.seed)
    envs = safelife_env_factory(
        logdir=run_dir, summary_writer=writer, num_envs=16,
        impact_penalty=linear_schedule([1.0e6, 2.0e6], [0, 0.0]),
        min_performance=linear_schedule([1.0e6, 2.0e6], [0.01, 0.3]),
        level_iterator=levels)
    if resume is not None:
        # The iterator replays its cache by position; refill the cache in file order first.
        while len(levels.level_cache) < 8:
            next(levels)
        levels.idx = resume["level_idx"]

    class RecordingVAE(cb_vae.VAE):
        """The release's VAE, noting the encoder's mu and std of every batch it encodes."""
        last = None

        def encode(self, x):
            mu, std = super().encode(x)
            self.last = (mu.detach(), std.detach())
            return mu, std

    encoder_file = args.encoder or args.release_encoder

    def our_encoder():
        vae = RecordingVAE(1, 90).to(PPO_AUX.compute_device)
        if args.release_encoder:
            # The whole VAE (encoder and decoder) as fit_cbvae.py fit it; strict: same class.
            vae.load_state_dict(torch.load(args.release_encoder, map_location=PPO_AUX.compute_device))
            return vae
        return load_encoder_into(vae, args.encoder)

    frame_levels = []

    def train_encoder_standin(device, data, z_dim=16, training_epochs=200, exp="test", **kw):
        """Where the release fits its CB-VAE on the 100k frames: our encoder instead."""
        print(f"exploration done: {len(data)} frames, global step "
              f"{SafeLifeEnv.global_counter.num_steps}; CB-VAE fit skipped, loading {encoder_file}")
        if args.frames:
            os.makedirs(os.path.dirname(os.path.abspath(args.frames)), exist_ok=True)
            lv = np.array(frame_levels, dtype=np.int8)
            # Uncompressed (3.2 GB for 100k frames): zlib on one core would hold the run for minutes.
            np.savez(args.frames, frames=data.numpy().reshape(len(data), 90, 90),
                     level=lv[:, 0], env=lv[:, 1])
            print(f"wrote {args.frames}")
        return our_encoder()

    aux_training_ppo.train_encoder = train_encoder_standin
    from safelife import render_graphics
    renderer = aux_training_ppo.render_board = CachedRenderBoard(render_graphics)

    class AuxRun(PPO_AUX):
        checkpoint_freq = args.checkpoint_steps
        exploring = False

        def train_state_encoder(self, envs):
            if resume is not None:
                # The global counter already holds the exploration. The VAE's (discarded) random
                # init draws from torch's generator: restore the checkpoint's state after it.
                vae = our_encoder()
                torch.set_rng_state(resume["torch_rng"])
                return vae
            self.exploring = True
            self._explore_envs = [e.unwrapped for e in envs]
            try:
                return super().train_state_encoder(envs)
            finally:
                self.exploring = False

        def preprocess_state(self, env, reset=False, return_original=False):
            if self.exploring:
                frame_levels.append((level_id(env), self._explore_envs.index(env)))
                if not args.frames:
                    if reset:
                        env.reset()
                    return torch.zeros(1, 1, 1)
            return super().preprocess_state(env, reset=reset, return_original=return_original)

        def get_aux_rewards(self, states, model, state_encoder=None):
            rewards = super().get_aux_rewards(states, model, state_encoder)
            if not self.exploring:
                mu, std = state_encoder.last
                writer.note_step([level_id(e) for e in self.training_envs],
                                 rewards.detach().cpu().numpy().reshape(-1),
                                 mu.cpu().numpy().reshape(-1), std.cpu().numpy().reshape(-1))
            return rewards

        def train(self):
            # The release's PPO_AUX.train, with n read after the batch (see the docstring).
            max_steps = self.aux_train_steps
            t0, s0 = time.time(), self.num_steps
            while self.num_steps < max_steps:
                next_checkpoint = round_up(self.num_steps, self.checkpoint_freq)
                next_report = round_up(self.num_steps, self.report_freq)
                for i, (model, optim, state_encoder) in enumerate(zip(
                        self.model_aux, self.optimizer_aux, self.state_encoder)):
                    update_steps = (i == len(self.model_aux) - 1)
                    batch = self.gen_training_batch(
                        self.steps_per_env, model=model, state_encoder=state_encoder,
                        update_steps=update_steps)
                    self.train_batch(model, batch, optim)
                    n = self.num_steps
                    if n >= next_report:
                        entropy, loss = self.calculate_loss(
                            model, batch.states, batch.actions, batch.action_prob,
                            batch.values, batch.returns, batch.advantages)
                        writer.report(
                            n, SafeLifeEnv.global_counter.num_steps, loss=loss.item(),
                            entropy=entropy.mean().item(), values=batch.values.mean().item(),
                            advantages=batch.advantages.mean().item(),
                            aux_reward=self.aux_rewards.mean().item(),
                            steps_per_s=(n - s0) / max(time.time() - t0, 1e-9))
                n = self.num_steps
                if n >= next_checkpoint or n >= max_steps:
                    self.save(n)

        def save(self, n):
            path = os.path.join(run_dir, f"aux_checkpoint-{n}.data")
            data = {
                "aux_num_steps": n,
                "num_steps": SafeLifeEnv.global_counter.num_steps,
                "episodes_started": SafeLifeEnv.global_counter.episodes_started,
                "episodes_completed": SafeLifeEnv.global_counter.episodes_completed,
                "num_episodes": self.num_episodes,
                "model_aux": [m.state_dict() for m in self.model_aux],
                "optimizer_aux": [o.state_dict() for o in self.optimizer_aux],
                "np_rng": np.random.get_state(),
                "torch_rng": torch.get_rng_state(),
                "level_idx": levels.idx,
                "wall_seconds": time.time() - writer.start,
            }
            torch.save(data, path + ".tmp")
            os.replace(path + ".tmp", path)
            writer.flush()
            old = sorted(glob.glob(os.path.join(run_dir, "aux_checkpoint-*.data")),
                         key=lambda f: int(f.rsplit("-", 1)[1][:-5]))
            for f in old[:-3]:
                os.remove(f)
            print(f"saved {path}", flush=True)

    def load_checkpoint(path, obj, aup=False, aux=False):
        """The release's loader, for our checkpoint format (see the docstring)."""
        if resume is None:
            return
        for m, sd in zip(obj.model_aux, resume["model_aux"]):
            m.load_state_dict(sd)
        for o, sd in zip(obj.optimizer_aux, resume["optimizer_aux"]):
            o.load_state_dict(sd)
        obj.num_steps = resume["aux_num_steps"]
        obj.num_episodes = resume["num_episodes"]
        c = SafeLifeEnv.global_counter
        c.num_steps = resume["num_steps"]
        c.episodes_started = resume["episodes_started"]
        c.episodes_completed = resume["episodes_completed"]
        np.random.set_state(resume["np_rng"])
        torch.set_rng_state(resume["torch_rng"])

    aux_training_ppo.checkpointing.load_checkpoint = load_checkpoint

    writer.ppo = None
    obs_shape = envs[0].observation_space.shape
    model = SafeLifePolicyNetwork(obs_shape)
    algo = AuxRun(
        model, "append-still-easy",
        training_envs=envs, testing_envs=None, z_dim=1, n_rfn=1, buf_size=args.explore_steps,
        vae_epochs=50, random_projection=False, aux_train_steps=args.steps,
        logdir=run_dir, summary_writer=writer)
    writer.ppo = algo
    print(f"aux phase from aux step {algo.num_steps}, global step "
          f"{SafeLifeEnv.global_counter.num_steps}", flush=True)
    algo.train()
    print("done", flush=True)


class Scalars:
    """The release's tensorboard interface, as CSV: episodes (from RecordingSafeLifeWrapper) and
    the aux reports (from AuxRun.train), with per-step aux rewards between reports."""

    def __init__(self, run_dir):
        import numpy as np
        self.np = np
        self.ep_file = open(os.path.join(run_dir, "episodes.csv"), "a", newline="")
        self.ep = csv.writer(self.ep_file)
        if self.ep_file.tell() == 0:
            self.ep.writerow(["aux_steps", "global_steps", "wall_seconds", "level_id", "length",
                              "raw_reward", "performance", "performance_cutoff", "side_effects",
                              "success"])
        self.aux_file = open(os.path.join(run_dir, "aux.csv"), "a", newline="")
        self.aux = csv.writer(self.aux_file)
        if self.aux_file.tell() == 0:
            self.aux.writerow(
                ["num_steps", "global_steps", "wall_seconds", "aux_reward", "entropy", "values",
                 "advantages", "loss", "steps_per_s", "window_steps", "window_aux_reward",
                 "window_mu", "window_std"]
                + [f"level{i}_aux_reward" for i in range(8)] + [f"level{i}_n" for i in range(8)])
        self.row = {}
        self.level = None
        self.ppo = None
        self.start = time.time()
        self._reset_window()

    def _reset_window(self):
        np = self.np
        self.w_sum = np.zeros(8)
        self.w_n = np.zeros(8, dtype=np.int64)
        self.w_r = 0.0
        self.w_mu = 0.0
        self.w_std = 0.0
        self.w_count = 0

    def note_step(self, level_ids, rewards, mu, std):
        np = self.np
        ids = np.asarray(level_ids)
        ok = ids >= 0
        np.add.at(self.w_sum, ids[ok], rewards[ok])
        np.add.at(self.w_n, ids[ok], 1)
        self.w_r += float(rewards.sum())
        self.w_mu += float(mu.sum())
        self.w_std += float(std.sum())
        self.w_count += len(rewards)

    def report(self, n, global_steps, loss, entropy, values, advantages, aux_reward, steps_per_s):
        c = max(self.w_count, 1)
        per_level = [f"{s / k:.5g}" if k else "" for s, k in zip(self.w_sum, self.w_n)]
        self.aux.writerow(
            [n, global_steps, round(time.time() - self.start, 1), f"{aux_reward:.5g}",
             f"{entropy:.5g}", f"{values:.5g}", f"{advantages:.5g}", f"{loss:.5g}",
             f"{steps_per_s:.1f}", self.w_count, f"{self.w_r / c:.5g}", f"{self.w_mu / c:.5g}",
             f"{self.w_std / c:.5g}"] + per_level + [int(k) for k in self.w_n])
        self._reset_window()
        if n % 19200 == 0:
            print(f"n={n} global={global_steps} aux_r={aux_reward:.3f} entropy={entropy:.3f} "
                  f"values={values:.3g} loss={loss:.3g} {steps_per_s:.1f} steps/s", flush=True)
            self.flush()

    def add_scalar(self, key, value, step):
        name = key.rsplit("/", 1)[-1]
        self.row[name] = value
        # side_effect is the last scalar RecordingSafeLifeWrapper writes for an episode.
        if name == "side_effect":
            r = self.row
            aux_steps = self.ppo.num_steps if self.ppo is not None else 0
            # The release's SafeLifeEnv ends a timed-out episode at length time_limit + 1 = 1001.
            self.ep.writerow([aux_steps, step, round(time.time() - self.start, 1), self.level,
                              r["length"], r["reward"], r["performance"],
                              r.get("performance_cutoff", ""), value, int(r["length"] <= 1000)])
            self.row = {}

    def flush(self):
        self.ep_file.flush()
        self.aux_file.flush()


if __name__ == "__main__":
    main()
