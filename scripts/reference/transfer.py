#!/usr/bin/env python3
"""Transfer harness: MPTG alone and committed policies of the plane task in PyBullet and MuJoCo,
with our JumpEnv's observation, residual bounds, PD law, clock and reset (scripts/reference/
jumping.py; engines in engines.py).

A controller is `mptg:RUN` (the run's prior alone) or a policy file. Its run directory's
config.toml gives the `[env]` settings (action_bound, action_bound_scale, stance_bound_scale,
stage_bound_scale, `[env.stages]` thresholds, stage_control_dt, hold_residual_in_stage,
takeoff_offset, time_limit, fall_ignores_feet_interior, `[env.reset]` noise; JumpSettings' defaults where absent; any other key is refused
unless at its default, `check_env`) and main_points.toml the prior. `[env.randomisation]` is not applied
(episodes are unperturbed: pitch_kick 0, as our K = 0 evaluations). Engines: `pybullet`,
`mujoco-default` (pyramidal cone, solref 0.02), `mujoco-elliptic`, `mujoco-stiff` (solref 0.005).

Per jump: apex, distance, lift-off and touchdown times, trunk roll and pitch at touchdown. Per
episode: survival under our fall rule (more than one penetrating non-foot contact point in a
physics step; without the points inside a foot sphere if the run sets
`fall_ignores_feet_interior`) and a plain one (trunk or hip on the ground, |roll| or |pitch| > 90°).

usage:
    python3 scripts/reference/transfer.py --out runs/transfer/grid.json \\
        --controllers mptg:results/history/3m-drl-sac/seed0 results/history/3m-drl-sac/seed0/policy_best.safetensors ... \\
        [--engines pybullet mujoco-default mujoco-elliptic mujoco-stiff] [--episodes 10] \\
        [--jumps 20] [--seed 1000] [--lunar-leap target/release/lunar-leap]
    python3 scripts/reference/transfer.py --check-trace TRACE.json --run RUN --policy FILE
        (TRACE from `cargo run --release -p lunar-rl --example trace_jump`)
    python3 scripts/reference/transfer.py --check-stages TRACE.json[.gz] --run RUN
        (TRACE from `cargo run --release -p lunar-rl --example trace_stages`)
    python3 scripts/reference/transfer.py --table runs/transfer/grid.json [more.json] \\
        [--ours OURS.json ...] > table.md
        (OURS from `cargo run --release -p lunar-rl --example touchdown_attitude`)
"""
import argparse
import json
import math
import os
import sys
import time
import tomllib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jumping as J  # noqa: E402

# JumpSettings::default()'s values of the keys the harness reads (crates/env/src/settings.rs;
# stage_control_dt None: every control step lasts control_dt)
DEFAULT_ENV = dict(action_bound=0.3, action_bound_scale=[1.0, 1.0, 1.0], stance_bound_scale=1.0,
                   stage_bound_scale=[1.0, 1.0, 1.0, 1.0], time_limit=20.0, stage_control_dt=None,
                   hold_residual_in_stage=[False, False, False, False], takeoff_offset=[0.0] * 12,
                   fall_ignores_feet_interior=False)
# `[env]` keys the harness does not apply: allowed only at these values (JumpSettings'
# defaults); `randomisation` and `reward` are left out on purpose (unperturbed episodes; the
# reward does not act), any other key is refused
UNAPPLIED = dict(action_mode="residual", clock="touchdown", velocity_feedforward=True,
                 control_dt=J.SETTINGS["control_dt"])
IGNORED = ("randomisation", "reward")


def check_env(env):
    """ValueError naming the first `[env]` key of a run that the harness would not apply as
    our JumpEnv does (another value of an `UNAPPLIED` key, or a key it does not know)."""
    known = set(DEFAULT_ENV) | set(UNAPPLIED) | set(IGNORED) | {"reset", "stages", "sim"}
    for key, value in env.items():
        if key == "sim":
            run_gains(env)
        elif key not in known:
            raise ValueError(f"[env] {key}: not applied by the transfer harness")
        if key in UNAPPLIED and value != UNAPPLIED[key]:
            raise ValueError(f"[env] {key} = {value!r}: the harness runs only {UNAPPLIED[key]!r}")


