"""rec-lambda's tasks as Gymnasium environments, and a wrapper that makes a continuous task tabular.

Importing :mod:`rec_lambda` registers:

============================================  ===========================  ==========  ===========
id                                            observation                  actions     step limit
============================================  ===========================  ==========  ===========
``rec_lambda/CrawlingRobot-v0``               ``Discrete(25)``             4           5000
``rec_lambda/MountainCar-v0``                 ``Box(2,)`` float32, as      3           200
                                              Gymnasium's MountainCar-v0
``rec_lambda/MountainCarTabular-v0``          ``Discrete(400)`` (grid)     3           200
``rec_lambda/TwoGoalMountainCar-v0``          ``Box(2,)`` float32          5           1000
``rec_lambda/TwoGoalMountainCarTabular-v0``   ``Discrete(400)`` (grid)     5           1000
============================================  ===========================  ==========  ===========

The dynamics are the Rust core's (docs/MODEL.md §4); the crawler is continuing, so its step limit is a
truncation. Keyword arguments of ``gym.make`` are the experiment file's ``[environment]`` settings
(``reward_noise_sd=0.0``, ``bins=[10, 10]``, ``right_goal_reward=...``). ``reset(seed=s)`` makes an
episode reproducible: the task's generator is seeded from ``np_random``.
"""

from __future__ import annotations

from typing import Any, Dict, Optional, Sequence, SupportsFloat, Tuple

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from ._core import Task

__all__ = [
    "CrawlingRobotEnv",
    "MountainCarEnv",
    "TwoGoalMountainCarEnv",
    "Discretize",
    "register_envs",
    "ENV_IDS",
]


class _TaskEnv(gym.Env):
    """A :class:`rec_lambda.Task` as a Gymnasium environment (no time limit of its own: ``gym.make`` adds it)."""

    metadata: Dict[str, Any] = {"render_modes": []}
    _kind = ""

    def __init__(self, tabular: bool, render_mode: Optional[str] = None, **settings: Any) -> None:
        if render_mode is not None:
            raise ValueError(f"render_mode={render_mode!r}: these environments do not render")
        self.task = Task(self._kind, time_limit=False, **settings)
        self.tabular = tabular
        self.action_space = spaces.Discrete(self.task.n_actions)
        bounds = self.task.observation_bounds
        if tabular or bounds is None:
            self.observation_space = spaces.Discrete(self.task.n_states)
        else:
            low, high = bounds
            self.observation_space = spaces.Box(low.astype(np.float32), high.astype(np.float32), dtype=np.float32)
        self._task_seeded = False

    def _observation(self, state: int) -> Any:
        if isinstance(self.observation_space, spaces.Discrete):
            return int(state)
        return np.asarray(self.task.observation, dtype=np.float32)

    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None) -> Tuple[Any, Dict[str, Any]]:
        """Starts an episode; ``seed`` seeds ``np_random`` and, from it, the task's generator."""
        super().reset(seed=seed)
        if seed is not None or not self._task_seeded:
            state = self.task.reset(seed=int(self.np_random.integers(0, 2**63 - 1)))
            self._task_seeded = True
        else:
            state = self.task.reset()
        return self._observation(state), {"state": state}

    def step(self, action: Any) -> Tuple[Any, SupportsFloat, bool, bool, Dict[str, Any]]:
        """Takes ``action``; ``info`` has the tabular ``state`` and, at a terminal state, the ``goal`` reached."""
        state, reward, terminated, truncated = self.task.step(int(action))
        info: Dict[str, Any] = {"state": state}
        if terminated:
            info["goal"] = self.task.goal
        return self._observation(state), float(reward), bool(terminated), bool(truncated), info


class CrawlingRobotEnv(_TaskEnv):
    """The crawling robot of Tokic et al. (docs/MODEL.md §4.1): 25 joint positions × 4 moves, a measured reward
    model plus Gaussian noise of sd ``reward_noise_sd`` (default 1). Continuing: it never terminates."""

    _kind = "crawler"

    def __init__(self, render_mode: Optional[str] = None, **settings: Any) -> None:
        super().__init__(tabular=True, render_mode=render_mode, **settings)


