"""Tests of the ablation study's runner and report.

    python3 -m unittest scripts/research/test_ablations.py

The unit tests need only the standard library. `SmokeTest` needs the release binary
(target/release/lunar-leap), ray, numpy and matplotlib (scripts/research/requirements.txt): it
runs `ablations.py --smoke` on the local backend (one run trained halfway first, so the sweep
resumes it) and on a Ray instance it starts and stops, checks that both backends produce the
same bytes, then runs report.py.
"""

import contextlib
import io
import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import tomllib
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import ablations  # noqa: E402
import claims as claims_mod  # noqa: E402
import experiment_spec  # noqa: E402
import headroom  # noqa: E402
import interval  # noqa: E402
import run_state  # noqa: E402
import splay_table  # noqa: E402
import study_data  # noqa: E402
import tables  # noqa: E402

ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
SPEC = os.path.join(ROOT, "assets", "experiments", "paper.toml")
HEIGHT_SPEC = os.path.join(ROOT, "assets", "experiments", "learned-height.toml")
BIN = os.path.join(ROOT, "target", "release", "lunar-leap")
RAY_START_SECONDS = 120
# The Ray head's dashboard process (started even with --include-dashboard=false, for its
# UsageStatsHead module) asks the cloud metadata services (169.254.169.254,
# metadata.google.internal) which cloud it runs on, and with usage stats off still posts a
# "disabled" report to usage-stats.ray.io (ray/dashboard/modules/usage_stats/usage_stats_head.py,
# Ray 2.60). Those requests go through `requests`, which honours these variables: through a proxy
# on a closed loopback port they fail at once, nothing leaves the machine, and Ray's own traffic
# to 127.0.0.1 (gRPC also reads them) bypasses it.
NO_OUTBOUND_HTTP = {
    k: v
    for name, v in [
        ("http_proxy", "http://127.0.0.1:9"),
        ("https_proxy", "http://127.0.0.1:9"),
        ("no_proxy", "127.0.0.1,localhost,::1"),
    ]
    for k in (name, name.upper())
}


class IntervalTest(unittest.TestCase):
    def test_t_quantiles_match_the_tables(self):
        # two-sided 95 % critical values of Student's t
        for df, t in [(1, 12.706205), (2, 4.302653), (4, 2.776445), (9, 2.262157), (30, 2.042272)]:
            self.assertAlmostEqual(interval.t_quantile(0.975, df), t, places=5)

    def test_t_cdf_is_symmetric_and_inverts_the_quantile(self):
        for df in (1, 3, 7):
            for p in (0.05, 0.3, 0.9):
                q = interval.t_quantile(p, df)
                self.assertAlmostEqual(interval.t_cdf(q, df), p, places=9)
                self.assertAlmostEqual(interval.t_cdf(-q, df), 1.0 - p, places=9)

    def test_mean_interval(self):
        iv = interval.mean_interval([1.0, 2.0, 3.0])
        self.assertEqual(iv["n"], 3)
        self.assertAlmostEqual(iv["mean"], 2.0)
        self.assertAlmostEqual(iv["half_width"], 4.302653 * 1.0 / 3**0.5, places=5)
        one = interval.mean_interval([5.0, None])
        self.assertEqual((one["mean"], one["half_width"], one["n"]), (5.0, None, 1))
        self.assertIsNone(interval.mean_interval([])["mean"])