def run_settings(run):
    """(env table, main-points file) of a run directory."""
    with open(os.path.join(run, "config.toml"), "rb") as f:
        cfg = tomllib.load(f)
    check_env(cfg.get("env", {}))
    env = dict(DEFAULT_ENV, **cfg.get("env", {}))
    return env, os.path.join(run, "main_points.toml")


def stance_scale(value):
    """`stance_bound_scale` of a run's `[env]` table: one number (a float, as every older
    config) or four, one per stage (a list); each in [0, 1], else ValueError naming it."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        items, out = [("stance_bound_scale", value)], float(value)
    elif isinstance(value, list) and len(value) == 4:
        items, out = [(f"stance_bound_scale[{k}]", v) for k, v in enumerate(value)], [float(v) for v in value]
    else:
        raise ValueError(f"stance_bound_scale = {value!r}: one number or four (takeoff, flight, "
                         "landing, recovery)")
    for key, v in items:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0.0 <= v <= 1.0:
            raise ValueError(f"{key} = {v!r}: must be in [0, 1] (a multiple of the residual bound in stance)")
    return out


def run_bound(env):
    """`run_episode`'s bound tuple of a run's `[env]` table: (action_bound, action_bound_scale,
    stance_bound_scale (a float, or a list of four per stage), stage_bound_scale)."""
    return (float(env["action_bound"]), [float(x) for x in env["action_bound_scale"]],
            stance_scale(env["stance_bound_scale"]), [float(x) for x in env["stage_bound_scale"]])


def run_hold(env):
    """A run's `hold_residual_in_stage`: four booleans, else ValueError naming it."""
    hold = env["hold_residual_in_stage"]
    if not (isinstance(hold, list) and len(hold) == 4 and all(isinstance(h, bool) for h in hold)):
        raise ValueError(f"hold_residual_in_stage = {hold!r}: four booleans (takeoff, flight, landing, recovery)")
    return list(hold)


def run_offset(env):
    """A run's `takeoff_offset`: 12 finite joint offsets (rad), else ValueError naming it."""
    off = env["takeoff_offset"]
    if not (isinstance(off, list) and len(off) == J.N_JOINTS):
        raise ValueError(f"takeoff_offset = {off!r}: 12 joint offsets (rad)")
    for k, v in enumerate(off):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ValueError(f"takeoff_offset[{k}] = {v!r}: must be finite (rad)")
    return [float(v) for v in off]


def run_gains(env):
    """A run's PD gains (kp, kd): `J.SETTINGS`' unless `[env.sim.actuation]` sets them. The
    harness applies one kp and one kd on every joint, so the table may hold only `kp`, `kd`
    and `gains` entries repeating them; anything else under `[env.sim]` is a ValueError naming
    it."""
    sim = env.get("sim", {})
    for key in sim:
        if key != "actuation":
            raise ValueError(f"[env.sim] {key}: not applied by the transfer harness")
    act = sim.get("actuation", {})
    for key in act:
        if key not in ("kp", "kd", "gains"):
            raise ValueError(f"[env.sim.actuation] {key}: not applied by the transfer harness")
    gains = {k: act.get(k, J.SETTINGS[k]) for k in ("kp", "kd")}
    for k, v in gains.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v >= 0.0):
            raise ValueError(f"[env.sim.actuation] {k} = {v!r}: must be finite and >= 0")
    for i, g in enumerate(act.get("gains", [])):
        if {k: g.get(k) for k in ("kp", "kd")} != gains:
            raise ValueError(f"[env.sim.actuation] gains[{i}] = {g!r}: the harness applies one kp and kd "
                             f"on every joint ({gains})")
    return float(gains["kp"]), float(gains["kd"])


