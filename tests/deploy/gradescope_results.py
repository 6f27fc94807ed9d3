#!/usr/bin/env python3
"""gradescope_results.py FILE [--score S] [--tests N] [--pictures]: FILE must be
results.json as Gradescope's autograder specification documents it
("Output format", gradescope-autograders.readthedocs.io):

- top level: "score" (number; with it, the tests' scores are not summed),
  "execution_time" (number, seconds), "output" (string), "output_format" one
  of text, html, simple_format, md, ansi; "test_output_format",
  "test_name_format" the same; "visibility" and "stdout_visibility" one of
  hidden, after_due_date, after_published, visible; "extra_data" (object);
  "tests" (array); "leaderboard" (array of {name, value, order}). Nothing else.
- each test: "score", "max_score" (numbers), "status" passed or failed,
  "name", "name_format", "number", "output", "output_format", "tags" (array of
  strings), "visibility" (as above), "extra_data". Nothing else.

And sheen's own promises: the score is the tests' sum, each test's score
within 0..max_score; with --score/--tests the values; with --pictures the
top-level output is HTML with at least one PNG data URI."""
import json
import sys

FORMATS = ["text", "html", "simple_format", "md", "ansi"]
VISIBILITY = ["hidden", "after_due_date", "after_published", "visible"]
NUMBER = {"type": "number"}
STRING = {"type": "string"}
TEST = {
    "type": "object",
    "additionalProperties": False,
    "properties": {
        "score": NUMBER, "max_score": NUMBER, "status": {"enum": ["passed", "failed"]},
        "name": STRING, "name_format": {"enum": FORMATS}, "number": STRING, "output": STRING,
        "output_format": {"enum": FORMATS}, "tags": {"type": "array", "items": STRING},
        "visibility": {"enum": VISIBILITY}, "extra_data": {"type": "object"},
    },
}
SCHEMA = {
    "type": "object",
    "additionalProperties": False,
    "properties": {
        "score": NUMBER, "execution_time": NUMBER, "output": STRING,
        "output_format": {"enum": FORMATS}, "test_output_format": {"enum": FORMATS},
        "test_name_format": {"enum": FORMATS}, "visibility": {"enum": VISIBILITY},
        "stdout_visibility": {"enum": VISIBILITY}, "extra_data": {"type": "object"},
        "tests": {"type": "array", "items": TEST},
        "leaderboard": {"type": "array", "items": {
            "type": "object", "required": ["name", "value"],
            "properties": {"name": STRING, "value": {}, "order": {"enum": ["asc", "desc"]}}}},
    },
    "anyOf": [{"required": ["score"]}, {"required": ["tests"]}],
}


def fail(what):
    print(f"FAIL: {sys.argv[1]}: {what}", file=sys.stderr)
    sys.exit(1)


def main():
    import jsonschema  # python3-jsonschema (scripts/setup)
    args = sys.argv[1:]
    doc = json.load(open(args[0], encoding="utf-8"))
    try:
        jsonschema.validate(doc, SCHEMA)
    except jsonschema.ValidationError as e:
        fail(f"schema: {e.message} at {list(e.absolute_path)}")
    tests = doc.get("tests", [])
    if abs(sum(t["score"] for t in tests) - doc["score"]) > 1e-6:
        fail(f"score {doc['score']} is not the tests' sum")
    for t in tests:
        if not 0 <= t["score"] <= t["max_score"]:
            fail(f"{t['name']}: score {t['score']} outside 0..{t['max_score']}")
    if "--score" in args and doc["score"] != float(args[args.index("--score") + 1]):
        fail(f"score {doc['score']}, want {args[args.index('--score') + 1]}")
    if "--tests" in args and len(tests) != int(args[args.index("--tests") + 1]):
        fail(f"{len(tests)} tests, want {args[args.index('--tests') + 1]}")
    if "--pictures" in args and (doc.get("output_format") != "html" or "data:image/png;base64," not in doc["output"]):
        fail("the output has no pictures")


main()
