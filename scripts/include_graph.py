#!/usr/bin/env python3
"""The folder-level include arrows of src/ and include/iceplan/, checked against the stages.

usage: scripts/include_graph.py [SOURCE_DIR]

Each stage is a library of CMakeLists.txt (iceplan_add_stage) that links only the stages it
DEPENDS on; the linker refuses a call upwards, but not an include of a header whose code needs
none (types, inline functions). This script refuses those too. It prints every arrow between
folders, with how many includes make it, and exits 1 when an include goes to a stage that is not
below its own, when the CLI includes another folder's private header, or when headers include
each other in a circle.

A folder of src/ is the stage of its name; the files at the top of src/ are `support`. A public
header belongs to the lowest stage that defines or needs it (PUBLIC_HEADERS): types that several
stages share sit at the level of their lowest user.
"""
import collections
import pathlib
import re
import sys

PUBLIC_HEADERS = {
    "errors.hpp": "support",
    "exit_codes.hpp": "support",
    "geo.hpp": "geo",
    "mesh.hpp": "scenario",
    "scenario.hpp": "scenario",
    "dynamics.hpp": "model",
    "simulate.hpp": "model",
    "report.hpp": "model",
    # The plan and the tour it started from: made by nlp/ and route/, read by the model's
    # rollout and yardstick.
    "solution.hpp": "model",
    "team.hpp": "model",
    "route_types.hpp": "model",
    "route.hpp": "route",
    "solve.hpp": "nlp",
    "writers.hpp": "output",
    "summary.hpp": "output",
    "batch.hpp": "batch",
    "mpc.hpp": "mpc",
    "export.hpp": "export",
}
CLI = "cli"  # the executable: above every stage, and limited to their public headers
INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]+"([^"]+)"', re.MULTILINE)


def stages_of(cmake_text):
    """{stage: [stages it DEPENDS on]} from the iceplan_add_stage calls, in their order."""
    stages = {}
    for call in re.finditer(r"iceplan_add_stage\(([^)]*)\)", cmake_text):
        words = re.sub(r"#[^\n]*", "", call.group(1)).split()
        name, deps, keyword = words[0], [], None
        for word in words[1:]:
            if word.isupper():
                keyword = word
            elif keyword == "DEPENDS":
                deps.append(word)
        stages[name] = deps
    return stages


def below(stages):
    """{stage: every stage it links, directly or through others}; exits on a circle."""
    closure = {}

    def visit(stage, path):
        if stage in path:
            sys.exit("include_graph: the stages depend in a circle: " + " -> ".join(path + [stage]))
        if stage not in closure:
            found = set()
            for dep in stages.get(stage, []):
                if dep not in stages:
                    sys.exit(f"include_graph: stage {stage} DEPENDS on {dep}, which is no stage")
                found |= {dep} | visit(dep, path + [stage])
            closure[stage] = found
        return closure[stage]

    for stage in stages:
        visit(stage, [])
    return closure


def stage_of(path, root):
    rel = path.relative_to(root)
    if rel.parts[0] == "include":
        return PUBLIC_HEADERS.get(rel.name)
    if len(rel.parts) == 2:
        return "support"
    return rel.parts[1]


def resolve(name, root):
    for candidate in (root / "include" / name, root / "src" / name):
        if candidate.is_file():
            return candidate
    return None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    root = root.resolve()
    stages = stages_of((root / "CMakeLists.txt").read_text())
    if not stages:
        sys.exit("include_graph: CMakeLists.txt has no iceplan_add_stage")
    floors = below(stages)
    order = list(stages) + [CLI]
    files = sorted(p for d in ("src", "include") for p in (root / d).rglob("*")
                   if p.suffix in (".cpp", ".hpp"))

    problems = []
    arrows = collections.Counter()
    graph = {}
    for path in files:
        own = stage_of(path, root)
        rel = path.relative_to(root)
        if own is None:
            problems.append(f"{rel}: a public header with no stage (PUBLIC_HEADERS)")
            continue
        if own not in stages and own != CLI:
            problems.append(f"{rel}: folder {own} is no stage of CMakeLists.txt")
            continue
        text = path.read_text()
        graph[path] = []
        for match in INCLUDE.finditer(text):
            line = text.count("\n", 0, match.start()) + 1
            target = resolve(match.group(1), root)
            if target is None:
                problems.append(f"{rel}:{line}: {match.group(1)} is no file of src/ or include/")
                continue
            graph[path].append(target)
            theirs = stage_of(target, root)
            if theirs is None or theirs == own:
                continue
            arrows[(own, theirs)] += 1
            public = target.is_relative_to(root / "include")
            if own == CLI:
                if not public and theirs != "support":
                    problems.append(f"{rel}:{line}: the CLI includes {match.group(1)}, "
                                    f"a private header of {theirs}/")
            elif theirs not in floors[own]:
                problems.append(f"{rel}:{line}: {own} includes {match.group(1)} of {theirs}, "
                                f"which {own} does not link")

    # Headers in a circle: #pragma once hides it, and whichever is read first decides what the
    # other sees.
    state = {}

    def visit(path, stack):
        state[path] = "open"
        for target in graph.get(path, []):
            if state.get(target) == "open":
                circle = stack[stack.index(target):] + [target]
                problems.append("a circle of includes: " + " -> ".join(
                    str(p.relative_to(root)) for p in circle))
            elif target not in state:
                visit(target, stack + [target])
        state[path] = "done"

    for path in graph:
        if path not in state:
            visit(path, [path])

    for stage in order:
        out = sorted(((theirs, n) for (own, theirs), n in arrows.items() if own == stage),
                     key=lambda item: order.index(item[0]))
        links = ", ".join(f"{theirs} ({n})" for theirs, n in out) or "-"
        print(f"{stage:>9} -> {links}")
    for problem in problems:
        print("include_graph: " + problem, file=sys.stderr)
    print(f"include_graph: {len(problems)} arrows back or circles", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
