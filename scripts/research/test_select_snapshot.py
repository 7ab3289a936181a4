"""Tests of select_snapshot.py: the rule on made-up figures, and end to end on a tiny PPO
Pendulum run with snapshots (needs target/release/lunar-leap)."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
BIN = os.path.join(ROOT, "target", "release", "lunar-leap")

import select_snapshot  # noqa: E402


def row(step, completed, ret):
    return {"step": step, "completed": completed, "mean_return": ret}


class Rule(unittest.TestCase):
    def test_completed_episodes_come_before_return(self):
        rows = [row(250, 9, 9000.0), row(500, 10, 5000.0), row(750, 8, 12000.0)]
        self.assertEqual(select_snapshot.select(rows)["step"], 500)

    def test_return_breaks_ties_then_the_later_step(self):
        rows = [row(250, 10, 5000.0), row(500, 10, 6000.0), row(750, 10, 6000.0)]
        self.assertEqual(select_snapshot.select(rows)["step"], 750)
        rows = [row(250, 10, 7000.0), row(500, 10, 6000.0)]
        self.assertEqual(select_snapshot.select(rows)["step"], 250)

    def test_no_candidate_is_an_error(self):
        with self.assertRaises(ValueError):
            select_snapshot.select([])

    def test_a_run_without_a_last_policy_is_refused_by_path(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaises(SystemExit) as e:
                select_snapshot.candidates(d)
            self.assertIn("policy.safetensors", str(e.exception))


@unittest.skipUnless(os.path.exists(BIN), "needs target/release/lunar-leap")
class EndToEnd(unittest.TestCase):
    def test_every_snapshot_is_evaluated_and_one_selected(self):
        with tempfile.TemporaryDirectory() as d:
            cfg = os.path.join(d, "cfg.toml")
            with open(os.path.join(ROOT, "assets", "train", "ppo_pendulum.toml")) as f:
                text = f.read()
            with open(cfg, "w") as f:
                f.write("snapshot_every = 2048\n" + text)
            run = os.path.join(d, "run")
            subprocess.run([BIN, "train", "--config", cfg, "--steps", "6144", "--quiet", "--out", run],
                           check=True, capture_output=True)
            out = os.path.join(d, "sel")
            select_snapshot.main([run, "--seed", "3000", "--episodes", "2", "--bin", BIN, "--out", out])
            with open(os.path.join(out, "selection.json")) as f:
                doc = json.load(f)
            steps = [r["step"] for r in doc["candidates"]]
            # snapshots at 2048, 4096, 6144; the last policy is the 6144 snapshot: one candidate
            self.assertEqual(steps, [2048, 4096, 6144])
            best = max(doc["candidates"], key=lambda r: (r["completed"], r["mean_return"], r["step"]))
            self.assertEqual(doc["selected"]["step"], best["step"])
            self.assertEqual(doc["validation"]["seed"], 3000)


if __name__ == "__main__":
    unittest.main()
