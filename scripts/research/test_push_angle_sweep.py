"""Tests of push_angle_sweep.py's pure parts: the turn of a main point and the declared rule."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import csv  # noqa: E402
import tempfile  # noqa: E402

import subprocess  # noqa: E402

from push_angle_sweep import pick, read_sweep, table, turn_point, validate  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FRONTIER = os.path.join(ROOT, "target", "release", "examples", "open_loop_frontier")
SPLAY = os.path.join(ROOT, "assets", "mptg", "splay.toml")

POINTS = {"period": 3.0, "interpolant": "pchip", "hip_splay": 0.1,
          "point": [{"t": 0.0, "x": 0.0, "z": -0.25}, {"t": 0.5, "x": -0.1633, "z": -0.3194}]}


class TurnPoint(unittest.TestCase):
    def test_zero_turn_is_the_identity(self):
        p = turn_point(POINTS, 1, 0.0)["point"][1]
        self.assertAlmostEqual(p["x"], -0.1633, places=12)
        self.assertAlmostEqual(p["z"], -0.3194, places=12)

    def test_turn_keeps_the_distance_and_moves_the_foot_back(self):
        p = turn_point(POINTS, 1, -0.08)["point"][1]
        self.assertAlmostEqual(math.hypot(p["x"], p["z"]), math.hypot(-0.1633, -0.3194), places=12)
        self.assertLess(p["x"], -0.1633)
        self.assertAlmostEqual(math.atan2(p["x"], -p["z"]) - math.atan2(-0.1633, 0.3194), -0.08, places=12)

    def test_other_points_and_the_input_are_untouched(self):
        out = turn_point(POINTS, 1, -0.1)
        self.assertEqual(out["point"][0], POINTS["point"][0])
        self.assertEqual(POINTS["point"][1], {"t": 0.5, "x": -0.1633, "z": -0.3194})
        self.assertEqual(out["period"], 3.0)

    def test_bad_index_names_it(self):
        with self.assertRaisesRegex(ValueError, "index 2"):
            turn_point(POINTS, 2, 0.1)


def row(name, alpha, theta, sustained, apex, single_landed=10, first=6.0):
    return {"name": name, "alpha": alpha, "theta": theta, "sustained": sustained, "apex": apex,
            "single_landed": single_landed, "single_first_apex": first}


class Rule(unittest.TestCase):
    def test_sustained_needs_ten_of_ten_then_the_highest_apex(self):
        rows = [row("a", 0.1, -0.08, 10, 6.03), row("b", 0.2, -0.1, 9, 6.5), row("c", 0.3, -0.12, 10, 6.1)]
        self.assertEqual(pick(rows, "sustained")["name"], "c")

    def test_ties_go_to_the_smaller_turn_then_the_smaller_blend(self):
        rows = [row("a", 0.2, -0.1, 10, 6.0), row("b", 0.3, -0.04, 10, 6.0), row("c", 0.1, -0.04, 10, 6.0)]
        self.assertEqual(pick(rows, "sustained")["name"], "c")

    def test_single_push_rule_and_none_when_nothing_qualifies(self):
        rows = [row("a", 0.1, 0.0, 0, 6.0, 10, 6.7), row("b", 0.2, 0.0, 10, 6.0, 9, 7.0)]
        self.assertEqual(pick(rows, "single")["name"], "a")
        self.assertIsNone(pick([row("a", 0.1, 0.0, 3, 6.0)], "sustained"))


class Table(unittest.TestCase):
    def test_cells_mark_sustained_partial_and_refused_sets(self):
        rows = [dict(row("a", 0.1, 0.0, 10, 6.0312), valid=True, jumps_per_episode=20.0),
                dict(row("b", 0.1, -0.1, 3, 5.5), valid=True, jumps_per_episode=7.25),
                {"name": "c", "alpha": 0.2, "theta": 0.0, "valid": False}]
        lines = table(rows).splitlines()
        self.assertEqual(lines[0], "| blend \\ turn (rad) | 0 | -0.1 |")
        self.assertEqual(lines[2], "| 0.1 | **S 6.031** | 3/10, 7.2 j, 5.50 |")
        self.assertEqual(lines[3], "| 0.2 | refused |  |")


class Merge(unittest.TestCase):
    def test_an_earlier_sweep_reads_back_typed_and_pools_into_the_rule(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "sweep.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["name", "alpha", "theta", "valid", "single_landed", "single_first_apex", "sustained",
                            "jumps_per_episode", "apex", "apex_std", "distance"])
                w.writerow(["a0.2_t-0.16", "0.2", "-0.16", "True", "10", "6.058", "10", "20.0", "6.063", "0.001", "5.387"])
                w.writerow(["a0.3_t0", "0.3", "0.0", "False", "", "", "", "", "", "", ""])
            rows = read_sweep(d)
        self.assertEqual([r["valid"] for r in rows], [True, False])
        self.assertEqual(rows[0]["sustained"], 10)
        self.assertIsNone(rows[1]["apex"])
        self.assertEqual(rows[0]["dir"], d)
        pool = [row("x", 0.1, -0.08, 10, 6.034)] + [r for r in rows if r["valid"]]
        self.assertEqual(pick(pool, "sustained")["name"], "a0.2_t-0.16")



@unittest.skipUnless(os.path.exists(FRONTIER) or os.environ.get("CI"),
                     "needs target/release/examples/open_loop_frontier (cargo test --release builds it)")
class FrontierTestSeed(unittest.TestCase):
    """`open_loop_frontier validate` reads FRONTIER_TEST_SEED: the validation seeds move, and a
    bad value is an error naming it, with nothing written."""

    def test_the_seeds_move(self):
        with tempfile.TemporaryDirectory() as d:
            v, _ = validate(FRONTIER, SPLAY, os.path.join(d, "v.json"), 3000)
        self.assertEqual(v["seeds"], [3000, 3009])
        self.assertEqual(v["sustained"], 10)

    def test_a_bad_seed_names_the_variable(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "v.json")
            r = subprocess.run([FRONTIER, "validate", SPLAY, out], capture_output=True, text=True,
                               env=dict(os.environ, FRONTIER_TEST_SEED="3e3"))
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("FRONTIER_TEST_SEED `3e3` is not a seed", r.stderr)
            self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
