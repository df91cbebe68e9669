#!/usr/bin/env python3
"""The include structure the code keeps (docs/solver-design.md, "Layers"): the file formats are
clients of the public ABI (kj.h and their own files only, nothing of src/ or capi/), and the
folders of src/ include each other without a cycle. Prints each violation; exits 1 if any."""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)


def includes(root, folder):
    """(file, included file) for every quoted include of the sources under `folder`, as paths from `root`."""
    for directory, _, names in os.walk(os.path.join(root, folder)):
        for name in sorted(names):
            if not name.endswith((".cpp", ".hpp", ".h")):
                continue
            path = os.path.join(directory, name)
            with open(path, encoding="utf-8") as source:
                text = source.read()
            for target in INCLUDE.findall(text):
                resolved = os.path.normpath(os.path.join(directory, target))
                if not os.path.exists(resolved):
                    resolved = os.path.join(root, "include", target)  # the public header, by its include path
                yield os.path.relpath(path, root), os.path.relpath(resolved, root)


def folder_cycles(edges):
    """The folders that include each other in a loop: each strongly connected group of more than one
    folder of the graph {folder: {folders it includes}} (Tarjan's algorithm), sorted."""
    index, low, stack, on_stack, groups = {}, {}, [], set(), []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for nxt in sorted(edges.get(node, ())):
            if nxt not in index:
                visit(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            group = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                group.append(member)
                if member == node:
                    break
            if len(group) > 1:
                groups.append(sorted(group))

    for start in sorted(set(edges) | {b for targets in edges.values() for b in targets}):
        if start not in index:
            visit(start)
    return sorted(groups)


def main(root):
    problems = []
    for source, target in includes(root, "formats"):
        if not (target.startswith("formats/") or target == "include/kinematic_joints/kj.h"):
            problems.append(f"{source} includes {target}: the file formats use kj.h and their own files only")
    edges = {}
    for source, target in includes(root, "src"):
        a, b = source.split("/")[1], target.split("/")
        if b[0] != "src":
            problems.append(f"{source} includes {target}: the core includes nothing outside src/")
            continue
        if b[1] != a:
            edges.setdefault(a, set()).add(b[1])
    for group in folder_cycles(edges):
        problems.append("src/ folders include each other in a loop: " + ", ".join(group))
    for problem in problems:
        print(problem)
    if not problems:
        print("ok: formats/ uses kj.h only; src/ folders: " +
              ", ".join(f"{a} -> {' '.join(sorted(b))}" for a, b in sorted(edges.items())))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
