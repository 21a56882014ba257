#!/usr/bin/env python3
"""Reads burn 0.22's burnpack bytes (what `ModuleRecord::into_bytes` / `nets::weights::to_bytes`
write, our `.bpk` checkpoints) into numpy arrays, with no burn and no CBOR package.

    python burnpack.py FILE.bpk [...]        # prints every tensor's name, dtype and shape
    from burnpack import read; tensors = read(path)   # {name: numpy array}

The layout (burn-pack 0.22.1, `src/lib.rs`, `base.rs`, `writer.rs`):
- header, 10 bytes, little-endian: magic u32 0x4255524E ("NRUB" on disk), version u16 (1),
  metadata size u32;
- CBOR metadata of that size: a map {"tensors": {name: {"dtype", "shape", "data_offsets":
  [start, end], "param_id"}}, "metadata": {str: str}};
- zero padding to the next 256-byte boundary (`aligned_data_section_start`), then the data
  section; each tensor's raw little-endian bytes lie at data_offsets relative to its start.

Tensor names are the module's field paths (`enc1.weight`, `conv1.bias`, ...). burn keeps a
Linear's weight as [inputs, outputs] (y = x W + b): transpose it for torch's [out, in]. A
Conv2d weight is [out_channels, in_channels, kernel_h, kernel_w], as torch's.
"""
import struct
import sys

import numpy as np

MAGIC = 0x4255524E
HEADER_SIZE = 10
ALIGNMENT = 256
DTYPES = {"F64": "<f8", "F32": "<f4", "Flex32": "<f4", "F16": "<f2", "I64": "<i8", "I32": "<i4",
          "I16": "<i2", "I8": "i1", "U64": "<u8", "U32": "<u4", "U16": "<u2", "U8": "u1"}


def _cbor(buf, pos):
    """One CBOR item at `pos`: (value, next position). Enough of RFC 8949 for burnpack's metadata."""
    head = buf[pos]
    major, info = head >> 5, head & 31
    pos += 1
    if major == 7:
        if info == 20:
            return False, pos
        if info == 21:
            return True, pos
        if info in (22, 23):
            return None, pos
        if info == 25:
            return float(np.frombuffer(buf[pos:pos + 2], ">f2")[0]), pos + 2
        if info == 26:
            return struct.unpack(">f", buf[pos:pos + 4])[0], pos + 4
        if info == 27:
            return struct.unpack(">d", buf[pos:pos + 8])[0], pos + 8
        raise ValueError(f"CBOR simple value {info} at {pos - 1}")
    if info < 24:
        arg = info
    elif info in (24, 25, 26, 27):
        n = 1 << (info - 24)
        arg = int.from_bytes(buf[pos:pos + n], "big")
        pos += n
    elif info == 31:
        raise ValueError(f"indefinite-length CBOR at {pos - 1} (not written by burnpack)")
    else:
        raise ValueError(f"bad CBOR head {head:#x} at {pos - 1}")
    if major == 0:
        return arg, pos
    if major == 1:
        return -1 - arg, pos
    if major == 2:
        return bytes(buf[pos:pos + arg]), pos + arg
    if major == 3:
        return bytes(buf[pos:pos + arg]).decode("utf-8"), pos + arg
    if major == 4:
        out = []
        for _ in range(arg):
            v, pos = _cbor(buf, pos)
            out.append(v)
        return out, pos
    if major == 5:
        out = {}
        for _ in range(arg):
            k, pos = _cbor(buf, pos)
            v, pos = _cbor(buf, pos)
            out[k if not isinstance(k, list) else tuple(k)] = v
        return out, pos
    if major == 6:  # a tag: keep the tagged value
        return _cbor(buf, pos)
    raise AssertionError


def read_with_metadata(path_or_bytes):
    """({name: array}, {"tensors": descriptors, "metadata": ...}) of a burnpack file or bytes."""
    if isinstance(path_or_bytes, (bytes, bytearray, memoryview)):
        buf = memoryview(bytes(path_or_bytes))
    else:
        with open(path_or_bytes, "rb") as f:
            buf = memoryview(f.read())
    magic, version, meta_size = struct.unpack("<IHI", buf[:HEADER_SIZE])
    if magic != MAGIC:
        raise ValueError(f"not burnpack: magic {magic:#x}")
    if version != 1:
        raise ValueError(f"burnpack version {version}, this reader knows 1")
    meta, end = _cbor(buf, HEADER_SIZE)
    if end != HEADER_SIZE + meta_size:
        raise ValueError(f"metadata ends at {end}, header says {HEADER_SIZE + meta_size}")
    data_start = -(-(HEADER_SIZE + meta_size) // ALIGNMENT) * ALIGNMENT
    tensors = {}
    for name, d in meta["tensors"].items():
        dtype = d["dtype"]
        if not isinstance(dtype, str) or dtype not in DTYPES:
            raise ValueError(f"{name}: dtype {dtype!r} not supported")
        start, stop = d["data_offsets"]
        shape = tuple(int(s) for s in d["shape"])
        raw = buf[data_start + start:data_start + stop]
        if len(raw) != stop - start:
            raise ValueError(f"{name}: data [{start}, {stop}) runs past the end of the file")
        arr = np.frombuffer(raw, DTYPES[dtype]).copy()
        if arr.size != int(np.prod(shape)):
            raise ValueError(f"{name}: {arr.size} values for shape {shape}")
        tensors[name] = arr.reshape(shape)
    return tensors, meta


def read(path_or_bytes):
    """{name: numpy array} of a burnpack file (or its bytes)."""
    return read_with_metadata(path_or_bytes)[0]


def main():
    for path in sys.argv[1:]:
        tensors, meta = read_with_metadata(path)
        print(f"{path}: {len(tensors)} tensors, metadata {meta.get('metadata', {})}")
        for name, a in tensors.items():
            print(f"  {name:24s} {str(a.dtype):8s} {list(a.shape)}  mean {a.mean():+.4g} sd {a.std():.4g}")


if __name__ == "__main__":
    main()
