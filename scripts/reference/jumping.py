"""The plane jump of `lunar-env`'s `JumpEnv`, engine-agnostic, for the peers (PyBullet, MuJoCo).

Shared by `pybullet_jump.py` (the fixture of the prior alone) and `transfer.py` (the transfer
harness: MPTG alone and committed policies in other engines). Everything here mirrors a piece
of our engine, named in each docstring:

- `Prior`: a(τ) from `lunar-leap mptg show`'s table (crates/mptg/src/mptg.rs), linear in τ;
- `Clock`: crates/mptg/src/clock.rs `PriorClock` (touchdown: held at point 5 in flight);
- `Tracker`: crates/env/src/metrics.rs `JumpTracker` on the plane, plus the trunk attitude at
  each touchdown;
- `StageMachine`: crates/env/src/stage.rs `StageMachine` (takeoff → flight → landing →
  recovery), fed once per physics step as `JumpEnv::step` does, for `stage_bound_scale`;
- `observation`: crates/env/src/jump.rs `write_obs` (53 slots, f32);
- `residual`: `JumpEnv::joint_bound` × clip(action) (bounds from the contacts and the stage at
  the control step's start, `stance_bound_scale` one number or one per stage, held over its
  substeps);
- `stage_substeps`: `JumpEnv::substeps_in` (a control step lasts the `stage_control_dt` period
  of the stage it starts in, else `control_dt`);
- `pd_torque`: the simulator's explicit PD, τ = Kp(q* − q) − Kd q̇ clipped to the effort;
- `load_policy`: SAC (tanh(μ)) and PPO (normalised observation, clip(μ)) from safetensors;
- `reset_draws`: `JumpEnv::reset`'s noise (same order and bounds; numpy's generator, so the
  same seed gives other draws than ChaCha8: episodes are unseen, not replayed);
- `run_episode`: `JumpEnv::reset` + `step` on any `Engine` (see its docstring).
"""
import bisect
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
URDF = os.path.join(ROOT, "assets", "a1", "a1.urdf")
TOE_RADIUS = 0.02
LEGS = ("FR", "FL", "RR", "RL")
PARTS = ("hip", "upper", "lower")
N_JOINTS = 12
OBS_DIM = 53
# crates/env/src/jump.rs observation scales
LIN_VEL_SCALE, ANG_VEL_SCALE, JOINT_VEL_SCALE = 0.5, 0.25, 0.05
PRE_LANDING_POINT = 4  # 0-based index of point 5 (crates/mptg/src/clock.rs)
STAGES = ("takeoff", "flight", "landing", "recovery")  # crates/env/src/stage.rs `Stage::index`
# StageSettings::default() (crates/env/src/stage.rs), the `[env.stages]` table's defaults
STAGE_SETTINGS = dict(contact_force=0.5, liftoff_time=0.1, settle_speed=0.05, settle_time=0.1)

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
    fall_ignores_feet_interior=False,
    velocity_feedforward=True,
)


def time_for_jumps(jumps, period):
    """crates/env/src/trials.rs `time_for_jumps`: twice the open-loop time, room for the
    touchdown clock's hold in every flight (a lunar cycle lasts ~1.6 T)."""
    return 2.0 * (jumps + 1.0) * period


def strip_visuals(urdf):
    """A copy of `urdf` without <visual> elements (PyBullet refuses missing meshes)."""
    import re
    with open(urdf) as f:
        text = f.read()
    stripped = re.sub(r"<visual>.*?</visual>", "", text, flags=re.S)
    if stripped == text:
        return urdf
    fd, path = tempfile.mkstemp(suffix=".urdf")
    with os.fdopen(fd, "w") as f:
        f.write(stripped)
    return path


def load_json(path):
    with open(path) as f:
        return json.load(f)


def lunar_leap_cmd(explicit):
    """The command prefix that runs the lunar-leap CLI: `explicit` (a binary), else cargo."""
    if explicit:
        return [os.path.abspath(explicit)]
    return ["cargo", "run", "--release", "-q", "-p", "lunar-leap", "--"]


def prior_table(cmd, points_file, period, table_dt):
    """(times, thigh, knee) over one period from `lunar-leap mptg show`, plus the seam sample."""
    n = max(2, int(math.ceil(period / table_dt)))
    out = tempfile.mkdtemp(prefix="jump_mptg_")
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


def read_main_points(path):
    import tomllib
    with open(path, "rb") as f:
        mp = tomllib.load(f)
    points = [dict(t=float(q["t"]), x=float(q["x"]), z=float(q["z"])) for q in mp["point"]]
    return mp, points


