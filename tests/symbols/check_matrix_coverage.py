#!/usr/bin/env python3
"""Every exported function that can fail has rows in every binding's bad-input matrix.

Usage: check_matrix_coverage.py SOURCE_DIR

For each symbol of capi/porebed.symbols, less ALLOWED below (the functions that cannot fail),
each binding's bad-input matrix must mention one of that binding's wrappers of the symbol. The
wrappers are derived from the binding sources, as tests/symbols/check_binding_coverage.py does for
the wrappers themselves, by following the calls from each public function down to the C call:

- C:       tests/capi/test_bad_input_matrix.cpp (checked when it exists) names pb_x itself.
- Python:  the public functions, methods and properties of the package bindings/python/porebed
           whose code reaches capi.pb_x (directly or through private helpers of the package),
           or the low-level porebed.capi.pb_x itself. Matrix: tests/bindings/python/
           test_python_binding.py from its "Bad-input matrix" comment to the end.
- Fortran: the public procedures of module porebed (bindings/fortran/porebed.f90) that reach
           the interface bound to "pb_x" (generic interfaces through their specific procedures).
           Matrix: the test_bad_* subroutines of tests/bindings/fortran/test_fortran_binding.f90.
- Julia:   the functions of bindings/julia/src/PoreBed.jl not starting with "_" (exported,
           PoreBed.-qualified or Base methods) that reach `@ccall libporebed.pb_x(`. Matrix:
           bad_input_cases() and run_bad_input_matrix() of tests/bindings/julia/runtests.jl.

Comments and string literals of the matrices are ignored (a message needle naming pb_x is not a
call of it). Prints "X/Y functions in the matrix" per binding and exits 1 on any gap.
"""
import ast
import pathlib
import re
import sys

# Functions that cannot fail, so that no input of theirs is invalid: they take no argument (or
# only optional out-pointers) and always succeed, or every value of their argument is valid.
# Everything else - including the destroy functions (a destroyed handle) and the key / unit /
# name getters (an index out of range gives NULL) - must have rows in every matrix.
ALLOWED = {
    # versions and the error state of the calling thread
    "pb_abi_version": "no argument",
    "pb_build_info": "no argument",
    "pb_version": "its out-pointers are all optional; always PB_OK",
    "pb_version_string": "no argument",
    "pb_last_error": "no argument",
    "pb_clear_error": "no argument",
    "pb_memory_limit": "no argument (pb_set_memory_limit is the one that can fail)",
    # every int32 is a status: unknown values are named "PB_UNKNOWN_STATUS"
    "pb_status_name": "every status value is valid",
    "pb_status_string": "every status value is valid",
    # sizes of the lists
    "pb_direct_property_count": "no argument",
    "pb_fit_statistic_count": "no argument",
    "pb_closure_value_count": "no argument",
    "pb_tortuosity_correlation_count": "no argument",
    "pb_bed_property_count": "no argument",
    "pb_rem_option_count": "no argument",
    "pb_rem_report_count": "no argument",
    "pb_ptm_option_count": "no argument",
    "pb_ptm_variant_count": "no argument",
    "pb_ptm_summary_value_count": "no argument",
    "pb_pore_option_count": "no argument",
    "pb_pore_summary_value_count": "no argument",
    "pb_phi_model_builtin_count": "no argument",
    "pb_phi_quantity_count": "no argument",
    "pb_phi_setup_value_count": "no argument",
}

# Per binding: symbols that binding wraps only in functions without an argument that could be
# invalid (the C index argument is the binding's own loop), with the exact set of wrappers found.
# The check fails when the wrappers found differ, so that a new wrapper taking an index must get
# rows instead.
BINDING_ALLOWED = {
    "Julia": {
        "pb_ptm_variant_name": ({"ptm_variants"}, "ptm_variants() lists them all, no index"),
        "pb_rem_option_key": ({"rem_option_keys", "rem_option_defaults"},
                              "rem_option_keys() / rem_option_defaults() list them all, no index"),
        "pb_tortuosity_correlation_text": ({"tortuosity_correlations"},
                                           "tortuosity_correlations() lists them all, no index"),
        "pb_tortuosity_correlation_range": ({"tortuosity_correlations"},
                                            "tortuosity_correlations() lists them all, no index"),
    },
}


