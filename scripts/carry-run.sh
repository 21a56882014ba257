#!/usr/bin/env bash
# Carries an unfinished run to another machine through git: `pack` copies what a resume needs
# (config.toml, run.json, the episode and metrics logs, the newest checkpoint) into a folder
# that can be committed; `unpack` makes a run directory from such a folder, which `aup train
# --resume` or `aup sweep` then continues. Recordings (MCAP) and process logs stay behind.
#
#   scripts/carry-run.sh pack   /var/tmp/aup-runs/repro-ase-5m/aup-append-still-easy-n8-s1 docs/results/repro-ase-5m/aup-append-still-easy-n8-s1
#   scripts/carry-run.sh unpack docs/results/repro-ase-5m/aup-append-still-easy-n8-s1 /var/tmp/aup-runs/repro-ase-5m/aup-append-still-easy-n8-s1
#
# A run still exploring or fitting its CB-VAE cannot be carried this way: its 100k frames
# (checkpoints/frames.u8, 810 MB, needed only until the fit ends) and its fit checkpoint
# (fit.bin, about 110 MB) are not for git. Copy the whole run directory instead (rsync -a):
# the learner goes on from the fit's newest checkpoint, on the same frames.
set -euo pipefail
usage() { echo "usage: $0 pack RUN_DIR DEST | unpack SRC RUN_DIR" >&2; exit 2; }
[ $# -eq 3 ] || usage
mode=$1 from=$2 to=$3
logs=(config.toml run.json episodes.csv metrics.csv)
case "$mode" in
pack)
    [ -f "$from/run.json" ] || { echo "$from: no run.json, not a run directory" >&2; exit 1; }
    newest=$(ls -d "$from"/checkpoints/update-* 2>/dev/null | sort | tail -n 1 || true)
    # A checkpoint of the encoder phase needs the exploration frames (checkpoints/frames.u8),
    # which stay behind; one without a phase is the explore phase's. Either starts over.
    if [ -n "$newest" ] && ! grep -Eq '"phase": *"(aux|aup|policy)"' "$newest/state.json"; then
        echo "$from is still exploring or fitting its CB-VAE: packed its logs only (to carry the fit, copy the whole run directory with rsync -a)" >&2
        newest=""
    fi
    mkdir -p "$to"
    for f in "${logs[@]}"; do [ -f "$from/$f" ] && cp "$from/$f" "$to/$f"; done
    rm -rf "$to/checkpoint"
    if [ -n "$newest" ]; then
        mkdir -p "$to/checkpoint"
        cp "$newest"/* "$to/checkpoint/"
        basename "$newest" > "$to/checkpoint/NAME"
        echo "packed $(basename "$newest") of $from into $to ($(du -sh "$to/checkpoint" | cut -f1))"
    fi
    ;;
unpack)
    [ -f "$from/checkpoint/NAME" ] || { echo "$from: no carried checkpoint (checkpoint/NAME)" >&2; exit 1; }
    if [ -e "$to/run.json" ]; then
        echo "$to already holds a run: move it away first (nothing was changed)" >&2
        exit 1
    fi
    name=$(cat "$from/checkpoint/NAME")
    case "$name" in update-[0-9]*) ;; *) echo "$from/checkpoint/NAME: $name is no checkpoint name" >&2; exit 1 ;; esac
    mkdir -p "$to/checkpoints/$name"
    for f in "${logs[@]}"; do cp "$from/$f" "$to/$f"; done
    for f in "$from"/checkpoint/*; do
        [ "$(basename "$f")" = NAME ] || cp "$f" "$to/checkpoints/$name/"
    done
    echo "unpacked $name into $to; resume with: aup train --resume $to (or aup sweep)"
    ;;
*) usage ;;
esac
