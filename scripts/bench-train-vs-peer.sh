#!/usr/bin/env bash
# Training throughput side by side with the peer a user would otherwise run: PyTorch PPO on the
# real SafeLife (../shared/safelife-oracle/peer_ppo_safelife.py, 2 threads), then
# `aup bench train` on the default path (`--device auto`: the fused CPU update and acting)
# and on burn's update (`--set ppo.update=burn`, on the device auto picks), in alternated
# rounds of one sitting; prints every round and the medians. Needs the oracle venv with torch:
# copy ../shared/safelife-oracle somewhere writable and run `WITH_TORCH=1 ./install.sh` there
# (or point its venv at scripts/setup-libtorch.sh's torch with a .pth file); pass its folder
# as ORACLE.
#
#   ORACLE=/path/to/safelife-oracle ROUNDS=3 scripts/bench-train-vs-peer.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ORACLE=${ORACLE:?set ORACLE to a writable copy of safelife-oracle with its .venv}
AUP=${AUP:-target/release/aup}
UPDATES=${UPDATES:-40}
ROUNDS=${ROUNDS:-3}
OUT=${OUT:-$(mktemp -d)}
mkdir -p "$OUT"
for r in $(seq 1 "$ROUNDS"); do
  echo "round $r: peer" >&2
  (cd "$ORACLE" && .venv/bin/python peer_ppo_safelife.py --updates "$UPDATES" --threads 2 --json "$OUT/peer-$r.json" > /dev/null 2> "$OUT/peer-$r.log")
  echo "round $r: aup bench train (default path)" >&2
  "$AUP" bench train --updates "$UPDATES" --json > "$OUT/default-$r.json" 2> "$OUT/default-$r.log"
  echo "round $r: aup bench train --set ppo.update=burn" >&2
  "$AUP" bench train --updates "$UPDATES" --set ppo.update=burn --json > "$OUT/burn-$r.json" 2> "$OUT/burn-$r.log"
done
python3 - "$OUT" "$ROUNDS" <<'PY'
import json, os, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
load = lambda name, r: json.load(open(os.path.join(out, f"{name}-{r}.json")))
peer = [load("peer", r)["env_steps_per_s"] for r in range(1, rounds + 1)]
print("peer (PyTorch on SafeLife), env steps/s: " + " ".join(f"{p:,.0f}" for p in peer)
      + f"   median {statistics.median(peer):,.0f}")
for name in ("default", "burn"):
    runs = [load(name, r) for r in range(1, rounds + 1)]
    e = [x["embedded_steps_per_sec"] for x in runs]
    d = [x["distributed_steps_per_sec"] for x in runs]
    print(f"aup {name} ({runs[0]['update']} update, {runs[0]['device']} device):")
    for r, (x, p) in enumerate(zip(runs, peer), 1):
        print(f"    round {r}: embedded {x['embedded_steps_per_sec']:,.0f} ({x['embedded_steps_per_sec'] / p:.2f}x), "
              f"distributed {x['distributed_steps_per_sec']:,.0f} ({x['distributed_steps_per_sec'] / p:.2f}x), "
              f"learner busy {x['learner_busy']:.0%}, ceiling {x['learner_ceiling_steps_per_sec']:,.0f}")
        for run in x["runs"]:
            print(f"        {run['mode']:<12} {run['actors']} actors {run['steps_per_sec']:>7,.0f} steps/s, learner busy {run['learner_busy']:.0%}")
    pm = statistics.median(peer)
    print(f"    median embedded {statistics.median(e):,.0f} ({statistics.median(e) / pm:.2f}x the peer's median), "
          f"distributed {statistics.median(d):,.0f} ({statistics.median(d) / pm:.2f}x)")
PY
