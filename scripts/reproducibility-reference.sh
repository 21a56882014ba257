#!/usr/bin/env bash
# Writes the deterministic content of two short embedded runs (PPO seed 11, AUP seed 5: the
# runs of the bitwise-reproducibility tests) so that a refactor can be checked to change no
# behaviour: run it with the binary from before and after the change and `diff -r` the two
# folders. Dropped: wall times, and the counters that depend on when a report or an episode
# reaches the coordinator (they vary between two runs of one binary): incarnation,
# accepted_steps, and an episode's trained_steps.
#
#   scripts/reproducibility-reference.sh target/debug/aup /tmp/ref-before
#   ...change, build...
#   scripts/reproducibility-reference.sh target/debug/aup /tmp/ref-after
#   diff -r /tmp/ref-before /tmp/ref-after && echo unchanged
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 AUP_BIN OUT_DIR" >&2; exit 2; }
bin=$1 out=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
short=(--set env.time_limit=50 --set learner.checkpoint_every=2 --embedded)
"$bin" train --out "$work/ppo" --steps 1920 "${short[@]}" --seed 11 >"$work/ppo.log" 2>&1 ||
    { cat "$work/ppo.log" >&2; exit 1; }
"$bin" train --out "$work/aup" --steps 2560 "${short[@]}" --condition aup --seed 5 \
    --set aux.explore_steps=640 --set aux.encoder_epochs=1 --set aux.train_steps=960 \
    >"$work/aup.log" 2>&1 || { cat "$work/aup.log" >&2; exit 1; }
for run in ppo aup; do
    mkdir -p "$out/$run"
    python3 - "$work/$run" "$out/$run" <<'PY'
import csv, os, sys
src, dst = sys.argv[1:]
drop = {
    "metrics.csv": {"update_seconds", "interval_seconds", "wall_seconds", "accepted_steps"},
    "episodes.csv": {"wall_seconds", "incarnation", "trained_steps"},
}
for name, dropped in drop.items():
    rows = list(csv.reader(open(os.path.join(src, name))))
    keep = [i for i, h in enumerate(rows[0]) if h not in dropped]
    body = sorted(",".join(r[i] for i in keep) for r in rows[1:])
    with open(os.path.join(dst, name), "w") as f:
        f.write(",".join(rows[0][i] for i in keep) + "\n" + "\n".join(body) + "\n")
PY
done
echo "deterministic content of both runs in $out"
