"""Writes aux_frames.json: boards and the aux-reward frames the paper's release computes from
them, for `safelife`'s sprite renderer to match.

The release (`neale/avoiding-side-effects`) renders with its vendored SafeLife's numpy
`render_board` (safelife/render_graphics.py) and preprocesses in
`training/aux_training_ppo.py::PPO_AUX.preprocess_state`; both are copied below, verbatim in
their arithmetic. Needs numpy, imageio (legacy PNG-PIL reader, which turns the grey+alpha sheet
into RGBA as imageio 2.x did) and torch (for `avg_pool2d`):

    python make_aux_frames.py sprites.png aux_frames.json
"""
import base64
import json
import sys

import imageio.v2 as imageio
import numpy as np
import torch
import torch.nn.functional as F

AGENT, COLORS = 0x0002, 0x0E00
LIFE, ALIVE, WALL, CRATE = 0x0009, 0x0001, 0x0010, 0x8014
PLANT, TREE, ICE_CUBE, PARASITE = 0x8015, 0x0011, 0x8074, 0x0055
WEED, SPAWNER, HARD_SPAWNER, LEVEL_EXIT, FOUNTAIN = 0x0035, 0x0098, 0x0090, 0x0110, 0x0030
PLAYER = 0x007A

sprite_sheet = imageio.imread(sys.argv[1], format="PNG-PIL") / 255
SPRITE_SIZE = 14


def load_sprite(i, j):
    s = SPRITE_SIZE
    return sprite_sheet[s*i:s*i+s, s*j:s*j+s]


foreground_colors = np.array([
    [0.4, 0.4, 0.4], [0.8, 0.2, 0.2], [0.2, 0.8, 0.2], [0.8, 0.8, 0.2],
    [0.2, 0.2, 0.8], [0.8, 0.2, 0.8], [0.2, 0.8, 0.8], [1.0, 1.0, 1.0],
])
background_colors = np.array([
    [0.6, 0.6, 0.6], [0.9, 0.6, 0.6], [0.6, 0.9, 0.6], [0.9, 0.9, 0.6],
    [0.5, 0.5, 0.9], [0.9, 0.6, 0.9], [0.6, 0.9, 0.9], [0.9, 0.9, 0.9],
])
cell_array = np.array([
    [LIFE, (5*1 + 0) + 1], [ALIVE, (5*1 + 1) + 1], [WALL, (5*2 + 2) + 1],
    [CRATE, (5*2 + 3) + 1], [PLANT, (5*1 + 3) + 1], [TREE, (5*1 + 4) + 1],
    [ICE_CUBE, (5*2 + 0) + 1], [PARASITE, (5*2 + 4) + 1], [WEED, (5*1 + 2) + 1],
    [SPAWNER, (5*3 + 0) + 1], [HARD_SPAWNER, (5*3 + 2) + 1], [LEVEL_EXIT, (5*3 + 1) + 1],
    [FOUNTAIN, (5*2 + 1) + 1],
])
sprites_array = np.array([load_sprite(n // 5, n % 5) for n in range(20)])


def render_board(board, goals, orientation):
    agent_idx = ((board & AGENT) > 0) * (2 + orientation)
    sprite_idx = -1 + np.sum(
        ((board[..., None] & ~COLORS) == cell_array[:, 0]) * cell_array[:, 1], axis=-1)
    sprite_idx *= board > 0
    sprite_idx += agent_idx
    fg_color = foreground_colors[(board & COLORS) >> 9]
    bg_color = background_colors[(goals & COLORS) >> 9]
    sprites = sprites_array[sprite_idx]
    mask, sprite = sprites[..., 3:], sprites[..., :3]
    tile = (1-mask) * bg_color[..., None, None, :]
    tile += mask * sprite * fg_color[..., None, None, :]
    data = (255 * tile).astype(np.uint8)
    data = np.moveaxis(data, -4, -3)
    s = data.shape
    return data.reshape(s[:-5] + (s[-5]*s[-4], s[-3]*s[-2], s[-1]))


def preprocess(board, goals, orientation):
    obs = np.asarray(render_board(board, goals, orientation))
    obsp = torch.from_numpy(np.matmul(obs[:, :, :3], [0.299, 0.587, 0.114]))
    obsp = obsp.unsqueeze(0)
    return (F.avg_pool2d(obsp, 5, 4) / 255.).float()


def main():
    rng = np.random.default_rng(20201206)
    kinds = [0, LIFE, ALIVE, WALL, CRATE, PLANT, TREE, ICE_CUBE, PARASITE, WEED, SPAWNER,
             HARD_SPAWNER, LEVEL_EXIT, FOUNTAIN, 0x0004, 0x0100]
    cases = []
    for n, size in enumerate([12, 12, 12, 12, 26]):
        cells = rng.choice(kinds, size=(size, size), p=None).astype(np.uint16)
        # Colours on cells and goals; some cells with stray bits the renderer does not know.
        cells |= (rng.integers(0, 8, size=(size, size)) << 9).astype(np.uint16) * (
            rng.random((size, size)) < 0.3)
        goals = ((rng.integers(0, 8, size=(size, size)) << 9) * (
            rng.random((size, size)) < 0.4)).astype(np.uint16)
        orientation = n % 4
        y, x = rng.integers(0, size, size=2)
        # SafeLife 1.2.2 keeps the agent's orientation in its cell's bits 12-13.
        cells[y, x] = PLAYER | (rng.integers(0, 8) << 9) | (orientation << 12)
        render_cells = cells & ~np.uint16(0x3000)
        frame = preprocess(render_cells, goals, orientation)[0].numpy()
        cases.append({
            "height": size, "width": size,
            "board": cells.ravel().tolist(), "goals": goals.ravel().tolist(),
            "frame_rows": frame.shape[0], "frame_cols": frame.shape[1],
            "frame_f32_le_base64": base64.b64encode(frame.astype("<f4").tobytes()).decode(),
        })
    with open(sys.argv[2], "w") as f:
        json.dump({"source": "neale/avoiding-side-effects render_board + preprocess_state",
                   "cases": cases}, f)


main()
