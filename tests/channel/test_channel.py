"""Chapter 3 steady theory (thesislib.channel) against independent solutions.

The reference solutions here do not use the semi-analytic construction:
scipy's ``solve_bvp`` on the boundary-value problem (3.5)-(3.8) with H and W as
unknown parameters and the friction of ``thesislib.friction.mu_basal``;
``scipy.integrate.quad`` of the first integrals with ``mu_intermediate`` /
``mu_dynamic``; the linear force balance for the levees.
"""

import math

import numpy as np
import pytest
from scipy import integrate

from thesislib import channel as ch
from thesislib import friction as fr
from thesislib import profiles
from thesislib.channel.bvp import direct_bvp
from thesislib.materials import GLASS_FELIX2004, GLASS_MANGENEY2007, SAND_TAKAGI2011

CH3 = [SAND_TAKAGI2011, GLASS_FELIX2004]


# ---------------------------------------------------------------- reference BVP
def _bvp_continuation(m, fluxes, H0, W0, tol=1e-6):
    """thesislib.channel.bvp.direct_bvp (scipy solve_bvp of (3.5)-(3.8)), every flux converged."""
    out = direct_bvp(m, fluxes, H0, W0, tol=tol)
    for solve in out:
        assert solve.status == 0, solve.message
    assert len(out) == len(fluxes)
    return out


BVP_CASES = [
    (SAND_TAKAGI2011, [0.004, 0.007, 0.02, 0.05, 0.1]),  # 4 g/s: intermediate regime (Q_min ~ 5.2 g/s)
    (GLASS_FELIX2004, [0.003, 0.005, 0.008, 0.0175, 0.038]),  # 3 g/s: intermediate (Q_min ~ 3.7 g/s)
]


@pytest.mark.parametrize("mat,fluxes", BVP_CASES, ids=["sand", "glass"])
def test_semi_analytic_agrees_with_direct_bvp(mat, fluxes):
    first = ch.steady_channel(mat, fluxes[0])
    # start the direct solver away from the answer (thicker, 10 % wider)
    refs = _bvp_continuation(mat, fluxes, first.H * 1.002, first.W * 1.1)
    for Q, r in zip(fluxes, refs):
        sol = ch.steady_channel(mat, Q)
        H_bvp, W_bvp = r.p
        # issue requirement: 0.1 %; both constructions are in fact far closer
        assert H_bvp == pytest.approx(sol.H, rel=1e-6)
        assert W_bvp == pytest.approx(sol.W, rel=1e-6)
        # the velocity profiles agree too
        half = sol.yhat <= sol.W / 2
        u_bvp = r.sol(np.clip(sol.yhat[half] / (W_bvp / 2), 0, 1))[0]
        assert np.max(np.abs(u_bvp - sol.u[half])) < 1e-5 * sol.u_centre
        assert sol.regime == ("intermediate" if Q < ch.Q_min(mat) else "dynamic")


@pytest.mark.parametrize("mat", CH3, ids=["sand", "glass"])
@pytest.mark.parametrize("QM", [0.004, 0.02, 0.25])
def test_boundary_conditions_and_flux_constraint(mat, QM):
    sol = ch.steady_channel(mat, QM)
    # (3.6)-(3.7): no slip, no lateral shear at both interfaces, exactly
    assert sol.u[0] == 0.0 and sol.u[-1] == 0.0
    assert sol.du_dy[0] == 0.0 and sol.du_dy[-1] == 0.0
    assert sol.y[0] == pytest.approx(-sol.W / 2, abs=1e-15) and sol.y[-1] == pytest.approx(sol.W / 2, abs=1e-15)
    # symmetric, zero slope and maximum velocity at the centre
    np.testing.assert_allclose(sol.u, sol.u[::-1], rtol=0, atol=1e-15)
    i = sol.u.size // 2
    assert abs(sol.y[i]) < 1e-12 and sol.du_dy[i] == pytest.approx(0.0, abs=1e-9 * sol.u_centre / sol.W)
    assert sol.u[i] == pytest.approx(sol.u_centre, rel=1e-12)
    # (3.8): the flux of the quadrature to round-off; the trapezoid of the returned profile to its resolution
    assert sol.Q_check == pytest.approx(QM, rel=1e-12)
    assert mat.rho * sol.H * np.trapezoid(sol.u, sol.y) == pytest.approx(QM, rel=2e-3)
    assert np.all(np.diff(sol.y) > 0)


