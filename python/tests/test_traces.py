"""Every golden trace recorded from the real SafeLife 1.2.2, replayed through the Python API.

Episodes (procgen and hand-made levels) are played through SafeLifeEnv from the recorded
level, seeds and actions, and must give the recorded boards, observations, rewards, done
flags, info and side effects. Physics traces go through advance_board, and the PCG64
reference through Pcg64. AUP_TRACES_DIR points at another folder of traces of this format
(other seeds); by default the repository's public set is used.
"""

import gzip
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

import safelife_rs

REPO = Path(__file__).resolve().parents[2]
TRACES = Path(os.environ.get("AUP_TRACES_DIR", REPO / "safelife" / "tests" / "data" / "traces"))
FILES = sorted(TRACES.glob("*.json.gz"))


def load(path):
    with gzip.open(path, "rt") as f:
        return json.load(f)


def kinds():
    return {p: load(p)["kind"] for p in FILES}


KINDS = kinds()


def test_the_trace_set_is_there():
    assert FILES, f"no traces under {TRACES}"
    assert {"episode", "physics", "rng_reference"} <= set(KINDS.values())


def cells(values, shape):
    return np.asarray(values, dtype=np.uint16).reshape(shape)


def level_of(trace):
    ini = trace["initial"]
    shape = tuple(ini["board_shape"])
    info = trace["level"]
    entropy = int(info["seed_entropy"])
    key = tuple(int(k) for k in info["seed_spawn_key"])
    return safelife_rs.Level(
        cells(ini["init_board_raw"], shape),
        cells(ini["goals"], shape),
        agent_locs=[tuple(l) for l in ini["agent_locs"]],
        points_table=np.asarray(ini["points_table"], dtype=np.int64),
        min_performance=ini["min_performance"],
        spawn_prob=ini["spawn_prob"],
        orientation=ini["orientation"][0] if ini["orientation"] else None,
        agent_names=ini.get("agent_names"),
        points_on_level_exit=ini.get("points_on_level_exit", 1.0),
        seed=(entropy, key),
    )


def close(a, b):
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-9)


def same_side_effects(found, expected):
    assert set(found) == set(expected), (sorted(found), sorted(expected))
    for key, (emd, mass) in expected.items():
        assert close(found[key][0], emd), (key, found[key], emd)
        assert close(found[key][1], mass), (key, found[key], mass)


def replay(trace):
    cfg = trace["env_config"]
    weights = cfg.get("side_effect_weights")
    env = safelife_rs.SafeLifeEnv(
        levels=[level_of(trace)],
        time_limit=cfg["time_limit"],
        view_shape=tuple(cfg["view_shape"]),
        output_channels=cfg["output_channels"],
        remove_white_goals=cfg.get("remove_white_goals", True),
        should_calculate_side_effects=cfg.get("should_calculate_side_effects", True),
        side_effect_weights=weights,
    )
    options = {"side_effect_seed": int(trace["generator"]["side_effect_global_rng_seed"])}
    if "min_performance" in trace["overrides"]:
        options["min_performance"] = trace["overrides"]["min_performance"]
    obs, _ = env.reset(seed=0, options=options)
    ini = trace["initial"]
    shape = tuple(ini["board_shape"])
    np.testing.assert_array_equal(env.board, cells(ini["board"], shape))
    assert env.agent_locs == [tuple(l) for l in ini["agent_locs"]]
    np.testing.assert_array_equal(obs, np.asarray(ini["obs"]["data"], np.uint8).reshape(ini["obs"]["shape"]))
    ended = None
    for step in trace["steps"]:
        t = step["t"]
        obs, reward, terminated, truncated, info = env.step(step["action"])
        assert reward == step["reward"], f"step {t}: reward {reward} != {step['reward']}"
        assert (terminated or truncated) == step["done"], f"step {t}: done"
        assert info["times_up"] == step["info"]["times_up"], f"step {t}: times_up"
        if step["done"]:
            active = step["agent_is_active"]
            active = active[0] if isinstance(active, list) else active
            assert truncated == (step["info"]["times_up"] and active), f"step {t}: truncated"
            assert terminated == (not active), f"step {t}: terminated"
        np.testing.assert_array_equal(env.board, cells(step["board"], shape), err_msg=f"step {t}")
        assert env.agent_locs == [tuple(l) for l in step["agent_locs"]], f"step {t}"
        assert env.num_steps == step["num_steps"]
        if "obs" in step and step["obs"] is not None:
            expected = np.asarray(step["obs"]["data"], np.uint8).reshape(step["obs"]["shape"])
            np.testing.assert_array_equal(obs, expected, err_msg=f"step {t}: observation")
        if step["done"] and ended is None:
            ended = info
    final = trace["final"]
    assert ended is not None, "the episode never ended"
    episode = final["episode"]
    assert ended["episode"]["length"] == episode["length"]
    assert ended["episode"]["reward"] == episode["reward"]
    assert ended["episode"]["success"] == episode["success"] == final["success"]
    if final.get("side_effects") is not None:
        same_side_effects(ended["side_effects"], final["side_effects"])
        same_side_effects(ended["episode"]["side_effects"], final["side_effects"])


@pytest.mark.parametrize("path", [p for p, k in KINDS.items() if k == "episode"], ids=lambda p: p.name)
def test_episode_trace_replays_exactly(path):
    replay(load(path))


@pytest.mark.parametrize("path", [p for p, k in KINDS.items() if k == "physics"], ids=lambda p: p.name)
def test_physics_trace_replays_exactly(path):
    trace = load(path)
    initial = trace["rng"]["physics_initial"]
    rng = safelife_rs.Pcg64.from_state(int(initial["state"]), int(initial["inc"]))
    seed = trace["generator"].get("physics_rng_seed")
    if seed is not None:
        assert safelife_rs.Pcg64(int(seed)).state == rng.state
    shape = tuple(trace["board_shape"])
    board = cells(trace["boards"][0], shape)
    for k, expected in enumerate(trace["boards"][1:], start=1):
        board = safelife_rs.advance_board(board, trace["spawn_prob"], rng=rng)
        np.testing.assert_array_equal(board, cells(expected, shape), err_msg=f"update {k}")


@pytest.mark.parametrize("path", [p for p, k in KINDS.items() if k == "rng_reference"], ids=lambda p: p.name)
def test_pcg64_reference(path):
    for case in load(path)["cases"]:
        rng = safelife_rs.Pcg64(int(case["seed"]))
        assert rng.state == (int(case["initial"]["state"]), int(case["initial"]["inc"]))
        assert [rng.next_uint64() for _ in case["next_uint64"]] == [int(v) for v in case["next_uint64"]]
        rng = safelife_rs.Pcg64(int(case["seed"]))
        assert [rng.random() for _ in case["next_double"]] == case["next_double"]


def test_a_tampered_trace_fails():
    path = next(p for p, k in KINDS.items() if k == "episode" and "scripted" in p.name)
    trace = load(path)
    trace["steps"][10]["reward"] += 1.0
    with pytest.raises(AssertionError, match="step 11"):
        replay(trace)
