"""The 2-D developed-cone model (thesislib.models.cone2d on thesislib.numerics.ktpolar)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thesislib import friction as fr
from thesislib.materials import GLASS_CONE
from thesislib.models import cone, cone2d
from thesislib.numerics.ktpolar import KTPolar

M = GLASS_CONE


def _polar(nr=120, ntheta=24, dr=2e-3, r0=0.085, **kw):
    return KTPolar(nr, ntheta, dr, r0, g=M.g, zeta=M.zeta, nu=float(fr.nu(M)), law="basal",
                   params=fr.friction_params(M), **kw)


def test_developed_cone_geometry():
    s = _polar()
    # the azimuth spans 2 pi cos(zeta): the disk minus the wedge 2 pi (1 - cos zeta) (fig. 4.6)
    assert s.dth * s.ny == pytest.approx(2 * math.pi - cone.removed_wedge_angle(M.zeta), rel=1e-14)
    # cell areas sum to the cone's lateral area between r0 and r0 + nr dr: pi cos(zeta) (r1^2 - r0^2)
    s.set_state(np.ones(s.shape))
    r1 = s.r0 + s.nx * s.dr
    assert s.volume() == pytest.approx(math.pi * math.cos(M.zeta) * (r1**2 - s.r0**2), rel=1e-13)


def test_uniform_data_reproduce_the_axisymmetric_model_bit_for_bit():
    """No perturbation, the thesis's gate (Fr = 1): every column equals the radial solver's state (same dt,
    fixed by dt_max below both CFL limits)."""
    kw = dict(Q=37e-6, nr=300, dt_max=1e-4)
    s1 = cone.make_solver(cone.ConeParams(**kw))
    s2 = cone2d.make_solver(cone2d.Cone2DParams(**kw, ntheta=8, perturbation=0.0, perturbation_modes=1,
                                                gate_state="critical"))
    for _ in range(1500):
        assert s1.step() == s2.step()
    h1, m1 = s1.get_state()
    h2, m2, n2 = s2.get_state()
    assert np.array_equal(h2, np.repeat(h1[:, None], 8, axis=1))
    assert np.array_equal(m2, np.repeat(m1[:, None], 8, axis=1))
    assert not np.any(n2)
    assert s2.inflow_volume == pytest.approx(s1.inflow_volume, rel=1e-14)
    assert s2.volume() == pytest.approx(s1.volume(), rel=1e-13)
    assert np.max(h1) > 0 and s1.diagnostics()[0] > 0.1  # the front has moved 15 mm past the gate


def _blob(s, th0):
    """A moving blob centred at azimuth th0, r = 0.2 m, with azimuthal and radial velocity."""
    R, T = np.meshgrid(s.rc, s.thc, indexing="ij")
    dth = (T - th0 + 0.5 * s.angle) % s.angle - 0.5 * s.angle  # periodic azimuth difference
    x, y = R * np.cos(dth) - 0.2, R * np.sin(dth)
    h = 3e-3 * np.clip(1 - (x * x + y * y) / 0.03**2, 0, None)
    return h, 0.05 * h, 0.3 * h


def test_mass_conserved_across_the_seam_and_the_seam_invisible():
    a, b = _polar(), _polar()
    ha, ma, na = _blob(a, 0.0)  # straddles the seam theta = 0 = 2 pi cos zeta
    shift = a.ny // 2
    a.set_state(ha, ma, na)
    b.set_state(np.roll(ha, shift, axis=1), np.roll(ma, shift, axis=1), np.roll(na, shift, axis=1))
    v0 = a.volume()
    for _ in range(150):
        a.step()
        b.step()
    h, m, n = a.get_state()
    assert a.volume() == pytest.approx(v0, rel=1e-13) and a.outflow_volume == 0.0 and a.inflow_volume == 0.0
    # the material moved across the seam (azimuthal flow, u_theta > 0 from theta ~ 0- to 0+)
    assert np.sum(h[:, : a.ny // 4]) > 1.2 * np.sum(h[:, -a.ny // 4:])
    # a solution away from the seam, rotated: the same arrays (the seam is no boundary)
    hb, mb, nb_ = b.get_state()
    assert np.array_equal(np.roll(hb, -shift, axis=1), h)
    assert np.array_equal(np.roll(mb, -shift, axis=1), m)
    assert np.array_equal(np.roll(nb_, -shift, axis=1), n)


def test_pile_below_yield_stays_exactly_put():
    """A cap of 0.5 mm over 40 mm on the seam: |tan zeta e_r - grad h| <= tan zeta + 2 H/R_p = 0.570 below
    mu_start(h) >= mu_start(0.5 mm) = 0.624 (ch. 4 eq. 3.9): friction holds every cell exactly."""
    s = _polar()
    H, Rp = 0.5e-3, 0.04
    assert math.tan(M.zeta) + 2 * H / Rp < float(fr.mu_start(H, M))
    R, T = np.meshgrid(s.rc, s.thc, indexing="ij")
    dth = (T + 0.5 * s.angle) % s.angle - 0.5 * s.angle
    x, y = R * np.cos(dth) - 0.2, R * np.sin(dth)
    h0 = H * np.clip(1 - (x * x + y * y) / Rp**2, 0, None)
    s.set_state(h0)
    for _ in range(100):
        s.step()
    h, m, n = s.get_state()
    assert np.array_equal(h, h0)
    assert not np.any(m) and not np.any(n)
    assert s.t > 0.05


def test_perturbed_gate_supplies_Q():
    p = cone2d.Cone2DParams(Q=20e-6, nr=254, ntheta=64, perturbation=0.05, perturbation_modes=16, seed=3)
    s = cone2d.make_solver(p)
    xi = cone2d.perturbation_shape(64, 16, 3)
    assert np.max(np.abs(xi)) == pytest.approx(1.0, rel=1e-15) and abs(xi.mean()) < 1e-15
    assert s.gate_flux() == pytest.approx(20e-6, rel=1e-13)  # sum_j xi_j = 0: the inflow is Q (4.2)
    assert np.ptp(s.h_gate) / s.h_gate.mean() == pytest.approx(0.05 * np.ptp(xi), rel=1e-12)
    # the steady gate: same flux, the steady solution's Froude number at R_gate (subcritical)
    h_g, u_g = p.gate()
    assert u_g / math.sqrt(M.g * math.cos(M.zeta) * h_g) == pytest.approx(p.gate_froude(), rel=1e-12)
    assert p.gate_froude() < 1.0


@pytest.mark.parametrize("kw,msg", [({"perturbation_modes": 65}, "perturbation_modes"),
                                    ({"perturbation": -0.1}, "perturbation"),
                                    ({"gate_state": "open"}, "gate_state"),
                                    ({"ntheta": 4}, "ntheta")])
def test_bad_parameters(kw, msg):
    with pytest.raises(ValueError, match=msg):
        cone2d.Cone2DParams(**{"ntheta": 256, **kw}).validate()



def _every_row(s):
    """The solver made to compute every row (the rows beyond the front too)."""
    s._rows = lambda: s.nx + 2
    return s


@pytest.mark.parametrize("parallel", [False, True])
def test_rows_beyond_the_front_skipped_bit_for_bit(parallel):
    """The rows beyond the front are not computed (ktpolar module doc): the same steps, states and
    volume budget as computing every row, bit for bit, for a flow spreading from a perturbed gate into
    the dry cone (restarted once through set_state) and for a blob that leaves through the rim."""
    p = cone2d.Cone2DParams(Q=37e-6, nr=254, ntheta=32, perturbation=0.05, perturbation_modes=8, seed=1)
    a, b = cone2d.make_solver(p), _every_row(cone2d.make_solver(p))
    c, d = _polar(nr=40), _every_row(_polar(nr=40))
    R, T = np.meshgrid(c.rc, c.thc, indexing="ij")  # a cap of 2 mm, 15 mm wide, 10 mm inside the rim
    x, y = R * np.cos(T - 1.0) - (c.rf[-1] - 0.01), R * np.sin(T - 1.0)
    h = 2e-3 * np.clip(1 - (x * x + y * y) / 0.015**2, 0, None)
    for s in (c, d):
        s.set_state(h, 0.5 * h, 0.1 * h)  # moving outwards at 0.5 m/s
    for s in (a, b, c, d):
        s.parallel = parallel
    ends = []
    for k in range(700):
        if k == 350:  # a restart: the first row beyond the front found afresh from the buffers
            a.set_state(*a.get_state())
        ends.append(a._rows())
        assert a.step() == b.step()
        if k < 200:
            assert c.step() == d.step()
    for s1, s2 in ((a, b), (c, d)):
        for u, v in zip(s1.get_state(), s2.get_state()):
            assert u.tobytes() == v.tobytes()
        assert (s1.t, s1.inflow_volume, s1.outflow_volume) == (s2.t, s2.inflow_volume, s2.outflow_volume)
    assert a.inflow_volume > 0 and c.outflow_volume > 0 and c.volume() > 0  # fed by the gate; the cap left by the rim
    front = int(np.max(np.nonzero(a.get_state()[0].any(axis=1))[0]))  # the last wet interior row
    # rows up to two beyond the front computed (padded index front + 2, exclusive end + 1), no more
    assert 10 < front < a.nx - 20 and ends[-1] == front + 2 + 3 and min(ends) < 10
