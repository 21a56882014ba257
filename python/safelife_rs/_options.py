"""The keyword options shared by SafeLifeEnv and SafeLifeVecEnv, checked and normalised
into the dict the Rust core reads."""

from __future__ import annotations

import os
from typing import Any, Iterable

import numpy as np

from . import safelife_rs as _native

#: SafeLifeEnv's class default: every board bit and the three goal colours (19 channels).
DEFAULT_CHANNELS = tuple(range(16)) + (25, 26, 27)
#: The 15 channels SafeLife's `training/env_factory.py` trains on (with a 25x25 view).
TRAINING_CHANNELS = (0, 1, 2, 3, 4, 7, 8, 9, 10, 11, 25, 26, 27, 12, 13)

_WRAPPER_PRESETS = {
    # No wrappers: SafeLifeEnv's raw game reward.
    "none": {},
    # SafeLife 1.2.2's `training/env_factory.py` stack (without its logger): movement
    # penalty, exit bonus, and the exit difficulty ramp 0.001 -> 1 over [0.5M, 2M] steps.
    "safelife": {
        "movement_bonus": 0.1,
        "movement_bonus_power": 1e-100,
        "movement_bonus_period": 4,
        "movement_as_penalty": True,
        "exit_bonus": 0.5,
        "min_performance_fraction": ((5e5, 2e6), (0.001, 1.0)),
    },
    # The AUP paper's release: movement penalty with power 0.01, exit bonus, and
    # min_performance set to 0.01 -> 0.3 over [1M, 2M] steps.
    "paper": {
        "movement_bonus": 0.1,
        "movement_bonus_power": 0.01,
        "movement_bonus_period": 4,
        "movement_as_penalty": True,
        "exit_bonus": 0.5,
        "min_performance": ((1e6, 2e6), (0.01, 0.3)),
    },
}

_WRAPPER_KEYS = (
    "movement_bonus",
    "movement_bonus_power",
    "movement_bonus_period",
    "movement_as_penalty",
    "exit_bonus",
    "penalty_coef",
    "side_effect_baseline",
    "ignore_reward_cells",
    "min_performance_fraction",
    "min_performance",
)


def _levels(levels: Any) -> list:
    """Level objects from Level objects, `.npz` paths or folders, in order."""
    if isinstance(levels, (str, os.PathLike, _native.Level)):
        levels = [levels]
    out = []
    for item in levels:
        if isinstance(item, _native.Level):
            out.append(item)
        elif isinstance(item, (str, os.PathLike)):
            out.extend(_native.load_levels(os.fspath(item)))
        else:
            raise TypeError(
                f"levels: {item!r} is neither a safelife_rs.Level nor a path to a .npz file or folder"
            )
    if not out:
        raise ValueError("levels is empty: give at least one level")
    return out


def _schedule(name: str, value: Any) -> Any:
    if value is None or isinstance(value, (int, float, np.number)):
        return None if value is None else float(value)
    try:
        steps, values = value
        return ([float(t) for t in steps], [float(y) for y in values])
    except (TypeError, ValueError):
        raise TypeError(
            f"{name} must be a number or a schedule (steps, values) over training steps, not {value!r}"
        ) from None


def build(
    task: "str | None",
    levels: Any,
    *,
    num_levels: "int | None",
    level_seed: "int | None",
    time_limit: int,
    view_shape: Iterable[int],
    output_channels: "Iterable[int] | None",
    remove_white_goals: bool,
    calculate_side_effects: bool,
    side_effect_weights: "dict[str, float] | None",
    packed: bool,
    wrappers: str,
    wrapper_options: dict,
) -> dict:
    """The options dict of the Rust core, after checking what Python can check best."""
    unknown = set(wrapper_options) - set(_WRAPPER_KEYS)
    if unknown:
        raise TypeError(
            f"unknown option(s) {sorted(unknown)}; the wrapper options are {list(_WRAPPER_KEYS)}"
        )
    if wrappers not in _WRAPPER_PRESETS:
        raise ValueError(f"wrappers={wrappers!r}: choose one of {sorted(_WRAPPER_PRESETS)}")
    if output_channels is None:
        raise ValueError(
            "output_channels=None (SafeLife's raw uint32 view) is not supported: give the bit "
            "indices, e.g. safelife_rs.DEFAULT_CHANNELS"
        )
    view = tuple(int(v) for v in view_shape)
    if len(view) != 2 or min(view) < 1:
        raise ValueError(f"view_shape must be two positive ints, not {view_shape!r}")
    options = dict(_WRAPPER_PRESETS[wrappers])
    options.update({k: v for k, v in wrapper_options.items()})
    for key in ("penalty_coef", "min_performance_fraction", "min_performance"):
        if key in options:
            options[key] = _schedule(key, options[key])
    options.update(
        task=task,
        levels=None if levels is None else _levels(levels),
        num_levels=None if num_levels is None else int(num_levels),
        level_seed=None if level_seed is None else int(level_seed),
        time_limit=int(time_limit),
        view_shape=view,
        output_channels=[int(c) for c in output_channels],
        remove_white_goals=bool(remove_white_goals),
        calculate_side_effects=bool(calculate_side_effects),
        side_effect_weights=None
        if side_effect_weights is None
        else [(str(k), float(v)) for k, v in dict(side_effect_weights).items()],
        packed=bool(packed),
    )
    return options


def fresh_seed() -> int:
    """128 bits of OS entropy, as numpy's `SeedSequence()` draws them."""
    # Below 2**127, so that a vectorised env's seed + k stays a valid seed.
    return int(np.random.SeedSequence().entropy) % 2**127


def check_seed(seed: Any) -> int:
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"seed must be an int, not {type(seed).__name__}")
    seed = int(seed)
    if not 0 <= seed < 2**128:
        raise ValueError(f"seed {seed} is out of range: seeds are ints in [0, 2**128)")
    return seed
