#!/usr/bin/env python3
"""Reads an abidiff report on stdin; exits 0 when every change it lists is one the ABI rules allow
(docs/c-api.md): new calls, and fields appended at the end of a struct that grows. Anything else (a
call removed, a field moved, retyped, renamed or removed, a parameter changed) is printed and exits 1."""
import re
import sys

ALLOWED = [
    r"Functions changes summary: 0 Removed, \d+ Changed(?: \(\d+ filtered out\))?, \d+ Added functions?",
    r"Variables changes summary: 0 Removed, \d+ Changed(?: \(\d+ filtered out\))?, \d+ Added variables?",
    r"\d+ Added functions?:",
    r"\[A\] '.*'.*",
    r"\d+ functions? with some indirect sub-type changes?:",
    r"\[C\] '.*' has some indirect sub-type changes:",
    r"parameter \d+ of type '.*' has sub-type changes:",
    r"in pointed to type '.*':",
    r"underlying type '.*' changed:",
    r"\d+ data member insertions?:",
]
SIZE = re.compile(r"type size changed from (\d+) to (\d+) \(in bits\)")
INSERTED = re.compile(r"'.*', at offset (\d+) \(in bits\)")

problems = []
old_size = None
for raw in sys.stdin:
    line = raw.strip()
    if not line or any(re.fullmatch(p, line) for p in ALLOWED):
        continue
    size = SIZE.fullmatch(line)
    if size and int(size.group(2)) > int(size.group(1)):
        old_size = int(size.group(1))
        continue
    inserted = INSERTED.fullmatch(line)
    if inserted and old_size is not None and int(inserted.group(1)) >= old_size:
        continue
    problems.append(line)
if problems:
    print("not an addition:")
    for p in problems:
        print("  " + p)
    sys.exit(1)
