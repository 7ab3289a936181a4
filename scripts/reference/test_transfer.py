"""Tests of the transfer harness (scripts/reference/jumping.py, engines.py, transfer.py,
pybullet_jump.py). Needs the pinned peers (scripts/reference/requirements.txt) and the
lunar-leap binary (target/release/lunar-leap, or $LUNAR_LEAP) for the prior's table.

    python3 -m unittest -v scripts/reference/test_transfer.py
"""
import json
import math
import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import jumping as J  # noqa: E402
import engines as E  # noqa: E402
import pybullet_jump  # noqa: E402
import transfer  # noqa: E402

FIXTURES = os.path.join(J.ROOT, "tests", "fixtures")
LUNAR_LEAP = os.environ.get("LUNAR_LEAP", os.path.join(J.ROOT, "target", "release", "lunar-leap"))
SPLAY = os.path.join(J.ROOT, "assets", "mptg", "splay.toml")


class MuJoCoModelMatchesPinocchio(unittest.TestCase):
    """The MuJoCo model built from assets/a1/a1.urdf has Pinocchio's M(q) and g(q)."""

    def test_mass_matrix_and_gravity(self):
        import mujoco
        import pinocchio as pin
        m, _ = E.mujoco_model(J.SETTINGS, "default")
        d = mujoco.MjData(m)
        pm = pin.buildModelFromUrdf(J.URDF, pin.JointModelFreeFlyer())
        pm.gravity.linear = np.array([0.0, 0.0, -J.SETTINGS["gravity"]])
        pd = pm.createData()
        names = [f"{leg}_{part}_joint" for leg in J.LEGS for part in J.PARTS]
        mj_q = [m.joint(n).qposadr[0] for n in names]
        mj_v = [m.joint(n).dofadr[0] for n in names]
        pin_q = [pm.joints[pm.getJointId(n)].idx_q for n in names]
        pin_v = [pm.joints[pm.getJointId(n)].idx_v for n in names]
        self.assertAlmostEqual(sum(m.body_mass), sum(i.mass for i in pm.inertias), places=9)
        rng = np.random.default_rng(3)
        worst_m = worst_g = 0.0
        for _ in range(20):
            quat = rng.normal(size=4)
            quat /= np.linalg.norm(quat)  # (x, y, z, w)
            pos = rng.normal(size=3)
            joints = rng.uniform(-1.0, 1.0, size=12)
            q = np.zeros(pm.nq)
            q[0:3], q[3:7] = pos, quat
            q[pin_q] = joints
            d.qpos[0:3], d.qpos[3:7] = pos, [quat[3], quat[0], quat[1], quat[2]]
            d.qpos[mj_q] = joints
            d.qvel[:] = 0.0
            mujoco.mj_forward(m, d)
            mm = np.zeros((m.nv, m.nv))
            mujoco.mj_fullM(m, d, mm)
            # v_mj = T v_pin: base linear velocity world ← base frame, angular and joints as is
            t = np.zeros((m.nv, pm.nv))
            t[0:3, 0:3] = J.quat_matrix(*quat)
            t[3:6, 3:6] = np.eye(3)
            for a, b in zip(mj_v, pin_v):
                t[a, b] = 1.0
            mp = pin.crba(pm, pd, q)
            mp = np.triu(mp) + np.triu(mp, 1).T
            gp = pin.computeGeneralizedGravity(pm, pd, q)
            worst_m = max(worst_m, np.max(np.abs(t.T @ mm @ t - mp)) / np.max(np.abs(mp)))
            worst_g = max(worst_g, np.max(np.abs(t.T @ d.qfrc_bias - gp)) / np.max(np.abs(gp)))
        print(f"MuJoCo vs Pinocchio, 20 states: M rel {worst_m:.1e}, g rel {worst_g:.1e}")
        self.assertLess(worst_m, 1e-10)
        self.assertLess(worst_g, 1e-10)


