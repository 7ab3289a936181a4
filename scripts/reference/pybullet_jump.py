#!/usr/bin/env python3
"""PyBullet reference for the Lunar Leap plane jump (pinned pybullet==3.2.7).

Runs the MPTG prior alone (zero residual) open loop on the plane, as `lunar-env`'s `JumpEnv`
does with its default settings, and writes the jump metrics of crates/env/src/metrics.rs:

- robot: OUR assets/a1/a1.urdf (inertia from file, link/joint damping 0), lunar gravity
  1.633 m/s², dt 1 ms, friction 0.8 (plane μ, every link 1.0: Bullet multiplies the two);
- reset: level at x = y = 0 in the prior's posture at τ = 0, lowest foot sphere 2 mm above the
  ground, 0.3 s holding that posture, then t = 0;
- PD at every physics step through TORQUE_CONTROL (default motors off): τ = Kp(q* − q) − Kd q̇
  clipped to the URDF effort, Kp 105 and Kd 6 on every joint, the hips' target the main-point
  file's `hip_splay` outward (−hip_splay on FR and RR, +hip_splay on FL and RL, as
  crates/mptg/src/mptg.rs `hip_target`; 0 when the key is absent), and
  q* = a(τ) + (Kd/Kp)·(a(τ + dt) − a(τ − dt))/(2 dt) (velocity feedforward);
- the prior a(τ): NOT re-implemented here. `lunar-leap mptg show FILE --samples n` writes the
  thigh/knee targets over one period on a grid of `--table-dt` (default 0.25 ms); the script
  interpolates that table linearly at τ, so any interpolant (cubic, pchip) is followed;
- the prior's clock (crates/mptg/src/clock.rs): `open_loop` is τ = t mod T; `touchdown` (the
  task's default) holds τ at point 5's time while no foot touches the ground (foot normal
  force > 0.5 N) until one does. τ advances after each physics step, as in `JumpEnv::step`;
- metrics (per 1 ms sample, trunk-FRAME origin, not PyBullet's inertial base frame): liftoff =
  first sample of a > 0.1 s stretch with every foot force ≤ 0.5 N whose highest trunk z exceeds
  its liftoff z by > 2 cm; touchdown = first sample after it with a foot force > 0.5 N; apex
  height = highest trunk z of the flight minus the ground left (0); distance = xy between
  touchdowns. A physics step with more than one penetrating non-foot contact point is a fall.

Two PyBullet traps this script avoids (each cost a wrong answer): `changeDynamics` with
`maxJointVelocity` on the links silently leaves their friction at 0.5 (the feet then slide at
μ 0.4 and the jump pitches over); and `getContactPoints` also lists manifold points still
millimetres above the ground (a thigh box 2 mm up counted as a fall).

The lunar-leap CLI: `cargo run --release -q -p lunar-leap --` (this tree's prior, rebuilt if
needed), or a built binary given by `--lunar-leap PATH`.

usage (regenerates the committed fixture for the default main points):
    python3 scripts/reference/pybullet_jump.py --out tests/fixtures/jump_pb.json
options: [--main-points assets/mptg/default.toml] [--clock touchdown|open_loop] [--jumps 3]
         [--table-dt 0.00025] [--dt 0.001] [--lunar-leap PATH] [--urdf assets/a1/a1.urdf]
The Rust side: crates/env/tests/pybullet_jump.rs (reads the fixture's own main points and clock).
"""
import argparse
import bisect
import csv
import importlib.metadata
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import tomllib

import pybullet as p

from pybullet_drop import LEGS, PARTS, ROOT, TOE_RADIUS, strip_visuals

# JumpSettings::default() (crates/env/src/settings.rs) and its SimSettings; the Rust test checks
# that the fixture's copy of these equals the current defaults.
SETTINGS = dict(
    gravity=1.633,
    dt=1e-3,
    control_dt=0.02,
    kp=105.0,
    kd=6.0,
    friction=0.8,
    settle_time=0.3,
    spawn_clearance=2e-3,
    contact_force=0.5,
    liftoff_time=0.1,
    min_rise=0.02,
    fall_contacts=1,
    velocity_feedforward=True,
)
PRE_LANDING_POINT = 4  # 0-based index of point 5 (crates/mptg/src/clock.rs)


