#!/usr/bin/env python3
"""The pb_ symbols libporebed exports are exactly capi/porebed.symbols, and nothing else leaks.

Usage: check_exported_symbols.py NM LIBRARY SYMBOLS_FILE
A symbol exported but not listed means the list (and the bindings' coverage) was forgotten; a
listed symbol that is not exported means a declaration lost PB_API or was removed, which breaks
the ABI within a version (docs/method.md#c-api, rule 7).
"""
import subprocess
import sys


def read_list(path):
    with open(path) as f:
        return {l.strip() for l in f if l.strip() and not l.lstrip().startswith("#")}


def main(nm, library, symbols_file):
    out = subprocess.run([nm, "-D", "--defined-only", library], check=True,
                         capture_output=True, text=True).stdout
    exported = set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 3 and parts[1] in "TtWwDdBbRrVv" and parts[1].isupper():
            exported.add(parts[2].split("@")[0])
    listed = read_list(symbols_file)
    pb_exported = {s for s in exported if s.startswith("pb_")}
    others = sorted(exported - pb_exported)
    ok = True
    if pb_exported - listed:
        print("exported but missing from", symbols_file, ":", *sorted(pb_exported - listed))
        ok = False
    if listed - pb_exported:
        print("listed but not exported by", library, ":", *sorted(listed - pb_exported))
        ok = False
    if others:
        print("non-pb_ symbols leak from the library:", *others[:20])
        ok = False
    with open(symbols_file) as f:
        lines = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    if lines != sorted(lines):
        print(symbols_file, "is not sorted")
        ok = False
    print(f"{len(pb_exported)} pb_ symbols exported, {len(listed)} listed:", "OK" if ok else "MISMATCH")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