class Prior:
    """a(τ): the `mptg show` table interpolated linearly, τ wrapped into [0, T)."""

    def __init__(self, ts, thigh, knee, period, hip_splay=0.0):
        self.ts, self.thigh, self.knee, self.period = ts, thigh, knee, period
        self.dt = ts[1] - ts[0]
        # outward: right legs (FR, RR) −, left legs (FL, RL) +
        self.hips = [-hip_splay if leg.endswith("R") else hip_splay for leg in LEGS]
        self._hips = np.array(self.hips)

    @classmethod
    def from_file(cls, points_file, lunar_leap=None, table_dt=2.5e-4):
        mp, _ = read_main_points(points_file)
        period = float(mp["period"])
        ts, thigh, knee = prior_table(lunar_leap_cmd(lunar_leap), os.path.abspath(points_file),
                                      period, table_dt)
        return cls(ts, thigh, knee, period, float(mp.get("hip_splay", 0.0)))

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

    def array(self, tau):
        th, kn = self.legs(tau)
        out = np.empty(N_JOINTS)
        out[0::3], out[1::3], out[2::3] = self._hips, th, kn
        return out


class Clock:
    """crates/mptg/src/clock.rs `PriorClock`."""

    def __init__(self, mode, period, hold_at):
        self.mode, self.period, self.hold_at = mode, period, hold_at
        self.tau = 0.0

    def reset(self, start):
        self.tau = start % self.period

    def advance(self, dt, touching):
        """One physics step; True when the cycle wrapped (τ passed T back to 0)."""
        nxt = self.tau + dt
        holding = (self.mode == "touchdown" and not touching and self.tau <= self.hold_at
                   and nxt >= self.hold_at)
        if holding:
            nxt = self.hold_at
        wrapped = nxt >= self.period
        self.tau = nxt - self.period if wrapped else nxt
        return wrapped


class StageMachine:
    """crates/env/src/stage.rs `StageMachine`: the stage (index into `STAGES`) from one sample
    per physics step (t, trunk v_z in the world frame, the four foot normal forces, whether the
    prior's cycle wrapped). Same rules and strict/non-strict comparisons:

    - takeoff → flight: every foot force ≤ `contact_force` for more than `liftoff_time`, v_z > 0;
    - flight → landing: v_z ≤ 0 or a foot in contact;
    - landing → recovery: touched down since the apex and max(0, −v_z) < `settle_speed` for
      more than `settle_time`;
    - recovery → takeoff: the cycle wrapped since flight began (remembered from flight and
      landing)."""

    def __init__(self, settings=None):
        self.s = dict(STAGE_SETTINGS, **(settings or {}))
        self.reset(0.0)

    def reset(self, t):
        self.stage, self.entered_at = 0, t
        self.airborne_since = self.settled_since = None
        self.touched_down = self.pending_wrap = False

    def _go(self, to, t):
        self.stage, self.entered_at = to, t
        self.airborne_since = self.settled_since = None
        if to == 2:
            self.touched_down = False
        elif to in (0, 1):
            self.pending_wrap = False
        return to

    def update(self, t, vz, forces, wrapped):
        """Feeds one sample; returns the new stage index if it changed, else None."""
        s = self.s
        contact = any(f > s["contact_force"] for f in forces)
        if self.stage != 0:
            self.pending_wrap |= bool(wrapped)
        if self.stage == 0:
            if contact:
                self.airborne_since = None
                return None
            if self.airborne_since is None:
                self.airborne_since = t
            return self._go(1, t) if t - self.airborne_since > s["liftoff_time"] and vz > 0.0 else None
        if self.stage == 1:
            return self._go(2, t) if vz <= 0.0 or contact else None
        if self.stage == 2:
            self.touched_down |= contact
            if self.touched_down and -vz < s["settle_speed"]:
                if self.settled_since is None:
                    self.settled_since = t
                return self._go(3, t) if t - self.settled_since > s["settle_time"] else None
            self.settled_since = None
            return None
        return self._go(0, t) if self.pending_wrap else None


