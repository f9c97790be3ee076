"""Write the reference arrays of every case in ``cases.py`` (run once, before a refactor).

    NUMBA_NUM_THREADS=1 python tests/reference/make_reference.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from cases import CASES  # noqa: E402

if __name__ == "__main__":
    names = sys.argv[1:] or list(CASES)
    for name in names:
        arrays = CASES[name]()
        np.savez_compressed(HERE / f"{name}.npz", **arrays)
        print(name, {k: v.shape for k, v in arrays.items()})