class SpecTest(unittest.TestCase):
    def setUp(self):
        self.spec = experiment_spec.load(SPEC, ROOT)
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_merge_is_key_by_key(self):
        base = {
            "a": 1,
            "env": {"x": 1, "reward": {"kind": "multistage", "alpha": 0.3}},
            "l": [1, 2],
        }
        over = {"env": {"reward": {"kind": "generic"}}, "l": [3]}
        self.assertEqual(
            experiment_spec.merge(base, over),
            {"a": 1, "env": {"x": 1, "reward": {"kind": "generic", "alpha": 0.3}}, "l": [3]},
        )
        self.assertEqual(base["env"]["reward"]["kind"], "multistage")  # inputs unchanged

    def test_the_paper_spec_plans_every_variant_task_and_seed(self):
        runs = experiment_spec.plan(self.spec, self.tmp)
        names = [v.name for v in self.spec.variants]
        self.assertEqual(
            names, ["3m-drl", "baseline-sac", "no-mptg", "no-multistage", "no-sharing"]
        )
        # both-task variants: one run per seed; separate ones: one per task and seed
        self.assertEqual(len(runs), 3 * 3 + 2 * 2 * 3)
        by = {(r.variant, r.task, r.seed): r for r in runs}
        base = by[("3m-drl", "both", 0)].config
        sac = by[("baseline-sac", "plane", 1)].config
        self.assertEqual((sac["task"], sac["seed"], sac["buffer_size"]), ("plane", 1, 1000000))
        self.assertEqual(sac["env"]["action_mode"], "no_mptg")
        self.assertEqual(sac["env"]["reward"]["kind"], "generic")
        self.assertEqual(sac["total_steps"] * 2, base["total_steps"])
        self.assertEqual(by[("no-mptg", "both", 2)].config["env"]["action_mode"], "no_mptg")
        self.assertNotIn("reward", by[("no-mptg", "both", 2)].config["env"])
        self.assertEqual(
            by[("no-multistage", "both", 0)].config["env"]["reward"], {"kind": "generic"}
        )
        self.assertEqual(by[("no-sharing", "platform", 0)].config["task"], "platform")
        self.assertTrue(runs[0].eval["best"])  # the kept best policy, as `reproduce`
        # the base's [env] keys survive the overrides
        self.assertEqual(sac["env"]["reset"], base["env"]["reset"])

    def test_the_learned_height_spec_is_the_ppo_recipe_with_one_change_each(self):
        spec = experiment_spec.load(HEIGHT_SPEC, ROOT)
        runs = experiment_spec.plan(spec, self.tmp)
        # one task, four variants, three seeds; no sharing variant (nothing to unshare)
        self.assertEqual(len(runs), 4 * 3)
        by = {(r.variant, r.seed): r.config for r in runs}
        with open(os.path.join(ROOT, "assets", "train", "height-blend-0.1.toml"), "rb") as f:
            recipe = tomllib.load(f)
        # 3M-DRL is the recipe itself (the budget restates its own values)
        self.assertEqual(by[("3m-drl", 1)], {**recipe, "seed": 1})
        for (variant, _), cfg in by.items():
            self.assertNotIn("learning_starts", cfg)  # PPO: no SAC budget keys
            self.assertEqual(cfg["env"]["randomisation"], recipe["env"]["randomisation"])
            self.assertEqual(cfg["env"]["stage_bound_scale"], [0.0, 1.0, 1.0, 0.0])
        self.assertEqual(by[("no-mptg", 0)]["env"]["action_mode"], "no_mptg")
        self.assertNotIn("reward", by[("no-mptg", 0)]["env"])
        self.assertEqual(by[("no-multistage", 2)]["env"]["reward"], {"kind": "generic"})
        self.assertNotIn("action_mode", by[("no-multistage", 2)]["env"])
        self.assertEqual(by[("baseline", 0)]["env"]["action_mode"], "no_mptg")
        self.assertEqual(by[("baseline", 0)]["env"]["reward"], {"kind": "generic"})
        # the last policy, tested without the training kick
        self.assertFalse(runs[0].eval["best"])
        self.assertEqual(runs[0].eval["settings"], {"randomisation": {"pitch_kick": 0.0}})

    def test_eval_settings_are_written_and_handed_to_eval(self):
        spec = experiment_spec.load(HEIGHT_SPEC, ROOT)
        run = experiment_spec.plan(spec, self.tmp, variants=["no-mptg"], seeds=[0])[0]
        job, state = ablations.job_of("/bin/lunar-leap", run)
        self.assertEqual(state, "fresh")
        writes = {os.path.basename(s["path"]): s["text"] for s in job["steps"] if s["kind"] == "write"}
        text = writes[ablations.EVAL_SETTINGS]
        self.assertEqual(tomllib.loads(text), {"randomisation": {"pitch_kick": 0.0}})
        argv = [s for s in job["steps"] if s.get("what") == "eval"][0]["argv"]
        at = argv.index("--settings")
        self.assertEqual(argv[at + 1], os.path.join(run.dir, ablations.EVAL_SETTINGS))
        self.assertNotIn("--best", argv)
        # written before eval runs
        kinds = [s.get("what", os.path.basename(s.get("path", ""))) for s in job["steps"]]
        self.assertLess(kinds.index(ablations.EVAL_SETTINGS), kinds.index("eval"))
        # the paper's spec has no eval settings: no --settings
        paper = experiment_spec.plan(self.spec, self.tmp, seeds=[0])[0]
        job, _ = ablations.job_of("/bin/lunar-leap", paper)
        argv = [s for s in job["steps"] if s.get("what") == "eval"][0]["argv"]
        self.assertNotIn("--settings", argv)

    def test_written_configs_read_back_equal(self):
        for run in experiment_spec.plan(self.spec, self.tmp, smoke=True):
            text = experiment_spec.to_toml(run.config)
            self.assertEqual(tomllib.loads(text), run.config, run.name)
            self.assertEqual(run.total_steps, self.spec.smoke["train"]["total_steps"])

    def write_spec(self, text):
        path = os.path.join(self.tmp, "spec.toml")
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_bad_specs_name_the_culprit(self):
        head = "seeds = [0]\n[budget.both]\n[budget.single]\n"
        cases = {
            '[variants.a]\nbase = "assets/train/3m-drl.toml"\ntrain = "alone"\n': "`train`",
            '[variants.a]\nbase = "nowhere.toml"\ntrain = "both"\n': "nowhere.toml",
            '[variants.a]\nbase = "assets/train/3m-drl.toml"\ntrain = "both"\n'
            "[variants.a.overrides]\nseed = 3\n": "`seed`",
            '[variants.a]\nbase = "assets/train/3m-drl.toml"\ntrain = "both"\nbudget = 1\n': (
                "budget"
            ),
            '[eval]\nsettings = 0.05\n[variants.a]\nbase = "assets/train/3m-drl.toml"\n'
            'train = "both"\n': "`settings`",
        }
        for body, culprit in cases.items():
            with self.assertRaises(experiment_spec.SpecError) as e:
                experiment_spec.load(self.write_spec(head + body), ROOT)
            self.assertIn(culprit, str(e.exception))
        with self.assertRaises(experiment_spec.SpecError) as e:
            experiment_spec.load(
                self.write_spec(
                    'seeds = []\n[variants.a]\nbase = "assets/train/3m-drl.toml"\ntrain = "both"\n'
                ),
                ROOT,
            )
        self.assertIn("seeds", str(e.exception))

    def test_bad_claims_and_paper_figures_name_the_culprit(self):
        head = "seeds = [0]\n[budget.both]\n[budget.single]\n"
        variant = '[variants.a]\nbase = "assets/train/3m-drl.toml"\ntrain = "both"\n'
        claim = '[[claims]]\ntext = "x"\n'
        cases = {
            claim + 'kind = "wins"\nvariant = "a"\n': "`kind`",
            claim + 'kind = "best"\nvariant = "z"\ntask = "plane"\n': "'z'",
            claim + 'kind = "best"\nvariant = "a"\n': "`task`",
            claim + 'kind = "best"\nvariant = "a"\ntask = "moon"\n': "'moon'",
            claim + 'kind = "lower"\nvariant = "a"\nthan = "a"\ntask = "plane"\nbelow = 2\n': (
                "`below`"
            ),
            claim + 'kind = "checkpoints"\nvariant = "a"\ntask = "platform"\n'
            "expect = { landed = true }\n": "`expect`",
            claim + 'kind = "fails"\nvariant = "a"\ntasks = ["plane"]\nextra = 1\n': "extra",
        }
        for body, culprit in cases.items():
            with self.assertRaises(experiment_spec.SpecError) as e:
                experiment_spec.load(self.write_spec(head + body + variant), ROOT)
            self.assertIn(culprit, str(e.exception))
            self.assertIn("[[claims]] #1", str(e.exception))
        for paper, culprit in {
            "plane = { height = 2.0 }": "height",
            'plane = { mean_jump_height = "2" }': "mean_jump_height",
            "platform = { jumped_off = 1 }": "jumped_off",
            "moon = {}": "moon",
        }.items():
            with self.assertRaises(experiment_spec.SpecError) as e:
                experiment_spec.load(
                    self.write_spec(head + variant + "[variants.a.paper]\n" + paper + "\n"), ROOT
                )
            self.assertIn(culprit, str(e.exception))


class RunStateTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def touch(self, name, text=""):
        with open(os.path.join(self.dir, name), "w") as f:
            f.write(text)

    def test_fresh_resume_done_and_past_budget(self):
        self.assertEqual(run_state.train_state(self.dir, 100), "fresh")
        self.touch(run_state.CHECKPOINT)
        self.assertEqual(run_state.train_state(self.dir, 100), "resume")
        self.touch(run_state.DONE, json.dumps({"total_steps": 50}))
        self.assertEqual(run_state.train_state(self.dir, 100), "resume")  # budget raised
        self.assertEqual(run_state.train_state(self.dir, 50), "done")
        with self.assertRaises(run_state.RunStateError) as e:
            run_state.train_state(self.dir, 40)
        self.assertIn("50 steps", str(e.exception))

    def test_eval_is_current_only_for_the_same_arguments_and_budget(self):
        args = {"episodes": 2, "jumps": 3, "seed": 1000, "plots": True, "best": True}
        self.touch(run_state.METRICS, "{}")
        self.assertFalse(run_state.eval_current(self.dir, args, 50))
        self.touch(run_state.EVAL_DONE, json.dumps(run_state.eval_record(args, 50)))
        self.assertTrue(run_state.eval_current(self.dir, args, 50))
        self.assertFalse(run_state.eval_current(self.dir, {**args, "jumps": 20}, 50))
        self.assertFalse(run_state.eval_current(self.dir, args, 60))

    def test_checkpoint_step_reads_the_last_timing_row(self):
        self.assertEqual(run_state.checkpoint_step(self.dir), 0)
        self.touch(run_state.TIMING, "step,charts/sps,wall_seconds\n500,1,0.1\n1000,2,0.2\n")
        self.assertEqual(run_state.checkpoint_step(self.dir), 1000)