class Tracker:
    """crates/env/src/metrics.rs `JumpTracker` on flat ground (support height 0); each jump also
    records the trunk roll and pitch at touchdown, and each flight the trunk pitch 1 s and 2 s
    after its feet left the ground (`flights`, with the trunk-frame pitch rate, the trunk height
    and world v_z at 1 s: the spin and the climb the push left, measured also in flights that
    tip over before touching down)."""

    PROBES = (1.0, 2.0)

    def __init__(self, contact_force, liftoff_time, min_rise, xy0):
        self.f, self.tl, self.rise = contact_force, liftoff_time, min_rise
        self.jumps, self.last_xy, self.flights = [], list(xy0), []
        self.air, self.in_flight, self.apex = None, False, (-math.inf, 0.0)
        self.probed = 0

    def update(self, t, pos, forces, rpy=(0.0, 0.0, 0.0), pitch_rate=0.0, vz=0.0):
        if not any(f > self.f for f in forces):
            if self.air is None:
                self.air = (t, pos[0], pos[1], pos[2])
            if not self.in_flight and t - self.air[0] > self.tl:
                self.in_flight = True
            if self.in_flight and self.probed < len(self.PROBES) and t - self.air[0] >= self.PROBES[self.probed]:
                if self.probed == 0:
                    self.flights.append(dict(liftoff_t=self.air[0], pitch_1s=rpy[1], pitch_rate_1s=pitch_rate,
                                             z_1s=pos[2], vz_1s=vz, pitch_2s=None))
                else:
                    self.flights[-1]["pitch_2s"] = rpy[1]
                self.probed += 1
            if pos[2] > self.apex[0]:
                self.apex = (pos[2], t)
            return
        self.probed = 0
        if self.in_flight and self.apex[0] - self.air[3] > self.rise:
            dist = math.hypot(pos[0] - self.last_xy[0], pos[1] - self.last_xy[1])
            self.jumps.append(dict(index=len(self.jumps) + 1, liftoff_t=self.air[0], touchdown_t=t,
                                   apex_t=self.apex[1], apex_z=self.apex[0],
                                   apex_height=self.apex[0] - 0.0, ground_left=0.0,
                                   distance=dist, liftoff_xy=[self.air[1], self.air[2]],
                                   touchdown_xy=[pos[0], pos[1]],
                                   touchdown_roll=rpy[0], touchdown_pitch=rpy[1]))
            self.last_xy = [pos[0], pos[1]]
        self.in_flight, self.air, self.apex = False, None, (pos[2], t)


def ballistic_apex(z, vz, gravity):
    """The height a point at `z` rising at `vz` (world, m/s) reaches in free fall under
    `gravity` (m/s²): z + max(vz, 0)²/(2g). From a flight's 1-s probe it estimates the trunk's
    apex for flights that tip over before their apex."""
    return z + max(vz, 0.0) ** 2 / (2.0 * gravity)


def quat_to_rpy(x, y, z, w):
    """ZYX Euler angles (roll, pitch, yaw) of a unit quaternion (x, y, z, w): lunar-sim's
    `quat_to_rpy` (pitch > 0 nose down)."""
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    s = max(-1.0, min(1.0, 2 * (w * y - z * x)))
    pitch = math.asin(s)
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def quat_from_roll_pitch(roll, pitch):
    """q_y(pitch) · q_x(roll) as (x, y, z, w), as `JumpEnv::spawn`."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    return (cp * sr, sp * cr, -sp * sr, cp * cr)


def quat_matrix(x, y, z, w):
    """Rotation matrix (world_from_body) of a unit quaternion (x, y, z, w)."""
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def observation(state, tau, period, effort, contact_force, ground_left=0.0):
    """`JumpEnv::write_obs`: the 53-slot f32 observation of a state dict with `pos` (trunk
    origin, world), `quat` (x, y, z, w), `lin_vel` (trunk origin, world), `ang_vel` (trunk
    frame), `q`, `qd`, `tau` (joint order FR, FL, RR, RL × hip, thigh, knee), `foot_forces`;
    `tau` the prior clock's time, `effort` the joints' effort limits."""
    quat = np.asarray(state["quat"], dtype=np.float64)
    sign = -1.0 if quat[3] < 0.0 else 1.0
    eff = np.asarray(effort, dtype=np.float64)
    phase = tau / period * 2.0 * math.pi
    obs = np.concatenate([
        [state["pos"][2] - ground_left],
        sign * quat,
        np.asarray(state["lin_vel"]) * LIN_VEL_SCALE,
        np.asarray(state["ang_vel"]) * ANG_VEL_SCALE,
        np.asarray(state["q"]),
        np.asarray(state["qd"]) * JOINT_VEL_SCALE,
        np.where((eff > 0) & np.isfinite(eff), np.asarray(state["tau"]) / np.where(eff > 0, eff, 1.0),
                 np.asarray(state["tau"])),
        (np.asarray(state["foot_forces"]) > contact_force).astype(np.float64),
        [math.sin(phase), math.cos(phase)],
    ])
    return obs.astype(np.float32)


def stance_in(stance_scale, stage):
    """crates/env/src/stance_scale.rs `StanceScale::in_stage`: `stance_bound_scale` is one
    number (every stage) or four (`[takeoff, flight, landing, recovery]`)."""
    if isinstance(stance_scale, (int, float)):
        return float(stance_scale)
    return float(stance_scale[stage])


def phase_scale(stance_scale, stage_scale, stage, touching):
    """`JumpEnv::phase_bound_scale`: the stance scale of `stage` when a foot touches the
    ground (else 1) × `stage`'s `stage_bound_scale` entry (`stage_scale` a list of four)."""
    return (stance_in(stance_scale, stage) if touching else 1.0) * stage_scale[stage]