def read_symbols(root):
    return [l.strip() for l in (root / "capi/porebed.symbols").read_text().splitlines()
            if l.strip() and not l.lstrip().startswith("#")]


def closure(direct, calls):
    """name -> every C symbol reached from it through `calls` (name -> names it calls)."""
    reached = {}

    def visit(name, stack):
        if name in reached:
            return reached[name]
        if name in stack:  # recursion: what is known so far
            return set(direct.get(name, ()))
        stack.add(name)
        result = set(direct.get(name, ()))
        for callee in calls.get(name, ()):
            result |= visit(callee, stack)
        stack.discard(name)
        reached[name] = result
        return result

    for name in set(direct) | set(calls):
        visit(name, set())
    return reached


# -------------------------------------------------------------------------------------------
# Stripping comments and string literals
# -------------------------------------------------------------------------------------------

def strip_c(text):
    """C/C++ source without comments; string and character literals emptied."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
            out.append(" ")
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def strip_fortran(text):
    """Fortran source without comments; character literals emptied."""
    lines = []
    for line in text.splitlines():
        out, quote, i = [], None, 0
        while i < len(line):
            c = line[i]
            if quote:
                if c == quote:
                    if i + 1 < len(line) and line[i + 1] == quote:  # '' inside '...'
                        i += 2
                        continue
                    out.append(c)
                    quote = None
            elif c in "'\"":
                out.append(c)
                quote = c
            elif c == "!":
                break
            else:
                out.append(c)
            i += 1
        lines.append("".join(out))
    return "\n".join(lines)


def strip_julia(text):
    """Julia source without comments and docstrings; string literals emptied (also their
    interpolations: a call inside "$(...)" is not counted)."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith('"""', i):
            j = text.find('"""', i + 3)
            i = n if j < 0 else j + 3
            out.append('""')
        elif text.startswith("#=", i):
            j = text.find("=#", i + 2)
            i = n if j < 0 else j + 2
        elif text[i] == "#":
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text[i] == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append('""')
            i = j + 1
        elif text[i] == "'" and re.match(r"'(\\.|[^'\\])'", text[i:i + 4]):  # a Char literal
            j = text.find("'", i + 1 if text[i + 1] != "\\" else i + 3)
            out.append("' '")
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


# -------------------------------------------------------------------------------------------
# Python
# -------------------------------------------------------------------------------------------

