#!/usr/bin/env python3
"""Run an experiment spec (assets/experiments/paper.toml): every variant x task x seed.

    python3 scripts/research/ablations.py --spec assets/experiments/paper.toml \
        [--backend local|ray] [--jobs N] [--ray-address ADDR] [--smoke] [--out DIR] \
        [--variants a,b] [--seeds 0,1] [--bin PATH] [--dry-run]

Each run is one `lunar-leap train` process into its own directory `<out>/<variant>/<task>/seed<k>`
(its merged config in train.toml), then `lunar-leap eval` of it (metrics.json). Rerunning the
same command resumes a killed sweep: trained runs are skipped, runs with a checkpoint are
`--resume`d, the others start afresh; an evaluation is redone only when its arguments or the
run's budget changed (see run_state.py).

Backends: `local` runs --jobs processes side by side (default: the core count); `ray` submits the
same runs as Ray tasks of one CPU each to `ray.init(address=--ray-address)` (default: a new
local instance of --jobs CPUs). On a cluster every node needs the repository (with the built
binary) at the same path and the --out directory on a shared file system. A new local instance,
or an address on loopback (127.0.0.1, ::1, localhost), keeps every Ray process on 127.0.0.1: such
a head must itself be started on loopback, as test_ablations.py does. After connecting, the ray
backend prints one line `ray addresses: gcs=... driver=... node=...` of the addresses Ray reports.

--smoke: every variant for a few thousand steps on the spec's smoke seeds, into a temporary
directory unless --out is given. It checks the plumbing; its numbers mean nothing.

Writes <out>/plan.json (what report.py reads) and appends one line per sweep to
<out>/sweeps.jsonl (backend, jobs, wall-clock). Exits 1 if a run failed (its log named).
"""

import argparse
import json
import os
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor, as_completed

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import experiment_spec  # noqa: E402
import run_state  # noqa: E402

ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
DEFAULT_BIN = os.path.join(ROOT, "target", "release", "lunar-leap")
LOG_TAIL_LINES = 20


def execute(job):
    """Do one run's steps in order, stopping at the first failure (standard library only, so
    that a Ray worker can run it without this directory on its path)."""
    import os as _os
    import subprocess as _sp
    import time as _time

    start = _time.time()
    _os.makedirs(job["dir"], exist_ok=True)
    for step in job["steps"]:
        if step["kind"] == "write":
            tmp = step["path"] + ".tmp"
            with open(tmp, "w") as f:
                f.write(step["text"])
            _os.replace(tmp, step["path"])
            continue
        with open(step["log"], "a") as log:
            log.write("+ " + " ".join(step["argv"]) + "\n")
            log.flush()
            rc = _sp.run(step["argv"], cwd=job["cwd"], stdout=log, stderr=_sp.STDOUT).returncode
        if rc != 0:
            with open(step["log"]) as log:
                tail = log.read().splitlines()[-LOG_TAIL_LINES:]
            return {
                "name": job["name"],
                "ok": False,
                "failed": step["what"],
                "log": step["log"],
                "tail": tail,
                "seconds": _time.time() - start,
            }
    return {"name": job["name"], "ok": True, "seconds": _time.time() - start}


def train_argv(binary, run, state):
    argv = [binary, "train", "--config", os.path.join(run.dir, run_state.TRAIN_CONFIG)]
    argv += ["--out", run.dir, "--quiet"]
    return argv + (["--resume"] if state == "resume" else [])


EVAL_SETTINGS = "eval-settings.toml"  # the spec's [eval.settings], handed to eval --settings


def eval_argv(binary, run):
    e = run.eval
    argv = [binary, "eval", "--run", run.dir, "--episodes", str(e["episodes"])]
    argv += ["--jumps", str(e["jumps"]), "--seed", str(e["seed"])]
    if "settings" in e:
        argv += ["--settings", os.path.join(run.dir, EVAL_SETTINGS)]
    return argv + ([] if e["plots"] else ["--no-plots"]) + (["--best"] if e["best"] else [])


def write_step(path, text):
    return {"kind": "write", "path": path, "text": text}


