#!/usr/bin/env python3
"""Static worst-case stack estimate of a Thumb-2 ELF from its disassembly.

Usage: scripts/thumb-stack.py IMAGE.elf ENTRY [OBJDUMP]

Per function, the frame is what its prologue reserves: `push` (4 B per register),
`vpush` (4 B per s-register, 8 B per d-register) and `sub sp, #imm`. Direct calls (`bl`,
and branches into another function: tail calls) give the call graph; the estimate is the
deepest path from ENTRY. Printed with what it cannot see: indirect calls (`blx rN`, for
instance a `dyn Fn` the core calls only for a user cost), dynamic `sub sp, rN`, cycles.
"""
import re
import subprocess
import sys
from functools import lru_cache

image, entry = sys.argv[1], sys.argv[2]
objdump = sys.argv[3] if len(sys.argv) > 3 else "llvm-objdump"
text = subprocess.run([objdump, "-d", "--no-show-raw-insn", image], capture_output=True, text=True, check=True).stdout

funcs = {}
cur = None
in_data = False
head = re.compile(r"^([0-9a-f]+) <(.+)>:$")
for line in text.splitlines():
    m = head.match(line)
    if m:
        name = m.group(2)
        # ARM mapping symbols mark data ($d) and code ($t) inside the current function.
        if name.startswith("$"):
            in_data = name.startswith("$d")
            continue
        cur, in_data = name, False
        funcs[cur] = {"frame": 0, "calls": set(), "indirect": 0, "dynamic": 0}
        continue
    if cur is None or in_data or ":" not in line:
        continue
    ins = line.split(":", 1)[1].strip()
    f = funcs[cur]
    op = ins.split()[0] if ins else ""
    if op.startswith("push"):
        f["frame"] += 4 * len(re.findall(r"r\d+|lr|r1[0-2]", ins.split("{", 1)[1]))
    elif op.startswith("vpush"):
        regs = ins.split("{", 1)[1].split("}")[0]
        n = 0
        for part in regs.split(","):
            part = part.strip()
            r = re.match(r"([ds])(\d+)(?:-[ds](\d+))?", part)
            if r:
                k = (int(r.group(3)) - int(r.group(2)) + 1) if r.group(3) else 1
                n += k * (8 if r.group(1) == "d" else 4)
        f["frame"] += n
    elif re.match(r"sub(w|\.w)?$", op) and re.search(r"\bsp\b", ins.split(",")[0]):
        imm = re.search(r"#(0x[0-9a-f]+|\d+)", ins)
        if imm:
            f["frame"] += int(imm.group(1), 0)
        else:
            f["dynamic"] += 1
    elif op in ("bl", "blx") or op.startswith("b"):
        target = re.search(r"<([^>+]+)(\+0x[0-9a-f]+)?>", ins)
        if op == "blx" and not target:
            f["indirect"] += 1
        elif target and not target.group(1).startswith("$") and (op in ("bl", "blx") or target.group(1) != cur) and not target.group(2):
            f["calls"].add(target.group(1))

cycles = set()


@lru_cache(maxsize=None)
def depth(name, stack=()):
    if name in stack:
        cycles.add(name)
        return 0, [name + " (cycle)"]
    f = funcs.get(name)
    if f is None:
        return 0, [name + " (unknown)"]
    best, path = 0, []
    for c in f["calls"]:
        d, p = depth(c, stack + (name,))
        if d > best:
            best, path = d, p
    return f["frame"] + best, [f"{name} ({f['frame']} B)"] + path


total, path = depth(entry)
reach = set()
todo = [entry]
while todo:
    n = todo.pop()
    if n in reach or n not in funcs:
        continue
    reach.add(n)
    todo.extend(funcs[n]["calls"])
print(f"worst-case stack from {entry}: {total} B over {len(path)} frames")
for p in path:
    print("  " + p)
print(f"reachable functions: {len(reach)}; with indirect calls: "
      f"{sum(1 for n in reach if funcs[n]['indirect'])}; with dynamic sp: {sum(1 for n in reach if funcs[n]['dynamic'])}; "
      f"cycles: {sorted(cycles) or 'none'}")
