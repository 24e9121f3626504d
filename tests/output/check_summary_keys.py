#!/usr/bin/python3
"""Every summary.json key that scripts/summary_keys.py names is one iceplan writes.

    check_summary_keys.py OUTDIR...

OUTDIR: output directories that iceplan solve and iceplan mpc have just written (the ctest
fixtures). A key counts as written when it is at its place (summary_keys' PATH) in the
summary.json of at least one of them; keys of one command only are found in that command's.
"""

import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import summary_keys  # noqa: E402


def key_paths(value, path=""):
    """{(path of an object, key)} of every key in `value`; list entries are "<list>[]"."""
    found = set()
    if isinstance(value, dict):
        for key, child in value.items():
            found.add((path, key))
            found |= key_paths(child, key if not path else path + "." + key)
    elif isinstance(value, list):
        for child in value:
            found |= key_paths(child, path + "[]")
    return found


def main(out_dirs):
    if not out_dirs:
        print(__doc__, file=sys.stderr)
        return 2
    written = set()
    for out_dir in out_dirs:
        with open(os.path.join(out_dir, summary_keys.FILE), encoding="utf-8") as f:
            written |= key_paths(json.load(f))
    missing = [(obj.__name__, obj.PATH, name)
               for obj in summary_keys.OBJECTS for name in summary_keys.names(obj)
               if (obj.PATH, name) not in written]
    for cls, path, name in missing:
        print(f"scripts/summary_keys.py: {cls}: {name!r} (in {path or 'the top level'}) is not "
              f"written by iceplan (src/output/summary_json.cpp) in {', '.join(out_dirs)}")
    count = sum(len(summary_keys.names(obj)) for obj in summary_keys.OBJECTS)
    if not missing:
        print(f"all {count} keys of scripts/summary_keys.py are written by iceplan")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
