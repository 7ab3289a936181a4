"""Motion snapshots of every variant (Figs. 6, 9, 12, 14) by `lunar-leap render`.

For each variant and task, the run of its lowest evaluated seed is rendered with the policy the
study evaluated (`--best` when the evaluation used it) into
`snapshots/<variant>-<task>-seed<k>.png`: at render's default moments (squat, rise, apex,
descent, touchdown of the first two jumps), or, for a policy that falls before two jumps (it
has no such moments), at SPREAD moments evenly spaced from 0 to the episode's end, which render
names when asked for a moment past it. Standard library only.
"""

import os
import re
import subprocess

SPREAD = 5
# a moment past any episode: render's error then names the episode's end
FAR_S = 1e6
CONTROL_DT = 0.02
END = re.compile(r"past the episode's end at ([0-9.]+) s")


def _render(binary, run_dir, task, best, out, times=None):
    argv = [binary, "render", "--run", run_dir, "--task", task, "--out", out]
    if best:
        argv.append("--best")
    if times is not None:
        argv += ["--times", ",".join(f"{t:.3f}" for t in times)]
    r = subprocess.run(argv, capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def _episode_end(binary, run_dir, task, best, out):
    """The episode's end (s), from render's error for a moment far past any episode."""
    code, _, stderr = _render(binary, run_dir, task, best, out, times=[0.0, FAR_S])
    m = END.search(stderr)
    if code == 0 or m is None:
        raise RuntimeError(f"render of {run_dir} ({task}): no episode end in: {stderr.strip()}")
    return float(m.group(1))


def render_one(binary, run_dir, task, best, out):
    """Render one strip; returns how the moments were chosen ("default" or "spread")."""
    code, _, _ = _render(binary, run_dir, task, best, out)
    if code == 0:
        return "default"
    end = _episode_end(binary, run_dir, task, best, out)
    times = [end * k / (SPREAD - 1) for k in range(SPREAD)]
    # render names the end to 0.01 s: stay a control step (20 ms) inside it
    times[-1] = max(times[-2] + 1e-3, end - CONTROL_DT)
    code, _, stderr = _render(binary, run_dir, task, best, out, times)
    if code != 0:
        raise RuntimeError(f"render of {run_dir} ({task}) failed: {stderr.strip()}")
    return "spread"


def snapshots(plan, records, out_dir, binary):
    """`{file name: how its moments were chosen}` for each variant and task with an evaluated
    run; the binary missing is an error naming it."""
    if not os.path.isfile(binary):
        raise RuntimeError(f"{binary} missing: cargo build --release --bin lunar-leap")
    made = {}
    for v in plan["variants"]:
        for task in plan["tasks"]:
            recs = sorted(records[v["name"]][task], key=lambda r: r.seed)
            if not recs:
                continue
            r = recs[0]
            os.makedirs(out_dir, exist_ok=True)
            name = f"{v['name']}-{task}-seed{r.seed}.png"
            best = bool(r.eval.get("best"))
            made[name] = render_one(binary, r.run_dir, task, best, os.path.join(out_dir, name))
    return made
