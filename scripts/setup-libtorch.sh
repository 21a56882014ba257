#!/usr/bin/env bash
# Installs what burn's libtorch device links against: PyPI's PyTorch 2.9.0 (the exact version
# torch-sys 0.22 expects) in a virtualenv, and writes `scripts/libtorch.env` with the variables
# a build and a run need. About 4 GB (the wheel brings CUDA libraries), a few minutes.
#
#   scripts/setup-libtorch.sh                 # venv in .venv-libtorch
#   source scripts/libtorch.env
#   cargo build --release --features libtorch
#   target/release/aup train --device libtorch ...
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=${AUP_LIBTORCH_VENV:-$PWD/.venv-libtorch}
PY=${PYTHON:-python3}
[ -x "$VENV/bin/python" ] || "$PY" -m venv "$VENV"
"$VENV/bin/pip" install --quiet --upgrade pip
"$VENV/bin/pip" install "torch==2.9.0"
TORCH_LIB=$("$VENV/bin/python" -c 'import os, torch; print(os.path.join(os.path.dirname(torch.__file__), "lib"))')
cat > scripts/libtorch.env <<ENV
# Written by scripts/setup-libtorch.sh: source it before building or running with libtorch.
export LIBTORCH_USE_PYTORCH=1
export PATH="$VENV/bin:\$PATH"
export LD_LIBRARY_PATH="$TORCH_LIB\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}"
ENV
"$VENV/bin/python" -c 'import torch; print("torch", torch.__version__, "ready; now: source scripts/libtorch.env")'
