"""The verdict of the sustain recipes' two hypotheses, from their committed test JSONs.

  python3 results/learned-sustain/hypotheses.py results/learned-sustain/flight-seed{0,1,2}

Each DIR holds `lunar-leap eval`'s metrics as `test-selected-1000.json` (no kick, seeds
1000-1009) and `test-selected-1000-kick.json` (the +-0.05 rad/s kick); a DIR of the stage
probe's declared test holds `seedK-1000.json` and `seedK-1000-kick.json` instead (`--probe`).
H1: 20 jumps without a fall in >= 9/10, and over ALL jumps (bounces included) a mean apex
>= 6.0 m with sigma <= 0.06 m and >= 3.5 m per jump, on each seed. H2: under the kick more
episodes of 20 jumps than MPTG alone on each seed, and >= 5/10 on at least 2 of the seeds.
"""
import json
import statistics
import sys
from pathlib import Path

H1_EPISODES, H1_APEX, H1_SIGMA, H1_DISTANCE = 9, 6.0, 0.06, 3.5
H2_EPISODES, H2_SEEDS = 5, 2


def task(path):
    return json.loads(Path(path).read_text())["tasks"][0]


def h1(t):
    """(holds, its row) for one seed's no-kick test."""
    h, x = t["jump_heights"], t["jump_distances"]
    apex, sigma, dist = statistics.mean(h), statistics.pstdev(h), statistics.mean(x)
    done = t["jump"]["completed"]
    ok = done >= H1_EPISODES and apex >= H1_APEX and sigma <= H1_SIGMA and dist >= H1_DISTANCE
    return ok, f"{done}/10, apex {apex:.3f} ± {sigma:.3f} m over {len(h)} jumps, {dist:.2f} m"


def verdict(pairs):
    """The two verdicts and their rows for [(name, no-kick task, kick task)]."""
    rows, ones, kicked = [], [], []
    for name, plain, kick in pairs:
        ok, row = h1(plain)
        ones.append(ok)
        learned, alone = kick["jump"]["completed"], kick["mptg_only"]["completed"]
        kicked.append((learned, alone))
        rows.append(f"{name}: H1 {'holds' if ok else 'fails'} ({row}); kick {learned}/10 "
                    f"(MPTG alone {alone}/10)")
    two = all(l > a for l, a in kicked) and sum(l >= H2_EPISODES for l, _ in kicked) >= H2_SEEDS
    return all(ones), two, rows


def files(d, probe):
    d = Path(d)
    if probe:
        return [(f"seed{k}", d / f"seed{k}-1000.json", d / f"seed{k}-1000-kick.json")
                for k in range(3)]
    return [(d.name, d / "test-selected-1000.json", d / "test-selected-1000-kick.json")]


def main(argv):
    probe = "--probe" in argv
    dirs = [a for a in argv if a != "--probe"]
    if not dirs:
        sys.exit(__doc__)
    pairs = [(n, task(p), task(k)) for d in dirs for n, p, k in files(d, probe)]
    one, two, rows = verdict(pairs)
    print("\n".join(rows))
    print(f"H1 {'holds' if one else 'is refuted'}; H2 {'holds' if two else 'is refuted'}")


if __name__ == "__main__":
    main(sys.argv[1:])
