"""Tests of randomisation_study.py: the counts on a made-up folder (a missing cell, the plain
rule in brackets, the -nominal folder preferred), and the committed kick/rand cells."""

import json
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

import randomisation_study as rs  # noqa: E402


def write(path, obj):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(obj, f)


def cell(engine, ours, plain):
    return {"engine": engine, "summary": {"episodes": 10, "survived_ours": ours, "survived_plain": plain}}


def metrics(completed):
    return {"tasks": [{"jump": {"completed": completed}, "returns": [0.0] * 10}]}


class Counts(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        r = self.tmp.name
        write(f"{r}/grid/a-seed0-mujoco-sd.json",
              {"cells": [cell("mujoco-stiff", 0, 0), cell("mujoco-default", 1, 4)]})
        write(f"{r}/grid/a-seed1-mujoco-sd.json",
              {"cells": [cell("mujoco-stiff", 0, 0), cell("mujoco-default", 2, 2)]})
        write(f"{r}/ours/a-seed0/kick-0.json", metrics(3))
        write(f"{r}/ours/a-seed0-nominal/kick-0.json", metrics(9))
        write(f"{r}/ours/a-seed1/kick-0.json", metrics(7))

    def tearDown(self):
        self.tmp.cleanup()

    def test_engine_cells_sum_over_seeds_with_the_plain_rule_in_brackets(self):
        t = rs.table(self.tmp.name, ["a"], ["0", "1"])
        self.assertIn("| mujoco-default | 1 (4) / 2 = **3 (6)** of 20 |", t)
        self.assertIn("| mujoco-stiff | 0 / 0 = **0** of 20 |", t)

    def test_a_missing_cell_is_a_dash_and_not_counted(self):
        t = rs.table(self.tmp.name, ["a"], ["0", "1"])
        self.assertIn("| pybullet | — / — |", t)
        self.assertIn("| ours, kick ±0.1 rad/s | — / — |", t)

    def test_ours_prefers_the_nominal_folder(self):
        t = rs.table(self.tmp.name, ["a"], ["0", "1"])
        self.assertIn("| ours, kick ±0 rad/s | 9 / 7 = **16** of 20 |", t)


class Committed(unittest.TestCase):
    def test_the_committed_kick_and_rand_cells(self):
        t = rs.table(os.path.join(ROOT, "results", "transfer", "randomisation"), ["kick", "rand"],
                     ["0", "1", "2"])
        self.assertIn("| pybullet | 0 / 10 / 0 = **10** of 30 | 8 (9) / 10 / 0 = **18 (19)** of 30 |", t)
        self.assertIn("| mujoco-elliptic | 0 / 0 / 0 (3) = **0 (3)** of 30 |", t)


if __name__ == "__main__":
    unittest.main()
