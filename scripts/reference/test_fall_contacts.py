"""fall_contacts.py: in MuJoCo's elliptic cone our fall rule trips on the calf box at the first
landing because the foot sinks past the box's end (about 9 mm), while the robot stands; in
PyBullet the feet sink a few mm and the rule never trips. Needs the pinned peers and
target/release/lunar-leap (CI's transfer stage)."""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fall_contacts as F  # noqa: E402
import jumping as J  # noqa: E402

LUNAR_LEAP = os.environ.get("LUNAR_LEAP", os.path.join(J.ROOT, "target", "release", "lunar-leap"))
RUN = "mptg:" + os.path.join(J.ROOT, "results", "learned-landing", "splay-seed0")


@unittest.skipUnless(os.path.exists(LUNAR_LEAP) or os.environ.get("CI"), "needs target/release/lunar-leap")
class FirstLanding(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.c = F.setup(RUN, jumps=2, lunar_leap=LUNAR_LEAP)

    def test_mujoco_elliptic_trips_on_the_calf_box_with_the_foot_sunk(self):
        cell = F.record_episode(self.c, "mujoco-elliptic", 1000)
        trip = cell["first_trip"]
        self.assertIsNotNone(trip, F.describe(cell))
        self.assertTrue(all(x["link"].endswith("_lower") and x["geometry"] == "mjGEOM_BOX"
                            for x in trip["contacts"]), F.describe(cell))
        self.assertGreater(trip["deepest_foot_before_m"], 0.009, F.describe(cell))
        self.assertEqual(cell["jumps_plain"], 2, "the plain rule keeps jumping")

    def test_pybullet_feet_stay_shallow_and_the_rule_never_trips(self):
        cell = F.record_episode(self.c, "pybullet", 1000)
        self.assertIsNone(cell["first_trip"], F.describe(cell))
        self.assertLess(cell["deepest_foot_m"], 0.005, F.describe(cell))
        self.assertTrue(cell["survived_ours"] and cell["survived_plain"], F.describe(cell))


if __name__ == "__main__":
    unittest.main()
