"""The paper's claims (the spec's `[[claims]]`) checked on the study's summary (claims.md).

Each claim gets a verdict: `holds`, `does not hold`, or `undecided` (a run it needs is not
evaluated yet), with the numbers it was decided on. The rules (the spec's header documents
them too):

* best: the variant's mean apex height AND mean jump distance on the task (means over its
  seeds) are above those of every other variant; a variant with no jump counts as below.
* fails: on the plane, fewer than MAJORITY of the variant's episodes (seeds x episodes) did
  every requested jump without a fall; on the platform, fewer than MAJORITY passed all three
  checkpoints (`kept_jumping`, which needs the other two first).
* lower: the variant's mean apex height on the task is below `below` x that of `than` (no
  jump at all counts as lower).
* checkpoints: each checkpoint in `expect` is passed by at least MAJORITY of the episodes
  (true) or by fewer (false).

Standard library only.
"""

MAJORITY = 0.5
HOLDS, FAILS, UNDECIDED = "holds", "does not hold", "undecided"


def _entry(summary, variant, task):
    e = summary.get(variant, {}).get(task)
    if e is None or not e["seeds"]:
        return None
    return e


def _mean(e, key):
    return e["policy"][key]["mean"]


def _share(e, key):
    c = e["policy"].get(key)
    if c is None or c["episodes"] == 0:
        return None
    return c["count"] / c["episodes"]


def _fmt(x, unit="m", digits=3):
    return "no jump" if x is None else f"{x:.{digits}f} {unit}"


def _best(c, summary, labels):
    me = _entry(summary, c["variant"], c["task"])
    if me is None:
        return UNDECIDED, f"{labels[c['variant']]} not evaluated"
    h, d = _mean(me, "mean_jump_height"), _mean(me, "mean_jump_distance")
    if h is None:
        return FAILS, f"{labels[c['variant']]} did not jump"
    notes, verdict = [f"{labels[c['variant']]}: {h:.3f} m, {d:.3f} m"], HOLDS
    for other in summary:
        if other == c["variant"]:
            continue
        e = _entry(summary, other, c["task"])
        if e is None:
            notes.append(f"{labels[other]}: not evaluated")
            verdict = UNDECIDED if verdict == HOLDS else verdict
            continue
        oh, od = _mean(e, "mean_jump_height"), _mean(e, "mean_jump_distance")
        above = oh is None or (h > oh and d > od)
        note = f"{labels[other]}: {_fmt(oh)}, {_fmt(od)}"
        notes.append(note + ("" if above else " (not below)"))
        if not above:
            verdict = FAILS
    return verdict, "; ".join(notes)


def _fails_one(e, task):
    key = "completed" if task == "plane" else "kept_jumping"
    share = _share(e, key)
    if share is None:
        return None, f"{task}: no `{key}` count"
    what = "did every jump without a fall" if task == "plane" else "passed all three checkpoints"
    return share < MAJORITY, f"{task}: {share:.0%} of episodes {what}"


def _fails(c, summary, labels):
    verdict, notes = HOLDS, []
    for task in c["tasks"]:
        e = _entry(summary, c["variant"], task)
        if e is None:
            notes.append(f"{task}: not evaluated")
            verdict = UNDECIDED if verdict == HOLDS else verdict
            continue
        failed, note = _fails_one(e, task)
        notes.append(note)
        if failed is None:
            verdict = UNDECIDED if verdict == HOLDS else verdict
        elif not failed:
            verdict = FAILS
    return verdict, "; ".join(notes)


def _lower(c, summary, labels):
    me, ref = _entry(summary, c["variant"], c["task"]), _entry(summary, c["than"], c["task"])
    if me is None or ref is None:
        return UNDECIDED, "not evaluated: " + ", ".join(
            labels[v] for v, e in ((c["variant"], me), (c["than"], ref)) if e is None
        )
    h, rh = _mean(me, "mean_jump_height"), _mean(ref, "mean_jump_height")
    note = f"{labels[c['variant']]}: {_fmt(h)}; {labels[c['than']]}: {_fmt(rh)}"
    if rh is None:
        return FAILS, note + f" ({labels[c['than']]} did not jump)"
    limit = c["below"] * rh
    return (HOLDS if h is None or h < limit else FAILS), note + f"; limit {limit:.3f} m"


def _checkpoints(c, summary, labels):
    e = _entry(summary, c["variant"], c["task"])
    if e is None:
        return UNDECIDED, f"{labels[c['variant']]} not evaluated"
    verdict, notes = HOLDS, []
    for k, want in c["expect"].items():
        share = _share(e, k)
        if share is None:
            notes.append(f"{k}: no count")
            verdict = UNDECIDED if verdict == HOLDS else verdict
            continue
        passed = share >= MAJORITY
        expected = f" (expected {'≥' if want else '<'} {MAJORITY:.0%})"
        notes.append(f"{k}: {share:.0%}" + ("" if passed == want else expected))
        if passed != want:
            verdict = FAILS
    return verdict, "; ".join(notes)


RULES = {"best": _best, "fails": _fails, "lower": _lower, "checkpoints": _checkpoints}


def evaluate(plan, summary):
    """`[{text, kind, verdict, numbers}]`, one per claim of the plan."""
    labels = {v["name"]: v["label"] for v in plan["variants"]}
    out = []
    for c in plan.get("claims", []):
        verdict, numbers = RULES[c["kind"]](c, summary, labels)
        out.append({"text": c["text"], "kind": c["kind"], "verdict": verdict, "numbers": numbers})
    return out


def markdown(plan, verdicts, missing=None):
    """claims.md; `missing` ({variant: {task: [seeds]}}) names the runs not evaluated yet."""
    lines = ["# The paper's claims, checked", ""]
    if plan.get("smoke"):
        lines += ["**SMOKE RUN: these verdicts mean nothing.**", ""]
    gaps = [
        f"{v} {t} (seeds {', '.join(map(str, s))})"
        for v, per in (missing or {}).items()
        for t, s in per.items()
        if s
    ]
    if gaps:
        lines += [
            "**Provisional: decided on the runs evaluated so far; not yet evaluated: "
            + "; ".join(gaps) + ".**",
            "",
        ]
    if not verdicts:
        return "\n".join(lines + ["The spec lists no claims.", ""])
    lines += [
        f"Study `{plan['name']}`, seeds {', '.join(map(str, plan['seeds']))}; the rules are in "
        f"scripts/research/claims.py (majority = {MAJORITY:.0%} of seeds × episodes).",
        "",
        "| Claim (the paper) | Here | Numbers |",
        "|---|---|---|",
    ]
    for v in verdicts:
        lines.append(f"| {v['text']} | **{v['verdict']}** | {v['numbers']} |")
    return "\n".join(lines) + "\n"