def test_fine_profile_flux_converges():
    # refining the returned profile brings its trapezoidal flux to QM at second order
    errs = []
    for n in (101, 201, 401):
        sol = ch.steady_channel(SAND_TAKAGI2011, 0.05, n=n)
        errs.append(abs(SAND_TAKAGI2011.rho * sol.H * np.trapezoid(sol.u, sol.y) / 0.05 - 1))
    assert errs[2] < errs[1] < errs[0]
    assert errs[1] / errs[2] > 3.0


@pytest.mark.parametrize("mat", CH3, ids=["sand", "glass"])
def test_coefficients_reproduce_the_friction_law(mat):
    lo, hi = ch.existence_range(mat)
    H = 0.5 * (lo + hi)
    co = ch.coefficients(mat, H)
    sq = math.sqrt(mat.g * H * math.cos(mat.zeta))
    K = 2 * mat.g * math.cos(mat.zeta) / (fr.nu(mat) * math.sqrt(H))
    assert co.K == pytest.approx(K, rel=1e-14)
    assert co.u_steady == pytest.approx(fr.u_steady(mat, H), rel=1e-13)
    assert co.u_transition == pytest.approx(mat.beta_star * sq, rel=1e-14)
    # (3.20): (u - u_s)/(c u + d) = K (mu_D - tan zeta) in the dynamic regime
    u = np.linspace(co.u_transition, 1.5 * co.u_steady, 7)
    rhs = K * (np.asarray(fr.mu_dynamic(H, u / sq, mat)) - mat.tan_zeta)
    np.testing.assert_allclose((u - co.u_steady) / (co.c * u + co.d), rhs, rtol=1e-11, atol=1e-12 * np.max(abs(rhs)))
    # (3.13): b - a u = K (mu_I - tan zeta) in the intermediate regime (kappa = 1)
    u = np.linspace(1e-6, co.u_transition, 7)
    rhs = K * (np.asarray(fr.mu_intermediate(H, u / sq, mat)) - mat.tan_zeta)
    np.testing.assert_allclose(co.b - co.a * u, rhs, rtol=1e-11, atol=1e-12 * np.max(abs(rhs)))


def _p2_dynamic_quad(mat, H, u_c, u):
    co = ch.coefficients(mat, H)
    val, _ = integrate.quad(lambda v: 2 * (co.u_steady - v) / (co.c * v + co.d), u, u_c, epsabs=0, epsrel=1e-13)
    return val


def _p2_intermediate_quad(mat, H):
    co = ch.coefficients(mat, H)
    sq = math.sqrt(mat.g * H * math.cos(mat.zeta))
    # in ln(u), so that the (Fr/beta*)^kappa kink at Fr = 0 (kappa = 1e-3) is smooth
    lt = math.log(co.u_transition)

    def f(v):
        u = math.exp(v)
        return 2 * co.K * (fr.mu_intermediate(H, u / sq, mat) - mat.tan_zeta) * u

    scale = co.K * co.u_transition * abs(co.mu_start - mat.tan_zeta)
    val, _ = integrate.quad(f, lt - 700.0, lt, epsabs=1e-13 * scale, epsrel=1e-13, limit=400)
    return val


@pytest.mark.parametrize(
    "mat", CH3 + [SAND_TAKAGI2011.replace(kappa=1e-3), GLASS_FELIX2004.replace(kappa=1e-3), GLASS_MANGENEY2007],
    ids=["sand", "glass", "sand k=1e-3", "glass k=1e-3", "mangeney"],
)
def test_existence_range_limits(mat):
    Hmin, Hmax = ch.existence_range(mat)
    assert fr.h_star(mat) < Hmin < Hmax < fr.h_start(mat)
    # H_max: the intermediate orbit reaches u_t with zero slope (2b = a u_t for kappa = 1)
    assert (abs(_p2_intermediate_quad(mat, Hmax))
            < 1e-9 * ch.coefficients(mat, Hmax).u_transition ** 2 * ch.coefficients(mat, Hmax).K)
    # H_min: homoclinic, the slope at u_t from the intermediate side equals that of the orbit through the saddle
    co = ch.coefficients(mat, Hmin)
    assert _p2_intermediate_quad(mat, Hmin) == pytest.approx(
        _p2_dynamic_quad(mat, Hmin, co.u_steady, co.u_transition), rel=1e-8)


