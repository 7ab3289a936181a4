"""What a study directory holds (written by ablations.py): its plan and its evaluated runs.

`<runs>/plan.json` names the variants, tasks, seeds and run directories; a run counts once its
`eval.json` says metrics.json was made on the run's planned budget (see run_state.py). A
variant's figures on a task come from the run that trained that task: its `both` run, or its
single-task run. Standard library only.
"""

import csv
import json
import os
import sys
import tomllib
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import run_state  # noqa: E402

PLAN = "plan.json"
SWEEPS = "sweeps.jsonl"


class StudyError(ValueError):
    """A directory that is not a study (no plan.json) or a run that cannot be read."""


@dataclass
class SeedRecord:
    seed: int
    run_dir: str
    run_task: str  # both | plane | platform
    task_index: int  # the task's index in the run (log.csv's `task` column)
    n_tasks: int  # tasks the run trained
    report: dict  # metrics.json's entry of the task
    eval: dict  # the eval arguments (eval.json)


def load_plan(runs_dir):
    path = os.path.join(runs_dir, PLAN)
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise StudyError(f"{runs_dir} has no {PLAN}: not a study written by ablations.py") from e
    except ValueError as e:
        raise StudyError(f"cannot parse {path}: {e}") from e


def load_sweeps(runs_dir):
    """The sweeps.jsonl records (backend, jobs, wall-clock), oldest first."""
    try:
        with open(os.path.join(runs_dir, SWEEPS)) as f:
            return [json.loads(line) for line in f if line.strip()]
    except OSError:
        return []


def _read_json(path):
    with open(path) as f:
        return json.load(f)


def _task_report(metrics, task, where):
    for t in metrics.get("tasks", []):
        if t.get("name") == task:
            return t
    raise StudyError(f"{where}: metrics.json has no task {task!r}")


def collect(runs_dir, plan):
    """`({variant: {task: [SeedRecord]}}, {variant: {task: [missing seeds]}})` of the plan's
    evaluated runs."""
    records = {v["name"]: {t: [] for t in plan["tasks"]} for v in plan["variants"]}
    missing = {v["name"]: {t: [] for t in plan["tasks"]} for v in plan["variants"]}
    for run in plan["runs"]:
        run_dir = os.path.join(runs_dir, run["dir"])
        evaluated = os.path.isfile(os.path.join(run_dir, run_state.EVAL_DONE)) and (
            _read_json(os.path.join(run_dir, run_state.EVAL_DONE)).get("trained_steps")
            == run["total_steps"]
        )
        for k, task in enumerate(run["evaluates"]):
            if task not in plan["tasks"]:
                continue
            if not evaluated or not os.path.isfile(os.path.join(run_dir, run_state.METRICS)):
                missing[run["variant"]][task].append(run["seed"])
                continue
            metrics = _read_json(os.path.join(run_dir, run_state.METRICS))
            records[run["variant"]][task].append(
                SeedRecord(
                    seed=run["seed"],
                    run_dir=run_dir,
                    run_task=run["task"],
                    task_index=k,
                    n_tasks=len(run["evaluates"]),
                    report=_task_report(metrics, task, run_dir),
                    eval=_read_json(os.path.join(run_dir, run_state.EVAL_DONE))["eval"],
                )
            )
    return records, missing


def switch_every(run_dir):
    """R of Algorithm 2 in the run's config.toml (1 when absent)."""
    try:
        with open(os.path.join(run_dir, "config.toml"), "rb") as f:
            cfg = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError):
        return 1
    return int(cfg.get("multitask", {}).get("switch_every_episodes", 1))


def read_log(run_dir):
    """log.csv as `[(step, task_index, key, value)]`."""
    rows = []
    with open(os.path.join(run_dir, "log.csv"), newline="") as f:
        for r in csv.DictReader(f):
            rows.append((int(r["step"]), int(r["task"]), r["key"], float(r["value"])))
    return rows


def own_steps(rows, task, n_tasks, every):
    """A function: global step -> the environment steps task `task` had by then. Episodes end
    at the logged `charts/episode_length` rows; the episode in progress belongs to task
    (ended episodes // R) mod n_tasks (Algorithm 2 starts on task 0)."""
    ends = sorted((s, k, v) for s, k, key, v in rows if key == "charts/episode_length")

    def at(step):
        own, last_end, ended = 0.0, 0, 0
        for s, k, length in ends:
            if s > step:
                break
            own += length if k == task else 0.0
            last_end, ended = s, ended + 1
        if (ended // every) % n_tasks == task:
            own += step - last_end
        return own

    return at


def eval_curve(record):
    """`(own-task steps, evaluation return)` of the run's training evaluations of the task."""
    rows = read_log(record.run_dir)
    every = switch_every(record.run_dir) if record.n_tasks > 1 else 1
    at = own_steps(rows, record.task_index, record.n_tasks, every)
    pts = [
        (at(s), v)
        for s, k, key, v in rows
        if key == "charts/eval_return" and k == record.task_index
    ]
    return [p[0] for p in pts], [p[1] for p in pts]
