#!/usr/bin/env python3
"""The peer's PyTorch PPO loop (`../shared/safelife-oracle/peer_ppo_safelife.py`) end to end,
on the real SafeLife and with its env swapped for safelife_rs, in alternating rounds.

The swap changes nothing but `make_env`: the same 16 envs stepped in turn from Python, the same
network, losses and update, with the same env settings (append-still-easy, 25x25 view, the 15
training channels, movement penalty and exit bonus, side effects at each episode's end).
Each round runs the peer program in a fresh process, once as shipped and once swapped.

    python python/bench/bench_ppo.py --oracle /path/to/safelife-oracle --rounds 5 --updates 20
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


class OldGymEnv:
    """safelife_rs.SafeLifeEnv behind SafeLife 1.2.2's gym API (reset -> obs, 4-tuple step)."""

    def __init__(self, env, seed):
        self.env = env
        self.seed = seed
        self.started = False

    def reset(self):
        if not self.started:
            self.started = True
            return self.env.reset(seed=self.seed)[0]
        return self.env.reset()[0]

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        return obs, reward, terminated or truncated, info


def swapped_make_env(i):
    """The peer's make_env with safelife_rs: the same level iterator seed, view, channels and
    wrappers (MovementBonusWrapper(as_penalty=True) and ExtraExitBonus at their defaults)."""
    import safelife_rs

    env = safelife_rs.SafeLifeEnv(
        task="append-still-easy",
        view_shape=(25, 25),
        output_channels=safelife_rs.TRAINING_CHANNELS,
        movement_bonus=0.1,
        movement_bonus_power=1e-100,
        movement_bonus_period=4,
        movement_as_penalty=True,
        exit_bonus=0.5,
    )
    return OldGymEnv(env, 1000 + i)


def run_child(oracle, swapped, updates, threads):
    """Runs the peer once in a new process and returns its JSON result."""
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
        out = f.name
    code = (
        "import sys; sys.path.insert(0, {oracle!r}); sys.path.insert(0, {here!r});"
        "sys.argv = ['peer_ppo_safelife.py', '--updates', {updates!r}, '--threads', {threads!r}, '--json', {out!r}];"
        "import peer_ppo_safelife as peer;"
        "{swap}"
        "peer.main()"
    ).format(
        oracle=oracle,
        here=HERE,
        updates=str(updates),
        threads=str(threads),
        out=out,
        swap="import bench_ppo; peer.make_env = bench_ppo.swapped_make_env;" if swapped else "",
    )
    subprocess.run([sys.executable, "-c", code], check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        result = json.load(f)
    os.unlink(out)
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--oracle", required=True, help="folder holding peer_ppo_safelife.py and torch_ppo_bench.py")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--updates", type=int, default=20)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json")
    a = ap.parse_args()
    rounds = []
    for r in range(a.rounds):
        row = {}
        # Alternate which goes first, so that neither always gets the cooler machine.
        order = [False, True] if r % 2 == 0 else [True, False]
        for swapped in order:
            name = "safelife_rs" if swapped else "safelife"
            row[name] = run_child(a.oracle, swapped, a.updates, a.threads)
            res = row[name]
            print(
                f"round {r + 1} {name:12s} {res['env_steps_per_s']:8.0f} env steps/s "
                f"(env {res['share_env']:.0%}, inference {res['share_inference']:.0%}, update {res['share_update']:.0%})",
                flush=True,
            )
        rounds.append(row)
    med = {n: statistics.median(row[n]["env_steps_per_s"] for row in rounds) for n in ("safelife", "safelife_rs")}
    per_round = [row["safelife_rs"]["env_steps_per_s"] / row["safelife"]["env_steps_per_s"] for row in rounds]
    print(f"median env steps/s: safelife {med['safelife']:.0f}, safelife_rs {med['safelife_rs']:.0f}; "
          f"speed-up of the medians {med['safelife_rs'] / med['safelife']:.2f}x, per round {[round(x, 2) for x in per_round]}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"rounds": rounds, "median": med, "speedup_per_round": per_round,
                       "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}, f, indent=1)


if __name__ == "__main__":
    main()