def test_kappa_1e3_collapses_onto_h_star():
    # section 3.5.1 / 4.5: with kappa = 1e-3, H_min and H_max are only slightly (~0.1 %) above h*
    for mat in (SAND_TAKAGI2011.replace(kappa=1e-3), GLASS_FELIX2004.replace(kappa=1e-3), GLASS_MANGENEY2007):
        hs = fr.h_star(mat)
        Hmin, Hmax = ch.existence_range(mat)
        assert 0 < Hmin / hs - 1 < 1e-3 and 0 < Hmax / hs - 1 < 1e-3
    # whereas kappa = 1 lifts them well above h* (sand: 8.3 +- 0.4 mm measured)
    Hmin, Hmax = ch.existence_range(SAND_TAKAGI2011)
    assert Hmin / fr.h_star(SAND_TAKAGI2011) > 1.1


@pytest.mark.parametrize("mat", CH3, ids=["sand", "glass"])
def test_centre_velocity_matches_the_transition_slope(mat):
    # (3.24) holds at the returned solution: the two first integrals agree at u_t
    sol = ch.steady_channel(mat, 0.01)
    co = sol.coefficients
    p2_int = co.u_transition * (2 * co.b - co.a * co.u_transition)  # (3.19)
    assert sol.du_dy_transition ** 2 == pytest.approx(p2_int, rel=1e-12)
    assert p2_int == pytest.approx(_p2_dynamic_quad(mat, sol.H, sol.u_centre, co.u_transition), rel=1e-9)
    # the transition point (3.18): u(yhat_t) = u_t on the closed-form intermediate layer
    assert co.b / co.a * (1 - math.cos(math.sqrt(co.a) * sol.y_transition)) == pytest.approx(co.u_transition, rel=1e-12)
    assert sol.W_inner == sol.y_transition
    assert sol.W_outer == pytest.approx(math.sqrt(co.c * co.u_steady + co.d), rel=1e-14)


def test_half_width_by_direct_quadrature():
    # (3.25) integrated with quad in u (singular at u_c), compared with the theta quadrature
    mat = SAND_TAKAGI2011
    sol = ch.steady_channel(mat, 0.01)
    co = sol.coefficients

    def inv_p(v):
        return 1.0 / math.sqrt(_p2_dynamic_quad(mat, sol.H, sol.u_centre, v))

    core, _ = integrate.quad(inv_p, co.u_transition, sol.u_centre, epsabs=0, epsrel=1e-10, limit=200)
    assert sol.y_transition + core == pytest.approx(sol.W / 2, rel=1e-7)


@pytest.mark.parametrize("QM", [0.006, 0.05, 0.25])
def test_core_quadrature_is_converged(QM):
    # refine the Gauss-Legendre panels of the dynamic-core quadrature: W and Q_M do not move
    mat = SAND_TAKAGI2011
    sol = ch.steady_channel(mat, QM, n=2)
    P = ch.kernels._pack(mat)
    Hmin, Hmax = ch.existence_range(mat)
    x, w = np.polynomial.legendre.leggauss(24)
    H, W, Q = ch.kernels._solution(sol.log_gap, P, Hmin, Hmax, x, w)[:3]
    assert W == pytest.approx(sol.W, rel=1e-13) and Q == pytest.approx(QM, rel=1e-13) and H == sol.H


