#!/usr/bin/env python3
"""classroom_result.py GRADE_JSON: prints `result=BASE64` for $GITHUB_OUTPUT:
sheen grade's grade.json in the result format GitHub Classroom's runners hand
to classroom-resources/autograding-grading-reporter (base64 of {"version",
"status", "max_score", "tests": [{"name", "status", "score", "message", ...}]};
the reporter adds up the tests' scores and posts "Points S/MAX"). The scores
are sheen's, partial credit included: nothing is graded here."""
import base64
import json
import sys


def main():
    grade = json.load(open(sys.argv[1], encoding="utf-8"))
    tests = []
    for t in grade["tasks"]:
        passed = t["status"] == "pass"
        tests.append({
            "name": f"Task {t['task']}",
            "status": "pass" if passed else "fail",
            "score": t["score"],
            "message": t.get("reason", ""),
            "test_code": "sheen grade",
            "filename": "",
            "line_no": 0,
            "duration": 0,
        })
    result = {
        "version": 1,
        "status": "pass" if all(t["status"] == "pass" for t in tests) else "fail",
        "max_score": 10 * len(tests),
        "tests": tests,
    }
    print("result=" + base64.b64encode(json.dumps(result).encode()).decode())


main()