def cmd_step(what, argv, log):
    return {"kind": "cmd", "what": what, "argv": argv, "log": log}


def job_of(binary, run):
    """The steps that bring `run` to trained-and-evaluated (none if it already is), and its
    training state before them."""
    state = run_state.train_state(run.dir, run.total_steps)
    path = lambda f: os.path.join(run.dir, f)  # noqa: E731
    steps = []
    if state != "done":
        done = json.dumps({"total_steps": run.total_steps}) + "\n"
        steps += [
            write_step(path(run_state.TRAIN_CONFIG), experiment_spec.to_toml(run.config)),
            cmd_step("train", train_argv(binary, run, state), path("train.log")),
            write_step(path(run_state.DONE), done),
        ]
    if state != "done" or not run_state.eval_current(run.dir, run.eval, run.total_steps):
        record = json.dumps(run_state.eval_record(run.eval, run.total_steps)) + "\n"
        if "settings" in run.eval:
            text = experiment_spec.to_toml(run.eval["settings"])
            steps.append(write_step(path(EVAL_SETTINGS), text))
        steps += [
            cmd_step("eval", eval_argv(binary, run), path("eval.log")),
            write_step(path(run_state.EVAL_DONE), record),
        ]
    job = {"name": run.name, "dir": run.dir, "cwd": ROOT, "steps": steps}
    return job, state


def run_local(jobs, n):
    with ThreadPoolExecutor(max_workers=n) as pool:
        futures = [pool.submit(execute, j) for j in jobs]
        for f in as_completed(futures):
            yield f.result()


LOOPBACK = ("127.0.0.1", "::1", "localhost")
# Ray (2.60, on Linux) replaces a loopback node or GCS address (127.0.0.1, ::1, localhost) by the
# machine's routable one, the interface routed towards 8.8.8.8
# (ray._private.services.resolve_ip_for_localhost): `--ray-address 127.0.0.1:PORT` would be dialled
# on eth0. With this switch off, as on macOS and Windows, it keeps loopback.
RAY_CLUSTER_SWITCH = "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"


def address_host(address):
    """The host of `host:port`, `[v6]:port` or a bare host."""
    if address.startswith("["):
        return address[1 : address.index("]")]
    return address.rsplit(":", 1)[0] if address.count(":") == 1 else address


def ray_addresses(ray, info):
    """Every address Ray reports for this driver (`info`: ray.init's address_info) and the
    cluster: the GCS the driver joined, the driver's node, the dashboard if it runs, each node."""
    pairs = [("gcs", info["gcs_address"]), ("driver", info["node_ip_address"])]
    pairs += [("dashboard", info["webui_url"])] if info.get("webui_url") else []
    pairs += [("node", n["NodeManagerAddress"]) for n in ray.nodes()]
    return pairs


def run_ray(jobs, n, address):
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")  # no reports leave the machine
    # a new local instance, or a head on this machine's loopback: every Ray process stays on it
    loopback = address is None or ("://" not in address and address_host(address) in LOOPBACK)
    if loopback:
        os.environ[RAY_CLUSTER_SWITCH] = "0"  # read when ray is imported
    try:
        import ray
    except ImportError:
        sys.exit(
            "--backend ray needs the `ray` package: "
            "pip install -r scripts/research/requirements.txt"
        )
    node_ip = {"_node_ip_address": "127.0.0.1"} if loopback else {}
    if address:
        ctx = ray.init(address=address, log_to_driver=False, **node_ip)
    else:
        ctx = ray.init(num_cpus=n, include_dashboard=False, log_to_driver=False, **node_ip)
    try:
        pairs = ray_addresses(ray, ctx.address_info)
        print("ray addresses: " + " ".join(f"{k}={v}" for k, v in pairs), flush=True)
        remote = ray.remote(num_cpus=1, max_retries=0)(execute)
        pending = [remote.remote(j) for j in jobs]
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            yield ray.get(ready[0])
    finally:
        ray.shutdown()


