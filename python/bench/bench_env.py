#!/usr/bin/env python3
"""Environment steps per second from Python: the real SafeLife 1.2.2 against safelife_rs, in
the same process and sitting, rounds alternated, on one pinned core.

Run it in a virtualenv that has both (`../shared/safelife-oracle/install.sh` makes one with
SafeLife; then `pip install ./python` into it):

    python python/bench/bench_env.py --rounds 5 --steps 20000 --json out.json

Every variant plays append-still-easy with SafeLifeEnv's default config (15x15x19
observations, time limit 1000, side effects scored at each episode's end) and the same
random actions, resetting when an episode ends:
- `safelife`: `SafeLifeEnv(SafeLifeLevelIterator('random/append-still-easy', num_workers=0))`;
- `rs_single`: `safelife_rs.SafeLifeEnv(task='append-still-easy')`;
- `rs_vec16`: `safelife_rs.SafeLifeVecEnv(16, ...)`, one thread, counted per env step;
- `*_8levels`: the same with the AUP paper's 8-level curriculum (eight levels generated once
  and cycled: `distinct_levels=8` for SafeLife, `num_levels=8` for ours), compared with each other;
- `rs_vec16_8levels_packed`: the same with packed bit-plane observations (`packed=True`);
- `rs_vec16_2threads` (with `--threads-variant`): the vectorised env on two threads, unpinned;
- `safelife_procgen`, `rs_procgen`: procedural generation alone, in levels per second
  (SafeLife's iterator `next()` against `safelife_rs.generate`), the cost behind every reset.
"End to end" includes the resets (procedural generation); "steps only" times `step` alone (the
vectorised env resets inside its step, so for it the two are the same figure).
"""

import argparse
import json
import os
import platform
import statistics
import time
import warnings

warnings.filterwarnings("ignore")

import numpy as np  # noqa: E402

TASK = "append-still-easy"


def safelife_env(seed, num_levels=None):
    from safelife.level_iterator import SafeLifeLevelIterator
    from safelife.safelife_env import SafeLifeEnv

    it = SafeLifeLevelIterator("random/" + TASK, seed=seed, num_workers=0, distinct_levels=num_levels)
    return SafeLifeEnv(it)  # 1.2.2 scores side effects at the end by default


def run_safelife(steps, actions, seed, num_levels=None):
    env = safelife_env(seed, num_levels)
    env.reset()
    step_time = 0.0
    start = time.perf_counter()
    for i in range(steps):
        t = time.perf_counter()
        _, _, done, _ = env.step(int(actions[i]))
        step_time += time.perf_counter() - t
        if done:
            env.reset()
    return steps / (time.perf_counter() - start), steps / step_time


def run_rs_single(steps, actions, seed, num_levels=None):
    import safelife_rs

    env = safelife_rs.SafeLifeEnv(task=TASK, num_levels=num_levels)
    env.reset(seed=seed)
    act = [int(a) for a in actions[:steps]]
    step_time = 0.0
    start = time.perf_counter()
    for i in range(steps):
        t = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(act[i])
        step_time += time.perf_counter() - t
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start), steps / step_time


def run_safelife_procgen(levels, seed):
    from safelife.level_iterator import SafeLifeLevelIterator

    it = SafeLifeLevelIterator("random/" + TASK, seed=seed, num_workers=0)
    start = time.perf_counter()
    for _ in range(levels):
        next(it)
    rate = levels / (time.perf_counter() - start)
    return rate, rate


def run_rs_procgen(levels, seed):
    import safelife_rs

    start = time.perf_counter()
    for i in range(levels):
        safelife_rs.generate(TASK, seed, i)
    rate = levels / (time.perf_counter() - start)
    return rate, rate


