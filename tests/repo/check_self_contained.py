#!/usr/bin/env python3
"""The repository's documentation is self-contained: no tracked file points outside it.

Usage: check_self_contained.py SOURCE_DIR

Runs `git ls-files` in SOURCE_DIR and reads every tracked text file (a file with a NUL byte is
binary and skipped). It fails, printing file:line for each hit, when a file outside `.ci/`
refers to the shared design notes outside the repository: a relative path into the sibling
`shared` folder, or the name of the design document that used to live there. The patterns are
assembled from pieces below, so this file does not match itself and nothing but `.ci/` is
excluded.

It also checks docs/method.md, the project's own account of the method that replaced those
notes: it must exist and hold every required section under its stable anchor. Every link from a
tracked file to an anchor of a repository document (docs/method.md's or any other) must find it.

A SOURCE_DIR that is not a git checkout is a failure, not a skip: CI runs from a clone, and a
check that silently passes without looking would hide exactly the regressions it is for.
"""
import re
import subprocess
import sys
from pathlib import Path

# The forbidden references, built from pieces so that this source does not contain them.
_SHARED = re.escape("..") + re.escape("/") + "shared"
_DESIGN = "DESIGN" + re.escape(".") + "md"
FORBIDDEN = re.compile(_SHARED + "|" + _DESIGN)

EXCLUDED_PREFIXES = (".ci/",)

METHOD_DOC = "docs/method.md"
# Anchor id -> heading text (the heading must start with this text). Code points at the ids.
REQUIRED_SECTIONS = {
    "psd": "Particle size distribution",
    "paper-typos": "Typos in the paper",
    "direct-properties": "Direct properties",
    "indirect-properties": "Indirect properties of a bed",
    "rem": "Radius Expansion Method",
    "ptm-rules": "Path Tracking Method",
    "tortuosity-decision": "The tortuosity decision",
    "fitting": "Approximation functions and fitting",
    "sensitivity": "Sensitivity",
    "closures": "Closures",
    "correlations": "Tortuosity–porosity correlations",
    "pore-network": "The pore network",
    "runtime": "Φ(σ) at run time",
    "study": "The study",
    "containers": "Containers",
    "bed-files": "Bed files",
    "c-api": "C API rules",
    "command-line": "Command line",
    "dependencies": "Dependencies",
    "references": "References",
}

ANCHOR = re.compile(r'<a id="([A-Za-z0-9_-]+)"></a>')
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*$")
# "docs/method.md#psd" in code, "[text](ptm.md#limits)" or "[text](#psd)" in Markdown.
POINTER = re.compile(r"([A-Za-z0-9_./-]*\.md)#([A-Za-z0-9_-]+)")
LOCAL_LINK = re.compile(r"\]\(#([A-Za-z0-9_-]+)\)")


class CheckError(Exception):
    """The check could not run (e.g. no git checkout)."""


def tracked_files(source_dir):
    """Paths (relative, '/'-separated) that git tracks in source_dir."""
    source = Path(source_dir)
    if not source.is_dir():
        raise CheckError(f"{source_dir}: not a directory")
    cmd = ["git", "-c", f"safe.directory={source.resolve()}", "-C", str(source), "ls-files", "-z"]
    try:
        done = subprocess.run(cmd, capture_output=True, check=False)
    except OSError as e:
        raise CheckError(f"cannot run git ({e}); this check needs a git checkout of the sources")
    if done.returncode != 0:
        message = done.stderr.decode("utf-8", "replace").strip()
        raise CheckError(f"{source_dir} is not a git checkout (git ls-files failed: {message}); "
                         "this check reads the tracked files and cannot run without git")
    files = [p for p in done.stdout.decode("utf-8", "surrogateescape").split("\0") if p]
    if not files:
        raise CheckError(f"{source_dir}: git tracks no files here")
    return files


def read_text(path):
    """The file's text, or None for a binary (NUL byte) or missing file."""
    try:
        data = path.read_bytes()
    except (FileNotFoundError, IsADirectoryError):
        return None  # deleted in the work tree, or a submodule
    if b"\0" in data:
        return None
    return data.decode("utf-8", "replace")


def forbidden_references(source_dir, files):
    """(file, line number, line) for every reference outside the repository."""
    hits = []
    for name in files:
        if name.startswith(EXCLUDED_PREFIXES):
            continue
        text = read_text(Path(source_dir) / name)
        if text is None:
            continue
        for number, line in enumerate(text.splitlines(), 1):
            if FORBIDDEN.search(line):
                hits.append((name, number, line.strip()))
    return hits


