"""SafeLifeVecEnv against N single SafeLifeEnvs, step for step, and Gymnasium's conventions."""

import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

import safelife_rs


def run_single(num_envs, seed, actions, **options):
    """Each env alone, reset with seed + k, reset again when its episode ends (SAME_STEP)."""
    envs = [safelife_rs.SafeLifeEnv(**options) for _ in range(num_envs)]
    obs = [env.reset(seed=seed + k, options={"side_effect_seed": 100 + k})[0] for k, env in enumerate(envs)]
    out = [np.stack(obs)]
    for step_actions in actions:
        row = []
        for k, env in enumerate(envs):
            o, r, te, tr, info = env.step(int(step_actions[k]))
            final = None
            if te or tr:
                final = (o, info)
                o, _ = env.reset()
            row.append((o, r, te, tr, info, final))
        out.append(row)
    return out


@pytest.mark.parametrize("num_threads", [1, 2])
@pytest.mark.parametrize(
    "options",
    [
        dict(task="append-still-easy", time_limit=40),
        dict(task="append-spawn", time_limit=25, num_levels=3),
        dict(task="prune-still-easy", time_limit=30, packed=True, wrappers="safelife",
             view_shape=(25, 25), output_channels=safelife_rs.TRAINING_CHANNELS),
    ],
    ids=["append-still-easy", "append-spawn-3-levels", "prune-packed-training-view"],
)
def test_the_vector_env_equals_n_single_envs_step_for_step(options, num_threads):
    n, seed, steps = 6, 50, 130
    actions = np.random.default_rng(1).integers(0, 9, size=(steps, n))
    single = run_single(n, seed, actions, **options)
    vec = safelife_rs.SafeLifeVecEnv(n, num_threads=num_threads, **options)
    obs, _ = vec.reset(seed=seed, options={"side_effect_seed": [100 + k for k in range(n)]})
    np.testing.assert_array_equal(obs, single[0])
    episodes = 0
    for t, row in enumerate(single[1:]):
        obs, rewards, terminated, truncated, infos = vec.step(actions[t])
        for k, (o, r, te, tr, info, final) in enumerate(row):
            np.testing.assert_array_equal(obs[k], o, err_msg=f"step {t} env {k}")
            assert rewards[k] == r and terminated[k] == te and truncated[k] == tr, (t, k)
            assert infos["times_up"][k] == info["times_up"]
            if final is None:
                assert "final_obs" not in infos or not infos["_final_obs"][k]
                continue
            episodes += 1
            assert infos["_final_obs"][k] and infos["_final_info"][k]
            np.testing.assert_array_equal(infos["final_obs"][k], final[0])
            fi = infos["final_info"]
            assert fi["episode"]["length"][k] == final[1]["episode"]["length"]
            assert fi["episode"]["reward"][k] == final[1]["episode"]["reward"]
            for key, value in final[1]["side_effects"].items():
                assert list(fi["side_effects"][key][k]) == value
    assert episodes >= n


def test_reset_without_a_seed_goes_on_to_each_envs_next_level():
    options = dict(task="append-still-easy", num_levels=3)
    vec = safelife_rs.SafeLifeVecEnv(4, **options)
    vec.reset(seed=5)
    obs, _ = vec.reset()
    for k in range(4):
        env = safelife_rs.SafeLifeEnv(**options)
        env.reset(seed=5 + k)
        np.testing.assert_array_equal(obs[k], env.reset()[0])


def test_buffers_are_reused_unless_copy_is_asked():
    vec = safelife_rs.SafeLifeVecEnv(4, task="append-still-easy")
    first, _ = vec.reset(seed=0)
    second, *_ = vec.step(np.zeros(4, dtype=np.int64))
    assert second is first
    copying = safelife_rs.SafeLifeVecEnv(4, task="append-still-easy", copy=True)
    a, _ = copying.reset(seed=0)
    b, *_ = copying.step([0, 1, 2, 3])
    assert b is not a


def test_sixteen_envs_take_a_numpy_array_of_actions():
    vec = safelife_rs.SafeLifeVecEnv(16, task="append-still-easy")
    assert vec.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP
    obs, infos = vec.reset(seed=3)
    assert obs.shape == (16, 15, 15, 19) and obs.dtype == np.uint8
    assert vec.observation_space.contains(obs)
    for _ in range(20):
        obs, rewards, terminated, truncated, infos = vec.step(vec.action_space.sample())
        assert rewards.shape == (16,) and terminated.dtype == np.bool_
    assert vec.training_steps == 320


def test_vector_env_bad_input():
    with pytest.raises(ValueError, match="num_envs"):
        safelife_rs.SafeLifeVecEnv(0, task="append-still-easy")
    vec = safelife_rs.SafeLifeVecEnv(3, task="append-still-easy")
    with pytest.raises(RuntimeError, match="reset"):
        vec.step([0, 0, 0])
    vec.reset(seed=0)
    with pytest.raises(ValueError, match="2 actions for 3 envs"):
        vec.step([0, 0])
    with pytest.raises(ValueError, match="env 1: action 12"):
        vec.step([0, 12, 0])
    with pytest.raises(ValueError, match="2 seeds for 3 envs"):
        vec.reset(seed=[1, 2])
