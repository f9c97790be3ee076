"""Through-depth profiles and segregation fluxes against closed forms derived here."""


import numpy as np
import pytest
from scipy import integrate, optimize

from thesislib import profiles as pr

PROFILES = {
    "bagnold": pr.bagnold,
    "exponential(2.05)": lambda z: pr.exponential(z, 2.05),
    "exponential(0.3)": lambda z: pr.exponential(z, 0.3),
    "linear(0)": lambda z: pr.linear(z, 0.0),
    "linear(0.5)": lambda z: pr.linear(z, 0.5),
    "linear(1)": lambda z: pr.linear(z, 1.0),
}


@pytest.mark.parametrize("name", PROFILES)
def test_profiles_are_normalised_and_increasing(name):
    f = PROFILES[name]
    assert pr.depth_average(f) == pytest.approx(1.0, abs=1e-12)  # (2.3.8)
    z = np.linspace(0, 1, 201)
    assert np.all(np.diff(f(z)) >= -1e-15)


def test_bagnold_no_slip_surface_ratio_and_shape_factor():
    assert pr.bagnold(0.0) == 0.0
    assert pr.bagnold(1.0) == pytest.approx(pr.BAGNOLD_SURFACE_RATIO)
    # chi = (25/9) int (1 - (1-z)^{3/2})^2 = (25/9)(1 - 4/5 + 1/4) = 5/4
    assert pr.shape_factor(pr.bagnold) == pytest.approx(1.25, rel=1e-12)


@pytest.mark.parametrize("A", [0.0, 0.2, 6 / 7, 1.0])
def test_linear_profile_shape_factor(A):
    # int_0^1 ((1-A) + 2 A z)^2 dz = 1 + A^2/3; 1 for plug flow and 4/3 for simple shear (ch. 5 sec. 3.2)
    assert pr.linear_shape_factor(A) == pytest.approx(pr.shape_factor(lambda z: pr.linear(z, A)), rel=1e-12)
    assert pr.linear_surface_ratio(A) == pytest.approx(pr.linear(1.0, A))
    assert pr.linear_shape_factor(1.0) == pytest.approx(4 / 3)


@pytest.mark.parametrize("lam", [0.1, 1.0, 2.05, 2.45, 5.0])
def test_exponential_closed_forms(lam):
    f = lambda z: pr.exponential(z, lam)  # noqa: E731
    assert pr.exponential_shape_factor(lam) == pytest.approx(pr.shape_factor(f), rel=1e-11)
    assert pr.exponential_surface_ratio(lam) == pytest.approx(f(1.0), rel=1e-14)
    assert pr.exponential_lambda(pr.exponential_surface_ratio(lam)) == pytest.approx(lam, rel=1e-10)


def test_exponential_lambda_quoted_in_appendix_A():
    # ch. 3 appendix A: u_s = 2.35 u implies lambda = 2.05; u_s = 2.7 u "corresponding to lambda = 2.45"
    assert pr.exponential_lambda(2.35) == pytest.approx(2.05, abs=0.005)
    # the second pair is quoted to two figures: u_s/u at lambda = 2.45 rounds to 2.7
    assert round(pr.exponential_surface_ratio(2.45), 1) == 2.7


def test_G_from_profile_matches_closed_forms():
    phi = np.linspace(0, 1, 41)
    for A in (0.1, 0.5, 1.0):
        np.testing.assert_allclose(
            pr.G_from_profile(phi, lambda z, A=A: pr.linear(z, A)), pr.G_quadratic(phi, A), atol=1e-12
        )
    np.testing.assert_allclose(pr.G_from_profile(phi, pr.bagnold), pr.G_bagnold(phi), atol=1e-12)
    # kernels agree with the vectorised functions
    for p in phi:
        assert pr.G_bagnold_k(p) == pytest.approx(pr.G_bagnold(p), abs=1e-15)
        assert pr.G_quadratic_k(p, 0.3) == pytest.approx(pr.G_quadratic(p, 0.3), abs=1e-15)


def test_G_vanishes_in_pure_phases():
    for G in (lambda p: pr.G_quadratic(p, 0.7), pr.G_bagnold):
        assert G(0.0) == 0.0 and G(1.0) == 0.0


def test_A_six_sevenths_is_the_best_linear_fit_to_bagnold():
    # ch. 5 sec. 3.1: "For A = 6/7 the linear velocity profile is close to that of Bagnold".
    # Independent derivation: minimising int_0^1 (f_lin - f_Bagnold)^2 over A gives
    # A/3 = int f_B (2z - 1) = 2 (5/3)(1/2 - B(2, 5/2)) - 1 = 2/7, i.e. A = 6/7.
    def dist(A):
        return integrate.quad(lambda z: (pr.linear(z, A) - pr.bagnold(z)) ** 2, 0, 1, epsabs=1e-14)[0]

    res = optimize.minimize_scalar(dist, bounds=(0, 1), method="bounded", options={"xatol": 1e-10})
    assert res.x == pytest.approx(6 / 7, abs=1e-6)
    # Bagnold's flux is skewed towards low concentrations of fines (maximum below phi = 1/2)
    phi = np.linspace(0, 1, 100001)
    assert phi[np.argmax(pr.G_bagnold(phi))] < 0.5
    assert phi[np.argmax(pr.G_quadratic(phi, 6 / 7))] == pytest.approx(0.5, abs=1e-5)


def test_profile_errors():
    with pytest.raises(ValueError, match=r"shear parameter A must lie in \[0, 1\]"):
        pr.linear(0.5, 1.5)
    with pytest.raises(ValueError, match=r"concentration phi must lie in \[0, 1\]"):
        pr.G_quadratic(1.2, 0.5)
    with pytest.raises(ValueError, match="lambda must be > 0"):
        pr.exponential(0.5, -1.0)
    with pytest.raises(ValueError, match=r"zhat = z/h must lie in \[0, 1\]"):
        pr.bagnold(1.5)
    with pytest.raises(ValueError, match="must be > 1"):
        pr.exponential_lambda(0.9)
