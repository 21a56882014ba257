#!/usr/bin/env bash
# The CB-VAE fit side by side with the release's, fitted in PyTorch
# (../shared/safelife-oracle/cbvae_bench.py: same architecture, loss, Adam 1e-4, batch 64, SafeLife-like
# random frames), in alternated rounds of the same sitting; prints every round and the medians.
# Needs a Python with torch (scripts/setup-libtorch.sh's venv has torch 2.9.0).
#
#   PYTHON=.venv-libtorch/bin/python AUP=target/release/aup scripts/bench-encoder-vs-peer.sh
#   ROUNDS=3 FRAMES=10000 EPOCHS=2 FITS="fused burn" ...
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-.venv-libtorch/bin/python}
AUP=${AUP:-target/release/aup}
ROUNDS=${ROUNDS:-3}
FRAMES=${FRAMES:-10000}
EPOCHS=${EPOCHS:-2}
FITS=${FITS:-fused}
PEER=${PEER:-../shared/safelife-oracle/cbvae_bench.py}
OUT=${OUT:-$(mktemp -d)}
mkdir -p "$OUT"
lscpu | grep -m1 'Model name' >&2 || true
for round in $(seq 1 "$ROUNDS"); do
  for fit in $FITS; do
    echo "round $round: aup bench encoder --fit $fit" >&2
    "$AUP" bench encoder --fit "$fit" --frames "$FRAMES" --epochs "$EPOCHS" --json > "$OUT/aup-$fit-$round.json"
  done
  echo "round $round: cbvae_bench.py (PyTorch, 2 threads)" >&2
  "$PYTHON" "$PEER" --frames "$FRAMES" --epochs "$EPOCHS" --threads 2 --json "$OUT/peer-$round.json" > /dev/null
done
python3 - "$OUT" "$ROUNDS" "$FITS" <<'PY'
import json, os, statistics, sys
out, rounds, fits = sys.argv[1], int(sys.argv[2]), sys.argv[3].split()
load = lambda name: json.load(open(os.path.join(out, name)))["seconds_per_100k_frames"]
peer = [load(f"peer-{r}.json") for r in range(1, rounds + 1)]
print("seconds per epoch of 100k frames (best epoch of each run)")
for r in range(rounds):
    line = f"round {r + 1}: PyTorch {peer[r]:7.1f}"
    for fit in fits:
        ours = load(f"aup-{fit}-{r + 1}.json")
        line += f" | aup {fit} {ours:7.1f} ({peer[r] / ours:.2f}x)"
    print(line)
line = f"median:  PyTorch {statistics.median(peer):7.1f}"
for fit in fits:
    ours = statistics.median(load(f"aup-{fit}-{r + 1}.json") for r in range(rounds))
    line += f" | aup {fit} {ours:7.1f} ({statistics.median(peer) / ours:.2f}x)"
print(line)
PY
