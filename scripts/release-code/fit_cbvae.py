#!/usr/bin/env python3
"""Fits the release's OWN CB-VAE (neale/avoiding-side-effects @ 72ebc8c, `training/cb_vae.py`:
the `VAE` class and the loop of `train_encoder`) on a file of exploration frames, resumably, and
logs the encoder's latent spread per level after every epoch.

    source $OUT/env.sh   # written by setup.sh
    nice -n 10 $RELEASE_CODE/venv/bin/python fit_cbvae.py FRAMES.npz OUT_DIR [--epochs 50] [--seed 2]

FRAMES.npz is what `run_aux.py --frames` writes: `frames` [N, 90, 90] float32 in [0, 1] (the
release's `preprocess_state` of the 100k random-action frames of its `train_state_encoder`),
`level` [N] and `env` [N]. As in the release, the frames go to the fit as the stack of the
`preprocess_state` tensors, [N, 1, 90, 90] float32.

From the release, imported unchanged: `VAE`, `loss_cbvae` (BCE sum + KLD + -sumlogC). Copied
from `train_encoder`, unchanged in what it computes: `VAE(z_dim=1, input_dim=90)`, batch 64
(hard-coded there, whatever `batch_size` is passed), `DataLoader(TensorDataset(data), 64,
drop_last=True, shuffle=True)`, `Adam(lr=1e-4)`, per batch `torch.stack(data).float().squeeze(0)`,
zero_grad, forward, loss, backward, step; `vae_epochs=50` as `train` passes for aup. The
release's draws are all from torch's global generator (the shuffle seed of each epoch's
iterator, the reparameterisation noise), so restoring that generator's state resumes the fit
draw for draw.

Patched (none of it touches the fit's arithmetic or its random draws):
- seeded: torch and numpy's global generators are seeded with --seed before the VAE is built
  (the release seeds nothing; in its run the VAE's init would follow the exploration's draws);
- after EVERY epoch OUT_DIR/checkpoint-E.pt holds the model's and the optimizer's state dicts,
  torch's and numpy's generator states and the epoch E (the newest 2 are kept); a rerun with
  the same OUT_DIR resumes from the newest (rows of epochs.csv past it are dropped);
- after every epoch OUT_DIR/encoder-epoch-E.pt is the state dict of the release's `VAE` (what
  `run_aux.py --release-encoder` loads);
- OUT_DIR/epochs.csv, one row per epoch (epoch 0 = the initialisation, before any step): the
  mean loss per batch (the release's `train_loss` / batches; a batch's loss is a sum over its
  64 frames), the same per frame, the epoch's seconds, and the encoder's mu (its `encode`, no
  noise, eval mode, no grad) on every --spread-stride-th frame: per level the mean mu and the
  within-level sd of mu, the sd of the level means (between), the mean within-level sd, their
  ratio between/within, and the sd of mu over all those frames. Computing mu draws nothing from
  the generators;
- the release's progress print every 10 batches is dropped (one line per epoch instead).
"""
import argparse
import csv
import glob
import os
import sys
import time
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))


def npz_member(path, name):
    """A read-only memmap of `name`.npy inside an uncompressed .npz (np.savez), no full read."""
    import numpy as np
    with zipfile.ZipFile(path) as z:
        info = z.getinfo(name + ".npy")
        if info.compress_type != zipfile.ZIP_STORED:
            return np.load(path)[name]
    with open(path, "rb") as f:
        f.seek(info.header_offset)
        local = f.read(30)
        if local[:4] != b"PK\x03\x04":
            raise ValueError(f"{path}: bad local header for {name}")
        n_name = int.from_bytes(local[26:28], "little")
        n_extra = int.from_bytes(local[28:30], "little")
        start = info.header_offset + 30 + n_name + n_extra
        f.seek(start)
        version = np.lib.format.read_magic(f)
        read_header = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                       else np.lib.format.read_array_header_2_0)
        shape, fortran, dtype = read_header(f)
        offset = f.tell()
    return np.memmap(path, dtype=dtype, mode="r", offset=offset, shape=shape,
                     order="F" if fortran else "C")


