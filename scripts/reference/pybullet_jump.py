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
  touchdowns; the trunk's roll and pitch (ZYX, pitch > 0 nose down) at each touchdown. A
  physics step with more than one penetrating non-foot contact point is a fall;
- time limit 2·(jumps + 1)·T (`time_limit`: room for the touchdown clock's hold in flight).

The prior, clock, tracker and episode loop are scripts/reference/jumping.py's, shared with the
transfer harness transfer.py; the PyBullet robot is engines.py's `PyBulletA1`.

Two PyBullet traps this script avoids (each cost a wrong answer): `changeDynamics` with
`maxJointVelocity` on the links silently leaves their friction at 0.5 (the feet then slide at
μ 0.4 and the jump pitches over); and `getContactPoints` also lists manifold points still
millimetres above the ground (a thigh box 2 mm up counted as a fall).

The lunar-leap CLI: `cargo run --release -q -p lunar-leap --` (this tree's prior, rebuilt if
needed), or a built binary given by `--lunar-leap PATH`.

usage (regenerates the committed fixture for the default main points):
    python3 scripts/reference/pybullet_jump.py --out tests/fixtures/jump_pb.json
options: [--main-points assets/mptg/paper.toml] [--clock touchdown|open_loop] [--jumps 3]
         [--table-dt 0.00025] [--dt 0.001] [--lunar-leap PATH] [--urdf assets/a1/a1.urdf]
The Rust side: crates/env/tests/pybullet_jump.rs (reads the fixture's own main points and clock).
"""
import argparse
import importlib.metadata
import json
import os
import sys

import jumping as J
from engines import PyBulletA1

# kept under their old names for the callers of this script's module
SETTINGS, PRE_LANDING_POINT, ROOT = J.SETTINGS, J.PRE_LANDING_POINT, J.ROOT


def time_limit(jumps, period):
    """Simulated time allowed for `jumps` jumps: `jumping.time_for_jumps` (2·(jumps + 1)·T).
    The old limit (jumps + 2)·T + 10 ignored the clock's hold in flight (a lunar cycle lasts
    ~1.6 T) and stopped `--jumps 20` at 16 jumps."""
    return J.time_for_jumps(jumps, period)


def run(urdf, prior, mode, hold_at, jumps, s):
    """The prior alone (zero residual, no reset noise) in PyBullet until `jumps` jumps or a
    fall: (jumps before our fall rule's first fall, fall time, simulated time)."""
    r = PyBulletA1(s, urdf)
    try:
        out = J.run_episode(r, prior, mode, hold_at, jumps, s, time_limit=time_limit(jumps, prior.period))
    finally:
        r.close()
    fall_t = out["our_fall_t"]
    done = [j for j in out["jumps"] if fall_t is None or j["touchdown_t"] <= fall_t]
    for j in done:
        for k in ("apex_z", "apex_height", "touchdown_roll", "touchdown_pitch"):
            j[k] = float(j[k])
    return done, fall_t, out["duration"] if fall_t is None else fall_t


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--main-points", default=os.path.join(ROOT, "assets", "mptg", "paper.toml"))
    ap.add_argument("--clock", choices=("touchdown", "open_loop"), default="touchdown")
    ap.add_argument("--jumps", type=int, default=3)
    ap.add_argument("--table-dt", type=float, default=2.5e-4)
    ap.add_argument("--dt", type=float, default=SETTINGS["dt"],
                    help="physics step (s); not the task's default → the Rust test rejects the fixture")
    ap.add_argument("--lunar-leap", default=None)
    ap.add_argument("--urdf", default=os.path.join(ROOT, "assets", "a1", "a1.urdf"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    mp, points = J.read_main_points(a.main_points)
    period = float(mp["period"])
    hold_at = points[PRE_LANDING_POINT]["t"] if len(points) > PRE_LANDING_POINT else period
    prior = J.Prior.from_file(a.main_points, a.lunar_leap, a.table_dt)
    ts = prior.ts
    hip_splay = float(mp.get("hip_splay", 0.0))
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
              f"apex {j['apex_height']:.4f} m, distance {j['distance']:.3f} m, touchdown roll "
              f"{j['touchdown_roll']:+.3f} pitch {j['touchdown_pitch']:+.3f} rad")
    print(f"{len(jumps)} jumps, fell {fall_t}, {duration:.3f} s simulated → {a.out}")
    if len(jumps) < a.jumps:
        sys.exit(f"only {len(jumps)} of {a.jumps} jumps (fell at {fall_t})")


if __name__ == "__main__":
    main()
