"""The batched vector env: each of its environments equals a single environment reset with the
batch's episode seed, through autoresets; the SB3 adapter."""

import gymnasium as gym
import numpy as np
import pytest

import lunar_leap
from conftest import needs

OPTIONS = {"time_limit": 0.3, "reset_noise": {"joint_noise": 0.01, "attitude_noise": 0.01}}


def actions(k, n, a):
    i = np.arange(n)[:, None]
    j = np.arange(a)[None, :]
    return (0.7 * np.sin(0.3 * k + 0.9 * j + 0.5 * i)).astype(np.float32)


def test_vector_env_equals_single_envs_through_autoreset():
    n, seed, steps = 3, 42, 40  # 0.3 s = 15 control steps: two autoresets per environment
    venv = gym.make_vec("LunarLeap/Plane-v0", num_envs=n, vectorization_mode="vector_entry_point", **OPTIONS)
    assert venv.metadata["autoreset_mode"] == gym.vector.AutoresetMode.SAME_STEP
    singles = [gym.make("LunarLeap/Plane-v0", **OPTIONS).unwrapped for _ in range(n)]
    episode = [0] * n
    obs, _ = venv.reset(seed=seed)
    for i, e in enumerate(singles):
        np.testing.assert_array_equal(obs[i], e.reset(seed=lunar_leap.episode_seed(seed, i, 0))[0])
    ends = 0
    for k in range(steps):
        act = actions(k, n, venv.single_action_space.shape[0])
        obs, rew, term, trunc, info = venv.step(act)
        assert obs.dtype == np.float32 and rew.shape == (n,)
        for i, e in enumerate(singles):
            o, r, t, u, _ = e.step(act[i])
            assert rew[i] == r and term[i] == t and trunc[i] == u
            if t or u:
                ends += 1
                assert info["_final_obs"][i]
                np.testing.assert_array_equal(info["final_obs"][i], o)
                episode[i] += 1
                o, _ = e.reset(seed=lunar_leap.episode_seed(seed, i, episode[i]))
            np.testing.assert_array_equal(obs[i], o)
    assert ends == 2 * n


def test_vector_env_refuses_bad_actions():
    venv = lunar_leap.LunarLeapVectorEnv("plane", 2)
    venv.reset(seed=0)
    bad = np.zeros((2, venv.single_action_space.shape[0]), np.float32)
    bad[1, 3] = np.inf
    with pytest.raises(ValueError, match="environment 1"):
        venv.step(bad)
    with pytest.raises(ValueError, match="num_envs"):
        lunar_leap.LunarLeapVectorEnv("plane", 0)


@needs("stable_baselines3")
def test_sb3_vec_env_reports_terminal_observations():
    from stable_baselines3.common.vec_env import VecEnv

    env = lunar_leap.sb3_vec_env("plane", 2, seed=5, **OPTIONS)
    assert isinstance(env, VecEnv)
    obs = env.reset()
    assert obs.shape == (2, env.observation_space.shape[0])
    seen = 0
    for k in range(16):
        obs, rew, done, infos = env.step(actions(k, 2, env.action_space.shape[0]))
        for i in np.flatnonzero(done):
            seen += 1
            assert infos[i]["TimeLimit.truncated"] and infos[i]["terminal_observation"].shape == obs[i].shape
    assert seen == 2