def github_slug(heading):
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces to hyphens."""
    slug = heading.strip().lower()
    slug = re.sub(r"[^\w\- ]", "", slug)
    return slug.replace(" ", "-")


def method_doc_anchors(text):
    """Anchor id -> the heading that follows it, plus GitHub's slugs of every heading."""
    anchors = {}
    lines = text.splitlines()
    for i, line in enumerate(lines):
        heading = HEADING.match(line)
        if heading:
            anchors.setdefault(github_slug(heading.group(2)), heading.group(2))
        found = ANCHOR.search(line)
        if found:
            following = next((l for l in lines[i + 1:] if l.strip()), "")
            match = HEADING.match(following)
            anchors[found.group(1)] = match.group(2) if match else ""
    return anchors


def method_doc_problems(source_dir, files):
    """What is wrong with docs/method.md and the pointers into it."""
    problems = []
    # On disk rather than in the index, so that a new doc checks before its first commit; in a
    # clone (CI) the two are the same.
    if not (Path(source_dir) / METHOD_DOC).is_file():
        return [f"{METHOD_DOC}: missing"]
    text = read_text(Path(source_dir) / METHOD_DOC)
    if text is None:
        return [f"{METHOD_DOC}: cannot be read as text"]
    anchors = method_doc_anchors(text)
    explicit = set(ANCHOR.findall(text))
    for anchor, title in REQUIRED_SECTIONS.items():
        if anchor not in explicit:
            problems.append(f'{METHOD_DOC}: required section missing: no <a id="{anchor}"></a> '
                            f'before a heading "{title} ..."')
        elif not anchors[anchor].startswith(title):
            problems.append(f'{METHOD_DOC}: the anchor "{anchor}" must precede the heading '
                            f'"{title} ...", not "{anchors[anchor]}"')
    return problems + pointer_problems(source_dir, files)


def resolve_doc(source_dir, referrer, target):
    """The repository file a Markdown path names (relative to the referrer or to the root)."""
    root = Path(source_dir).resolve()
    for base in (root / Path(referrer).parent, root):
        candidate = (base / target).resolve()
        if candidate.is_file() and root in candidate.parents:
            return candidate.relative_to(root).as_posix()
    return None


def pointer_problems(source_dir, files):
    """Links to an anchor of a repository document that does not have it."""
    problems, cache = [], {}

    def anchors_of(doc):
        if doc not in cache:
            cache[doc] = method_doc_anchors(read_text(Path(source_dir) / doc) or "")
        return cache[doc]

    for name in files:
        if name.startswith(EXCLUDED_PREFIXES):
            continue
        body = read_text(Path(source_dir) / name)
        if body is None:
            continue
        for number, line in enumerate(body.splitlines(), 1):
            targets = [(resolve_doc(source_dir, name, doc), doc, anchor) for doc, anchor in POINTER.findall(line)]
            if name.endswith(".md"):
                targets += [(name, name, anchor) for anchor in LOCAL_LINK.findall(line)]
            for doc, written, anchor in targets:
                if doc is None:
                    if Path(written).name == Path(METHOD_DOC).name:
                        problems.append(f"{name}:{number}: points at {written}#{anchor}, and "
                                        f"{written} does not exist")
                    continue  # not a document of this repository
                if anchor not in anchors_of(doc):
                    problems.append(f"{name}:{number}: points at {doc}#{anchor}, which has no "
                                    "such anchor")
    return problems


def check(source_dir):
    """Returns the list of failure messages (empty: the check passes)."""
    files = tracked_files(source_dir)
    messages = [f"{name}:{number}: refers outside the repository: {line}"
                for name, number, line in forbidden_references(source_dir, files)]
    messages += method_doc_problems(source_dir, files)
    return messages


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    try:
        messages = check(argv[1])
    except CheckError as e:
        print(f"check_self_contained: FAILED: {e}", file=sys.stderr)
        return 1
    for message in messages:
        print(message)
    if messages:
        print(f"check_self_contained: FAILED: {len(messages)} problem(s); references must point "
              f"into the repository ({METHOD_DOC} and the other docs/), and {METHOD_DOC} must keep "
              "its required sections", file=sys.stderr)
        return 1
    print("check_self_contained: OK: no tracked file points outside the repository, and "
          f"{METHOD_DOC} has all {len(REQUIRED_SECTIONS)} required sections")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