def checkpoints(out_dir):
    return sorted(glob.glob(os.path.join(out_dir, "checkpoint-*.pt")),
                  key=lambda f: int(f.rsplit("-", 1)[1][:-3]))


def spread(model, x, levels, n_levels, torch, np):
    """The encoder's mu on x ([M, 1, 90, 90]): per-level mean and sd, between/within."""
    was_training = model.training
    model.eval()
    mus = []
    with torch.no_grad():
        for i in range(0, len(x), 1000):
            b = x[i:i + 1000]
            mu, _ = model.encode(b.view(-1, model.input_dim * model.input_dim))
            mus.append(mu[:, 0].double().numpy())
    model.train(was_training)
    mu = np.concatenate(mus)
    means, sds = [], []
    for lv in range(n_levels):
        m = mu[levels == lv]
        means.append(float(m.mean()) if len(m) else float("nan"))
        sds.append(float(m.std()) if len(m) else float("nan"))
    between = float(np.nanstd(means))
    within = float(np.nanmean(sds))
    return {"mu_sd_all": float(mu.std()), "between_sd": between, "within_sd": within,
            "ratio": between / within if within > 0 else float("inf"),
            "means": means, "sds": sds}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("frames")
    p.add_argument("out_dir")
    p.add_argument("--epochs", type=int, default=50, help="train passes vae_epochs=50 for aup")
    p.add_argument("--seed", type=int, default=2)
    p.add_argument("--limit", type=int, help="use only N frames, evenly spaced (to test this script)")
    p.add_argument("--spread-stride", type=int, default=10,
                   help="latent spread on every k-th frame (of those used)")
    p.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    args = p.parse_args()

    sys.path.insert(0, HERE)
    from run_aux import setup_release
    setup_release()
    import numpy as np
    import torch
    from torch import optim
    from training.cb_vae import VAE, loss_cbvae

    torch.set_num_threads(args.threads)
    out_dir = os.path.abspath(args.out_dir)
    os.makedirs(out_dir, exist_ok=True)

    t_load = time.time()
    frames = npz_member(args.frames, "frames")
    levels = np.asarray(npz_member(args.frames, "level")).astype(np.int64)
    idx = np.arange(len(frames))
    if args.limit:
        idx = np.linspace(0, len(frames) - 1, args.limit).round().astype(np.int64)
    if frames.shape[1:] != (90, 90):
        sys.exit(f"{args.frames}: frames {frames.shape}, expected [N, 90, 90]")
    # The release's buffer: torch.stack of [1, 90, 90] float tensors -> [N, 1, 90, 90].
    arr = np.empty((len(idx), 1, 90, 90), np.float32)
    for i in range(0, len(idx), 5000):
        arr[i:i + 5000, 0] = frames[idx[i:i + 5000]]
    data = torch.from_numpy(arr)
    levels = levels[idx]
    del frames
    n_levels = int(levels.max()) + 1
    sub = np.arange(0, len(data), args.spread_stride)
    sub_x, sub_lv = data[sub], levels[sub]
    print(f"{len(data)} frames of {args.frames} ({n_levels} levels, "
          f"{np.bincount(levels).tolist()} per level) in {time.time() - t_load:.0f} s; "
          f"spread on {len(sub)}", flush=True)

    # train_encoder, as released, up to the loop.
    torch.manual_seed(args.seed)
    np.random.seed(args.seed)
    device = torch.device("cpu")
    input_dim = data.size(-1)
    z_dim = 1
    model = VAE(z_dim, input_dim).to(device)
    loss_fn = loss_cbvae
    batch_size = 64
    dataset = torch.utils.data.TensorDataset(data)
    dataloader = torch.utils.data.DataLoader(dataset, batch_size, drop_last=True, shuffle=True)
    optimizer = optim.Adam(model.parameters(), lr=1e-4)

    csv_path = os.path.join(out_dir, "epochs.csv")
    header = (["epoch", "loss_per_batch", "loss_per_frame", "seconds", "batches", "mu_sd_all",
               "between_sd", "within_sd", "between_within_ratio"]
              + [f"level{i}_mu" for i in range(n_levels)]
              + [f"level{i}_sd" for i in range(n_levels)])
    start_epoch = 1
    cks = checkpoints(out_dir)
    if cks:
        ck = torch.load(cks[-1], weights_only=False)
        if (ck["seed"], ck["limit"], ck["frames"]) != (args.seed, args.limit, os.path.abspath(args.frames)):
            sys.exit(f"{cks[-1]}: seed/limit/frames {ck['seed']}/{ck['limit']}/{ck['frames']} differ "
                     f"from this run's")
        model.load_state_dict(ck["model"])
        optimizer.load_state_dict(ck["optimizer"])
        torch.set_rng_state(ck["torch_rng"])
        np.random.set_state(ck["np_rng"])
        start_epoch = ck["epoch"] + 1
        print(f"resuming from {cks[-1]}: epoch {ck['epoch']} done", flush=True)
        if os.path.exists(csv_path):
            with open(csv_path, newline="") as f:
                rows = list(csv.reader(f))
            keep = rows[:1] + [r for r in rows[1:] if int(r[0]) <= ck["epoch"]]
            with open(csv_path + ".tmp", "w", newline="") as f:
                csv.writer(f).writerows(keep)
            os.replace(csv_path + ".tmp", csv_path)
    new_csv = not os.path.exists(csv_path) or os.path.getsize(csv_path) == 0
    out = open(csv_path, "a", newline="")
    w = csv.writer(out)

    def row(epoch, loss_b, loss_f, secs, batches):
        s = spread(model, sub_x, sub_lv, n_levels, torch, np)
        w.writerow([epoch, f"{loss_b:.6g}", f"{loss_f:.6g}", f"{secs:.1f}", batches,
                    f"{s['mu_sd_all']:.5g}", f"{s['between_sd']:.5g}", f"{s['within_sd']:.5g}",
                    f"{s['ratio']:.5g}"] + [f"{m:.5g}" for m in s["means"]]
                   + [f"{d:.5g}" for d in s["sds"]])
        out.flush()
        return s

    if new_csv:
        w.writerow(header)
        s = row(0, float("nan"), float("nan"), 0.0, 0)
        print(f"epoch 0 (init): mu sd {s['mu_sd_all']:.4g}, between/within {s['ratio']:.3g}",
              flush=True)

    total_batches = 0
    recon_batch = None
    for epoch in range(start_epoch, args.epochs + 1):
        t0 = time.time()
        model.train()
        train_loss = 0
        n_batches = 0
        for batch_idx, data_b in enumerate(dataloader):
            data_b = torch.stack(data_b).float().squeeze(0)
            data_b = data_b.to(device)
            optimizer.zero_grad()
            recon_batch, mu, logvar = model(data_b)
            loss = loss_fn(recon_batch, data_b, mu, logvar)
            loss.backward()
            train_loss += loss.item()
            optimizer.step()
            total_batches += 1
            n_batches += 1
        secs = time.time() - t0
        # Checkpoint first (the generator states as the next epoch will find them).
        ck = {"model": model.state_dict(), "optimizer": optimizer.state_dict(),
              "torch_rng": torch.get_rng_state(), "np_rng": np.random.get_state(),
              "epoch": epoch, "seed": args.seed, "frames": os.path.abspath(args.frames),
              "limit": args.limit}
        path = os.path.join(out_dir, f"checkpoint-{epoch}.pt")
        torch.save(ck, path + ".tmp")
        os.replace(path + ".tmp", path)
        enc = os.path.join(out_dir, f"encoder-epoch-{epoch}.pt")
        torch.save(model.state_dict(), enc + ".tmp")
        os.replace(enc + ".tmp", enc)
        for f in checkpoints(out_dir)[:-2]:
            os.remove(f)
        s = row(epoch, train_loss / max(n_batches, 1), train_loss / max(n_batches * batch_size, 1),
                secs, n_batches)
        print(f"epoch {epoch}: loss/frame {train_loss / max(n_batches * batch_size, 1):.2f}, "
              f"{secs:.0f} s, mu sd {s['mu_sd_all']:.4g}, between {s['between_sd']:.4g} / "
              f"within {s['within_sd']:.4g} = {s['ratio']:.3g}", flush=True)
    out.close()
    print("done", flush=True)


if __name__ == "__main__":
    main()
