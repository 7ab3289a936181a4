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


# Options under which the fixed bang-bang actions below both fell (terminated) and ran out of
# time (truncated, 1 s = 50 steps) on the default (splayed) prior: both kinds of end are checked.
ENDING = {"action_bound": 0.6, "stance_bound_scale": 0.5, "time_limit": 1.0}


def bang_bang(k, n, a):
    i = np.arange(n)[:, None]
    j = np.arange(a)[None, :]
    return np.sign(np.sin(0.3 * k + 0.9 * j + 1.7 * i)).astype(np.float32)


class BatchSeeded(gym.Wrapper):
    """Environment `i` of a batch seeded `seed`: its k-th reset starts episode_seed(seed, i, k),
    the episode the Rust batch starts, whatever seed SyncVectorEnv passes."""

    def __init__(self, env, seed, i):
        super().__init__(env)
        self.batch_seed, self.i, self.episode = seed, i, 0

    def reset(self, *, seed=None, options=None):
        out = self.env.reset(seed=lunar_leap.episode_seed(self.batch_seed, self.i, self.episode))
        self.episode += 1
        return out


@pytest.mark.parametrize("mode", [gym.vector.AutoresetMode.SAME_STEP, gym.vector.AutoresetMode.NEXT_STEP])
def test_vector_env_autoreset_equals_gymnasium_sync_vector_env_bit_for_bit(mode):
    n, seed, steps = 4, 9, 160
    ours = gym.make_vec("LunarLeap/Plane-v0", num_envs=n, vectorization_mode="vector_entry_point",
                        autoreset_mode=mode, **ENDING)
    assert ours.metadata["autoreset_mode"] == mode
    fns = [lambda i=i: BatchSeeded(gym.make("LunarLeap/Plane-v0", **ENDING), seed, i) for i in range(n)]
    ref = gym.vector.SyncVectorEnv(fns, autoreset_mode=mode)
    o1, _ = ours.reset(seed=seed)
    o2, _ = ref.reset(seed=seed)
    np.testing.assert_array_equal(o1, o2)
    ends = {"terminated": 0, "truncated": 0, "reset steps": 0}
    for k in range(steps):
        act = bang_bang(k, n, ours.single_action_space.shape[0])
        o1, r1, t1, u1, i1 = ours.step(act)
        o2, r2, t2, u2, i2 = ref.step(act)
        np.testing.assert_array_equal(o1, o2, err_msg=f"obs, step {k}")
        assert r1.tobytes() == r2.astype(np.float64).tobytes(), f"rewards, step {k}"
        np.testing.assert_array_equal(t1, t2, err_msg=f"terminated, step {k}")
        np.testing.assert_array_equal(u1, u2, err_msg=f"truncated, step {k}")
        ends["terminated"] += int(t1.sum())
        ends["truncated"] += int(u1.sum())
        if mode == gym.vector.AutoresetMode.SAME_STEP and (t1 | u1).any():
            np.testing.assert_array_equal(i1["_final_obs"], i2["_final_obs"])
            for i in np.flatnonzero(i1["_final_obs"]):
                np.testing.assert_array_equal(i1["final_obs"][i], i2["final_obs"][i])
        if mode == gym.vector.AutoresetMode.NEXT_STEP:
            assert "final_obs" not in i1
            ends["reset steps"] += int(((r1 == 0) & ~t1 & ~u1).sum())
    assert ends["terminated"] >= 2 and ends["truncated"] >= 2, ends
    if mode == gym.vector.AutoresetMode.NEXT_STEP:
        assert ends["reset steps"] >= ends["terminated"] + ends["truncated"] - n, ends


def test_vector_env_refuses_a_bad_autoreset_mode():
    with pytest.raises(ValueError, match="autoreset_mode"):
        lunar_leap.LunarLeapVectorEnv("plane", 2, autoreset_mode=gym.vector.AutoresetMode.DISABLED)
    with pytest.raises(ValueError, match="autoreset_mode"):
        lunar_leap.LunarLeapVectorEnv("plane", 2, autoreset_mode="sometimes")
    assert lunar_leap.LunarLeapVectorEnv("plane", 1, autoreset_mode="NextStep").autoreset_mode == \
        gym.vector.AutoresetMode.NEXT_STEP
