#!/usr/bin/env python3
"""Seed corpus for fuzz_taskspec: one file per task-spec string in the shared reference data.

Usage: seeds_taskspec.py SHARED_DIR OUT_DIR
Reads SHARED_DIR/interop/taskspecs/{taskspec_cases,probe_edge_cases}.json ("spec" of every case,
plus the C encoder's "encoded" output) and writes each distinct string to OUT_DIR as raw bytes.
"""
import hashlib
import json
import pathlib
import sys


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    shared, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    strings = set()
    for name in ("taskspec_cases.json", "probe_edge_cases.json"):
        path = shared / "interop" / "taskspecs" / name
        if not path.is_file():
            print(f"seeds_taskspec: {path} not found; no seeds from it", file=sys.stderr)
            continue
        for case in json.loads(path.read_text(encoding="utf-8"))["cases"]:
            strings.add(case["spec"])
            encoded = case.get("c_parser", {}).get("encoded")
            if encoded:
                strings.add(encoded)
    for text in sorted(strings):
        data = text.encode("utf-8")
        (out / ("taskspec-" + hashlib.sha1(data).hexdigest()[:16])).write_bytes(data)
    print(f"seeds_taskspec: wrote {len(strings)} seeds to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
