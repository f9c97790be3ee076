r"""The single implementation of the basal friction laws and the viscosity.

Equation numbers refer to the thesis (chapter 2: ``2.1.x``; chapter 3: Rocha,
Johnson & Gray 2019; chapter 4: fingering on a cone).

Friction law (ch. 3 eqs. 2.7-2.12, ch. 4 eqs. 3.5-3.9)
    Fr = |u| / sqrt(g h cos zeta)                                        (2.8)
    mu_D(h, Fr) = mu1 + (mu2 - mu1) / (1 + h beta / (L (Fr + Gamma)))    (2.10)
    mu_start(h) = mu3 + (mu2 - mu1) / (1 + h / L)                        (2.11)
    mu_I(h, Fr) = (Fr/beta*)^kappa (mu_D(h, beta*) - mu_start(h)) + mu_start(h)  (2.12)
    mu_b = mu_D for Fr >= beta*, mu_I for 0 < Fr < beta*, and at Fr = 0 the
    static friction, which is whatever balances the other forces up to
    mu_start(h) (2.11); :func:`mu_basal` returns that maximum, mu_start(h).
Thresholds
    h_stop = gamma L with gamma = (mu2 - tan zeta)/(tan zeta - mu1)  (2.1.62, 3.10)
    h_start = L ((mu2 - mu1)/(tan zeta - mu3) - 1)                   (2.1.63)
    h* = Lambda h_stop, beta* = Lambda beta - Gamma                   (2.13, 2.14)
Flow rule (2.1.65 / 2.9) and steady velocity (3.9)
    Fr = beta h / h_stop - Gamma,  u_steady = sqrt(g h cos zeta) (beta h/h_stop - Gamma)
Viscosity coefficient (2.1.61 / ch. 3 2.15 / ch. 5 3.19)
    nu = 2 L sqrt(g) sin zeta / (9 beta sqrt(cos zeta)) (tan zeta2 - tan zeta)/(tan zeta - tan zeta1)
mu(I) rheology (1.2.2)
    mu(I) = mu1 + (mu2 - mu1)/(1 + I0/I)

The scalar kernels (suffix ``_k``; ``mu_basal_p`` takes the packed parameter
array of :func:`friction_params`) are ``numba.njit(inline="always")`` functions that
solvers call from their own kernels (inlined at numba-IR level: a callee loaded
from the numba cache as object code cannot be inlined by LLVM, and calling it
made the radial and 2-D update kernels 20-50 % slower whenever the channel theory
had compiled and cached the friction kernels first); the public functions below validate their inputs, then
call the same kernels over NumPy arrays.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .materials import Material, rad

# ---------------------------------------------------------------------------
# packed parameters for solver kernels
# (module-level ints: numba kernels that index with them compile them as constants)
P_MU1, P_MU2, P_MU3, P_BETA, P_L, P_GAMMA, P_BETA_STAR, P_KAPPA = range(8)
N_PARAMS = 8
# the constant Coulomb law of the solvers (law "coulomb") packs only [tan(delta)]
P_TAN_DELTA = 0


def friction_params(material: Material) -> np.ndarray:
    """Pack the friction law into a float64 array for the numba kernels.

    Order: mu1, mu2, mu3, beta, L, Gamma, beta*, kappa (indices ``P_*``).
    mu3 is NaN for a material without a static law (chapter 5).
    """
    mu3 = math.tan(material.zeta3) if material.zeta3 is not None else np.nan
    return np.array(
        [
            material.mu1,
            material.mu2,
            mu3,
            material.beta,
            material.L,
            material.Gamma,
            material.beta_star,
            material.kappa,
        ],
        dtype=np.float64,
    )


# ---------------------------------------------------------------------------
# scalar kernels (no validation: callers guarantee h >= 0, Fr >= 0)
@nb.njit(cache=True, fastmath=False, inline="always")
def mu_dynamic_k(h, Fr, mu1, mu2, beta, L, Gamma):
    """Dynamic friction mu_D(h, Fr) (ch. 3 eq. 2.10), written without 1/(Fr+Gamma)."""
    a = L * (Fr + Gamma)
    denom = a + h * beta
    if denom > 0.0:
        return mu1 + (mu2 - mu1) * a / denom
    return mu2  # h = 0 and Fr + Gamma = 0: no material, limit h -> 0


@nb.njit(cache=True, fastmath=False, inline="always")
def mu_start_k(h, mu1, mu2, mu3, L):
    """Maximum static friction mu_start(h) = mu3 + (mu2 - mu1)/(1 + h/L) (2.11)."""
    return mu3 + (mu2 - mu1) * L / (L + h)


@nb.njit(cache=True, fastmath=False, inline="always")
def mu_intermediate_k(h, Fr, mu1, mu2, mu3, beta, L, Gamma, beta_star, kappa):
    """Intermediate friction mu_I(h, Fr) (ch. 3 eq. 2.12)."""
    ms = mu_start_k(h, mu1, mu2, mu3, L)
    md = mu_dynamic_k(h, beta_star, mu1, mu2, beta, L, Gamma)
    r = Fr / beta_star
    if kappa != 1.0:
        r = r**kappa
    return r * (md - ms) + ms


@nb.njit(cache=True, fastmath=False, inline="always")
def mu_basal_k(h, Fr, mu1, mu2, mu3, beta, L, Gamma, beta_star, kappa):
    """Three-regime friction (2.7): dynamic for Fr >= beta*, intermediate for
    0 < Fr < beta*, maximum static friction mu_start(h) at Fr = 0."""
    if Fr >= beta_star:
        return mu_dynamic_k(h, Fr, mu1, mu2, beta, L, Gamma)
    if Fr > 0.0:
        return mu_intermediate_k(h, Fr, mu1, mu2, mu3, beta, L, Gamma, beta_star, kappa)
    return mu_start_k(h, mu1, mu2, mu3, L)


@nb.njit(cache=True, fastmath=False, inline="always")
def mu_basal_p(h, Fr, p):
    """:func:`mu_basal_k` with the packed parameters of :func:`friction_params`."""
    return mu_basal_k(h, Fr, p[P_MU1], p[P_MU2], p[P_MU3], p[P_BETA], p[P_L], p[P_GAMMA], p[P_BETA_STAR], p[P_KAPPA])


@nb.njit(cache=True, fastmath=False, inline="always")
def mu_start_p(h, p):
    """:func:`mu_start_k` with packed parameters."""
    return mu_start_k(h, p[P_MU1], p[P_MU2], p[P_MU3], p[P_L])


@nb.njit(cache=True, fastmath=False, inline="always")
def nu_k(zeta, zeta1, zeta2, beta, L, g):
    """nu = 2 L sqrt(g) sin(zeta)/(9 beta sqrt(cos zeta)) gamma (2.1.61); unchecked."""
    t = math.tan(zeta)
    gam = (math.tan(zeta2) - t) / (t - math.tan(zeta1))
    return 2.0 * L * math.sqrt(g) * math.sin(zeta) / (9.0 * beta * math.sqrt(math.cos(zeta))) * gam


@nb.njit(cache=True, fastmath=False, inline="always")
def froude_flow_rule_k(h, beta, h_stop, Gamma):
    """Flow rule Fr = beta h/h_stop - Gamma (2.1.65 / 2.9); unchecked."""
    return beta * h / h_stop - Gamma


@nb.njit(cache=True, fastmath=False, inline="always")
def u_steady_k(h, g, cos_zeta, beta, h_stop, Gamma):
    """Steady uniform velocity sqrt(g h cos zeta) (beta h/h_stop - Gamma) (ch. 3 eq. 3.9); unchecked."""
    return math.sqrt(g * h * cos_zeta) * froude_flow_rule_k(h, beta, h_stop, Gamma)


@nb.njit(cache=True)
def _u_steady_array(h, g, cos_zeta, beta, h_stop, Gamma, out):
    for i in range(h.size):
        out[i] = u_steady_k(h[i], g, cos_zeta, beta, h_stop, Gamma)


@nb.njit(cache=True)
def _mu_basal_array(h, Fr, p, out):
    for i in range(h.size):
        out[i] = mu_basal_p(h[i], Fr[i], p)


@nb.njit(cache=True)
def _mu_dynamic_array(h, Fr, p, out):
    for i in range(h.size):
        out[i] = mu_dynamic_k(h[i], Fr[i], p[P_MU1], p[P_MU2], p[P_BETA], p[P_L], p[P_GAMMA])


@nb.njit(cache=True)
def _mu_intermediate_array(h, Fr, p, out):
    for i in range(h.size):
        out[i] = mu_intermediate_k(h[i], Fr[i], p[P_MU1], p[P_MU2], p[P_MU3], p[P_BETA], p[P_L], p[P_GAMMA],
                                   p[P_BETA_STAR], p[P_KAPPA])


@nb.njit(cache=True)
def _mu_start_array(h, p, out):
    for i in range(h.size):
        out[i] = mu_start_p(h[i], p)


# ---------------------------------------------------------------------------
# validation helpers
def _as_float(name: str, x) -> np.ndarray:
    try:
        return np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or an array of real numbers, got {x!r}") from None


def _as_nonneg(name: str, x, unit: str) -> np.ndarray:
    a = _as_float(name, x)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got non-finite values")
    if np.any(a < 0):
        raise ValueError(f"{name} must be >= 0 {unit}(valid range [0, inf)), got min {a.min():.6g}")
    return a


def _need_static(material: Material, what: str) -> None:
    if material.zeta3 is None:
        raise ValueError(
            f"{what} needs the static friction law, but material {material.name!r} has no zeta3"
        )


def _slope(material: Material, zeta) -> np.ndarray:
    return _as_float("slope angle zeta", material.zeta if zeta is None else zeta)


def check_slope(material: Material, zeta=None, what: str = "the model") -> None:
    """Raise ValueError unless zeta1 < zeta < zeta2 (where steady uniform flow exists)."""
    z = _slope(material, zeta)
    with np.errstate(invalid="ignore"):  # tan(inf) is NaN: refused below
        t = np.tan(z)  # the formulas divide by tan zeta - mu1: refuse the slopes one rounding away from the limits too
    outside = ~((z > material.zeta1) & (z < material.zeta2) & (t > material.mu1) & (t < material.mu2))  # NaN too
    if np.any(outside):
        bad = z[outside]
        raise ValueError(
            f"slope angle zeta = {rad(float(np.ravel(bad)[0])):.4g} deg is outside the range where {what} holds: "
            f"zeta must lie in (zeta1, zeta2) = ({rad(material.zeta1):.4g}, {rad(material.zeta2):.4g}) deg "
            f"for {material.name!r}"
        )


def _ret(a: np.ndarray):
    return float(a) if a.ndim == 0 else a


# ---------------------------------------------------------------------------
# public, vectorised API
def froude(material: Material, h, u):
    """Fr = |u|/sqrt(g h cos zeta) (2.8); h > 0."""
    h = _as_nonneg("thickness h", h, "m ")
    if np.any(h == 0):
        raise ValueError("thickness h must be > 0 to define the Froude number (valid range (0, inf) m)")
    u = _as_float("velocity u", u)
    if not np.all(np.isfinite(u)):
        raise ValueError("velocity u must be finite (valid range (-inf, inf) m/s), got non-finite values")
    return _ret(np.abs(u) / np.sqrt(material.g * h * math.cos(material.zeta)))


def _broadcast(h, Fr):
    h = _as_nonneg("thickness h", h, "m ")
    Fr = _as_nonneg("Froude number Fr", Fr, "")
    hb, Fb = np.broadcast_arrays(h, Fr)
    return np.array(hb, dtype=np.float64, order="C"), np.array(Fb, dtype=np.float64, order="C")


def mu_dynamic(h, Fr, material: Material):
    """Dynamic friction mu_D(h, Fr) (ch. 3 eq. 2.10; ch. 4 eq. 3.7 with Gamma = 0)."""
    hb, Fb = _broadcast(h, Fr)
    out = np.empty(hb.size)
    _mu_dynamic_array(hb.ravel(), Fb.ravel(), friction_params(material), out)
    return _ret(out.reshape(hb.shape))


def mu_start(h, material: Material):
    """Maximum static friction mu_start(h) (2.1.67 / ch. 3 2.11)."""
    _need_static(material, "mu_start")
    h = _as_nonneg("thickness h", h, "m ")
    hb = np.array(h, dtype=np.float64, order="C")
    out = np.empty(hb.size)
    _mu_start_array(hb.ravel(), friction_params(material), out)
    return _ret(out.reshape(hb.shape))


def mu_intermediate(h, Fr, material: Material):
    """Intermediate friction mu_I(h, Fr) (ch. 3 eq. 2.12; ch. 4 eq. 3.8)."""
    _need_static(material, "mu_intermediate")
    hb, Fb = _broadcast(h, Fr)
    out = np.empty(hb.size)
    _mu_intermediate_array(hb.ravel(), Fb.ravel(), friction_params(material), out)
    return _ret(out.reshape(hb.shape))


def mu_basal(h, Fr, material: Material):
    """The three-regime basal friction mu_b(h, Fr) (2.7); at Fr = 0 the maximum
    static friction mu_start(h).  For a material without a static law
    (chapter 5) only the dynamic regime exists: use :func:`mu_dynamic`."""
    _need_static(material, "mu_basal")
    hb, Fb = _broadcast(h, Fr)
    out = np.empty(hb.size)
    _mu_basal_array(hb.ravel(), Fb.ravel(), friction_params(material), out)
    return _ret(out.reshape(hb.shape))


def regime(h, Fr, material: Material):
    """'dynamic', 'intermediate' or 'static' for each (h, Fr)."""
    hb, Fb = _broadcast(h, Fr)
    r = np.where(Fb >= material.beta_star, "dynamic", np.where(Fb > 0, "intermediate", "static"))
    return str(r) if r.ndim == 0 else r


def gamma(material: Material, zeta=None):
    """gamma(zeta) = (mu2 - tan zeta)/(tan zeta - mu1) (ch. 3 eq. 3.10)."""
    check_slope(material, zeta, "the h_stop curve")
    t = np.tan(_slope(material, zeta))
    return _ret((material.mu2 - t) / (t - material.mu1))


def h_stop(material: Material, zeta=None):
    """Deposit thickness h_stop(zeta) = gamma L (2.1.62), for zeta1 < zeta < zeta2 [m]."""
    return _ret(material.L * np.asarray(gamma(material, zeta)))


def h_star(material: Material, zeta=None):
    """Thinnest steady uniform flow h* = Lambda h_stop (2.13), with Lambda = (beta* + Gamma)/beta [m]."""
    return _ret(material.Lambda_effective * np.asarray(h_stop(material, zeta)))


def h_start(material: Material, zeta=None):
    """Thickness at which a static layer fails, h_start(zeta) (2.1.63) [m].

    Defined for zeta3 < zeta < zeta2; below zeta3 no layer starts spontaneously
    and ``inf`` is returned.
    """
    _need_static(material, "h_start")
    check_slope(material, zeta, "the h_start curve")
    t = np.tan(_slope(material, zeta))
    with np.errstate(divide="ignore"):
        ratio = np.where(t > material.mu3, (material.mu2 - material.mu1) / np.maximum(t - material.mu3, 1e-300), np.inf)
    return _ret(material.L * (ratio - 1.0))


def check_hysteresis(material: Material) -> None:
    """Raise ValueError unless h* < h_start (the metastable range exists)."""
    hs, hst = float(h_star(material)), float(h_start(material))
    if not hs < hst:
        raise ValueError(
            f"material {material.name!r} has no frictional hysteresis at zeta = {rad(material.zeta):.4g} deg: "
            f"h* = {hs * 1e3:.4g} mm must be smaller than h_start = {hst * 1e3:.4g} mm "
            f"(valid range: h* < h_start; lower Lambda or raise zeta3)"
        )


def _check_dynamic_thickness(material: Material, h: np.ndarray) -> None:
    """ValueError unless h >= h* (steady uniform flow on the flow rule exists only there)."""
    hs = h_star(material)
    if np.any(h < hs * (1 - 1e-12)):
        raise ValueError(
            f"thickness h = {float(np.min(h)) * 1e3:.4g} mm is below h* = {hs * 1e3:.4g} mm: steady uniform "
            f"flow needs h >= h* (valid range [h*, inf))"
        )


def froude_flow_rule(material: Material, h):
    """Steady uniform Froude number Fr = beta h/h_stop - Gamma (2.1.65 / 2.9).

    Valid in the dynamic regime, h >= h* (where Fr >= beta* > 0); thinner layers raise ValueError."""
    h = _as_nonneg("thickness h", h, "m ")
    _check_dynamic_thickness(material, h)
    return _ret(np.asarray(froude_flow_rule_k(h, material.beta, float(h_stop(material)), material.Gamma)))


def h_flow_rule(material: Material, Fr):
    """Inverse flow rule: thickness of the steady uniform flow with Froude number Fr."""
    Fr = _as_nonneg("Froude number Fr", Fr, "")
    return _ret(h_stop(material) * (Fr + material.Gamma) / material.beta)


def u_steady(material: Material, h):
    """Steady uniform velocity sqrt(g h cos zeta) (beta h/(gamma L) - Gamma) (ch. 3 eq. 3.9).

    Valid in the dynamic regime, h >= h*; thinner layers raise ValueError.
    """
    h = _as_nonneg("thickness h", h, "m ")
    _check_dynamic_thickness(material, h)
    hb = np.array(h, dtype=np.float64, order="C")
    out = np.empty(hb.size)
    _u_steady_array(
        hb.ravel(), material.g, math.cos(material.zeta), material.beta, float(h_stop(material)), material.Gamma, out
    )
    return _ret(out.reshape(hb.shape))


def nu(material: Material, zeta=None, check: bool = True):
    """Viscosity coefficient nu [m^1.5 s^-1] (2.1.61 / ch. 3 2.15 / ch. 5 3.19).

    With ``check`` (default) a slope outside (zeta1, zeta2), where nu <= 0 and
    the viscous model does not hold, raises ValueError; ``check=False`` returns
    the raw formula (used to illustrate the sign change).
    """
    z = _slope(material, zeta)
    if check:
        check_slope(material, z, "the viscous term (nu > 0)")
    t = np.tan(z)
    gam = (material.mu2 - t) / (t - material.mu1)
    val = 2.0 * material.L * math.sqrt(material.g) * np.sin(z) / (9.0 * material.beta * np.sqrt(np.cos(z))) * gam
    return _ret(val)


def mu_of_I(I, mu1: float, mu2: float, I0: float):
    """mu(I) rheology (1.2.2): mu1 + (mu2 - mu1)/(1 + I0/I), I >= 0 (mu(0) = mu1)."""
    I = _as_nonneg("inertial number I", I, "")
    if not I0 > 0:
        raise ValueError(f"I0 must be > 0, got {I0!r}")
    return _ret(mu1 + (mu2 - mu1) * I / (I + I0))


def I_zeta(zeta, mu1: float, mu2: float, I0: float):
    """Inertial number of steady uniform flow, I = I0 (tan zeta - mu1)/(mu2 - tan zeta) (2.1.33)."""
    t = np.tan(_as_float("slope angle zeta", zeta))
    if np.any(~((t > mu1) & (t < mu2))):  # NaN is outside
        raise ValueError(
            f"zeta must satisfy mu1 < tan zeta < mu2, i.e. lie in ({math.degrees(math.atan(mu1)):.4g}, "
            f"{math.degrees(math.atan(mu2)):.4g}) deg"
        )
    return _ret(I0 * (t - mu1) / (mu2 - t))


def thresholds(material: Material) -> dict:
    """h_stop, h*, h_start [m] and nu [m^1.5/s] at the material's slope."""
    out = {
        "h_stop": float(h_stop(material)),
        "h_star": float(h_star(material)),
        "nu": float(nu(material)),
        "beta_star": material.beta_star,
        "gamma": float(gamma(material)),
    }
    if material.zeta3 is not None:
        out["h_start"] = float(h_start(material))
    return out
