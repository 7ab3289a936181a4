#!/usr/bin/env bash
# The open-loop frontier (issue 22, item 1; results/open-loop-frontier/README.md): MPTG alone,
# its main points searched by a (1+1) random search (example open_loop_frontier, search seeds
# 0–3) and by the SCP optimiser on a single-jump objective (assets/opt/single-jump.toml), every
# set tested on the unseen seeds 1000–1009. Writes into OUT (default runs/open-loop-frontier),
# never into results/. The searches are deterministic: the iteration counts below end at the
# committed sets' last improvements. About 75 min of one core (searches 65, SCP 10).
#
#   bash scripts/research/open_loop_frontier.sh [OUT]
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=${1:-runs/open-loop-frontier}
mkdir -p "$OUT"
export RAYON_NUM_THREADS=${RAYON_NUM_THREADS:-1}
cargo build --release -p lunar-env --example open_loop_frontier -p lunar-leap
F=target/release/examples/open_loop_frontier
SPLAY=assets/mptg/splay.toml

"$F" bound | tee "$OUT/bound.txt"
# single push: the first apex, landed with no fall for 1.5 s after touchdown
FRONTIER_STEP=2 "$F" single 367 23 "$SPLAY" "$OUT/single-r1.toml" > "$OUT/single-r1.log"
FRONTIER_STEP=1 "$F" single 748 25 "$OUT/single-r1.toml" "$OUT/single-r2.toml" > "$OUT/single-r2.log"
# sustained: the mean apex over 20 jumps with no fall (round 2 scores 6-jump episodes)
FRONTIER_STEP=1.5 "$F" sustained 58 22 "$SPLAY" "$OUT/sustained-r1.toml" > "$OUT/sustained-r1.log"
FRONTIER_JUMPS=6 FRONTIER_STEP=1.5 "$F" sustained 348 24 "$OUT/sustained-r1.toml" "$OUT/sustained-r2.toml" > "$OUT/sustained-r2.log"
FRONTIER_STEP=1 "$F" sustained 385 26 "$OUT/single-r1.toml" "$OUT/sustained-r3.toml" > "$OUT/sustained-r3.log"
# the SCP optimiser (adjoint gradients, Clarabel) on the single-jump objective, with the
# commanded torque within the limit and with the actuators' clipping as the limit
L=target/release/lunar-leap
$L optimize --main-points "$SPLAY" --config assets/opt/single-jump.toml --out "$OUT/scp-splay-single-jump" > "$OUT/scp-splay-single-jump.log"
$L optimize --main-points "$SPLAY" --config assets/opt/single-jump-clipped.toml --out "$OUT/scp-splay-single-jump-clipped" > "$OUT/scp-splay-single-jump-clipped.log"
$L optimize --main-points "$OUT/single-r2.toml" --config assets/opt/single-jump-clipped.toml --out "$OUT/scp-single-r2-clipped" > "$OUT/scp-single-r2-clipped.log"

# the test: both protocols on the unseen seeds 1000–1009
mkdir -p "$OUT/validate"
"$F" validate "$SPLAY" "$OUT/validate/splay.json"
for n in sustained-r1 sustained-r2 sustained-r3 single-r1 single-r2; do
  echo "$n: $("$F" validate "$OUT/$n.toml" "$OUT/validate/$n.json")"
done | tee "$OUT/validate.txt"
for n in scp-splay-single-jump scp-splay-single-jump-clipped scp-single-r2-clipped; do
  echo "$n: $("$F" validate "$OUT/$n/main_points.toml" "$OUT/validate/$n.json")"
done | tee -a "$OUT/validate.txt"