@pytest.mark.parametrize("mat", CH3, ids=["sand", "glass"])
def test_branch_is_monotonic_and_continuous_at_Q_min(mat):
    Qmin = ch.Q_min(mat)
    Hmin, Hmax = ch.existence_range(mat)
    lo = ch.steady_channel(mat, Qmin * (1 - 1e-9), n=2)
    hi = ch.steady_channel(mat, Qmin * (1 + 1e-9), n=2)
    assert lo.regime == "intermediate" and hi.regime == "dynamic"
    assert lo.H == pytest.approx(Hmax, rel=1e-6) and hi.H == pytest.approx(Hmax, rel=1e-6)
    assert lo.W == pytest.approx(hi.W, rel=1e-4)
    b = ch.dynamic_branch(mat, 20 * Qmin, n=60)
    assert np.all(np.diff(b["QM"]) > 0) and np.all(np.diff(b["W"]) > 0)
    # thinner and faster (H reaches H_min to round-off, where successive values differ by an ulp)
    assert np.all(np.diff(b["H"]) <= 4e-16 * Hmin) and np.all(np.diff(b["u_centre"]) >= -4e-16 * b["u_centre"][-1])
    assert b["H"][0] > b["H"][-1] and b["u_centre"][0] < b["u_centre"][-1]
    assert b["QM"][0] == pytest.approx(Qmin, rel=1e-9) and b["QM"][-1] == pytest.approx(20 * Qmin, rel=1e-9)
    ib = ch.intermediate_branch(mat, n=40)
    assert np.all(np.diff(ib["QM"]) < 0) and np.all(np.diff(ib["H"]) > 0)
    # the intermediate channel is one period of the cosine: W = 2 pi/sqrt(a)
    assert lo.W == pytest.approx(2 * math.pi / math.sqrt(lo.coefficients.a), rel=1e-13)
    # flux_from_thickness inverts steady_channel on both branches
    for Q in (0.5 * Qmin, 3 * Qmin):
        s = ch.steady_channel(mat, Q, n=2)
        assert ch.flux_from_thickness(mat, s.H) == pytest.approx(Q, rel=1e-6)


def test_high_flux_is_well_conditioned():
    # fig 3.9 fluxes: H within round-off of H_min; the width grows by a plateau moving at u_steady(H_min)
    mat = SAND_TAKAGI2011
    Hmin, _ = ch.existence_range(mat)
    s200, s250 = ch.steady_channel(mat, 0.2, n=2), ch.steady_channel(mat, 0.25, n=2)
    assert s250.H == pytest.approx(Hmin, rel=1e-12)
    assert np.isfinite(s250.log_gap) and s250.log_gap < s200.log_gap < 0
    dWdQ = (s250.W - s200.W) / 0.05
    assert dWdQ == pytest.approx(1 / (mat.rho * Hmin * fr.u_steady(mat, Hmin)), rel=1e-6)
    # glass at 250 g/s: u_s - u_c underflows relative to u_s, the log gap does not
    g = ch.steady_channel(GLASS_FELIX2004, 0.25, n=2)
    assert g.log_gap < -100 and g.W > 1.0 and g.Q_check == pytest.approx(0.25, rel=1e-12)


def test_approximate_width_formula():
    # (3.29) evaluated directly where u_s - u_c is representable
    sol = ch.steady_channel(SAND_TAKAGI2011, 0.03, n=2)
    direct = 2 * math.sqrt(sol.coefficients.c * sol.u_steady + sol.coefficients.d) * math.acosh(
        sol.u_steady / (sol.u_steady - sol.u_centre)
    )
    assert sol.W_approx == pytest.approx(direct, rel=1e-9)
    assert 0.8 < sol.W_approx / sol.W < 1.0


def test_inviscid_family():
    mat = GLASS_FELIX2004
    hs, hst = fr.h_star(mat), fr.h_start(mat)
    for H in (hs, 0.5 * (hs + hst), hst):
        c = ch.inviscid_channel(mat, 0.012, H)
        assert c.u == pytest.approx(fr.u_steady(mat, H), rel=1e-14)
        assert mat.rho * c.H * c.u * c.W == pytest.approx(0.012, rel=1e-14)  # (3.8) for plug flow
    w = [ch.inviscid_channel(mat, 0.012, H) for H in (hs, hst)]
    assert w[0].W > w[1].W and w[0].W_levee < w[1].W_levee  # widest channel, narrowest levees at h*


