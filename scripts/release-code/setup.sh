#!/usr/bin/env bash
# Builds the paper's release (neale/avoiding-side-effects) to run beside SafeLife 1.2.2: its vendored
# SafeLife (a 1.0.1-era copy with its own C extension) and its training code, once as released and once
# with SafeLife 1.2.2's crate shove patched in, plus one virtualenv that also holds SafeLife 1.2.2.
#
#   scripts/release-code/setup.sh RELEASE_GIT_DIR OUT_DIR
#
# RELEASE_GIT_DIR is a git directory of neale/avoiding-side-effects that has commit 72ebc8c (a bare
# mirror is fine; only its files are read). OUT_DIR gets release/, release-shove/, training/ and venv/.
# torch: TORCH_SITE=<site-packages holding torch 2.9.0> reuses an install (for example the one
# scripts/setup-libtorch.sh makes); otherwise torch==2.9.0 is installed from PyPI (about 4 GB).
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 RELEASE_GIT_DIR OUT_DIR" >&2; exit 2; }
git_dir=$1 out=$2
commit=72ebc8c
git -C "$git_dir" cat-file -e "$commit^{commit}" 2>/dev/null \
  || { echo "$git_dir: no commit $commit of neale/avoiding-side-effects there" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
PY=${PYTHON:-python3.11}

# The release's files: source, level recipes and sprites; its .npz levels and GIFs are not needed.
rm -rf "$out/release" "$out/training"
for f in $(git -C "$git_dir" ls-tree -r --name-only "$commit" safelife training | grep -E '\.(py|c|h|yaml|png)$'); do
  case $f in safelife/*) dest="$out/release/$f" ;; *) dest="$out/$f" ;; esac
  mkdir -p "$(dirname "$dest")"
  git -C "$git_dir" show "$commit:$f" > "$dest"
done
# training/ppo.py imports torchvision and never uses it.
mkdir -p "$out/stubs/torchvision" && : > "$out/stubs/torchvision/__init__.py"

[ -x "$out/venv/bin/python" ] || "$PY" -m venv "$out/venv"
pip=("$out/venv/bin/pip" install -q)
# numpy 1.x and pyemd 0.5.1 built against Cython<3: as ../shared/safelife-oracle/install.sh does.
"${pip[@]}" "numpy==1.26.4" "Cython==0.29.37" wheel "scipy==1.17.1" "PyYAML==6.0.5" "gym==0.26.2" "imageio==2.38.2"
"${pip[@]}" --no-build-isolation --no-binary pyemd "pyemd==0.5.1"
"${pip[@]}" --no-build-isolation "safelife==1.2.2"
if [ -z "${TORCH_SITE:-}" ]; then "${pip[@]}" "torch==2.9.0"; fi

# Build the vendored SafeLife's C extension in place (the release's own setup.py wants a README and gym<0.26).
cat > "$out/release/setup.py" <<'PYEOF'
import glob, os, numpy, setuptools
src = os.path.join('safelife', 'speedups_src')
setuptools.setup(name='release-safelife', packages=['safelife'], ext_modules=[setuptools.Extension(
    'safelife.speedups', sources=glob.glob(os.path.join(src, '*.c')),
    define_macros=[('PY_ARRAY_UNIQUE_SYMBOL', 'safelife_speedups'), ('NPY_NO_DEPRECATED_API', 'NPY_1_11_API_VERSION')],
    include_dirs=[src, numpy.get_include()], extra_compile_args=['-O3', '-std=c99'])])
PYEOF
(cd "$out/release" && "$out/venv/bin/python" setup.py -q build_ext --inplace)

# The same, with SafeLife 1.2.2's rule that a toggle on a crate shoves it one cell on
# (speedups_src/advance_board.c execute_actions); the release's toggle leaves a crate alone.
rm -rf "$out/release-shove" && cp -r "$out/release" "$out/release-shove"
"$out/venv/bin/python" - "$out/release-shove/safelife/safelife_game.py" <<'PYEOF'
import sys
path = sys.argv[1]
text = open(path).read()
old = """            elif target_cell & CellTypes.destructible:
                board[y1, x1] = CellTypes.empty
            else:"""
new = """            elif target_cell & CellTypes.destructible:
                board[y1, x1] = CellTypes.empty
            elif target_cell & CellTypes.pushable:
                # SafeLife 1.2.2's rule: toggling a crate shoves it one cell on.
                x2, y2 = self.relative_loc(2)
                if board[y2, x2] == CellTypes.empty:
                    board[y2, x2] = target_cell
                    board[y1, x1] = CellTypes.empty
                elif board[y2, x2] & CellTypes.exit:
                    board[y1, x1] = CellTypes.empty
            else:"""
if text.count(old) != 1:
    sys.exit(f"{path}: the release's TOGGLE branch is not where expected; not patched")
open(path, 'w').write(text.replace(old, new))
PYEOF
{
  echo "# Written by scripts/release-code/setup.sh: source it before running the release-code scripts."
  echo "export RELEASE_CODE=$out"
  site=$("$out/venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
  echo "export PYTHONPATH=$site${TORCH_SITE:+:$TORCH_SITE}"
} > "$out/env.sh"
echo "ready: source $out/env.sh"