def lunar_leap_cmd(explicit):
    """The command prefix that runs the lunar-leap CLI: `explicit` (a binary), else cargo
    (rebuilt if the sources changed, so the table is always this tree's prior)."""
    if explicit:
        return [explicit]
    return ["cargo", "run", "--release", "-q", "-p", "lunar-leap", "--"]


def prior_table(cmd, points_file, period, table_dt):
    """(times, thigh, knee) over one period from `lunar-leap mptg show`, plus the seam sample."""
    n = max(2, int(math.ceil(period / table_dt)))
    out = tempfile.mkdtemp(prefix="pb_jump_mptg_")
    try:
        subprocess.run(cmd + ["mptg", "show", points_file, "--out", out, "--samples", str(n)],
                       check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "mptg.csv")) as f:
            rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    finally:
        shutil.rmtree(out, ignore_errors=True)
    if len(rows) != n:
        sys.exit(f"mptg show wrote {len(rows)} rows, expected {n}")
    # the CSV prints t to 1 µs: use the exact grid k·T/n; close the cycle with the first row
    ts = [period * k / n for k in range(n + 1)]
    thigh = [r["thigh"] for r in rows] + [rows[0]["thigh"]]
    knee = [r["knee"] for r in rows] + [rows[0]["knee"]]
    return ts, thigh, knee


class Prior:
    """a(τ): the `mptg show` table interpolated linearly, τ wrapped into [0, T)."""

    def __init__(self, ts, thigh, knee, period, hip_splay=0.0):
        self.ts, self.thigh, self.knee, self.period = ts, thigh, knee, period
        # outward: right legs (FR, RR) −, left legs (FL, RL) +
        self.hips = [-hip_splay if leg.endswith("R") else hip_splay for leg in LEGS]

    def legs(self, tau):
        t = tau % self.period
        i = min(max(bisect.bisect_right(self.ts, t) - 1, 0), len(self.ts) - 2)
        w = (t - self.ts[i]) / (self.ts[i + 1] - self.ts[i])
        return (self.thigh[i] + w * (self.thigh[i + 1] - self.thigh[i]),
                self.knee[i] + w * (self.knee[i + 1] - self.knee[i]))

    def joints(self, tau):
        """12 targets in URDF leg order FR, FL, RR, RL × (hip, thigh, knee)."""
        th, kn = self.legs(tau)
        return [q for hip in self.hips for q in (hip, th, kn)]


class Clock:
    """crates/mptg/src/clock.rs `PriorClock`."""

    def __init__(self, mode, period, hold_at):
        self.mode, self.period, self.hold_at = mode, period, hold_at
        self.tau = 0.0

    def advance(self, dt, touching):
        nxt = self.tau + dt
        holding = (self.mode == "touchdown" and not touching and self.tau <= self.hold_at
                   and nxt >= self.hold_at)
        if holding:
            nxt = self.hold_at
        self.tau = nxt - self.period if nxt >= self.period else nxt


class Tracker:
    """crates/env/src/metrics.rs `JumpTracker` on flat ground (support height 0)."""

    def __init__(self, contact_force, liftoff_time, min_rise, xy0):
        self.f, self.tl, self.rise = contact_force, liftoff_time, min_rise
        self.jumps, self.last_xy = [], list(xy0)
        self.air, self.in_flight, self.apex = None, False, (-math.inf, 0.0)

    def update(self, t, pos, forces):
        if not any(f > self.f for f in forces):
            if self.air is None:
                self.air = (t, pos[0], pos[1], pos[2])
            if not self.in_flight and t - self.air[0] > self.tl:
                self.in_flight = True
            if pos[2] > self.apex[0]:
                self.apex = (pos[2], t)
            return
        if self.in_flight and self.apex[0] - self.air[3] > self.rise:
            dist = math.hypot(pos[0] - self.last_xy[0], pos[1] - self.last_xy[1])
            self.jumps.append(dict(index=len(self.jumps) + 1, liftoff_t=self.air[0], touchdown_t=t,
                                   apex_t=self.apex[1], apex_z=self.apex[0],
                                   apex_height=self.apex[0] - 0.0, ground_left=0.0,
                                   distance=dist, liftoff_xy=[self.air[1], self.air[2]],
                                   touchdown_xy=[pos[0], pos[1]]))
            self.last_xy = [pos[0], pos[1]]
        self.in_flight, self.air, self.apex = False, None, (pos[2], t)


