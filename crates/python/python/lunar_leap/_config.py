"""Gymnasium options -> the TrainConfig TOML that `lunar-leap train` reads.

One code path: the options become the config's `main_points` and `[env]` table, and the Rust
side builds the environment with `lunar_tasks` exactly as the CLI does.
"""

from __future__ import annotations

import json
import math
import tomllib
from typing import Any, Mapping

# Convenience options and the [env] key each sets (float-valued).
_FLOAT_KEYS = {
    "action_bound": ("action_bound",),
    "stance_bound_scale": ("stance_bound_scale",),
    "time_limit": ("time_limit",),
    "control_dt": ("control_dt",),
}


def _toml_value(key: str, v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ValueError(f"invalid option `{key}`: {v} is not finite")
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(key, x) for x in v) + "]"
    raise ValueError(f"invalid option `{key}`: {v!r} is not a TOML value")


def _emit(table: Mapping[str, Any], path: str, out: list[str]) -> None:
    scalars = {k: v for k, v in table.items() if not isinstance(v, Mapping)}
    tables = {k: v for k, v in table.items() if isinstance(v, Mapping)}
    if path and (scalars or not tables):
        out.append(f"[{path}]")
    for k, v in scalars.items():
        out.append(f"{k} = {_toml_value(k, v)}")
    for k, v in tables.items():
        _emit(v, f"{path}.{k}" if path else k, out)


def _merge(base: dict, top: Mapping[str, Any]) -> dict:
    for k, v in top.items():
        if isinstance(v, Mapping) and isinstance(base.get(k), dict):
            _merge(base[k], v)
        else:
            base[k] = dict(v) if isinstance(v, Mapping) else v
    return base


def config_toml(
    config: str | None = None,
    main_points: str | None = None,
    platform_main_points: str | None = None,
    gravity: float | str | None = None,
    reset_noise: Mapping[str, float] | None = None,
    settings: Mapping[str, Any] | None = None,
    **floats: float,
) -> str:
    """The TrainConfig TOML of an environment's options.

    config: a training config file (e.g. a run's config.toml) to start from; main_points /
    platform_main_points: MPTG main-point files; gravity: m/s² or a preset ("moon", "earth",
    "mars", "ceres") -> [env.sim] gravity; reset_noise: [env.reset] keys (joint_noise,
    attitude_noise, linear_velocity_noise, angular_velocity_noise, phase_window);
    action_bound, stance_bound_scale, time_limit, control_dt: [env] keys; settings: any
    [env] table (nested dicts), merged last.
    """
    unknown = set(floats) - set(_FLOAT_KEYS)
    if unknown:
        raise ValueError(
            f"unknown option(s) {sorted(unknown)}: expected config, main_points, "
            f"platform_main_points, gravity, reset_noise, settings, {', '.join(_FLOAT_KEYS)}"
        )
    cfg: dict[str, Any] = {}
    if config is not None:
        with open(config, "rb") as f:
            cfg = tomllib.load(f)
    if main_points is not None:
        cfg["main_points"] = str(main_points)
    if platform_main_points is not None:
        cfg["platform_main_points"] = str(platform_main_points)
    env: dict[str, Any] = {}
    for name, v in floats.items():
        env[_FLOAT_KEYS[name][0]] = float(v)
    if gravity is not None:
        env.setdefault("sim", {})["gravity"] = gravity if isinstance(gravity, str) else float(gravity)
    if reset_noise is not None:
        env["reset"] = {k: float(v) for k, v in reset_noise.items()}
    if settings is not None:
        _merge(env, settings)
    if env:
        cfg["env"] = _merge(cfg.get("env", {}), env)
    out: list[str] = []
    _emit(cfg, "", out)
    return "\n".join(out) + "\n"
