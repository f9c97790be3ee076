"""Chapter 5 travelling-wave theory: bulk waves, families, concentration solutions, viscous waves."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import thesislib.rollwaves as rw
from thesislib.friction import h_stop, mu_dynamic, u_steady
from thesislib.materials import bidisperse_mixture

M5 = bidisperse_mixture(0.5)
M8 = bidisperse_mixture(0.8)


@pytest.fixture(scope="module")
def wave():
    return rw.inviscid_wave(M5, 2e-3, 1.4e-3)


# ---------------------------------------------------------------- critical state
def test_critical_state_balances_friction():
    cs = rw.critical_state(M5, 2e-3)
    g = M5.g * math.cos(M5.zeta)
    # (4.10): h*^3 = Q1^2/(g cos); (4.11): mu_b(h*, Fr*) = tan zeta
    assert cs.Q1**2 / g == pytest.approx(cs.h_star**3, rel=1e-14)
    assert mu_dynamic(cs.h_star, cs.Fr_star, M5) == pytest.approx(M5.tan_zeta, rel=1e-14)
    # u* is the steady uniform velocity of the flow rule at h*
    assert cs.u_star == pytest.approx(u_steady(M5, cs.h_star), rel=1e-14)
    # (4.21): h*_min is the Fr = 2/3 thickness of the flow rule
    assert rw.h_star_min(M5) == pytest.approx(2 / 3 * h_stop(M5) / M5.beta, rel=1e-14)
    # h_zero (4.22) is below h_min and u(h_zero) = 0
    assert cs.h_zero < cs.h_min < cs.h_star
    assert rw.velocity(M5, 2e-3, cs.h_zero) == pytest.approx(0.0, abs=1e-15)


def test_h_min_is_the_second_root_of_f1():
    cs = rw.critical_state(M5, 2e-3)
    s = cs.h_min / cs.h_star
    a = 1 / cs.Fr_star
    f1 = s**2.5 - (1 + a) * s + a
    assert abs(f1) < 1e-15
    # f1 > 0 between h_zero and h_min, < 0 between h_min and h*
    for h, sign in ((0.5 * (cs.h_zero + cs.h_min), 1), (0.5 * (cs.h_min + cs.h_star), -1)):
        s = h / cs.h_star
        assert sign * (s**2.5 - (1 + a) * s + a) > 0


# ---------------------------------------------------------------- jump conditions and ODE
def test_jump_conditions_hold_to_round_off(wave):
    g = M5.g * math.cos(M5.zeta)
    hp, hm, uw = wave.h_plus, wave.h_minus, wave.speed
    up, um = wave.velocity(hp), wave.velocity(hm)
    # (4.5) mass, (4.6) momentum, (4.7) the quadratic
    assert hp * (up - uw) == pytest.approx(hm * (um - uw), rel=1e-14)
    lhs = hp * up * (up - uw) + 0.5 * g * hp**2
    rhs = hm * um * (um - uw) + 0.5 * g * hm**2
    assert abs(lhs - rhs) <= 1e-13 * abs(0.5 * g * hm**2)
    assert g * hp * hm * (hp + hm) - 2 * wave.Q1**2 == pytest.approx(0.0, abs=1e-14 * wave.Q1**2)
    # (4.8) inverts (4.9)
    assert float(rw.jump_trough(hm, wave.h_star)) == pytest.approx(hp, rel=1e-13)
    # profile endpoints
    assert wave.h[0] == hp and wave.h[-1] == hm and wave.xi[0] == 0.0
    assert wave.xi[-1] == pytest.approx(wave.wavelength, rel=1e-13)


def test_ode_rhs_equals_first_principles():
    """The cancelled kernel, (4.17)-(4.19) and (4.4) with the friction module agree to round-off."""
    h = np.linspace(1.1e-3, 3.3e-3, 23)
    h = h[np.abs(h - 2e-3) > 1e-5]
    ode44 = rw.dh_dxi_friction(M5, 2e-3, h)
    ode417 = rw.dh_dxi_thesis(M5, 2e-3, h)
    cs = rw.critical_state(M5, 2e-3)
    from thesislib.rollwaves.bulk import _kargs, dxi_dh_k

    kern = np.array([1.0 / dxi_dh_k(hi - cs.h_min, *_kargs(cs)) for hi in h])
    np.testing.assert_allclose(ode417, ode44, rtol=1e-11)
    np.testing.assert_allclose(kern, ode44, rtol=1e-11)
    # the kernel at h* is (4.20)
    assert 1.0 / dxi_dh_k(cs.h_star - cs.h_min, *_kargs(cs)) == pytest.approx(cs.slope_critical, rel=1e-13)


def test_profile_solves_the_ode(wave):
    """Integrating (4.4) in xi from the trough (independent IVP, friction module) reproduces xi(h)."""
    cs = wave.state
    f = lambda x, y: rw.dh_dxi_friction(M5, cs.h_star, y)  # noqa: E731
    target = 0.97 * cs.h_star
    ev = lambda x, y: y[0] - target  # noqa: E731
    ev.terminal = True
    sol = solve_ivp(f, (0, 10 * wave.wavelength), [wave.h_plus], method="DOP853", rtol=1e-12, atol=1e-18, events=ev)
    assert sol.t_events[0][0] == pytest.approx(wave.xi_of_h(target), rel=1e-9)
    # beyond the critical point, backwards from the peak
    target2 = 1.03 * cs.h_star
    ev2 = lambda x, y: y[0] - target2  # noqa: E731
    ev2.terminal = True
    sol2 = solve_ivp(f, (wave.wavelength, -wave.wavelength), [wave.h_minus], method="DOP853", rtol=1e-12, atol=1e-18,
                     events=ev2)
    assert sol2.t_events[0][0] == pytest.approx(wave.xi_of_h(target2), rel=1e-9)


def test_quadrature_is_converged(wave):
    cs = wave.state
    from thesislib.rollwaves.bulk import wave_moments

    a, b = wave_moments(cs, wave.h_plus, 24), wave_moments(cs, wave.h_plus, 96)
    np.testing.assert_allclose(a, b, rtol=1e-12)


def test_critical_slope_matches_finite_difference(wave):
    cs = wave.state
    for dh in (1e-6, 1e-7):
        d = dh * cs.h_star
        fd = 2 * d / (wave.xi_of_h(cs.h_star + d) - wave.xi_of_h(cs.h_star - d))
        assert fd == pytest.approx(cs.slope_critical, rel=1e-7)
    # (4.20) from its formula
    Fr, gam = cs.Fr_star, M5.gamma
    assert cs.slope_critical == pytest.approx((M5.mu2 - M5.tan_zeta) / (2 * Fr * (gam + 1)) * (Fr - 2 / 3), rel=1e-14)


# ---------------------------------------------------------------- mean flux
def test_mean_flux_monotone_in_trough_and_h_star():
    hs = 2e-3
    cs = rw.critical_state(M5, hs)
    hp = np.linspace(cs.h_min + 1e-3 * (hs - cs.h_min), hs * (1 - 1e-4), 30)
    q = np.array([rw.mean_flux(M5, hs, x) for x in hp])
    assert np.all(np.diff(q) > 0)
    assert rw.q_min(M5, hs) < q[0] and q[-1] < rw.q_max(M5, hs)
    # q increases with h* at a fixed trough
    q2 = np.array([rw.mean_flux(M5, x, 1.3e-3) for x in (1.9e-3, 2.0e-3, 2.1e-3, 2.3e-3)])
    assert np.all(np.diff(q2) > 0)


def test_small_waves_tend_to_uniform_flow():
    hs = 2e-3
    cs = rw.critical_state(M5, hs)
    prev = None
    for r in (1e-2, 1e-3, 1e-4):
        w = rw.inviscid_wave(M5, hs, hs * (1 - r))
        err = abs(w.mean_flux - hs * cs.u_star) / (hs * cs.u_star)
        assert w.amplitude < 2.1 * r * hs
        if prev is not None:  # second order in the amplitude
            assert err < 0.02 * prev
        prev = err
    assert prev < 1e-8


def test_mean_flux_identity(wave):
    """q = u_w <h> - Q1 equals <h u> computed from the profile quadrature."""
    assert wave.mean(lambda h: h * wave.velocity(h)) == pytest.approx(wave.mean_flux, rel=1e-13)


# ---------------------------------------------------------------- families
def test_same_flux_family():
    fam = rw.same_flux_family(M5, 2e-3, n=6)
    q0 = rw.inflow_flux(M5, 2e-3)
    assert q0 == pytest.approx(M5.beta * math.sqrt(M5.g * math.cos(M5.zeta)) / (M5.L * M5.gamma) * 2e-3**2.5, rel=1e-14)
    np.testing.assert_allclose(fam.mean_flux, q0, rtol=1e-10)
    assert np.all(np.diff(fam.speed) > 0) and np.all(np.diff(fam.amplitude) > 0) and np.all(np.diff(fam.wavelength) > 0)
    assert fam.wavelength[-1] == pytest.approx(rw.DEFAULT_MAX_WAVELENGTH, rel=1e-8)
    w = fam.wave(2)
    assert w.mean_flux == pytest.approx(q0, rel=1e-10)
    f = w.frequency
    w2 = rw.wave_at_frequency(M5, 2e-3, f, h_star_end=fam.h_star_end)
    assert w2.h_star == pytest.approx(w.h_star, rel=1e-9)


def _q_min_first_principles(m, hs):
    """(4.26) from (4.12)-(4.15) and the second root of f1 (4.18), found by brentq (not the library's Newton)."""
    c = math.sqrt(m.g * math.cos(m.zeta) * hs)
    fr = m.beta * hs / (m.L * m.gamma)  # (4.12)
    a = 1.0 / fr
    s_c = ((1.0 + a) / 2.5) ** (2.0 / 3.0)  # minimum of f1, negative there for Fr* > 2/3
    s = brentq(lambda s: s**2.5 - (1.0 + a) * s + a, 0.0, s_c, xtol=1e-17, rtol=1e-15)
    u_w, q1 = fr * c + c, hs * c  # (4.13)-(4.15)
    return u_w * s * hs - q1  # h_min u(h_min), since h u = h u_w - Q1 (4.3)


def _q0_first_principles(m, h0):
    return m.beta * math.sqrt(m.g * math.cos(m.zeta)) / (m.L * m.gamma) * h0**2.5  # (4.23)


def test_q_min_is_the_limit_of_the_mean_flux():
    """q(h*, h+) -> q_min(h*) = h_min u(h_min) as h+ -> h_min, with q - q_min proportional to 1/wavelength
    (the wave spends a logarithmically growing length near h_min), and q_min is the flux (4.23) of the
    steady uniform flow of thickness h_min."""
    from thesislib.rollwaves.bulk import wave_moments_eps

    for hs in (2.2e-3, 3e-3):
        cs = rw.critical_state(M5, hs)
        qm = rw.q_min(M5, hs)
        assert qm == pytest.approx(_q_min_first_principles(M5, hs), rel=1e-13)
        assert qm == pytest.approx(_q0_first_principles(M5, cs.h_min), rel=1e-13)
        assert qm == pytest.approx(cs.h_min * u_steady(M5, cs.h_min), rel=1e-13)
        prod = []
        for e in (1e-64, 1e-128, 1e-250):
            lam, _, q = wave_moments_eps(cs, e * (hs - cs.h_min))
            assert q > qm
            prod.append(lam * (q - qm) / qm)
        assert (q - qm) / qm < 0.06
        assert prod[2] == pytest.approx(prod[1], rel=1e-3) and prod[1] == pytest.approx(prod[0], rel=1e-3)


@pytest.mark.parametrize("phi0", [0.1, 0.2, 0.25, 0.27])
def test_h_star_max_solves_4_27(phi0):
    """h*_max against an independent root of q_min(h*) = q0 (4.27) (brentq on the first-principles q_min)."""
    m = bidisperse_mixture(phi0)
    h0 = 2e-3
    assert m.beta * h0 / (m.L * m.gamma) < 1.0  # Fr0 < 1: a finite bound exists
    q0 = _q0_first_principles(m, h0)
    assert rw.inflow_flux(m, h0) == pytest.approx(q0, rel=1e-14)
    f = lambda hs: _q_min_first_principles(m, hs) - q0  # noqa: E731
    lo, hi = h0, 2.0 * h0
    assert f(lo) < 0
    while f(hi) < 0:
        lo, hi = hi, 2.0 * hi
    ref = brentq(f, lo, hi, xtol=1e-18, rtol=1e-14)
    hsm = rw.h_star_max(m, h0)
    assert hsm == pytest.approx(ref, rel=1e-11)
    assert rw.h_min(m, hsm) == pytest.approx(h0, rel=1e-13)  # h_min(h*_max) = h0
    assert rw.q_min(m, hsm) == pytest.approx(q0, rel=1e-12)
    # q_min increases with h*, so (h0, h*_max) is the whole range of (4.27)
    hs = np.linspace(1.0001 * h0, hsm, 20)
    assert np.all(np.diff([_q_min_first_principles(m, x) for x in hs]) > 0)


@pytest.mark.parametrize("phi0", [0.29, 0.4, 0.5, 0.8])
def test_h_star_max_is_infinite_when_Fr0_at_least_1(phi0):
    """Fr0 = beta h0/(L gamma) >= 1 (at h0 = 2 mm: phi0 >= 0.2783, the 40/60, 50/50 and 80/20 mixtures):
    q_min(h*) increases towards the flux of the flow of thickness L gamma/beta <= h0, below q0."""
    m = bidisperse_mixture(phi0)
    h0 = 2e-3
    assert m.beta * h0 / (m.L * m.gamma) > 1.0
    assert rw.h_star_max(m, h0) == math.inf
    q0 = _q0_first_principles(m, h0)
    qm = np.array([_q_min_first_principles(m, x) for x in np.geomspace(1.0001 * h0, 1e4 * h0, 40)])
    assert np.all(np.diff(qm) > 0) and np.all(qm < q0)
    hc = m.L * m.gamma / m.beta
    assert qm[-1] < _q0_first_principles(m, hc) <= q0


def test_h_star_max_closed_form_limits():
    """Fr0 -> 2/3 (h0 -> h*_min): h*_max -> h0; Fr0 -> 1: h*_max -> inf; the threshold phi0 at h0 = 2 mm."""
    m = bidisperse_mixture(0.2)
    hc = m.L * m.gamma / m.beta
    h0 = rw.h_star_min(m) * (1 + 1e-8)
    assert rw.h_star_max(m, h0) == pytest.approx(h0, rel=1e-7) and rw.h_star_max(m, h0) > h0
    big = [rw.h_star_max(m, hc * (1 - d)) for d in (1e-2, 1e-4, 1e-6)]
    assert big[0] < big[1] < big[2] and big[2] > 1e4 * hc
    assert rw.h_star_max(m, hc) == math.inf
    phic = brentq(lambda p: float(rw.froude_star(bidisperse_mixture(p), 2e-3)) - 1.0, 0.2, 0.3, xtol=1e-12)
    assert phic == pytest.approx(0.2783, abs=1e-4)


def test_family_ends_at_the_smaller_of_h_star_max_and_the_wavelength_cut():
    m2 = bidisperse_mixture(0.2)
    fam = rw.same_flux_family(m2, 2e-3, n=4)
    assert fam.h_star_max == rw.h_star_max(m2, 2e-3) == pytest.approx(10.4219e-3, rel=1e-5)  # module notes
    assert fam.h_star_end == fam.h_star[-1] < fam.h_star_max
    assert fam.h_star_end == rw.h_star_at_wavelength(m2, 2e-3, rw.DEFAULT_MAX_WAVELENGTH)
    assert fam.wavelength[-1] == pytest.approx(rw.DEFAULT_MAX_WAVELENGTH, rel=1e-8)
    # the wavelength diverges towards h*_max, so every wavelength has a member below it
    m1 = bidisperse_mixture(0.1)
    hsm = rw.h_star_max(m1, 2e-3)
    hs = [rw.h_star_at_wavelength(m1, 2e-3, lam) for lam in (1.0, 10.0, 50.0)]
    assert hs[0] < hs[1] < hs[2] < hsm
    assert rw.wave_at_wavelength(m1, 2e-3, 50.0, n=20).wavelength == pytest.approx(50.0, rel=1e-9)
    # max_wavelength = inf ends the family at h*_max, whose member (trough at h_min) is out of reach
    famx = rw.same_flux_family(m2, 2e-3, n=3, max_wavelength=math.inf)
    assert famx.h_star_end == famx.h_star[-1] == famx.h_star_max
    assert not famx.valid[-1] and famx.valid[0]
    assert rw.h_star_at_wavelength(m2, 2e-3, math.inf) == famx.h_star_max
    # where no finite bound exists the family needs a finite cut (the unchanged behaviour of figures 5.7, 5.11)
    assert rw.same_flux_family(M5, 2e-3, n=2).h_star_max == math.inf
    with pytest.raises(ValueError, match="max_wavelength = inf.*no finite bound h\\*_max"):
        rw.same_flux_family(M5, 2e-3, max_wavelength=math.inf)


def test_pure_large_particles_have_no_waves_at_2mm():
    # thesis: phi0 = 0 is absent from figure 8 because h0 = 2 mm < h*_min
    m0 = bidisperse_mixture(0.0)
    assert rw.h_star_min(m0) > 2e-3
    with pytest.raises(ValueError, match="h0 = 2 mm is not above h\\*_min"):
        rw.same_flux_family(m0, 2e-3)


# ---------------------------------------------------------------- errors
def test_errors():
    hmin = rw.h_star_min(M5)
    with pytest.raises(ValueError, match=f"{hmin * 1e3:.6g} mm.*no roll waves"):
        rw.inviscid_wave(M5, 0.9 * hmin, 0.5 * hmin)
    cs = rw.critical_state(M5, 2e-3)
    for hp in (cs.h_min * 0.99, 2e-3, 2.1e-3, float("nan")):
        with pytest.raises(ValueError, match="h\\+ .* must lie in \\(h_min, h\\*\\)"):
            rw.inviscid_wave(M5, 2e-3, hp)
    w = rw.inviscid_wave(M5, 2e-3, 1.5e-3)
    for A in (-0.1, 1.2):
        with pytest.raises(ValueError, match="A must lie in \\[0, 1\\]"):
            rw.regime(w, A)
        with pytest.raises(ValueError, match="A must lie in \\[0, 1\\]"):
            rw.flux_matched_solution(w, A, 0.5)
    for phi in (-0.1, 1.5):
        with pytest.raises(ValueError, match="phi0.*\\[0, 1\\]"):
            bidisperse_mixture(phi)
        with pytest.raises(ValueError, match="phi0.*\\[0, 1\\]"):
            rw.flux_matched_solution(w, 0.5, phi)


# ---------------------------------------------------------------- concentration
@pytest.fixture(scope="module")
def wave10():
    """The bulk wave of thesis figure 10: h* = 2.05 mm, h+ = 1.38 mm, phi0 = 0.8."""
    return rw.inviscid_wave(M8, 2.05e-3, 1.38e-3)


def test_roots_solve_the_quadratic(wave10):
    h = wave10.h
    for A, Q2 in ((0.25, 0.5 * wave10.Q1), (0.9, 1.05 * wave10.Q1)):
        p1, p2 = rw.concentration_roots(wave10, A, Q2, h)
        hu = h * wave10.velocity(h)
        for p in (p1, p2):
            ok = np.isfinite(p)
            res = wave10.Q1 * p[ok] + hu[ok] * A * p[ok] * (1 - p[ok]) - Q2
            assert np.all(np.abs(res) < 1e-13 * wave10.Q1)


def test_bifurcation(wave10):
    for A in (0.3, 0.6, 0.9):
        hb = rw.bifurcation_thickness(wave10, A)
        # A h u = Q1 and the surface velocity equals the wave speed (5.15)
        assert A * hb * wave10.velocity(hb) == pytest.approx(wave10.Q1, rel=1e-13)
        assert wave10.velocity(hb) * (1 + A) == pytest.approx(wave10.speed, rel=1e-13)
    # thesis figure 10: A = 0.2, 0.6, 0.9 are cases 1, 2, 3 on this wave
    assert [rw.regime(wave10, A) for A in (0.2, 0.6, 0.9)] == [1, 2, 3]


@pytest.mark.parametrize(
    "A, kind",
    [(0.2, rw.CONTINUOUS), (0.6, rw.FULL_SHOCK), (0.9, rw.PARTIAL_SHOCK)],
)
def test_flux_matched_solutions(wave10, A, kind):
    s = rw.flux_matched_solution(wave10, A, 0.8)
    assert s.kind == kind
    qS = rw.inflow_small_flux(wave10.mean_flux, 0.8, A)
    assert s.mean_small_flux == pytest.approx(qS, rel=1e-10)
    # Q2 constant along the wave, on both sides of internal shocks
    hh = np.linspace(wave10.h_plus, wave10.h_minus, 301)
    np.testing.assert_allclose(s.local_Q2(hh), s.Q2, rtol=1e-12)
    phi = s.phi_of_h(hh)
    assert np.all((phi >= 0) & (phi <= 1 + 1e-14))
    # mean small flux from an independent trapezoid over the sampled profile
    w = rw.inviscid_wave(M8, 2.05e-3, 1.38e-3, n=20001)
    p = s.phi_of_h(w.h)
    fS = w.h * w.velocity(w.h) * (p - A * p * (1 - p))
    if s.kind != rw.CONTINUOUS:  # exclude the shock cell from the trapezoid
        k = np.searchsorted(w.h, s.h_shock)
        cell = 0.5 * (fS[k - 1] + fS[k]) * (w.xi[k] - w.xi[k - 1])
        integral = np.trapezoid(fS[:k], w.xi[:k]) + np.trapezoid(fS[k:], w.xi[k:]) + cell
    else:
        integral = np.trapezoid(fS, w.xi)
    assert integral / w.wavelength == pytest.approx(qS, rel=2e-3)


def test_causality_of_internal_shocks(wave10):
    for A in (0.6, 0.9):
        s = rw.flux_matched_solution(wave10, A, 0.8)
        h = s.h_shock
        u = wave10.velocity(h)
        behind = s._branch(s.behind, h)
        ahead = s._branch(s.ahead, h)
        speed = lambda p, u=u, A=A: u * (1 - A * (1 - 2 * p))  # (5.17)  # noqa: E731
        assert speed(behind) >= wave10.speed * (1 - 1e-12)
        assert speed(ahead) <= wave10.speed * (1 + 1e-12)
        assert behind > ahead


def test_small_flux_classes_ordered(wave10):
    th = rw.flux_thresholds(wave10, 0.9)
    assert th["continuous_max"] < th["partial_shock_max"] < th["root2_max"] == wave10.mean_flux


def test_phase_diagram_small():
    pd = rw.phase_diagram(M8, 2e-3, 0.8, [0.1, 1.0, 2.0], [0.0, 0.5, 1.0])
    assert pd.f_min > 0.1
    assert np.all(pd.classes[:, 0] == 0)  # below f_min: no travelling wave
    assert np.all(pd.classes[0, 1:] == rw.CLASSES.index(rw.CONTINUOUS))  # A = 0: phi = Q2/Q1 constant


# ---------------------------------------------------------------- viscous waves
def test_viscous_waves_tend_to_inviscid():
    """Appendix A / figure 17: as nu -> 0 the viscous wave of a given wavelength and inflow flux
    tends to the inviscid family member of that wavelength (first order in nu)."""
    from thesislib.friction import nu

    m = bidisperse_mixture(0.4)
    lam = 0.07
    inv = rw.wave_at_wavelength(m, 2e-3, lam)
    assert inv.wavelength == pytest.approx(lam, rel=1e-9)
    errs = []
    for f in (1.0, 0.5):
        w = rw.viscous_wave(m, 2e-3, lam, nu=f * nu(m), steps=1, tol=1e-4)
        # (A 10): the mean flux is q0, the wave closes on itself
        assert w.mean_flux == pytest.approx(rw.inflow_flux(m, 2e-3), rel=1e-6)
        assert w.h[0] == pytest.approx(w.h[-1], rel=1e-8) and abs(w.n[0]) < 1e-8 and abs(w.n[-1]) < 1e-8
        # (A 3) with Q1 > 0: the wave outruns the flow everywhere
        assert w.Q1 > 0 and np.all(w.u < w.speed)
        errs.append((abs(w.speed - inv.speed) / inv.speed, abs(w.amplitude - inv.amplitude) / inv.amplitude))
    assert errs[1][0] < 0.6 * errs[0][0] and errs[1][1] < 0.7 * errs[0][1]
    assert errs[1][0] < 1e-3 and errs[1][1] < 0.05


def test_case3_solution_families_keep_Q2(wave10):
    """Case 3: continuous phi(1) up to Q2*, second-root solutions in [Q1, Q2*], partial shocks at Q2*."""
    A = 0.9
    qs = rw.Q2_star(wave10, A)
    hp, up = wave10.h_plus, wave10.velocity(wave10.h_plus)
    # (5.21): the discriminant vanishes at the trough and the roots meet at (1 + Q1/(A h+ u+))/2
    assert rw.discriminant(wave10, A, qs, hp) == pytest.approx(0.0, abs=1e-12 * wave10.Q1**2)
    p1, p2 = rw.concentration_roots(wave10, A, qs, hp)
    assert p1 == pytest.approx(0.5 * (1 + wave10.Q1 / (A * hp * up)), rel=1e-7)
    assert p2 == pytest.approx(p1, rel=1e-7)
    hh = np.linspace(wave10.h_plus, wave10.h_minus, 101)
    for s in (
        rw.continuous_solution(wave10, A, 0.5 * (wave10.Q1 + qs)),
        rw.root2_solution(wave10, A, 0.5 * (wave10.Q1 + qs)),
        rw.partial_shock_solution(wave10, A, 0.5 * (wave10.h_plus + wave10.h_minus)),
    ):
        np.testing.assert_allclose(s.local_Q2(hh), s.Q2, rtol=1e-12)
        assert np.all((s.phi_of_h(hh) >= 0) & (s.phi_of_h(hh) <= 1 + 1e-12))
    with pytest.raises(ValueError, match="case 2"):
        rw.full_shock_solution(wave10, A, wave10.h_minus)
