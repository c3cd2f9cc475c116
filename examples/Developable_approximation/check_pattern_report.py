#!/usr/bin/env python3
"""Checks the pattern of a --report file: every piece with its number (1 to N, each once), its
sheet (among the sheets used), its rotation in degrees and its translation (finite numbers).
Prints "pattern report: N pieces placed" on success; exits non-zero otherwise.

Usage: check_pattern_report.py REPORT.json"""
import json
import math
import sys

pattern = json.load(open(sys.argv[1]))["pattern"]
pieces = pattern["pieces"]
numbers = sorted(p["number"] for p in pieces)
assert numbers == list(range(1, len(pieces) + 1)), numbers
for p in pieces:
    assert 0 <= p["sheet"] < pattern["sheets"], p
    assert math.isfinite(p["rotation_degrees"]) and all(math.isfinite(t) for t in p["translation"]), p
print("pattern report: %d pieces placed" % len(pieces))
