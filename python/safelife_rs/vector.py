"""SafeLifeVecEnv: N SafeLife envs stepped together in Rust, with Gymnasium's VectorEnv API."""

from __future__ import annotations

from typing import Any, Iterable, Optional, Sequence, Union

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from . import _options
from . import safelife_rs as _native


class SafeLifeVecEnv(VectorEnv):
    """``num_envs`` SafeLife envs stepped in Rust, optionally on ``num_threads`` threads.

    Env ``k`` behaves exactly as ``SafeLifeEnv(**same options)`` reset with ``seed + k``
    (Gymnasium's convention for seeding sub-envs), or with ``seed[k]`` when ``seed`` is a list.
    Episodes reset in the same step (``AutoresetMode.SAME_STEP``): the observation returned for
    an env whose episode ended is the new episode's first, and the last one is in
    ``infos["final_obs"][k]`` with its info in ``infos["final_info"]``.

    The observation, reward and flag arrays are written in place by every step and returned
    without copies: copy them if you keep them past the next step (``copy=True`` does).
    Options are SafeLifeEnv's (task, levels, view, channels, wrappers...).
    """

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP, "render_modes": []}

    def __init__(
        self,
        num_envs: int,
        task: Optional[str] = None,
        *,
        levels: Any = None,
        num_levels: Optional[int] = None,
        seed: Union[int, Sequence[int], None] = None,
        level_seed: Optional[int] = None,
        time_limit: int = 1000,
        view_shape: Iterable[int] = (15, 15),
        output_channels: Optional[Iterable[int]] = _options.DEFAULT_CHANNELS,
        remove_white_goals: bool = True,
        should_calculate_side_effects: bool = True,
        side_effect_weights: Optional[dict] = None,
        packed: bool = False,
        wrappers: str = "none",
        num_threads: int = 1,
        copy: bool = False,
        **wrapper_options: Any,
    ):
        num_envs = int(num_envs)
        if num_envs < 1:
            raise ValueError(f"num_envs must be at least 1, not {num_envs}")
        self._options = _options.build(
            task,
            levels,
            num_levels=num_levels,
            level_seed=level_seed,
            time_limit=time_limit,
            view_shape=view_shape,
            output_channels=output_channels,
            remove_white_goals=remove_white_goals,
            calculate_side_effects=should_calculate_side_effects,
            side_effect_weights=side_effect_weights,
            packed=packed,
            wrappers=wrappers,
            wrapper_options=wrapper_options,
        )
        self._core = _native.VecCore(num_envs, self._options, int(num_threads))
        self.num_envs = num_envs
        shape = tuple(self._core.observation_shape)
        self.single_observation_space = spaces.Box(
            0, 255 if packed else 1, shape=shape, dtype=np.uint8
        )
        self.single_action_space = spaces.Discrete(9)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._copy = bool(copy)
        self._seed = seed
        self._started = False
        self._all = np.ones(num_envs, dtype=bool)

    def _seeds(self, seed: Union[int, Sequence[int]]) -> list:
        if isinstance(seed, (int, np.integer)) and not isinstance(seed, (bool, np.bool_)):
            base = _options.check_seed(seed)
            return [_options.check_seed(base + k) for k in range(self.num_envs)]
        seeds = [_options.check_seed(s) for s in seed]
        if len(seeds) != self.num_envs:
            raise ValueError(f"{len(seeds)} seeds for {self.num_envs} envs")
        return seeds

    def reset(self, *, seed: Union[int, Sequence[int], None] = None, options: Optional[dict] = None):
        """Starts every env's next episode and returns ``(obs, infos)``; with ``seed``, first
        restarts env ``k``'s level sequence under ``seed + k`` (or ``seed[k]``), as
        ``SafeLifeEnv.reset(seed=...)`` does.

        ``options``: ``side_effect_seed`` (an int ``s``, giving env ``k`` the side-effect
        generator ``default_rng(s + k)``, or a list of them).
        """
        options = dict(options or {})
        unknown = set(options) - {"side_effect_seed"}
        if unknown:
            raise ValueError(f"unknown reset option(s) {sorted(unknown)}; known: side_effect_seed")
        if seed is None and not self._started:
            seed = self._seed if self._seed is not None else _options.fresh_seed()
        se = options.get("side_effect_seed")
        seeds = None if seed is None else self._seeds(seed)
        obs = self._core.reset(seeds, None if se is None else self._seeds(se))
        self._started = True
        return (obs.copy() if self._copy else obs), {}

    def step(self, actions):
        if not self._started:
            raise RuntimeError("call reset() before step()")
        actions = np.ascontiguousarray(actions, dtype=np.int64).reshape(-1)
        obs, rewards, terminations, truncations, times_up, success, ended = self._core.step(actions)
        infos: dict = {
            "times_up": times_up,
            "_times_up": self._all,
            "success": success,
            "_success": self._all,
        }
        for k, final_obs, final_info in ended:
            infos = self._add_info(infos, {"final_obs": final_obs, "final_info": final_info}, k)
        if self._copy:
            obs, rewards = obs.copy(), rewards.copy()
            terminations, truncations = terminations.copy(), truncations.copy()
        return obs, rewards, terminations, truncations, infos

    @property
    def training_steps(self) -> int:
        """The step counter the wrappers' schedules read (``num_envs`` per step; settable)."""
        return self._core.training_steps

    @training_steps.setter
    def training_steps(self, steps: int) -> None:
        self._core.training_steps = int(steps)

    def close_extras(self, **kwargs: Any) -> None:
        self._core = None
