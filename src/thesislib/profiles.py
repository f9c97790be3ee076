r"""Through-depth velocity profiles f(zhat), u(z) = u_bar f(z/h), and the
segregation flux functions G(phi) that they imply.

All profiles are normalised so that the depth average is one, int_0^1 f = 1
(ch. 2 eq. 2.3.8), with zhat = z/h in [0, 1] (0 at the base, 1 at the surface).

Bagnold (ch. 2 eqs. 2.1.36, 2.1.38)
    f(zhat) = (5/3) (1 - (1 - zhat)^{3/2});   u_s/u_bar = 5/3,  chi = 5/4
Exponential (Wiederseiner et al. 2011; ch. 3 eqs. A 2, A 3)
    f(zhat) = lambda/(e^lambda - 1) exp(lambda zhat);  u_s/u_bar = lambda e^lambda/(e^lambda - 1)
Linear with shear parameter A in [0, 1] (ch. 5 eq. 3.5)
    f(zhat) = (1 - A) + 2 A zhat;   u_s/u_bar = 1 + A,  chi = 1 + A^2/3
Segregation flux (ch. 2 eq. 2.3.13)
    G(phi) = phi - int_0^phi f(zhat) dzhat
    quadratic (linear profile): G = A phi (1 - phi)          (ch. 5 eq. 3.8)
    Bagnold: G = (2/3) (1 - phi) (1 - (1 - phi)^{3/2})       (Baker et al. 2016b)
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np
from scipy import integrate, optimize


def _as_float_array(name: str, x) -> np.ndarray:
    try:
        return np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or an array of real numbers, got {x!r}") from None


def _zhat(z) -> np.ndarray:
    z = _as_float_array("scaled height zhat = z/h", z)
    if np.any(~np.isfinite(z)) or np.any(z < 0) or np.any(z > 1):
        raise ValueError("scaled height zhat = z/h must lie in [0, 1]")
    return z


LAMBDA_MAX = 700.0  # exp(lambda) overflows a float64 above ~709.78


def _number(name: str, v) -> float:
    """``v`` as a float; ValueError naming ``name`` for a value that is not a real number."""
    if isinstance(v, (bool, np.bool_, str, bytes)) or not np.isscalar(v) and np.ndim(v) != 0:
        raise ValueError(f"{name} must be a real number, got {v!r}")
    try:
        return float(v)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {v!r}") from None


def _check_A(A: float) -> float:
    A = _number("shear parameter A", A)
    if not (0.0 <= A <= 1.0):
        raise ValueError(f"shear parameter A must lie in [0, 1], got {A!r}")
    return A


def _check_lambda(lam: float) -> float:
    lam = _number("exponential-profile parameter lambda", lam)
    if not (np.isfinite(lam) and 0 < lam <= LAMBDA_MAX):
        raise ValueError(f"exponential-profile parameter lambda must be > 0 and <= {LAMBDA_MAX:g} "
                         f"(valid range (0, {LAMBDA_MAX:g}]), got {lam!r}")
    return lam


def _check_phi(phi) -> np.ndarray:
    phi = _as_float_array("concentration phi", phi)
    if np.any(~np.isfinite(phi)) or np.any(phi < 0) or np.any(phi > 1):
        raise ValueError("concentration phi must lie in [0, 1]")
    return phi


def _ret(a):
    a = np.asarray(a)
    return float(a) if a.ndim == 0 else a


# --------------------------------------------------------------------- Bagnold
def bagnold(zhat):
    """Bagnold profile normalised by the depth average, (5/3)(1 - (1 - zhat)^{3/2})."""
    z = _zhat(zhat)
    return _ret(5.0 / 3.0 * (1.0 - (1.0 - z) ** 1.5))


BAGNOLD_SURFACE_RATIO = 5.0 / 3.0
BAGNOLD_SHAPE_FACTOR = 5.0 / 4.0


# ----------------------------------------------------------------- exponential
def exponential(zhat, lam: float):
    """Exponential profile (A 2): lambda/(e^lambda - 1) exp(lambda zhat)."""
    z = _zhat(zhat)
    lam = _check_lambda(lam)
    return _ret(lam / math.expm1(lam) * np.exp(lam * z))


def exponential_surface_ratio(lam: float) -> float:
    """u_s/u_bar = lambda e^lambda/(e^lambda - 1) (A 3)."""
    lam = _check_lambda(lam)
    return lam * math.exp(lam) / math.expm1(lam)


def exponential_lambda(surface_ratio: float) -> float:
    """Invert (A 3): the lambda whose surface/depth-averaged ratio is ``surface_ratio`` (> 1)."""
    r = _number("surface/depth-averaged velocity ratio", surface_ratio)
    r_max = exponential_surface_ratio(LAMBDA_MAX)
    if not (np.isfinite(r) and 1.0 < r <= r_max):
        raise ValueError(f"surface/depth-averaged velocity ratio must be > 1 and <= {r_max:.6g} "
                         f"(valid range (1, {r_max:.6g}], lambda in (0, {LAMBDA_MAX:g}]), got {r!r}")
    # lambda e^lambda/(e^lambda-1) is increasing from 1 (lambda -> 0) and ~ lambda for large lambda
    return optimize.brentq(lambda lam: exponential_surface_ratio(lam) - r, 1e-12, min(r + 10.0, LAMBDA_MAX),
                           xtol=1e-14, rtol=1e-14)


def exponential_shape_factor(lam: float) -> float:
    """chi = int_0^1 f^2 = lambda (e^lambda + 1)/(2 (e^lambda - 1))."""
    lam = _check_lambda(lam)
    return lam * (math.exp(lam) + 1.0) / (2.0 * math.expm1(lam))


# ---------------------------------------------------------------------- linear
def linear(zhat, A: float):
    """Linear profile with shear parameter A (ch. 5 eq. 3.5): (1 - A) + 2 A zhat."""
    z = _zhat(zhat)
    A = _check_A(A)
    return _ret((1.0 - A) + 2.0 * A * z)


def linear_surface_ratio(A: float) -> float:
    return 1.0 + _check_A(A)


def linear_shape_factor(A: float) -> float:
    """chi = 1 + A^2/3 (1 for plug flow, 4/3 for simple shear)."""
    A = _check_A(A)
    return 1.0 + A * A / 3.0


# ---------------------------------------------------------- generic properties
def shape_factor(f) -> float:
    """chi = int_0^1 f(zhat)^2 dzhat for a normalised profile callable ``f``."""
    val, _ = integrate.quad(lambda z: float(f(z)) ** 2, 0.0, 1.0, epsabs=1e-13, epsrel=1e-12)
    return val


def depth_average(f) -> float:
    """int_0^1 f(zhat) dzhat (one for every profile of this module)."""
    val, _ = integrate.quad(lambda z: float(f(z)), 0.0, 1.0, epsabs=1e-13, epsrel=1e-12)
    return val


# ---------------------------------------------------------- segregation fluxes
@nb.njit(cache=True)
def G_quadratic_k(phi, A):
    """Quadratic flux A phi (1 - phi) (scalar kernel for the solvers)."""
    return A * phi * (1.0 - phi)


@nb.njit(cache=True)
def G_bagnold_k(phi):
    """Bagnold flux (2/3)(1 - phi)(1 - (1 - phi)^{3/2}) (scalar kernel)."""
    s = 1.0 - phi
    return 2.0 / 3.0 * s * (1.0 - s * math.sqrt(s))


def G_quadratic(phi, A: float):
    """G(phi) = A phi (1 - phi) (ch. 5 eq. 3.8), from the linear profile."""
    phi = _check_phi(phi)
    A = _check_A(A)
    return _ret(A * phi * (1.0 - phi))


def G_bagnold(phi):
    """G(phi) = (2/3)(1 - phi)(1 - (1 - phi)^{3/2}), from the Bagnold profile."""
    phi = _check_phi(phi)
    s = 1.0 - phi
    return _ret(2.0 / 3.0 * s * (1.0 - s**1.5))


def G_from_profile(phi, f):
    """G(phi) = phi - int_0^phi f(zhat) dzhat (ch. 2 eq. 2.3.13) by quadrature."""
    phi = _check_phi(phi)
    flat = np.atleast_1d(phi).ravel()
    out = np.empty_like(flat)
    for i, p in enumerate(flat):
        val, _ = integrate.quad(lambda z: float(f(z)), 0.0, p, epsabs=1e-13, epsrel=1e-12)
        out[i] = p - val
    return _ret(out.reshape(np.shape(phi)))
