#!/usr/bin/env python3
"""check_junit.py FILE [--failing N] [--cases N]: the counting rules xmllint's
schema check cannot state (tests/report/junit.xsd): every <testsuite>'s and
the root's tests/failures equal the cases and <failure>s under them, every
[[ATTACHMENT|path]] names a file that exists; and, if given, the number of
cases and failing cases. Exits 1 with one line on the first broken rule."""
import os
import re
import sys
import xml.etree.ElementTree as ET


def fail(what):
    print(f"FAIL: {sys.argv[1]}: {what}", file=sys.stderr)
    sys.exit(1)


def main():
    args = sys.argv[1:]
    root = ET.parse(args[0]).getroot()
    want = dict(zip(args[1::2], args[2::2]))
    cases = failures = 0
    for suite in root.iter("testsuite"):
        k = suite.findall("testcase")
        f = [c for c in k if c.find("failure") is not None]
        if int(suite.get("tests")) != len(k) or int(suite.get("failures")) != len(f):
            fail(f"suite {suite.get('name')}: tests/failures {suite.get('tests')}/{suite.get('failures')}, "
                 f"has {len(k)}/{len(f)}")
        cases += len(k)
        failures += len(f)
        for c in k:
            out = c.findtext("system-out") or ""
            for path in re.findall(r"\[\[ATTACHMENT\|(.*?)\]\]", out):
                if not os.path.isfile(path):
                    fail(f"{c.get('name')}: attachment {path} does not exist")
    if int(root.get("tests")) != cases or int(root.get("failures")) != failures:
        fail(f"testsuites: tests/failures {root.get('tests')}/{root.get('failures')}, has {cases}/{failures}")
    if "--cases" in want and cases != int(want["--cases"]):
        fail(f"{cases} testcases, want {want['--cases']}")
    if "--failing" in want and failures != int(want["--failing"]):
        fail(f"{failures} failures, want {want['--failing']}")


main()