class MountainCarEnv(_TaskEnv):
    """Gymnasium's MountainCar-v0 dynamics in float64 (docs/MODEL.md §4.2). ``tabular=True``: the state index on
    the ``bins`` grid (default 20 × 20) instead of (position, velocity)."""

    _kind = "mountain-car"

    def __init__(self, tabular: bool = False, render_mode: Optional[str] = None, **settings: Any) -> None:
        super().__init__(tabular=tabular, render_mode=render_mode, **settings)


class TwoGoalMountainCarEnv(_TaskEnv):
    """The mountain car with two goals and five pushes (docs/MODEL.md §4.3, our reconstruction): +100 at the right
    goal, +50 at the left wall, −1 a step. ``info["goal"]`` is ``"right_goal"`` or ``"left_goal"``."""

    _kind = "two-goal-mountain-car"

    def __init__(self, tabular: bool = False, render_mode: Optional[str] = None, **settings: Any) -> None:
        super().__init__(tabular=tabular, render_mode=render_mode, **settings)


class Discretize(gym.ObservationWrapper):
    """Makes a ``Box`` observation tabular: the index of its cell on a regular grid of ``bins`` per dimension
    over ``low``..``high`` (default: the space's bounds, which must be finite), as the core's grid encoder
    (docs/MODEL.md §4.4): bin k covers [edge k, edge k+1), values outside go to the first or last bin."""

    def __init__(self, env: gym.Env, bins: Sequence[int], low: Optional[Sequence[float]] = None,
                 high: Optional[Sequence[float]] = None) -> None:
        super().__init__(env)
        space = env.observation_space
        if not isinstance(space, spaces.Box):
            raise TypeError(f"Discretize needs a Box observation space, found {space}")
        self.low = np.asarray(space.low if low is None else low, dtype=np.float64).ravel()
        self.high = np.asarray(space.high if high is None else high, dtype=np.float64).ravel()
        self.bins = np.asarray(bins, dtype=np.int64).ravel()
        if self.bins.shape != self.low.shape or (self.bins < 1).any():
            raise ValueError(f"bins must have one count ≥ 1 per dimension ({self.low.size}), found {list(bins)}")
        if not (np.isfinite(self.low).all() and np.isfinite(self.high).all() and (self.high > self.low).all()):
            raise ValueError("Discretize needs finite bounds low < high: give low= and high=")
        self._strides = np.concatenate([np.cumprod(self.bins[::-1])[::-1][1:], [1]])
        self.observation_space = spaces.Discrete(int(np.prod(self.bins)))

    def observation(self, observation: Any) -> int:
        x = np.asarray(observation, dtype=np.float64).ravel()
        k = np.floor((x - self.low) / (self.high - self.low) * self.bins).astype(np.int64)
        k = np.clip(k, 0, self.bins - 1)
        return int((k * self._strides).sum())


ENV_IDS: Dict[str, Tuple[str, Dict[str, Any], int]] = {
    "rec_lambda/CrawlingRobot-v0": ("rec_lambda.envs:CrawlingRobotEnv", {}, 5000),
    "rec_lambda/MountainCar-v0": ("rec_lambda.envs:MountainCarEnv", {"tabular": False}, 200),
    "rec_lambda/MountainCarTabular-v0": ("rec_lambda.envs:MountainCarEnv", {"tabular": True}, 200),
    "rec_lambda/TwoGoalMountainCar-v0": ("rec_lambda.envs:TwoGoalMountainCarEnv", {"tabular": False}, 1000),
    "rec_lambda/TwoGoalMountainCarTabular-v0": ("rec_lambda.envs:TwoGoalMountainCarEnv", {"tabular": True}, 1000),
}
"""Every registered id: (entry point, keyword arguments, step limit)."""


def register_envs() -> None:
    """Registers the ids of :data:`ENV_IDS` with Gymnasium (done on import of :mod:`rec_lambda`; idempotent)."""
    for env_id, (entry_point, kwargs, limit) in ENV_IDS.items():
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry_point, kwargs=dict(kwargs), max_episode_steps=limit)


register_envs()