class OwnStepsTest(unittest.TestCase):
    def test_alternating_tasks_count_their_own_steps(self):
        # task 0 runs steps 0-100, task 1 101-250, task 0 again from 250
        rows = [(100, 0, "charts/episode_length", 100.0), (250, 1, "charts/episode_length", 150.0)]
        plane = study_data.own_steps(rows, 0, 2, 1)
        platform = study_data.own_steps(rows, 1, 2, 1)
        self.assertEqual([plane(s) for s in (50, 100, 200, 300)], [50, 100, 100, 150])
        self.assertEqual([platform(s) for s in (50, 100, 200, 300)], [0, 0, 100, 150])
        single = study_data.own_steps(rows[:1], 0, 1, 1)
        self.assertEqual(single(400), 400)


def jump_summary(height, distance, falls, episodes=10, **checkpoints):
    return {
        "mean_jump_height": height,
        "jump_height_std": 0.1 * height if height else None,
        "mean_jump_distance": distance,
        "jump_distance_std": 0.2,
        "mean_jumps": 4.0,
        "episodes": episodes,
        "falls": falls,
        **checkpoints,
    }


class TablesTest(unittest.TestCase):
    """summary.json and the tables of a made-up study: 3 seeds of one variant, one of another."""

    def setUp(self):
        self.plan = {
            "name": "t",
            "smoke": False,
            "seeds": [0, 1, 2],
            "tasks": ["plane", "platform"],
            "variants": [
                {"name": "a", "label": "A", "train": "both"},
                {"name": "b", "label": "B", "train": "separate"},
            ],
        }
        rec = lambda seed, task, jump: study_data.SeedRecord(  # noqa: E731
            seed, "", "both", 0, 2, {"name": task, "mean_return": 1.0, "jump": jump}, {}
        )
        plat = dict(landed_on_platform=9, jumped_off=5, kept_jumping=1)
        self.records = {
            "a": {
                "plane": [
                    rec(s, "plane", jump_summary(h, 2 * h, s))
                    for s, h in [(0, 1.0), (1, 2.0), (2, 3.0)]
                ],
                "platform": [
                    rec(s, "platform", jump_summary(1.0, 1.0, 1, **plat)) for s in (0, 1, 2)
                ],
            },
            "b": {"plane": [rec(0, "plane", jump_summary(None, None, 10))], "platform": []},
        }
        self.missing = {
            "a": {"plane": [], "platform": []},
            "b": {"plane": [1, 2], "platform": [0, 1, 2]},
        }
        self.summary = tables.summarize(self.plan, self.records, self.missing)

    def test_intervals_over_seeds_and_counts_over_episodes(self):
        a = self.summary["a"]["plane"]["policy"]
        self.assertAlmostEqual(a["mean_jump_height"]["mean"], 2.0)
        self.assertAlmostEqual(a["mean_jump_height"]["half_width"], 4.302653 / 3**0.5, places=5)
        for got, want in zip(a["jump_height_variance"]["values"], [0.01, 0.04, 0.09], strict=True):
            self.assertAlmostEqual(got, want)  # (0.1 h)^2, the seed's std squared
        self.assertEqual(a["falls"], {"count": 0 + 1 + 2, "episodes": 30})
        p = self.summary["a"]["platform"]["policy"]
        self.assertEqual((p["landed_on_platform"]["count"], p["kept_jumping"]["count"]), (27, 3))
        b = self.summary["b"]["plane"]
        self.assertEqual((b["seeds"], b["missing_seeds"]), ([0], [1, 2]))
        self.assertEqual(b["policy"]["seeds_without_jumps"], 1)

    def test_paper_rows_and_the_prior_alone_follow_the_variants(self):
        plan = dict(self.plan)
        plan["variants"] = [
            {**self.plan["variants"][0], "name": "3m-drl",
             "paper": {"plane": {"mean_jump_height": 2.0012, "jump_height_std": 0.0575},
                       "platform": {"landed_on_platform": True, "jumped_off": False}}},
            self.plan["variants"][1],
        ]
        records = {"3m-drl": self.records["a"], "b": self.records["b"]}
        for recs in records["3m-drl"].values():
            for r in recs:
                r.report["mptg_only"] = jump_summary(2.5, 3.0, 0, completed=10)
        summary = tables.summarize(
            plan, records, {"3m-drl": self.missing["a"], "b": self.missing["b"]}
        )
        t2 = tables.table2(plan, summary, None)
        self.assertIn("| A (paper) | one run | 2.0012 | 0.0575 | 0.0033 | – |", t2)
        self.assertIn("| MPTG alone (same episodes) | 3 | 2.500 ± 0.000 |", t2)
        self.assertIn("| 30 / 30 (100 %) |", t2)
        t3 = tables.table3(plan, summary, None)
        self.assertIn("| A (paper) | one run | ✓ | ✗ | – | – |", t3)
        for r in records["3m-drl"]["plane"] + records["3m-drl"]["platform"]:
            del r.report["mptg_only"]

    def test_tables_list_every_variant_with_its_cells(self):
        t2 = tables.table2(self.plan, self.summary, None)
        self.assertIn("| A | 3 | 2.000 ± 2.484 |", t2)
        self.assertIn("| 3 / 30 (10 %) |", t2)
        self.assertIn("| B | 1 (missing 1, 2) | — |", t2)
        self.assertNotIn("SMOKE", t2)
        t3 = tables.table3(self.plan, self.summary, None)
        self.assertIn(
            "| A | 3 | 27 / 30 (90 %) | 15 / 30 (50 %) | 3 / 30 (10 %) | 3 / 30 (10 %) |", t3
        )
        self.assertIn("| B | 0 (missing 0, 1, 2) | — | — | — | — |", t3)


    def test_the_evaluation_line_names_the_eval_settings(self):
        args = {"episodes": 10, "jumps": 20, "seed": 1000, "best": False}
        t2 = tables.table2(self.plan, self.summary, args)
        self.assertIn("--seed 1000` per run (deterministic policy, the last;", t2)
        kick = {"randomisation": {"pitch_kick": 0.0}}
        t2 = tables.table2(self.plan, self.summary, {**args, "settings": kick})
        self.assertIn(
            '--seed 1000 --settings S` (S = `{"randomisation": {"pitch_kick": 0.0}}`) per run', t2
        )