def python_wrappers(package_dir):
    """symbol -> set of (display name, regex) of the public Python wrappers that reach it."""
    direct, calls, public = {}, {}, {}
    modules = sorted(package_dir.glob("*.py"))
    trees = {p: ast.parse(p.read_text()) for p in modules}
    module_functions = set()
    classes = {}  # class name -> (set of method names, base names)
    for tree in trees.values():
        for node in tree.body:
            if isinstance(node, ast.FunctionDef):
                module_functions.add(node.name)
            elif isinstance(node, ast.ClassDef):
                classes[node.name] = ({m.name for m in node.body if isinstance(m, ast.FunctionDef)},
                                      [b.id for b in node.bases if isinstance(b, ast.Name)])

    def method_of(cls, name):
        """The class (cls or a base) that defines method `name`, or None."""
        seen = set()
        while cls in classes and cls not in seen:
            seen.add(cls)
            methods, bases = classes[cls]
            if name in methods:
                return cls
            cls = bases[0] if bases else None
        return None

    def scan(key, body, cls, aliases):
        symbols, callees = set(), set()
        for node in ast.walk(body):
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
                if node.value.id == "capi" and node.attr.startswith("pb_"):
                    symbols.add(node.attr)
                elif node.value.id in ("self", "cls") and cls is not None:
                    owner = method_of(cls, node.attr)
                    if owner:
                        callees.add(owner + "." + node.attr)
                elif node.value.id in classes:
                    owner = method_of(node.value.id, node.attr)
                    if owner:
                        callees.add(owner + "." + node.attr)
            elif isinstance(node, ast.Name):
                name = aliases.get(node.id, node.id)
                if name in module_functions:
                    callees.add(name)
        direct[key] = symbols
        calls[key] = callees

    for path, tree in trees.items():
        private_module = path.stem.startswith("_") and path.stem != "__init__"  # _common.py
        aliases = {}
        exported = None
        for node in tree.body:
            if isinstance(node, ast.ImportFrom):
                for a in node.names:
                    if a.asname:
                        aliases[a.asname] = a.name
            if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "__all__"
                                                    for t in node.targets):
                try:
                    exported = set(ast.literal_eval(node.value))
                except ValueError:  # __init__'s computed __all__: its public functions count
                    exported = None
        for node in tree.body:
            if isinstance(node, ast.FunctionDef):
                scan(node.name, node, None, aliases)
                if (not node.name.startswith("_") and not private_module
                        and (exported is None or node.name in exported)):
                    public[node.name] = r"(?<![\w.])%s\s*\(|\.%s\b" % (node.name, node.name)
            elif isinstance(node, ast.ClassDef):
                for m in node.body:
                    if isinstance(m, ast.FunctionDef):
                        key = node.name + "." + m.name
                        scan(key, m, node.name, aliases)
                        if (not m.name.startswith("_") and not node.name.startswith("_")
                                and (exported is None or node.name in exported)
                                and (not private_module or node.name == "OwnedHandle")):
                            public[key] = r"\.%s\b" % m.name
                    elif isinstance(m, ast.Assign):  # e.g. K = _float("K"): no C call
                        pass
    reached = closure(direct, calls)
    wrappers = {}
    for key, pattern in public.items():
        for symbol in reached.get(key, ()):
            wrappers.setdefault(symbol, set()).add((key, pattern))
    return wrappers


def check_python(root, symbols):
    matrix_file = root / "tests/bindings/python/test_python_binding.py"
    text = matrix_file.read_text()
    start = text.find("# Bad-input matrix")
    if start < 0:
        return None, "no '# Bad-input matrix' section in %s" % matrix_file
    matrix = python_code_only(text[start:])
    wrappers = python_wrappers(root / "bindings/python/porebed")
    missing = []
    for s in symbols:
        candidates = wrappers.get(s, set()) | {("capi." + s, r"\bcapi\.%s\b" % s)}
        if not any(re.search(pattern, matrix) for _, pattern in candidates):
            missing.append("%s (wrappers: %s)" % (s, ", ".join(sorted(k for k, _ in candidates))))
    return missing, None


def python_code_only(text):
    """Python source without comments and with string literals emptied (tokenize-based)."""
    import io
    import tokenize
    out = []
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type == tokenize.COMMENT:
                continue
            out.append('""' if tok.type == tokenize.STRING else tok.string)
            out.append(" ")
    except (tokenize.TokenError, IndentationError):
        pass
    # tokens are joined with spaces: put attribute access back together ("a . b" -> "a.b")
    return re.sub(r"\s*\.\s*(?=[A-Za-z_])", ".", "".join(out)).replace(" (", "(")


# -------------------------------------------------------------------------------------------
# Fortran
# -------------------------------------------------------------------------------------------

