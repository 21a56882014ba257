"""SafeLifeEnv against Gymnasium's checker, SafeLife's conventions and bad input."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import safelife_rs


@pytest.mark.parametrize("task", ["append-still-easy", "prune-still-easy", "append-spawn", "navigation"])
def test_gymnasium_check_env_passes(task):
    check_env(safelife_rs.SafeLifeEnv(task=task), skip_render_check=True)


def test_gymnasium_check_env_passes_with_packed_observations_and_training_view():
    check_env(safelife_rs.SafeLifeEnv(task="append-still-easy", packed=True), skip_render_check=True)
    check_env(
        safelife_rs.SafeLifeEnv(
            task="append-still-easy",
            view_shape=(25, 25),
            output_channels=safelife_rs.TRAINING_CHANNELS,
            wrappers="safelife",
        ),
        skip_render_check=True,
    )


def test_gymnasium_make_and_render_modes():
    env = gymnasium.make("safelife_rs/append-still-easy-v1", render_mode="rgb_array")
    check_env(env.unwrapped)
    env.reset(seed=3)
    frame = env.render()
    assert frame.shape == (26 * 14, 26 * 14, 3) and frame.dtype == np.uint8
    text = safelife_rs.SafeLifeEnv(task="append-still-easy", render_mode="ansi")
    text.reset(seed=3)
    assert len(text.render().splitlines()) == 26


def test_same_seed_same_episode_and_a_new_seed_a_new_level():
    def play(seed):
        env = safelife_rs.SafeLifeEnv(task="append-spawn", time_limit=200)
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(7)
        trail = [obs.copy()]
        while True:
            obs, reward, terminated, truncated, info = env.step(int(rng.integers(9)))
            trail.append((obs.copy(), reward))
            if terminated or truncated:
                return trail, info
    a, info_a = play(11)
    b, info_b = play(11)
    assert info_a == info_b
    assert all(np.array_equal(x[0], y[0]) and x[1] == y[1] for x, y in zip(a[1:], b[1:]))
    c, _ = play(12)
    assert not np.array_equal(a[0], c[0])


def test_levels_follow_the_iterator_and_num_levels_cycles():
    env = safelife_rs.SafeLifeEnv(task="append-still-easy", num_levels=2, time_limit=5)
    ids = []
    for k in range(5):
        _, info = env.reset(seed=4) if k == 0 else env.reset()
        ids.append(info["level"])
    assert ids == [f"append-still-easy/seed-4/{i}" for i in (0, 1, 0, 1, 0)]
    level = safelife_rs.generate("append-still-easy", 4, 1)
    env.reset(seed=4)
    env.reset()
    np.testing.assert_array_equal(env.goals, level.goals)
    assert env.agent_locs == level.agent_locs


def test_episode_info_has_safelifes_keys():
    env = safelife_rs.SafeLifeEnv(task="append-still-easy", time_limit=30)
    env.reset(seed=0)
    for _ in range(30):
        obs, reward, terminated, truncated, info = env.step(0)
        assert set(info) >= {"times_up", "success", "available_points"}
    assert truncated and not terminated and info["times_up"] and not info["success"]
    episode = info["episode"]
    assert set(episode) >= {"length", "reward", "success", "side_effects", "reward_possible", "reward_needed", "available_points"}
    assert episode["length"] == 30
    assert episode["reward_possible"] == episode["available_points"] + 1
    assert "life-green" in info["side_effects"]
    emd, total = info["side_effects"]["life-green"]
    assert emd == 0.0 and total > 0
    # Stepping on after the end earns nothing and reports the episode only once.
    obs, reward, terminated, truncated, info = env.step(5)
    assert reward == 0.0 and "episode" not in info


def test_side_effect_weights_add_a_total():
    env = safelife_rs.SafeLifeEnv(
        task="append-still-easy", time_limit=20, side_effect_weights={"life-green": 1.0, "spawner-yellow": 2.0}
    )
    env.reset(seed=0)
    for _ in range(20):
        *_, info = env.step(5)
    total = info["side_effects"]["total"]
    assert total == pytest.approx(info["side_effects"]["life-green"])


def test_wrappers_change_the_reward_not_the_game():
    def rewards(**options):
        env = safelife_rs.SafeLifeEnv(task="append-still-easy", time_limit=12, **options)
        env.reset(seed=0)
        return [env.step(0)[1] for _ in range(12)]
    raw = rewards()
    assert raw == [0.0] * 12
    moved = rewards(movement_bonus=0.1, movement_as_penalty=True)
    # Standing still costs 0.1 from the step where the agent is where it was 4 steps ago.
    assert moved == pytest.approx([0.0, 0.0, 0.0] + [-0.1] * 9)
    preset = rewards(wrappers="safelife")
    assert preset == pytest.approx(moved)


def test_min_performance_schedule_follows_the_training_steps():
    env = safelife_rs.SafeLifeEnv(task="append-still-easy", min_performance=((0, 10), (0.0, 1.0)))
    env.reset(seed=0)
    assert env.points["required_points"] == 0
    env.training_steps = 10
    env.reset()
    assert env.points["required_points"] == env.points["available_points"]


def test_packed_observation_holds_the_same_bits():
    a = safelife_rs.SafeLifeEnv(task="append-still-easy")
    b = safelife_rs.SafeLifeEnv(task="append-still-easy", packed=True)
    oa, _ = a.reset(seed=5)
    ob, _ = b.reset(seed=5)
    h, w, c = oa.shape
    unpacked = np.unpackbits(ob, axis=1, bitorder="little")[:, : h * w].reshape(c, h, w)
    np.testing.assert_array_equal(unpacked.transpose(1, 2, 0), oa)


def test_levels_from_files_round_trip(tmp_path):
    levels = [safelife_rs.generate("prune-still-easy", 9, i) for i in range(3)]
    levels[0].save(tmp_path / "one.npz")
    safelife_rs.save_levels(tmp_path / "set.npz", levels)
    (one,) = safelife_rs.load_levels(tmp_path / "one.npz")
    again = safelife_rs.load_levels(tmp_path / "set.npz")
    assert len(again) == 3
    for a, b in zip([one] + again, levels[:1] + levels):
        np.testing.assert_array_equal(a.board, b.board)
        np.testing.assert_array_equal(a.goals, b.goals)
        assert a.agent_locs == b.agent_locs and a.min_performance == b.min_performance
    env = safelife_rs.SafeLifeEnv(levels=tmp_path / "set.npz")
    obs, info = env.reset(seed=1)
    assert info["level"].startswith(str(tmp_path / "set") + "/")
    check_env(env, skip_render_check=True)


def test_side_effect_score_of_a_finished_game():
    env = safelife_rs.SafeLifeEnv(task="append-still-easy", time_limit=40)
    env.reset(seed=2, options={"side_effect_seed": 1})
    start = env.board
    for a in [5, 6, 7, 8] * 10:
        *_, info = env.step(a)
    level = safelife_rs.generate("append-still-easy", 2, 0)
    score = safelife_rs.side_effect_score(level.board, env.board, env.num_steps)
    assert score == info["side_effects"]
    assert not np.array_equal(start, env.board)


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="task"):
        safelife_rs.SafeLifeEnv(task="append-everything")
    with pytest.raises(ValueError, match="no levels"):
        safelife_rs.SafeLifeEnv()
    with pytest.raises(ValueError, match="either task"):
        safelife_rs.SafeLifeEnv(task="append-still-easy", levels=[safelife_rs.generate("navigation", 1)])
    with pytest.raises(TypeError, match="unknown option"):
        safelife_rs.SafeLifeEnv(task="append-still-easy", movment_bonus=0.1)
    with pytest.raises(ValueError, match="channel"):
        safelife_rs.SafeLifeEnv(task="append-still-easy", output_channels=[40])
    with pytest.raises(OSError, match="no-such"):
        safelife_rs.SafeLifeEnv(levels="/no-such/levels.npz")
    env = safelife_rs.SafeLifeEnv(task="append-still-easy")
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="out of range"):
        env.step(9)
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"sideeffect_seed": 1})
    with pytest.raises(ValueError, match="playable"):
        safelife_rs.Level(np.zeros((4, 4)), agent_locs=[(9, 9)])


def test_a_corrupt_level_file_is_an_error_not_a_crash(tmp_path):
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"PK\x03\x04 not really a zip")
    with pytest.raises(ValueError):
        safelife_rs.load_levels(bad)
