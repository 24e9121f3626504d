#!/usr/bin/env python3
"""check_pngs.py PNG...: exit 1, one line per bad file, unless every PNG is non-empty, readable
and not blank (more than one colour). Shared by the figure-script tests."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

bad = 0
for path in sys.argv[1:]:
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        print(f"{path}: missing or empty")
        bad += 1
        continue
    try:
        img = mpimg.imread(path)
    except Exception as exc:
        print(f"{path}: not a readable PNG: {exc}")
        bad += 1
        continue
    px = img.reshape(-1, img.shape[-1]) if img.ndim == 3 else img.reshape(-1, 1)
    if len(np.unique(px, axis=0)) < 2:
        print(f"{path}: blank (one colour)")
        bad += 1
sys.exit(1 if bad else 0)
