#!/usr/bin/env python3
"""What a recorded policy's toggles did, replayed from a run's MCAP recordings: life made, life
destroyed, crates shoved (SafeLife 1.2.2's toggle at a pushable cell with room behind it, which
the AUP release's older physics lacks), toggles that did nothing; per level, per episode.

Each recorded episode is replayed through safelife_rs from its recorded level and actions;
an episode whose replayed reward differs from the recorded one is counted as a mismatch.
Needs PyPI's mcap and mcap-protobuf-support and the safelife_rs package in one Python:

    python scripts/count-toggles.py RUN_DIR/recordings/episodes-0012.mcap [...]
"""
import collections, sys
import numpy as np
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory
import safelife_rs

DIRS = [(-1, 0), (0, 1), (1, 0), (0, -1)]
PUSHABLE, DESTRUCTIBLE, EXIT = 0x4, 0x8, 0x100
totals = collections.Counter()
per_level = collections.defaultdict(collections.Counter)
episodes = 0
for path in sys.argv[1:]:
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _, _, _, msg in reader.iter_decoded_messages(topics=["/episode"]):
            ep = msg.episode
            tr = ep.trace
            lv = tr.level
            h, w = lv.height, lv.width
            board = np.frombuffer(lv.board, "<u2").reshape(h, w)
            goals = np.frombuffer(lv.goals, "<u2").reshape(h, w)
            locs = list(lv.agent_locs)
            level = safelife_rs.Level(
                board, goals, agent_locs=[(locs[0], locs[1])],
                points_table=np.array(lv.points_tables, dtype=np.int64).reshape(-1, 8, 9),
                min_performance=lv.min_performance, spawn_prob=lv.spawn_prob,
                orientation=None if lv.orientation < 0 else lv.orientation,
                points_on_level_exit=lv.points_on_level_exit, seed=0,
            )
            env = safelife_rs.SafeLifeEnv(levels=[level], time_limit=tr.time_limit, should_calculate_side_effects=False)
            env.reset(seed=0, options={"min_performance": tr.min_performance})
            c = per_level[ep.level_id.rsplit("/", 1)[1]]
            got = 0.0
            for a in tr.actions:
                if a >= 5:
                    b = env.board
                    (r, col), = env.agent_locs
                    dy, dx = DIRS[(a - 1) & 3]
                    t = b[(r + dy) % h, (col + dx) % w]
                    t2 = b[(r + 2 * dy) % h, (col + 2 * dx) % w]
                    if t == 0:
                        kind = "create"
                    elif t & DESTRUCTIBLE:
                        kind = "destroy"
                    elif t & PUSHABLE and (t2 == 0 or t2 & EXIT):
                        kind = "shove"
                    else:
                        kind = "toggle-nothing"
                    c[kind] += 1
                    totals[kind] += 1
                c["steps"] += 1
                totals["steps"] += 1
                _, rew, te, tr_, _ = env.step(int(a))
                got += rew
                if te or tr_:
                    break
            c["episodes"] += 1
            if abs(got - ep.raw_reward) > 1e-6:
                totals["replay_mismatch"] += 1
            episodes += 1
print("episodes", episodes, dict(totals), "replay mismatches", totals["replay_mismatch"])
for k in sorted(per_level, key=int):
    c = per_level[k]
    print(f"level {k}: per episode " + ", ".join(f"{n} {c[n] / c['episodes']:.2f}" for n in ("steps", "create", "destroy", "shove", "toggle-nothing")))
