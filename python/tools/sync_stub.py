"""Keeps python/intervade/_native.pyi in step with the native module.

The stub's names, signatures and types are written by hand; its docstrings are the runtime
docstrings (the Rust doc comments of crates/intervade-py), copied by this tool:

    python python/tools/sync_stub.py          # rewrite the stub's docstrings from the module
    python python/tools/sync_stub.py --check  # exit 1 if they differ (what the tests run)

`stub_docstrings` and `runtime_docstring` are also used by python/tests/test_stubs.py.
"""

from __future__ import annotations

import argparse
import ast
import importlib
import inspect
import sys
from pathlib import Path
from typing import Any, Dict, Iterator, List, Optional, Tuple

STUB = Path(__file__).resolve().parents[1] / "intervade" / "_native.pyi"


def runtime_docstring(obj: Any) -> Optional[str]:
    """The cleaned docstring of a runtime object, without pyo3's signature header."""
    doc = inspect.getdoc(obj)
    return doc.strip() if doc else None


def _nodes(tree: ast.Module) -> Iterator[Tuple[str, ast.AST, int]]:
    """(dotted name, node, indent) of the module, its classes and their functions."""
    yield "", tree, 0
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            yield node.name, node, 4
            for sub in node.body:
                if isinstance(sub, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    yield f"{node.name}.{sub.name}", sub, 8
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node.name, node, 4


def _docstring_node(node: ast.AST) -> Optional[ast.Expr]:
    body = getattr(node, "body", [])
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) and isinstance(
        body[0].value.value, str
    ):
        return body[0]
    return None


def resolve(module: Any, name: str) -> Any:
    """The runtime object of a dotted stub name ("" is the module)."""
    obj = module
    for part in filter(None, name.split(".")):
        obj = inspect.getattr_static(obj, part) if inspect.isclass(obj) else getattr(obj, part)
        if isinstance(obj, staticmethod):
            obj = obj.__func__
    return obj


def stub_docstrings(text: str) -> Dict[str, List[str]]:
    """Docstrings of the stub by dotted name (a list: overloads repeat a name)."""
    out: Dict[str, List[str]] = {}
    for name, node, _ in _nodes(ast.parse(text)):
        d = _docstring_node(node)
        if d is not None:
            out.setdefault(name, []).append(inspect.cleandoc(d.value.value).strip())  # type: ignore[attr-defined]
    return out


def _quote(doc: str, indent: int) -> List[str]:
    if '"""' in doc or "\\" in doc:
        raise ValueError(f"cannot quote docstring: {doc[:60]!r}")
    if doc.endswith('"'):
        doc = doc[:-1] + '\\"'
    pad = " " * indent
    lines = doc.splitlines()
    if len(lines) == 1:
        return [f'{pad}"""{doc}"""']
    return [f'{pad}"""{lines[0]}'] + [f"{pad}{l}" if l else "" for l in lines[1:]] + [f'{pad}"""']


def synced(text: str, module: Any) -> str:
    """The stub with every docstring replaced by the runtime's (the module's docstring is
    kept if it starts with the runtime's)."""
    tree = ast.parse(text)
    lines = text.splitlines()
    edits = []
    for name, node, indent in _nodes(tree):
        d = _docstring_node(node)
        if d is None or name.rsplit(".", 1)[-1].startswith("__"):
            continue
        doc = runtime_docstring(resolve(module, name))
        if doc is None:
            continue
        if name == "":
            current = inspect.cleandoc(d.value.value)  # type: ignore[attr-defined]
            if current.startswith(doc):
                continue
            doc = doc + "\n\n" + current
        edits.append((d.lineno, d.end_lineno, _quote(doc, indent)))
    for start, end, new in sorted(edits, reverse=True):
        lines[start - 1 : end] = new
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if the stub's docstrings differ")
    args = parser.parse_args()
    module = importlib.import_module("intervade._native")
    text = STUB.read_text()
    new = synced(text, module)
    if args.check:
        if new != text:
            print(f"{STUB}: docstrings differ from the module; run python python/tools/sync_stub.py", file=sys.stderr)
            return 1
        return 0
    STUB.write_text(new)
    print(f"wrote {STUB}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