def test_minimal_levee_is_on_the_brink_of_yield():
    mat = SAND_TAKAGI2011
    H = 0.008
    lev = ch.minimal_levee(mat, H, n=400)
    assert lev.h[0] == H and lev.h[-1] == 0.0 and lev.s[0] == 0.0
    # (B 4): |dh/ds| = sqrt(mu_start(h)^2 - tan^2 zeta), checked by central differences
    dh = np.gradient(lev.h, lev.s)[5:-5]
    ms = np.asarray(fr.mu_start(lev.h[5:-5], mat))
    np.testing.assert_allclose(-dh, np.sqrt(ms**2 - mat.tan_zeta**2), rtol=2e-3)
    # width: independent quadrature of dh / sqrt(mu_start^2 - tan^2) over [0, H]
    w, _ = integrate.quad(lambda h: 1 / math.sqrt(fr.mu_start(h, mat) ** 2 - mat.tan_zeta**2), 0, H, epsrel=1e-12)
    assert lev.width == pytest.approx(w, rel=1e-10)
    # at h_start the slope vanishes at the top but the width stays finite (integrable singularity)
    hst = fr.h_start(mat)
    w_start, _ = integrate.quad(
        lambda h: 1 / math.sqrt(max(fr.mu_start(h, mat) ** 2 - mat.tan_zeta**2, 1e-300)), 0, hst, epsrel=1e-8, limit=200
    )
    assert ch.minimal_levee(mat, hst).width == pytest.approx(w_start, rel=1e-6)
    assert ch.steady_channel(mat, 0.05, n=2).W_levee == pytest.approx(
        ch.minimal_levee(mat, ch.steady_channel(mat, 0.05, n=2).H).width, rel=1e-12)


def test_velocity_reconstruction():
    sol = ch.steady_channel(GLASS_FELIX2004, 0.008)
    lam = profiles.exponential_lambda(2.35)
    sec = ch.velocity_section(sol, nz=401, lam=lam)
    i = np.argmax(sec["u_bar"])
    col = sec["u"][:, i]
    # (A 1)-(A 3): depth average is u_bar, the surface value is 2.35 u_bar
    assert integrate.simpson(col, x=sec["z"]) / sol.H == pytest.approx(sec["u_bar"][i], rel=1e-8)
    assert col[-1] == pytest.approx(2.35 * sec["u_bar"][i], rel=1e-10)
    assert np.all(sec["u"][:, sec["u_bar"] == 0][np.isfinite(sec["u"][:, sec["u_bar"] == 0])] == 0)
    assert sec["W_total"] == pytest.approx(sol.W_total)
    assert sec["y"][0] == pytest.approx(-sol.W_total / 2) and sec["y"][-1] == pytest.approx(sol.W_total / 2)


def test_errors_name_the_parameter_and_range():
    with pytest.raises(ValueError, match="mass flux QM"):
        ch.steady_channel(SAND_TAKAGI2011, 0.0)
    with pytest.raises(ValueError, match="mass flux QM"):
        ch.steady_channel(SAND_TAKAGI2011, -1e-3)
    with pytest.raises(ValueError, match="zeta"):
        ch.steady_channel(SAND_TAKAGI2011.at_slope(28.0), 0.01)  # below zeta1: nu < 0
    with pytest.raises(ValueError, match="zeta"):
        ch.existence_range(SAND_TAKAGI2011.at_slope(46.0))  # above zeta2
    with pytest.raises(ValueError, match="h\\* .* h_start|hysteresis"):
        ch.steady_channel(SAND_TAKAGI2011.replace(Lambda=4.0), 0.01)  # h* > h_start
    with pytest.raises(ValueError, match="h\\*, h_start"):
        ch.inviscid_channel(GLASS_FELIX2004, 0.012, 0.9 * fr.h_star(GLASS_FELIX2004))
    with pytest.raises(ValueError, match="h\\*, h_start"):
        ch.inviscid_channel(GLASS_FELIX2004, 0.012, 1.1 * fr.h_start(GLASS_FELIX2004))
    with pytest.raises(ValueError, match="mass flux QM"):
        ch.inviscid_channel(GLASS_FELIX2004, 0.0, fr.h_star(GLASS_FELIX2004))
    with pytest.raises(ValueError, match="kappa"):
        ch.steady_channel(SAND_TAKAGI2011.replace(kappa=1e-3), 0.01)
    with pytest.raises(ValueError, match="h_start"):
        ch.minimal_levee(SAND_TAKAGI2011, 1.1 * fr.h_start(SAND_TAKAGI2011))
    with pytest.raises(ValueError, match="H_min, h_start"):
        ch.flux_from_thickness(SAND_TAKAGI2011, 0.5 * ch.existence_range(SAND_TAKAGI2011)[0])