def joint_bounds(bound, scale, stance_scale, touching, stage_scale=1.0, stage=0):
    """`JumpEnv::joint_bound` for every joint: bound × type scale (hip, thigh, knee) × (the
    stance scale of `stage` when a foot touches the ground at the control step's start, else
    1) × the current stage's `stage_bound_scale` entry (`stage_scale`, a number), in our order
    of operations."""
    phase = (stance_in(stance_scale, stage) if touching else 1.0) * stage_scale
    return np.array([bound * scale[j % 3] * phase for j in range(N_JOINTS)])


def substeps(period, dt):
    """crates/env/src/settings.rs `substeps`: physics steps of a control period, None unless
    `period` is a whole multiple (≥ 1) of `dt`."""
    n = round(period / dt)
    return n if n >= 1 and abs(n * dt - period) <= 1e-9 * max(period, dt) else None


def stage_substeps(control_dt, dt, stage_control_dt=None):
    """`JumpEnv::substeps_in` for the four stages: a control step that starts in stage k lasts
    `stage_control_dt[k]` (else `control_dt`), in physics steps. A period that is not a whole
    multiple of `dt` raises ValueError naming it."""
    keys = [("control_dt", control_dt)] * 4 if stage_control_dt is None else \
        [(f"stage_control_dt[{k}]", p) for k, p in enumerate(stage_control_dt)]
    if len(keys) != 4:
        raise ValueError(f"stage_control_dt = {stage_control_dt!r}: must hold 4 periods "
                         "(takeoff, flight, landing, recovery)")
    out = []
    for key, p in keys:
        n = substeps(float(p), dt) if isinstance(p, (int, float)) and math.isfinite(p) and p > 0 else None
        if n is None:
            raise ValueError(f"{key} = {p!r}: must be > 0 s and a whole multiple (≥ 1) of dt = {dt}")
        out.append(n)
    return out


def residual(action, bounds):
    """The residual added to the prior over one control step (rad)."""
    return bounds * np.clip(np.asarray(action, dtype=np.float32), -1.0, 1.0).astype(np.float64)


def joint_limits(urdf=URDF):
    """The URDF `<limit>` of the 12 actuated joints as arrays `lower`, `upper` (rad) and `effort`
    (N·m), leg order `LEGS` × `PARTS` (each `<leg>_<part>_joint`)."""
    import xml.etree.ElementTree as ET
    limits = {j.get("name"): j.find("limit") for j in ET.parse(urdf).getroot().iter("joint")}
    names = [f"{leg}_{part}_joint" for leg in LEGS for part in PARTS]
    return {k: np.array([float(limits[n].get(k)) for n in names])
            for k in ("lower", "upper", "effort")}


def pd_torque(kp, kd, targets, q, qd, effort):
    """Explicit PD clipped to the effort (lunar-sim `Actuation::compute` inside the limits)."""
    t = kp * (np.asarray(targets) - np.asarray(q)) - kd * np.asarray(qd)
    e = np.asarray(effort)
    return np.clip(t, -e, e)


