#!/usr/bin/env python3
"""Parses a JUnit XML file with Python's xml.etree (an independent XML parser) and prints
{"tests", "failures", "cases": [{"name", "failure"}]} as JSON; the suite counts must agree
with the test cases."""
import json
import sys
import xml.etree.ElementTree as ET

root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "testsuites", root.tag
suites = root.findall("testsuite")
cases = []
for s in suites:
    cs = s.findall("testcase")
    assert int(s.get("tests")) == len(cs)
    assert int(s.get("failures")) == sum(1 for c in cs if c.find("failure") is not None)
    for c in cs:
        f = c.find("failure")
        cases.append({"name": c.get("name"), "failure": None if f is None else f.text})
failures = sum(1 for c in cases if c["failure"] is not None)
assert int(root.get("tests")) == len(cases) and int(root.get("failures")) == failures
print(json.dumps({"tests": len(cases), "failures": failures, "cases": cases}))
