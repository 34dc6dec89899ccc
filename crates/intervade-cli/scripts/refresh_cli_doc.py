#!/usr/bin/env python3
"""Refreshes the generated blocks of docs/cli.md from the built binary.

Run from anywhere after `cargo build -p intervade-cli`; rewrites the fenced block after
each marker: <!-- table1-text -->, <!-- example-text --> (text output of the example) and
<!-- example-output --> (its JSON output, arrays of numbers on one line).
"""
import json
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[3]
BIN = ROOT / "target" / "debug" / "intervade"
DATA = ROOT / "crates" / "intervade-cli" / "data"
DOC = ROOT / "docs" / "cli.md"


def compact(v, ind=0):
    sp = "  " * ind
    if isinstance(v, dict):
        if not v:
            return "{}"
        items = [f"{sp}  {json.dumps(k)}: {compact(x, ind + 1)}" for k, x in v.items()]
        return "{\n" + ",\n".join(items) + "\n" + sp + "}"
    if isinstance(v, list):
        flat = lambda x: not isinstance(x, (dict, list))
        if not v or all(flat(x) for x in v) or all(isinstance(x, list) and all(flat(y) for y in x) for x in v):
            return json.dumps(v)
        return "[\n" + ",\n".join(f"{sp}  {compact(x, ind + 1)}" for x in v) + "\n" + sp + "]"
    return json.dumps(v)


def run(*args, cwd=ROOT):
    return subprocess.run([str(BIN), *args], cwd=cwd, capture_output=True, text=True, check=False).stdout.rstrip()


def replace_block(doc, marker, body):
    head, rest = doc.split(marker, 1)
    start = rest.index("```")
    first_line_end = rest.index("\n", start)
    end = rest.index("```", first_line_end)
    fence = rest[start:first_line_end]
    keep = ""
    if fence == "```text":
        # Keep the command line ($ ...) of a text block.
        keep = rest[first_line_end + 1 :].split("\n", 1)[0] + "\n"
    return head + marker + rest[:first_line_end + 1] + keep + body + "\n" + rest[end:]


doc = DOC.read_text()
doc = replace_block(doc, "<!-- table1-text -->", run("table1"))
doc = replace_block(doc, "<!-- example-text -->", run("free", "example_problem.json", cwd=DATA))
doc = replace_block(doc, "<!-- example-output -->", compact(json.loads(run("free", "example_problem.json", "--json", cwd=DATA))))
DOC.write_text(doc)
print(f"refreshed {DOC}")
