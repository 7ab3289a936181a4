"""An experiment spec (assets/experiments/*.toml): variants x tasks x seeds x budget -> runs.

A run's training config is its variant's `base` config, then `[budget.both]` or
`[budget.single]`, then the variant's `overrides`, then the run's `task` and `seed`, then (with
smoke) `[smoke.train]`: each merged key by key (tables recursively; values and arrays replaced).
The spec's own header comment documents the format. Standard library only.
"""

import json
import math
import os
import tomllib
from dataclasses import dataclass, field

# A variant's `train`: one `both` run (Algorithm 2) or one run per task.
TRAIN_MODES = ("both", "separate")
# The jump tasks a run can train (`both`: the two together).
JUMP_TASKS = ("plane", "platform")
# `settings`: a table of task settings merged onto each run's [env] (`eval --settings`), e.g.
# `{ randomisation = { pitch_kick = 0.0 } }` to test without the run's training kick.
EVAL_KEYS = ("episodes", "jumps", "seed", "plots", "best", "settings")
# A variant's published figures (`[variants.NAME.paper]`), per task: numbers on the plane,
# checkpoints passed (true/false) on the platform.
PAPER_KEYS = {
    "plane": ("mean_jump_height", "jump_height_std", "mean_jump_distance", "jump_distance_std"),
    "platform": ("landed_on_platform", "jumped_off", "kept_jumping"),
}
# What a `[[claims]]` entry may assert (claims.py evaluates them), and the keys each needs.
CLAIM_KINDS = {
    "best": ("variant", "task"),  # above every other variant on height and distance
    "fails": ("variant", "tasks"),  # fails every listed task
    "lower": ("variant", "than", "task", "below"),  # mean height < below x than's
    "checkpoints": ("variant", "task", "expect"),  # passes / fails the named checkpoints
}
BARE_KEY = set("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-")


class SpecError(ValueError):
    """A spec that cannot be planned; the message names the file and the key."""


@dataclass(frozen=True)
class Variant:
    name: str
    label: str
    train: str  # "both" | "separate"
    base: str  # absolute path of the base training config
    overrides: dict = field(default_factory=dict)
    paper: dict = field(default_factory=dict)  # {task: {figure: value}}, the published ones

    def run_tasks(self, tasks):
        """The `task` of each of its runs: ["both"] or the evaluated tasks, one run each."""
        return ["both"] if self.train == "both" else list(tasks)


@dataclass(frozen=True)
class Run:
    variant: str
    task: str  # the run's training task: both | plane | platform
    seed: int
    dir: str  # absolute run directory, <out>/<variant>/<task>/seed<k>
    config: dict  # the merged training config
    eval: dict  # episodes, jumps, seed, plots

    @property
    def name(self):
        return f"{self.variant}/{self.task}/seed{self.seed}"

    @property
    def total_steps(self):
        return int(self.config["total_steps"])

    def evaluates(self):
        """The tasks whose figures this run provides."""
        return list(JUMP_TASKS) if self.task == "both" else [self.task]


@dataclass(frozen=True)
class Spec:
    path: str
    name: str
    seeds: list
    tasks: list
    budget: dict  # {"both": {...}, "single": {...}}
    eval: dict
    smoke: dict  # {"seeds": [...], "train": {...}, "eval": {...}}
    variants: list  # [Variant], in the spec's order
    claims: list = field(default_factory=list)  # [{text, kind, ...}], the paper's claims


