#!/usr/bin/env python3
"""The current C API is a superset of a previous release's, within one ABI version (issue 8).

Usage: check_header_compat.py OLD_HEADER NEW_HEADER OLD_SYMBOLS NEW_SYMBOLS

Checks, and prints what it compared:
- every symbol the old library exported is still in the symbol list (the list only grows);
- every function declared by the old header is declared by the new one with the same prototype
  (return type, parameter types and order; parameter names and whitespace may differ);
- every enumerator and #define constant of the old header keeps its value (they are ABI:
  capi/lists/*.txt says "never renumber, only append"), and every old typedef (handles,
  callbacks) is still there with the same definition;
- PB_ABI_VERSION is unchanged (a change means a new soname, and this check no longer applies).
"""
import re
import sys


def read_symbols(path):
    with open(path) as f:
        return {l.strip() for l in f if l.strip() and not l.lstrip().startswith("#")}


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def normalise_type(param):
    """'const double* x' -> 'const double*'; 'int32_t n' -> 'int32_t'; 'void' -> 'void'."""
    param = " ".join(param.replace("*", " * ").split())
    words = param.split(" ")
    if len(words) > 1 and re.fullmatch(r"[A-Za-z_]\w*", words[-1]) and words[-1] not in (
            "void", "int", "double", "char", "float", "long", "short", "unsigned", "signed") \
            and not words[-1].endswith("_t") and words[-1] != "*":
        words = words[:-1]  # drop the parameter name
    return " ".join(words).replace(" *", "*")


def prototypes(text):
    protos = {}
    for m in re.finditer(r"PB_API\s+([^;{]*?)\b(pb_\w+)\s*\(([^)]*)\)\s*;", text, re.S):
        ret = " ".join(m.group(1).split()).replace(" *", "*")
        params = [normalise_type(p) for p in m.group(3).split(",")] if m.group(3).strip() else []
        protos[m.group(2)] = (ret, tuple(params))
    return protos


def constants(text):
    values = {}
    for body in re.findall(r"typedef\s+enum\s+\w*\s*\{(.*?)\}", text, re.S):
        for name, value in re.findall(r"\b(PB_\w+)\s*=\s*(-?\w+)", body):
            values[name] = value
    for name, value in re.findall(r"^\s*#define\s+(PB_\w+)\s+(\S.*?)\s*$", text, re.M):
        if not name.endswith("_H") and name not in ("PB_API",):
            values[name] = value
    return values


def typedefs(text):
    """Handle and callback typedefs by name: 'struct pb_psd_s' or (return, parameter types)."""
    found = {}
    for m in re.finditer(r"typedef\s+struct\s+(\w+)\s+(pb_\w+)\s*;", text):
        found[m.group(2)] = "struct " + m.group(1)
    for m in re.finditer(r"typedef\s+([^;()]*?)\(\s*\*\s*(pb_\w+)\s*\)\s*\(([^)]*)\)\s*;", text, re.S):
        params = tuple(normalise_type(q) for q in m.group(3).split(","))
        found[m.group(2)] = (" ".join(m.group(1).split()), params)
    return found


def main(old_header, new_header, old_symbols, new_symbols):
    with open(old_header) as f:
        old = strip_comments(f.read())
    with open(new_header) as f:
        new = strip_comments(f.read())
    problems = []

    old_syms, new_syms = read_symbols(old_symbols), read_symbols(new_symbols)
    problems += ["symbol %s was exported by the old library and is gone" % s for s in sorted(old_syms - new_syms)]

    old_p, new_p = prototypes(old), prototypes(new)
    for name, proto in sorted(old_p.items()):
        if name not in new_p:
            problems.append("function %s is no longer declared" % name)
        elif new_p[name] != proto:
            problems.append("function %s changed: %s -> %s" % (name, proto, new_p[name]))

    old_c, new_c = constants(old), constants(new)
    version_keys = {"PB_VERSION_MAJOR", "PB_VERSION_MINOR", "PB_VERSION_PATCH", "PB_VERSION_STRING"}
    for name, value in sorted(old_c.items()):
        if name in version_keys:
            continue
        if name not in new_c:
            problems.append("constant %s is gone" % name)
        elif new_c[name] != value:
            problems.append("constant %s changed: %s -> %s" % (name, value, new_c[name]))

    old_t, new_t = typedefs(old), typedefs(new)
    for name, definition in sorted(old_t.items()):
        if name not in new_t:
            problems.append("typedef %s is gone" % name)
        elif new_t[name] != definition:
            problems.append("typedef %s changed: %s -> %s" % (name, definition, new_t[name]))

    print("old release: %d symbols, %d prototypes, %d constants, %d typedefs; "
          "current: %d symbols (%d new), %d prototypes"
          % (len(old_syms), len(old_p), len(old_c), len(old_t), len(new_syms),
             len(new_syms - old_syms), len(new_p)))
    if len(old_p) < 50 or len(old_c) < 50:
        problems.append("parsed too little of the old header (%d prototypes, %d constants): parser broken?"
                        % (len(old_p), len(old_c)))
    for p in problems:
        print("ABI BREAK: " + p)
    return 1 if problems else 0


def self_test(old_header, new_header, old_symbols, new_symbols):
    """The check must catch each kind of break: run it on broken copies of the current files."""
    import os
    import tempfile
    with open(new_header) as f:
        header = f.read()
    with open(new_symbols) as f:
        symbols = f.read()
    breaks = {
        "a renumbered status": (header.replace("PB_ERR_NUMERICAL = 12", "PB_ERR_NUMERICAL = 14"), symbols),
        "a changed prototype": (header.replace("pb_bed_write_csv(const pb_bed* bed, const char* path)",
                                               "pb_bed_write_csv(const pb_bed* bed, const char* path, int32_t f)"),
                                symbols),
        "a removed symbol": (header, symbols.replace("pb_fit_eval\n", "")),
        "a changed callback": (header.replace("typedef int32_t (*pb_progress_fn)(void* user, double fraction",
                                              "typedef int32_t (*pb_progress_fn)(void* user, float fraction"),
                               symbols),
    }
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for label, (h, sy) in breaks.items():
            if h == header and sy == symbols:
                print("self-test: could not make %s (the header changed?)" % label)
                failures += 1
                continue
            hp, sp = os.path.join(tmp, "h.h"), os.path.join(tmp, "s.txt")
            with open(hp, "w") as f:
                f.write(h)
            with open(sp, "w") as f:
                f.write(sy)
            if main(old_header, hp, old_symbols, sp) == 0:
                print("self-test: %s was NOT detected" % label)
                failures += 1
    print("self-test: %d of %d kinds of break detected" % (len(breaks) - failures, len(breaks)))
    return 1 if failures else 0


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--self-test"]
    if len(args) != 4:
        sys.exit(__doc__)
    sys.exit(self_test(*args) if "--self-test" in sys.argv else main(*args))
