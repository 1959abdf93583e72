#!/usr/bin/env python3
"""The `layering` test: every #include "..." in the sources points down the target graph.

Each folder below is one unit (one CMake target, docs/architecture.md "Targets"); a file
may include headers of its own unit and of every unit its unit depends on, directly or
through others. Anything else (an include up or sideways) is reported as
    file:line: UNIT -> UNIT (#include "path") is not in the graph
and the test fails. Usage: check_layering.py SOURCE_DIR
"""
import os
import re
import sys

# The folders, longest prefix first where they nest, and their unit.
UNITS = [
    ("experiments/io/", "io"),
    ("experiments/method/", "method"),
    ("experiments/api/", "api"),
    ("experiments/sweep/", "sweep"),
    ("experiments/report/", "report"),
    ("experiments/reproduce/", "reproduce"),
    ("experiments/cli/", "cli"),
    ("experiments/bench/", "bench"),
    ("core/", "core"),
    ("solvers/", "solvers"),
    ("autodiff/", "autodiff"),
    ("domains/", "domains"),
    ("python/", "python"),
]

# The direct dependencies of each unit, as the CMake targets declare them
# (rdfl_core, rdfl_solvers, rdfl_autodiff, rdfl_domains, rdfl_io, rdfl_method, rdfl_api,
# rdfl_sweep, rdfl_report, rdfl_reproduce, rdfl_cli; bench/ executables; python/ _rdfl).
GRAPH = {
    "core": [],
    "solvers": ["core"],
    "autodiff": ["core", "solvers"],
    "domains": ["core", "autodiff"],
    "io": ["core"],
    "method": ["io", "domains", "autodiff", "solvers", "core"],
    "api": ["method"],
    "sweep": ["method"],
    "report": ["method"],
    "reproduce": ["sweep", "report"],
    "cli": ["api", "sweep", "report", "reproduce"],
    "bench": ["api"],
    "python": ["api", "sweep"],
}

SCANNED = ["core", "autodiff", "solvers", "domains", "experiments", "python"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def unit_of(path):
    for prefix, unit in UNITS:
        if path.startswith(prefix):
            return unit
    return None


def reachable(unit):
    seen, todo = set(), [unit]
    while todo:
        for dep in GRAPH[todo.pop()]:
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return seen


def main(root):
    allowed = {unit: reachable(unit) | {unit} for unit in GRAPH}
    bad = []
    unplaced = []
    for top in SCANNED:
        for folder, _, names in os.walk(os.path.join(root, top)):
            for name in sorted(names):
                if not name.endswith((".cc", ".h")):
                    continue
                path = os.path.relpath(os.path.join(folder, name), root)
                unit = unit_of(path)
                if unit is None:
                    unplaced.append(path)
                    continue
                with open(os.path.join(root, path), encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = m.group(1)
                        # A quoted include names a path from the source root, else one
                        # beside the including file; a generated header (neither) is skipped.
                        if not os.path.exists(os.path.join(root, target)):
                            beside = os.path.normpath(os.path.join(os.path.dirname(path), target))
                            if not os.path.exists(os.path.join(root, beside)):
                                continue
                            target = beside
                        to = unit_of(target)
                        if to is None or to not in allowed[unit]:
                            bad.append(f'{path}:{number}: {unit} -> {to or target} (#include "{m.group(1)}") '
                                       f"is not in the graph")
    for path in unplaced:
        print(f"{path}: in no unit of test/check_layering.py (a loose file in experiments/?)", file=sys.stderr)
    for line in bad:
        print(line, file=sys.stderr)
    return 1 if bad or unplaced else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