def entry(height, distance, completed=None, episodes=30, **checkpoints):
    """A summary.json entry with these seed-mean figures and counts."""
    iv = lambda x: {"mean": x, "half_width": None, "n": 1, "values": [x]}  # noqa: E731
    policy = {"mean_jump_height": iv(height), "mean_jump_distance": iv(distance)}
    if completed is not None:
        policy["completed"] = {"count": completed, "episodes": episodes}
    for k, n in checkpoints.items():
        policy[k] = {"count": n, "episodes": episodes}
    return {"seeds": [0, 1, 2], "policy": policy}


class ClaimsTest(unittest.TestCase):
    def setUp(self):
        self.plan = {
            "name": "t",
            "seeds": [0, 1, 2],
            "variants": [{"name": n, "label": n.upper()} for n in ("full", "abl", "low")],
        }
        self.summary = {
            "full": {"plane": entry(2.1, 3.3, 30), "platform": entry(1.5, 1.3, kept_jumping=30)},
            "abl": {"plane": entry(None, None, 0), "platform": entry(0.2, 0.1, kept_jumping=20)},
            "low": {"plane": entry(1.2, 3.4, 30)},
        }

    def verdicts(self, *claims):
        plan = {**self.plan, "claims": list(claims)}
        return [v["verdict"] for v in claims_mod.evaluate(plan, self.summary)]

    def test_each_rule_holds_fails_or_waits(self):
        best = {"text": "t", "kind": "best", "variant": "full", "task": "plane"}
        # "low" jumps farther (3.4 > 3.3): best needs height and distance
        self.assertEqual(self.verdicts(best), [claims_mod.FAILS])
        self.summary["low"]["plane"] = entry(1.2, 3.0, 30)
        self.assertEqual(self.verdicts(best), [claims_mod.HOLDS])
        fails = {"text": "t", "kind": "fails", "variant": "abl", "tasks": ["plane", "platform"]}
        # 20 of 30 platform episodes kept jumping: a majority, so it did not fail there
        self.assertEqual(self.verdicts(fails), [claims_mod.FAILS])
        self.summary["abl"]["platform"] = entry(0.2, 0.1, kept_jumping=14)
        self.assertEqual(self.verdicts(fails), [claims_mod.HOLDS])
        lower = {"text": "t", "kind": "lower", "variant": "low", "than": "full",
                 "task": "plane", "below": 0.5}
        self.assertEqual(self.verdicts(lower), [claims_mod.FAILS])  # 1.2 > 0.5 x 2.1
        lower_abl = {**lower, "variant": "abl"}
        self.assertEqual(self.verdicts(lower_abl), [claims_mod.HOLDS])  # no jump at all
        cp = {"text": "t", "kind": "checkpoints", "variant": "full", "task": "platform",
              "expect": {"kept_jumping": False}}
        self.assertEqual(self.verdicts(cp), [claims_mod.FAILS])
        cp["expect"] = {"kept_jumping": True}
        self.assertEqual(self.verdicts(cp), [claims_mod.HOLDS])
        # a variant not evaluated on the task leaves the claim undecided
        cp["variant"] = "low"
        self.assertEqual(self.verdicts(cp), [claims_mod.UNDECIDED])
        plan = {**self.plan, "claims": [cp]}
        md = claims_mod.markdown(plan, claims_mod.evaluate(plan, self.summary))
        self.assertIn("| t | **undecided** |", md)
        self.assertNotIn("Provisional", md)
        md = claims_mod.markdown(
            plan, claims_mod.evaluate(plan, self.summary), {"low": {"platform": [0, 1, 2]}}
        )
        self.assertIn("not yet evaluated: low platform (seeds 0, 1, 2)", md)


