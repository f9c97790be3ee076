"""Refactoring guard: every model reproduces, bit for bit, the small reference runs
committed before the architecture refactor (``tests/reference/``).

The reference arrays were written by ``tests/reference/make_reference.py`` at commit
9463bfc with one numba thread; the runs here use one thread too
(``numba.set_num_threads(1)``), so the comparison is exact (``np.array_equal``)."""

from __future__ import annotations

import sys
from pathlib import Path

import numba
import numpy as np
import pytest

REF = Path(__file__).resolve().parent / "reference"
sys.path.insert(0, str(REF))

from cases import CASES  # noqa: E402


@pytest.mark.parametrize("name", sorted(CASES))
def test_reference_run_is_bit_identical(name):
    ref_file = REF / f"{name}.npz"
    with np.load(ref_file) as z:
        ref = {k: z[k] for k in z.files}
    old = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        got = CASES[name]()
    finally:
        numba.set_num_threads(old)
    assert sorted(got) == sorted(ref), f"{name}: arrays {sorted(got)} != reference {sorted(ref)}"
    for k in ref:
        assert got[k].shape == ref[k].shape, f"{name}/{k}: shape {got[k].shape} != {ref[k].shape}"
        with np.errstate(invalid="ignore"):
            diff = np.abs(got[k] - ref[k])
        assert np.array_equal(got[k], ref[k], equal_nan=True), (
            f"{name}/{k}: not bit-identical to the reference (max |diff| {np.nanmax(diff) if diff.size else 0:.3e})")
    # the reference runs are not trivial: something moved
    assert any(np.any(v != 0) for v in ref.values())
