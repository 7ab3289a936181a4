#!/usr/bin/env bash
# The open loop between the best sustained gait and the somersault push (issue 22, item 1):
# blend results/open-loop-frontier/sustained-r3.toml (0) toward single-r2.toml (1) by each
# ALPHA and test MPTG alone on the unseen seeds 1000-1009 (single push, and 20 jumps).
#   bash scripts/research/blend_scan.sh OUT_DIR ["0.01 0.02 ..."]   # ~2 min of one core
# Writes OUT_DIR/blend-ALPHA.toml, .validate.json, .log. A blend whose IK leaves the knee's
# range is refused by the validation (its log names the main point).
set -euo pipefail
out=$1
alphas=${2:-"0.01 0.02 0.03 0.04 0.05 0.06 0.08 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9"}
f=results/open-loop-frontier
mkdir -p "$out"
cargo build --release -q -p lunar-env --example open_loop_frontier
for a in $alphas; do
  python3 scripts/research/blend_main_points.py $f/sustained-r3.toml $f/single-r2.toml "$a" "$out/blend-$a.toml"
  target/release/examples/open_loop_frontier validate "$out/blend-$a.toml" "$out/blend-$a.validate.json" \
    > "$out/blend-$a.log" 2>&1 || true
  echo "$a: $(tail -1 "$out/blend-$a.log")"
done
