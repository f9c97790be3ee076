"""Friction laws, thresholds and nu against independent derivations."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import optimize

from thesislib import friction as fr
from thesislib.materials import (
    GLASS_CONE,
    GLASS_FELIX2004,
    GLASS_MANGENEY2007,
    SAND_TAKAGI2011,
    bidisperse_mixture,
    deg,
)

CH3 = [SAND_TAKAGI2011, GLASS_FELIX2004]
ALL_STATIC = [SAND_TAKAGI2011, GLASS_FELIX2004, GLASS_MANGENEY2007, GLASS_CONE]


@pytest.mark.parametrize("mat", ALL_STATIC, ids=lambda m: m.name)
def test_h_stop_solves_the_hstop_curve(mat):
    # tan zeta = mu1 + (mu2 - mu1)/(1 + h_stop/L)  (2.1.62), solved numerically
    root = optimize.brentq(
        lambda h: mat.mu1 + (mat.mu2 - mat.mu1) / (1 + h / mat.L) - math.tan(mat.zeta), 1e-9, 1.0, xtol=1e-16
    )
    assert fr.h_stop(mat) == pytest.approx(root, rel=1e-10)
    assert fr.h_stop(mat) == pytest.approx(mat.gamma * mat.L, rel=1e-14)


@pytest.mark.parametrize("mat", ALL_STATIC, ids=lambda m: m.name)
def test_h_start_solves_the_hstart_curve(mat):
    # tan zeta = mu_start(h_start)  (2.1.63, 2.1.67)
    root = optimize.brentq(lambda h: fr.mu_start(h, mat) - math.tan(mat.zeta), 1e-9, 1.0, xtol=1e-16)
    assert fr.h_start(mat) == pytest.approx(root, rel=1e-10)


def test_mangeney_thickness_quoted_in_section_4_5():
    # ch. 3 section 4.5: "H ~ 1.03 h_stop = 2.754 mm" with L = 0.8 mm; the factor
    # 1.03 is quoted to three significant figures (+-0.005/1.03 ~ 0.5 %)
    assert 1.03 * fr.h_stop(GLASS_MANGENEY2007) == pytest.approx(2.754e-3, rel=0.005 / 1.03)
    # and ~25 % larger h_stop than with the experimental L = 0.65 mm
    assert fr.h_stop(GLASS_MANGENEY2007) / fr.h_stop(GLASS_FELIX2004) == pytest.approx(0.8 / 0.65)


@pytest.mark.parametrize("mat", CH3, ids=lambda m: m.name)
def test_h_star_lambda_multiple_and_beta_star(mat):
    assert fr.h_star(mat) == pytest.approx(1.34 * fr.h_stop(mat), rel=1e-14)
    assert mat.beta_star == pytest.approx(1.34 * mat.beta - mat.Gamma, rel=1e-14)
    # the flow rule at h* gives Fr = beta*  (2.13)-(2.14)
    assert fr.froude_flow_rule(mat, fr.h_star(mat)) == pytest.approx(mat.beta_star, rel=1e-12)
    assert fr.h_stop(mat) < fr.h_star(mat) < fr.h_start(mat)


def test_cone_beta_star_given():
    assert GLASS_CONE.beta_star == 0.2
    assert fr.froude_flow_rule(GLASS_CONE, fr.h_star(GLASS_CONE)) == pytest.approx(0.2, rel=1e-12)


@pytest.mark.parametrize("mat", ALL_STATIC, ids=lambda m: m.name)
def test_friction_continuous_at_beta_star(mat):
    h = np.linspace(0.2, 20, 50) * 1e-3
    eps = 1e-10
    below = fr.mu_basal(h, mat.beta_star * (1 - eps), mat)
    at = fr.mu_basal(h, mat.beta_star, mat)
    above = fr.mu_basal(h, mat.beta_star * (1 + eps), mat)
    np.testing.assert_allclose(below, at, atol=1e-8)
    np.testing.assert_allclose(above, at, atol=1e-8)


@pytest.mark.parametrize("mat", ALL_STATIC, ids=lambda m: m.name)
def test_limits(mat):
    h = 3e-3
    # mu_D -> mu2 as Fr -> infinity, -> mu1 ... for h -> infinity at fixed Fr
    assert fr.mu_dynamic(h, 1e12, mat) == pytest.approx(mat.mu2, abs=1e-9)
    assert fr.mu_dynamic(1e9, 1.0, mat) == pytest.approx(mat.mu1, abs=1e-9)
    # mu_start -> mu3 for deep layers, -> mu3 + mu2 - mu1 at h = 0
    assert fr.mu_start(1e9, mat) == pytest.approx(mat.mu3, abs=1e-9)
    assert fr.mu_start(0.0, mat) == pytest.approx(mat.mu3 + mat.mu2 - mat.mu1, rel=1e-14)
    # the static limit of the three-regime law is the maximum static friction
    assert fr.mu_basal(h, 0.0, mat) == fr.mu_start(h, mat)
    assert fr.mu_intermediate(h, 0.0, mat) == pytest.approx(fr.mu_start(h, mat), rel=1e-14)


@pytest.mark.parametrize("mat", ALL_STATIC, ids=lambda m: m.name)
def test_steady_uniform_flow_balances_gravity(mat):
    # on the flow rule, dynamic friction equals tan zeta for every h >= h*
    h = fr.h_star(mat) * np.array([1.0, 1.5, 3.0, 10.0])
    Fr = fr.froude_flow_rule(mat, h)
    np.testing.assert_allclose(fr.mu_basal(h, Fr, mat), math.tan(mat.zeta), rtol=1e-13)
    u = fr.u_steady(mat, h)
    np.testing.assert_allclose(fr.froude(mat, h, u), Fr, rtol=1e-13)


def test_nu_from_bagnold_scaling():
    # independent derivation of (2.1.61): with Gamma = 0 the flow rule gives
    # u = C h^{3/2}; the in-plane stress (1/3) g h^2 sin(zeta) dh/dx equals
    # nu h^{3/2} du/dx = nu (3/2) C h^2 dh/dx, so nu = 2 g sin(zeta)/(9 C).
    mat = GLASS_FELIX2004
    h1, h2 = 4e-3, 6e-3
    C1 = fr.u_steady(mat, h1) / h1**1.5
    C2 = fr.u_steady(mat, h2) / h2**1.5
    assert C1 == pytest.approx(C2, rel=1e-12)  # pure Bagnold scaling
    assert fr.nu(mat) == pytest.approx(2 * mat.g * math.sin(mat.zeta) / (9 * C1), rel=1e-12)


@pytest.mark.parametrize("mat", CH3 + [GLASS_CONE, bidisperse_mixture(0.8)], ids=lambda m: m.name)
def test_nu_changes_sign_at_zeta1_and_zeta2(mat):
    eps = 1e-6
    z1, z2 = mat.zeta1, mat.zeta2
    assert fr.nu(mat, z1 + eps) > 0 and fr.nu(mat, z2 - eps) > 0
    assert fr.nu(mat, z1 - eps, check=False) < 0
    assert fr.nu(mat, z2 + eps, check=False) < 0
    assert abs(fr.nu(mat, z2, check=False)) < 1e-14


def test_nu_outside_range_names_parameter():
    with pytest.raises(ValueError, match=r"zeta.*\(zeta1, zeta2\) = \(29, 45\.5\) deg"):
        fr.nu(SAND_TAKAGI2011.at_slope(28.0))
    with pytest.raises(ValueError, match="zeta"):
        fr.h_stop(GLASS_FELIX2004.at_slope(35.0))


def test_input_errors():
    with pytest.raises(ValueError, match="thickness h must be >= 0"):
        fr.mu_basal(-1e-3, 0.5, SAND_TAKAGI2011)
    with pytest.raises(ValueError, match="Froude number Fr must be >= 0"):
        fr.mu_basal(1e-3, -0.5, SAND_TAKAGI2011)
    with pytest.raises(ValueError, match="below h\\*"):
        fr.u_steady(SAND_TAKAGI2011, 1e-3)
    with pytest.raises(ValueError, match="static friction law"):
        fr.mu_basal(1e-3, 0.5, bidisperse_mixture(0.5))
    with pytest.raises(ValueError, match=r"zeta3 must lie in \[zeta1, zeta2\]"):
        SAND_TAKAGI2011.replace(zeta3=deg(50.0))
    with pytest.raises(ValueError, match="no frictional hysteresis"):
        fr.check_hysteresis(GLASS_FELIX2004.replace(Lambda=1.7))


def test_pouliquen_forterre_variant():
    pf = SAND_TAKAGI2011.pouliquen_forterre_2002()
    assert pf.Gamma == 0 and pf.beta_star == pf.beta and pf.kappa == 1e-3
    assert fr.h_star(pf) == pytest.approx(fr.h_stop(pf), rel=1e-14)
    # kappa = 1e-3: the friction falls from mu_start almost at once (Fr^1e-3)
    h = 5e-3
    mid = fr.mu_intermediate(h, 1e-3 * pf.beta, pf)
    ms, md = fr.mu_start(h, pf), fr.mu_dynamic(h, pf.beta, pf)
    assert (mid - md) / (ms - md) == pytest.approx(1 - 1e-3 ** 1e-3, rel=1e-10)


def test_mu_of_I():
    assert fr.mu_of_I(0.0, 0.38, 0.64, 0.279) == 0.38
    assert fr.mu_of_I(0.279, 0.38, 0.64, 0.279) == pytest.approx(0.51)
    # I_zeta inverts mu(I) = tan zeta (2.1.32)-(2.1.33)
    z = deg(25.0)
    assert fr.mu_of_I(fr.I_zeta(z, 0.38, 0.64, 0.279), 0.38, 0.64, 0.279) == pytest.approx(math.tan(z))


@settings(max_examples=60, deadline=None)
@given(h=st.floats(1e-5, 0.05), Fr1=st.floats(0.0, 5.0), Fr2=st.floats(0.0, 5.0))
def test_dynamic_regime_is_velocity_strengthening(h, Fr1, Fr2):
    mat = SAND_TAKAGI2011
    lo, hi = sorted((Fr1 + mat.beta_star, Fr2 + mat.beta_star))
    assert fr.mu_basal(h, lo, mat) <= fr.mu_basal(h, hi, mat) + 1e-15


@settings(max_examples=60, deadline=None)
@given(h=st.floats(1e-5, 0.05), s1=st.floats(0.0, 1.0), s2=st.floats(0.0, 1.0))
def test_intermediate_regime_interpolates_monotonically(h, s1, s2):
    # for kappa = 1 the intermediate law is linear in Fr between mu_start(h) and mu_D(h, beta*)
    mat = GLASS_FELIX2004
    lo, hi = sorted((s1, s2))
    m_lo = fr.mu_basal(h, lo * mat.beta_star, mat)
    m_hi = fr.mu_basal(h, hi * mat.beta_star, mat)
    ms, md = fr.mu_start(h, mat), fr.mu_dynamic(h, mat.beta_star, mat)
    assert min(ms, md) - 1e-15 <= m_hi <= max(ms, md) + 1e-15
    assert (m_hi - m_lo) * (md - ms) >= -1e-15


# ------------------------------------------------------------------ bad inputs (issue 11, item 5)
@pytest.mark.parametrize("func", [fr.h_stop, fr.h_star, fr.h_start, fr.gamma, fr.nu])
def test_nan_slope_is_refused(func):
    # NaN compared False against both limits and went through: h_stop was NaN, h_start inf
    with pytest.raises(ValueError, match=r"zeta must lie in \(zeta1, zeta2\) = \(29, 45\.5\) deg"):
        func(SAND_TAKAGI2011, math.nan)
    with pytest.raises(ValueError, match="zeta must lie in"):
        fr.check_slope(SAND_TAKAGI2011, np.array([deg(30.0), math.nan]))
    with pytest.raises(ValueError, match=r"mu1 < tan zeta < mu2"):
        fr.I_zeta(math.nan, 0.38, 0.64, 0.3)


def test_flow_rule_refuses_thickness_below_h_star():
    # Fr = beta h/h_stop - Gamma < 0 for h < Gamma h_stop/beta < h*: the flow rule holds only for h >= h*
    m = SAND_TAKAGI2011
    hs = fr.h_star(m)
    # at h = h*: Fr = beta Lambda - Gamma = beta* (2.13)
    assert fr.froude_flow_rule(m, hs) == pytest.approx(m.beta_star, rel=1e-12)
    for h in (0.0, 0.5 * m.Gamma * fr.h_stop(m) / m.beta, 0.99 * hs):
        with pytest.raises(ValueError, match=r"below h\* = .* mm: steady uniform flow needs h >= h\* "
                                             r"\(valid range \[h\*, inf\)\)"):
            fr.froude_flow_rule(m, h)


def test_froude_checks_the_velocity():
    m = SAND_TAKAGI2011
    # Fr = |u|/sqrt(g h cos zeta): u = sqrt(g h cos zeta) gives Fr = 1 for either sign
    h = 4e-3
    u = math.sqrt(m.g * h * math.cos(m.zeta))
    assert fr.froude(m, h, -u) == pytest.approx(1.0, rel=1e-15)
    for bad in (math.nan, math.inf, [0.1, math.nan]):
        with pytest.raises(ValueError, match=r"velocity u must be finite"):
            fr.froude(m, h, bad)
    with pytest.raises(ValueError, match=r"velocity u must be a real number"):
        fr.froude(m, h, "fast")
    with pytest.raises(ValueError, match=r"thickness h must be a real number"):
        fr.mu_basal("thick", 0.5, m)