def cli(argv, **kw):
    return subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, **kw)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_port(port, seconds, proc):
    deadline = time.time() + seconds
    while time.time() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"ray start exited with {proc.returncode}")
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.5)
    raise RuntimeError(f"no Ray head on port {port} after {seconds} s")


class SmokeTest(unittest.TestCase):
    """`--smoke` end to end on both backends, then the report."""

    @classmethod
    def setUpClass(cls):
        if not os.path.isfile(BIN):
            raise RuntimeError(f"{BIN} missing: cargo build --release --bin lunar-leap")
        cls.tmp = tempfile.mkdtemp(prefix="ablations-smoke-")
        cls.spec = experiment_spec.load(SPEC, ROOT)
        # no RAY_ADDRESS, RAY_AUTH_TOKEN... of the caller's: the test's Ray cluster is its own
        env = {k: v for k, v in os.environ.items() if not k.startswith("RAY_")}
        cls.env = {**env, "RAY_USAGE_STATS_ENABLED": "0"}
        cls.seconds = {}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)
        print(
            "smoke wall-clock: " + ", ".join(f"{k} {v:.1f} s" for k, v in cls.seconds.items()),
            file=sys.stderr,
        )

    def sweep(self, out, *extra, env=None):
        argv = [
            sys.executable,
            os.path.join(HERE, "ablations.py"),
            "--spec",
            SPEC,
            "--smoke",
            "--jobs",
            "1",
            "--out",
            out,
            *extra,
        ]
        start = time.time()
        r = cli(argv, env=env or self.env)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        return r.stdout, time.time() - start

    def assert_all_finished(self, out):
        runs = experiment_spec.plan(self.spec, out, smoke=True)
        self.assertEqual(len(runs), 7)
        for r in runs:
            self.assertTrue(run_state.finished(r.dir, r.total_steps, r.eval), r.name)
            self.assertEqual(run_state.checkpoint_step(r.dir), r.total_steps, r.name)
            with open(os.path.join(r.dir, run_state.METRICS)) as f:
                metrics = json.load(f)
            # the evaluated policy's steps: the kept best one's with eval --best
            steps = metrics["trained_steps"]
            if r.eval["best"]:
                self.assertTrue(0 < steps <= r.total_steps, f"{r.name}: {steps}")
            else:
                self.assertEqual(steps, r.total_steps, r.name)
            self.assertEqual([t["name"] for t in metrics["tasks"]], r.evaluates(), r.name)
        return runs

    def half_train(self, run):
        """Train `run` to half its budget outside the runner: the sweep must resume it."""
        os.makedirs(run.dir)
        cfg = os.path.join(run.dir, run_state.TRAIN_CONFIG)
        with open(cfg, "w") as f:
            f.write(experiment_spec.to_toml(run.config))
        half = run.total_steps // 2
        r = cli([BIN, "train", "--config", cfg, "--steps", str(half), "--out", run.dir, "--quiet"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(run_state.checkpoint_step(run.dir), half)

    def local_sweep(self):
        out = os.path.join(self.tmp, "local")
        first = experiment_spec.plan(self.spec, out, smoke=True)[0]
        self.half_train(first)
        plan, _ = self.sweep(out, "--dry-run")
        self.assertIn(f"{first.name}: resume", plan)
        stdout, self.seconds["local"] = self.sweep(out)
        self.assertIn("7 of 7 runs done", stdout)
        with open(os.path.join(first.dir, "train.log")) as f:
            self.assertIn("--resume", f.read())
        stdout, _ = self.sweep(out)  # everything finished: nothing to do
        self.assertIn("0 of 0 runs done", stdout)
        self.assertIn("(7 already finished)", stdout)
        return out

    def ray_env(self):
        """The environment of the test's Ray head and of the driver joining it.

        Ray 2.60 turns token authentication on by default: `ray start --head` as soon as it finds
        a token (RAY_AUTH_TOKEN, then the file RAY_AUTH_TOKEN_PATH, then ~/.ray/auth_token),
        ray.init() for a new local instance always, while a driver given an explicit address
        only with RAY_AUTH_MODE=token. A head that found some token beside a driver that did not
        look matches the CI failure of issue 28 (InvalidAuthToken for 20 s). Authentication stays
        on here, with a token of the test's own: a cluster on loopback still accepts any local
        user's connection, and with a token only the holder of this 0600 file in the test's 0700
        temporary directory can run code on it. ~/.ray is neither read nor written.
        """
        token = os.path.join(self.tmp, "ray_auth_token")
        with open(os.open(token, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600), "w") as f:
            f.write(secrets.token_hex(32))  # as `ray get-auth-token --generate`
        auth = {"RAY_AUTH_MODE": "token", "RAY_AUTH_TOKEN_PATH": token}
        return {**self.env, **auth, **NO_OUTBOUND_HTTP}

    def ray_sweep(self):
        out = os.path.join(self.tmp, "ray")
        port = free_port()
        ray = os.path.join(os.path.dirname(sys.executable), "ray")
        env = self.ray_env()
        # Ray would replace 127.0.0.1 by the routable address (see ablations.RAY_CLUSTER_SWITCH);
        # ablations.py sets the switch itself for a loopback --ray-address, the head needs it here
        head_env = {**env, ablations.RAY_CLUSTER_SWITCH: "0"}
        head = subprocess.Popen(
            [
                ray,
                "start",
                "--head",
                "--block",
                "--node-ip-address=127.0.0.1",
                "--port",
                str(port),
                "--num-cpus",
                "1",
                "--include-dashboard=false",
                "--disable-usage-stats",
                "--temp-dir",
                os.path.join(self.tmp, "ray"),
            ],
            env=head_env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            start_new_session=True,
        )
        try:
            wait_for_port(port, RAY_START_SECONDS, head)
            start = time.time()
            stdout, _ = self.sweep(
                out, "--backend", "ray", "--ray-address", f"127.0.0.1:{port}", env=env
            )
            self.seconds["ray"] = time.time() - start
        finally:
            os.killpg(head.pid, signal.SIGINT)
            try:
                head.wait(timeout=60)
            except subprocess.TimeoutExpired:
                os.killpg(head.pid, signal.SIGKILL)
                head.wait()
        self.assert_loopback(stdout, port)
        return out

    def assert_loopback(self, stdout, port):
        """Every address Ray reported to the driver (its one `ray addresses:` line) is loopback:
        the GCS it joined is the test's head, its own node and the cluster's one node 127.0.0.1."""
        lines = [line for line in stdout.splitlines() if line.startswith("ray addresses: ")]
        self.assertEqual(len(lines), 1, stdout)
        pairs = [kv.split("=", 1) for kv in lines[0].removeprefix("ray addresses: ").split()]
        want = [["gcs", f"127.0.0.1:{port}"], ["driver", "127.0.0.1"], ["node", "127.0.0.1"]]
        self.assertEqual(pairs, want, lines[0])

    def test_smoke_on_both_backends_then_report(self):
        local = self.local_sweep()
        local_runs = self.assert_all_finished(local)
        ray = self.ray_sweep()
        ray_runs = self.assert_all_finished(ray)
        # same seeds, same bytes (the first local run was resumed)
        for a, b in zip(local_runs, ray_runs, strict=True):
            for f in ("log.csv", "checkpoint.bin"):
                with (
                    open(os.path.join(a.dir, f), "rb") as fa,
                    open(os.path.join(b.dir, f), "rb") as fb,
                ):
                    self.assertEqual(fa.read(), fb.read(), f"{a.name} {f}")
        self.check_report(local)

    def test_plane_only_ppo_spec_with_eval_settings_then_report(self):
        """learned-height.toml's smoke: PPO budgets, one task, eval --settings, no Table 3."""
        out = os.path.join(self.tmp, "height")
        argv = [sys.executable, os.path.join(HERE, "ablations.py"), "--spec", HEIGHT_SPEC]
        r = cli(argv + ["--smoke", "--jobs", "1", "--out", out, "--bin", BIN], env=self.env)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("4 of 4 runs done", r.stdout)
        spec = experiment_spec.load(HEIGHT_SPEC, ROOT)
        for run in experiment_spec.plan(spec, out, smoke=True):
            with open(os.path.join(run.dir, "eval.log")) as f:
                self.assertIn(f"--settings {run.dir}/{ablations.EVAL_SETTINGS}", f.read())
            with open(os.path.join(run.dir, "metrics.json")) as f:
                self.assertEqual(json.load(f)["algo"], "ppo")
        report = os.path.join(self.tmp, "height-report")
        r = cli([sys.executable, os.path.join(HERE, "report.py"), "--runs", out, "--out", report,
                 "--no-snapshots"])
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertFalse(os.path.exists(os.path.join(report, "table3.md")))
        with open(os.path.join(report, "table2.md")) as f:
            t2 = f.read()
        self.assertIn('--settings S` (S = `{"randomisation": {"pitch_kick": 0.0}}`)', t2)
        for v in spec.variants:
            self.assertEqual(t2.count(f"| {v.label} | 1 |"), 1, v.label)
        with open(os.path.join(report, "claims.md")) as f:
            claims_md = f.read()
        for c in spec.claims:
            self.assertIn(f"| {c['text']} | **", claims_md)

    def check_report(self, runs_dir):
        out = os.path.join(self.tmp, "report")
        r = cli([sys.executable, os.path.join(HERE, "report.py"), "--runs", runs_dir, "--out", out])
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        tables = {}
        for name in ("table2.md", "table3.md"):
            with open(os.path.join(out, name)) as f:
                tables[name] = f.read()
            self.assertIn("SMOKE RUN", tables[name])
        for v in self.spec.variants:
            for name, text in tables.items():
                rows = [row for row in text.splitlines() if row.startswith(f"| {v.label} | 1 |")]
                self.assertEqual(len(rows), 1, f"{name}: {v.label}")
        with open(os.path.join(out, "claims.md")) as f:
            claims_md = f.read()
        self.assertIn("SMOKE RUN", claims_md)
        for c in self.spec.claims:
            self.assertIn(f"| {c['text']} | **", claims_md)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        self.assertEqual(list(summary), [v.name for v in self.spec.variants])
        for v in summary.values():
            self.assertEqual(sorted(v), ["plane", "platform"])
            for entry in v.values():
                self.assertEqual((entry["seeds"], entry["missing_seeds"]), ([0], []))
                self.assertEqual(entry["policy"]["episodes"], self.spec.smoke["eval"]["episodes"])
        with open(os.path.join(out, "study.json")) as f:
            paths = json.load(f)["trunk_paths"]
        # eval draws a path per task of every run: one figure per variant and task
        self.assertEqual(len(paths), 2 * len(self.spec.variants), paths)
        with open(os.path.join(out, "study.json")) as f:
            strips = json.load(f)["snapshots"]
        # render of every variant and task, at its default moments or spread up to a fall
        self.assertEqual(len(strips), 2 * len(self.spec.variants), strips)
        self.assertTrue(set(strips.values()) <= {"default", "spread"}, strips)
        paths = paths + [f"../snapshots/{s}" for s in strips]
        for png in ["training_curves.png", "violins.png"] + [f"paths/{p}" for p in paths]:
            with open(os.path.join(out, png), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", png)


class HeadroomTableTest(unittest.TestCase):
    """headroom.py's table: the gain, the effort and their difference from a row's JSON."""

    def test_row_from_json(self):
        with tempfile.TemporaryDirectory() as d:
            row = {
                "task": "plane",
                "bound": 0.05,
                "stance_bound_scale": 0.2,
                "eval_return_prior": 1500.0,
                "eval_return_searched": 1550.0,
                "eval_effort_searched": 300.0,
                "paired_difference": 50.0,
                "paired_half_width_95": 5.0,
                "prior": "prior: return 1500.0, effort 0.0 (Σ mean a²), falls 0/20, apex 2.159 m",
                "searched": "searched: return 1550.0, effort 300.0 (Σ mean a²), falls 1/20, apex 2.1 m",
            }
            with open(os.path.join(d, "plane_f0.05_s0.2.json"), "w") as f:
                json.dump(row, f)
            headroom.table(d)
            with open(os.path.join(d, "README.md")) as f:
                text = f.read()
        self.assertIn(
            "| plane | default | ±0.05 | ±0.01 | 1500.0 | 1550.0 | +50.0 ± 5.0 | 300 | -250.0 | "
            "falls 1/20, apex 2.1 m |",
            text,
        )
        self.assertIn("The default prior alone on the same unseen plane episodes: return 1500.0", text)
        # rows without a JSON are left out, not invented
        self.assertEqual(text.count("| plane |"), 1)



class SplayTableTest(unittest.TestCase):
    """splay_table.py: the per-second gain over MPTG alone, from a run's eval metrics."""

    def test_row_from_metrics(self):
        def metrics(steps, ret, secs):
            jump = {"episodes": 10, "falls": 1, "mean_jump_height": 2.1, "mean_jump_distance": 3.2}
            return {"trained_steps": steps, "tasks": [{
                "mean_return": ret, "returns": [ret - 5.0, ret + 5.0], "jump": jump,
                "mptg_only": {"mean_jump_height": 2.0, "mean_jump_distance": 3.3},
                "mptg_only_mean_return": 1000.0, "mean_episode_s": secs,
                "mptg_only_mean_episode_s": 100.0, "residual_rms_rad": 0.02}]}

        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "a-s0"))
            os.makedirs(os.path.join(d, "notes"))  # no metrics: left out
            with open(os.path.join(d, "a-s0", "metrics.json"), "w") as f:
                json.dump(metrics(80000, 1100.0, 100.0), f)
            with open(os.path.join(d, "a-s0", "metrics_best.json"), "w") as f:
                json.dump(metrics(45000, 1100.0, 110.0), f)
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                splay_table.main(d)
        text = out.getvalue()
        # +10 % per episode; per second +10 % at equal length, 0 % when the episode is 10 % longer
        self.assertIn("| `a-s0` | last (80k) | 9/10 | 1100 | 1000 | +10.00 % | 1095 | 2.100 (2.000) |", text)
        self.assertIn("| `a-s0` | best (45k) | 9/10 | 1100 | 1000 | +0.00 % |", text)
        self.assertEqual(text.count("| `"), 2)


if __name__ == "__main__":
    unittest.main()
