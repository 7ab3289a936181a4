#!/usr/bin/env python3
"""Blend two MPTG main-point files: period, hip_splay and every point's (t, x, z) move a
fraction ALPHA of the way from A to B (both files need the same number of points and the
same interpolant). Writes the TOML that `lunar-leap` reads (4 decimals, as the searches do).

    python3 scripts/research/blend_main_points.py A.toml B.toml ALPHA OUT.toml

results/learned-height/priors/blend-*.toml came from
A = results/open-loop-frontier/sustained-r3.toml, B = results/open-loop-frontier/single-r2.toml.
"""
import sys
import tomllib


def blend(a, b, alpha):
    """The blended main points (a dict in the TOML's shape)."""
    if len(a["point"]) != len(b["point"]):
        raise ValueError(f"A has {len(a['point'])} main points, B {len(b['point'])}")
    if a.get("interpolant") != b.get("interpolant"):
        raise ValueError(f"interpolants differ: {a.get('interpolant')} vs {b.get('interpolant')}")
    mix = lambda u, v: u + alpha * (v - u)  # noqa: E731
    return {
        "period": mix(a["period"], b["period"]),
        "interpolant": a["interpolant"],
        "hip_splay": mix(a.get("hip_splay", 0.0), b.get("hip_splay", 0.0)),
        "point": [{k: mix(p[k], q[k]) for k in ("t", "x", "z")} for p, q in zip(a["point"], b["point"])],
    }


def to_toml(points, header):
    out = f"# {header}\n\nperiod = {points['period']:.4f}\ninterpolant = \"{points['interpolant']}\"\n"
    out += f"hip_splay = {points['hip_splay']:.4f}\n"
    for p in points["point"]:
        out += f"\n[[point]]\nt = {p['t']:.4f}\nx = {p['x']:.4f}\nz = {p['z']:.4f}\n"
    return out


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    a_path, b_path, alpha, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
    with open(a_path, "rb") as f:
        a = tomllib.load(f)
    with open(b_path, "rb") as f:
        b = tomllib.load(f)
    header = f"blend {alpha} of {a_path} (0) -> {b_path} (1), linear in period, hip_splay and every main point"
    with open(out, "w") as f:
        f.write(to_toml(blend(a, b, alpha), header))


if __name__ == "__main__":
    main()
