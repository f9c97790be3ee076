"""Numba kernels of the steady leveed channel (section 3.3): the packed parameter vector,
the coefficients (3.14)-(3.15), (3.21), the matching condition (3.24), the existence range,
the log-gap quadrature of the width and flux (3.25), (3.8), and the Brent root finders."""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .. import friction as fr
from ..materials import Material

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


def _check_flux(QM, name: str = "mass flux QM") -> float:
    if isinstance(QM, (bool, np.bool_)) or not isinstance(QM, (int, float, np.integer, np.floating)):
        raise ValueError(f"{name} must be a number > 0 kg/s (valid range (0, inf) kg/s), got {QM!r}")
    q = float(QM)
    if not (math.isfinite(q) and q > 0):
        raise ValueError(f"{name} must be > 0 kg/s (valid range (0, inf) kg/s), got {QM!r}")
    return q


def _check_points(n, name: str = "n (the number of points)") -> int:
    """``n`` as an int; ValueError unless it is an integer >= 2."""
    if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"{name} must be an integer >= 2, got {n!r}")
    return int(n)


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
def _brent_start(xa, xb, fa, fb):
    """Brent's method, first step: (done, x) from the end points; NaN if not bracketed."""
    if fa * fb > 0.0:
        return True, np.nan
    if fa == 0.0:
        return True, xa
    if fb == 0.0:
        return True, xb
    return False, 0.0


@nb.njit(cache=True)
def _brent_step(S, xtol, rtol):
    """One iteration of Brent's method (as scipy's brentq) in reverse communication.

    ``S = (xpre, xcur, xblk, fpre, fcur, fblk, spre, scur)`` with fcur = f(xcur) (start:
    ``(xa, xb, 0, f(xa), f(xb), 0, 0, 0)``).  Returns ``(done, S)``: when done, the root is
    ``S[1]``; otherwise the caller evaluates f at the new ``S[1]`` and passes it in with
    :func:`_brent_feed`.  The one implementation of the iteration for every root finder of
    this module: the residual stays with the caller, so no kernel takes a function argument
    (which numba cannot cache, see :func:`_brent_Q`)."""
    xpre, xcur, xblk, fpre, fcur, fblk, spre, scur = S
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
        return True, (xpre, xcur, xblk, fpre, fcur, fblk, spre, scur)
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
    return False, (xpre, xcur, xblk, fpre, fcur, fblk, spre, scur)


@nb.njit(cache=True)
def _brent_feed(S, fx):
    """S with fcur = f(xcur) = fx (after :func:`_brent_step` moved xcur)."""
    return (S[0], S[1], S[2], S[3], fx, S[5], S[6], S[7])


@nb.njit(cache=True)
def _brent(mode, xa, xb, P, arg, xtol, rtol, maxiter):
    """Brent's method for _fun(mode, x, P, arg) = 0 on [xa, xb]; NaN if not bracketed."""
    fa = _fun(mode, xa, P, arg)
    fb = _fun(mode, xb, P, arg)
    done, x = _brent_start(xa, xb, fa, fb)
    if done:
        return x
    S = (xa, xb, 0.0, fa, fb, 0.0, 0.0, 0.0)
    for _ in range(maxiter):
        done, S = _brent_step(S, xtol, rtol)
        if done:
            return S[1]
        S = _brent_feed(S, _fun(mode, S[1], P, arg))
    return S[1]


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
    """Brent's method (:func:`_brent_step`) for the flux equation _Q_minus(ell) = 0.

    A driver of its own because _Q_minus itself calls _brent (through _solution and
    _H_of_ell), so it cannot be a mode of _fun without a recursion through _brent.  The
    iteration itself is shared (reverse communication).  Two other ways to have one copy
    were checked with NUMBA_DEBUG_CACHE=1 (numba 0.68.1) and cost the cache: (i) a Brent
    kernel taking the residual as a first-class njit argument compiles, but every caller that
    passes a dispatcher gets "Cannot cache compiled function ... as it uses dynamic globals",
    so _range, _H_of_ell and _ell_of_Q would be recompiled in every process; (ii) a factory
    ``make_brent(f)`` returning an njit closure caches, but the closures share one cache index
    (same qualified name and line) and overwrite each other's entry."""
    fa = _Q_minus(xa, P, arg)
    fb = _Q_minus(xb, P, arg)
    done, x = _brent_start(xa, xb, fa, fb)
    if done:
        return x
    S = (xa, xb, 0.0, fa, fb, 0.0, 0.0, 0.0)
    for _ in range(maxiter):
        done, S = _brent_step(S, xtol, rtol)
        if done:
            return S[1]
        S = _brent_feed(S, _Q_minus(S[1], P, arg))
    return S[1]


@nb.njit(cache=True)
def _ell_of_Q(q, PX, ell_lo):
    return _brent_Q(ell_lo, 0.0, PX, q, 1e-14, 1e-15, 300)