def episode_settings(env):
    """`J.SETTINGS` with a run's fall rule (`fall_ignores_feet_interior`, checked boolean) and
    PD gains (`run_gains`)."""
    flag = env.get("fall_ignores_feet_interior", False)
    if not isinstance(flag, bool):
        raise ValueError(f"[env] fall_ignores_feet_interior = {flag!r}: must be true or false")
    kp, kd = run_gains(env)
    return dict(J.SETTINGS, fall_ignores_feet_interior=flag, kp=kp, kd=kd)


def run_keys(env):
    """`run_episode`'s keyword arguments for a run's control keys beyond the bounds:
    `stage_control_dt`, `hold_residual_in_stage`, `takeoff_offset` (each checked)."""
    return dict(stage_control_dt=run_periods(env), hold_residual_in_stage=run_hold(env),
                takeoff_offset=run_offset(env))


def run_periods(env, s=J.SETTINGS):
    """A run's `stage_control_dt` (four periods, s) or None, checked against `s`'s physics step
    (`J.stage_substeps` raises ValueError naming a bad period)."""
    periods = env.get("stage_control_dt")
    if periods is None:
        return None
    periods = list(periods)
    J.stage_substeps(s["control_dt"], s["dt"], periods)
    return [float(p) for p in periods]


def controller(spec):
    """`mptg:RUN` or a policy file (its run directory is its folder, or the folder above a
    snapshot's `policies/`): (label, run, policy)."""
    if spec.startswith("mptg:"):
        run = spec[len("mptg:"):]
        return "MPTG alone", run, None
    run = os.path.dirname(spec)
    if os.path.basename(os.path.normpath(run)) == "policies" and not os.path.exists(os.path.join(run, "config.toml")):
        run = os.path.dirname(os.path.normpath(run))
    return os.path.relpath(spec, J.ROOT) if os.path.isabs(spec) else spec, run, J.Policy(spec)


def summarise(episodes, jumps):
    """Per-cell figures of a list of `run_episode` results."""
    all_j = [j for e in episodes for j in e["jumps"]]
    def stat(key):
        xs = [j[key] for j in all_j]
        return (float(np.mean(xs)), float(np.std(xs))) if xs else (float("nan"), float("nan"))
    first = [e["jumps"][0] for e in episodes if e["jumps"]]
    flight_1 = [e["flights"][0] for e in episodes if e.get("flights")]
    rates_1 = [f["pitch_rate_1s"] for f in flight_1 if f.get("pitch_rate_1s") is not None]
    climbs_1 = [J.ballistic_apex(f["z_1s"], f["vz_1s"], J.SETTINGS["gravity"]) for f in flight_1
                if f.get("vz_1s") is not None]
    return dict(
        episodes=len(episodes),
        survived_ours=sum(e["survived_ours"] for e in episodes),
        survived_plain=sum(e["survived_plain"] for e in episodes),
        jumps_ours=float(np.mean([e["jumps_ours"] for e in episodes])),
        jumps_plain=float(np.mean([e["jumps_plain"] for e in episodes])),
        apex=stat("apex_height"), distance=stat("distance"),
        touchdown_pitch=stat("touchdown_pitch"), touchdown_roll=stat("touchdown_roll"),
        max_abs_touchdown_pitch=max((abs(j["touchdown_pitch"]) for j in all_j), default=float("nan")),
        liftoff_1=float(np.mean([j["liftoff_t"] for j in first])) if first else float("nan"),
        touchdown_1=float(np.mean([j["touchdown_t"] for j in first])) if first else float("nan"),
        residual_rms=float(np.mean([e["residual_rms"] for e in episodes])),
        apex_1=float(np.mean([j["apex_height"] for j in first])) if first else float("nan"),
        touchdown_pitch_1=((float(np.mean([j["touchdown_pitch"] for j in first])),
                            float(np.std([j["touchdown_pitch"] for j in first])))
                           if first else (float("nan"), float("nan"))),
        pitch_1s_1=float(np.mean([f["pitch_1s"] for f in flight_1])) if flight_1 else float("nan"),
        pitch_2s_1=float(np.mean([f["pitch_2s"] for f in flight_1 if f["pitch_2s"] is not None]))
        if any(f["pitch_2s"] is not None for f in flight_1) else float("nan"),
        pitch_rate_1s_1=((float(np.mean(rates_1)), float(np.std(rates_1))) if rates_1
                         else (float("nan"), float("nan"))),
        ballistic_apex_1=float(np.mean(climbs_1)) if climbs_1 else float("nan"),
        jumps=jumps,
    )


