r"""Chapter 3 steady theory: the unique leveed channel (Rocha, Johnson & Gray 2019).

A fully developed, steady, parallel-sided leveed flow on a slope zeta carries a
mass flux Q_M down a central channel of constant thickness H (3.4) and width
W.  The depth-averaged downslope velocity u(y) obeys (3.5)

    d2u/dy2 = 2 g cos(zeta) / (nu sqrt(H)) (mu_b(H, u) - tan zeta),

with no slip and no lateral shear stress at the levee-channel interfaces,
u = du/dy = 0 at y = +-W/2 (3.6)-(3.7), and the flux constraint
Q_M = rho H int u dy (3.8).  With yhat = y + W/2 (3.12) and kappa = 1:

* next to the levee the friction is intermediate and (3.5) is linear,
  d2u/dyhat2 = b - a u (3.13), with (3.14)-(3.15)

      K = 2 g cos(zeta)/(nu sqrt(H)),  b = K (mu_start(H) - tan zeta),
      a = K (mu_start(H) - mu_D(H, beta*)) / u_transition,

  so u = (b/a)(1 - cos(sqrt(a) yhat)) (3.16), up to the transition
  u_transition = beta* sqrt(g H cos zeta) (3.17) at yhat_t (3.18), where
  du/dyhat = sqrt(u_t (2b - a u_t)) (3.19);
* in the core the friction is dynamic and d2u/dyhat2 = (u - u_steady)/(c u + d)
  (3.20), with u_steady (3.9) and (3.21)

      c = nu sqrt(H) / (2 g (mu2 - tan zeta) cos zeta),
      d = nu H (Gamma L + H beta) / (2 (mu2 - tan zeta) L sqrt(g cos zeta)),

  whose first integral (3.23), with du/dyhat = 0 at u = u_centre, is
  p^2 = (2/c^2) [(c u_s + d) ln((c u_c + d)/(c u + d)) - c (u_c - u)];
* matching the two slopes at u_t (3.24) fixes u_centre(H); the width follows
  from the quadrature (3.25), the flux from (3.8).

Solutions exist for H in [H_min, H_max]: H_max where u_centre = u_transition
(2b = a u_t), H_min where the orbit is homoclinic (u_centre = u_steady).  For
Q_M below Q_min = Q(H_max) only the intermediate law is active, u is one period
of the cosine and W = 2 pi/sqrt(a) (H in [H_max, h_start]).

Conditioning (why the construction is not "root-find H")
-------------------------------------------------------
On the dynamic branch H differs from H_min by O(u_steady - u_centre), which at
the fluxes of fig. 3.9 is far below round-off, while W and Q_M grow like
log(1/(u_steady - u_centre)).  The branch is therefore parameterised by the
*log gap*

    ell = ln(delta / X),   delta = u_steady - u_centre,   X = u_steady - u_transition,

ell in (-inf, 0]: ell = 0 is H_max (u_centre = u_t), ell -> -inf is H_min.
Given ell, H solves (3.24) by Brent's method on [H_min, H_max]; the flux
Q_M(ell) is monotonic and is inverted for ell.  The dynamic quadrature uses the
variable theta with u = u_steady - delta cosh(theta), which is exact for the
linearisation (3.26) about the saddle: the width is sqrt(D) theta_m plus an
integral of r - 1 = (p_lin/p) - 1, which decays like exp(theta - theta_m), so
neither the integrable singularity at u_centre nor the logarithmically wide
plateau needs to be resolved; (3.23) is evaluated as
p^2 = (2 w/(c (c u + d))) [c (delta + w) + (c u_s + d) phi(s)], with
w = u_c - u, s = c w/(c u + d) and phi(s) = (log1p(s) - s)/s by its series for
small s, so nothing cancels near u = u_centre.

Levees and velocity reconstruction
----------------------------------
Minimal levees (appendix B): static grains everywhere on the brink of yield,
mu_b = mu_start(h) (B 3), so dh/dy = -+sqrt(mu_start(h)^2 - tan^2 zeta) (B 4),
integrated from h = H at the channel edge to h = 0; W_total = W + 2 W_levee.
Velocity (appendix A): u(y, z) = f(z/H) u_bar(y) (A 1) with the exponential
profile f (A 2) of :mod:`thesislib.profiles` (lambda = 2.05 <-> u_s = 2.35 u (A 3)).

Inviscid family (section 3.2): for nu = 0, u = u_steady(H) (3.9),
W = Q_M/(rho H u_steady) (3.11), for any H in [h*, h_start].

Every friction value comes from :mod:`thesislib.friction` (its numba kernels
inside the kernels here); nu is :func:`thesislib.friction.nu`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba as nb
import numpy as np

from . import friction as fr
from . import profiles
from .materials import Material, rad

__all__ = [
    "Coefficients",
    "ChannelSolution",
    "InviscidChannel",
    "LeveeProfile",
    "coefficients",
    "existence_range",
    "Q_min",
    "flux_from_thickness",
    "thickness_from_flux",
    "steady_channel",
    "dynamic_branch",
    "intermediate_branch",
    "inviscid_channel",
    "minimal_levee",
    "reconstruct_velocity",
    "velocity_section",
    "inviscid_section",
    "phase_orbit",
    "LOG_GAP_MIN",
]

#: most negative log gap ln((u_steady - u_centre)/(u_steady - u_transition)) handled.  The kernels
#: never form u_steady - u_centre where it would underflow, so the only limit is the flux itself
#: (Q_M grows linearly with -ell: at -1e7 the channel is ~1e7 outer boundary layers wide).
LOG_GAP_MIN = -1.0e7

# packed parameters of the kernels
(I_G, I_COS, I_TAN, I_NU, I_BSTAR, I_BETA, I_L, I_GAMMA, I_MU1, I_MU2, I_MU3, I_HSTOP, I_KAPPA, I_RHO,
 I_HSTAR, I_HSTART) = range(16)

_GL_X, _GL_W = np.polynomial.legendre.leggauss(12)
_GL64_X, _GL64_W = np.polynomial.legendre.leggauss(64)
_THETA_TAIL = 40.0  # r - 1 < e^-40 further than this from theta_m


# ---------------------------------------------------------------------------
# validation and packing
def _check_material(material: Material, need_kappa_one: bool = False) -> None:
    if not isinstance(material, Material):
        raise ValueError(f"material must be a thesislib.materials.Material, got {type(material).__name__}")
    if material.zeta3 is None:
        raise ValueError(
            f"material {material.name!r} has no static friction law (zeta3): the leveed channel needs mu_start"
        )
    fr.nu(material)  # ValueError unless zeta1 < zeta < zeta2 (nu > 0)
    fr.check_hysteresis(material)  # ValueError unless h* < h_start
    if need_kappa_one and material.kappa != 1.0:
        raise ValueError(
            f"kappa = {material.kappa:g}: the closed-form intermediate layer (3.16) needs kappa = 1 "
            "(valid value: 1); existence_range() accepts any kappa > 0"
        )


def _pack(material: Material) -> np.ndarray:
    P = np.empty(16)
    P[I_G] = material.g
    P[I_COS] = math.cos(material.zeta)
    P[I_TAN] = math.tan(material.zeta)
    P[I_NU] = fr.nu(material)
    P[I_BSTAR] = material.beta_star
    P[I_BETA] = material.beta
    P[I_L] = material.L
    P[I_GAMMA] = material.Gamma
    P[I_MU1] = material.mu1
    P[I_MU2] = material.mu2
    P[I_MU3] = material.mu3
    P[I_HSTOP] = fr.h_stop(material)
    P[I_KAPPA] = material.kappa
    P[I_RHO] = material.rho
    P[I_HSTAR] = fr.h_star(material)
    P[I_HSTART] = fr.h_start(material)
    return P


def _check_flux(QM) -> float:
    q = float(QM)
    if not (math.isfinite(q) and q > 0):
        raise ValueError(f"mass flux QM must be > 0 kg/s (valid range (0, inf) kg/s), got {QM!r}")
    return q


# ---------------------------------------------------------------------------
# numba kernels
@nb.njit(cache=True)
def _coef(H, P):
    """K, a, b, c, d, u_steady, u_transition, mu_start(H), mu_D(H, beta*) (3.9, 3.14-3.17, 3.21)."""
    g = P[I_G]
    cz = P[I_COS]
    tz = P[I_TAN]
    muS = fr.mu_start_k(H, P[I_MU1], P[I_MU2], P[I_MU3], P[I_L])
    muD = fr.mu_dynamic_k(H, P[I_BSTAR], P[I_MU1], P[I_MU2], P[I_BETA], P[I_L], P[I_GAMMA])
    sq = math.sqrt(g * H * cz)
    ut = P[I_BSTAR] * sq
    # steady uniform velocity (3.9), the friction module's kernel
    us = fr.u_steady_k(H, g, cz, P[I_BETA], P[I_HSTOP], P[I_GAMMA])
    K = 2.0 * g * cz / (P[I_NU] * math.sqrt(H))
    b = K * (muS - tz)
    a = K * (muS - muD) / ut
    m2 = P[I_MU2] - tz
    c = 1.0 / (K * m2)
    d = sq * (P[I_L] * P[I_GAMMA] + H * P[I_BETA]) / (K * m2 * P[I_L])
    return K, a, b, c, d, us, ut, muS, muD


@nb.njit(cache=True)
def _phi(s):
    """(log1p(s) - s)/s without cancellation (-> -s/2 as s -> 0)."""
    if s < 0.1:
        # sum_{k>=2} (-1)^(k+1) s^(k-1)/k; truncation error < s^22/24
        sk = s
        acc = -0.5 * s
        for k in range(3, 24):
            sk = sk * s
            term = sk / k
            if k % 2 == 1:
                acc += term
            else:
                acc -= term
        return acc
    return (math.log1p(s) - s) / s


@nb.njit(cache=True)
def _pint2(H, P):
    """(du/dyhat)^2 at the transition from the intermediate side: first integral of
    (3.5) with mu_I (2.12), 2K u_t [(mu_S - tan) - (mu_S - mu_D*)/(kappa + 1)];
    = u_t (2b - a u_t) (3.19) for kappa = 1."""
    K, a, b, c, d, us, ut, muS, muD = _coef(H, P)
    return 2.0 * K * ut * ((muS - P[I_TAN]) - (muS - muD) / (P[I_KAPPA] + 1.0))


@nb.njit(cache=True)
def _p2_dyn(w, delta, c, d, us, u):
    """(du/dyhat)^2 of the dynamic orbit (3.23) at u = u_c - w, written without cancellation."""
    cu = c * u + d
    s = c * w / cu
    return 2.0 * w / (c * cu) * (c * (delta + w) + (c * us + d) * _phi(s))


@nb.njit(cache=True)
def _F(H, P, ell):
    """Matching condition (3.24): p_int^2 - p_dyn^2 at u_t, with u_c = u_s - X e^ell."""
    K, a, b, c, d, us, ut, muS, muD = _coef(H, P)
    X = us - ut
    delta = X * math.exp(ell)
    w = -X * math.expm1(ell)
    pdyn2 = _p2_dyn(w, delta, c, d, us, ut) if w > 0.0 else 0.0
    return _pint2(H, P) - pdyn2


@nb.njit(cache=True)
def _G_hmax(H, P, unused):
    """Zero at H_max: intermediate orbit reaches u_t with zero slope (2b = a u_t for kappa = 1)."""
    K, a, b, c, d, us, ut, muS, muD = _coef(H, P)
    return (muS - P[I_TAN]) - (muS - muD) / (P[I_KAPPA] + 1.0)


@nb.njit(cache=True)
def _Q_int(H, P):
    """Flux of the purely intermediate channel, 2 pi rho H b / a^(3/2) (3.8 with 3.16, W = 2 pi/sqrt(a))."""
    K, a, b, c, d, us, ut, muS, muD = _coef(H, P)
    return 2.0 * math.pi * P[I_RHO] * H * b / (a * math.sqrt(a))


@nb.njit(cache=True)
def _Q_int_minus(H, P, q):
    return _Q_int(H, P) - q


@nb.njit(cache=True)
def _fun(mode, x, P, arg):
    if mode == 0:
        return _F(x, P, arg)
    if mode == 1:
        return _G_hmax(x, P, arg)
    if mode == 2:
        return _Q_int_minus(x, P, arg)
    return _F(arg, P, x)  # mode 3: log gap ell at given H


M_F, M_HMAX, M_QINT, M_ELL = 0, 1, 2, 3


@nb.njit(cache=True)
def _brent(mode, xa, xb, P, arg, xtol, rtol, maxiter):
    """Brent's method (as scipy's brentq) for _fun(mode, x, P, arg) = 0 on [xa, xb]; NaN if not bracketed."""
    xpre = xa
    xcur = xb
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    fpre = _fun(mode, xpre, P, arg)
    fcur = _fun(mode, xcur, P, arg)
    if fpre * fcur > 0.0:
        return np.nan
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    for _ in range(maxiter):
        if fpre != 0.0 and fcur != 0.0 and ((fpre < 0.0) != (fcur < 0.0)):
            xblk = xpre
            fblk = fpre
            spre = xcur - xpre
            scur = spre
        if abs(fblk) < abs(fcur):
            xpre = xcur
            xcur = xblk
            xblk = xpre
            fpre = fcur
            fcur = fblk
            fblk = fpre
        delta = 0.5 * (xtol + rtol * abs(xcur))
        sbis = 0.5 * (xblk - xcur)
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre = scur
                scur = stry
            else:
                spre = sbis
                scur = sbis
        else:
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0.0 else -delta
        fcur = _fun(mode, xcur, P, arg)
    return xcur


@nb.njit(cache=True)
def _range(P):
    """(H_min, H_max); NaN when the intermediate orbit never reaches u_t with zero slope."""
    hs = P[I_HSTAR]
    hst = P[I_HSTART]
    if math.isfinite(hst):
        hup = hst * (1.0 - 1e-13)
    else:  # zeta <= zeta3: no h_start; bracket H_max by doubling
        hup = 2.0 * hs
        for _ in range(80):
            if _G_hmax(hup, P, 0.0) < 0.0:
                break
            hup *= 2.0
    Hmax = _brent(M_HMAX, hs, hup, P, 0.0, 1e-18, 4e-16, 200)
    Hmin = _brent(M_F, hs, Hmax, P, -np.inf, 1e-18, 4e-16, 200)
    return Hmin, Hmax


@nb.njit(cache=True)
def _H_of_ell(ell, P, Hmin, Hmax):
    if ell >= 0.0:
        return Hmax
    if _F(Hmin, P, ell) <= 0.0:  # ell so negative that F(H_min; ell) = F(H_min; -inf) = 0 to round-off
        return Hmin
    return _brent(M_F, Hmin, Hmax, P, ell, 1e-18, 4e-16, 200)


@nb.njit(cache=True)
def _theta_m(ell):
    """arccosh(e^-ell), stable for any ell <= 0."""
    if ell > -1.0:
        return math.acosh(math.exp(-ell))
    return -ell + math.log1p(math.sqrt(-math.expm1(2.0 * ell)))


@nb.njit(cache=True)
def _acosh_us_over_gap(us, X, ell):
    """arccosh(u_s/(u_s - u_c)) of (3.29) with u_s - u_c = X e^ell, for any ell <= 0."""
    lz = math.log(us / X) - ell  # ln(u_s/delta)
    if lz < 18.0:
        return math.acosh(math.exp(lz))
    return lz + math.log(2.0)  # arccosh(z) = ln(2z) - 1/(4 z^2) - ...; z > 6e7


@nb.njit(cache=True)
def _w_of_theta(theta, X, ell):
    """w = u_c - u = delta (cosh theta - 1) = 2 delta sinh^2(theta/2), delta = X e^ell, without overflow."""
    if theta < 20.0:
        sh = math.sinh(0.5 * theta)
        return 2.0 * X * math.exp(ell) * sh * sh
    return X * (0.5 * (math.exp(ell + theta) + math.exp(ell - theta)) - math.exp(ell))


@nb.njit(cache=True)
def _r_theta(theta, X, ell, c, d, us):
    """r = p_lin/p = sqrt(D/(...)) with p_lin^2 = (w^2 + 2 delta w)/D, D = c u_c + d (-> 1 at the centre)."""
    delta = X * math.exp(ell)
    uc = us - delta
    D = c * uc + d
    w = _w_of_theta(theta, X, ell)
    if w <= 1e-200 * X:  # r - 1 = O(c w/D): exactly 1 in double precision (and no underflow below)
        return 1.0
    u = uc - w
    cu = c * u + d
    s = c * w / cu
    ratio = (w + 2.0 * delta) * c * cu / (2.0 * D * (c * (delta + w) + (c * us + d) * _phi(s)))
    return math.sqrt(ratio)


@nb.njit(cache=True)
def _solution(ell, P, Hmin, Hmax, xg, wg):
    """Dynamic-branch solution at log gap ell: returns
    H, W, Q, u_c, yhat_t, p_t, theta_m, half-width of the dynamic core."""
    H = _H_of_ell(ell, P, Hmin, Hmax)
    K, a, b, c, d, us, ut, muS, muD = _coef(H, P)
    X = us - ut
    delta = X * math.exp(ell)
    uc = us - delta
    # intermediate layer: yhat_t (3.18) via atan2 with sin from (3.19); int_0^yt u dyhat
    p2 = _pint2(H, P)
    pt = math.sqrt(p2) if p2 > 0.0 else 0.0
    sa = math.sqrt(a)
    yt = math.atan2(pt * sa / b, 1.0 - a * ut / b) / sa
    Iu_int = b / a * (yt - math.sin(sa * yt) / sa)
    # dynamic core
    D = c * uc + d
    sD = math.sqrt(D)
    if ell >= 0.0:
        thm = 0.0
    else:
        thm = _theta_m(ell)
    wmax = -X * math.expm1(ell)
    lo = thm - _THETA_TAIL
    if lo < 0.0:
        lo = 0.0
    npan = int(math.ceil(thm - lo))
    Ir = 0.0
    Iur = 0.0
    if npan > 0:
        hpan = (thm - lo) / npan
        for k in range(npan):
            t0 = lo + k * hpan
            for j in range(xg.size):
                th = t0 + 0.5 * hpan * (xg[j] + 1.0)
                rr = _r_theta(th, X, ell, c, d, us)
                u = uc - _w_of_theta(th, X, ell)
                Ir += 0.5 * hpan * wg[j] * (rr - 1.0)
                Iur += 0.5 * hpan * wg[j] * u * (rr - 1.0)
    dsinh = math.sqrt(wmax * wmax + 2.0 * delta * wmax)  # delta sinh(theta_m)
    half_core = sD * (thm + Ir)
    Iu_core = sD * (us * thm - dsinh + Iur)
    W = 2.0 * (yt + half_core)
    Q = 2.0 * P[I_RHO] * H * (Iu_int + Iu_core)
    return H, W, Q, uc, yt, pt, thm, half_core


@nb.njit(cache=True)
def _Q_minus(ell, P, arg):
    # arg is the target flux; PX = [P (16 entries), H_min, H_max, 12 Gauss nodes, 12 weights] (_pack_ext)
    H, W, Q, uc, yt, pt, thm, hc = _solution(ell, P[:16], P[16], P[17], P[18:30], P[30:42])
    return Q - arg


@nb.njit(cache=True)
def _brent_Q(xa, xb, P, arg, xtol, rtol, maxiter):
    """The same Brent iteration for the flux equation _Q_minus (a second copy: numba has no
    recursion through one function, and _Q_minus itself calls _brent)."""
    xpre = xa
    xcur = xb
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    fpre = _Q_minus(xpre, P, arg)
    fcur = _Q_minus(xcur, P, arg)
    if fpre * fcur > 0.0:
        return np.nan
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    for _ in range(maxiter):
        if fpre != 0.0 and fcur != 0.0 and ((fpre < 0.0) != (fcur < 0.0)):
            xblk = xpre
            fblk = fpre
            spre = xcur - xpre
            scur = spre
        if abs(fblk) < abs(fcur):
            xpre = xcur
            xcur = xblk
            xblk = xpre
            fpre = fcur
            fcur = fblk
            fblk = fpre
        delta = 0.5 * (xtol + rtol * abs(xcur))
        sbis = 0.5 * (xblk - xcur)
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre = scur
                scur = stry
            else:
                spre = sbis
                scur = sbis
        else:
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0.0 else -delta
        fcur = _Q_minus(xcur, P, arg)
    return xcur


@nb.njit(cache=True)
def _ell_of_Q(q, PX, ell_lo):
    return _brent_Q(ell_lo, 0.0, PX, q, 1e-14, 1e-15, 300)


# ---------------------------------------------------------------------------
# public API
@dataclass(frozen=True)
class Coefficients:
    """Thickness-dependent coefficients of the channel ODEs (SI).

    ``a, b`` of the intermediate layer (3.13)-(3.15), ``c, d`` of the dynamic
    core (3.20)-(3.21), ``K = 2 g cos(zeta)/(nu sqrt(H))`` (3.5), the steady
    uniform and transition velocities (3.9), (3.17).
    """

    H: float
    K: float
    a: float
    b: float
    c: float
    d: float
    u_steady: float
    u_transition: float
    mu_start: float
    mu_dynamic_transition: float

    @property
    def u_centre_intermediate(self) -> float:
        """Centre of the intermediate phase plane, u = b/a (d2u/dy2 = 0: the inflection points)."""
        return self.b / self.a

    @property
    def W_outer(self) -> float:
        """Outer (dynamic) boundary-layer width sqrt(c u_steady + d) (3.28)."""
        return math.sqrt(self.c * self.u_steady + self.d)


def coefficients(material: Material, H: float) -> Coefficients:
    """The coefficients (3.14), (3.15), (3.21), u_steady (3.9) and u_transition (3.17) at thickness H."""
    _check_material(material)
    H = float(H)
    hs, hst = fr.h_star(material), fr.h_start(material)
    if not (hs * (1 - 1e-12) <= H <= hst):
        raise ValueError(
            f"thickness H = {H * 1e3:.6g} mm must lie in [h*, h_start] = [{hs * 1e3:.6g}, {hst * 1e3:.6g}] mm"
        )
    return Coefficients(H, *_coef(H, _pack(material)))


def existence_range(material: Material) -> tuple[float, float]:
    """(H_min, H_max) [m]: the homoclinic limit u_centre = u_steady and the limit
    u_centre = u_transition (2b = a u_t for kappa = 1) of section 3.3.

    Any kappa > 0 is accepted (the intermediate first integral is closed-form).
    """
    _check_material(material)
    return _checked_range(_pack(material), material)


def _checked_range(P, material):
    Hmin, Hmax = _range(P)
    if not (np.isfinite(Hmin) and np.isfinite(Hmax)):
        raise ValueError(
            f"no steady viscous channel for {material.name!r} at zeta = {rad(material.zeta):.4g} deg: the intermediate "
            "orbit never reaches the transition velocity with zero slope (no H_max in (h*, h_start))"
        )
    return float(Hmin), float(Hmax)


def _no_hstart(material, what):
    raise ValueError(
        f"{what} needs a finite h_start: zeta = {rad(material.zeta):.4g} deg must exceed zeta3 = "
        f"{rad(material.zeta3):.4g} deg (valid range (zeta3, zeta2)); only the dynamic branch exists below"
    )


def _pack_ext(material: Material):
    P = _pack(material)
    Hmin, Hmax = _checked_range(P, material)
    PX = np.concatenate([P, [Hmin, Hmax], _GL_X, _GL_W])
    return P, PX, Hmin, Hmax


def Q_min(material: Material) -> float:
    """Critical flux [kg/s] at H_max, below which no dynamic-friction core exists (2 pi rho H b/a^(3/2))."""
    _check_material(material, need_kappa_one=True)
    P = _pack(material)
    return float(_Q_int(_checked_range(P, material)[1], P))


def flux_from_thickness(material: Material, H) -> float | np.ndarray:
    """Q_M(H) [kg/s]: the flux of the viscous channel of thickness H.

    Dynamic branch for H in (H_min, H_max], intermediate branch for H in
    [H_max, h_start) (Q -> 0 at h_start); Q_M -> inf as H -> H_min.  Near H_min the
    map is extremely steep (H is within round-off of H_min at high fluxes), so
    use :func:`steady_channel` (parameterised by the log gap) to go from Q_M to H.
    """
    _check_material(material, need_kappa_one=True)
    P, PX, Hmin, Hmax = _pack_ext(material)
    hst = P[I_HSTART]
    Hs = np.atleast_1d(np.asarray(H, dtype=float))
    out = np.empty(Hs.shape)
    for i, h in enumerate(Hs.ravel()):
        if not (Hmin < h < hst):
            raise ValueError(
                f"thickness H = {h * 1e3:.6g} mm is outside (H_min, h_start) = ({Hmin * 1e3:.6g}, {hst * 1e3:.6g}) mm "
                "where steady viscous channels exist"
            )
        if h >= Hmax:
            out.flat[i] = _Q_int(h, P)
        else:
            ell = _brent(M_ELL, LOG_GAP_MIN, 0.0, P, h, 1e-14, 1e-15, 300)
            if not np.isfinite(ell):
                raise ValueError(f"thickness H = {h * 1e3:.6g} mm is within round-off of H_min: the flux is unbounded")
            out.flat[i] = _solution(ell, P, Hmin, Hmax, _GL_X, _GL_W)[2]
    return float(out[0]) if np.ndim(H) == 0 else out


def thickness_from_flux(material: Material, QM: float) -> float:
    """H(Q_M) [m], the inverse of :func:`flux_from_thickness`."""
    return steady_channel(material, QM, n=2).H


@dataclass(frozen=True)
class LeveeProfile:
    """Minimal levee (appendix B): thickness h [m] at distance ``s`` [m] outward from the channel edge."""

    H: float
    s: np.ndarray
    h: np.ndarray
    width: float


@dataclass(frozen=True)
class ChannelSolution:
    """Steady viscous channel for one flux (SI units).

    ``y`` in [-W/2, W/2] (centre at 0), ``yhat = y + W/2`` (3.12) and the
    depth-averaged velocity ``u``; ``regime`` is "dynamic" when a
    dynamic-friction core exists (Q_M > Q_min), "intermediate" otherwise.
    """

    material: Material = field(repr=False)
    QM: float
    H: float
    W: float
    regime: str
    u_centre: float
    u_steady: float
    u_transition: float
    y_transition: float  # yhat of the transition points (3.18); nan in the intermediate regime
    du_dy_transition: float  # (3.19)
    log_gap: float  # ln((u_s - u_c)/(u_s - u_t)); nan in the intermediate regime
    W_inner: float  # (3.27); W/2 in the intermediate regime (the whole half channel is intermediate)
    W_outer: float  # (3.28); nan in the intermediate regime
    W_approx: float  # (3.29)
    W_levee: float  # minimal levee width on each side (B 4)
    coefficients: Coefficients = field(repr=False)
    y: np.ndarray = field(repr=False)
    yhat: np.ndarray = field(repr=False)
    u: np.ndarray = field(repr=False)
    du_dy: np.ndarray = field(repr=False)
    Q_check: float = field(repr=False, default=float("nan"))  # flux of the quadrature, = QM to round-off

    @property
    def W_total(self) -> float:
        """Channel plus two minimal levees, W + 2 W_levee [m]."""
        return self.W + 2.0 * self.W_levee

    @property
    def transition_points(self) -> tuple[float, float, float]:
        """(y_left, y_right, u) of the intermediate/dynamic transitions [m, m, m/s]."""
        return (self.y_transition - self.W / 2, self.W / 2 - self.y_transition, self.u_transition)

    def surface_velocity(self, ratio: float = 2.35) -> np.ndarray:
        """u_s(y) = ratio * u(y) (A 3)."""
        return ratio * self.u

    def levee(self, n: int = 200) -> LeveeProfile:
        return minimal_levee(self.material, self.H, n=n)


def _intermediate_profile(a, b, yhat):
    return b / a * (1.0 - np.cos(np.sqrt(a) * yhat)), b / np.sqrt(a) * np.sin(np.sqrt(a) * yhat)


def _dynamic_profile(P, H, ell, co, yt, half_core, n):
    """(yhat, u, du/dyhat) on theta nodes from the transition (theta_m) to the centre (0)."""
    X = co[5] - co[6]
    c, d, us = co[3], co[4], co[5]
    delta = X * math.exp(ell)
    uc = us - delta
    sD = math.sqrt(c * uc + d)
    thm = _theta_m(ell)
    lo = max(0.0, thm - _THETA_TAIL)
    if lo > 0.0:  # plateau (r = 1 to round-off) coarse, the last 40 units of theta dense
        n1 = max(n // 4, 2)
        th = np.concatenate([np.linspace(0.0, lo, n1), np.linspace(lo, thm, n - n1 + 1)[1:]])
    else:
        th = np.linspace(0.0, thm, n)
    n = th.size
    # cumulative int_0^theta r dtheta by 12-point Gauss-Legendre on each interval
    cum = np.zeros(n)
    for k in range(1, n):
        t0, t1 = th[k - 1], th[k]
        nodes = t0 + 0.5 * (t1 - t0) * (_GL_X + 1.0)
        cum[k] = cum[k - 1] + 0.5 * (t1 - t0) * sum(
            wj * _r_theta(tj, X, ell, c, d, us) for tj, wj in zip(nodes, _GL_W)
        )
    # distance from the centre; rescale by round-off so that theta_m lands exactly on yhat_t
    dist = sD * cum
    if dist[-1] > 0:
        dist *= half_core / dist[-1]
    w = np.array([_w_of_theta(t, X, ell) for t in th])
    u = uc - w
    p = np.array([math.sqrt(max(_p2_dyn(wi, delta, c, d, us, ui), 0.0)) for wi, ui in zip(w, u)])
    yhat = yt + half_core - dist
    return yhat[::-1], u[::-1], p[::-1]


def _levee_width(material: Material, H: float) -> float:
    # h = H - s^2: dh = -2 s ds removes the sqrt singularity at h_start
    tz = material.tan_zeta
    S = math.sqrt(H)
    s = 0.5 * S * (_GL64_X + 1.0)
    ms = np.asarray(fr.mu_start(H - s * s, material))
    return float(0.5 * S * np.sum(_GL64_W * 2.0 * s / np.sqrt(ms * ms - tz * tz)))


def steady_channel(material: Material, QM: float, n: int = 401) -> ChannelSolution:
    """The unique steady leveed channel carrying mass flux ``QM`` [kg/s] (section 3.3).

    ``n`` sets the number of points of the returned profile (half channel:
    ~n/4 in the intermediate layer, ~3n/4 in the core).  Raises ValueError for
    QM <= 0, a slope where nu <= 0, no hysteresis (h* >= h_start) or kappa != 1.
    """
    _check_material(material, need_kappa_one=True)
    q = _check_flux(QM)
    n = max(int(n), 2)
    P, PX, Hmin, Hmax = _pack_ext(material)
    Qmin = _Q_int(Hmax, P)
    nh = max(n // 2, 2)
    if q <= Qmin:
        if not math.isfinite(P[I_HSTART]):
            _no_hstart(material, f"a flux QM = {q:.4g} kg/s below Q_min = {Qmin:.4g} kg/s (intermediate regime)")
        H = _brent(M_QINT, Hmax, P[I_HSTART] * (1 - 1e-13), P, q, 1e-18, 4e-16, 300)
        co = _coef(H, P)
        K, a, b, c, d, us, ut = co[:7]
        W = 2.0 * math.pi / math.sqrt(a)
        yh = np.linspace(0.0, W / 2, nh)
        uh, ph = _intermediate_profile(a, b, yh)
        regime, uc, yt, pt, ell = "intermediate", 2.0 * b / a, float("nan"), float("nan"), float("nan")
        W_outer = W_approx = float("nan")
        W_inner = W / 2
        Qc = _Q_int(H, P)
    else:
        ell_lo = LOG_GAP_MIN
        if _Q_minus(ell_lo, PX, q) < 0:
            raise ValueError(
            f"mass flux QM = {q:.6g} kg/s is too large: the channel would be wider than {-LOG_GAP_MIN:.0e} outer "
            f"boundary layers (valid range (0, {_Q_minus(ell_lo, PX, 0.0):.4g}] kg/s)"
        )
        ell = float(_ell_of_Q(q, PX, ell_lo))
        H, W, Qc, uc, yt, pt, thm, half_core = _solution(ell, P, Hmin, Hmax, _GL_X, _GL_W)
        co = _coef(H, P)
        K, a, b, c, d, us, ut = co[:7]
        ni = max(nh // 4, 2)
        yi = np.linspace(0.0, yt, ni)
        ui, pi_ = _intermediate_profile(a, b, yi)
        yd, ud, pd = _dynamic_profile(P, H, ell, co, yt, half_core, nh - ni + 1)
        yh = np.concatenate([yi, yd[1:]])
        uh = np.concatenate([ui, ud[1:]])
        ph = np.concatenate([pi_, pd[1:]])
        regime = "dynamic"
        W_inner = yt
        W_outer = math.sqrt(c * us + d)
        W_approx = 2.0 * W_outer * _acosh_us_over_gap(us, us - ut, ell)  # (3.29)
    # whole channel, symmetric
    y = np.concatenate([yh - W / 2, (W / 2 - yh[::-1])[1:]])
    u = np.concatenate([uh, uh[::-1][1:]])
    p = np.concatenate([ph, -ph[::-1][1:]])
    yhat = y + W / 2
    coeffs = Coefficients(H, *co)
    return ChannelSolution(
        material=material,
        QM=q,
        H=float(H),
        W=float(W),
        regime=regime,
        u_centre=float(uc),
        u_steady=float(co[5]),
        u_transition=float(co[6]),
        y_transition=float(yt),
        du_dy_transition=float(pt),
        log_gap=float(ell),
        W_inner=float(W_inner),
        W_outer=float(W_outer),
        W_approx=float(W_approx),
        W_levee=_levee_width(material, float(H)),
        coefficients=coeffs,
        y=y,
        yhat=yhat,
        u=u,
        du_dy=p,
        Q_check=float(Qc),
    )


@nb.njit(cache=True)
def _branch_kernel(ells, P, Hmin, Hmax, xg, wg, out):
    for i in range(ells.size):
        H, W, Q, uc, yt, pt, thm, hc = _solution(ells[i], P, Hmin, Hmax, xg, wg)
        co = _coef(H, P)
        c, d, us = co[3], co[4], co[5]
        out[i, 0] = H
        out[i, 1] = W
        out[i, 2] = Q
        out[i, 3] = uc
        out[i, 4] = yt
        out[i, 5] = math.sqrt(c * us + d)
        out[i, 6] = 2.0 * math.sqrt(c * us + d) * _acosh_us_over_gap(us, us - co[6], ells[i])
        out[i, 7] = us


def dynamic_branch(material: Material, Q_max: float, n: int = 200) -> dict:
    """The dynamic branch from Q_min to ``Q_max`` [kg/s] as ``n`` points (arrays, SI):
    keys QM, H, W, u_centre, W_inner, W_outer, W_approx (3.29), u_steady, log_gap.

    Points are spaced so that Q_M is close to uniform (log gap mapped from a
    uniform flux grid through the monotonic, nearly linear Q(ell))."""
    _check_material(material, need_kappa_one=True)
    Q_max = _check_flux(Q_max)
    P, PX, Hmin, Hmax = _pack_ext(material)
    Qmin = _Q_int(Hmax, P)
    if Q_max <= Qmin:
        raise ValueError(f"Q_max = {Q_max:.6g} kg/s must exceed Q_min = {Qmin:.6g} kg/s (valid range (Q_min, inf))")
    ell_end = float(_ell_of_Q(Q_max, PX, LOG_GAP_MIN))
    # a coarse ell grid, then interpolate ell(Q) on a uniform Q grid (Q(ell) is smooth and monotonic)
    m = max(int(n), 2)
    s = np.linspace(0.0, 1.0, m)
    ells = ell_end * s  # uniform in ell as a start
    out = np.empty((m, 8))
    _branch_kernel(np.ascontiguousarray(ells), P, Hmin, Hmax, _GL_X, _GL_W, out)
    # redistribute uniformly in Q
    Qt = np.linspace(Qmin, Q_max, m)
    ells = np.interp(Qt, out[:, 2], ells)
    ells[0], ells[-1] = 0.0, ell_end
    _branch_kernel(np.ascontiguousarray(ells), P, Hmin, Hmax, _GL_X, _GL_W, out)
    return {
        "QM": out[:, 2].copy(),
        "H": out[:, 0].copy(),
        "W": out[:, 1].copy(),
        "u_centre": out[:, 3].copy(),
        "W_inner": out[:, 4].copy(),
        "W_outer": out[:, 5].copy(),
        "W_approx": out[:, 6].copy(),
        "u_steady": out[:, 7].copy(),
        "log_gap": ells,
    }


def intermediate_branch(material: Material, n: int = 200, Q_low: float | None = None) -> dict:
    """The intermediate branch H in [H_max, h_start) (Q_M from Q_min down to ``Q_low``, default Q_min/1000):
    keys QM, H, W (= 2 pi/sqrt(a)), u_centre (= 2b/a)."""
    _check_material(material, need_kappa_one=True)
    P = _pack(material)
    Hmax = _checked_range(P, material)[1]
    if not math.isfinite(P[I_HSTART]):
        _no_hstart(material, "the intermediate branch")
    Qmin = _Q_int(Hmax, P)
    Q_low = Qmin * 1e-3 if Q_low is None else _check_flux(Q_low)
    H_low = _brent(M_QINT, Hmax, P[I_HSTART] * (1 - 1e-13), P, Q_low, 1e-18, 4e-16, 300)
    Hs = np.linspace(Hmax, H_low, max(int(n), 2))
    Q = np.empty_like(Hs)
    W = np.empty_like(Hs)
    uc = np.empty_like(Hs)
    for i, h in enumerate(Hs):
        co = _coef(h, P)
        a, b = co[1], co[2]
        Q[i] = _Q_int(h, P)
        W[i] = 2 * math.pi / math.sqrt(a)
        uc[i] = 2 * b / a
    return {"QM": Q, "H": Hs, "W": W, "u_centre": uc}


def phase_orbit(material: Material, H: float, n: int = 400) -> dict:
    """The closed orbit (u, du/dy) for thickness H in [H_min, H_max] (fig. 3.8a), with
    u_centre, the transition point and the limiting cases.  H = H_min gives the
    homoclinic orbit (u_centre = u_steady)."""
    _check_material(material, need_kappa_one=True)
    P = _pack(material)
    Hmin, Hmax = _checked_range(P, material)
    H = float(H)
    if not (Hmin * (1 - 1e-14) <= H <= Hmax * (1 + 1e-14)):
        raise ValueError(
            f"thickness H = {H * 1e3:.6g} mm must lie in [H_min, H_max] = [{Hmin * 1e3:.6g}, {Hmax * 1e3:.6g}] mm"
        )
    co = _coef(H, P)
    K, a, b, c, d, us, ut = co[:7]
    X = us - ut
    if H <= Hmin:
        ell = -np.inf
    elif H >= Hmax:
        ell = 0.0
    else:
        ell = _brent(M_ELL, LOG_GAP_MIN, 0.0, P, H, 1e-14, 1e-15, 300)
        if not np.isfinite(ell):  # H within round-off of H_min: the homoclinic orbit
            ell = -np.inf
    delta = X * math.exp(ell)
    uc = us - delta
    ui = np.linspace(0.0, ut, n // 2)
    pi_ = np.sqrt(np.maximum(ui * (2 * b - a * ui), 0.0))
    wmax = uc - ut
    w = np.linspace(wmax, 0.0, n - n // 2)
    ud = uc - w
    pd = np.array([math.sqrt(max(_p2_dyn(wi, delta, c, d, us, u_), 0.0)) if wi > 0 else 0.0 for wi, u_ in zip(w, ud)])
    return {
        "H": H,
        "u": np.concatenate([ui, ud]),
        "p": np.concatenate([pi_, pd]),
        "u_centre": uc,
        "u_steady": us,
        "u_transition": ut,
        "p_transition": math.sqrt(max(_pint2(H, P), 0.0)),
        "u_inflection": b / a,
        "p_inflection": b / math.sqrt(a),
        "coefficients": Coefficients(H, *co),
    }


# ---------------------------------------------------------------------------
# inviscid family, levees, velocity reconstruction
@dataclass(frozen=True)
class InviscidChannel:
    """Inviscid plug-flow channel (3.9)-(3.11): width W, plug velocity u, minimal levee width."""

    QM: float
    H: float
    W: float
    u: float
    W_levee: float

    @property
    def W_total(self) -> float:
        return self.W + 2.0 * self.W_levee


def inviscid_channel(material: Material, QM: float, H: float) -> InviscidChannel:
    """The inviscid (nu = 0) channel of thickness H in [h*, h_start] carrying QM:
    u = u_steady(H) (3.9), W = QM/(rho H u_steady) (3.11)."""
    if material.zeta3 is None:
        raise ValueError(f"material {material.name!r} has no static friction law (zeta3)")
    fr.check_slope(material, what="steady uniform flow")
    fr.check_hysteresis(material)
    q = _check_flux(QM)
    H = float(H)
    hs, hst = fr.h_star(material), fr.h_start(material)
    if not (hs * (1 - 1e-12) <= H <= hst * (1 + 1e-12)):
        raise ValueError(
            f"thickness H = {H * 1e3:.6g} mm must lie in [h*, h_start] = [{hs * 1e3:.6g}, {hst * 1e3:.6g}] mm "
            "for the inviscid family"
        )
    H = min(max(H, hs), hst)
    us = float(fr.u_steady(material, H))
    return InviscidChannel(QM=q, H=H, W=q / (material.rho * H * us), u=us, W_levee=_levee_width(material, H))


def minimal_levee(material: Material, H: float, n: int = 200) -> LeveeProfile:
    """Minimal static levee holding a channel of thickness H (appendix B, B 4).

    Returns h at distance s >= 0 outward from the channel edge, from h = H at
    s = 0 to h = 0 at s = width; requires 0 < H <= h_start (mu_start(h) >= tan zeta).
    """
    if material.zeta3 is None:
        raise ValueError(f"material {material.name!r} has no static friction law (zeta3)")
    fr.check_slope(material, what="the levee model")
    H = float(H)
    hst = fr.h_start(material)
    if not (0.0 < H <= hst * (1 + 1e-12)):
        raise ValueError(
            f"levee thickness H = {H * 1e3:.6g} mm must lie in (0, h_start] = (0, {hst * 1e3:.6g}] mm "
            "(thicker static layers cannot stand)"
        )
    H = min(H, hst)
    tz = material.tan_zeta
    S = math.sqrt(H)
    # s-variable sigma with h = H - sigma^2; cumulative distance by Gauss-Legendre per interval
    sig = np.linspace(0.0, S, max(int(n), 2))
    dist = np.zeros_like(sig)
    for k in range(1, sig.size):
        nodes = sig[k - 1] + 0.5 * (sig[k] - sig[k - 1]) * (_GL_X + 1.0)
        ms = np.asarray(fr.mu_start(np.maximum(H - nodes * nodes, 0.0), material))
        dist[k] = dist[k - 1] + 0.5 * (sig[k] - sig[k - 1]) * np.sum(_GL_W * 2 * nodes / np.sqrt(ms * ms - tz * tz))
    h = np.maximum(H - sig * sig, 0.0)
    return LeveeProfile(H=H, s=dist, h=h, width=float(dist[-1]))


def reconstruct_velocity(u_bar, h, z, lam: float = None):
    """u(y, z) = f(z/h) u_bar(y) (A 1) with the exponential profile (A 2); lambda defaults
    to the value giving u_s = 2.35 u_bar (A 3).  Zero where h = 0 or z > h (NaN above the surface)."""
    lam = profiles.exponential_lambda(2.35) if lam is None else float(lam)
    u_bar = np.asarray(u_bar, dtype=float)
    h = np.asarray(h, dtype=float)
    z = np.asarray(z, dtype=float)
    ub, hb, zb = np.broadcast_arrays(u_bar, h, z)
    out = np.full(ub.shape, np.nan)
    inside = (zb <= hb) & (hb > 0)
    zh = np.where(inside, zb / np.where(hb > 0, hb, 1.0), 0.0)
    out[inside] = np.asarray(profiles.exponential(np.clip(zh[inside], 0.0, 1.0), lam)) * ub[inside]
    return out


def velocity_section(sol: "ChannelSolution", nz: int = 60, lam: float = None, n_levee: int = 120) -> dict:
    """The whole cross-section (channel plus minimal levees) of a viscous solution (figs 3.12c, 3.13).

    Returns y [m] across the section, the thickness h(y) [m], z nodes [m] and
    u(y, z) [m/s] by (A 1)-(A 3) (NaN above the free surface, 0 in the levees);
    for an inviscid channel use :func:`inviscid_section`."""
    if not isinstance(sol, ChannelSolution):
        raise ValueError("sol must be a ChannelSolution from steady_channel(); use inviscid_section() for InviscidChannel")
    mat = sol.material
    lev = minimal_levee(mat, sol.H, n=n_levee)
    yl = -sol.W / 2 - lev.s[::-1]
    y = np.concatenate([yl[:-1], sol.y, (sol.W / 2 + lev.s)[1:]])
    h = np.concatenate([lev.h[::-1][:-1], np.full(sol.y.size, sol.H), lev.h[1:]])
    ub = np.concatenate([np.zeros(lev.s.size - 1), sol.u, np.zeros(lev.s.size - 1)])
    z = np.linspace(0.0, sol.H, nz)
    U = reconstruct_velocity(ub[None, :], h[None, :], z[:, None], lam)
    return {"y": y, "h": h, "z": z, "u": U, "u_bar": ub, "W_total": sol.W_total}


def inviscid_section(material: Material, ch: InviscidChannel, nz: int = 60, lam: float = None, n_levee: int = 120, n_channel: int = 50) -> dict:
    """Cross-section of an inviscid channel: plug velocity with contact discontinuities (fig. 3.7)."""
    lev = minimal_levee(material, ch.H, n=n_levee)
    yc = np.linspace(-ch.W / 2, ch.W / 2, n_channel)
    y = np.concatenate([-ch.W / 2 - lev.s[::-1], yc, ch.W / 2 + lev.s])
    h = np.concatenate([lev.h[::-1], np.full(yc.size, ch.H), lev.h])
    ub = np.concatenate([np.zeros(lev.s.size), np.full(yc.size, ch.u), np.zeros(lev.s.size)])
    z = np.linspace(0.0, ch.H, nz)
    U = reconstruct_velocity(ub[None, :], h[None, :], z[:, None], lam)
    return {"y": y, "h": h, "z": z, "u": U, "u_bar": ub, "W_total": ch.W_total}


# ---------------------------------------------------------------------------
def warm() -> None:
    """Compile (or load from the numba cache) every kernel of this module."""
    from .materials import SAND_TAKAGI2011

    steady_channel(SAND_TAKAGI2011, 0.003, n=4)
    steady_channel(SAND_TAKAGI2011, 0.05, n=4)
    dynamic_branch(SAND_TAKAGI2011, 0.02, n=3)
    flux_from_thickness(SAND_TAKAGI2011, 0.008)
    phase_orbit(SAND_TAKAGI2011, 0.008, n=4)


# ---------------------------------------------------------------------------
# benchmark
def _bench(quick: bool) -> dict:
    from .bench import timeit
    from .materials import SAND_TAKAGI2011

    steady_channel(SAND_TAKAGI2011, 0.05)  # compile
    dynamic_branch(SAND_TAKAGI2011, 0.2, n=5)
    rep = 3 if quick else 10
    t1 = timeit(lambda: steady_channel(SAND_TAKAGI2011, 0.05), repeat=rep)
    t2 = timeit(lambda: dynamic_branch(SAND_TAKAGI2011, 0.2, n=200), repeat=rep)
    t3 = timeit(lambda: [steady_channel(SAND_TAKAGI2011, q, n=2) for q in np.linspace(0.01, 0.2, 200)], repeat=1 if quick else 3)
    from .figures import ch03  # noqa: F401  (fig 3.10 curve data)

    t4 = timeit(lambda: ch03.fig3_10_data({}), repeat=rep)
    return {
        "channel.steady_channel_s": t1,
        "channel.dynamic_branch_200_s": t2,
        "channel.H_of_QM_200_inversions_s": t3,
        "channel.fig3_10_curve_s": t4,
    }


try:
    from .bench import register_bench

    register_bench("channel")(_bench)
except ImportError:  # pragma: no cover
    pass
