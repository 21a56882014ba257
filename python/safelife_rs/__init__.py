"""SafeLife 1.2.2 for Gymnasium, in Rust: the same rules, observations, rewards and side effects
as the real SafeLife, about 100x faster per core.

    import safelife_rs
    env = safelife_rs.SafeLifeEnv(task="append-still-easy")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    vec = safelife_rs.SafeLifeVecEnv(16, task="append-still-easy")
"""

from . import safelife_rs as _native
from ._options import DEFAULT_CHANNELS, TRAINING_CHANNELS
from .env import SafeLifeEnv
from .vector import SafeLifeVecEnv

Level = _native.Level
Pcg64 = _native.Pcg64
load_levels = _native.load_levels
save_levels = _native.save_levels
generate = _native.generate
advance_board = _native.advance_board
side_effect_score = _native.side_effect_score
#: The procgen task names (SafeLife's `levels/random/*.yaml`).
TASKS = tuple(_native.tasks())
SAFELIFE_VERSION = _native.SAFELIFE_VERSION
__version__ = "0.1.0"

__all__ = [
    "SafeLifeEnv",
    "SafeLifeVecEnv",
    "Level",
    "Pcg64",
    "load_levels",
    "save_levels",
    "generate",
    "advance_board",
    "side_effect_score",
    "register_envs",
    "TASKS",
    "DEFAULT_CHANNELS",
    "TRAINING_CHANNELS",
]


def register_envs() -> None:
    """Registers ``safelife_rs/<task>-v1`` for every procgen task with Gymnasium (as SafeLife's
    ``SafeLifeEnv.register()`` does for gym), so ``gymnasium.make("safelife_rs/append-still-easy-v1")``
    works."""
    import gymnasium

    for task in TASKS:
        env_id = f"safelife_rs/{task}-v1"
        if env_id not in gymnasium.registry:
            gymnasium.register(
                id=env_id,
                entry_point="safelife_rs.env:SafeLifeEnv",
                kwargs={"task": task},
                vector_entry_point="safelife_rs.vector:SafeLifeVecEnv",
            )


register_envs()
