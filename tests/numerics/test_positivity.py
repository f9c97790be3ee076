"""Positivity of the SSP-RK2 KT scheme for small wet/dry thresholds h_dry (numerics.driver, module doc).

Before the stage-2 check of :meth:`thesislib.numerics.driver.Solver.step`, avalanche2d with
h_dry = 1e-7 m went negative: on the 250 x 75 grid min h = -0.59 mm at t = 0.26 s, on a 40 x 8
grid min h = -0.028 m at t = 8.98 s and -42 m at t = 18.0 s, with a volume budget that still balanced.
The bound is the forward-Euler one, h >= 0 for every h_dry > 0 (exact arithmetic)."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from thesislib.models.avalanche2d import Avalanche2DParams, make_solver


def _run(t_end, h_dry, **grid):
    p = Avalanche2DParams.from_dict(dict(material="sand", zeta_deg=32.0, Lx=2.5, Ly=0.3, h_dry=h_dry,
                                         t_end=t_end, schedule_gs=[[0, 85]], **grid))
    s = make_solver(p)
    q = p.qm_at(0.0) / p.material.rho
    hmin = np.inf
    while s.t < t_end:
        s.step(qsrc=q, dt_limit=t_end - s.t)
        hmin = min(hmin, float(s.get_state()[0].min()))
    return s, q, hmin


@pytest.mark.parametrize("h_dry", [1e-7, 1e-12])
def test_coarse_grid_stays_non_negative(h_dry):
    s, q, hmin = _run(9.5, h_dry, nx=40, ny=8, R=0.13, x0=0.3)
    assert hmin >= 0.0
    # the budget: everything supplied is on the chute or left it (round-off)
    assert s.volume() == pytest.approx(s.inflow_volume - s.outflow_volume, rel=1e-12, abs=1e-15)
    assert s.inflow_volume == pytest.approx(9.5 * q * s._src_integral, rel=1e-12)
    assert s.binding["positivity"] >= 1  # the check fired (the old code went negative here)


def test_default_like_grid_stays_non_negative():
    s, _, hmin = _run(0.4, 1e-7, nx=250, ny=75)
    assert hmin >= 0.0
    assert s.binding["positivity"] >= 1


def test_thesis_threshold_is_unchanged():
    """h_dry = 1e-5 m (thesis, ch. 3 section 4.1): the stage-2 check never shortens a step here."""
    s, _, hmin = _run(9.5, 1e-5, nx=40, ny=8, R=0.13, x0=0.3)
    assert hmin >= 0.0
    assert s.binding["positivity"] == 0


def test_a_redone_step_is_the_step_of_the_shorter_dt():
    """A step redone by the positivity check gives bit for bit the step taken directly with the
    shorter dt (U^n, its primitives and the clock are restored before the retry)."""
    p = Avalanche2DParams.from_dict(dict(material="sand", zeta_deg=32.0, Lx=2.5, Ly=0.3, h_dry=1e-7, t_end=9.5,
                                         schedule_gs=[[0, 85]], nx=40, ny=8, R=0.13, x0=0.3))
    s = make_solver(p)
    q = p.qm_at(0.0) / p.material.rho
    checked = 0
    while s.t < 9.5 and checked < 3:
        before = copy.deepcopy(s)
        dt, reason = s.step(qsrc=q, dt_limit=9.5 - s.t)
        if reason != "positivity":
            continue
        dt2, reason2 = before.step(qsrc=q, dt_limit=dt)
        assert dt2 == dt and reason2 == "event"
        for a, b in zip(s.get_state(), before.get_state()):
            assert np.array_equal(a, b)
        assert (s.t, s.inflow_volume, s.outflow_volume) == (before.t, before.inflow_volume, before.outflow_volume)
        checked += 1
    assert checked == 3
