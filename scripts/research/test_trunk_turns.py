"""Tests of trunk_turns.py: a backward somersault written as ZYX angles (which flip past the
vertical) reads as one turn; a level hop reads as none."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from trunk_turns import jumps, nose_up, unwrap  # noqa: E402


def zyx_of_pitch_turn(theta):
    """(roll, pitch, yaw) of a trunk turned nose-up by theta about the world y axis, as ZYX
    Euler angles (pitch > 0 nose down), computed from the rotation matrix."""
    c, s = math.cos(theta), math.sin(theta)
    # R = Ry(-theta): nose up is a negative rotation about y
    r = [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]]
    pitch = -math.asin(max(-1.0, min(1.0, r[2][0])))
    roll = math.atan2(r[2][1], r[2][2])
    yaw = math.atan2(r[1][0], r[0][0])
    return roll, pitch, yaw


def rows_of(thetas, stages):
    out = []
    for k, (th, st) in enumerate(zip(thetas, stages)):
        roll, pitch, yaw = zyx_of_pitch_turn(th)
        out.append(dict(t=str(0.01 * k), stage=st, roll=str(roll), pitch=str(pitch), yaw=str(yaw)))
    return out


class TrunkTurns(unittest.TestCase):
    def test_the_zyx_angles_flip_past_the_vertical(self):
        roll, pitch, yaw = zyx_of_pitch_turn(math.radians(120))
        self.assertAlmostEqual(abs(roll), math.pi, places=9)
        self.assertAlmostEqual(pitch, -math.radians(60), places=9)
        self.assertAlmostEqual(math.degrees(nose_up(roll, pitch, yaw)), 120.0, places=9)

    def test_a_somersault_is_one_turn(self):
        n = 400
        thetas = [0.0] * 20 + [2.0 * math.pi * k / n for k in range(n + 1)] + [2.0 * math.pi] * 20
        stages = ["takeoff"] * 20 + ["flight"] * 200 + ["landing"] * (n + 1 - 200) + ["recovery"] * 20
        per, total = jumps(rows_of(thetas, stages))
        self.assertEqual(len(per), 1)
        hi, lo, net = per[0]
        self.assertAlmostEqual(net, 360.0, places=6)
        self.assertAlmostEqual(hi, 360.0, places=6)
        self.assertAlmostEqual(lo, 0.0, places=6)
        self.assertAlmostEqual(total, 1.0, places=9)

    def test_a_level_hop_is_no_turn(self):
        thetas = [0.0] * 10 + [-0.2 * math.sin(math.pi * k / 100) for k in range(101)] + [0.0] * 10
        stages = ["takeoff"] * 10 + ["flight"] * 60 + ["landing"] * 41 + ["recovery"] * 10
        per, total = jumps(rows_of(thetas, stages))
        hi, lo, net = per[0]
        self.assertAlmostEqual(lo, -math.degrees(0.2), places=3)
        self.assertAlmostEqual(net, 0.0, places=6)
        self.assertAlmostEqual(total, 0.0, places=9)

    def test_unwrap_takes_the_short_way(self):
        u = unwrap([3.1, -3.1, -3.0])
        self.assertAlmostEqual(u[1], 2.0 * math.pi - 3.1, places=12)
        self.assertAlmostEqual(u[2] - u[1], 0.1, places=12)


if __name__ == "__main__":
    unittest.main()
