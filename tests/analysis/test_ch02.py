"""Chapter 2 analysis: the dam-break comparison (thesislib.analysis.ch02)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thesislib.analysis import ch02 as an2
from thesislib.models import dambreak as db


def test_ritter_comparison_measures_l1_of_h():
    """A run's own frames: the L1 norm equals sum |h - h_exact| dx; a field offset by delta over the
    whole domain [0, L] has L1 = delta L exactly (independent of the solution)."""
    p = db.DamBreakParams(nx=200, t_end=0.3, output_times=(0.1, 0.3), h_dry=1e-8)
    d = db.run(p)
    cmp = an2.ritter_comparison(d)
    he = np.array([db.ritter(p.grid(), t, h0=p.h0, x_dam=p.x_dam, g=p.g)[0] for t in (0.1, 0.3)])
    assert np.array_equal(cmp["h_exact"], he)
    assert cmp["l1"] == pytest.approx(np.sum(np.abs(d["h"] - he), axis=1) * p.dx, rel=1e-14)
    assert np.all(cmp["l1_rel"] < 2.5e-3)  # 200 cells (first order: 2.0e-3 h0 L measured at t = 0.5 s)
    assert cmp["x_front"] == pytest.approx(p.x_dam + 2 * math.sqrt(p.g * p.h0) * np.array([0.1, 0.3]), rel=1e-15)
    delta = 1e-4
    shifted = dict(d, h=he + delta)
    assert an2.ritter_comparison(shifted)["l1"] == pytest.approx([delta * p.L] * 2, rel=1e-12)


def test_inputs_name_the_run_only_when_configured():
    cfg = {"ch02": {"simulations": {"runs": {"ritter": {"t_end": 0.5}}}}}
    assert an2.inputs(cfg) == ["results/ch02/dambreak/ritter.nc"]
    assert an2.inputs({}) == []
