#!/usr/bin/env python3
"""Tables and figures of a study run by ablations.py, from what its run directories contain.

    python3 scripts/research/report.py --runs DIR [--out results/ablations]

Reads DIR/plan.json and each evaluated run's metrics.json and log.csv; writes into --out:
* table2.md: the plane (Table 2): apex height and jump distance, their std and variance, jumps
  per episode, falls; mean ± 95 % t-interval over seeds;
* table3.md: the platform (Table 3): checkpoints counted over seeds × episodes;
* summary.json: the same numbers, `{variant: {task: {...}}}` (policy and MPTG alone);
* claims.md: each of the spec's `[[claims]]` (the paper's) checked on these numbers
  (claims.py), holds / does not hold / undecided, also in study.json;
* study.json: the plan (smoke or not, seeds, runs missing) and the sweeps' wall-clock;
* training_curves.png (Fig. 16) and violins.png (Fig. 17);
* paths/<variant>-<task>-seed<k>.png (Figs. 13, 15): the trunk path eval drew in the run
  directory of each variant's lowest evaluated seed, when eval drew one;
* snapshots/<variant>-<task>-seed<k>.png (Figs. 6, 9, 12, 14): `lunar-leap render` of the same
  run (snapshots.py; --no-snapshots skips them, --bin names the binary).
A smoke study's tables and figures say so in their titles. Runs not yet evaluated are left out
and named. Needs numpy and matplotlib (scripts/research/requirements.txt).
"""

import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import claims  # noqa: E402
import snapshots  # noqa: E402
import study_data  # noqa: E402
import tables  # noqa: E402

ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
DEFAULT_BIN = os.path.join(ROOT, "target", "release", "lunar-leap")


def first_eval_args(records):
    for per_task in records.values():
        for recs in per_task.values():
            for r in recs:
                return r.eval
    return None


def study_record(plan, missing, sweeps):
    return {
        "name": plan["name"],
        "spec": plan["spec"],
        "smoke": plan["smoke"],
        "seeds": plan["seeds"],
        "tasks": plan["tasks"],
        "variants": plan["variants"],
        "missing": {
            v: {t: s for t, s in per.items() if s}
            for v, per in missing.items()
            if any(per.values())
        },
        "sweeps": sweeps,
    }


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def report(runs_dir, out, binary=DEFAULT_BIN, snapshots_on=True):
    plan = study_data.load_plan(runs_dir)
    records, missing = study_data.collect(runs_dir, plan)
    summary = tables.summarize(plan, records, missing)
    eval_args = first_eval_args(records)
    os.makedirs(out, exist_ok=True)
    write(os.path.join(out, "table2.md"), tables.table2(plan, summary, eval_args))
    if "platform" in plan["tasks"]:  # a plane-only study has no Table 3
        write(os.path.join(out, "table3.md"), tables.table3(plan, summary, eval_args))
    write(os.path.join(out, "summary.json"), json.dumps(summary, indent=1) + "\n")
    verdicts = claims.evaluate(plan, summary)
    write(os.path.join(out, "claims.md"), claims.markdown(plan, verdicts, missing))
    study = study_record(plan, missing, study_data.load_sweeps(runs_dir))
    study["claims"] = verdicts
    import figures  # matplotlib only here: the tables need nothing beyond the standard library

    figures.training_curves(plan, records, os.path.join(out, "training_curves.png"))
    figures.violins(plan, records, os.path.join(out, "violins.png"))
    study["trunk_paths"] = figures.trunk_paths(plan, records, os.path.join(out, "paths"))
    if snapshots_on:
        study["snapshots"] = snapshots.snapshots(
            plan, records, os.path.join(out, "snapshots"), binary
        )
    write(os.path.join(out, "study.json"), json.dumps(study, indent=1) + "\n")
    return study


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", required=True, help="study directory (ablations.py --out)")
    p.add_argument("--out", default=os.path.join(ROOT, "results", "ablations"))
    p.add_argument("--bin", default=DEFAULT_BIN, help="the lunar-leap binary (for render)")
    p.add_argument("--no-snapshots", action="store_true", help="skip the render strips")
    args = p.parse_args(argv)
    try:
        study = report(args.runs, args.out, args.bin, not args.no_snapshots)
    except (study_data.StudyError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    n = sum(len(seeds) for per in study["missing"].values() for seeds in per.values())
    print(
        f"wrote {args.out}: table2.md, {'table3.md, ' if 'platform' in study['tasks'] else ''}claims.md, summary.json, study.json, "
        f"training_curves.png, violins.png, {len(study['trunk_paths'])} trunk paths, "
        f"{len(study.get('snapshots', {}))} snapshot strips"
        + (f" ({n} task runs not evaluated yet)" if n else "")
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