def fortran_wrappers(module_file):
    raw = module_file.read_text()
    text = strip_fortran(raw).lower()
    # Interfaces bound to a C symbol: c_name -> symbol (bind(C, name="...") kept from `raw`).
    bound = {}
    for m in re.finditer(r'(?:function|subroutine)\s+(\w+)\s*\([^)]*\)[\s&]*bind\s*\(\s*c\s*,\s*'
                         r'name\s*=\s*["\'](pb_\w+)["\']', raw, re.I | re.S):
        bound[m.group(1).lower()] = m.group(2)
    # Procedures after the module's `contains`.
    contains = re.search(r"^\s*contains\s*$", text, re.M)
    body_text = text[contains.end():] if contains else ""
    procedures = {}
    current, lines = None, []
    start = re.compile(r"^\s*(?!end\b)(?:[\w(),=*\s]*?\s)?(subroutine|function)\s+(\w+)\s*\(")
    stop = re.compile(r"^\s*end\s+(subroutine|function)\s+(\w+)")
    for line in body_text.splitlines():
        if current is None:
            m = start.match(line)
            if m:
                current, lines = m.group(2), [line]
        else:
            lines.append(line)
            m = stop.match(line)
            if m and m.group(2) == current:
                procedures[current] = "\n".join(lines)
                current = None
    names = set(procedures) | set(bound)
    direct, calls = {}, {}
    for name, body in procedures.items():
        tokens = set(re.findall(r"\b[a-z_]\w*\b", body)) - {name}
        direct[name] = {bound[t] for t in tokens if t in bound}
        calls[name] = {t for t in tokens if t in procedures}
    # generic interfaces: interface NAME / module procedure a, b / end interface
    for m in re.finditer(r"^\s*interface\s+(\w+)\s*$(.*?)^\s*end\s+interface", text, re.M | re.S):
        specifics = re.findall(r"module\s+procedure\s+([\w\s,&]+)", m.group(2))
        calls[m.group(1)] = {p.strip() for s in specifics for p in re.split(r"[,&\s]+", s) if p.strip()}
        direct.setdefault(m.group(1), set())
    public = set()
    for m in re.finditer(r"^\s*public\s*::\s*(.+)$", text, re.M):
        public |= {p.strip() for p in m.group(1).split(",") if p.strip()}
    reached = closure(direct, calls)
    wrappers = {}
    for name in public:
        for symbol in reached.get(name, ()):
            wrappers.setdefault(symbol, set()).add(name)
    return wrappers


def check_fortran(root, symbols):
    test_file = root / "tests/bindings/fortran/test_fortran_binding.f90"
    text = strip_fortran(test_file.read_text()).lower()
    bodies = re.findall(r"^\s*subroutine\s+(test_bad_\w+).*?^\s*end\s+subroutine\s+\1", text,
                        re.M | re.S)
    if not bodies:
        return None, "no test_bad_* subroutines in %s" % test_file
    matrix = "\n".join(m.group(0) for m in re.finditer(
        r"^\s*subroutine\s+(test_bad_\w+).*?^\s*end\s+subroutine\s+\1", text, re.M | re.S))
    wrappers = fortran_wrappers(root / "bindings/fortran/porebed.f90")
    missing = []
    for s in symbols:
        candidates = wrappers.get(s, set())
        if not any(re.search(r"\b%s\b" % w, matrix) for w in candidates):
            missing.append("%s (wrappers: %s)" % (s, ", ".join(sorted(candidates)) or "none"))
    return missing, None


# -------------------------------------------------------------------------------------------
# Julia
# -------------------------------------------------------------------------------------------

_JULIA_HEAD = re.compile(r"^(?:@\w+\s+)*(?:function\s+)?(?:(?:mutable\s+)?struct\s+)?"
                         r"(?:Base\.)?([A-Za-z_]\w*!?)\s*(?:\{[^}]*\})?\s*(?:\(|$|<:)")


def julia_chunks(text):
    """(name, text) of each top-level definition: a chunk starts at a column-0 line and runs to
    the next one (column-0 `end`, closing brackets and blank lines belong to it)."""
    chunks, name, lines = [], None, []
    for line in text.splitlines():
        if line and not line[0].isspace() and not re.match(r"end\b|[)\]}]", line):
            if name is not None:
                chunks.append((name, "\n".join(lines)))
            m = _JULIA_HEAD.match(line)
            name, lines = (m.group(1) if m else ""), [line]
        else:
            lines.append(line)
    if name is not None:
        chunks.append((name, "\n".join(lines)))
    return chunks


def julia_wrappers(module_file):
    text = strip_julia(module_file.read_text())
    chunks = [(n, t) for n, t in julia_chunks(text) if n]
    names = {n for n, _ in chunks}
    direct, calls = {}, {}
    for name, body in chunks:
        direct.setdefault(name, set()).update(re.findall(r"libporebed\.(pb_\w+)\s*\(", body))
        tokens = set(re.findall(r"\b[A-Za-z_]\w*!?", body))
        calls.setdefault(name, set()).update(t for t in tokens if t in names and t != name)
    reached = closure(direct, calls)
    wrappers = {}
    for name in names:
        if name.startswith("_") or name in ("module", "const", "export", "using", "import"):
            continue
        for symbol in reached.get(name, ()):
            wrappers.setdefault(symbol, set()).add(name)
    return wrappers


