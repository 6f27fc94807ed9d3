#!/usr/bin/env python3
"""Print the harness modules' include graph as a Mermaid flowchart.

A module is a folder under harness/; an edge A --> B means some file of A
includes a header of B. docs/architecture.md, "Layers", is this script's
output: `python3 scripts/module_graph.py` regenerates it.
"""
import pathlib
import re

root = pathlib.Path(__file__).resolve().parent.parent / "harness"
include = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/', re.M)
modules = sorted(p.name for p in root.iterdir() if p.is_dir())
edges = set()
for module in modules:
    for source in (root / module).rglob("*"):
        if source.suffix not in (".h", ".cpp"):
            continue
        for used in include.findall(source.read_text(errors="replace")):
            if used != module and used in modules:
                edges.add((module, used))
print("```mermaid")
print("flowchart TD")
for a, b in sorted(edges):
    print(f"  {a} --> {b}")
print("```")
