"""Committed runs' policies act from Python as `lunar-leap eval` / `reproduce` act: the first
evaluation episode's return equals the committed metrics.json's (CLI output) to 1e-9."""

import json

import gymnasium as gym
import numpy as np
import pytest

import lunar_leap
from conftest import ROOT

# run, policy file (best?), task index, task, the CLI command that wrote metrics.json
RUNS = [
    # lunar-leap eval --run runs/ppo-plane/seed0 --jumps 20 --seed 1000
    ("results/ppo-plane/seed0", False, 0, "plane", 1000),
    # lunar-leap reproduce (eval --best --seed 1000 --jumps 20 per run and task)
    ("results/history/3m-drl-sac/seed0", True, 0, "plane", 1000),
]


def episode_return(policy, task_index, env, seed):
    obs, _ = env.reset(seed=seed)
    total, done = 0.0, False
    while not done:
        obs, r, term, trunc, _ = env.step(policy.act(obs, task=task_index))
        total += r
        done = term or trunc
    return total


@pytest.mark.parametrize("run, best, k, task, seed", RUNS, ids=[r[0] for r in RUNS])
def test_policy_return_equals_the_cli_evaluation(run, best, k, task, seed, capsys):
    d = ROOT / run
    metrics = json.loads((d / "metrics.json").read_text())
    want = metrics["tasks"][k]["returns"][0]
    policy = lunar_leap.Policy(str(d), best=best)
    env = gym.make(f"LunarLeap/{task.capitalize()}-v0", config=str(d / "config.toml"), run=str(d), jumps=20)
    got = episode_return(policy, k, env, seed)
    with capsys.disabled():
        print(f"\n{run} ({'best' if best else 'last'}) {task}: return {got!r}, CLI eval {want!r}")
    assert abs(got - want) <= 1e-9 * abs(want)


def test_sampled_actions_are_bounded_seeded_and_differ_from_the_mean():
    obs, _ = gym.make("LunarLeap/Plane-v0").reset(seed=0)
    for run in ["results/ppo-plane/seed0", "results/history/3m-drl-sac/seed0"]:
        p = lunar_leap.Policy(str(ROOT / run))
        mean = p.act(obs)
        p.seed(3)
        a = np.array([p.act(obs, deterministic=False) for _ in range(200)])
        p.seed(3)
        b = np.array([p.act(obs, deterministic=False) for _ in range(200)])
        np.testing.assert_array_equal(a, b)
        assert a.dtype == np.float32 and np.all(np.abs(a) <= 1.0)
        assert not np.allclose(a, mean)
        assert np.all(np.abs(mean) <= 1.0)


def test_bad_policy_input_is_named():
    with pytest.raises(ValueError, match="no-such-run"):
        lunar_leap.Policy("no-such-run")
    p = lunar_leap.Policy(str(ROOT / "results/ppo-plane/seed0"))
    with pytest.raises(ValueError, match="`task`"):
        p.act(np.zeros(p.obs_dim, np.float32), task=1)
    with pytest.raises(ValueError, match="`obs`"):
        p.act(np.zeros(3, np.float32))
