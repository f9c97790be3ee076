"""Steady axisymmetric cone solutions (thesislib.models.cone_steady): analytic limits, the time-dependent model."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thesislib import friction as fr
from thesislib.materials import GLASS_CONE
from thesislib.models import cone
from thesislib.models import cone_steady as cs

M = GLASS_CONE


def test_flow_rule_onset_is_the_uniform_flow_at_beta_star():
    Q = 20e-6
    r_eq = cs.flow_rule_onset(Q)
    gc = M.g * math.cos(M.zeta)
    hs = float(fr.h_flow_rule(M, M.beta_star))
    # mu_D(h*, beta*) = tan zeta (steady uniform flow) and r h u = Q/(2 pi cos zeta) (4.1)-(4.2)
    assert float(fr.mu_dynamic(hs, M.beta_star, M)) == pytest.approx(math.tan(M.zeta), rel=1e-13)
    assert 2 * math.pi * math.cos(M.zeta) * r_eq * hs * M.beta_star * math.sqrt(gc * hs) == pytest.approx(Q, rel=1e-13)
    assert cs.flow_rule_onset(2 * Q) == pytest.approx(2 * r_eq, rel=1e-13)  # proportional to Q


def test_onset_shift_tends_to_the_first_order_correction():
    """Far down a large cone the manifold is the flow rule (h ~ r^{-2/5}, u ~ r^{-3/5}) corrected at first
    order in h/r: mu_D = tan zeta + (h/r)(2 + 3 Fr^2)/5 (inertia, pressure gradient, hoop stress), which
    moves the onset by the constant r* - r_eq = (3/10)(2 + 3 beta*^2) / |d mu_D/dh (h*, beta*)|
    (r ~ h^{-3/2} at fixed Fr).  The remainder is O(1/r): ten times Q, about ten times smaller."""
    t = math.tan(M.zeta)
    gam = (M.mu2 - t) / (t - M.mu1)  # h* beta/(L beta*) on the flow rule
    dmu_dh = (M.mu2 - M.mu1) * (M.beta / (M.L * M.beta_star)) / (1 + gam) ** 2
    delta = 0.3 * (2 + 3 * M.beta_star**2) / dmu_dh
    gaps = [cs.inviscid(Q).r_star - cs.flow_rule_onset(Q) - delta for Q in (370e-6, 3700e-6)]
    assert abs(gaps[0]) < 0.01 * delta
    assert abs(gaps[1]) < 0.2 * abs(gaps[0])


def test_manifold_independent_of_the_start_and_viscous_close_to_inviscid():
    a = cs.inviscid(20e-6)
    v = cs.viscous(20e-6)
    assert abs(a.r_star_check - a.r_star) < 1e-6
    assert abs(v.r_star_check - v.r_star) < 1e-6
    # the gate state (4.3) is the viscous solution's boundary value; the manifold is subcritical
    assert v.Fr[0] == pytest.approx(1.0, rel=1e-8)
    assert a.Fr[0] < 1.0
    q = 20e-6 / (2 * math.pi * math.cos(M.zeta))
    np.testing.assert_allclose(v.r * v.h * v.u, q, rtol=1e-12)  # steady mass conservation (4.1)
    # the viscous stress is a small perturbation of the onset (ch. 4 section 3): well below a grain (0.2 mm)
    assert abs(v.r_star - a.r_star) < 2e-5


def test_steady_solution_is_the_time_dependent_late_state():
    """Q = 37 cm^3/s on a cone cut at 250 mm, inside the onset radius (~350 mm): the time-dependent viscous
    model (gate 4.3, outflow at the rim) settles on the viscous steady solution."""
    p = cone.ConeParams(Q=37e-6, Lr=0.25, nr=500, t_end=10.0)
    d = cone.run(p, progress=False)
    v = cs.viscous(37e-6)
    a = cs.inviscid(37e-6)
    r = d["r"]
    sel = (r > 0.095) & (r < 0.2)  # away from the gate layer (~ 1 mm) and the rim's outflow ghost cells
    u = d["final_hu"][sel] / d["final_h"][sel]
    err_v = np.max(np.abs(u / np.interp(r[sel], v.r, v.u) - 1))
    err_a = np.max(np.abs(u / np.interp(r[sel], a.r, a.u) - 1))
    assert err_v < 1e-4
    assert err_a > 5 * err_v  # the comparison resolves the viscous terms (their effect here ~ 3e-5)
    assert v.r_star > p.Lr


def test_bad_flux():
    with pytest.raises(ValueError, match="volume flux Q"):
        cs.inviscid(-1.0)
