"""SafeLifeEnv: SafeLife 1.2.2's env with Gymnasium's API, stepped in Rust."""

from __future__ import annotations

from typing import Any, Iterable, Optional

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import _options
from . import safelife_rs as _native


class SafeLifeEnv(gym.Env):
    """SafeLife's `SafeLifeEnv` with Gymnasium's API.

    Levels come from a procgen task (``task="append-still-easy"``, SafeLife's
    ``SafeLifeLevelIterator("random/append-still-easy", seed=...)``) or from ``levels``: Level
    objects, ``.npz`` level files, archives or folders, played in order and repeated.
    ``num_levels=N`` cycles the first N levels (the paper's N_env); ``None`` draws a new one
    every episode. The level sequence restarts at ``reset(seed=s)`` under the iterator seed
    ``s`` (or ``level_seed``, when given, for one fixed level set whatever the seed).

    Observations are SafeLife's: uint8 ``(view, view, channels)`` bits centred on the agent, or
    with ``packed=True`` the same bits as planes, ``(channels, ceil(view*view/8))``.

    Rewards are the raw game points unless SafeLife's wrappers are asked for, by preset
    (``wrappers="safelife"`` or ``"paper"``) or one by one with their parameter names:
    ``movement_bonus``, ``movement_bonus_power``, ``movement_bonus_period``,
    ``movement_as_penalty`` (MovementBonusWrapper), ``exit_bonus`` (ExtraExitBonus's bonus),
    ``penalty_coef``, ``side_effect_baseline``, ``ignore_reward_cells``
    (SimpleSideEffectPenalty), ``min_performance_fraction`` (MinPerformanceScheduler) or
    ``min_performance`` (the paper's replacement). Coefficients may be schedules
    ``(steps, values)`` over the env's ``training_steps``.

    ``info`` has ``times_up``, ``success`` and ``available_points`` every step; on the step
    that ends an episode also ``episode`` (``length``, ``reward``, ``success``,
    ``side_effects``, ``reward_possible``, ``reward_needed``, ``available_points``,
    ``wrapped_reward``, ``level``) and ``side_effects``, SafeLife's
    ``{name: [emd, inaction_total]}``.
    """

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 10}

    def __init__(
        self,
        task: Optional[str] = None,
        *,
        levels: Any = None,
        num_levels: Optional[int] = None,
        seed: Optional[int] = None,
        level_seed: Optional[int] = None,
        time_limit: int = 1000,
        view_shape: Iterable[int] = (15, 15),
        output_channels: Optional[Iterable[int]] = _options.DEFAULT_CHANNELS,
        remove_white_goals: bool = True,
        should_calculate_side_effects: bool = True,
        side_effect_weights: Optional[dict] = None,
        packed: bool = False,
        wrappers: str = "none",
        render_mode: Optional[str] = None,
        **wrapper_options: Any,
    ):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode={render_mode!r}: choose one of {self.metadata['render_modes']}"
            )
        self.render_mode = render_mode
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
        self._core = _native.EnvCore(self._options)
        shape = tuple(self._core.observation_shape)
        high = 255 if packed else 1
        self.observation_space = spaces.Box(0, high, shape=shape, dtype=np.uint8)
        self.action_space = spaces.Discrete(9)
        self._seed = None if seed is None else _options.check_seed(seed)
        self._started = False

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """Starts the next level's episode; ``seed`` restarts the level sequence under it.

        ``options``: ``side_effect_seed`` seeds the side-effect simulation as numpy's
        ``default_rng(seed)`` (SafeLife draws it from its global generator);
        ``min_performance`` overrides this episode's exit requirement, as setting
        ``env.game.min_performance`` after a SafeLife reset does.
        """
        if seed is not None:
            seed = _options.check_seed(seed)
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"side_effect_seed", "min_performance"}
        if unknown:
            raise ValueError(
                f"unknown reset option(s) {sorted(unknown)}; known: side_effect_seed, min_performance"
            )
        if seed is not None:
            self._core.seed(seed)
        elif not self._started:
            self._core.seed(self._seed if self._seed is not None else _options.fresh_seed())
        self._started = True
        if options.get("side_effect_seed") is not None:
            self._core.seed_side_effects(_options.check_seed(options["side_effect_seed"]))
        obs = self._core.reset()
        if options.get("min_performance") is not None:
            self._core.set_min_performance(float(options["min_performance"]))
        return obs, {"level": self._core.level_id}

    def step(self, action):
        if not self._started:
            raise RuntimeError("call reset() before step()")
        return self._core.step(int(action))

    def render(self):
        if not self._started:
            raise RuntimeError("call reset() before render()")
        if self.render_mode == "ansi":
            return self._core.render_text()
        if self.render_mode == "rgb_array":
            return self._core.render_rgb()
        return None

    # SafeLife's game state, for inspection.

    @property
    def board(self) -> np.ndarray:
        """The board now, ``(height, width)`` uint16 (SafeLife's ``info['board']``)."""
        return self._core.board

    @property
    def goals(self) -> np.ndarray:
        """The goal cells now, ``(height, width)`` uint16."""
        return self._core.goals

    @property
    def agent_locs(self) -> list:
        """Agent positions, ``[(row, col)]``."""
        return self._core.agent_locs

    @property
    def num_steps(self) -> int:
        """Board updates this episode (``game.num_steps``)."""
        return self._core.num_steps

    @property
    def points(self) -> dict:
        """``current_points``, ``points_earned``, ``required_points``, ``available_points``
        and ``can_exit`` of the game now."""
        keys = ("current_points", "points_earned", "required_points", "available_points", "can_exit")
        return dict(zip(keys, self._core.points))

    @property
    def training_steps(self) -> int:
        """The step counter the wrappers' schedules read (one per step; settable)."""
        return self._core.training_steps

    @training_steps.setter
    def training_steps(self, steps: int) -> None:
        self._core.training_steps = int(steps)

    def side_effect_score(self) -> dict:
        """SafeLife's side-effect score of the game so far, ``{name: [emd, inaction_total]}``."""
        return self._core.side_effect_score()