def parse_list(text, conv=str):
    return [conv(x) for x in text.split(",") if x.strip()] if text else None


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--spec", required=True, help="experiment spec (TOML)")
    p.add_argument("--backend", choices=("local", "ray"), default="local")
    p.add_argument(
        "--jobs",
        type=int,
        default=os.cpu_count() or 1,
        help="runs side by side (local), CPUs of a new local Ray instance (ray)",
    )
    p.add_argument(
        "--ray-address",
        default=None,
        help="Ray cluster to join (ray.init(address=...)); default: a new local one",
    )
    p.add_argument("--smoke", action="store_true", help="a few thousand steps per variant")
    p.add_argument(
        "--out",
        default=None,
        help="study directory (default runs/experiments/NAME; --smoke: a temp dir)",
    )
    p.add_argument("--variants", default=None, help="comma-separated subset of the variants")
    p.add_argument("--seeds", default=None, help="comma-separated subset of the seeds")
    p.add_argument("--bin", default=DEFAULT_BIN, help="the lunar-leap binary")
    p.add_argument("--dry-run", action="store_true", help="print the plan, run nothing")
    args = p.parse_args(argv)
    if args.jobs < 1:
        p.error(f"--jobs must be >= 1, not {args.jobs}")
    return args


def default_out(spec, smoke):
    if smoke:
        return os.path.join(tempfile.gettempdir(), "lunar-leap-smoke", spec.name)
    return os.path.join(ROOT, "runs", "experiments", spec.name)


def print_plan(plan):
    for run, job, state in plan:
        todo = [s["what"] for s in job["steps"] if s["kind"] == "cmd"]
        at = run_state.checkpoint_step(run.dir)
        what = " + ".join(todo) if todo else "nothing (finished)"
        print(f"{run.name}: {state} (step {at}/{run.total_steps}) -> {what}")


def write_json(path, doc):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


def sweep(args):
    spec = experiment_spec.load(args.spec, ROOT)
    out = os.path.abspath(args.out or default_out(spec, args.smoke))
    runs = experiment_spec.plan(
        spec, out, args.smoke, parse_list(args.variants), parse_list(args.seeds, int)
    )
    plan = [(r, *job_of(os.path.abspath(args.bin), r)) for r in runs]
    print(f"{spec.name}{' (smoke)' if args.smoke else ''}: {len(runs)} runs in {out}")
    print_plan(plan)
    if args.dry_run:
        return 0
    if not os.path.isfile(args.bin):
        sys.exit(f"no binary at {args.bin}: build it with cargo build --release --bin lunar-leap")
    os.makedirs(out, exist_ok=True)
    # the whole study, whatever subset this sweep runs: the report shows what is still missing
    study = experiment_spec.plan(spec, out, args.smoke)
    write_json(os.path.join(out, "plan.json"), experiment_spec.plan_record(spec, study, args.smoke))
    jobs = [job for _, job, _ in plan if job["steps"]]
    start = time.time()
    backend = (
        run_local(jobs, args.jobs)
        if args.backend == "local"
        else run_ray(jobs, args.jobs, args.ray_address)
    )
    failed = []
    for k, res in enumerate(backend, 1):
        print(
            f"[{k}/{len(jobs)}] {res['name']}: {'ok' if res['ok'] else 'FAILED'}"
            f" in {res['seconds']:.1f} s",
            flush=True,
        )
        if not res["ok"]:
            failed.append(res)
            print(f"  {res['failed']} failed, log {res['log']}:", *res["tail"], sep="\n    ")
    seconds = time.time() - start
    record = {
        "backend": args.backend,
        "jobs": args.jobs,
        "ray_address": args.ray_address,
        "smoke": args.smoke,
        "runs": len(runs),
        "executed": len(jobs),
        "failed": [f["name"] for f in failed],
        "wall_seconds": round(seconds, 1),
        "finished_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    with open(os.path.join(out, "sweeps.jsonl"), "a") as f:
        f.write(json.dumps(record) + "\n")
    print(
        f"{len(jobs) - len(failed)} of {len(jobs)} runs done in {seconds:.1f} s"
        f" ({len(runs) - len(jobs)} already finished)"
    )
    return 1 if failed else 0


def main(argv=None):
    args = parse_args(argv)
    try:
        return sweep(args)
    except (experiment_spec.SpecError, run_state.RunStateError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
