"""Chapter 4: the axisymmetric cone model, the gate condition and the finger number."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from thesislib import fingering as fg
from thesislib import friction as fr
from thesislib.materials import GLASS_CONE, deg
from thesislib.models import cone

M = GLASS_CONE
P = fr.friction_params(M)


# ---------------------------------------------------------------- gate (4.1)-(4.3)
@pytest.mark.parametrize("Q,Fr", [(37e-6, 1.0), (10e-6, 1.0), (20e-6, 2.5)])
def test_gate_state_froude_and_flux(Q, Fr):
    h, u = cone.gate_state(Q, 0.085, M.zeta, M.g, Fr)
    # Fr (3.6) and the flux through the gate circle, perimeter 2 pi R cos(zeta) (4.2)
    assert u / math.sqrt(M.g * h * math.cos(M.zeta)) == pytest.approx(Fr, rel=1e-13)
    assert 2 * math.pi * 0.085 * h * u * math.cos(M.zeta) == pytest.approx(Q, rel=1e-13)
    # eliminating h: Q = 2 pi R u^3/(g Fr^2), independent of zeta
    assert 2 * math.pi * 0.085 * u**3 / (M.g * Fr**2) == pytest.approx(Q, rel=1e-13)


def test_solver_gate_inflow_is_Q():
    p = cone.ConeParams(Q=23e-6, nr=400)
    s = cone.make_solver(p)
    assert s.gate_flux() == pytest.approx(23e-6, rel=1e-14)
    assert s.rf[0] == p.R_gate  # the gate is a cell face


# ---------------------------------------------------------------- geometry (fig 4.6)
def test_developed_cone_matches_the_cone_geometry():
    zeta, slant = cone.cone_slope_from_geometry(0.4464, 0.2444)
    # the rim of the developed disk (radius = slant length) is the base circle of the cone
    assert cone.developed_cone_angle(zeta) * slant == pytest.approx(2 * math.pi * 0.4464, rel=1e-14)
    assert cone.removed_wedge_angle(zeta) + cone.developed_cone_angle(zeta) == pytest.approx(2 * math.pi)
    assert math.degrees(zeta) == pytest.approx(28.7, abs=0.05)  # the thesis quotes 28.6 deg


# ---------------------------------------------------------------- conservation
def test_mass_conserved_with_gate_inflow():
    p = cone.ConeParams(Q=37e-6, nr=500, t_end=1.5)
    r = cone.run(p, progress=False)
    i = r["info"]
    V = 2 * math.pi * math.cos(M.zeta) * float(np.sum(r["final_h"] * r["r"])) * p.dr
    assert V == pytest.approx(i["final_volume"], rel=1e-14)
    assert i["outflow_volume"] == 0.0  # the front is still far from the rim
    assert i["inflow_volume"] == pytest.approx(37e-6 * 1.5, rel=1e-12)
    assert abs(V - i["inflow_volume"]) <= 1e-13 * V


def test_mass_conserved_with_outflow_at_the_rim():
    s = cone.KTRadial(200, 1e-3, 0.05, zeta=0.3, law="none")
    s.set_gate(*cone.gate_state(20e-6, 0.05, 0.3, 9.81, 1.5))
    h0 = np.full(200, 1e-3)
    s.set_state(h0, 0.05 * h0)
    v0 = s.volume()
    s.advance(2.0)
    assert s.outflow_volume > 0.1 * v0
    # round-off of the sums over ~2000 steps, relative to the volume that went through
    throughput = v0 + s.inflow_volume + s.outflow_volume
    assert abs(s.volume() - (v0 + s.inflow_volume - s.outflow_volume)) <= 1e-12 * throughput


# ---------------------------------------------------------------- static material
def _pile_solver(h):
    s = cone.KTRadial(h.size, 5e-4, 0.1, g=M.g, zeta=M.zeta, nu=float(fr.nu(M)), law="basal", params=P)
    s.set_state(h)
    return s


def test_static_pile_stays_exactly_static():
    n = 400
    rc = 0.1 + (np.arange(n) + 0.5) * 5e-4
    x = (rc - rc.mean()) / 0.06
    # 1 mm thick mound (< h_start = 2.03 mm: mu_start(h) >= 0.5807 > tan zeta + |dh/dr| everywhere)
    h = np.where(np.abs(x) < 1, 1e-3 * (1 - x**2), 0.0)
    assert np.max(np.abs(np.gradient(h, rc))) < float(fr.mu_start(1e-3, M)) - M.tan_zeta
    s = _pile_solver(h)
    s.advance(0.5)
    assert s.nsteps > 50
    hh, mm = s.get_state()
    assert np.array_equal(hh, h)
    assert np.all(mm == 0.0)


def test_layer_thicker_than_h_start_slumps():
    # the same code must let a layer thicker than h_start (= 2.03 mm on 28.6 deg) go
    h = np.full(200, 1.2 * fr.h_start(M))
    s = _pile_solver(h)
    s.advance(0.05)
    assert np.all(s.get_state()[1][20:-20] > 0)


def test_flat_layer_feels_no_net_pressure_on_a_horizontal_plane():
    # zeta = 0, frictionless: the hoop pressure g h^2/(2 r) balances the face pressures exactly
    s = cone.KTRadial(100, 1e-3, 0.02, zeta=0.0, law="none")
    h = np.full(100, 2e-3)
    s.set_state(h)
    s._prims(s.h, s.m)
    s._fluxes(s.h)
    s._update(s.h, s.m, s.h, s.m, 0.0, 1.0, 1e-3, s._h1, s._m1)
    assert np.max(np.abs(s._m1[2:-2][1:-1])) < 1e-17  # interior cells (the rim ghost is zero-gradient)


# ---------------------------------------------------------------- analytic steady radial flow
def _steady_supercritical(r, R, hg, ug, g, zeta):
    """Frictionless inviscid steady radial flow: r h u = R hg ug (3.3), Bernoulli
    u^2/2 + g cos(zeta) h - g sin(zeta) r = const (from 3.4), supercritical branch."""
    from scipy.optimize import brentq

    K = R * hg * ug
    gc, gs = g * math.cos(zeta), g * math.sin(zeta)
    E = 0.5 * ug**2 + gc * hg - gs * R
    out = []
    for ri in r:
        f = lambda u, ri=ri: 0.5 * u * u + gc * K / (ri * u) - gs * ri - E  # noqa: E731
        uc = (gc * K / ri) ** (1 / 3)  # Fr = 1
        out.append(K / (ri * brentq(f, uc * (1 + 1e-12), 100.0, xtol=1e-15)))
    return np.array(out)


def test_frictionless_steady_radial_flow_converges_to_the_analytic_solution():
    R, L, zeta = 0.05, 0.15, 0.2
    hg, ug = cone.gate_state(30e-6, R, zeta, 9.81, 2.0)
    errs, errs_gate = [], []
    for n in (75, 150, 300):
        s = cone.KTRadial(n, L / n, R, zeta=zeta, law="none")
        s.set_gate(hg, ug)
        s.set_state(np.full(n, hg), np.full(n, hg * ug))
        s.advance(1.5)  # a few transit times L/u: steady
        e = np.abs(s.get_state()[0] - _steady_supercritical(s.rc, R, hg, ug, 9.81, zeta)) / hg
        errs.append(np.mean(e))  # L1 error
        errs_gate.append(e[0])
    assert errs[-1] < 1e-4
    # second order in L1 (observed ratios 2.9 and 3.0 per halving: the limiter clips at the boundary cell)
    assert errs[0] / errs[1] > 2.5 and errs[1] / errs[2] > 2.5
    # the cell next to the gate (one-sided closure) converges too, at a lower order
    assert errs_gate[0] > errs_gate[1] > errs_gate[2] and errs_gate[2] < 1e-2


# ---------------------------------------------------------------- run records
def test_restart_is_bit_for_bit(tmp_path):
    p = cone.ConeParams(Q=30e-6, nr=400, t_end=0.6, output_times=(0.2, 0.6))
    full = cone.run(p, progress=False)
    ck = tmp_path / "ck.npz"
    part = cone.run(p, checkpoint=ck, progress=False, stop_after_steps=300)
    assert part["interrupted"]
    rest = cone.run(p, restart=ck, progress=False)
    for k in ("h", "hu", "final_h", "diag_Fr_min", "diag_r_front", "volume"):
        assert np.array_equal(full[k], rest[k]), k
    out = tmp_path / "r.nc"
    cone.run(p, out=out, progress=False)
    d = cone.load(out)
    assert d["info"]["params"] == json.loads(json.dumps(p.to_json()))


def test_crossing_interpolates_the_level():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    rf = np.array([0.1, 0.2, 0.3, 0.4])
    f = np.array([0.5, 0.3, 0.1, 0.05])
    tc, rc, k = fg.crossing(t, rf, f, 0.2)
    assert k == 2 and tc == pytest.approx(1.5) and rc == pytest.approx(0.25)
    assert math.isnan(fg.crossing(t, rf, f, 0.01)[0])


# ---------------------------------------------------------------- number of fingers (4.4)-(4.6)
def test_finger_number_solves_4_6():
    Q, rc = 37e-6, 0.3027
    f = fg.finger_number(Q, rc, M)
    assert f.Q_finger / f.W_total == pytest.approx(Q / (2 * math.pi * rc * math.cos(M.zeta)), rel=1e-8)
    assert f.n * f.W_total == pytest.approx(2 * math.pi * rc * math.cos(M.zeta), rel=1e-8)  # (4.5)
    assert f.n * f.Q_finger == pytest.approx(Q, rel=1e-12)  # (4.4)


def test_finger_number_rejects_an_unreachable_flux():
    # per-width flux above the uniform-layer limit H u_steady(H) of any channel on this slope
    with pytest.raises(ValueError, match="no root"):
        fg.finger_number(37e-6, 0.05, M)
    with pytest.raises(ValueError, match="r_crit"):
        fg.finger_number(37e-6, -1.0, M)


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "kw,match",
    [
        ({"Q": 0.0}, "volume flux Q"),
        ({"Q": -1e-6}, "volume flux Q"),
        ({"R_gate": 0.6}, "outside the domain"),
        ({"R_gate": 0.0}, "outside the domain"),
        ({"nr": 50}, "does not resolve the gate"),
        ({"material": dataclasses.replace(M, zeta=deg(36.0))}, "zeta"),
        ({"material": dataclasses.replace(M, zeta=deg(23.0))}, "zeta"),
        ({"h_front": 1e-6}, "h_front"),
    ],
)
def test_bad_input_raises(kw, match):
    with pytest.raises(ValueError, match=match):
        cone.ConeParams(**kw).validate()


def test_bad_gate_input_raises():
    with pytest.raises(ValueError, match="volume flux Q"):
        cone.gate_state(0.0, 0.085, M.zeta)
    with pytest.raises(ValueError, match="R_gate"):
        cone.gate_state(1e-5, -0.1, M.zeta)
    with pytest.raises(ValueError, match="unknown cone parameters"):
        cone.ConeParams.from_dict({"Qx": 1})


# ---------------------------------------------------------------- planar limit and the onset record
def test_far_from_the_apex_the_radial_solver_is_the_planar_one():
    # r0 -> inf: the annulus geometry and the hoop terms vanish like dr/r, and the radial
    # solver must reproduce KT1D (same point kernels) to O(L/r0)
    from thesislib.numerics import KT1D

    n, dx = 400, 1e-3
    x = (np.arange(n) + 0.5) * dx
    h0 = 1e-3 + 1.5e-3 * np.exp(-(((x - 0.3) / 0.02) ** 2))
    kw = dict(zeta=M.zeta, nu=float(fr.nu(M)), law="basal", params=P)
    far = x > 0.15  # away from the inner boundary (zero-gradient in KT1D, an empty gate here)
    dev = {}
    for r0 in (1e2, 1e4):
        a = KT1D(n, dx, **kw)
        a.set_state(h0, 0.02 * h0)
        b = cone.KTRadial(n, dx, r0, **kw)
        b.set_state(h0, 0.02 * h0)
        for _ in range(100):
            dt, _r = a.step()
            b.step(dt_limit=dt)
        assert b.t == pytest.approx(a.t, rel=1e-12)
        ha, hb = a.get_state()[0], b.get_state()[0]
        assert np.max(np.abs(ha - h0)[far]) > 1e-4  # the mound has moved
        dev[r0] = np.max(np.abs(hb - ha)[far]) / np.max(np.abs(ha - h0)[far])
    # the geometric terms are O(L/r0): the deviation from the planar run falls like 1/r0
    assert dev[1e4] < 1e-5
    assert 50 < dev[1e2] / dev[1e4] < 200


def test_run_stops_at_the_onset_with_the_minimum_behind_the_front():
    p = cone.ConeParams(Q=30e-6, nr=1000, t_end=60.0, stop_after_crit=0.0)
    r = cone.run(p, progress=False)
    c = fg.critical_radius(r)
    f = r["diag_Fr_min"]
    assert f[-1] <= M.beta_star < f[-2]  # stopped at the first crossing
    assert r["info"]["t_final"] == pytest.approx(c.t_crit, abs=2 * r["info"]["dt_max"])
    assert p.R_gate + 0.05 < c.r_Fr_min < c.r_crit  # behind the front, away from the gate
    assert np.all(np.diff(r["diag_r_front"]) >= 0)  # the front only advances before the onset


def test_restart_after_the_onset_keeps_the_shortened_end(tmp_path):
    """Interrupted after Fr_min first reached beta*, a run with ``stop_after_crit`` ends, after
    the restart, stop_after_crit after that crossing, bit for bit as the uninterrupted run."""
    p = cone.ConeParams(Q=30e-6, nr=400, t_end=60.0, stop_after_crit=0.3)
    full = cone.run(p, progress=False)
    t_crit = full["info"]["t_crit_step"]
    assert full["info"]["t_final"] == pytest.approx(t_crit + 0.3, abs=1e-12)
    n_crit = int(np.searchsorted(full["diag_t"], t_crit)) + 1  # steps up to the crossing (diag_every = 1)
    ck = tmp_path / "ck.npz"
    part = cone.run(p, checkpoint=ck, progress=False, stop_after_steps=n_crit + 5)
    assert part["interrupted"] and part["t"] < full["info"]["t_final"]
    rest = cone.run(p, restart=ck, progress=False)
    assert rest["info"]["t_final"] == full["info"]["t_final"] and rest["info"]["t_crit_step"] == t_crit
    for k in ("final_h", "final_hu", "diag_t", "diag_Fr_min", "diag_r_front"):
        assert np.array_equal(full[k], rest[k]), k