class Robot:
    """The A1 on a plane in PyBullet, explicit PD (module doc)."""

    def __init__(self, urdf, s):
        self.s = s
        self.cid = p.connect(p.DIRECT)
        c = dict(physicsClientId=self.cid)
        p.resetSimulation(**c)
        p.setGravity(0, 0, -s["gravity"], **c)
        p.setTimeStep(s["dt"], **c)
        self.plane = p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, **c), **c)
        p.changeDynamics(self.plane, -1, lateralFriction=s["friction"], **c)
        self.robot = p.loadURDF(strip_visuals(urdf), [0, 0, 1], [0, 0, 0, 1],
                                flags=p.URDF_USE_INERTIA_FROM_FILE, **c)
        n = p.getNumJoints(self.robot, **c)
        for link in range(-1, n):
            p.changeDynamics(self.robot, link, linearDamping=0, angularDamping=0, jointDamping=0,
                             lateralFriction=1.0, **c)
        info = [p.getJointInfo(self.robot, j, **c) for j in range(n)]
        names = {i[1].decode(): i[0] for i in info}
        links = {i[12].decode(): i[0] for i in info}
        self.joints = [names[f"{leg}_{part}_joint"] for leg in LEGS for part in PARTS]
        self.effort = [info[j][10] for j in self.joints]
        self.toes = [links[f"{leg}_toe"] for leg in LEGS]
        d = p.getDynamicsInfo(self.robot, -1, **c)
        self.link_from_inertial = (d[3], d[4])
        p.setJointMotorControlArray(self.robot, self.joints, p.VELOCITY_CONTROL,
                                    forces=[0.0] * len(self.joints), **c)

    def place(self, pose, clearance):
        """Level at x = y = 0, joints `pose`, at rest, lowest foot sphere `clearance` up."""
        c = dict(physicsClientId=self.cid)
        for z in (1.0, None):
            if z is None:
                z = 1.0 + clearance - min(p.getLinkState(self.robot, l, computeForwardKinematics=True,
                                                         **c)[4][2] - TOE_RADIUS for l in self.toes)
            pos, orn = p.multiplyTransforms([0, 0, z], [0, 0, 0, 1], *self.link_from_inertial)
            p.resetBasePositionAndOrientation(self.robot, pos, orn, **c)
            p.resetBaseVelocity(self.robot, [0, 0, 0], [0, 0, 0], **c)
            for j, q in zip(self.joints, pose):
                p.resetJointState(self.robot, j, q, 0.0, **c)

    def step(self, targets):
        """One physics step of explicit PD towards `targets`."""
        c = dict(physicsClientId=self.cid)
        kp, kd = self.s["kp"], self.s["kd"]
        tau = []
        for (q, qd, _, _), qt, e in zip(p.getJointStates(self.robot, self.joints, **c), targets,
                                        self.effort):
            tau.append(max(-e, min(e, kp * (qt - q) - kd * qd)))
        p.setJointMotorControlArray(self.robot, self.joints, p.TORQUE_CONTROL, forces=tau, **c)
        p.stepSimulation(**c)

    def trunk_origin(self):
        c = dict(physicsClientId=self.cid)
        pos, orn = p.getBasePositionAndOrientation(self.robot, **c)
        tpos, _ = p.multiplyTransforms(pos, orn, *p.invertTransform(*self.link_from_inertial))
        return tpos

    def contacts(self):
        """(normal force per foot FR, FL, RR, RL; non-foot contact points). Bullet also lists
        manifold points up to its contact threshold above the ground: only a penetrating point
        (distance < 0) is a contact, as in our simulator."""
        forces, other = [0.0] * len(self.toes), 0
        for cp in p.getContactPoints(self.robot, self.plane, physicsClientId=self.cid):
            if cp[3] in self.toes:
                forces[self.toes.index(cp[3])] += cp[9]
            elif cp[8] < 0.0:
                other += 1
        return forces, other