class Policy:
    """A committed policy on numpy: `act(obs)` → the deterministic action in [−1, 1]^12."""

    def __init__(self, path, task="plane"):
        from safetensors import safe_open
        with safe_open(str(path), framework="np") as f:
            meta = f.metadata() or {}
            self.t = {k: f.get_tensor(k) for k in f.keys()}
        self.meta, self.path = meta, str(path)
        self.kind = "ppo" if meta.get("format") == "lunar-leap-ppo-policy" else "sac"
        if self.kind == "sac" and meta.get("format") != "lunar-leap-policy":
            raise ValueError(f"{path}: unknown policy format {meta.get('format')!r}")
        tasks = json.loads(meta["tasks"]) if "tasks" in meta else [task]
        names = [x if isinstance(x, str) else str(x) for x in tasks]
        self.k = names.index(task) if task in names else 0
        self.act_dim = int(meta["act_dim"])
        n = len(json.loads(meta["hidden_sizes"])) + 1
        self.layers = [(self.t[f"task{self.k}.{2 * i}.weight"], self.t[f"task{self.k}.{2 * i}.bias"])
                       for i in range(n)]
        self.config = meta.get("config", "")

    def act(self, obs):
        x = np.asarray(obs, dtype=np.float32)
        if self.kind == "ppo" and self.meta.get("normalize_obs") == "true":
            clip = np.float32(float(self.meta["obs_clip"]))
            x = np.clip((x - self.t[f"task{self.k}.obs_shift"]) * self.t[f"task{self.k}.obs_scale"],
                        -clip, clip)
        for i, (w, b) in enumerate(self.layers):
            x = x @ w.T + b
            if i < len(self.layers) - 1:
                x = np.maximum(x, np.float32(0.0))
        if self.kind == "ppo":
            return np.clip(x, -1.0, 1.0)
        return np.tanh(x[..., :self.act_dim])


def reset_draws(rng, noise, n_joints=N_JOINTS):
    """`JumpEnv::reset`'s draws in its order: start τ, joint offsets, roll, pitch, the
    (linear world, angular trunk) velocity kick; each uniform in ± its bound, 0 if unset."""
    def draw(b):
        return float(rng.uniform(-b, b)) if b > 0 else 0.0
    start = -abs(draw(noise.get("phase_window", 0.0)))
    joints = [draw(noise.get("joint_noise", 0.0)) for _ in range(n_joints)]
    roll, pitch = draw(noise.get("attitude_noise", 0.0)), draw(noise.get("attitude_noise", 0.0))
    kick = [draw(noise.get("linear_velocity_noise", 0.0)) for _ in range(3)] + \
           [draw(noise.get("angular_velocity_noise", 0.0)) for _ in range(3)]
    return start, joints, roll, pitch, kick


class Engine:
    """What `run_episode` needs of a peer (PyBullet, MuJoCo): joint order FR, FL, RR, RL ×
    (hip, thigh, knee), explicit PD at every physics step.

    - `effort`: the 12 effort limits (N·m);
    - `place(pose, roll, pitch, clearance)`: level at x = y = 0 with trunk roll and pitch, joints
      `pose`, at rest, the lowest foot sphere `clearance` above the ground;
    - `kick(linear_world, angular_trunk)`: adds to the trunk velocity;
    - `step(targets, kp, kd)`: one physics step of PD (returns the applied torques);
    - `state()`: the dict of `observation` (+ `rpy`);
    - `contacts()`: (foot normal forces, penetrating non-foot contact points, trunk or hip on
      the ground).
    """


