"""Property tests of the public API of thesislib.rollwaves (hypothesis): valid inputs never give NaN,
invalid ones always raise a ValueError naming the parameter and its valid range."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import thesislib.rollwaves as rw
from thesislib.materials import bidisperse_mixture

FAST = settings(max_examples=50, deadline=None)
SLOW = settings(max_examples=12, deadline=None)

MIXTURES = {phi: bidisperse_mixture(phi) for phi in (0.2, 0.4, 0.5, 0.8, 1.0)}
M5 = MIXTURES[0.5]
M8 = MIXTURES[0.8]
W10 = rw.inviscid_wave(M8, 2.05e-3, 1.38e-3, n=50)  # the bulk wave of thesis figure 10

materials = st.sampled_from(sorted(MIXTURES)).map(MIXTURES.get)
unit = st.floats(1e-6, 1.0 - 1e-6)
shear = st.floats(0.0, 1.0)
concentration = st.floats(0.0, 1.0)
not_finite = st.sampled_from([math.nan, math.inf, -math.inf])
bad_thickness = st.one_of(st.floats(max_value=0.0, allow_nan=False), not_finite)
bad_positive = bad_thickness  # <= 0, NaN or +-inf
bad_unit_interval = st.one_of(st.floats(max_value=-1e-12, allow_nan=False, allow_infinity=False),
                              st.floats(min_value=1.0 + 1e-12, allow_nan=False, allow_infinity=False), not_finite)


def _h_star(m, r):
    """A valid critical thickness in (h*_min, 20 h*_min)."""
    return rw.h_star_min(m) * (1.0 + 19.0 * r)


def _finite(x) -> bool:
    return bool(np.all(np.isfinite(np.asarray(x, dtype=float))))


# ------------------------------------------------------------------ valid inputs never give NaN
@FAST
@given(m=materials, r=unit, h=st.floats(1e-6, 1.0))
def test_bulk_helpers_are_finite(m, r, h):
    hs = _h_star(m, r)
    cs = rw.critical_state(m, hs)
    assert all(_finite(getattr(cs, k)) for k in cs.__dataclass_fields__)
    for f in (rw.h_min, rw.h_max, rw.q_min, rw.q_max, rw.critical_slope):
        assert _finite(f(m, hs))
    assert _finite(rw.froude_star(m, h)) and _finite(rw.velocity(m, hs, h))
    assert _finite(rw.jump_peak(h, hs)) and _finite(rw.jump_trough(h, hs))


@FAST
@given(m=materials, r=unit, s=st.floats(0.0, 1.0))
def test_ode_is_finite_on_the_wave(m, r, s):
    """On [h_min, h_max] (every thickness a wave of this h* can take) both forms of the ODE are finite."""
    hs = _h_star(m, r)
    cs = rw.critical_state(m, hs)
    h = cs.h_min + s * (cs.h_max - cs.h_min)
    if h == cs.h_min:  # the pole of dxi/dh: dh/dxi = 0 there
        assert rw.dh_dxi_thesis(m, hs, h) == pytest.approx(0.0, abs=1e-12)
    assert _finite(rw.dh_dxi_thesis(m, hs, h)) and _finite(rw.dh_dxi_friction(m, hs, h))
    assert _finite(rw.dh_dxi_thesis(m, hs, hs)) and _finite(rw.dh_dxi_friction(m, hs, hs))


@FAST
@given(m=materials, r=unit, s=unit)
def test_waves_and_mean_flux_are_finite(m, r, s):
    hs = _h_star(m, r)
    cs = rw.critical_state(m, hs)
    hp = cs.h_min + s * (hs - cs.h_min)
    if not (cs.h_min < hp < hs):
        return
    q = rw.mean_flux(m, hs, hp)
    assert _finite(q) and rw.q_min(m, hs) < q < rw.q_max(m, hs)
    w = rw.inviscid_wave(m, hs, hp, n=8)
    assert _finite([w.wavelength, w.mean_h, w.mean_flux, w.speed]) and _finite(w.h) and _finite(w.xi)


@FAST
@given(m=materials, r=unit)
def test_inflow_flux_and_exact_bound_are_never_nan(m, r):
    h0 = _h_star(m, r)
    assert _finite(rw.inflow_flux(m, h0))
    hsm = rw.h_star_max(m, h0)
    fr0 = float(rw.froude_star(m, h0))
    assert (hsm == math.inf) == (fr0 >= 1.0)
    if hsm < math.inf:
        assert hsm > h0 and rw.h_min(m, hsm) == pytest.approx(h0, rel=1e-12)


@SLOW
@given(phi=st.sampled_from([0.2, 0.5, 0.8]), lam=st.floats(0.05, 20.0))
def test_wavelength_cut_is_below_the_exact_bound(phi, lam):
    m = MIXTURES[phi]
    hs = rw.h_star_at_wavelength(m, 2e-3, lam)
    assert 2e-3 < hs < rw.h_star_max(m, 2e-3)


@FAST
@given(A=shear, x=st.floats(0.0, 1.0), s=st.floats(0.0, 1.0), phi0=concentration)
def test_concentration_helpers_are_finite(A, x, s, phi0):
    """For 0 <= Q2 <= Q1 and h on the wave, D >= (P - Q1)^2 >= 0: both roots real, phi(1) in [0, 1]."""
    Q2 = x * W10.Q1
    h = W10.h_plus + s * (W10.h_minus - W10.h_plus)
    p1, p2 = rw.concentration_roots(W10, A, Q2, h)
    assert _finite(p1) and 0.0 <= p1 <= 1.0 + 1e-12 and not np.isnan(p2)
    assert rw.discriminant(W10, A, Q2, h) >= -1e-12 * W10.Q1**2
    assert not math.isnan(rw.bifurcation_thickness(W10, A)) and not math.isnan(rw.Q2_star(W10, A))
    assert rw.regime(W10, A) in (1, 2, 3)
    assert _finite(rw.inflow_small_flux(W10.mean_flux, phi0, A))
    assert rw.solution_class(W10, A, phi0) in rw.KINDS
    assert all(_finite(v) for v in rw.flux_thresholds(W10, A).values())
    hb = rw.bifurcation_thickness(W10, A)
    if 0 < A and hb < math.inf:  # hb overflows to inf for subnormal A
        assert rw.shear_at_bifurcation(W10, hb) == pytest.approx(A, rel=1e-12)


@SLOW
@given(A=shear, phi0=concentration)
def test_flux_matched_solution_is_finite(A, phi0):
    sol = rw.flux_matched_solution(W10, A, phi0)
    assert sol.kind in rw.KINDS and _finite(sol.phi) and _finite(sol.mean_small_flux)
    assert sol.mean_small_flux == pytest.approx(rw.inflow_small_flux(W10.mean_flux, phi0, A), rel=1e-9, abs=1e-15)


# ------------------------------------------------------------------ invalid inputs raise a ValueError
@FAST
@given(bad=bad_thickness)
def test_bad_thickness(bad):
    for call, match in (
        (lambda: rw.velocity(M5, 2e-3, bad), r"thickness h must be finite and > 0 m"),
        (lambda: rw.velocity(M5, 2e-3, [1e-3, bad]), r"thickness h must be finite and > 0 m"),
        (lambda: rw.dh_dxi_thesis(M5, 2e-3, bad), r"thickness h must be finite and > 0 m"),
        (lambda: rw.dh_dxi_friction(M5, 2e-3, bad), r"thickness h must be finite and > 0 m"),
        (lambda: rw.froude_star(M5, bad), r"thickness h\* must be finite and > 0 m"),
        (lambda: rw.jump_peak(bad, 2e-3), r"thickness h\+ must be finite and > 0 m"),
        (lambda: rw.jump_peak(1e-3, bad), r"thickness h\* must be finite and > 0 m"),
        (lambda: rw.jump_trough(bad, 2e-3), r"thickness h- must be finite and > 0 m"),
        (lambda: rw.concentration_roots(W10, 0.5, 0.0, bad), r"thickness h must be finite and > 0 m"),
        (lambda: rw.discriminant(W10, 0.5, 0.0, bad), r"thickness h must be finite and > 0 m"),
    ):
        with pytest.raises(ValueError, match=match):
            call()


@FAST
@given(m=materials, bad=st.one_of(st.floats(max_value=1.0, allow_nan=False), not_finite))
def test_bad_critical_thickness_and_inflow(m, bad):
    """h* and h0 must exceed h*_min (4.21) (and be finite); the message gives the range."""
    bad_hs = rw.h_star_min(m) * bad if math.isfinite(bad) else bad
    for f in (rw.critical_state, rw.h_min, rw.h_max, rw.q_min, rw.q_max, rw.critical_slope):
        with pytest.raises(ValueError, match=r"h\* = .*\(valid range h\* > .* mm\)"):
            f(m, bad_hs)
    with pytest.raises(ValueError, match=r"h\* = .*\(valid range h\* > .* mm\)"):
        rw.velocity(m, bad_hs, 1e-3)
    for f in (rw.inflow_flux, rw.h_star_max, rw.same_flux_family):
        with pytest.raises(ValueError, match=r"h0 = .*\(valid range h0 > .* mm\)"):
            f(m, bad_hs)


@FAST
@given(s=st.one_of(st.floats(max_value=0.0, allow_nan=False), st.floats(min_value=1.0, allow_nan=False), not_finite))
def test_bad_trough(s):
    cs = rw.critical_state(M5, 2e-3)
    hp = cs.h_min + s * (2e-3 - cs.h_min) if math.isfinite(s) else s
    for f in (rw.inviscid_wave, rw.mean_flux):
        with pytest.raises(ValueError, match=r"h\+ = .* must lie in \(h_min, h\*\) = \(.*\) mm"):
            f(M5, 2e-3, hp)


@FAST
@given(A=bad_unit_interval)
def test_bad_shear(A):
    for call in (
        lambda: rw.regime(W10, A),
        lambda: rw.bifurcation_thickness(W10, A),
        lambda: rw.Q2_star(W10, A),
        lambda: rw.concentration_roots(W10, A, 0.0, W10.h_plus),
        lambda: rw.discriminant(W10, A, 0.0, W10.h_plus),
        lambda: rw.inflow_small_flux(1e-4, 0.5, A),
        lambda: rw.flux_thresholds(W10, A),
        lambda: rw.solution_class(W10, A, 0.5),
        lambda: rw.flux_matched_solution(W10, A, 0.5),
        lambda: rw.continuous_solution(W10, A, 0.0),
        lambda: rw.root2_solution(W10, A, W10.Q1),
        lambda: rw.full_shock_solution(W10, A, W10.h_minus),
        lambda: rw.partial_shock_solution(W10, A, W10.h_minus),
        lambda: rw.phase_diagram(M8, 2e-3, 0.8, [1.0], [0.5, A]),
    ):
        with pytest.raises(ValueError, match=r"shear parameter A must lie in \[0, 1\]"):
            call()


@FAST
@given(phi=bad_unit_interval)
def test_bad_concentration(phi):
    for call in (
        lambda: rw.inflow_small_flux(1e-4, phi, 0.5),
        lambda: rw.solution_class(W10, 0.5, phi),
        lambda: rw.flux_matched_solution(W10, 0.5, phi),
        lambda: rw.phase_diagram(M8, 2e-3, phi, [1.0], [0.5]),
    ):
        with pytest.raises(ValueError, match=r"phi0 \(small-particle concentration\) must lie in \[0, 1\]"):
            call()


@FAST
@given(bad=st.one_of(st.floats(max_value=-1e-300, allow_nan=False), not_finite))
def test_bad_fluxes(bad):
    for call in (lambda: rw.concentration_roots(W10, 0.5, bad, W10.h_plus),
                 lambda: rw.discriminant(W10, 0.5, bad, 1e-3)):
        with pytest.raises(ValueError, match=r"Q2 .* must lie in \[0, inf\) m\^2/s"):
            call()
    for call in (lambda: rw.inflow_small_flux(bad, 0.5, 0.5), lambda: rw.solution_class(W10, 0.5, 0.5, bad),
                 lambda: rw.flux_matched_solution(W10, 0.5, 0.5, bad)):
        with pytest.raises(ValueError, match=r"q0 \(inflow flux\) must lie in \[0, inf\) m\^2/s"):
            call()
    with pytest.raises(ValueError, match=r"Q2 = .* must lie in \[0, .*\]"):
        rw.continuous_solution(W10, 0.5, bad)
    with pytest.raises(ValueError, match=r"mean flux q0 = .* is outside \(q_min, q_max\)"):
        rw.trough_for_flux(M5, 2e-3, bad)


@FAST
@given(bad=bad_positive)
def test_bad_frequency_and_wavelengths(bad):
    with pytest.raises(ValueError, match=r"frequency must lie in \(0, inf\) Hz"):
        rw.wave_at_frequency(M5, 2e-3, bad)
    with pytest.raises(ValueError, match=r"frequency must lie in \(0, inf\) Hz"):
        rw.phase_diagram(M8, 2e-3, 0.8, [1.0, bad], [0.5])
    with pytest.raises(ValueError, match=r"wavelength must lie in \(0, inf\) m"):
        rw.wave_at_wavelength(M5, 2e-3, bad)
    with pytest.raises(ValueError, match=r"wavelength must lie in \(0, inf\) m"):
        rw.viscous_wave(M5, 2e-3, bad)
    if bad != math.inf:  # inf is the limit h*_max of the cut
        with pytest.raises(ValueError, match=r"wavelength must lie in \(0, inf\] m"):
            rw.h_star_at_wavelength(M5, 2e-3, bad)
        with pytest.raises(ValueError, match=r"max_wavelength must lie in \(0, inf\] m"):
            rw.same_flux_family(M5, 2e-3, max_wavelength=bad)
    with pytest.raises(ValueError, match=r"max_wavelength must lie in \(0, inf\) m"):
        rw.phase_diagram(M8, 2e-3, 0.8, [1.0], [0.5], max_wavelength=bad)
    with pytest.raises(ValueError, match=r"nu \(viscosity coefficient\) must lie in \(0, inf\) m\^1.5/s"):
        rw.viscous_wave(M5, 2e-3, 1.0, nu=bad)


@FAST
@given(n=st.one_of(st.integers(max_value=1), st.floats(1.5, 2.5).filter(lambda x: x != 2.0), st.just(math.nan)))
def test_bad_counts(n):
    with pytest.raises(ValueError, match=r"n \(profile points\) must be an integer >= 2"):
        rw.inviscid_wave(M5, 2e-3, 1.5e-3, n=n)
    with pytest.raises(ValueError, match=r"nsub \(quadrature sub-intervals\) must be an integer >= 1"):
        rw.mean_flux(M5, 2e-3, 1.5e-3, nsub=n - 1 if isinstance(n, int) else n)
    if isinstance(n, int):
        with pytest.raises(ValueError, match=r"n \(family members\) must be an integer >= 1"):
            rw.same_flux_family(M5, 2e-3, n=n - 1)


@FAST
@given(s=st.one_of(st.floats(max_value=1.0 - 1e-9, allow_nan=False), not_finite))
def test_bad_shear_thickness(s):
    """shear_at_bifurcation (inverse of 5.14) needs h >= 2 h*/(1 + Fr*) for A in (0, 1]."""
    h1 = 2.0 * W10.h_star / (1.0 + W10.state.Fr_star)
    h = h1 * s if math.isfinite(s) else s
    with pytest.raises(ValueError, match=r"thickness h must lie in \[2 h\*/\(1 \+ Fr\*\), inf\)"):
        rw.shear_at_bifurcation(W10, h)
