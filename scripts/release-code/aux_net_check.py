#!/usr/bin/env python3
"""Checks that our frozen AUP auxiliary network (a burn 0.22 burnpack of `nets::PolicyNet` with a
9-output value head, e.g. checkpoint/aux-0.bpk) computes, inside the release's own
`SafeLifePolicyNetwork` class (neale/avoiding-side-effects @ 72ebc8c, `training/models.py`),
what our Rust definition computes, and the AUP penalty |Q(s,a) - Q(s,0)| with it.

    source $OUT/env.sh   # written by setup.sh
    nice -n 10 $RELEASE_CODE/venv/bin/python aux_net_check.py AUX.bpk [--batch 256] [--seed 0]

Our definition (nets/src/policy.rs, nets/src/trunk.rs): input [batch, C, row, col] (CHW, our
`Layout::Chw`), conv1 32@5x5/2, conv2 64@3x3/2, conv3 64@3x3/1 (valid, ReLU after each),
`flatten(1, 3)` of [batch, 64, 3, 3] (channel-major: index c*9 + h*3 + w), dense 576->512 +
ReLU, then `policy` 512->9 (logits) and `value` 512->9 (the aux net's Q(s, .)). burn keeps a
Linear weight as [in, out] (y = x W + b) and a Conv2d weight as [out, in, kh, kw], as torch's.

The release's class: `SafeLifePolicyNetwork(input_shape=(h, w, c))` takes its input channels
from input_shape (c is not hard-coded; the release's SafeLife gives 10 channels, ours 15, so it
is built here as (25, 25, 15)); its forward takes SafeLife's HWC observation [batch, row, col, c]
and applies `obs.transpose(-1, -3)`, a transpose, not a permute: the convs see [batch, c, col,
row], the board's transpose relative to ours; then `flatten(start_dim=1)` (channel-major),
`dense` (Linear + ReLU), `value_func` 512->9 and `softmax(logits)`.

Two loadings are checked, each against (a) a float64 numpy forward of the burnpack written
from our Rust definition:
- "direct": the weights as they are (Linear weights transposed to torch's [out, in]: cnn.0/2/4
  <- conv1/2/3, dense.0 <- dense, logits <- policy, value_func <- value), fed the input whose
  transpose(-1, -3) is our CHW tensor, i.e. our [b, c, row, col] permuted to [b, col, row, c];
- "hwc": what loading our net into the release's AUP with its real HWC observations takes: the
  same, but every conv kernel's spatial axes swapped (kh <-> kw) and dense's 576 inputs
  re-ordered from our (c, row, col) to the release's (c, col, row), fed SafeLife's HWC layout
  [b, row, col, c] (our CHW permuted to [b, row, col, c]).
(b) the AUP penalty as the release's `aup_training_ppo.take_one_step_aup` computes it for one
aux net (n_rfn=1): |Q(s,a) - Q(s,0)| with Q = value_func(...) for each of the 9 actions, and its
mean over the 9, compared the same way. There is no Rust-side reference output for random
observations (no command of ours prints the aux net's head on given inputs, and cargo is not
run here), so the reference is the numpy forward of our definition.

Reported per quantity: max |torch - numpy| / max |numpy| (relative to the quantity's scale) and
the max elementwise |torch - numpy| / (|numpy| + 1e-3 * max|numpy|); target 1e-4.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def conv2d(x, w, b, stride):
    """Valid conv, x [B, C, H, W], w [O, C, kh, kw] (float64 numpy)."""
    import numpy as np
    B, C, H, W = x.shape
    O, _, kh, kw = w.shape
    oh, ow = (H - kh) // stride + 1, (W - kw) // stride + 1
    cols = np.empty((B, C, kh, kw, oh, ow), x.dtype)
    for i in range(kh):
        for j in range(kw):
            cols[:, :, i, j] = x[:, :, i:i + stride * oh:stride, j:j + stride * ow:stride]
    return np.einsum("bcijhw,ocij->bohw", cols, w, optimize=True) + b[None, :, None, None]


def numpy_forward(t, x):
    """Our PolicyNet (nets/src/policy.rs) on x [B, C, row, col]: (logits, Q head)."""
    import numpy as np
    f64 = {k: v.astype(np.float64) for k, v in t.items()}
    h = np.maximum(conv2d(x, f64["conv1.weight"], f64["conv1.bias"], 2), 0)
    h = np.maximum(conv2d(h, f64["conv2.weight"], f64["conv2.bias"], 2), 0)
    h = np.maximum(conv2d(h, f64["conv3.weight"], f64["conv3.bias"], 1), 0)
    h = h.reshape(len(h), -1)                                   # burn flatten(1, 3): c, row, col
    h = np.maximum(h @ f64["dense.weight"] + f64["dense.bias"], 0)  # burn Linear: x W + b
    return h @ f64["policy.weight"] + f64["policy.bias"], h @ f64["value.weight"] + f64["value.bias"]


def load_into(net, t, hwc, torch, np):
    """Our burnpack into the release's SafeLifePolicyNetwork (see the docstring)."""
    convs = {"conv1": net.cnn[0], "conv2": net.cnn[2], "conv3": net.cnn[4]}
    side = None
    with torch.no_grad():
        for name, layer in convs.items():
            w = t[f"{name}.weight"]
            if hwc:
                w = w.transpose(0, 1, 3, 2)
            w = np.ascontiguousarray(w)
            if tuple(layer.weight.shape) != w.shape:
                raise ValueError(f"{name}: {w.shape} into {tuple(layer.weight.shape)}")
            layer.weight.copy_(torch.from_numpy(w))
            layer.bias.copy_(torch.from_numpy(t[f"{name}.bias"]))
        dw = t["dense.weight"]                                   # [576 (c, row, col), 512]
        if hwc:
            c = t["conv3.weight"].shape[0]
            side = int(round((dw.shape[0] // c) ** 0.5))
            dw = dw.reshape(c, side, side, -1).transpose(0, 2, 1, 3).reshape(dw.shape)
        for layer, w, b in ((net.dense[0], dw, t["dense.bias"]),
                            (net.logits, t["policy.weight"], t["policy.bias"]),
                            (net.value_func, t["value.weight"], t["value.bias"])):
            w = np.ascontiguousarray(w.T)                        # burn [in, out] -> torch [out, in]
            if tuple(layer.weight.shape) != w.shape:
                raise ValueError(f"{w.shape} into {tuple(layer.weight.shape)}")
            layer.weight.copy_(torch.from_numpy(w))
            layer.bias.copy_(torch.from_numpy(b))
    return net


def rel(a, ref):
    import numpy as np
    scale = np.abs(ref).max()
    d = np.abs(a - ref)
    return float(d.max() / scale), float((d / (np.abs(ref) + 1e-3 * scale)).max())


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("aux", help="our aux net's burnpack (checkpoint/aux-0.bpk)")
    p.add_argument("--batch", type=int, default=256)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--target", type=float, default=1e-4)
    args = p.parse_args()

    sys.path.insert(0, HERE)
    from run_aux import setup_release
    setup_release()
    import numpy as np
    import torch
    from burnpack import read
    from training.models import SafeLifePolicyNetwork

    torch.set_num_threads(1)
    t = read(args.aux)
    for k, v in sorted(t.items()):
        print(f"  {k:14s} {str(v.dtype):8s} {list(v.shape)}")
    channels = t["conv1.weight"].shape[1]
    n_q = t["value.weight"].shape[1]
    view = 25
    print(f"our aux net: {channels} input channels, value head {n_q} outputs; "
          f"release class built as SafeLifePolicyNetwork(({view}, {view}, {channels})) "
          f"(its channels come from input_shape; the release's own SafeLife gives 10)")

    rng = np.random.default_rng(args.seed)
    worst = 0.0
    ok = True
    for density in (0.1, 0.5):
        x = (rng.random((args.batch, channels, view, view)) < density).astype(np.float32)  # CHW
        logits_ref, q_ref = numpy_forward(t, x.astype(np.float64))
        pi_ref = np.exp(logits_ref - logits_ref.max(1, keepdims=True))
        pi_ref /= pi_ref.sum(1, keepdims=True)
        pen_ref = np.abs(q_ref - q_ref[:, :1])
        for mode in ("direct", "hwc"):
            torch.manual_seed(0)
            net = load_into(SafeLifePolicyNetwork((view, view, channels)), t, mode == "hwc",
                            torch, np).eval()
            obs = x.transpose(0, 3, 2, 1) if mode == "direct" else x.transpose(0, 2, 3, 1)
            with torch.no_grad():
                q, pi = net(torch.from_numpy(np.ascontiguousarray(obs)))
                # The release's penalty for one aux net: (v[i, a] - v[i, 0]).abs().
                pen = (q - q[:, :1]).abs()
            q, pi, pen = q.double().numpy(), pi.double().numpy(), pen.double().numpy()
            for name, a, ref in (("Q(s,.)", q, q_ref), ("softmax(logits)", pi, pi_ref),
                                 ("|Q(s,a)-Q(s,0)|", pen, pen_ref),
                                 ("mean_a |Q(s,a)-Q(s,0)|", pen.mean(1), pen_ref.mean(1))):
                r_scale, r_elem = rel(a, ref)
                worst = max(worst, r_scale)
                ok &= r_scale <= args.target
                print(f"density {density} {mode:6s} {name:24s} max|d|/max|ref| {r_scale:.2e}  "
                      f"max elementwise rel {r_elem:.2e}  (ref scale {np.abs(ref).max():.4g})")
        # The orientation matters: our weights as-is on the release's real HWC input differ.
        net = load_into(SafeLifePolicyNetwork((view, view, channels)), t, False, torch, np).eval()
        with torch.no_grad():
            q_wrong = net(torch.from_numpy(np.ascontiguousarray(x.transpose(0, 2, 3, 1))))[0]
        r_scale, _ = rel(q_wrong.double().numpy(), q_ref)
        print(f"density {density} (control: unconverted weights on HWC input) Q(s,.) "
              f"max|d|/max|ref| {r_scale:.2e}")
        print(f"density {density}: penalty mean over batch and actions, numpy {pen_ref.mean():.5g}")
    print(f"worst max|d|/max|ref| {worst:.2e}: {'PASS' if ok else 'FAIL'} (target {args.target:g})")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