def grid(a):
    import engines as E
    out = dict(generator="scripts/reference/transfer.py", argv=sys.argv[1:], jumps=a.jumps,
               seeds=[a.seed + i for i in range(a.episodes)], versions=versions(), cells=[])
    priors = {}
    for spec in a.controllers:
        label, run, policy = controller(spec)
        env, mp_file = run_settings(run)
        if mp_file not in priors:
            priors[mp_file] = J.Prior.from_file(mp_file, a.lunar_leap, a.table_dt)
        prior = priors[mp_file]
        _, points = J.read_main_points(mp_file)
        hold_at = points[J.PRE_LANDING_POINT]["t"] if len(points) > J.PRE_LANDING_POINT else prior.period
        bound = run_bound(env)
        keys = run_keys(env)
        noise = env.get("reset", {})
        # as `lunar-leap eval --jumps N`: the run's time limit, raised to room for N jumps
        limit = max(float(env["time_limit"]), J.time_for_jumps(a.jumps, prior.period))
        for eng in a.engines:
            t0 = time.time()
            eps = []
            for i in range(a.episodes):
                e = E.make_engine(eng, J.SETTINGS)
                try:
                    eps.append(J.run_episode(e, prior, "touchdown", hold_at, a.jumps, episode_settings(env),
                                             policy, bound, noise, a.seed + i, limit,
                                             env.get("stages"), **keys))
                finally:
                    e.close()
            cell = dict(controller=label, run=run, engine=eng, summary=summarise(eps, a.jumps),
                        episodes=[{k: v for k, v in ep.items() if k != "jumps"} |
                                  dict(jumps=[{k: j[k] for k in ("liftoff_t", "touchdown_t", "apex_height",
                                                                 "distance", "touchdown_roll",
                                                                 "touchdown_pitch")} for j in ep["jumps"]])
                                  for ep in eps],
                        seconds=time.time() - t0)
            out["cells"].append(cell)
            s = cell["summary"]
            print(f"{label:50s} {eng:16s} ours {s['survived_ours']}/{s['episodes']} plain "
                  f"{s['survived_plain']}/{s['episodes']} jumps {s['jumps_ours']:.1f} apex "
                  f"{s['apex'][0]:.3f} td pitch {s['touchdown_pitch'][0]:+.3f} ({cell['seconds']:.0f} s)",
                  flush=True)
            with open(a.out, "w") as f:
                json.dump(out, f, indent=None, separators=(",", ":"))
    return out