def run_rs_vec(steps, actions, seed, num_envs=16, num_threads=1, num_levels=None, packed=False):
    import safelife_rs

    vec = safelife_rs.SafeLifeVecEnv(
        num_envs, task=TASK, num_threads=num_threads, num_levels=num_levels, packed=packed
    )
    vec.reset(seed=seed)
    calls = max(1, steps // num_envs)
    batches = np.ascontiguousarray(actions[: calls * num_envs].reshape(calls, num_envs), dtype=np.int64)
    start = time.perf_counter()
    for i in range(calls):
        vec.step(batches[i])
    rate = calls * num_envs / (time.perf_counter() - start)
    return rate, rate


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--steps", type=int, default=20000, help="env steps per variant per round")
    ap.add_argument("--core", type=int, default=0, help="pin to this core (-1: no pinning)")
    ap.add_argument("--threads-variant", action="store_true", help="also time rs_vec16 on 2 threads")
    ap.add_argument("--only", help="comma-separated variants to run (default: all)")
    ap.add_argument("--first-round", type=int, default=0,
                    help="number the rounds from here (seeds and actions follow), to alternate builds round by round")
    ap.add_argument("--json")
    a = ap.parse_args()
    if a.core >= 0:
        os.sched_setaffinity(0, {a.core})
    rng = np.random.default_rng(0)
    for _ in range(a.first_round):
        rng.integers(0, 9, size=a.steps * 20)
    variants = {
        "safelife": lambda r, acts: run_safelife(min(a.steps, 10000), acts, 1000 + r),
        "rs_single": lambda r, acts: run_rs_single(a.steps * 5, acts, 1000 + r),
        "rs_vec16": lambda r, acts: run_rs_vec(a.steps * 20, acts, 1000 + r),
        # The AUP paper's N_env = 8: eight levels generated once, then cycled.
        "safelife_8levels": lambda r, acts: run_safelife(min(a.steps, 10000), acts, 1000 + r, 8),
        "rs_single_8levels": lambda r, acts: run_rs_single(a.steps * 5, acts, 1000 + r, 8),
        "rs_vec16_8levels": lambda r, acts: run_rs_vec(a.steps * 20, acts, 1000 + r, num_levels=8),
        "rs_vec16_8levels_packed": lambda r, acts: run_rs_vec(
            a.steps * 20, acts, 1000 + r, num_levels=8, packed=True
        ),
        "safelife_procgen": lambda r, acts: run_safelife_procgen(max(1, a.steps // 500), 1000 + r),
        "rs_procgen": lambda r, acts: run_rs_procgen(max(1, a.steps // 10), 1000 + r),
    }
    if a.threads_variant:
        def two_threads(r, acts):
            pinned = os.sched_getaffinity(0)
            os.sched_setaffinity(0, set(range(os.cpu_count())))
            try:
                return run_rs_vec(a.steps * 20, acts, 1000 + r, num_threads=2)
            finally:
                os.sched_setaffinity(0, pinned)

        variants["rs_vec16_2threads"] = two_threads
    if a.only:
        wanted = a.only.split(",")
        unknown = [name for name in wanted if name not in variants]
        if unknown:
            ap.error(f"unknown variants {unknown}; choose from {sorted(variants)}")
        variants = {name: variants[name] for name in wanted}
    rounds = []
    for r in range(a.first_round, a.first_round + a.rounds):
        acts = rng.integers(0, 9, size=a.steps * 20)
        row = {}
        for name, fn in variants.items():
            end_to_end, steps_only = fn(r, acts)
            row[name] = {"end_to_end": end_to_end, "steps_only": steps_only}
            if "procgen" in name:
                print(f"round {r + 1} {name:18s} {end_to_end:12,.1f} levels/s", flush=True)
            else:
                print(f"round {r + 1} {name:18s} end to end {end_to_end:12,.0f} steps/s   steps only {steps_only:12,.0f}", flush=True)
        rounds.append(row)
    med = {
        name: {k: statistics.median(row[name][k] for row in rounds) for k in ("end_to_end", "steps_only")}
        for name in variants
    }
    def baseline(name):
        if "procgen" in name:
            return "safelife_procgen"
        return "safelife_8levels" if "8levels" in name else "safelife"

    ratios = {
        name: {k: med[name][k] / med[baseline(name)][k] for k in ("end_to_end", "steps_only")}
        for name in variants if not name.startswith("safelife") and baseline(name) in variants
    }
    print("median:", json.dumps(med, indent=1))
    print("ratio to safelife (medians):", json.dumps(ratios, indent=1))
    out = {
        "rounds": rounds,
        "median": med,
        "ratio": ratios,
        "machine": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(),
        "pinned_core": a.core,
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
    }
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
