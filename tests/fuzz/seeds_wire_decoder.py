#!/usr/bin/env python3
"""Writes a seed corpus for fuzz_wire_decoder from the reference wire transcripts.

Usage: seeds_wire_decoder.py SHARED_DIR OUT_DIR
  reads SHARED_DIR/interop/traces (the calling convention of tools/setup/fuzz.sh).

One file per distinct frame and one per connection direction (all its frames concatenated, plus
the header of an INCOMPLETE frame when a peer died mid-frame). Each file starts with the fuzzer's
control byte (see fuzz_wire_decoder.cc), then the bytes exactly as they were on the wire.
Files are named by content hash, so identical frames are written once.
"""
import hashlib
import pathlib
import re
import struct
import sys

FRAME_CONTROL = 0x07   # feed in chunks of up to 128 bytes
STREAM_CONTROL = 0x02  # feed in chunks of up to 4 bytes: many split points inside each frame
INCOMPLETE = re.compile(r"INCOMPLETE frame: header code=(-?\d+) len=(\d+) but only (\d+) payload bytes captured")


def frames_by_direction(path):
    """{direction: [frame bytes, ...]} and {direction: partial-frame bytes} for one transcript."""
    frames, partial = {}, {}
    for line in path.read_text().splitlines():
        if not line or line.startswith("# "):
            continue
        fields = line.split("\t")
        if fields[0] == "#":
            match = INCOMPLETE.match(fields[4]) if len(fields) > 4 else None
            if match:
                code, length, captured = (int(g) for g in match.groups())
                partial[fields[2]] = struct.pack(">iI", code, length) + bytes(captured)
            continue
        direction, code, payload_hex = fields[2], int(fields[4]), fields[7]
        payload = bytes.fromhex(payload_hex)
        if len(payload) != int(fields[6]):
            raise ValueError(f"{path}: payload_hex does not match payload_len: {line[:80]}")
        frames.setdefault(direction, []).append(struct.pack(">iI", code, len(payload)) + payload)
    return frames, partial


def write_seed(out_dir, control, data):
    content = bytes([control]) + data
    name = hashlib.sha1(content).hexdigest()
    target = out_dir / name
    if target.exists():
        return 0
    target.write_bytes(content)
    return 1


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    traces = pathlib.Path(argv[1]) / "interop/traces"
    out_dir = pathlib.Path(argv[2])
    if not traces.is_dir():
        print(f"seeds_wire_decoder.py: no traces at {traces}", file=sys.stderr)
        return 1
    out_dir.mkdir(parents=True, exist_ok=True)
    written = transcripts = 0
    for path in sorted(traces.glob("*.conn*-*.txt")):
        transcripts += 1
        frames, partial = frames_by_direction(path)
        for direction in sorted(set(frames) | set(partial)):
            direction_frames = frames.get(direction, [])
            for frame in direction_frames:
                written += write_seed(out_dir, FRAME_CONTROL, frame)
            written += write_seed(out_dir, STREAM_CONTROL, b"".join(direction_frames) + partial.get(direction, b""))
    print(f"seeds_wire_decoder.py: {written} seed files from {transcripts} transcripts in {out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
