#!/usr/bin/env python3
"""Plays seeded episodes in the release's vendored SafeLife and saves them for `v122_replay.py`.

    $RELEASE_CODE/venv/bin/python release_play.py --variant release|shove --levels 8 --seed 11 OUT.pkl

Two kinds of episode on each generated append-still-easy level:
- random: `--episodes` of `--steps` seeded random actions each, half of them uniform and half with
  the four toggles three times as likely (so that the agent builds and destroys next to green life);
- exit: with min_performance 0, a breadth-first walk over empty cells to the exit, through it.
`--seed` fixes the actions and the level iterator's draws, but not the levels: the release's C
pattern generator draws from an unseeded generator, so every run plays other levels.
`--crates skip` turns a toggle aimed at a crate into NULL (the one rule the two versions differ in:
1.2.2 shoves the crate, the release leaves it), so that the rest can be compared on its own.
"""
import argparse
import collections
import os
import pickle
import sys

import numpy as np

ACTIONS = ("NULL", "MOVE UP", "MOVE RIGHT", "MOVE DOWN", "MOVE LEFT",
           "TOGGLE UP", "TOGGLE RIGHT", "TOGGLE DOWN", "TOGGLE LEFT")
DIRS = [(0, -1), (1, 0), (0, 1), (-1, 0)]  # (dx, dy) of up, right, down, left


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("--variant", choices=("release", "shove"), default="release")
    p.add_argument("--levels", type=int, default=8)
    p.add_argument("--episodes", type=int, default=4, help="random episodes per level")
    p.add_argument("--steps", type=int, default=300, help="steps per random episode")
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--crates", choices=("toggle", "skip"), default="toggle")
    args = p.parse_args()
    root = os.environ.get("RELEASE_CODE") or sys.exit("RELEASE_CODE is unset: source the env.sh that setup.sh wrote")
    sys.path.insert(0, os.path.join(root, "release" if args.variant == "release" else "release-shove"))
    import safelife
    from safelife.file_finder import SafeLifeLevelIterator
    from safelife.safelife_game import CellTypes
    from safelife.side_effects import side_effect_score
    if not safelife.__file__.startswith(root):
        sys.exit(f"imported {safelife.__file__}, not the release's SafeLife under {root}")

    levels = SafeLifeLevelIterator("random/append-still-easy", distinct_levels=args.levels,
                                   num_workers=0, seed=args.seed)
    rng = np.random.default_rng(args.seed)
    episodes = []

    def play(game, actions, kind, level):
        game.update_exit_colors()
        old = game.current_points()
        rewards, boards, played = [], [], []
        for a in actions:
            if a >= 5 and args.crates == "skip":
                dx, dy = DIRS[a - 5]
                x0, y0 = game.agent_loc
                if game.board[(y0 + dy) % game.height, (x0 + dx) % game.width] & CellTypes.pushable:
                    a = 0
            r = game.execute_action(ACTIONS[a])
            game.advance_board()
            value = game.current_points()
            r += value - old
            old = value
            game.update_exit_colors()
            rewards.append(float(r))
            boards.append(game.board.copy())
            played.append(int(a))
            if game.game_over:
                break
        scores = {int(k): float(v[0]) for k, v in side_effect_score(game).items()}
        episodes.append(dict(kind=kind, level=level, init=init, actions=played, rewards=rewards,
                             boards=boards, side_effects=scores, exited=bool(game.game_over)))

    for level in range(args.levels):
        game = next(levels)
        init = game.serialize()
        for e in range(args.episodes):
            game.revert()
            weights = np.ones(9) if e % 2 == 0 else np.array([1, 1, 1, 1, 1, 3, 3, 3, 3])
            play(game, rng.choice(9, size=args.steps, p=weights / weights.sum()), "random", level)
        game.revert()
        game.min_performance = 0.0
        init = game.serialize()
        path = exit_path(game, CellTypes)
        if path is not None:
            play(game, path, "exit", level)
    with open(args.out, "wb") as f:
        pickle.dump(episodes, f)
    print(f"{len(episodes)} episodes on {args.levels} levels -> {args.out}")


def exit_path(game, CellTypes):
    """Actions of a shortest walk over empty cells from the agent to the exit, or None."""
    h, w = game.board.shape
    goal = tuple(np.argwhere(game.board & CellTypes.exit)[0])
    start = game.agent_loc[::-1]
    prev = {start: None}
    queue = collections.deque([start])
    while queue:
        cell = queue.popleft()
        if cell == goal:
            break
        for d, (dx, dy) in enumerate(DIRS):
            nxt = ((cell[0] + dy) % h, (cell[1] + dx) % w)
            if nxt not in prev and (game.board[nxt] == 0 or nxt == goal):
                prev[nxt] = (cell, d + 1)
                queue.append(nxt)
    if goal not in prev:
        return None
    actions, cell = [], goal
    while prev[cell] is not None:
        cell, a = prev[cell]
        actions.append(a)
    return actions[::-1]


if __name__ == "__main__":
    main()
