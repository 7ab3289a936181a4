"""Gymnasium environments: registration, the checkers, and bit-for-bit equality with the Rust
rollouts of tests/fixtures/python/rollouts.json (written by the CLI's code path)."""

import json
import tomllib
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import lunar_leap  # noqa: F401  (registers the ids)
from conftest import FIXTURES, needs

IDS = ["LunarLeap/Plane-v0", "LunarLeap/Platform-v0", "LunarLeap/Pendulum-v0"]
CASES = json.loads((FIXTURES / "python" / "rollouts.json").read_text())["cases"]


@pytest.mark.parametrize("env_id", IDS)
def test_gymnasium_check_env_passes(env_id, capsys):
    env = gym.make(env_id).unwrapped
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env, skip_render_check=True)
    msgs = sorted({str(w.message) for w in caught})
    with capsys.disabled():
        print(f"\n{env_id} check_env: passed; warnings: {msgs or 'none'}")
    # the only expected complaint: the observation box is unbounded
    assert all("infinite" in m or "inf" in m for m in msgs), msgs


@needs("stable_baselines3")
@pytest.mark.parametrize("env_id", IDS)
def test_sb3_check_env_passes(env_id, capsys):
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = gym.make(env_id).unwrapped
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sb3_check_env(env, warn=True)
    with capsys.disabled():
        print(f"\n{env_id} SB3 check_env: passed; warnings: {sorted({str(w.message)[:90] for w in caught}) or 'none'}")


def test_step_returns_python_scalars_and_float32():
    env = gym.make("LunarLeap/Plane-v0")
    obs, info = env.reset(seed=1)
    assert obs.dtype == np.float32 and info == {}
    obs, r, term, trunc, info = env.step(env.action_space.sample())
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    assert type(r) is float and type(term) is bool and type(trunc) is bool
    assert "stage" in info


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_rollout_equals_the_rust_rollout_bit_for_bit(case):
    env = gym.make(case["id"], **case["options"]).unwrapped
    # the options stand for the config the Rust rollout used
    assert tomllib.loads(env.config) == tomllib.loads(case["config"])
    seed = case["seed"]
    obs, _ = env.reset(seed=seed)
    want = iter(np.array(o, dtype=np.float32) for o in case["observations"])
    np.testing.assert_array_equal(obs, next(want))
    for a, r, (term, trunc) in zip(case["actions"], case["rewards"], case["flags"]):
        obs, reward, terminated, truncated, _ = env.step(np.array(a, dtype=np.float32))
        np.testing.assert_array_equal(obs, next(want))
        assert reward == r and (terminated, truncated) == (term, trunc)
        if terminated or truncated:
            seed += 1
            obs, _ = env.reset(seed=seed)
            np.testing.assert_array_equal(obs, next(want))
    assert next(want, None) is None
    # the fixture covers an episode end (plane: 1-s limit; pendulum: 200 steps)
    if case["task"] != "platform":
        assert any(t or u for t, u in case["flags"])


def test_reset_without_seed_is_reproducible_from_the_first_seed():
    env = gym.make("LunarLeap/Plane-v0", reset_noise={"joint_noise": 0.01})
    a, _ = env.reset(seed=11)
    b, _ = env.reset()
    env.reset(seed=11)
    c, _ = env.reset()
    np.testing.assert_array_equal(b, c)
    assert not np.array_equal(a, b)


def test_options_reach_the_settings():
    base = gym.make("LunarLeap/Plane-v0").unwrapped
    low_g = gym.make("LunarLeap/Plane-v0", gravity="earth").unwrapped
    assert 'gravity = "earth"' in low_g.config
    o1, _ = base.reset(seed=0)
    o2, _ = low_g.reset(seed=0)
    zero = np.zeros(base.action_space.shape, np.float32)
    for _ in range(10):
        o1, *_ = base.step(zero)
        o2, *_ = low_g.step(zero)
    assert not np.array_equal(o1, o2)


@pytest.mark.parametrize(
    "options, culprit",
    [
        ({"gravity": -1.0}, "gravity"),
        ({"action_bound": -0.1}, "action_bound"),
        ({"main_points": "no-such-file.toml"}, "no-such-file.toml"),
        ({"settings": {"no_such_key": 1.0}}, "no_such_key"),
        ({"warp": 9.0}, "warp"),
    ],
)
def test_bad_options_are_named(options, culprit):
    with pytest.raises(ValueError, match=culprit):
        gym.make("LunarLeap/Plane-v0", **options)


def test_bad_actions_are_refused_and_change_nothing():
    env = gym.make("LunarLeap/Plane-v0").unwrapped
    env.reset(seed=2)
    with pytest.raises(ValueError, match="action"):
        env.step(np.full(env.action_space.shape, np.nan, np.float32))
    with pytest.raises(ValueError):
        env.step(np.zeros(3, np.float32))
    # the refused steps left the state as it was
    other = gym.make("LunarLeap/Plane-v0").unwrapped
    other.reset(seed=2)
    zero = np.zeros(env.action_space.shape, np.float32)
    np.testing.assert_array_equal(env.step(zero)[0], other.step(zero)[0])
