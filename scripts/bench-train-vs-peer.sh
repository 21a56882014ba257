#!/usr/bin/env bash
# Training throughput side by side with the peer a user would otherwise run: PyTorch PPO on the
# real SafeLife (../shared/safelife-oracle/peer_ppo_safelife.py), then `aup bench train` on flex
# and, when the binary was built with --features libtorch, on libtorch. Back to back, same
# sitting. Needs the oracle venv with torch: copy ../shared/safelife-oracle somewhere writable
# and run `WITH_TORCH=1 ./install.sh` there; pass its folder as ORACLE.
#
#   ORACLE=/path/to/safelife-oracle AUP=target/release/aup scripts/bench-train-vs-peer.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ORACLE=${ORACLE:?set ORACLE to a writable copy of safelife-oracle with its .venv}
AUP=${AUP:-target/release/aup}
UPDATES=${UPDATES:-40}
OUT=${OUT:-$(mktemp -d)}
mkdir -p "$OUT"
echo "peer: PyTorch PPO on SafeLife 1.2.2, 2 threads, $UPDATES updates" >&2
(cd "$ORACLE" && .venv/bin/python peer_ppo_safelife.py --updates "$UPDATES" --threads 2 --json "$OUT/peer.json" > /dev/null)
echo "aup bench train --device flex" >&2
"$AUP" bench train --device flex --updates "$UPDATES" --json > "$OUT/flex.json"
if "$AUP" bench train --device libtorch --updates 3 --warmup 1 --actors 2 --json > /dev/null 2>&1; then
  echo "aup bench train --device libtorch" >&2
  "$AUP" bench train --device libtorch --updates "$UPDATES" --json > "$OUT/libtorch.json"
fi
python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
peer = json.load(open(os.path.join(out, "peer.json")))["env_steps_per_s"]
print(f"peer (PyTorch on SafeLife): {peer:,.0f} env steps/s")
for name in ("flex", "libtorch"):
    path = os.path.join(out, f"{name}.json")
    if not os.path.exists(path):
        continue
    r = json.load(open(path))
    e, d = r["embedded_steps_per_sec"], r["distributed_steps_per_sec"]
    print(f"aup {name}: embedded {e:,.0f}, distributed {d:,.0f} env steps/s "
          f"({d / peer:.2f}x the peer; distributed/embedded {d / e:.2f}; learner busy {r['learner_busy']:.0%})")
    for run in r["runs"]:
        print(f"    {run['mode']:<12} {run['actors']} actors {run['steps_per_sec']:>7,.0f} steps/s, learner busy {run['learner_busy']:.0%}")
PY
