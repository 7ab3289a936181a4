#!/usr/bin/env bash
# What in our engine moves the push's spin (issue 26): MPTG alone on a run's prior, one
# randomisation key fixed at a time (a range [x, x]), 3 episodes (seeds 1000-1002) of 2 jumps;
# prints per setting the jump-1 apex and the trunk pitch at the first touchdown (mean over the
# episodes; > 0 nose down). Needs the example: cargo build --release --example touchdown_attitude
#   scripts/research/spin_sensitivity.sh RUN_DIR > table.md
# RUN_DIR's config.toml gives everything else (its [env.randomisation] kick is set to 0 by the
# example); the other engines' jump-1 touchdown pitch is in results/transfer/randomisation/.
set -euo pipefail
run=$1
ex=${TOUCHDOWN_ATTITUDE:-target/release/examples/touchdown_attitude}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
settings=(
  "none|"
  "friction ×0.6|friction_scale = [0.6, 0.6]"
  "friction ×0.7|friction_scale = [0.7, 0.7]"
  "friction ×0.8|friction_scale = [0.8, 0.8]"
  "friction ×0.9|friction_scale = [0.9, 0.9]"
  "friction ×1.25|friction_scale = [1.25, 1.25]"
  "stiffness ×0.03|contact_stiffness_scale = [0.03, 0.03]"
  "stiffness ×0.1|contact_stiffness_scale = [0.1, 0.1]"
  "stiffness ×0.3|contact_stiffness_scale = [0.3, 0.3]"
  "stiffness ×3|contact_stiffness_scale = [3.0, 3.0]"
  "damping ×0.3|contact_damping_scale = [0.3, 0.3]"
  "damping ×3|contact_damping_scale = [3.0, 3.0]"
  "delay 1 step|obs_delay = [1, 1]"
)
echo "| setting (fixed, MPTG alone) | jump-1 apex (m) | touchdown pitch, jump 1 (rad) | per episode |"
echo "|---|---|---|---|"
i=0
for s in "${settings[@]}"; do
  name=${s%%|*}; key=${s#*|}; d=$tmp/$i; i=$((i + 1))
  mkdir -p "$d"; cp "$run/main_points.toml" "$d/"
  # the run's [env.randomisation] without the keys set here, then the fixed key
  python3 - "$run/config.toml" "$d/config.toml" "$key" <<'PY'
import re, sys
src, dst, key = sys.argv[1:4]
lines, out, section = open(src).read().splitlines(), [], None
for l in lines:
    if l.startswith("["):
        section = l.strip()
    name = l.split("=")[0].strip()
    if section == "[env.randomisation]" and key and name == key.split("=")[0].strip():
        continue
    out.append(l)
    if l.strip() == "[env.randomisation]" and key:
        out.append(key)
if key and "[env.randomisation]" not in lines:
    out += ["", "[env.randomisation]", key]
open(dst, "w").write("\n".join(out) + "\n")
PY
  RAYON_NUM_THREADS=1 "$ex" "$d" mptg "$d/out.json" 3 1000 2 > "$d/log" 2>&1 || { echo "| $name | fell before the first touchdown | | |"; continue; }
  python3 - "$d/out.json" "$name" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); name = sys.argv[2]
firsts = [ep["jumps"][0] for ep in d["episodes"] if ep["jumps"]]
if not firsts:
    print(f"| {name} | no jump | | |"); sys.exit()
apex = sum(j["apex_height"] for j in firsts) / len(firsts)
pitch = [j["touchdown_pitch"] for j in firsts]
print(f"| {name} | {apex:.3f} | {sum(pitch) / len(pitch):+.3f} | {', '.join(f'{p:+.3f}' for p in pitch)} ({len(firsts)}/{len(d['episodes'])} jumped) |")
PY
done
