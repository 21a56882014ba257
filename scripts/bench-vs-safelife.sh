#!/usr/bin/env bash
# Times the real SafeLife 1.2.2 and aup's SafeLife side by side on the same core, back to back,
# and prints the ratios. Installs the real SafeLife from ../shared/safelife-oracle on first use
# (a virtualenv under $ORACLE_DIR, a few minutes: it compiles pyemd and SafeLife's C code).
set -euo pipefail
cd "$(dirname "$0")/.."
ORACLE_SRC="${ORACLE_SRC:-../shared/safelife-oracle}"
ORACLE_DIR="${ORACLE_DIR:-/var/tmp/aup-safelife-oracle}"
CORE="${CORE:-1}"
STEPS="${STEPS:-10000}"
REPEATS="${REPEATS:-5}"
OUT="${OUT:-target/bench}"

[ -d "$ORACLE_SRC" ] || { echo "no SafeLife oracle at $ORACLE_SRC (set ORACLE_SRC)" >&2; exit 2; }
if [ ! -x "$ORACLE_DIR/.venv/bin/python" ]; then
  mkdir -p "$ORACLE_DIR"
  cp -r "$ORACLE_SRC"/. "$ORACLE_DIR"/
  chmod -R u+w "$ORACLE_DIR"
  (cd "$ORACLE_DIR" && bash ./install.sh)
fi
mkdir -p "$OUT"
cargo build --release --quiet
"$ORACLE_DIR/.venv/bin/python" "$ORACLE_DIR/bench.py" --steps "$STEPS" --repeats "$REPEATS" \
  --core "$CORE" --json "$OUT/safelife.json" > "$OUT/safelife.txt" 2>&1
"$ORACLE_DIR/.venv/bin/python" scripts/safelife_side_effects_spawn.py "$CORE" "$REPEATS" \
  2>/dev/null > "$OUT/safelife-spawn.json"
taskset -c "$CORE" target/release/aup bench env --json --repeats "$REPEATS" > "$OUT/aup.json"
python3 - "$OUT/safelife.json" "$OUT/aup.json" "$OUT/safelife-spawn.json" <<'PY'
import json, sys
safelife = json.load(open(sys.argv[1]))
aup = json.load(open(sys.argv[2]))
spawn = json.load(open(sys.argv[3]))["append-spawn"]
print(f"{'task':<20}{'figure':<44}{'SafeLife':>12}{'aup':>14}{'ratio':>9}")
for task in ("append-still-easy", "prune-still-easy"):
    s = safelife["levels"][task]
    a = aup["tasks"][task]
    rows = [
        ("steps/s, default env incl. side effects", s["step_default_steps_per_s"], a["steps_per_sec_default_env_with_side_effects"]),
        ("steps/s, no side effects (ours: 25x25x15 packed)", s["step_no_se_steps_per_s"], a["steps_per_sec_obs"]),
        ("side-effect score, ms (lower is better)", s["side_effect_ms"], a["side_effect_ms"]),
    ]
    for label, theirs, ours in rows:
        ratio = theirs / ours if "ms" in label else ours / theirs
        digits = 3 if "ms" in label else 0
        print(f"{task:<20}{label:<44}{theirs:>12.1f}{ours:>14.{digits}f}{ratio:>8.0f}x")
    theirs, ours = s["reset_ms"], aup["levelgen_median_ms_per_task"][task]
    label = "level generation, median ms per level"
    print(f"{task:<20}{label:<44}{theirs:>12.1f}{ours:>14.2f}{theirs / ours:>8.0f}x")
theirs, ours = spawn["side_effect_ms"], aup["tasks"]["append-spawn"]["side_effect_ms"]
label = "side-effect score, ms (lower is better)"
print(f"{'append-spawn':<20}{label:<44}{theirs:>12.1f}{ours:>14.2f}{theirs / ours:>8.0f}x")
for task in ("append-still-easy", "prune-still-easy", "append-spawn"):
    a = aup["tasks"][task]
    print(f"{task:<20}16-env vectorised env / one env, packed obs  {a['vec_env_16_ratio_to_single']:>34.0%}")
PY
