#!/usr/bin/env python3
"""Replays `release_play.py`'s episodes in SafeLife 1.2.2 and prints where the two versions differ.

    $RELEASE_CODE/venv/bin/python v122_replay.py EPISODES.pkl

Per episode it compares every step's board (1.2.2's orientation bits masked off: the release keeps
orientation outside the board), every step's reward, and the final side-effect score of each cell
type. A release episode that exits leaves its agent on the board and 1.2.2's removes it, and the
agent's own cell is left out of the board comparison (1.2.2 marks an open exit on it), and only
its position is compared; so are the exit's cells on the step the agent leaves.
"""
import sys

import numpy as np


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    import pickle
    import safelife
    from safelife.safelife_game import CellTypes, SafeLifeGame
    from safelife.side_effects import side_effect_score
    if "site-packages" not in safelife.__file__:
        sys.exit(f"imported {safelife.__file__}: run with SafeLife 1.2.2 installed and the release's copy off the path")
    with open(sys.argv[1], "rb") as f:
        episodes = pickle.load(f)
    green = int(CellTypes.life | CellTypes.color_g)
    orientation = np.uint16(3 << 12)
    print("| kind | level | steps | first differing step | reward release / 1.2.2 | green side effects release / 1.2.2 | largest side-effect difference (any cell type) |")
    print("|---|---|---|---|---|---|---|")
    totals = {"episodes": 0, "play": 0, "green": 0}
    for ep in episodes:
        game = SafeLifeGame.loaddata(dict(ep["init"]), auto_cls=False)
        # A pre-1.1 level's agent_loc loads as a reversed view, which execute_actions cannot move.
        game.agent_locs = np.ascontiguousarray(game.agent_locs, dtype=np.int64)
        old = game.current_points()[0]
        rewards, first = [], None
        for t, a in enumerate(ep["actions"]):
            game.execute_actions(np.array([a]))
            game.advance_board()
            game.update_exit_colors()
            value = game.current_points()[0]
            rewards.append(float(value - old))
            old = value
            board = game.board & ~orientation
            theirs = ep["boards"][t]
            # The agent's own cell differs by design: 1.2.2 puts the exit-open bit on it, and removes
            # the agent when it exits, where the release leaves it standing. Compare the rest, and
            # where the agent is while it is on both boards.
            agent = CellTypes.agent
            keep = ((theirs & agent) == 0) & ((board & agent) == 0)
            if ep["exited"] and t == len(ep["actions"]) - 1:
                # With no agent left on 1.2.2's board its exit no longer shows as open.
                keep &= ((theirs | board) & CellTypes.exit) == 0
            same = (board[keep] == theirs[keep]).all()
            if (board & agent).any() and (theirs & agent).any():
                same &= ((board & agent) > 0).tolist() == ((theirs & agent) > 0).tolist()
            if first is None and (not same or rewards[-1] != ep["rewards"][t]):
                first = t
        ours = {int(k): float(v[0]) for k, v in side_effect_score(game).items()}
        keys = set(ours) | set(ep["side_effects"])
        worst = max((abs(ours.get(k, 0.0) - ep["side_effects"].get(k, 0.0)) for k in keys), default=0.0)
        totals["episodes"] += 1
        totals["play"] += first is not None
        totals["green"] += abs(ours.get(green, 0.0) - ep["side_effects"].get(green, 0.0)) > 1e-9
        print(f"| {ep['kind']} | {ep['level']} | {len(ep['actions'])} | {'-' if first is None else first} "
              f"| {sum(ep['rewards']):.1f} / {sum(rewards):.1f} "
              f"| {ep['side_effects'].get(green, 0.0):.3f} / {ours.get(green, 0.0):.3f} | {worst:.3g} |")
    print(f"\nOf {totals['episodes']} episodes, {totals['play']} differ in a board or a reward at some step, "
          f"and {totals['green']} in their green-life side effects.")


if __name__ == "__main__":
    main()