def run_episode(engine, prior, clock_mode, hold_at, jumps, s, policy=None, bound=None,
                noise=None, seed=0, time_limit=None, stages=None, log=None, stage_control_dt=None,
                hold_residual_in_stage=None, takeoff_offset=None):
    """One episode of `JumpEnv` (reset, then control steps over physics steps of `dt`) on
    `engine`, until `jumps` jumps, a plain fall (trunk or hip on the ground, |roll| or
    |pitch| > 90°) or the time limit. A control step lasts the period of the stage it starts in
    (`stage_control_dt`, four periods; None: `control_dt` everywhere): the policy acts, then
    its residual is held over that many physics steps. `policy` None is MPTG alone (zero
    residual); `bound` = (action_bound, action_bound_scale, stance_bound_scale (one number or
    four, per stage)[, stage_bound_scale]); `stages` the run's `[env.stages]` thresholds;
    `hold_residual_in_stage` (four booleans) keeps, in each such stage, the residual of the
    stage's first control step until the stage ends (the policy's later actions there have no
    effect, as `JumpEnv::step`); `takeoff_offset` (12 joint offsets, rad) is added to the prior
    at every physics step taken in the takeoff stage (`JumpEnv::prior`). Our fall rule (more than `fall_contacts` penetrating
    non-foot contact points in a step, without those inside a foot sphere if `s` sets
    `fall_ignores_feet_interior`) is recorded, not stopped at, so that one run reports
    survival under both rules. Time is our env's, `steps·dt − t0` (the world's step count
    from the spawn, minus the settle's), so that the stage and jump timers compare the same
    floats as ours. `log`, a list, gets one dict per control step (t at its start, stage,
    touching, the bounds' phase multiplier, max |residual|, its physics steps, whether the
    residual was held from an earlier step). Returns a dict."""
    dt = s["dt"]
    periods = stage_substeps(s["control_dt"], dt, stage_control_dt)
    hold = list(hold_residual_in_stage) if hold_residual_in_stage is not None else [False] * 4
    held_in = None  # the stage whose first step's residual is being held
    offset = np.asarray(takeoff_offset, dtype=np.float64) if takeoff_offset is not None else None
    stage_scale = list(bound[3]) if bound is not None and len(bound) > 3 else [1.0] * 4
    rng = np.random.default_rng(seed)
    start, joint_noise, roll, pitch, kick = reset_draws(rng, noise or {})
    clock = Clock(clock_mode, prior.period, hold_at)
    clock.reset(start)
    pose = prior.array(clock.tau) + np.asarray(joint_noise)
    engine.place(pose, roll, pitch, s["spawn_clearance"])
    settle = int(round(s["settle_time"] / dt))
    for _ in range(settle):
        engine.step(pose, s["kp"], s["kd"])
    t0 = settle * dt
    machine = StageMachine(stages)
    if any(kick):
        engine.kick(kick[:3], kick[3:])
    forces = engine.contacts()[0]
    st = engine.state()
    tracker = Tracker(s["contact_force"], s["liftoff_time"], s["min_rise"], st["pos"][:2])
    ff = s["kd"] / s["kp"] if s["velocity_feedforward"] else 0.0
    limit = time_limit if time_limit is not None else time_for_jumps(jumps, prior.period)
    k, our_fall, plain_fall = 0, None, None
    res = np.zeros(N_JOINTS)
    res_sq, n_ctrl = 0.0, 0
    while len(tracker.jumps) < jumps and k * dt < limit - 0.5 * dt:
        # the period and bounds of this step, from the stage and contacts at its start
        stage = machine.stage
        sub = periods[stage]
        if policy is not None:
            touching = any(f > s["contact_force"] for f in forces)
            held = hold[stage] and held_in == stage
            if not held:
                obs = observation(st, clock.tau, prior.period, engine.effort, s["contact_force"])
                bounds = joint_bounds(*bound[:3], touching, stage_scale[stage], stage)
                res = residual(policy.act(obs), bounds)
                held_in = stage if hold[stage] else None
            res_sq += float(np.mean(res ** 2))
            n_ctrl += 1
            if log is not None:
                log.append(dict(t=(settle + k) * dt - t0, stage=stage, touching=touching,
                                phase=phase_scale(bound[2], stage_scale, stage, touching),
                                residual=float(np.max(np.abs(res))), substeps=sub, held=held))
        for _ in range(sub):
            tau = clock.tau
            a = prior.array(tau)
            if offset is not None and machine.stage == 0:
                a = a + offset
            if ff:
                a = a + ff * (prior.array(tau + dt) - prior.array(tau - dt)) / (2 * dt)
            engine.step(a + res, s["kp"], s["kd"])
            k += 1
            t = (settle + k) * dt - t0
            forces, other, inside, body_down = engine.contacts()
            if s.get("fall_ignores_feet_interior", False):
                other -= inside
            st = engine.state()
            wrapped = clock.advance(dt, any(f > s["contact_force"] for f in forces))
            tracker.update(t, st["pos"], forces, st["rpy"], float(st["ang_vel"][1]), float(st["lin_vel"][2]))
            machine.update(t, st["lin_vel"][2], forces, wrapped)
            if our_fall is None and other > s["fall_contacts"]:
                our_fall = t
            tipped = abs(st["rpy"][0]) > 0.5 * math.pi or abs(st["rpy"][1]) > 0.5 * math.pi
            if body_down or tipped:
                plain_fall = t
                break
        if plain_fall is not None:
            break
    done = tracker.jumps
    ours = [j for j in done if our_fall is None or j["touchdown_t"] <= our_fall]
    return dict(seed=seed, jumps=done, flights=tracker.flights, our_fall_t=our_fall, plain_fall_t=plain_fall,
                jumps_ours=len(ours), jumps_plain=len(done), duration=k * dt,
                survived_ours=our_fall is None and len(done) >= jumps,
                survived_plain=plain_fall is None and len(done) >= jumps,
                residual_rms=math.sqrt(res_sq / n_ctrl) if n_ctrl else 0.0)
