#!/usr/bin/env python3
"""Dead relative file references in the docs and in doc comments.

    python3 scripts/check-links.py [-v]

Scans README.md, docs/*.md, crates/*/README.md, crates/*/docs/*.md, examples/**/*.md,
python/**/*.md, the `//!` / `///` doc comments of every .rs file under crates/, and the
backticked words of the .py / .pyi files under python/ and examples/ (target/ and virtual
environments excluded), for
- Markdown links and images `[text](path)`: resolved against the file's directory, as a
  renderer does (a Rust file: also the repository root and its crate);
- paths in backticks (`` `crates/x/src/y.rs` ``, `` `validate.rs` ``: a `/` or a file
  extension), and unquoted `docs/...`, `crates/...` paths in doc comments:
  - one that starts with a top-level directory (`docs/`, `crates/`, `scripts/`, ...) must
    exist from the file's directory or the repository root (not from a crate: in this
    repository `docs/x.md` always means the top-level docs/);
  - any other path with a `/` (`src/protocol.rs`, `include/intervade.h`, written relative
    to a crate the text names) must exist from the file's directory, the root, the file's
    crate or its `src/`, or else as the end of some path in the repository;
  - a bare name (`lib.rs`) must exist there or anywhere in the repository, unless it is one
    of the files the tools write (OUTPUTS);
  - `{a,b}` alternatives are expanded and globs (`scenarios/*.toml`) must match something.
URLs, absolute paths, placeholders (`<dir>`, `$VAR`, `...`, `DIR/`), build outputs (`target/`,
`out/`) and Rust paths (`a::b`) are skipped; a `:LINE` or `#anchor` suffix is ignored.

Prints one `file:line: reference` per dead reference and exits 1 if there is any, else 0.
Python 3 standard library only.
"""

from __future__ import annotations

import glob
import os
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# Which files are scanned (relative to ROOT).
MARKDOWN = ["README.md", "docs/*.md", "crates/*/README.md", "crates/*/docs/*.md", "examples/**/*.md", "python/**/*.md"]
PYTHON = ["python/**/*.py", "python/**/*.pyi", "examples/**/*.py"]

# Directories never scanned nor used to resolve a reference.
EXCLUDED_DIRS = {"target", ".git", ".venv", "venv", "node_modules", "__pycache__", ".pytest_cache"}

# A backticked word is a file reference if its name ends in one of these extensions...
EXTENSIONS = {
    "md", "rs", "py", "pyi", "toml", "json", "txt", "sh", "h", "hpp", "c", "cpp", "cc",
    "png", "svg", "csv", "yml", "yaml", "ld", "cfg", "lock", "ttf",
}
# ... or if it has a `/` and starts with one of the repository's top-level directories.
TOP_DIRS = {"crates", "docs", "scripts", "python", "examples", "scenarios"}

# Files the tools write (intervade-cli's `simulate`, `compare` and `bench`, docs/cli.md): named in
# the docs as outputs, not files of the repository.
OUTPUTS = {
    "metrics.json", "trajectories.csv", "series.csv", "paths_top.png", "paths_side.png",
    "min_separation.png", "decision_time.png", "compare.json", "compare.md",
    "compare_min_separation.png", "compare_decision_time.png", "bench.json", "bench.md",
    "replay.jsonl.gz",
}

# Outputs, build products and anything that is not a relative path of the repository.
SKIP_PREFIXES = ("target/", "out/", "build/", ".venv/", "venv/", "/", "~", "http:", "https:", "mailto:")

LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
CODE = re.compile(r"`([^`\n]+)`")
FENCE = re.compile(r"^\s*(```|~~~)")
BARE = re.compile(r"(?<![`\w/.-])((?:docs|crates|scripts|scenarios|python|examples)/[\w./*-]*\w)")
NOT_A_PATH = re.compile(r"[<>$?\[\]|\s=()'\"\\]|\.\.\.|::")


def clean(ref: str) -> str:
    """Drops an anchor, a query and a `:LINE[:COL]` / `:LINE-LINE` suffix."""
    ref = ref.split("#", 1)[0].split("?", 1)[0]
    return re.sub(r":\d+(?:[-:]\d+)?$", "", ref)


def expand(ref: str) -> list[str]:
    """`collision/{bisect,seed}.rs` -> `collision/bisect.rs`, `collision/seed.rs`."""
    m = re.search(r"\{([^{}]*)\}", ref)
    if not m:
        return [ref]
    return [r for alt in m.group(1).split(",") for r in expand(ref[: m.start()] + alt + ref[m.end() :])]


def kind(ref: str) -> str | None:
    """How a backticked word is resolved: "top", "relative", "name", or None (not a file)."""
    if not ref or ref.startswith(SKIP_PREFIXES) or ref.startswith("-") or NOT_A_PATH.search(ref):
        return None
    if not re.fullmatch(r"[A-Za-z0-9_./*{},+-]+", ref):
        return None
    parts = ref.rstrip("/").split("/")
    if any(re.fullmatch(r"[A-Z][A-Z0-9_]+", p) for p in parts[:-1] + ([parts[-1]] if ref.endswith("/") else [])):
        return None  # a placeholder directory: `DIR/METHOD/`
    name = parts[-1]
    stem, _, ext = name.rpartition(".")
    is_file = bool(stem) and ext in EXTENSIONS and not re.fullmatch(r"[\d.]+", stem)
    first = ref.split("/", 1)[0]
    if "/" in ref and first in TOP_DIRS | {".", ".."}:
        return "top"
    if "/" in ref and (is_file or ref.endswith("/")):
        return "relative"
    if "/" not in ref and is_file:
        return "name"
    return None


