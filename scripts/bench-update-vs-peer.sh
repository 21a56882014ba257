#!/usr/bin/env bash
# PPO's update (320 samples, 3 epochs x 4 minibatches) side by side with PyTorch's: each round
# runs `aup bench update` (fused, flex and, in a --features libtorch build, libtorch) and then
# ../shared/safelife-oracle/torch_ppo_bench.py on 2 threads, alternating, in one sitting; prints
# every round and the medians. Observations: a random policy's rollout (what training sees)
# by default, DENSITY=0.1 for the peer's own random planes.
#
#   source scripts/libtorch.env    # for the libtorch path and the peer's torch
#   ROUNDS=5 scripts/bench-update-vs-peer.sh
set -euo pipefail
cd "$(dirname "$0")/.."
AUP=${AUP:-target/release/aup}
PY=${PY:-python3}
ROUNDS=${ROUNDS:-5}
PATHS=${PATHS:-fused,flex,libtorch}
PEER=${PEER:-../shared/safelife-oracle/torch_ppo_bench.py}
OUT=${OUT:-$(mktemp -d)}
mkdir -p "$OUT"
density=()
[ -n "${DENSITY:-}" ] && density=(--random-density "$DENSITY")
for r in $(seq 1 "$ROUNDS"); do
  "$AUP" bench update --paths "$PATHS" --rounds 1 --updates 5 "${density[@]}" --json > "$OUT/aup-$r.json"
  "$PY" "$PEER" --threads 2 --repeats 3 --json "$OUT/peer-$r.json" > /dev/null
done
"$PY" - "$OUT" "$ROUNDS" <<'PY'
import json, os, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
rows = {}
for r in range(1, rounds + 1):
    a = json.load(open(os.path.join(out, f"aup-{r}.json")))
    for path, ms in zip(a["paths"], a["median_ms"]):
        rows.setdefault(path, []).append(ms)
    rows.setdefault("pytorch peer", []).append(
        json.load(open(os.path.join(out, f"peer-{r}.json")))["update_ms_per_320_samples"])
print(f"observations: {a['observations']} (density {a['density']:.4f}), {a['samples']} samples")
peer = statistics.median(rows["pytorch peer"])
for path, ms in rows.items():
    med = statistics.median(ms)
    print(f"{path:<13} " + " ".join(f"{m:7.1f}" for m in ms)
          + f"   median {med:7.1f} ms  ({peer / med:.2f}x the peer)")
for ref in ("libtorch", "flex"):
    if ref in rows and "fused" in rows:
        print(f"fused / {ref}: {statistics.median(rows[ref]) / statistics.median(rows['fused']):.2f}x")
PY