def run(urdf, prior, mode, hold_at, jumps, s):
    r = Robot(urdf, s)
    dt = s["dt"]
    pose = prior.joints(0.0)
    r.place(pose, s["spawn_clearance"])
    for _ in range(int(round(s["settle_time"] / dt))):
        r.step(pose)
    clock = Clock(mode, prior.period, hold_at)
    pos = r.trunk_origin()
    tracker = Tracker(s["contact_force"], s["liftoff_time"], s["min_rise"], pos[:2])
    ff = s["kd"] / s["kp"] if s["velocity_feedforward"] else 0.0
    limit = (jumps + 2) * prior.period + 10.0
    k, fall_t = 0, None
    while len(tracker.jumps) < jumps and k * dt < limit:
        tau = clock.tau
        a, ahead, behind = prior.joints(tau), prior.joints(tau + dt), prior.joints(tau - dt)
        r.step([a[j] + ff * (ahead[j] - behind[j]) / (2 * dt) for j in range(len(a))])
        k += 1
        t = round(k * dt, 9)
        forces, other = r.contacts()
        clock.advance(dt, any(f > s["contact_force"] for f in forces))
        tracker.update(t, r.trunk_origin(), forces)
        if other > s["fall_contacts"]:
            fall_t = t
            break
    p.disconnect(r.cid)
    return tracker.jumps, fall_t, k * dt


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--main-points", default=os.path.join(ROOT, "assets", "mptg", "default.toml"))
    ap.add_argument("--clock", choices=("touchdown", "open_loop"), default="touchdown")
    ap.add_argument("--jumps", type=int, default=3)
    ap.add_argument("--table-dt", type=float, default=2.5e-4)
    ap.add_argument("--dt", type=float, default=SETTINGS["dt"],
                    help="physics step (s); not the task's default → the Rust test rejects the fixture")
    ap.add_argument("--lunar-leap", default=None)
    ap.add_argument("--urdf", default=os.path.join(ROOT, "assets", "a1", "a1.urdf"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.main_points, "rb") as f:
        mp = tomllib.load(f)
    period = float(mp["period"])
    points = [dict(t=float(q["t"]), x=float(q["x"]), z=float(q["z"])) for q in mp["point"]]
    hold_at = points[PRE_LANDING_POINT]["t"] if len(points) > PRE_LANDING_POINT else period
    ts, thigh, knee = prior_table(lunar_leap_cmd(a.lunar_leap), os.path.abspath(a.main_points),
                                  period, a.table_dt)
    hip_splay = float(mp.get("hip_splay", 0.0))
    prior = Prior(ts, thigh, knee, period, hip_splay)
    settings = dict(SETTINGS, dt=a.dt)
    jumps, fall_t, duration = run(a.urdf, prior, a.clock, hold_at, a.jumps, settings)
    path = os.path.abspath(a.main_points)
    rel = os.path.relpath(path, ROOT) if path.startswith(ROOT + os.sep) else path
    fixture = dict(
        generator="scripts/reference/pybullet_jump.py",
        pybullet=importlib.metadata.version("pybullet"),
        main_points_file=rel,
        clock=a.clock,
        table_dt=ts[1] - ts[0],
        settings=settings,
        main_points=dict(period=period, interpolant=mp.get("interpolant", "cubic"), point=points,
                         **({"hip_splay": hip_splay} if hip_splay else {})),
        fell=fall_t is not None,
        fall_t=fall_t,
        duration=duration,
        jumps=jumps,
    )
    with open(a.out, "w") as f:
        json.dump(fixture, f, indent=1)
        f.write("\n")
    for j in jumps:
        print(f"jump {j['index']}: liftoff {j['liftoff_t']:.3f} s, touchdown {j['touchdown_t']:.3f} s, "
              f"apex {j['apex_height']:.4f} m, distance {j['distance']:.3f} m")
    print(f"{len(jumps)} jumps, fell {fall_t}, {duration:.3f} s simulated → {a.out}")
    if len(jumps) < a.jumps:
        sys.exit(f"only {len(jumps)} of {a.jumps} jumps (fell at {fall_t})")


if __name__ == "__main__":
    main()