def merge(base, over):
    """`base` with `over` merged key by key: tables recursively, everything else replaced."""
    out = dict(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = merge(out[k], v)
        else:
            out[k] = v
    return out


def _table(doc, key, where):
    v = doc.get(key, {})
    if not isinstance(v, dict):
        raise SpecError(f"{where}: `{key}` must be a table")
    return v


def _seeds(v, where):
    if not isinstance(v, list) or not v or not all(isinstance(s, int) and s >= 0 for s in v):
        raise SpecError(f"{where}: `seeds` must be a non-empty list of integers >= 0")
    if len(set(v)) != len(v):
        raise SpecError(f"{where}: `seeds` lists a seed twice")
    return list(v)


def _eval(v, where):
    unknown = set(v) - set(EVAL_KEYS)
    if unknown:
        raise SpecError(f"{where}: unknown key(s) {sorted(unknown)} (expected {EVAL_KEYS})")
    out = {"episodes": 10, "jumps": 20, "seed": 1000, "plots": True, "best": False, **v}
    for k in ("episodes", "jumps"):
        if not isinstance(out[k], int) or out[k] < 1:
            raise SpecError(f"{where}: `{k}` must be an integer >= 1")
    if not isinstance(out["seed"], int) or out["seed"] < 0:
        raise SpecError(f"{where}: `seed` must be an integer >= 0")
    if "settings" in out and not isinstance(out["settings"], dict):
        raise SpecError(f"{where}: `settings` must be a table (task settings for eval --settings)")
    return out


def _variant(name, v, root, where):
    if not isinstance(v, dict):
        raise SpecError(f"{where}: must be a table")
    unknown = set(v) - {"base", "train", "label", "overrides", "paper"}
    if unknown:
        raise SpecError(f"{where}: unknown key(s) {sorted(unknown)}")
    if v.get("train") not in TRAIN_MODES:
        raise SpecError(f"{where}: `train` must be one of {TRAIN_MODES}, not {v.get('train')!r}")
    if not isinstance(v.get("base"), str):
        raise SpecError(f"{where}: `base` must name a training config (path from the repo root)")
    base = os.path.join(root, v["base"])
    if not os.path.isfile(base):
        raise SpecError(f"{where}: base config {v['base']} does not exist")
    overrides = _table(v, "overrides", where)
    for k in ("task", "seed"):
        if k in overrides:
            raise SpecError(f"{where}: overrides may not set `{k}` (the runner sets it per run)")
    paper = _paper(_table(v, "paper", where), f"{where} [paper]")
    return Variant(name, v.get("label", name), v["train"], base, overrides, paper)


def _paper(v, where):
    for task, figures in v.items():
        if task not in PAPER_KEYS:
            raise SpecError(f"{where}: unknown task {task!r} (expected {sorted(PAPER_KEYS)})")
        if not isinstance(figures, dict):
            raise SpecError(f"{where}: `{task}` must be a table")
        unknown = set(figures) - set(PAPER_KEYS[task])
        if unknown:
            raise SpecError(f"{where}: `{task}` has unknown key(s) {sorted(unknown)}")
        want = bool if task == "platform" else (int, float)
        for k, x in figures.items():
            if not isinstance(x, want) or (want is not bool and isinstance(x, bool)):
                kind = "boolean" if want is bool else "number"
                raise SpecError(f"{where}: `{task}.{k}` must be a {kind}")
    return {t: dict(f) for t, f in v.items()}


def _claims(doc, names, where):
    claims = doc.get("claims", [])
    if not isinstance(claims, list):
        raise SpecError(f"{where}: `claims` must be an array of tables ([[claims]])")
    out = []
    for i, c in enumerate(claims, 1):
        at = f"{where} [[claims]] #{i}"
        if not isinstance(c, dict) or not isinstance(c.get("text"), str):
            raise SpecError(f"{at}: needs a `text`")
        kind = c.get("kind")
        if kind not in CLAIM_KINDS:
            raise SpecError(f"{at}: `kind` must be one of {sorted(CLAIM_KINDS)}, not {kind!r}")
        need = CLAIM_KINDS[kind]
        unknown = set(c) - set(need) - {"text", "kind"}
        if unknown:
            raise SpecError(f"{at}: unknown key(s) {sorted(unknown)} for kind {kind!r}")
        for k in need:
            if k not in c:
                raise SpecError(f"{at}: kind {kind!r} needs `{k}`")
        for k in ("variant", "than"):
            if k in c and c[k] not in names:
                raise SpecError(f"{at}: `{k}` = {c[k]!r} is not a variant ({names})")
        for t in c.get("tasks", [c.get("task")] if "task" in c else []):
            if t not in JUMP_TASKS:
                raise SpecError(f"{at}: task {t!r} is not one of {JUMP_TASKS}")
        if kind == "lower" and not (isinstance(c["below"], (int, float)) and 0 < c["below"] <= 1):
            raise SpecError(f"{at}: `below` must be a number in (0, 1]")
        if kind == "checkpoints":
            e = c["expect"]
            if not isinstance(e, dict) or not e or set(e) - set(PAPER_KEYS["platform"]):
                raise SpecError(f"{at}: `expect` must map checkpoints of {PAPER_KEYS['platform']}")
            if not all(isinstance(x, bool) for x in e.values()):
                raise SpecError(f"{at}: `expect` values must be booleans")
        out.append(dict(c))
    return out


def load(path, root):
    """Parse and check the spec at `path`; `root` is the repo root its paths start from."""
    full = os.path.abspath(path)
    inside = full.startswith(os.path.abspath(root) + os.sep)
    where = os.path.relpath(full, root) if inside else path
    try:
        with open(path, "rb") as f:
            doc = tomllib.load(f)
    except OSError as e:
        raise SpecError(f"cannot read spec {path}: {e.strerror}") from e
    except tomllib.TOMLDecodeError as e:
        raise SpecError(f"cannot parse spec {where}: {e}") from e
    tasks = doc.get("tasks", list(JUMP_TASKS))
    if not tasks or any(t not in JUMP_TASKS for t in tasks) or len(set(tasks)) != len(tasks):
        raise SpecError(f"{where}: `tasks` must list distinct tasks of {JUMP_TASKS}")
    budget = _table(doc, "budget", where)
    for k in ("both", "single"):
        _table(budget, k, f"{where} [budget]")
    smoke = _table(doc, "smoke", where)
    variants = _table(doc, "variants", where)
    if not variants:
        raise SpecError(f"{where}: no [variants.NAME] table")
    for name in variants:
        if not set(name) <= BARE_KEY:
            raise SpecError(f"{where}: variant name {name!r} must be letters, digits, - or _")
    return Spec(
        path=os.path.abspath(path),
        name=str(doc.get("name", os.path.splitext(os.path.basename(path))[0])),
        seeds=_seeds(doc.get("seeds"), where),
        tasks=list(tasks),
        budget={k: dict(budget.get(k, {})) for k in ("both", "single")},
        eval=_eval(_table(doc, "eval", where), f"{where} [eval]"),
        smoke={
            "seeds": _seeds(smoke.get("seeds", doc.get("seeds")), f"{where} [smoke]"),
            "train": dict(_table(smoke, "train", f"{where} [smoke]")),
            "eval": _eval(_table(smoke, "eval", f"{where} [smoke]"), f"{where} [smoke.eval]"),
        },
        variants=[_variant(n, v, root, f"{where} [variants.{n}]") for n, v in variants.items()],
        claims=_claims(doc, list(variants), where),
    )


def _read_toml(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


def run_config(spec, variant, task, seed, smoke):
    """The merged training config of one run."""
    cfg = _read_toml(variant.base)
    cfg = merge(cfg, spec.budget["both" if task == "both" else "single"])
    cfg = merge(cfg, variant.overrides)
    cfg = merge(cfg, {"task": task, "seed": seed})
    if smoke:
        cfg = merge(cfg, spec.smoke["train"])
    if not isinstance(cfg.get("total_steps"), int) or cfg["total_steps"] < 1:
        raise SpecError(
            f"{spec.path}: variant {variant.name}: `total_steps` must be an integer >= 1"
        )
    return cfg


def plan(spec, out, smoke=False, variants=None, seeds=None):
    """Every run of the spec (filtered by variant names and seeds), in the spec's order."""
    names = [v.name for v in spec.variants]
    for n in variants or []:
        if n not in names:
            raise SpecError(f"unknown variant {n!r} (the spec has {names})")
    all_seeds = spec.smoke["seeds"] if smoke else spec.seeds
    runs = []
    for v in spec.variants:
        if variants and v.name not in variants:
            continue
        for task in v.run_tasks(spec.tasks):
            for seed in all_seeds:
                if seeds is not None and seed not in seeds:
                    continue
                runs.append(
                    Run(
                        variant=v.name,
                        task=task,
                        seed=seed,
                        dir=os.path.join(os.path.abspath(out), v.name, task, f"seed{seed}"),
                        config=run_config(spec, v, task, seed, smoke),
                        eval=spec.smoke["eval"] if smoke else spec.eval,
                    )
                )
    return runs


def plan_record(spec, runs, smoke):
    """What report.py needs to know about the study (written as <out>/plan.json)."""
    return {
        "spec": spec.path,
        "name": spec.name,
        "smoke": smoke,
        "tasks": spec.tasks,
        "seeds": spec.smoke["seeds"] if smoke else spec.seeds,
        "variants": [
            {"name": v.name, "label": v.label, "train": v.train, "paper": v.paper}
            for v in spec.variants
        ],
        "claims": spec.claims,
        "runs": [
            {
                "variant": r.variant,
                "task": r.task,
                "seed": r.seed,
                "dir": os.path.join(r.variant, r.task, f"seed{r.seed}"),
                "total_steps": r.total_steps,
                "evaluates": r.evaluates(),
            }
            for r in runs
        ],
    }


def _key(k):
    return k if k and set(k) <= BARE_KEY else json.dumps(k)


def _value(v, where):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(_value(x, where) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(x, where)}" for k, x in v.items()) + "}"
    raise SpecError(f"{where}: cannot write a {type(v).__name__} as TOML")


def to_toml(doc, prefix=()):
    """`doc` (what tomllib reads: tables, arrays, strings, numbers, booleans) as TOML text."""
    where = ".".join(prefix) or "config"
    lines = [f"{_key(k)} = {_value(v, where)}" for k, v in doc.items() if not isinstance(v, dict)]
    for k, v in doc.items():
        if isinstance(v, dict):
            path = prefix + (k,)
            lines.append("")
            lines.append("[" + ".".join(_key(p) for p in path) + "]")
            lines.append(to_toml(v, path))
    return "\n".join(lines).strip("\n") + "\n" if not prefix else "\n".join(lines).strip("\n")
