"""Chapter 4 beyond the thesis: the finger measurements of the 2-D runs (thesislib.analysis.ch04_cone2d)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from thesislib.analysis import ch04_cone2d as c2


def test_azimuthal_runs_are_periodic():
    m = np.array([1, 1, 0, 0, 1, 1, 1, 0, 1], bool)  # the run 8, 0, 1 wraps round the seam
    assert sorted(c2.azimuthal_runs(m).tolist()) == [3, 3]
    assert c2.azimuthal_runs(np.ones(5, bool)).tolist() == [5]
    assert c2.azimuthal_runs(np.zeros(5, bool)).size == 0


def test_fingers_on_a_circle():
    nt, r, dth = 64, 0.4, 2 * math.pi * math.cos(0.5) / 64
    h = np.zeros(nt)
    for k in range(8):  # 8 fingers of 3 cells, one straddling the seam
        h[(8 * k + np.arange(-1, 2)) % nt] = 1e-3
    hu = np.where(h > 0, 1e-5, 0.0)
    f = c2.fingers_at(h, hu, np.zeros(nt), r, dth, 2e-4)
    assert f["n"] == 8
    assert f["width"] == pytest.approx(3 * r * dth, rel=1e-14)
    assert f["spacing"] == pytest.approx(nt * r * dth / 8, rel=1e-14)
    # a static levee cell beside each finger: wet, not flowing
    h2 = h.copy()
    h2[(8 * np.arange(8) + 2) % nt] = 1e-3
    f2 = c2.fingers_at(h2, hu, np.zeros(nt), r, dth, 2e-4)
    assert f2["n"] == 8 and f2["wet_width"] == pytest.approx(4 * r * dth, rel=1e-14)


def test_adjustment_region():
    prof = pd.DataFrame({"r": np.arange(10) * 0.01 + 0.2, "n": [0, 3, 9, 14, 16, 18, 19, 18, 19, 19]})
    a = c2.adjustment(prof, 0.2, 0.29)
    assert a["n_bottom"] == 19 and a["r_settled"] == pytest.approx(0.25)  # n within 1 of 19 from r = 0.25 on
