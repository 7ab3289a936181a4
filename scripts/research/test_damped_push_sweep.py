"""Tests of damped_push_sweep.py's pure parts: the settings it writes, the summary of a rollout
and the declared rule."""
import os
import sys
import tempfile
import tomllib
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from damped_push_sweep import (EPISODES, FIELDS, pick, read_sweep, settings_toml, summarise,  # noqa: E402
                               table)


def row(name, kd, delta, sustained, apex, alpha=0.8, valid=True):
    return {"name": name, "alpha": alpha, "kd": kd, "delta": delta, "valid": valid, "sustained": sustained,
            "jumps_per_episode": 20.0, "apex": apex, "apex_std": 0.01, "distance": 1.3}


class Settings(unittest.TestCase):
    def test_kd_on_every_joint_and_the_offset_on_the_front_thighs(self):
        s = tomllib.loads(settings_toml(10.0, -0.095))
        self.assertEqual(s["sim"]["actuation"]["kd"], 10.0)
        self.assertEqual(s["sim"]["actuation"]["gains"], [{"joint": "*_hip_joint", "kp": 105.0, "kd": 10.0}])
        self.assertEqual([i for i, v in enumerate(s["takeoff_offset"]) if v != 0.0], [1, 4])
        self.assertEqual(s["takeoff_offset"][1], -0.095)
        self.assertEqual(s["randomisation"]["pitch_kick"], 0.0)
        self.assertEqual(s["reset"]["phase_window"], 0.1)

    def test_the_kick_is_written(self):
        self.assertEqual(tomllib.loads(settings_toml(8.0, -0.08, 0.05))["randomisation"]["pitch_kick"], 0.05)

    def test_bad_values_name_themselves(self):
        with self.assertRaisesRegex(ValueError, "kd"):
            settings_toml(-1.0, -0.1)
        with self.assertRaisesRegex(ValueError, "delta"):
            settings_toml(6.0, 0.7)


class Summary(unittest.TestCase):
    def test_counts_only_full_episodes_without_a_fall(self):
        per = [{"jumps": 20, "fell": False}, {"jumps": 20, "fell": True}, {"jumps": 3, "fell": True},
               {"jumps": 19, "fell": False}]
        m = {"trials": {"per_trial": per, "apex": {"mean": 6.6, "std": 0.02}, "distance": {"mean": 1.2}}}
        s = summarise(m)
        self.assertEqual(s["sustained"], 1)
        self.assertAlmostEqual(s["jumps_per_episode"], 62 / 4)
        self.assertEqual((s["apex"], s["apex_std"], s["distance"]), (6.6, 0.02, 1.2))


class Rule(unittest.TestCase):
    def test_highest_apex_among_the_full_sets(self):
        rows = [row("a", 10, -0.095, EPISODES, 6.61), row("b", 9, -0.09, EPISODES - 1, 6.65),
                row("c", 8, -0.085, EPISODES, 6.58), row("d", 6, -0.07, None, None, valid=False)]
        self.assertEqual(pick(rows)["name"], "a")

    def test_ties_go_to_the_recipes_kd_then_the_smaller_offset(self):
        rows = [row("far", 12, -0.09, EPISODES, 6.6), row("near", 8, -0.1, EPISODES, 6.6),
                row("near-small", 8, -0.09, EPISODES, 6.6)]
        self.assertEqual(pick(rows)["name"], "near-small")

    def test_none_when_nothing_sustains(self):
        self.assertIsNone(pick([row("a", 10, -0.095, 3, 6.6)]))


class Files(unittest.TestCase):
    def test_sweep_csv_round_trip_and_table(self):
        import csv
        rows = [row("a0.8_kd10_d-0.095", 10.0, -0.095, EPISODES, 6.608),
                row("a0.8_kd6_d-0.075", 6.0, -0.075, 0, 4.07),
                row("a0.8_kd6_d-0.2", 6.0, -0.2, None, None, valid=False)]
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "sweep.csv"), "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=FIELDS, extrasaction="ignore")
                w.writeheader()
                w.writerows(rows)
            back = read_sweep(d)
        self.assertEqual(back[0]["sustained"], EPISODES)
        self.assertEqual(back[0]["kd"], 10.0)
        self.assertFalse(back[2]["valid"])
        self.assertEqual(pick(back)["name"], "a0.8_kd10_d-0.095")
        t = table(back)
        self.assertIn("**S 6.608**", t)
        self.assertIn("0/10, 20.0 j", t)
        self.assertIn("refused", t)


if __name__ == "__main__":
    unittest.main()
