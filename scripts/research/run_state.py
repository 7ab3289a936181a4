"""Where a run directory stands: new, partly trained, trained, evaluated.

Files the runner writes beside `lunar-leap train`'s own (config.toml, log.csv, timing.csv,
checkpoint.bin):
* `train.toml`: the run's merged training config (what `train --config` is given);
* `done.json`: `{"total_steps": N}`, written after `train` exited 0 with that budget;
* `eval.json`: the `eval` arguments and trained steps of the metrics.json beside it, written
  after `eval` exited 0.
A run is trained when done.json names the planned budget and checkpoint.bin exists; otherwise,
with checkpoint.bin it is resumed, without one it starts afresh. Standard library only.
"""

import json
import os

CHECKPOINT = "checkpoint.bin"
DONE = "done.json"
EVAL_DONE = "eval.json"
METRICS = "metrics.json"
TRAIN_CONFIG = "train.toml"
TIMING = "timing.csv"


class RunStateError(ValueError):
    """A run directory that contradicts the spec (trained past its budget)."""


def _read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def checkpoint_step(run_dir):
    """The last step timing.csv records (written at every checkpoint), or 0."""
    try:
        with open(os.path.join(run_dir, TIMING)) as f:
            rows = [r for r in f.read().splitlines()[1:] if r.strip()]
    except OSError:
        return 0
    try:
        return int(rows[-1].split(",")[0]) if rows else 0
    except ValueError:
        return 0


def trained_steps(run_dir):
    """The budget of the run's last successful `train`, or None."""
    done = _read_json(os.path.join(run_dir, DONE))
    has_ckpt = os.path.isfile(os.path.join(run_dir, CHECKPOINT))
    if not has_ckpt or not isinstance(done, dict) or not isinstance(done.get("total_steps"), int):
        return None
    return done["total_steps"]


def train_state(run_dir, total_steps):
    """`done`, `resume` (a checkpoint to continue from) or `fresh`."""
    done = trained_steps(run_dir)
    if done is not None and done > total_steps:
        raise RunStateError(
            f"{run_dir} was trained for {done} steps, the spec asks {total_steps}: "
            "use another --out or raise the budget"
        )
    if done == total_steps:
        return "done"
    if os.path.isfile(os.path.join(run_dir, CHECKPOINT)):
        return "resume"
    return "fresh"


def eval_record(eval_args, total_steps):
    """What eval.json holds when metrics.json matches these arguments and this budget."""
    return {"eval": dict(eval_args), "trained_steps": total_steps}


def eval_current(run_dir, eval_args, total_steps):
    """metrics.json exists and was made with these arguments on this budget."""
    if not os.path.isfile(os.path.join(run_dir, METRICS)):
        return False
    return _read_json(os.path.join(run_dir, EVAL_DONE)) == eval_record(eval_args, total_steps)


def finished(run_dir, total_steps, eval_args):
    """Trained to the budget and evaluated with these arguments."""
    return trained_steps(run_dir) == total_steps and eval_current(run_dir, eval_args, total_steps)
