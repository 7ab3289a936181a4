#!/usr/bin/env python3
"""What trips our fall rule in the peer engines: MPTG alone (or a policy) through the transfer
harness (the same episodes as transfer.py), recording at every physics step each penetrating
non-foot contact (link, geometry, depth) and how deep the foot spheres sink.

    python3 scripts/reference/fall_contacts.py --controller mptg:results/learned-landing/splay-seed0 \\
        [--engines pybullet mujoco-default mujoco-elliptic mujoco-stiff] [--episodes 3] \\
        [--jumps 20] [--seed 1000] [--lunar-leap target/release/lunar-leap] --out OUT.json

Our rule (more than `fall_contacts` = 1 penetrating non-foot contact point in a physics step)
counts every collision geometry but the foot spheres. The URDF's calf collision is a box
0.2 × 0.016 × 0.016 m whose lower end lies inside the foot sphere (r = 0.02 m) 1.1 cm from its
centre, so the box reaches the floor once the foot sinks about 9 mm. Per engine this prints, for
the step where our rule first trips: the links and geometry types in contact and their depth,
and the deepest foot sinking up to then; and the survival under both rules.
"""
import argparse
import collections
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import engines as E  # noqa: E402
import jumping as J  # noqa: E402
import transfer as T  # noqa: E402


class Recorder:
    """An engine whose `contacts()` also records the non-foot contacts and the foot sinking."""

    def __init__(self, engine):
        self.e = engine
        self.first = None  # (step, [(link, geometry, depth)], deepest foot sinking so far)
        self.deepest_foot = 0.0
        self.step_k = 0
        self.links = collections.Counter()

    def __getattr__(self, name):
        return getattr(self.e, name)

    def step(self, *a):
        self.step_k += 1
        return self.e.step(*a)

    def _details(self):
        e = self.e
        feet, other = [], []
        if isinstance(e, E.MuJoCoA1):
            m, d_ = e.m, e.d
            for i in range(d_.ncon):
                c = d_.contact[i]
                g = c.geom2 if c.geom1 == e.floor else c.geom1
                if g in e.foot_geom:
                    feet.append(-float(c.dist))
                elif c.dist < 0.0:
                    name = m.body(m.geom_bodyid[g]).name
                    other.append((name, str(e.mj.mjtGeom(int(m.geom_type[g]))).split(".")[-1], -float(c.dist)))
        else:
            for cp in e.p.getContactPoints(e.robot, e.plane, **e.c):
                if cp[3] in e.toes:
                    feet.append(-float(cp[8]))
                elif cp[8] < 0.0:
                    name = e.p.getJointInfo(e.robot, cp[3])[12].decode() if cp[3] >= 0 else "trunk"
                    other.append((name, "urdf", -float(cp[8])))
        return feet, other

    def contacts(self):
        out = self.e.contacts()
        feet, other = self._details()
        if feet:
            self.deepest_foot = max(self.deepest_foot, max(feet))
        for link, _, _ in other:
            self.links[link] += 1
        if self.first is None and len(other) > J.SETTINGS["fall_contacts"]:
            self.first = (self.step_k, other, self.deepest_foot)
        return out


def setup(spec, jumps, lunar_leap=None, table_dt=2.5e-4):
    """The harness inputs of controller `spec` (`mptg:RUN` or a policy file): a dict for
    `record_episode`."""
    label, run, policy = T.controller(spec)
    env, mp_file = T.run_settings(run)
    prior = J.Prior.from_file(mp_file, lunar_leap, table_dt)
    _, points = J.read_main_points(mp_file)
    hold_at = points[J.PRE_LANDING_POINT]["t"] if len(points) > J.PRE_LANDING_POINT else prior.period
    limit = max(float(env["time_limit"]), J.time_for_jumps(jumps, prior.period))
    return dict(label=label, env=env, prior=prior, hold_at=hold_at, limit=limit, policy=policy, jumps=jumps)


def record_episode(c, engine, seed):
    """One harness episode of setup `c` on `engine` with its contacts recorded: a dict (jumps
    and survival under both rules, the deepest foot sinking, what tripped our rule first)."""
    rec = Recorder(E.make_engine(engine, J.SETTINGS))
    try:
        ep = J.run_episode(rec, c["prior"], "touchdown", c["hold_at"], c["jumps"], T.episode_settings(c["env"]), c["policy"],
                           T.run_bound(c["env"]), c["env"].get("reset", {}), seed, c["limit"],
                           c["env"].get("stages"), **T.run_keys(c["env"]))
    finally:
        rec.e.close()
    first = rec.first
    return dict(engine=engine, seed=seed, survived_ours=ep["survived_ours"],
                survived_plain=ep["survived_plain"], jumps_ours=ep["jumps_ours"],
                jumps_plain=ep["jumps_plain"], our_fall_t=ep["our_fall_t"],
                deepest_foot_m=rec.deepest_foot, nonfoot_steps_by_link=dict(rec.links),
                first_trip=None if first is None else dict(
                    contacts=[dict(link=l, geometry=g, depth_m=d) for l, g, d in first[1]],
                    deepest_foot_before_m=first[2]))


def describe(cell):
    """One line of `cell` (a `record_episode` dict)."""
    t = cell["first_trip"]
    trip = "never" if t is None else (
        f"t={cell['our_fall_t']:.3f} s: " + ", ".join(
            f"{x['link']} {x['geometry']} {1000 * x['depth_m']:.1f} mm" for x in t["contacts"])
        + f"; feet sank up to {1000 * t['deepest_foot_before_m']:.1f} mm by then")
    return (f"{cell['engine']:16s} seed {cell['seed']}: ours {cell['jumps_ours']} jumps, plain "
            f"{cell['jumps_plain']} (survived {cell['survived_ours']}/{cell['survived_plain']}); deepest foot "
            f"{1000 * cell['deepest_foot_m']:.1f} mm; our rule trips {trip}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--controller", required=True)
    ap.add_argument("--engines", nargs="+", default=E.ENGINES)
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--jumps", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1000)
    ap.add_argument("--table-dt", type=float, default=2.5e-4)
    ap.add_argument("--lunar-leap", default=None)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    c = setup(a.controller, a.jumps, a.lunar_leap, a.table_dt)
    out = dict(generator="scripts/reference/fall_contacts.py", argv=sys.argv[1:], controller=c["label"], cells=[])
    for eng in a.engines:
        for i in range(a.episodes):
            cell = record_episode(c, eng, a.seed + i)
            out["cells"].append(cell)
            print(describe(cell), flush=True)
    with open(a.out, "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
