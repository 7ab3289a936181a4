"""The study's numbers (summary.json) and the paper's Tables 2 and 3 (Markdown).

Per variant and task, over the evaluated seeds: each seed's figures are those of its
metrics.json (`jump`: the trained policy; `mptg_only`: the prior alone on the same episodes);
continuous figures are reported as mean ± half-width of the 95 % Student-t interval over seeds,
counts (falls, platform checkpoints) as sums over seeds × episodes. Standard library only.
"""

import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from interval import mean_interval  # noqa: E402

LEVEL = 0.95
# (summary key, per-seed value from a JumpSummary)
CONTINUOUS = (
    ("mean_jump_height", lambda j: j.get("mean_jump_height")),
    ("jump_height_std", lambda j: j.get("jump_height_std")),
    ("jump_height_variance", lambda j: _sq(j.get("jump_height_std"))),
    ("mean_jump_distance", lambda j: j.get("mean_jump_distance")),
    ("jump_distance_std", lambda j: j.get("jump_distance_std")),
    ("jump_distance_variance", lambda j: _sq(j.get("jump_distance_std"))),
    ("mean_jumps", lambda j: j.get("mean_jumps")),
)
COUNTS = ("falls", "completed", "landed_on_platform", "jumped_off", "kept_jumping")
CHECKPOINTS = ("landed_on_platform", "jumped_off", "kept_jumping")
# The prior alone (zero residual) is reported once, from this variant's runs' `mptg_only`.
MPTG_VARIANT = "3m-drl"


def _sq(x):
    return None if x is None else x * x


def _block(summaries):
    """Intervals and counts over the seeds' JumpSummary dicts."""
    out = {k: mean_interval([f(j) for j in summaries], LEVEL) for k, f in CONTINUOUS}
    episodes = sum(j.get("episodes", 0) for j in summaries)
    for k in COUNTS:
        if k == "falls" or any(j.get(k) is not None for j in summaries):
            out[k] = {"count": sum(j.get(k) or 0 for j in summaries), "episodes": episodes}
    out["episodes"] = episodes
    out["seeds_without_jumps"] = sum(1 for j in summaries if j.get("mean_jump_height") is None)
    return out


def summarize(plan, records, missing):
    """`{variant: {task: {...}}}` (summary.json)."""
    out = {}
    for v in plan["variants"]:
        out[v["name"]] = {}
        for task in plan["tasks"]:
            recs = sorted(records[v["name"]][task], key=lambda r: r.seed)
            entry = {
                "label": v["label"],
                "train": v["train"],
                "seeds": [r.seed for r in recs],
                "missing_seeds": sorted(missing[v["name"]][task]),
                "confidence_level": LEVEL,
                "mean_return": mean_interval([r.report.get("mean_return") for r in recs], LEVEL),
                "policy": _block([r.report["jump"] for r in recs if "jump" in r.report]),
                "mptg_only": _block(
                    [r.report["mptg_only"] for r in recs if "mptg_only" in r.report]
                ),
            }
            out[v["name"]][task] = entry
    return out


def fmt_interval(iv, digits=3):
    if iv["mean"] is None:
        return "—"
    if iv["half_width"] is None:
        return f"{iv['mean']:.{digits}f}"
    return f"{iv['mean']:.{digits}f} ± {iv['half_width']:.{digits}f}"


def fmt_count(c):
    if c["episodes"] == 0:
        return "—"
    return f"{c['count']} / {c['episodes']} ({100.0 * c['count'] / c['episodes']:.0f} %)"


def _settings_arg(settings):
    """The end of eval's command: ` --settings S` and S's content (JSON), or the backtick."""
    return f" --settings S` (S = `{json.dumps(settings)}`)" if settings else "`"


def _header(title, plan, eval_args, notes):
    lines = [f"# {title}", ""]
    if plan.get("smoke"):
        lines += [
            "**SMOKE RUN: a few thousand steps per variant to check the plumbing. "
            "These numbers are not results.**",
            "",
        ]
    seeds = ", ".join(str(s) for s in plan["seeds"])
    lines.append(f"Study `{plan['name']}`; seeds {seeds}.")
    if eval_args:
        lines.append(
            f"Evaluation: `lunar-leap eval --episodes {eval_args['episodes']} "
            f"--jumps {eval_args['jumps']} --seed {eval_args['seed']}"
            f"{' --best' if eval_args.get('best') else ''}"
            f"{_settings_arg(eval_args.get('settings'))} per run (deterministic policy"
            f"{', the best training evaluation' if eval_args.get('best') else ', the last'}"
            "; seeds training never used)."
        )
    lines += [""] + notes + [""]
    return lines


