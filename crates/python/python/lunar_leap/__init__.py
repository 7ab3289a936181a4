"""Lunar Leap from Python.

- Gymnasium environments `LunarLeap/Plane-v0`, `LunarLeap/Platform-v0`, `LunarLeap/Pendulum-v0`
  (`gymnasium.make(id, **options)`, see `LunarLeapEnv`);
- `LunarLeapVectorEnv`: N environments stepped in parallel in Rust; `sb3_vec_env` for SB3;
- `Model`: rigid-body dynamics of a URDF on numpy arrays, in Pinocchio's coordinate order;
- `Policy`: a trained run's policy (SAC or PPO, safetensors) acting on observations.
"""

import gymnasium as gym

from ._lunar_leap import DEFAULT_CONFIG, Model, Policy, episode_seed
from .envs import LunarLeapEnv
from .vector import LunarLeapVectorEnv, sb3_vec_env

__all__ = ["DEFAULT_CONFIG", "episode_seed", "LunarLeapEnv", "LunarLeapVectorEnv", "Model", "Policy", "sb3_vec_env"]

TASKS = {"Plane": "plane", "Platform": "platform", "Pendulum": "pendulum"}

for _name, _task in TASKS.items():
    _id = f"LunarLeap/{_name}-v0"
    if _id not in gym.registry:
        gym.register(
            id=_id,
            entry_point="lunar_leap.envs:LunarLeapEnv",
            kwargs={"task": _task},
            vector_entry_point="lunar_leap.vector:LunarLeapVectorEnv",
        )