def test_steeper_slope_gives_thinner_slower_channel():
    # section 3.4: at constant flux a steeper slope decreases H (H_min(zeta) decreasing) and the velocity
    for mat in CH3:
        z0 = math.degrees(mat.zeta)
        sols = [ch.steady_channel(mat.at_slope(z), 0.1, n=2) for z in (z0 - 0.5, z0, z0 + 0.5)]
        Hmins = [ch.existence_range(mat.at_slope(z))[0] for z in (z0 - 0.5, z0, z0 + 0.5)]
        assert Hmins[0] > Hmins[1] > Hmins[2]
        assert sols[0].H > sols[1].H > sols[2].H
        assert sols[0].u_centre > sols[1].u_centre > sols[2].u_centre
        assert sols[0].W < sols[1].W < sols[2].W


def test_other_materials_and_slopes():
    # chapter 4 uses the channel on the cone's glass beads (beta* given directly): check against the direct BVP
    from thesislib.materials import GLASS_CONE

    sol = ch.steady_channel(GLASS_CONE, 0.0005)
    (r,) = _bvp_continuation(GLASS_CONE, [0.0005], sol.H * 1.002, sol.W * 1.1)
    assert r.p[0] == pytest.approx(sol.H, rel=1e-6) and r.p[1] == pytest.approx(sol.W, rel=1e-6)
    # a steep slope, where the channel at 50 g/s is thousands of outer layers wide (log gap < -2000)
    m = SAND_TAKAGI2011.at_slope(40.0)
    s1, s2 = ch.steady_channel(m, 0.05, n=2), ch.steady_channel(m, 0.06, n=2)
    Hmin = ch.existence_range(m)[0]
    assert s1.log_gap < -2000 and s1.Q_check == pytest.approx(0.05, rel=1e-12)
    assert (s2.W - s1.W) / 0.01 == pytest.approx(1 / (m.rho * Hmin * fr.u_steady(m, Hmin)), rel=1e-9)
    # below zeta3 there is no h_start: the dynamic branch exists, the intermediate-only one is refused
    low = SAND_TAKAGI2011.at_slope(30.5)
    assert ch.steady_channel(low, 0.3, n=2).regime == "dynamic"
    with pytest.raises(ValueError, match="zeta3"):
        ch.steady_channel(low, 0.01)


# ---------------------------------------------------------------- bad inputs (issue 11, item 5)
def test_intermediate_branch_refuses_Q_low_above_Q_min():
    m = SAND_TAKAGI2011
    qmin = ch.dynamic_branch(m, 0.02, n=2)["QM"][0]  # the branch starts at Q_min
    for q in (2.0 * qmin, 1.0):
        with pytest.raises(ValueError, match=r"Q_low = .* kg/s must lie below Q_min.*valid range \(0, .*\) kg/s"):
            ch.intermediate_branch(m, n=5, Q_low=q)
    b = ch.intermediate_branch(m, n=5, Q_low=0.5 * qmin)
    assert np.all(np.isfinite(b["QM"])) and b["QM"][-1] == pytest.approx(0.5 * qmin, rel=1e-9)
    with pytest.raises(ValueError, match=r"Q_low must be > 0 kg/s"):
        ch.intermediate_branch(m, n=5, Q_low=-1.0)


@pytest.mark.parametrize("n", [0, 1, -3, 2.5, "10", True])
def test_point_counts_are_integers_from_two(n):
    # steady_channel(n=0) clamped n to 2 in silence
    with pytest.raises(ValueError, match=r"n \(the number of points\) must be an integer >= 2"):
        ch.steady_channel(SAND_TAKAGI2011, 0.05, n=n)
    with pytest.raises(ValueError, match=r"n \(the number of points\) must be an integer >= 2"):
        ch.intermediate_branch(SAND_TAKAGI2011, n=n)
    with pytest.raises(ValueError, match=r"n \(the number of points\) must be an integer >= 2"):
        ch.minimal_levee(SAND_TAKAGI2011, 5e-3, n=n)


def test_flux_must_be_a_number():
    with pytest.raises(ValueError, match=r"mass flux QM must be a number > 0 kg/s"):
        ch.steady_channel(SAND_TAKAGI2011, "0.05")
