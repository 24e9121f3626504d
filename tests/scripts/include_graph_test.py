#!/usr/bin/env python3
"""scripts/include_graph.py on small trees: it passes a layered one and names each arrow back.

usage: include_graph_test.py SOURCE_DIR
"""
import pathlib
import subprocess
import sys
import tempfile

CMAKE = """
iceplan_add_stage(support SOURCES src/text.cpp)
iceplan_add_stage(scenario SOURCES src/scenario/a.cpp DEPENDS support)
iceplan_add_stage(model SOURCES src/model/b.cpp
  DEPENDS scenario  # a comment between the words
  LIBRARIES yaml-cpp)
"""


def tree(root, files):
    (root / "CMakeLists.txt").write_text(CMAKE)
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def run(script, files):
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        tree(root, files)
        done = subprocess.run([sys.executable, script, str(root)], capture_output=True, text=True)
        return done.returncode, done.stdout + done.stderr


def expect(what, ok, output):
    if not ok:
        print(f"FAIL: {what}\n{output}")
    return ok


def main():
    script = str(pathlib.Path(sys.argv[1]) / "scripts" / "include_graph.py")
    layered = {
        "src/text.hpp": "",
        "src/scenario/a.hpp": '#include "text.hpp"\n',
        "src/scenario/a.cpp": '#include "scenario/a.hpp"\n',
        "src/model/b.cpp": '#include "scenario/a.hpp"\n#include "iceplan/dynamics.hpp"\n',
        "include/iceplan/dynamics.hpp": '#include "iceplan/scenario.hpp"\n',
        "include/iceplan/scenario.hpp": "",
        "src/cli/main.cpp": '#include "iceplan/dynamics.hpp"\n#include "text.hpp"\n',
    }
    good = True
    code, out = run(script, layered)
    good &= expect("a layered tree passes", code == 0 and "model -> scenario (2)" in out, out)

    upward = dict(layered)
    upward["src/scenario/a.cpp"] = '#include "scenario/a.hpp"\n\n#include "iceplan/dynamics.hpp"\n'
    code, out = run(script, upward)
    good &= expect("an include upwards fails, naming file, line and header",
                   code == 1 and "src/scenario/a.cpp:3: scenario includes iceplan/dynamics.hpp"
                   " of model" in out, out)

    private = dict(layered)
    private["src/cli/main.cpp"] = '#include "scenario/a.hpp"\n'
    code, out = run(script, private)
    good &= expect("the CLI including a private header fails",
                   code == 1 and "a private header of scenario/" in out, out)

    circle = dict(layered)
    circle["src/scenario/a.hpp"] = '#include "scenario/c.hpp"\n'
    circle["src/scenario/c.hpp"] = '#include "scenario/a.hpp"\n'
    code, out = run(script, circle)
    good &= expect("headers in a circle fail",
                   code == 1 and "a circle of includes: src/scenario/a.hpp -> src/scenario/c.hpp"
                   " -> src/scenario/a.hpp" in out, out)

    unknown = dict(layered)
    unknown["include/iceplan/new.hpp"] = ""
    code, out = run(script, unknown)
    good &= expect("a public header with no stage fails",
                   code == 1 and "include/iceplan/new.hpp: a public header with no stage" in out,
                   out)
    return 0 if good else 1


if __name__ == "__main__":
    sys.exit(main())