class HarnessMatchesOurJumpEnv(unittest.TestCase):
    """A trace of our JumpEnv (crates/rl/examples/trace_jump.rs) fed to the harness's
    observation, actor, bound and PD code."""

    def check(self, name, run, policy):
        worst, n = transfer.check_trace(os.path.join(FIXTURES, "transfer", name),
                                        os.path.join(J.ROOT, run), os.path.join(J.ROOT, policy))
        print(f"{name}: {n} control steps, " + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
        self.assertGreater(n, 40)
        self.assertLessEqual(worst["obs"], 1e-6)
        self.assertLessEqual(worst["action"], 1e-5)
        self.assertLessEqual(worst["residual"], 1e-12)
        self.assertLessEqual(worst["pd"], 1e-9)
        return worst

    def test_sac_trace(self):
        self.check("trace_sac_seed0.json", "results/history/3m-drl-sac/seed0", "results/history/3m-drl-sac/seed0/policy_best.safetensors")

    def test_ppo_trace(self):
        self.check("trace_ppo_seed0.json", "results/ppo-plane/seed0", "results/ppo-plane/seed0/policy.safetensors")

    def test_landing_trace(self):
        """A learned-landing policy (stage_bound_scale [0, 1, 1, 0], stance 0): the residual is
        zero through the push and ±0.5 rad from the flight stage on."""
        self.check("trace_pen_seed1.json", "results/learned-landing/pen-seed1",
                   "results/learned-landing/pen-seed1/policy.safetensors")
        tr = J.load_json(os.path.join(FIXTURES, "transfer", "trace_pen_seed1.json"))
        acting = [max(map(abs, r["residual"])) > 0.0 for r in tr["steps"]]
        self.assertEqual({r["stage"] for r in tr["steps"]}, {0, 1})
        self.assertTrue(any(acting) and not all(acting))

    def test_damped_trace(self):
        """A run with its own PD (results/learned-damped/seed2: kd 10 from [env.sim.actuation])
        matches with that kd, and would not with the harness's default kd 6."""
        self.check("trace_damped_seed2.json", "results/learned-damped/seed2",
                   "results/learned-damped/seed2/selected.safetensors")
        tr = J.load_json(os.path.join(FIXTURES, "transfer", "trace_damped_seed2.json"))
        eff = np.asarray(tr["effort"])
        worst = max(float(np.max(np.abs(J.pd_torque(J.SETTINGS["kp"], J.SETTINGS["kd"], r["targets"],
                                                        r["state"]["q"], r["state"]["qd"], eff)
                                       - np.asarray(r["pd_tau"])))) for r in tr["steps"])
        self.assertGreater(worst, 1e-3)

    def test_headline_trace(self):
        """The headline's plane learner (results/learned-sustain/land0.25-seed0:
        stage_bound_scale [0, 1, 0.25, 0], stance 0): its landing-stage residual is bounded at a
        quarter of flight's, and the harness's bounds give that quarter."""
        name = "trace_land0.25_seed0.json.gz"
        worst = self.check(name, "results/learned-sustain/land0.25-seed0",
                           "results/learned-sustain/land0.25-seed0/policy.safetensors")
        # in flight its residual extends the rear knees past their URDF range (upper -0.916
        # rad), where our soft limit spring balances the PD: those steps are not compared
        self.assertGreater(worst["beyond_limits"], 50)
        tr = transfer.load_trace(os.path.join(FIXTURES, "transfer", name))
        self.assertEqual(tr["stage_bound_scale"], [0.0, 1.0, 0.25, 0.0])
        stages = [0] + [r["stage"] for r in tr["steps"]][:-1]   # the stage each step starts in
        landing = [max(map(abs, r["residual"])) for s, r in zip(stages, tr["steps"]) if s == 2]
        flight = [max(map(abs, r["residual"])) for s, r in zip(stages, tr["steps"]) if s == 1]
        self.assertGreater(len(landing), 10)
        self.assertAlmostEqual(max(landing), 0.125, places=12)
        self.assertGreater(max(flight), 0.125)

    def test_the_pd_check_skips_only_steps_beyond_the_joint_ranges(self):
        """The earlier traces stay inside every range: all their PD steps are compared."""
        for name, run, policy in [("trace_ppo_seed0.json", "results/ppo-plane/seed0",
                                   "results/ppo-plane/seed0/policy.safetensors"),
                                  ("trace_damped_seed2.json", "results/learned-damped/seed2",
                                   "results/learned-damped/seed2/selected.safetensors")]:
            self.assertEqual(self.check(name, run, policy)["beyond_limits"], 0, name)

    def test_trace_covers_stance_and_flight(self):
        tr = J.load_json(os.path.join(FIXTURES, "transfer", "trace_sac_seed0.json"))
        contacts = [any(r["state"]["foot_contact"]) for r in tr["steps"]]
        self.assertTrue(any(contacts) and not all(contacts), "the trace must hold both bound scales")

    def test_a_wrong_observation_is_caught(self):
        """The check is not vacuous: a swapped velocity scale shows up."""
        tr = J.load_json(os.path.join(FIXTURES, "transfer", "trace_sac_seed0.json"))
        st = tr["steps"][10]["state"]
        good = J.observation(st, tr["steps"][10]["tau"], tr["period"], tr["effort"], tr["contact_force"])
        old = J.LIN_VEL_SCALE
        try:
            J.LIN_VEL_SCALE = 1.0
            bad = J.observation(st, tr["steps"][10]["tau"], tr["period"], tr["effort"], tr["contact_force"])
        finally:
            J.LIN_VEL_SCALE = old
        self.assertGreater(np.max(np.abs(good - bad)), 1e-4)


class StageMachineMatchesOurs(unittest.TestCase):
    """The harness's stage machine and `stage_bound_scale` bounds against our JumpEnv at every
    physics step of a learned-landing episode (lift-off, flight, apex, touchdown, recovery,
    the next takeoff): tests/fixtures/transfer/stages_pen_seed1.json.gz, written by
    crates/rl/examples/trace_stages.rs."""

    TRACE = os.path.join(FIXTURES, "transfer", "stages_pen_seed1.json.gz")
    RUN = os.path.join(J.ROOT, "results", "learned-landing", "pen-seed1")

    def test_stage_and_bound_agree_at_every_step(self):
        bad, n, counts = transfer.check_stages(self.TRACE, self.RUN)
        print(f"stages_pen_seed1: {n} physics steps, per stage {counts}, {len(bad)} mismatches")
        self.assertEqual(bad, [])
        self.assertGreater(n, 5000)

    def test_trace_covers_a_full_jump(self):
        tr = transfer.load_trace(self.TRACE)
        runs = [tr["stage"][0]] + [b for a, b in zip(tr["stage"], tr["stage"][1:]) if a != b]
        self.assertEqual("".join(runs), "01230", "takeoff, flight, landing, recovery, takeoff")
        self.assertGreaterEqual(tr["jumps"], 1)
        self.assertFalse(tr["fell"])
        kinds = {max(tr["bounds"][i]) > 0.0 for i in tr["bound"]}
        self.assertEqual(kinds, {False, True}, "the trace must hold zero and full bounds")

    def test_a_wrong_threshold_is_caught(self):
        """The check is not vacuous: a settle time 1 ms shorter shows up."""
        env, _ = transfer.run_settings(self.RUN)
        m = J.StageMachine(dict(env.get("stages", {}), settle_time=0.099))
        bad, _, _ = transfer.check_stages(self.TRACE, self.RUN, m)
        self.assertTrue(any(b[1] == "stage" for b in bad))

    def test_stage_bound_scale_from_the_run(self):
        env, _ = transfer.run_settings(self.RUN)
        self.assertEqual(transfer.run_bound(env), (0.5, [1.0, 1.0, 1.0], 0.0, [0.0, 1.0, 1.0, 0.0]))
        old, _ = transfer.run_settings(os.path.join(J.ROOT, "results", "ppo-plane", "seed0"))
        self.assertEqual(transfer.run_bound(old)[3], [1.0, 1.0, 1.0, 1.0])


class StageControlMatchesOurs(unittest.TestCase):
    """`stage_control_dt` and a per-stage `stance_bound_scale` (the `[env]` of
    assets/train/push-blend-0.8-fast.toml: ±0.15 rad in takeoff feet down or not, ±0.5 rad
    airborne, 0 feet down elsewhere; 200 Hz in takeoff, 50 Hz elsewhere): the harness's stage,
    bound and control-step boundaries against our JumpEnv at every physics step of a jump
    (tests/fixtures/transfer/stages_push_fast.json.gz, crates/rl/examples/trace_stages.rs on
    the run tests/fixtures/transfer/push-fast with the pen-seed1 policy)."""

    TRACE = os.path.join(FIXTURES, "transfer", "stages_push_fast.json.gz")
    RUN = os.path.join(FIXTURES, "transfer", "push-fast")

    def run_without(self, key):
        """A copy of the fixture's run with `key` dropped from its [env] table."""
        import shutil
        import tempfile
        d = tempfile.mkdtemp(prefix="push_fast_")
        shutil.copy(os.path.join(self.RUN, "main_points.toml"), d)
        with open(os.path.join(self.RUN, "config.toml")) as f:
            lines = [ln for ln in f if not ln.startswith(key + " ")]
        with open(os.path.join(d, "config.toml"), "w") as f:
            f.writelines(lines)
        self.addCleanup(shutil.rmtree, d, True)
        return d

    def test_stage_bound_and_control_steps_agree_at_every_step(self):
        bad, n, counts = transfer.check_stages(self.TRACE, self.RUN)
        print(f"stages_push_fast: {n} physics steps, per stage {counts}, {len(bad)} mismatches")
        self.assertEqual(bad, [])
        self.assertGreater(n, 5000)

    def test_trace_covers_both_periods_and_every_bound(self):
        tr = transfer.load_trace(self.TRACE)
        runs = [tr["stage"][0]] + [b for a, b in zip(tr["stage"], tr["stage"][1:]) if a != b]
        self.assertEqual("".join(runs), "01230", "takeoff, flight, landing, recovery, takeoff")
        self.assertEqual(tr["substeps"], [5, 20, 20, 20])
        starts = [i for i, c in enumerate(tr["control"]) if c == "1"]
        lengths = {(tr["stage"][i - 1] if i else "0", b - i) for i, b in zip(starts, starts[1:])}
        self.assertEqual({n for st, n in lengths if st == "0"}, {5})
        self.assertEqual({n for st, n in lengths if st != "0"}, {20})
        self.assertEqual({max(tr["bounds"][i]) for i in tr["bound"]}, {0.0, 0.15, 0.5})

    def test_a_run_without_stage_control_dt_is_caught(self):
        """The check is not vacuous: one 20 ms period everywhere misplaces the control steps."""
        bad, _, _ = transfer.check_stages(self.TRACE, self.run_without("stage_control_dt"))
        self.assertTrue(bad)
        self.assertEqual({b[1] for b in bad}, {"control"})

    def test_a_single_stance_scale_is_caught(self):
        """... and the stance scale of each stage matters: without it (1 everywhere), the
        feet-down bound of landing and recovery shows up."""
        bad, _, _ = transfer.check_stages(self.TRACE, self.run_without("stance_bound_scale"))
        self.assertTrue(bad)
        self.assertEqual({b[1] for b in bad}, {"bound"})

    def test_the_run_reads_both_keys(self):
        env, _ = transfer.run_settings(self.RUN)
        self.assertEqual(transfer.run_bound(env), (0.5, [1.0, 1.0, 1.0], [1.0, 0.0, 0.0, 0.0],
                                                   [0.3, 1.0, 1.0, 0.0]))
        self.assertEqual(transfer.run_periods(env), [0.005, 0.02, 0.02, 0.02])
        self.assertEqual(J.stage_substeps(0.02, 1e-3, transfer.run_periods(env)), [5, 20, 20, 20])


class OlderConfigs(unittest.TestCase):
    """A run written before the two keys (one stance number, no stage_control_dt) reads and
    bounds as before; bad values are refused naming the key."""

    def test_an_old_config_reads_as_before(self):
        env, _ = transfer.run_settings(os.path.join(J.ROOT, "results", "learned-landing", "pen-seed1"))
        bound = transfer.run_bound(env)
        self.assertEqual(bound, (0.5, [1.0, 1.0, 1.0], 0.0, [0.0, 1.0, 1.0, 0.0]))
        self.assertIsInstance(bound[2], float)
        self.assertIsNone(transfer.run_periods(env))
        self.assertEqual(J.stage_substeps(0.02, 1e-3, None), [20, 20, 20, 20])
        for stage in range(4):
            for touching in (False, True):
                want = 0.5 * ((0.0 if touching else 1.0) * [0.0, 1.0, 1.0, 0.0][stage])
                b = J.joint_bounds(*bound[:3], touching, bound[3][stage], stage)
                self.assertEqual(b.tolist(), [want] * 12)

    def test_one_number_equals_four_equal_ones(self):
        for stage in range(4):
            for touching in (False, True):
                one = J.joint_bounds(0.3, [1.0, 0.5, 0.25], 0.1, touching, 0.7, stage)
                four = J.joint_bounds(0.3, [1.0, 0.5, 0.25], [0.1] * 4, touching, 0.7, stage)
                self.assertEqual(one.tolist(), four.tolist())

    def test_every_committed_run_passes_the_key_check(self):
        """`check_env` refuses only what the harness cannot run: the no-MPTG ablation and the
        platform task; every other committed run (and recipe) reads."""
        import glob
        import tomllib
        refused = set()
        for f in glob.glob(os.path.join(J.ROOT, "results", "**", "config.toml"), recursive=True) + \
                glob.glob(os.path.join(J.ROOT, "assets", "train", "*.toml")):
            with open(f, "rb") as fh:
                env = tomllib.load(fh).get("env", {})
            try:
                transfer.check_env(env)
            except ValueError as e:
                refused.add(str(e).split(":")[0].split(" =")[0])
        self.assertEqual(refused, {"[env] action_mode", "[env] platform"})
        with self.assertRaisesRegex(ValueError, r"\[env\] control_dt = 0.01"):
            transfer.check_env(dict(control_dt=0.01))

    def test_bad_values_name_the_key(self):
        for env, key in ((dict(stance_bound_scale=[1.0, 0.0, 2.0, 0.0]), "stance_bound_scale[2]"),
                         (dict(stance_bound_scale=[1.0, 0.0]), "stance_bound_scale"),
                         (dict(stance_bound_scale=-0.1), "stance_bound_scale")):
            with self.assertRaisesRegex(ValueError, key.replace("[", r"\[")):
                transfer.run_bound(dict(transfer.DEFAULT_ENV, **env))
        for periods, key in (([0.005, 0.0205, 0.02, 0.02], r"stage_control_dt\[1\]"),
                             ([0.005, 0.02, 0.02, 0.0], r"stage_control_dt\[3\]"),
                             ([0.005, 0.02, 0.02], "4 periods")):
            with self.assertRaisesRegex(ValueError, key):
                transfer.run_periods(dict(transfer.DEFAULT_ENV, stage_control_dt=periods))


class FakeEngine:
    """An `Engine` that records the PD targets: feet loaded (10 N) for `stance` physics steps,
    then all in the air rising at 1 m/s."""

    effort = [33.5] * 12

    def __init__(self, stance):
        self.stance, self.n, self.targets = stance, 0, []

    def place(self, pose, roll, pitch, clearance):
        self.q = np.asarray(pose, dtype=np.float64)

    def kick(self, lin, ang):
        pass

    def step(self, targets, kp, kd):
        self.targets.append(np.asarray(targets, dtype=np.float64))
        self.n += 1

    def airborne(self):
        return self.n > self.stance

    def state(self):
        return dict(pos=[0.0, 0.0, 0.3], quat=[0.0, 0.0, 0.0, 1.0], lin_vel=[0.0, 0.0, 1.0 if self.airborne() else 0.0],
                    ang_vel=[0.0] * 3, q=self.q, qd=np.zeros(12), tau=np.zeros(12), foot_forces=self.contacts()[0],
                    rpy=(0.0, 0.0, 0.0))

    def contacts(self):
        return ([0.0] * 4 if self.airborne() else [10.0] * 4), 0, 0, False


class CalfTips(FakeEngine):
    """Feet always loaded and two non-foot contact points from step 400 on, both inside a foot
    sphere (`inside`) or not."""

    def __init__(self, inside):
        super().__init__(stance=10 ** 9)
        self.inside = inside

    def contacts(self):
        other = 2 if self.n >= 400 else 0
        return [10.0] * 4, other, other if self.inside else 0, False


class FeetInterior(unittest.TestCase):
    """`fall_ignores_feet_interior` (crates/env/tests/fall_rule.rs): our rule leaves out the
    non-foot points inside a foot sphere when the run sets it, and only then."""

    def ours(self, inside, flag):
        prior = J.Prior([0.0, 1.0, 2.0], [0.5, 0.6, 0.5], [-1.0, -1.1, -1.0], 2.0)
        s = transfer.episode_settings(dict(transfer.DEFAULT_ENV, fall_ignores_feet_interior=flag))
        return J.run_episode(CalfTips(inside), prior, "touchdown", 1.5, 1, s, time_limit=0.5)["our_fall_t"]

    def test_points_inside_the_feet_count_only_without_the_flag(self):
        self.assertIsNotNone(self.ours(True, False))
        self.assertIsNone(self.ours(True, True))
        self.assertIsNotNone(self.ours(False, True))

    def test_the_flag_is_read_and_checked(self):
        self.assertFalse(transfer.episode_settings(transfer.DEFAULT_ENV)["fall_ignores_feet_interior"])
        transfer.check_env(dict(fall_ignores_feet_interior=True))
        with self.assertRaisesRegex(ValueError, "fall_ignores_feet_interior"):
            transfer.episode_settings(dict(fall_ignores_feet_interior=1))


class TakeoffOffset(unittest.TestCase):
    """`takeoff_offset` (assets/train/offset-0.8.toml): added to the prior at every physics
    step of the takeoff stage and at no other, read from the run and checked."""

    def test_offset_only_in_takeoff(self):
        prior = J.Prior([0.0, 1.0, 2.0], [0.5, 0.6, 0.5], [-1.0, -1.1, -1.0], 2.0)
        off = [0.0, -0.075, 0.0] * 2 + [0.0] * 6
        runs = []
        for o in (None, off):
            e = FakeEngine(stance=800)  # 300 settle + 500 takeoff steps on the ground
            J.run_episode(e, prior, "touchdown", 1.5, 1, J.SETTINGS, time_limit=1.0, takeoff_offset=o)
            runs.append(np.array(e.targets[300:]))
        diff = runs[1] - runs[0]
        # takeoff lasts until the feet have been unloaded for more than 0.1 s (rising)
        self.assertTrue(np.allclose(diff[:600], off, atol=1e-12), diff[:600].max())
        self.assertEqual(float(np.abs(diff[605:]).max()), 0.0)

    def test_read_and_checked(self):
        self.assertEqual(transfer.run_offset(transfer.DEFAULT_ENV), [0.0] * 12)
        with self.assertRaisesRegex(ValueError, r"takeoff_offset\[3\]"):
            transfer.run_offset(dict(takeoff_offset=[0.0] * 3 + [float("nan")] + [0.0] * 8))
        with self.assertRaisesRegex(ValueError, "12 joint offsets"):
            transfer.run_offset(dict(takeoff_offset=[0.0] * 4))


class PdGains(unittest.TestCase):
    """A run's `[env.sim.actuation]` kp/kd (assets/train/damped-0.8.toml) reach the episode's
    PD; what the harness cannot apply is refused by name."""

    def test_default_and_the_runs_gains(self):
        self.assertEqual(transfer.run_gains({}), (J.SETTINGS["kp"], J.SETTINGS["kd"]))
        env = dict(sim=dict(actuation=dict(kp=105.0, kd=10.0,
                                           gains=[dict(joint="*_hip_joint", kp=105.0, kd=10.0)])))
        self.assertEqual(transfer.run_gains(env), (105.0, 10.0))
        s = transfer.episode_settings(env)
        self.assertEqual((s["kp"], s["kd"]), (105.0, 10.0))
        transfer.check_env(env)

    def test_the_committed_damped_run_is_read(self):
        env, _ = transfer.run_settings(os.path.join(J.ROOT, "results", "learned-damped", "seed2"))
        self.assertEqual(transfer.episode_settings(env)["kd"], 10.0)
        self.assertEqual(transfer.run_offset(env)[1], -0.095)

    def test_what_cannot_be_applied_is_named(self):
        cases = [(dict(sim=dict(dt=0.002)), r"\[env.sim\] dt"),
                 (dict(sim=dict(actuation=dict(clip_to_effort=False))), "clip_to_effort"),
                 (dict(sim=dict(actuation=dict(kd=-1.0))), "kd = -1.0"),
                 (dict(sim=dict(actuation=dict(kd=10.0, gains=[dict(joint="*_hip_joint", kp=105.0, kd=1.0)]))),
                  r"gains\[0\]")]
        for env, msg in cases:
            with self.assertRaisesRegex(ValueError, msg):
                transfer.check_env(env)


class Tracker(unittest.TestCase):
    def test_touchdown_attitude_is_recorded(self):
        t = J.Tracker(0.5, 0.1, 0.02, [0.0, 0.0])
        t.update(0.0, [0, 0, 0.27], [5, 5, 5, 5])
        for k in range(1, 200):
            t.update(k * 0.01, [0.01 * k, 0, 0.27 + 0.5 * math.sin(math.pi * k / 200)], [0, 0, 0, 0])
        t.update(2.0, [2.0, 0, 0.27], [5, 0, 0, 0], (0.01, 0.3, 0.0))
        self.assertEqual(len(t.jumps), 1)
        self.assertEqual((t.jumps[0]["touchdown_roll"], t.jumps[0]["touchdown_pitch"]), (0.01, 0.3))


class FlightProbes(unittest.TestCase):
    def test_pitch_is_read_1_s_and_2_s_after_lift_off(self):
        t = J.Tracker(0.5, 0.1, 0.02, [0.0, 0.0])
        t.update(0.0, [0, 0, 0.27], [5, 5, 5, 5])
        for k in range(1, 301):  # airborne from t = 0.01 s, pitch = t
            t.update(k * 0.01, [0, 0, 0.3 + 0.01 * k], [0, 0, 0, 0], (0.0, k * 0.01, 0.0), 0.7)
        self.assertEqual(len(t.flights), 1)
        f = t.flights[0]
        self.assertAlmostEqual(f["pitch_1s"], 1.01)
        self.assertAlmostEqual(f["pitch_2s"], 2.01)
        self.assertEqual(f["pitch_rate_1s"], 0.7)


class Table(unittest.TestCase):
    def test_our_engine_rows_come_first(self):
        """`--table --ours`: each controller's row of our engine (a touchdown_attitude JSON)
        above its rows of the other engines; an episode short of 20 jumps is not counted."""
        import tempfile
        jump = dict(liftoff_t=0.6, touchdown_t=6.0, apex_height=5.9, distance=3.2, touchdown_roll=0.0,
                    touchdown_pitch=-0.05)
        ours = dict(run="r", policy="mptg", jumps=2, episodes=[
            dict(seed=1000, fell=False, jumps=[jump, jump], flights=[dict(pitch_1s=-0.1, pitch_2s=-0.05)]),
            dict(seed=1001, fell=True, jumps=[jump], flights=[])])
        cell = dict(controller="MPTG alone", engine="pybullet", summary=transfer.summarise(
            [dict(jumps=[], flights=[dict(pitch_1s=0.4, pitch_2s=0.9)], survived_ours=False,
                  survived_plain=False, jumps_ours=0, jumps_plain=0, residual_rms=0.0)], 2))
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
            json.dump(ours, f)
        try:
            rows = transfer.table(dict(cells=[cell]), [transfer.ours_cell(f.name)]).splitlines()[2:]
        finally:
            os.unlink(f.name)
        self.assertTrue(rows[0].startswith("| MPTG alone | ours | 1/2 | — |"), rows[0])
        self.assertIn("-0.100 / -0.050", rows[0])
        self.assertTrue(rows[1].startswith("| MPTG alone | pybullet | 0/1 | 0/1 |"), rows[1])
        self.assertIn("+0.400 / +0.900", rows[1])


class PitchRateColumn(unittest.TestCase):
    def test_the_spin_is_shown_when_the_grid_holds_it(self):
        """A grid whose summaries hold the first flight's pitch rate gets its column (mean ±
        std over episodes); grids written before it (the committed tables) do not."""
        eps = [dict(jumps=[], flights=[dict(pitch_1s=0.4, pitch_2s=0.9, pitch_rate_1s=r, z_1s=4.0, vz_1s=vz)],
                    survived_ours=False, survived_plain=False, jumps_ours=0, jumps_plain=0, residual_rms=0.0)
               for r, vz in ((0.4, 1.633), (0.6, -1.0))]
        cell = dict(controller="MPTG alone", engine="pybullet", summary=transfer.summarise(eps, 2))
        lines = transfer.table(dict(cells=[cell])).splitlines()
        self.assertTrue(lines[0].endswith("| flight 1: pitch rate 1 s after lift-off (rad/s) "
                                          "| flight 1: ballistic apex from 1 s (m) |"), lines[0])
        self.assertEqual(lines[1].count("|---"), 15)
        # apexes 4 + 1.633²/(2·1.633) = 4.8165 (rising) and 4 (falling already)
        self.assertTrue(lines[2].endswith("| +0.500 ± 0.100 | 4.408 |"), lines[2])
        del cell["summary"]["ballistic_apex_1"]
        self.assertNotIn("pitch rate", transfer.table(dict(cells=[cell])))


class Labels(unittest.TestCase):
    def test_a_snapshot_is_named_by_its_run_seed_and_step(self):
        self.assertEqual(transfer.label("/work/runs-push/push-blend-0.8/seed0/policies/policy-0000250880.safetensors"),
                         "push-blend-0.8 seed0, step 250880")
        self.assertEqual(transfer.label("../runs-push/push-blend-0.8/seed0/policy.safetensors"), "push-blend-0.8 seed0")


class CommittedTables(unittest.TestCase):
    """`--table` rewrites the committed tables from their committed JSONs."""

    def test_tables_are_reproduced(self):
        t = os.path.join(J.ROOT, "results", "transfer")
        with open(os.path.join(t, "table.md")) as f:
            self.assertEqual(transfer.table(J.load_json(os.path.join(t, "transfer.json"))), f.read())
        d = os.path.join(t, "landing")
        ours = [transfer.ours_cell(os.path.join(d, f"ours-{n}.json"))
                for n in ("mptg", "pen-seed0", "pen-seed1", "pen-seed2")]
        grids = [J.load_json(os.path.join(d, f"{n}.json")) for n in ("pybullet", "mujoco")]
        with open(os.path.join(d, "table.md")) as f:
            self.assertEqual(transfer.table(grids, ours), f.read())
        d = os.path.join(t, "push")
        ours = [transfer.ours_cell(os.path.join(d, f"ours-{n}.json"))
                for n in ("mptg", "push-blend-0.8-last", "push-blend-0.8-fast-last", "push-blend-0.8-0000250880",
                          "push-blend-0.8-fast-0000250880")]
        with open(os.path.join(d, "table.md")) as f:
            self.assertEqual(transfer.table(J.load_json(os.path.join(d, "grid.json")), ours), f.read())
        ours = [transfer.ours_cell(os.path.join(d, f"ours-{n}.json"))
                for n in ("mptg-push-hold-0.1", "push-hold-0.8-last", "push-hold-0.1-last")]
        with open(os.path.join(d, "hold-table.md")) as f:
            self.assertEqual(transfer.table(J.load_json(os.path.join(d, "hold.json")), ours), f.read())
        ours = [transfer.ours_cell(os.path.join(d, f"ours-{n}.json"))
                for n in ("mptg-offset-0.8-init", "offset-0.8-init-last", "offset-0.8-last", "offset-0.8-seed1-last", "offset-0.8-seed2-last")]
        grids = [J.load_json(os.path.join(d, f"{n}.json")) for n in ("offset-init", "offset", "offset-seed1", "offset-seed2")]
        with open(os.path.join(d, "offset-table.md")) as f:
            self.assertEqual(transfer.table(grids, ours), f.read())


class Regressions(unittest.TestCase):
    def test_pybullet_jump_20_jumps_time_limit(self):
        """`pybullet_jump.py --jumps 20` stopped at 16 jumps: its limit (jumps + 2)·T + 10
        ignored the touchdown clock's hold in flight. The limit must cover 20 cycles as long
        as the committed fixture's (touchdown to touchdown) plus the first lift-off."""
        fx = J.load_json(os.path.join(FIXTURES, "jump_pb_splay.json"))
        period = fx["main_points"]["period"]
        tds = [j["touchdown_t"] for j in fx["jumps"]]
        cycle = max(b - a for a, b in zip(tds, tds[1:]))
        need = tds[0] + 19 * cycle
        old = (20 + 2) * period + 10.0
        self.assertLess(old, need, "the fixture no longer shows the bug's cause")
        self.assertGreaterEqual(pybullet_jump.time_limit(20, period), need)


@unittest.skipUnless(os.path.exists(LUNAR_LEAP) or os.environ.get("CI"), "needs target/release/lunar-leap")
class ContactProbes(unittest.TestCase):
    """The pyramidal-cone probes set what they name, and the default grid leaves them out."""

    def test_the_default_grid_is_the_four_engines(self):
        self.assertEqual(E.ENGINES, ["pybullet", "mujoco-default", "mujoco-elliptic", "mujoco-stiff"])

    def test_noslip_and_friction_scale(self):
        mu = J.SETTINGS["friction"]
        base, _ = E.mujoco_model(J.SETTINGS, "default")
        noslip, _ = E.mujoco_model(J.SETTINGS, "noslip")
        wide, _ = E.mujoco_model(J.SETTINGS, "mu1.41")
        self.assertEqual(base.opt.noslip_iterations, 0)
        self.assertEqual(noslip.opt.noslip_iterations, 10)
        self.assertEqual(wide.opt.cone, base.opt.cone)
        np.testing.assert_allclose(base.geom_friction[:, 0], mu)
        np.testing.assert_allclose(noslip.geom_friction[:, 0], mu)
        np.testing.assert_allclose(wide.geom_friction[:, 0], mu * math.sqrt(2.0))

    def test_probes_are_engines_by_name(self):
        self.assertIsInstance(E.make_engine("mujoco-noslip", J.SETTINGS), E.MuJoCoA1)
        with self.assertRaisesRegex(ValueError, "mujoco-nope"):
            E.make_engine("mujoco-nope", J.SETTINGS)


class MuJoCoJumps(unittest.TestCase):
    """MPTG alone's first jump in MuJoCo (elliptic cone) against the PyBullet fixture."""

    def test_first_jump_matches_pybullet(self):
        prior = J.Prior.from_file(SPLAY, LUNAR_LEAP)
        _, points = J.read_main_points(SPLAY)
        e = E.make_engine("mujoco-elliptic", J.SETTINGS)
        out = J.run_episode(e, prior, "touchdown", points[J.PRE_LANDING_POINT]["t"], 1, J.SETTINGS)
        fx = J.load_json(os.path.join(FIXTURES, "jump_pb_splay.json"))["jumps"][0]
        j = out["jumps"][0]
        print(f"MuJoCo elliptic jump 1: apex {j['apex_height']:.4f} (PyBullet {fx['apex_height']:.4f}) m, "
              f"lift-off {j['liftoff_t']:.3f} ({fx['liftoff_t']:.3f}) s, touchdown pitch "
              f"{j['touchdown_pitch']:+.3f} ({fx['touchdown_pitch']:+.3f}) rad")
        self.assertLess(abs(j["apex_height"] / fx["apex_height"] - 1.0), 0.05)
        self.assertLess(abs(j["liftoff_t"] - fx["liftoff_t"]), 0.015)
        self.assertIsNone(out["plain_fall_t"])


@unittest.skipUnless(os.path.exists(LUNAR_LEAP) or os.environ.get("CI"), "needs target/release/lunar-leap")
class PriorTargetsMatchOurs(unittest.TestCase):
    """The harness's prior (the `mptg show` table, linear in τ, with the velocity feedforward)
    gives our JumpEnv's PD targets: the splayed pchip push of sustained-r3 (learned landing)
    and the plane prior (PPO)."""

    def test_targets(self):
        for name, run in (("trace_pen_seed1.json", "results/learned-landing/pen-seed1"),
                          ("trace_ppo_seed0.json", "results/ppo-plane/seed0")):
            worst, n = transfer.check_targets(os.path.join(FIXTURES, "transfer", name),
                                              os.path.join(J.ROOT, run), LUNAR_LEAP)
            print(f"{name}: PD targets within {worst:.1e} rad over {n} control steps")
            self.assertGreater(n, 40)
            self.assertLess(worst, 1e-4)


@unittest.skipUnless(os.path.exists(LUNAR_LEAP) or os.environ.get("CI"), "needs target/release/lunar-leap")
class LandingPolicyInAnEngine(unittest.TestCase):
    """`run_episode` applies `stage_bound_scale`: a learned-landing policy's residual is zero on
    the ground and in takeoff and recovery, and acts in flight (MuJoCo, elliptic cone)."""

    def test_residual_only_while_airborne(self):
        run = os.path.join(J.ROOT, "results", "learned-landing", "pen-seed1")
        env, mp = transfer.run_settings(run)
        prior = J.Prior.from_file(mp, LUNAR_LEAP)
        _, points = J.read_main_points(mp)
        policy = J.Policy(os.path.join(run, "policy.safetensors"))
        e = E.make_engine("mujoco-elliptic", J.SETTINGS)
        log = []
        try:
            out = J.run_episode(e, prior, "touchdown", points[J.PRE_LANDING_POINT]["t"], 1, J.SETTINGS,
                                policy, transfer.run_bound(env), env.get("reset", {}), 1000,
                                stages=env.get("stages"), log=log)
        finally:
            e.close()
        self.assertEqual(len(out["jumps"]), 1)
        stages = {r["stage"] for r in log}
        self.assertTrue({0, 1, 2} <= stages, stages)
        for r in log:
            if r["stage"] in (0, 3) or r["touching"]:
                self.assertEqual(r["residual"], 0.0, r)
        self.assertGreater(max(r["residual"] for r in log if r["stage"] == 1), 0.0)


@unittest.skipUnless(os.path.exists(LUNAR_LEAP) or os.environ.get("CI"), "needs target/release/lunar-leap")
class PushPolicyInAnEngine(unittest.TestCase):
    """`run_episode` applies both keys in an engine (MuJoCo, elliptic cone): control steps of 5
    physics steps in takeoff and 20 elsewhere, a residual within ±0.15 rad in takeoff, ±0.5
    rad airborne, zero feet down outside takeoff and in recovery."""

    def test_periods_and_bounds_per_stage(self):
        run = os.path.join(FIXTURES, "transfer", "push-fast")
        env, mp = transfer.run_settings(run)
        prior = J.Prior.from_file(mp, LUNAR_LEAP)
        _, points = J.read_main_points(mp)
        policy = J.Policy(os.path.join(J.ROOT, "results", "learned-landing", "pen-seed1", "policy.safetensors"))
        e = E.make_engine("mujoco-elliptic", J.SETTINGS)
        log = []
        try:
            out = J.run_episode(e, prior, "touchdown", points[J.PRE_LANDING_POINT]["t"], 1, J.SETTINGS,
                                policy, transfer.run_bound(env), env.get("reset", {}), 1000,
                                stages=env.get("stages"), log=log, stage_control_dt=transfer.run_periods(env))
        finally:
            e.close()
        self.assertEqual(len(out["jumps"]), 1)
        self.assertTrue({0, 1, 2} <= {r["stage"] for r in log})
        for a, b in zip(log, log[1:]):
            self.assertAlmostEqual(b["t"] - a["t"], 0.005 if a["stage"] == 0 else 0.02, places=9)
            self.assertEqual(a["substeps"], 5 if a["stage"] == 0 else 20)
        for r in log:
            limit = 0.15 if r["stage"] == 0 else 0.0 if r["stage"] == 3 or r["touching"] else 0.5
            self.assertLessEqual(r["residual"], limit + 1e-12, r)
        self.assertGreater(max(r["residual"] for r in log if r["stage"] == 0), 0.0)
        self.assertGreater(max(r["residual"] for r in log if r["stage"] == 1), 0.15)


@unittest.skipUnless(os.path.exists(LUNAR_LEAP) or os.environ.get("CI"), "needs target/release/lunar-leap")
class HeldPushInAnEngine(unittest.TestCase):
    """`hold_residual_in_stage = [true, false, false, false]` (assets/train/push-hold-0.8.toml):
    one residual per takeoff stage, that of its first control step, in MuJoCo (elliptic)."""

    def test_one_residual_per_takeoff(self):
        run = os.path.join(FIXTURES, "transfer", "push-fast")
        env, mp = transfer.run_settings(run)
        env["hold_residual_in_stage"] = [True, False, False, False]
        prior = J.Prior.from_file(mp, LUNAR_LEAP)
        _, points = J.read_main_points(mp)
        policy = J.Policy(os.path.join(J.ROOT, "results", "learned-landing", "pen-seed1", "policy.safetensors"))
        e = E.make_engine("mujoco-elliptic", J.SETTINGS)
        log = []
        try:
            J.run_episode(e, prior, "touchdown", points[J.PRE_LANDING_POINT]["t"], 1, J.SETTINGS, policy,
                          transfer.run_bound(env), env.get("reset", {}), 1000, stages=env.get("stages"), log=log,
                          stage_control_dt=transfer.run_periods(env), hold_residual_in_stage=transfer.run_hold(env))
        finally:
            e.close()
        takeoff = [r for r in log if r["stage"] == 0]
        self.assertGreater(len(takeoff), 100)
        self.assertFalse(takeoff[0]["held"])
        self.assertTrue(all(r["held"] for r in takeoff[1:]))
        self.assertEqual({r["residual"] for r in takeoff}, {takeoff[0]["residual"]})
        self.assertGreater(takeoff[0]["residual"], 0.0)
        self.assertFalse(any(r["held"] for r in log if r["stage"] != 0))
        with self.assertRaisesRegex(ValueError, "hold_residual_in_stage"):
            transfer.run_hold(dict(hold_residual_in_stage=[1, 0, 0, 0]))


if __name__ == "__main__":
    unittest.main()
