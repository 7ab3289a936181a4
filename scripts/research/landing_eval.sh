#!/usr/bin/env bash
# Test a learned landing run (assets/train/landing-*.toml) and MPTG alone on the unseen seeds
# 1000-1009 (10 episodes of 20 jumps) at several pitch kicks: `lunar-leap eval --settings`
# merges `[randomisation] pitch_kick = K` onto the run's [env] table (the run is only read).
#   scripts/research/landing_eval.sh RUN_DIR OUT_DIR "0 0.05 0.1 0.15"
# Writes OUT_DIR/kick-K/metrics.json (the policy next to MPTG alone on the same episodes).
# Needs `lunar-leap` on PATH (or $LUNAR_LEAP).
set -euo pipefail
run=$1; out=$2; kicks=${3:-"0 0.1"}
bin=${LUNAR_LEAP:-lunar-leap}
mkdir -p "$out"
for k in $kicks; do
  printf '[randomisation]\npitch_kick = %s\n' "$k" > "$out/kick-$k.toml"
  "$bin" eval --run "$run" --settings "$out/kick-$k.toml" --episodes 10 --seed 1000 --jumps 20 \
    --no-plots --out "$out/kick-$k" > "$out/kick-$k.log"
done
