"""Batched environments: a `gymnasium.vector.VectorEnv` over `lunar_env::VecEnv` (stepped in
parallel in Rust with the GIL released) and an SB3 `VecEnv` adapter of it."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode

from . import _lunar_leap
from ._config import config_toml


class LunarLeapVectorEnv(gym.vector.VectorEnv):
    """N environments of one task, stepped by Rust's `VecEnv`.

    `autoreset_mode` (declared in `metadata["autoreset_mode"]`), Gymnasium 1.x's semantics:
    - `AutoresetMode.SAME_STEP` (default; what our batched learners and SB3's VecEnv use):
      where an episode ends, the step returns the next episode's first observation and puts
      the one that ended it in `info["final_obs"]` (mask `info["_final_obs"]`);
    - `AutoresetMode.NEXT_STEP`: the step that ends an episode returns its final observation;
      the next step ignores that environment's action, resets it and returns the new first
      observation with reward 0 and both flags False (one extra step per episode).
    Either way episode `e` of environment `i` starts from `episode_seed(seed, i, e)` (the Rust
    batch's seeds), and `info["episode"]` holds the return and length of episodes that ended.
    """

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP, "render_modes": []}

    def __init__(
        self,
        task: str,
        num_envs: int,
        seed: int = 0,
        run: str | None = None,
        autoreset_mode: AutoresetMode | str = AutoresetMode.SAME_STEP,
        **options: Any,
    ):
        self.task = task
        self.config = config_toml(**options)
        mode = autoreset_mode.value if isinstance(autoreset_mode, AutoresetMode) else str(autoreset_mode)
        self._envs = _lunar_leap.VecEnv(self.config, task, num_envs, seed, run, mode)
        self.autoreset_mode = AutoresetMode(self._envs.autoreset_mode)
        self.metadata = {**self.metadata, "autoreset_mode": self.autoreset_mode}
        self.num_envs = num_envs
        o, a = self._envs.obs_dim, self._envs.act_dim
        self.single_observation_space = gym.spaces.Box(-np.inf, np.inf, (o,), np.float32)
        self.single_action_space = gym.spaces.Box(-1.0, 1.0, (a,), np.float32)
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, num_envs)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, num_envs)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        if seed is not None:
            self._np_random, _ = gym.utils.seeding.np_random(seed)
        return self._envs.reset(seed), {}

    def step(self, actions):
        a = np.ascontiguousarray(actions, dtype=np.float32).reshape(self.num_envs, -1)
        obs, rewards, terminated, truncated, final_obs = self._envs.step(a)
        info: dict[str, Any] = {}
        done = terminated | truncated
        if done.any():
            if self.autoreset_mode == AutoresetMode.SAME_STEP:
                info["final_obs"] = np.where(done[:, None], final_obs, 0.0).astype(np.float32)
                info["_final_obs"] = done
            ret, length = self._envs.ended()
            info["episode"] = {"r": ret, "l": length}
            info["_episode"] = done
        return obs, rewards, terminated, truncated, info


def sb3_vec_env(task: str, num_envs: int, seed: int = 0, **options: Any):
    """An SB3 `VecEnv` over `LunarLeapVectorEnv` (SB3 does not take gymnasium.vector):
    `terminal_observation` and `TimeLimit.truncated` in the infos of ended episodes, as
    SB3's own vectorised environments give them (SB3 resets in the same step: no
    `autoreset_mode` option). Needs stable-baselines3."""
    if "autoreset_mode" in options:
        raise ValueError("invalid option `autoreset_mode`: SB3's VecEnv resets in the same step")
    from stable_baselines3.common.vec_env.base_vec_env import VecEnv

    class LunarLeapSB3VecEnv(VecEnv):
        def __init__(self):
            self.venv = LunarLeapVectorEnv(task, num_envs, seed=seed, **options)
            super().__init__(num_envs, self.venv.single_observation_space, self.venv.single_action_space)
            self._actions = None
            self._seed = seed

        def reset(self):
            obs, _ = self.venv.reset(seed=self._seed)
            self._seed = None
            return obs

        def step_async(self, actions):
            self._actions = actions

        def step_wait(self):
            a = np.ascontiguousarray(self._actions, dtype=np.float32).reshape(self.num_envs, -1)
            obs, rew, term, trunc, final_obs = self.venv._envs.step(a)
            infos = [{} for _ in range(self.num_envs)]
            done = term | trunc
            if done.any():
                ret, length = self.venv._envs.ended()
                for i in np.flatnonzero(done):
                    infos[i] = {
                        "terminal_observation": final_obs[i].copy(),
                        "TimeLimit.truncated": bool(trunc[i] and not term[i]),
                        "episode": {"r": float(ret[i]), "l": int(length[i])},
                    }
            return obs, rew.astype(np.float32), done, infos

        def close(self):
            pass

        def get_attr(self, attr_name, indices=None):
            return [getattr(self.venv, attr_name)] * len(self._indices(indices))

        def set_attr(self, attr_name, value, indices=None):
            setattr(self.venv, attr_name, value)

        def env_method(self, method_name, *args, indices=None, **kwargs):
            raise ValueError(
                f"env_method({method_name!r}): the batch is one Rust VecEnv, it has no "
                "per-environment Python methods"
            )

        def env_is_wrapped(self, wrapper_class, indices=None):
            return [False] * len(self._indices(indices))

        def seed(self, seed=None):
            self._seed = seed
            return [seed] * self.num_envs

        def _indices(self, indices):
            if indices is None:
                return range(self.num_envs)
            return [indices] if isinstance(indices, int) else indices

    return LunarLeapSB3VecEnv()
