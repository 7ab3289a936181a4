"""Gymnasium environments over the Rust tasks: `LunarLeap/Plane-v0`, `LunarLeap/Platform-v0`,
`LunarLeap/Pendulum-v0` (registered on import of `lunar_leap`)."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from . import _lunar_leap
from ._config import config_toml


class LunarLeapEnv(gym.Env):
    """One Lunar Leap environment (`task`: plane, platform, pendulum).

    Options (keyword arguments of `gymnasium.make`) become the training config the CLI reads
    (see `lunar_leap._config.config_toml`); `run` takes a run directory's main-point copies, as
    `lunar-leap eval` does; `jumps` lengthens the time limit to fit that many jumps (eval's
    episodes). Observations and actions are float32 boxes (actions in [-1, 1]); rewards are
    Python floats, flags Python bools. `reset(seed=s)` starts the Rust episode of seed s, so a
    fixed action sequence gives the CLI's rollout bit for bit.
    """

    metadata = {"render_modes": []}

    def __init__(self, task: str, run: str | None = None, jumps: int | None = None, **options: Any):
        self.task = task
        self.config = config_toml(**options)
        self._env = _lunar_leap.Env(self.config, task, run, jumps)
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (self._env.obs_dim,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (self._env.act_dim,), np.float32)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        episode_seed = seed if seed is not None else int(self.np_random.integers(0, 2**63))
        return self._env.reset(episode_seed), {}

    def step(self, action):
        a = np.ascontiguousarray(action, dtype=np.float32).reshape(self._env.act_dim)
        obs, reward, terminated, truncated = self._env.step(a)
        return obs, reward, terminated, truncated, self._env.info()