def julia_mentions(name, matrix):
    if name == "getindex":   # options[key]
        return re.search(r"[)\]\w]\s*\[\s*\"\"\s*\](?!\s*=[^=])", matrix)
    if name == "setindex!":  # options[key] = value
        return re.search(r"[)\]\w]\s*\[\s*\"\"\s*\]\s*=[^=]", matrix)
    escaped = re.escape(name)
    return (re.search(r"(?<![\w.])(?:PoreBed\.)?%s\s*\(|PoreBed\.%s\b" % (escaped, escaped), matrix)
            # passed as a function, e.g. with_dead(nspheres, make)
            or re.search(r"[(,]\s*%s\s*[,)]" % escaped, matrix))


def check_julia(root, symbols):
    test_file = root / "tests/bindings/julia/runtests.jl"
    text = strip_julia(test_file.read_text())
    start = text.find("function bad_input_cases")
    end = text.find("@testset", text.find("function run_bad_input_matrix"))
    if start < 0 or end < 0:
        return None, "no bad_input_cases() / run_bad_input_matrix() in %s" % test_file
    matrix = text[start:end]
    wrappers = julia_wrappers(root / "bindings/julia/src/PoreBed.jl")
    allowed = BINDING_ALLOWED["Julia"]
    missing = []
    for s in symbols:
        candidates = wrappers.get(s, set())
        if s in allowed:
            if candidates != allowed[s][0]:
                missing.append("allow-list: %s is listed for the wrappers %s, but they are now %s"
                               % (s, ", ".join(sorted(allowed[s][0])),
                                  ", ".join(sorted(candidates)) or "none"))
            continue
        if not any(julia_mentions(w, matrix) for w in candidates):
            missing.append("%s (wrappers: %s)" % (s, ", ".join(sorted(candidates)) or "none"))
    return missing, None


# -------------------------------------------------------------------------------------------
# C
# -------------------------------------------------------------------------------------------

def check_c(root, symbols):
    matrix_file = root / "tests/capi/test_bad_input_matrix.cpp"
    if not matrix_file.is_file():
        return None, "%s not found: skipped" % matrix_file.relative_to(root)
    matrix = strip_c(matrix_file.read_text())
    return [s for s in symbols if not re.search(r"\b%s\b" % s, matrix)], None


def main(source_dir):
    root = pathlib.Path(source_dir)
    all_symbols = read_symbols(root)
    stale = sorted((set(ALLOWED) | {s for b in BINDING_ALLOWED.values() for s in b})
                   - set(all_symbols))
    symbols = [s for s in all_symbols if s not in ALLOWED]
    print("%d symbols, %d that cannot fail (allow-list), %d to cover"
          % (len(all_symbols), len(all_symbols) - len(symbols), len(symbols)))
    failed = False
    if stale:
        print("allow-list names symbols that are not exported:", " ".join(stale))
        failed = True
    for binding, check in (("C", check_c), ("Python", check_python), ("Fortran", check_fortran),
                           ("Julia", check_julia)):
        missing, note = check(root, symbols)
        if missing is None:
            print("%s: %s" % (binding, note))
            if binding != "C":
                failed = True
            continue
        exempt = [s for s in BINDING_ALLOWED.get(binding, {}) if s in symbols]
        gaps = [m for m in missing if not m.startswith("allow-list: ")]
        print("%s: %d/%d functions in the matrix%s"
              % (binding, len(symbols) - len(exempt) - len(gaps), len(symbols) - len(exempt),
                 " (%d more wrapped only without an argument: %s)" % (len(exempt), " ".join(exempt))
                 if exempt else ""))
        for m in missing:
            print("  missing: " + m)
        failed |= bool(missing)
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
