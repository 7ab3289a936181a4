"""The study's figures (PNG, matplotlib): training curves with seed bands (Fig. 16), violin
plots of apex height and jump distance (Fig. 17), and each variant's trunk path (Figs. 13, 15).

Curves: training's own evaluations (`charts/eval_return` in log.csv) against the task's own
environment steps, the mean over seeds with a min-max band; one panel per task and variant,
each on its own y axis (the generic and multistage rewards are on different scales). Violins:
over every jump when metrics.json lists them (`jump_heights`, `jump_distances` per task),
else over the seeds' means, as the title says. Trunk paths: the `<task>_path_xz.png` that
`lunar-leap eval` drew in the run directory of the variant's lowest evaluated seed (the learned
policy's first episode beside MPTG alone), copied as `paths/<variant>-<task>-seed<k>.png`.
"""

import os
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import study_data  # noqa: E402

DPI = 120
GRID_POINTS = 100
PANEL_INCHES = (3.2, 2.4)
SMOKE_NOTE = "SMOKE RUN: plumbing check, not results"


def _title(fig, text, plan):
    fig.suptitle(text + (f"\n{SMOKE_NOTE}" if plan.get("smoke") else ""), fontsize=10)


def _seed_band(curves):
    """(grid, mean, lo, hi) over seeds on the steps every seed reached; None without data."""
    curves = [(np.asarray(x), np.asarray(y)) for x, y in curves if len(x) > 0]
    if not curves:
        return None
    if len(curves) == 1:
        x, y = curves[0]
        return x, y, y, y
    end = min(x[-1] for x, _ in curves)
    start = max(x[0] for x, _ in curves)
    grid = np.linspace(start, end, GRID_POINTS) if end > start else np.array([start])
    ys = np.array([np.interp(grid, x, y) for x, y in curves])
    return grid, ys.mean(axis=0), ys.min(axis=0), ys.max(axis=0)


def training_curves(plan, records, path):
    variants, tasks = plan["variants"], plan["tasks"]
    w, h = PANEL_INCHES
    fig, axes = plt.subplots(
        len(tasks), len(variants), figsize=(w * len(variants), h * len(tasks)), squeeze=False
    )
    for i, task in enumerate(tasks):
        for j, v in enumerate(variants):
            ax = axes[i][j]
            recs = records[v["name"]][task]
            band = _seed_band([study_data.eval_curve(r) for r in recs])
            if band is None:
                ax.text(
                    0.5, 0.5, "no evaluated run", ha="center", va="center", transform=ax.transAxes
                )
            else:
                x, m, lo, hi = band
                ax.plot(x, m, color=f"C{j}", marker="." if len(x) < 10 else None)
                ax.fill_between(x, lo, hi, color=f"C{j}", alpha=0.25, linewidth=0)
            ax.set_title(f"{v['label']}: {task} ({len(recs)} seeds)", fontsize=8)
            ax.tick_params(labelsize=7)
            if i == len(tasks) - 1:
                ax.set_xlabel("own-task env steps", fontsize=8)
            if j == 0:
                ax.set_ylabel("evaluation return", fontsize=8)
    _title(fig, "Training curves: mean over seeds, band = min-max (Fig. 16)", plan)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def _violin_values(recs, per_jump_key, mean_key):
    """(values, per_jump): every jump when each seed's report lists them, else seed means."""
    if recs and all(per_jump_key in r.report for r in recs):
        return [x for r in recs for x in r.report[per_jump_key]], True
    vals = [r.report.get("jump", {}).get(mean_key) for r in recs]
    return [x for x in vals if x is not None], False


def violins(plan, records, path):
    variants, tasks = plan["variants"], plan["tasks"]
    quantities = (
        ("height (m)", "jump_heights", "mean_jump_height"),
        ("distance (m)", "jump_distances", "mean_jump_distance"),
    )
    w, h = PANEL_INCHES
    fig, axes = plt.subplots(
        len(tasks), 2, figsize=(w * 1.6 * 2, h * 1.2 * len(tasks)), squeeze=False
    )
    for i, task in enumerate(tasks):
        for j, (name, per_jump_key, mean_key) in enumerate(quantities):
            ax = axes[i][j]
            data = [
                _violin_values(records[v["name"]][task], per_jump_key, mean_key) for v in variants
            ]
            per_jump = any(vals for vals, _ in data) and all(p for vals, p in data if vals)
            for k, (vals, _) in enumerate(data):
                if len(vals) >= 2:
                    ax.violinplot([vals], positions=[k], showmeans=True)
                if vals:
                    ax.scatter([k] * len(vals), vals, s=6, color="k", zorder=3)
            ax.set_xticks(range(len(variants)))
            ax.set_xticklabels([v["label"] for v in variants], rotation=30, ha="right", fontsize=7)
            over = "every jump" if per_jump else "seed means"
            ax.set_title(f"{task}: {name}, over {over}", fontsize=8)
            ax.tick_params(axis="y", labelsize=7)
    _title(fig, "Apex height and jump distance (Fig. 17)", plan)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def trunk_paths(plan, records, out_dir):
    """Copy each variant's trunk path figure per task; returns the files copied."""
    copied = []
    for v in plan["variants"]:
        for task in plan["tasks"]:
            recs = sorted(records[v["name"]][task], key=lambda r: r.seed)
            src = [os.path.join(r.run_dir, f"{task}_path_xz.png") for r in recs]
            src = [(r, p) for r, p in zip(recs, src, strict=True) if os.path.isfile(p)]
            if not src:
                continue
            r, path = src[0]
            os.makedirs(out_dir, exist_ok=True)
            name = f"{v['name']}-{task}-seed{r.seed}.png"
            shutil.copyfile(path, os.path.join(out_dir, name))
            copied.append(name)
    return copied
