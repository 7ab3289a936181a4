#!/usr/bin/env python3
"""A robot whose inertia breaks the triangle inequality by 4 %, and Pinocchio's values on it.

What
    CAD exports round principal moments so that a link's largest one exceeds the sum of the
    other two by a few percent (issue 25: a widely used quadruped URDF is such a case).
    Pinocchio and PyBullet load it as written; Lunar Leap loads it with a warning naming the
    link (InertiaPolicy::Warn, the default), and must then compute what Pinocchio computes.
    This script writes tests/fixtures/urdf/a1_triangle.urdf: assets/a1/a1.urdf with FR_upper's
    inertia made diagonal, iyy and izz as in the file, ixx = 1.04 (iyy + izz) (the triangle
    inequality a + b >= c broken by 4 %), then runs pinocchio_fixtures.py on it (pin 4.1.0,
    floating base, 3 states, seed 11) into tests/fixtures/pinocchio_a1_triangle.json.

How to run (from the repo root, in a venv with scripts/reference/requirements.txt)
    python3 scripts/reference/triangle_a1.py
The Rust side: crates/dynamics/tests/pinocchio_fixtures.rs (`pinocchio_a1_triangle`) and
crates/model/tests/inertia_policy.rs.
"""

import os
import re
import subprocess
import sys

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SRC = "assets/a1/a1.urdf"
URDF = "tests/fixtures/urdf/a1_triangle.urdf"
OUT = "tests/fixtures/pinocchio_a1_triangle.json"
LINK = "FR_upper"
EXCESS = 1.04


def main():
    text = open(os.path.join(REPO, SRC)).read()
    block = re.search(rf'<link name="{LINK}">.*?</link>', text, re.S)
    inertia = re.search(r"<inertia\s[^>]*/>", block.group(0), re.S)
    attrs = dict(re.findall(r'(\w+)="([^"]+)"', inertia.group(0)))
    iyy, izz = float(attrs["iyy"]), float(attrs["izz"])
    ixx = EXCESS * (iyy + izz)
    new = f'<inertia ixx="{ixx:.9g}" ixy="0" ixz="0"\n               iyy="{iyy:.9g}" iyz="0" izz="{izz:.9g}"/>'
    link = block.group(0).replace(inertia.group(0), new)
    header = (
        f"<!-- Written by scripts/reference/triangle_a1.py from {SRC}: {LINK}'s inertia diagonal,\n"
        f"     ixx = {EXCESS} (iyy + izz), breaking the triangle inequality by 4 %. -->\n"
    )
    out = text.replace(block.group(0), link)
    out = out.replace("?>\n", "?>\n" + header, 1) if out.startswith("<?xml") else header + out
    with open(os.path.join(REPO, URDF), "w") as f:
        f.write(out)
    print(f"{URDF}: {LINK} ixx {ixx:.9g} = {EXCESS} x (iyy {iyy} + izz {izz})")
    script = os.path.join(REPO, "scripts/reference/pinocchio_fixtures.py")
    cmd = [sys.executable, script, "--urdf", URDF, "--out", OUT, "--base", "floating",
           "--states", "3", "--seed", "11", "--no-mujoco"]
    subprocess.run(cmd, check=True, cwd=REPO)


if __name__ == "__main__":
    main()
