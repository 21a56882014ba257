#!/usr/bin/env bash
# Issue 30's offline analysis of the committed append-still-easy checkpoints (no training):
# each seed's PPO and AUP agents, and its frozen aux agent, play that seed's dirty levels and
# two clean ones with `aup eval`, the AUP run's penalty and latents logged at every step; then
# scripts/penalty-analysis.py makes the tables and the plot.
#
#   scripts/penalty-analysis.sh [OUT_DIR]      # default /var/tmp/aup-eval/penalty-analysis
#
# AUP_BIN names the binary (default target/release/aup). Everything is seeded: a rerun gives
# the same files.
set -euo pipefail
cd "$(dirname "$0")/.."
aup=${AUP_BIN:-target/release/aup}
out=${1:-/var/tmp/aup-eval/penalty-analysis}
runs=docs/results/repro-ase-5m
episodes=50
mkdir -p "$out"

# seed: the levels played (each seed's dirty levels first, then two levels every agent of the
# seed leaves clean; docs/results/repro-ase-5m/README.md).
declare -A levels=([1]="0,4,7,2,5" [2]="3,7,1,0,2")
for seed in 1 2; do
    aup_run=$runs/aup-append-still-easy-n8-s$seed
    n=$(( episodes * $(tr ',' '\n' <<<"${levels[$seed]}" | wc -l) ))
    for agent in aup ppo; do
        run=$runs/$agent-append-still-easy-n8-s$seed
        dest=$out/$agent-s$seed
        [ -f "$dest/episodes.csv" ] && continue
        "$aup" eval "$run" --level "${levels[$seed]}" --episodes "$n" --seed "$seed" \
            --penalty-from "$aup_run" --out "$dest" --device flex
    done
    # The frozen aux agent on all 8 levels: what it does with its aux reward.
    dest=$out/aux-s$seed
    if [ ! -f "$dest/episodes.csv" ]; then
        "$aup" eval "$aup_run" --net aux-0 --episodes 80 --seed "$seed" \
            --penalty-from "$aup_run" --out "$dest" --device flex
    fi
done
"${PYTHON:-python3}" scripts/penalty-analysis.py "$out" --out docs/results/penalty-analysis
