#!/usr/bin/env bash
# The Python package's tests: builds python/'s abi3 wheel with maturin, installs it with
# Gymnasium and pytest in a virtualenv, and runs python/tests (Gymnasium's check_env, every
# golden trace through the Python API, the vectorised env against single envs). Also
# formats and lints the package's Rust code, which is a Cargo workspace of its own.
#
#   scripts/test-python.sh                  # venv in /var/tmp/aup-py-venv (AUP_PY_VENV)
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${AUP_PY_VENV:-/var/tmp/aup-py-venv}"
target="${CARGO_TARGET_DIR:-/var/tmp/aup-target}-python"
if [[ ! -x "$venv/bin/python" ]] || ! "$venv/bin/python" -c "import maturin, gymnasium, pytest, numpy" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "maturin==1.16.0" "gymnasium==1.4.0" "numpy>=1.21" "pytest>=7"
fi
export PYO3_PYTHON="$venv/bin/python" CARGO_TARGET_DIR="$target"
cargo fmt --manifest-path python/Cargo.toml -- --check
cargo clippy --manifest-path python/Cargo.toml --all-targets -- -D warnings
wheels="$target/wheels"
rm -rf "$wheels"
"$venv/bin/maturin" build --release --manifest-path python/Cargo.toml --out "$wheels" --quiet
"$venv/bin/pip" install --quiet --force-reinstall --no-deps "$wheels"/safelife_rs-*.whl
# Run from outside the source tree so that the installed wheel is what is imported.
(cd /tmp && "$venv/bin/python" -m pytest "$OLDPWD/python/tests" -q)