def repo_files() -> list[str]:
    """Every file and directory of the repository, as POSIX paths relative to ROOT."""
    out = []
    for dirpath, dirnames, filenames in os.walk(ROOT):
        dirnames[:] = [d for d in dirnames if d not in EXCLUDED_DIRS]
        rel = Path(dirpath).relative_to(ROOT).as_posix()
        prefix = "" if rel == "." else rel + "/"
        out += [prefix + d for d in dirnames] + [prefix + f for f in filenames]
    return out


ALL = repo_files()
NAMES = {p.rsplit("/", 1)[-1] for p in ALL}


def crate_roots(path: Path) -> list[Path]:
    """The crate directory and its src/ for a file under crates/NAME/."""
    rel = path.relative_to(ROOT).parts
    if len(rel) >= 3 and rel[0] == "crates":
        crate = ROOT / rel[0] / rel[1]
        return [crate, crate / "src"]
    return []


def exists_from(ref: str, bases: list[Path]) -> bool:
    for base in bases:
        target = base / ref.rstrip("/")
        if any(ch in ref for ch in "*?"):
            if glob.glob(str(target), recursive=True):
                return True
        elif target.exists():
            return True
    return False


def resolves(ref: str, how: str, path: Path) -> bool:
    here = [path.parent]
    if how == "link":
        return exists_from(ref, here + ([ROOT] + crate_roots(path) if path.suffix == ".rs" else []))
    if how == "top":
        return exists_from(ref, here + [ROOT])
    if exists_from(ref, here + [ROOT] + crate_roots(path)):
        return True
    if how == "relative":
        suffix = "/" + ref.rstrip("/")
        if "*" in ref:
            pattern = re.compile(".*/" + re.escape(ref.rstrip("/")).replace(r"\*", "[^/]*") + "$")
            return any(pattern.match("/" + p) for p in ALL)
        return any(("/" + p).endswith(suffix) for p in ALL)
    return ref in NAMES or ref in OUTPUTS


def line_refs(text: str, unquoted: bool):
    """(ref, how) of one line of documentation: links, backticked paths, unquoted paths."""
    for m in CODE.finditer(text):
        yield m.group(1).strip(), None
    prose = CODE.sub("``", text)  # no link inside a code span
    for m in LINK.finditer(prose):
        ref = m.group(1)
        if not re.match(r"^[a-z][a-z0-9+.-]*:", ref) and not ref.startswith("#"):
            yield ref, "link"
    if unquoted:
        for m in BARE.finditer(LINK.sub("", prose)):
            yield m.group(1), None


def markdown_lines(path: Path):
    """(line number, text) of a Markdown file outside fenced code blocks."""
    fenced = False
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
        elif not fenced:
            yield n, line


def rust_doc_lines(path: Path):
    """(line number, text) of the `//!` and `///` comments of a Rust file, outside code blocks."""
    fenced = False
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        m = re.match(r"\s*//[/!](?!/)\s?(.*)", line)
        if not m:
            fenced = False
            continue
        if FENCE.match(m.group(1)):
            fenced = not fenced
        elif not fenced:
            yield n, m.group(1)


def python_lines(path: Path):
    yield from enumerate(path.read_text(encoding="utf-8").splitlines(), 1)


def check(path: Path, lines, unquoted: bool) -> list[str]:
    dead = []
    for n, text in lines:
        for raw, how in line_refs(text, unquoted):
            ref = clean(raw)
            if how is None:
                how = kind(ref)
                if how is None:
                    continue
            elif not ref or ref.startswith(SKIP_PREFIXES):
                continue
            for one in expand(ref):
                if not resolves(one, how, path):
                    dead.append(f"{path.relative_to(ROOT)}:{n}: {one}")
    return dead


def scanned(patterns: list[str]) -> list[Path]:
    files = {Path(p) for pattern in patterns for p in glob.glob(str(ROOT / pattern), recursive=True)}
    return sorted(p for p in files if not EXCLUDED_DIRS & set(p.relative_to(ROOT).parts))


def main() -> int:
    verbose = "-v" in sys.argv[1:]
    markdown = scanned(MARKDOWN)
    rust = scanned(["crates/**/*.rs"])
    python = scanned(PYTHON)
    dead: list[str] = []
    for p in markdown:
        dead += check(p, markdown_lines(p), unquoted=False)
    for p in rust:
        dead += check(p, rust_doc_lines(p), unquoted=True)
    for p in python:
        dead += check(p, python_lines(p), unquoted=False)
    for d in dead:
        print(d)
    if verbose or dead:
        print(
            f"check-links: {len(dead)} dead reference(s) in {len(markdown)} Markdown, {len(rust)} Rust "
            f"and {len(python)} Python files",
            file=sys.stderr,
        )
    return 1 if dead else 0


if __name__ == "__main__":
    sys.exit(main())