def _seeds_cell(entry):
    n = len(entry["seeds"])
    miss = entry["missing_seeds"]
    return f"{n}" + (f" (missing {', '.join(map(str, miss))})" if miss else "")


def table2(plan, summary, eval_args):
    """Table 2 (plane): the policy's apex height and jump distance, spread and falls."""
    notes = [
        f"Each cell: mean ± half-width of the {LEVEL:.0%} t-interval over seeds of the seed's "
        "value (std and variance: over the jumps of that seed's episodes); falls: episodes "
        "that ended in a fall, over seeds × episodes; every jump, no fall: episodes that did "
        "all the requested jumps without falling. — : no jump. (paper): the published run.",
    ]
    lines = _header("Table 2: continuous jumping on the plane", plan, eval_args, notes)
    lines.append(
        "| Variant | Seeds | Height (m) | Height std (m) | Height var (m²) | "
        "Distance (m) | Distance std (m) | Distance var (m²) | Jumps / episode | Falls | "
        "Every jump, no fall |"
    )
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for v in plan["variants"]:
        e = summary[v["name"]].get("plane")
        if e is None:
            continue
        lines.append(_row(v["label"], _seeds_cell(e), _plane_cells(e["policy"])))
        paper = v.get("paper", {}).get("plane")
        if paper:
            lines.append(_row(f"{v['label']} (paper)", "one run", _paper_plane_cells(paper)))
    mptg = summary.get(MPTG_VARIANT, {}).get("plane")
    if mptg and mptg["mptg_only"]["episodes"]:
        cells = _plane_cells(mptg["mptg_only"])
        lines.append(_row("MPTG alone (same episodes)", _seeds_cell(mptg), cells))
    return "\n".join(lines) + "\n"


def _row(label, seeds, cells):
    return f"| {label} | {seeds} | " + " | ".join(cells) + " |"


def _plane_cells(p):
    return [
        fmt_interval(p["mean_jump_height"]),
        fmt_interval(p["jump_height_std"]),
        fmt_interval(p["jump_height_variance"], 4),
        fmt_interval(p["mean_jump_distance"]),
        fmt_interval(p["jump_distance_std"]),
        fmt_interval(p["jump_distance_variance"], 4),
        fmt_interval(p["mean_jumps"], 1),
        fmt_count(p["falls"]),
        fmt_count(p.get("completed", {"count": 0, "episodes": 0})),
    ]


def _paper_plane_cells(paper):
    def num(k, digits=4):
        return f"{paper[k]:.{digits}f}" if k in paper else "–"

    def var(k):
        return f"{paper[k] ** 2:.4f}" if k in paper else "–"

    return [
        num("mean_jump_height"), num("jump_height_std"), var("jump_height_std"),
        num("mean_jump_distance"), num("jump_distance_std"), var("jump_distance_std"),
        "20", "–", "–",
    ]


def table3(plan, summary, eval_args):
    """Table 3 (platform): the checkpoints, counted over seeds × episodes."""
    notes = [
        "Each cell: episodes that reached the checkpoint, over seeds × episodes (landed on "
        "the platform; then jumped off it; then kept jumping on the ground).",
    ]
    lines = _header("Table 3: jumping onto and off the platform", plan, eval_args, notes)
    lines.append("| Variant | Seeds | Landed on platform | Jumped off | Kept jumping | Falls |")
    lines.append("|---|---|---|---|---|---|")
    for v in plan["variants"]:
        e = summary[v["name"]].get("platform")
        if e is None:
            continue
        lines.append(_row(v["label"], _seeds_cell(e), _platform_cells(e["policy"])))
        paper = v.get("paper", {}).get("platform")
        if paper:
            marks = [("✓" if paper[k] else "✗") if k in paper else "–" for k in CHECKPOINTS]
            lines.append(_row(f"{v['label']} (paper)", "one run", marks + ["–"]))
    mptg = summary.get(MPTG_VARIANT, {}).get("platform")
    if mptg and mptg["mptg_only"]["episodes"]:
        cells = _platform_cells(mptg["mptg_only"])
        lines.append(_row("MPTG alone (same episodes)", _seeds_cell(mptg), cells))
    return "\n".join(lines) + "\n"


def _platform_cells(p):
    empty = {"count": 0, "episodes": 0}
    return [fmt_count(p.get(k, empty)) for k in CHECKPOINTS] + [fmt_count(p["falls"])]
