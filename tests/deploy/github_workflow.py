#!/usr/bin/env python3
"""github_workflow.py WORKFLOW OUT_DIR: checks a GitHub Actions workflow's
structure as GitHub reads it (actionlint cannot be installed here: no
registry that has it is reachable) and writes each `run:` step's script to
OUT_DIR/NN.sh (with the job's env as exports) for the test to run.

Rules (GitHub's workflow syntax reference): top-level keys are name, on,
permissions, env, defaults, concurrency, run-name, jobs only; `on` names
known events; permissions are read/write/none for known scopes; each job has
runs-on and steps; each step has exactly one of uses/run, `uses` is
OWNER/REPO@REF or ./path, keys are from the step syntax; step ids are unique;
every ${{ steps.ID.outputs.X }} names an earlier step's id; every runner of
autograding-grading-reporter has an env RUNNER_RESULTS (upper case, as the
reporter reads it)."""
import os
import re
import sys

import yaml

TOP = {"name", "on", "permissions", "env", "defaults", "concurrency", "run-name", "jobs"}
EVENTS = {"push", "pull_request", "workflow_dispatch", "repository_dispatch", "schedule", "workflow_call"}
SCOPES = {"actions", "checks", "contents", "deployments", "id-token", "issues", "packages", "pages",
          "pull-requests", "repository-projects", "security-events", "statuses"}
JOB_KEYS = {"name", "runs-on", "if", "env", "steps", "timeout-minutes", "permissions", "needs", "strategy",
            "container", "services", "outputs", "defaults", "concurrency", "continue-on-error", "environment"}
STEP_KEYS = {"name", "id", "uses", "run", "with", "env", "if", "shell", "working-directory",
             "continue-on-error", "timeout-minutes"}


def fail(what):
    print(f"FAIL: {sys.argv[1]}: {what}", file=sys.stderr)
    sys.exit(1)


def check_step(i, step, ids):
    if set(step) - STEP_KEYS:
        fail(f"step {i}: unknown keys {set(step) - STEP_KEYS}")
    if ("uses" in step) == ("run" in step):
        fail(f"step {i}: needs exactly one of uses and run")
    if "uses" in step and not re.fullmatch(r"[\w.-]+/[\w./-]+@[\w.-]+|\./[\w./-]+", step["uses"]):
        fail(f"step {i}: uses {step['uses']!r} is not OWNER/REPO@REF")
    text = yaml.safe_dump(step)
    for ref in re.findall(r"steps\.([\w-]+)\.outputs\.", text):
        if ref not in ids:
            fail(f"step {i}: steps.{ref} is not an earlier step's id")
    if "id" in step:
        if step["id"] in ids:
            fail(f"step {i}: id {step['id']} repeated")
        ids.add(step["id"])
    if "autograding-grading-reporter" in step.get("uses", ""):
        for runner in re.split(r"[\s,]+", step["with"]["runners"].strip()):
            if f"{runner.upper()}_RESULTS" not in step.get("env", {}):
                fail(f"step {i}: runner {runner} has no env {runner.upper()}_RESULTS")


def main():
    doc = yaml.safe_load(open(sys.argv[1], encoding="utf-8"))
    on = doc.get(True, doc.get("on"))  # YAML 1.1 reads a bare `on` as true
    doc.pop(True, None)
    keys = set(doc) | {"on"}
    if keys - TOP:
        fail(f"unknown top-level keys {keys - TOP}")
    if not on or set(on) - EVENTS:
        fail(f"on: {on}")
    for scope, level in doc.get("permissions", {}).items():
        if scope not in SCOPES or level not in ("read", "write", "none"):
            fail(f"permissions: {scope}: {level}")
    os.makedirs(sys.argv[2], exist_ok=True)
    n = 0
    for name, job in doc["jobs"].items():
        if set(job) - JOB_KEYS or "runs-on" not in job or not job.get("steps"):
            fail(f"job {name}: keys {set(job)}")
        ids = set()
        env = {**doc.get("env", {}), **job.get("env", {})}
        for i, step in enumerate(job["steps"]):
            check_step(i, step, ids)
            if "run" in step:
                n += 1
                with open(os.path.join(sys.argv[2], f"{n:02d}.sh"), "w", encoding="utf-8") as out:
                    out.write(f"# {step.get('name', '')}\n")
                    for k, v in env.items():
                        out.write(f": \"${{{k}:={v}}}\"; export {k}\n")
                    out.write(step["run"] + "\n")


main()
