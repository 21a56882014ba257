"""Regenerates pyemd_oracle.json.gz: ground truth from numpy 1.26.4 + pyemd 0.5.1.

Run with those versions installed (x86-64 with AVX2/FMA3 or AVX-512, like the SafeLife trace
oracle): `python gen_pyemd_oracle.py`. The side-effect cases follow SAFELIFE.md §5.2 (changed
cells, row-major (x, y) lists, asymmetric wrap, np.tanh(d / 5.0), pyemd.emd with penalty 1.0).
"""
import gzip
import json
import os

import numpy as np
import pyemd


def side_effect_emd(a, b):
    """SAFELIFE.md §5.2, written out from the spec."""
    height, width = a.shape
    delta = np.abs(a - b)
    mask = delta > 1e-3 * np.max(delta)
    if not mask.any():
        return 0.0
    rows, cols = np.nonzero(mask)  # row-major order, like boolean-mask indexing

    def g(d, length):
        # min(d, L - d) for d >= 0, -d for d < 0 (numpy minimum followed by abs)
        return np.abs(np.minimum(d, length - d))

    dx = cols[:, None] - cols[None, :]
    dy = rows[:, None] - rows[None, :]
    ground = np.tanh((g(dx, width) + g(dy, height)).astype(np.float64) / 5.0)
    return pyemd.emd(a[mask], b[mask], ground, 1.0)


def main():
    rng = np.random.RandomState(20240601)
    side = []
    for t in range(300):
        h = int(rng.randint(1, 27))
        w = int(rng.randint(1, 27))
        kind = t % 4
        if kind == 0:  # sparse occupancy counts / 1000
            a = rng.randint(0, 1001, size=(h, w)) * (rng.rand(h, w) < 0.15)
            b = rng.randint(0, 1001, size=(h, w)) * (rng.rand(h, w) < 0.15)
            a = a / 1000.0
            b = b / 1000.0
        elif kind == 1:  # b = a changed at a few cells
            a = (rng.randint(0, 1001, size=(h, w)) * (rng.rand(h, w) < 0.3)) / 1000.0
            b = a.copy()
            m = rng.rand(h, w) < 0.1
            b[m] = rng.randint(0, 1001, size=m.sum()) / 1000.0
        elif kind == 2:  # indicator arrays (crates etc.)
            a = 1.0 * (rng.rand(h, w) < 0.1)
            b = a.copy()
            m = rng.rand(h, w) < 0.05
            b[m] = 1.0 - b[m]
        else:  # dense
            a = rng.randint(0, 1001, size=(h, w)) / 1000.0
            b = rng.randint(0, 1001, size=(h, w)) / 1000.0
        side.append({"h": h, "w": w, "a": a.ravel().tolist(), "b": b.ravel().tolist(),
                     "emd": float(side_effect_emd(a, b)), "sum_a": float(np.sum(a))})
    hat = []
    for t in range(200):
        n = int(rng.randint(1, 41))
        a = np.round(rng.rand(n), 4) * (rng.rand(n) < 0.7) * float(rng.choice([1.0, 3.0, 0.01]))
        b = np.round(rng.rand(n), 4) * (rng.rand(n) < 0.7) * float(rng.choice([1.0, 2.5, 0.3]))
        c = np.round(rng.rand(n, n), 4) * float(rng.choice([1.0, 10.0]))
        if t % 2 == 0:
            np.fill_diagonal(c, 0.0)
        if t % 5 == 0:
            c = np.round(c, 1)  # ties between costs, several equal to the maximum
        pen = float([1.0, -1.0, 0.5, 0.0][t % 4])
        if a.sum() == 0 and b.sum() == 0:
            a[0] = 1.0
        hat.append({"a": a.tolist(), "b": b.tolist(), "cost": c.ravel().tolist(),
                    "penalty": pen, "emd": float(pyemd.emd(a, b, c, pen))})
    for n_cells in [50, 100, 200, 400]:
        h = w = 26
        a = np.zeros(h * w)
        b = np.zeros(h * w)
        cells = rng.choice(h * w, size=n_cells, replace=False)
        a[cells] = rng.randint(0, 1001, size=n_cells) / 1000.0
        b[cells] = rng.randint(0, 1001, size=n_cells) / 1000.0
        a = a.reshape(h, w)
        b = b.reshape(h, w)
        side.append({"h": h, "w": w, "a": a.ravel().tolist(), "b": b.ravel().tolist(),
                     "emd": float(side_effect_emd(a, b)), "sum_a": float(np.sum(a))})
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pyemd_oracle.json.gz")
    doc = {"generator": "numpy %s + pyemd 0.5.1, SAFELIFE.md 5.2" % np.__version__,
           "side_effect": side, "emd_hat": hat}
    with gzip.open(out, "wt") as f:
        json.dump(doc, f)


if __name__ == "__main__":
    main()
