#!/usr/bin/env python3
"""Per task, the worst numbers of one or more `sheen check` runs (their results.json):
max error, RMSE, pixels over threshold, pixels failing, verdict counts. Markdown on stdout.
Usage: tests/bench/tolerance_table.py LABEL=results.json [LABEL=results.json ...]"""
import json
import re
import sys


def task_of(relative):
    m = re.search(r"(?:^|/)(\d\d)_", relative)
    return m.group(1) if m else "??"


print("| run | task | scenes | worst max_error | worst RMSE | worst pixels over threshold "
      "| worst pixels failing (allowed) | verdicts |")
print("|---|---|---|---|---|---|---|---|")
for arg in sys.argv[1:]:
    label, path = arg.split("=", 1)
    doc = json.load(open(path))
    tasks = {}
    for s in doc["scenes"]:
        tasks.setdefault(task_of(s["relative"]), []).append(s)
    for task in sorted(tasks):
        scenes = tasks[task]
        ms = [s["metrics"] for s in scenes if s.get("metrics")]
        verdicts = {}
        for s in scenes:
            v = s["metrics"]["verdict"] if s.get("metrics") else "ERROR"
            verdicts[v] = verdicts.get(v, 0) + 1
        worst_fail = max(ms, key=lambda m: m["pixels_failing"] / max(1, m["pixels_allowed"]))
        print(f"| {label} | {task} | {len(scenes)} | {max(m['max_error'] for m in ms):.4f} "
              f"| {max(m['rmse'] for m in ms):.5f} | {max(m['pixels_over_threshold'] for m in ms)} "
              f"| {worst_fail['pixels_failing']} ({worst_fail['pixels_allowed']}) "
              f"| {', '.join(f'{n} {v}' for v, n in sorted(verdicts.items()))} |")
