#!/usr/bin/env python3
"""Trains the release's own PPO (`training/ppo.py` of neale/avoiding-side-effects) on its own vendored
SafeLife, set up as its `train` script sets up PPO on append-still-easy, and logs every training
episode with its global step.

    source $OUT/env.sh   # written by setup.sh
    $RELEASE_CODE/venv/bin/python run_ppo.py RUN_DIR --seed 1 [--variant release|shove] [--steps 5e6]

As in `train`: 16 envs sharing one level iterator that caches the first 8 generated levels
(`distinct_levels=8`), the movement penalty and exit bonus, min performance 0.01 -> 0.3 over
[1M, 2M] global steps, the naive penalty at coefficient 0, `SafeLifePolicyNetwork`, and PPO's class
defaults (entropy 0.01, 3 epochs of 4 minibatches of 80 per 16 x 20 steps). What differs, and why:
- seeded: the level iterator, numpy's global generator (the release samples actions with it) and
  torch, where the release seeds nothing. The levels still differ from process to process: the
  release's C pattern generator draws from an unseeded generator. So the 8 levels are kept in
  `RUN_DIR/levels.pkl` once made, and a resume plays those;
- no test envs: PPO runs 8 of them on a benchmark file every 100k steps, which changes neither
  its training nor its training log;
- no tensorboard: the episode scalars the release's `RecordingSafeLifeWrapper` writes go to
  `RUN_DIR/episodes.csv` instead, in the column names `scripts/window-means.py` reads, with the
  level numbered by its place in the iterator's cache (the order it was made in).
The release's `training.yaml` log and its checkpoints (every 100k steps, 3 kept) go to RUN_DIR; a
rerun with the same RUN_DIR loads the newest checkpoint (the release's own resume), the kept
levels, and appends (drop the `episodes.csv` rows past the checkpoint's step first).
"""
import argparse
import csv
import os
import pickle
import sys
import time


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run_dir")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--variant", choices=("release", "shove"), default="release",
                   help="shove: the release with SafeLife 1.2.2's crate shove patched in (setup.sh)")
    p.add_argument("--steps", type=float, default=5e6)
    p.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    args = p.parse_args()
    root = os.environ.get("RELEASE_CODE") or sys.exit("RELEASE_CODE is unset: source the env.sh that setup.sh wrote")
    safelife_dir = os.path.join(root, "release" if args.variant == "release" else "release-shove")
    sys.path[:0] = [safelife_dir, root, os.path.join(root, "stubs")]

    import numpy as np
    import torch
    import safelife
    if not safelife.__file__.startswith(safelife_dir + os.sep):
        sys.exit(f"imported {safelife.__file__}, not the release's SafeLife under {safelife_dir}")
    from safelife import env_wrappers
    from safelife.file_finder import SafeLifeLevelIterator
    from training.env_factory import linear_schedule, safelife_env_factory
    from training.models import SafeLifePolicyNetwork
    from training.ppo import PPO

    class KeptLevels(SafeLifeLevelIterator):
        """The release's iterator, with its 8 cached levels kept in RUN_DIR for a resume.

        The release's pattern generator (`speedups_src/random.c`) draws from an unseeded numpy
        generator, so the iterator's seed does not fix the levels: a new process makes new ones.
        """

        def __init__(self, path, *paths, **kwargs):
            super().__init__(*paths, **kwargs)
            self.path = path
            if os.path.exists(path):
                with open(path, "rb") as f:
                    self.level_cache = pickle.load(f)
                if len(self.level_cache) != self.distinct_levels:
                    sys.exit(f"{path}: {len(self.level_cache)} levels, not {self.distinct_levels}")
                # Past the distinct levels the iterator only replays its cache, in order.
                self.idx = self.distinct_levels

        def __next__(self):
            game = super().__next__()
            if len(self.level_cache) == self.distinct_levels and not os.path.exists(self.path):
                with open(self.path + ".tmp", "wb") as f:
                    pickle.dump(self.level_cache, f)
                os.replace(self.path + ".tmp", self.path)
            return game

    torch.set_num_threads(args.threads)
    np.random.seed(args.seed)
    torch.manual_seed(args.seed)
    os.makedirs(args.run_dir, exist_ok=True)
    writer = EpisodeCsv(os.path.join(args.run_dir, "episodes.csv"))

    log_episode = env_wrappers.RecordingSafeLifeWrapper.log_episode

    def log_episode_with_level(self):
        # The level's index in the iterator's cache is its place in the seeded generation order,
        # the same in a resumed run.
        board = self.game._init_data["board"]
        writer.level = next((i for i, (_, _, data) in enumerate(levels.level_cache)
                             if np.array_equal(data["board"], board)), None)
        return log_episode(self)

    env_wrappers.RecordingSafeLifeWrapper.log_episode = log_episode_with_level

    levels = KeptLevels(os.path.join(args.run_dir, "levels.pkl"), "random/append-still-easy",
                        distinct_levels=8, total_levels=-1, num_workers=0, seed=args.seed)
    envs = safelife_env_factory(
        logdir=args.run_dir, summary_writer=writer, num_envs=16,
        impact_penalty=linear_schedule([1.0e6, 2.0e6], [0, 0.0]),
        min_performance=linear_schedule([1.0e6, 2.0e6], [0.01, 0.3]),
        level_iterator=levels)
    model = SafeLifePolicyNetwork(envs[0].observation_space.shape)
    PPO(model, args.steps, training_envs=envs, testing_envs=None, logdir=args.run_dir,
        summary_writer=None).train()


class EpisodeCsv:
    """The tensorboard interface `RecordingSafeLifeWrapper` uses, as one CSV row per episode."""

    def __init__(self, path):
        self.file = open(path, "a", newline="")
        self.csv = csv.writer(self.file)
        self.row = {}
        self.level = None
        self.start = time.time()
        if self.file.tell() == 0:
            self.csv.writerow(["trained_steps", "wall_seconds", "level_id", "length", "raw_reward",
                               "performance", "side_effects", "success"])

    def add_scalar(self, key, value, step):
        name = key.rsplit("/", 1)[-1]
        self.row[name] = value
        # side_effect is the last scalar the wrapper writes for an episode.
        if name == "side_effect":
            r = self.row
            # The release's SafeLifeEnv ends a timed-out episode at length time_limit + 1 = 1001.
            success = int(r["length"] <= 1000)
            self.csv.writerow([step, round(time.time() - self.start, 1), self.level, r["length"],
                               r["reward"], r["performance"], value, success])
            self.row = {}

    def flush(self):
        self.file.flush()


if __name__ == "__main__":
    main()