def versions():
    import importlib.metadata as md
    v = {}
    for pkg in ("pybullet", "mujoco", "numpy"):
        try:
            v[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            pass
    return v


def label(controller):
    """A short name: `MPTG alone`, `SAC seed0 (kept)`, `PPO seed1`, `RUN seed0, step 250880` (a
    snapshot `RUN/seed0/policies/policy-<step>.safetensors`), or the path."""
    parts = controller.replace("\\", "/").split("/")
    if len(parts) >= 4 and parts[-2] == "policies" and parts[-1].startswith("policy-"):
        step = parts[-1][len("policy-"):].split(".")[0].lstrip("0") or "0"
        return f"{parts[-4]} {parts[-3]}, step {step}"
    if len(parts) >= 3 and parts[-1].endswith(".safetensors"):
        run, seed = parts[-3], parts[-2]
        kind = {"3m-drl": "SAC", "ppo-plane": "PPO", "ppo-plane-randomised-200k": "PPO randomised, 200k steps",
                "learned-landing": "PPO landing"}.get(run, run)
        kept = " (kept)" if parts[-1].startswith("policy_best") else ""
        return f"{kind} {seed}{kept}"
    return controller


def ours_cell(path):
    """A grid cell of our engine from `cargo run --release -p lunar-rl --example
    touchdown_attitude` (its episodes end at our fall rule; the plain rule is not measured)."""
    d = J.load_json(path)
    jumps = d["jumps"]
    eps = [dict(jumps=e["jumps"], flights=e["flights"], survived_ours=not e["fell"] and len(e["jumps"]) >= jumps,
                survived_plain=False, jumps_ours=len(e["jumps"]), jumps_plain=float("nan"),
                residual_rms=float("nan")) for e in d["episodes"]]
    s = summarise(eps, jumps)
    s["survived_plain"] = None
    name = "MPTG alone" if d["policy"] == "mptg" else d["policy"]
    return dict(controller=name, run=d["run"], engine="ours", summary=s)


def table(data, ours=()):
    """Markdown table of a grid JSON (or a list of them) in its cells' order; with `ours` (cells
    of `ours_cell`), grouped by controller, our engine's row first. The first jump's apex and
    touchdown pitch and the first flight's pitch 1 s and 2 s after lift-off are shown when the
    grid recorded them, and the trunk-frame pitch rate 1 s after lift-off (the spin the push
    left, mean ± std over episodes) and its ballistic apex from the trunk height and v_z at 1 s
    (`J.ballistic_apex`) when the grid's summaries hold them."""
    grids = data if isinstance(data, list) else [data]
    cells = [c for g in grids for c in g["cells"]]
    extra = any("pitch_1s_1" in c["summary"] for c in cells)
    rate = extra and any("ballistic_apex_1" in c["summary"] for c in cells)
    head = ("| controller | engine / contact | 20 jumps, our rule | 20 jumps, plain rule | jumps: ours / plain "
            "| apex (m) | distance (m) | touchdown pitch (rad): mean / max abs | touchdown roll (rad) "
            "| lift-off 1 (s) |")
    lines = [head + (" apex, jump 1 (m) | touchdown pitch, jump 1 (rad) "
                     "| flight 1: pitch 1 s / 2 s after lift-off (rad) |" if extra else "")
             + (" flight 1: pitch rate 1 s after lift-off (rad/s) | flight 1: ballistic apex from 1 s (m) |"
                if rate else ""),
             "|---" * (10 + 3 * extra + 2 * rate) + "|"]
    groups = {}
    for c in cells:
        groups.setdefault(label(c["controller"]), []).append(c)
    # with our engine's rows: grouped by controller; without: the grids' own order
    order = [c for name, g in groups.items()
             for c in [o for o in ours if label(o["controller"]) == name] + g] if ours else cells
    for c in order:
        s = c["summary"]
        plain = "—" if s["survived_plain"] is None else f"{s['survived_plain']}/{s['episodes']}"
        row = (f"| {label(c['controller'])} | {c['engine']} | {s['survived_ours']}/{s['episodes']} | "
               f"{plain} | {s['jumps_ours']:.1f} / {s['jumps_plain']:.1f} | "
               f"{s['apex'][0]:.3f} ± {s['apex'][1]:.3f} | {s['distance'][0]:.3f} | "
               f"{s['touchdown_pitch'][0]:+.3f} / {s['max_abs_touchdown_pitch']:.3f} | "
               f"{s['touchdown_roll'][0]:+.3f} | {s['liftoff_1']:.3f} |")
        if extra:
            tp = s.get("touchdown_pitch_1", (float("nan"), float("nan")))
            row += (f" {s.get('apex_1', float('nan')):.3f} | {tp[0]:+.3f} ± {tp[1]:.3f} | "
                    f"{s.get('pitch_1s_1', float('nan')):+.3f} / {s.get('pitch_2s_1', float('nan')):+.3f} |")
        if rate:
            pr = s.get("pitch_rate_1s_1", (float("nan"), float("nan")))
            row += f" {pr[0]:+.3f} ± {pr[1]:.3f} | {s.get('ballistic_apex_1', float('nan')):.3f} |"
        lines.append(row.replace("+nan ± nan", "—").replace("nan ± nan", "—").replace("+nan", "—")
                     .replace("nan", "—"))
    return "\n".join(lines) + "\n"


def check_trace(trace_path, run, policy_path):
    """Max differences of the harness's observation, actor, bounds and PD against a trace of our
    JumpEnv (dict), and the number of control steps whose PD was not compared (`beyond_limits`):
    those ending with a joint outside its URDF range, where our actuation adds its soft limit
    spring to the PD (and the other engines their own limit constraint). The trace may be
    gzip'ed (`.gz`)."""
    tr = load_trace(trace_path)
    limits = J.joint_limits()
    lo, hi = limits["lower"], limits["upper"]
    env, mp_file = run_settings(run)
    policy = J.Policy(policy_path)
    eff = np.asarray(tr["effort"])
    s = episode_settings(env)
    worst = dict(obs=0.0, action=0.0, residual=0.0, pd=0.0, beyond_limits=0)
    prev_state, prev_tau, prev_stage = None, None, 0
    stage_scale = tr.get("stage_bound_scale", [1.0] * 4)
    for row in tr["steps"]:
        st = row["state"]
        if prev_state is not None:
            obs = J.observation(prev_state, prev_tau, tr["period"], eff, tr["contact_force"])
            worst["obs"] = max(worst["obs"], float(np.max(np.abs(obs.astype(np.float64) -
                                                                 np.asarray(row["obs"], dtype=np.float64)))))
            touching = any(prev_state["foot_contact"])
            bounds = J.joint_bounds(tr["action_bound"], tr["action_bound_scale"], tr["stance_bound_scale"],
                                    touching, stage_scale[prev_stage], prev_stage)
            res = J.residual(row["action"], bounds)
            worst["residual"] = max(worst["residual"], float(np.max(np.abs(res - np.asarray(row["residual"])))))
        act = policy.act(np.asarray(row["obs"], dtype=np.float32))
        worst["action"] = max(worst["action"], float(np.max(np.abs(act.astype(np.float64) -
                                                                   np.asarray(row["action"])))))
        q = np.asarray(st["q"])
        if np.any(q < lo) or np.any(q > hi):
            worst["beyond_limits"] += 1
        else:
            pd = J.pd_torque(s["kp"], s["kd"], row["targets"], st["q"], st["qd"], eff)
            worst["pd"] = max(worst["pd"], float(np.max(np.abs(pd - np.asarray(row["pd_tau"])))))
        prev_state, prev_tau, prev_stage = st, row["tau"], row.get("stage", 0)
    return worst, len(tr["steps"])


def check_targets(trace_path, run, lunar_leap=None):
    """Max difference (rad) of the harness's PD targets (its prior table from `mptg show`,
    linear in τ, velocity feedforward, plus the trace's residual) against our JumpEnv's last
    physics step of every control step of a `trace_jump` trace. Steps whose last physics step
    held or wrapped the clock are skipped (τ before it is not τ after − dt). Returns
    (worst, steps compared)."""
    tr = J.load_json(trace_path)
    _, mp_file = run_settings(run)
    prior = J.Prior.from_file(mp_file, lunar_leap)
    _, points = J.read_main_points(mp_file)
    hold_at = points[J.PRE_LANDING_POINT]["t"] if len(points) > J.PRE_LANDING_POINT else prior.period
    s = J.SETTINGS
    dt, ff = s["dt"], s["kd"] / s["kp"] if s["velocity_feedforward"] else 0.0
    worst, n = 0.0, 0
    for row in tr["steps"]:
        tau = row["tau"] - dt
        if tau < 0.0 or abs(row["tau"] - hold_at) < 1e-12:
            continue
        a = prior.array(tau) + ff * (prior.array(tau + dt) - prior.array(tau - dt)) / (2 * dt)
        worst = max(worst, float(np.max(np.abs(a + np.asarray(row["residual"]) - np.asarray(row["targets"])))))
        n += 1
    return worst, n


def load_trace(path):
    """A trace JSON, gzip'ed if its name ends in .gz."""
    if path.endswith(".gz"):
        import gzip
        with gzip.open(path, "rt") as f:
            return json.load(f)
    return J.load_json(path)


def check_stages(trace_path, run, machine=None):
    """The harness's stage machine, bounds and control steps against a trace of our JumpEnv at
    every physics step (`cargo run --release -p lunar-rl --example trace_stages`): the run's
    config gives the bounds, thresholds and control periods, the trace the machine's input.
    Returns (mismatches, steps, stage counts): `mismatches` lists (step, what, ours, harness),
    empty when all agree exactly (time, stage, every joint's bound, and, when the trace marks
    them, which physics steps start a control step: the harness's `stage_substeps` of the
    stage at each start)."""
    tr = load_trace(trace_path)
    env, _ = run_settings(run)
    bound = run_bound(env)
    machine = machine or J.StageMachine(env.get("stages"))
    dt, cf = tr["dt"], machine.s["contact_force"]
    periods = J.stage_substeps(J.SETTINGS["control_dt"], dt, run_periods(env))
    control = tr.get("control")
    settle = int(round(tr["settle_time"] / dt))
    bounds = [np.asarray(b) for b in tr["bounds"]]
    bad, counts, left = [], [0] * 4, 0
    for i, (t, vz, forces) in enumerate(zip(tr["t"], tr["vz"], tr["forces"])):
        starts = left == 0
        if starts:
            left = periods[machine.stage]
        left -= 1
        if control is not None and (control[i] == "1") != starts:
            bad.append((i, "control", control[i] == "1", starts))
        mine_t = (settle + i + 1) * dt - settle * dt
        if mine_t != t:
            bad.append((i, "t", t, mine_t))
        machine.update(t, vz, forces, tr["wrapped"][i] == "1")
        counts[machine.stage] += 1
        ours = int(tr["stage"][i])
        if machine.stage != ours:
            bad.append((i, "stage", ours, machine.stage))
        touching = any(f > cf for f in forces)
        b = J.joint_bounds(*bound[:3], touching, bound[3][machine.stage], machine.stage)
        if not np.array_equal(b, bounds[tr["bound"][i + 1]]):
            bad.append((i, "bound", bounds[tr["bound"][i + 1]].tolist(), b.tolist()))
    return bad, len(tr["t"]), counts


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--controllers", nargs="+")
    ap.add_argument("--engines", nargs="+", default=None)
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--jumps", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1000)
    ap.add_argument("--table-dt", type=float, default=2.5e-4)
    ap.add_argument("--lunar-leap", default=None)
    ap.add_argument("--out")
    ap.add_argument("--table", nargs="+", help="print the markdown table of grid JSONs")
    ap.add_argument("--ours", nargs="*", default=[],
                    help="with --table: our engine's rows (JSONs of the example touchdown_attitude)")
    ap.add_argument("--check-trace")
    ap.add_argument("--check-stages", help="a trace of `--example trace_stages` (with --run)")
    ap.add_argument("--run")
    ap.add_argument("--policy")
    a = ap.parse_args()
    if a.table:
        sys.stdout.write(table([J.load_json(t) for t in a.table], [ours_cell(o) for o in a.ours]))
        return 0
    if a.check_stages:
        bad, n, counts = check_stages(a.check_stages, a.run)
        print(f"{n} physics steps, steps per stage {counts}: {len(bad)} mismatches {bad[:5]}")
        return 1 if bad else 0
    if a.check_trace:
        worst, n = check_trace(a.check_trace, a.run, a.policy)
        print(f"{n} control steps: " + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
        return 0
    if not (a.controllers and a.out):
        ap.error("--controllers and --out (or --table, --check-trace)")
    import engines as E
    a.engines = a.engines or E.ENGINES
    grid(a)
    return 0


if __name__ == "__main__":
    sys.exit(main())
