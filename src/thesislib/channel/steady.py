"""The steady viscous leveed channel (sections 3.3-3.5): coefficients, existence range, Q_min,
H(Q_M), the channel solution, the dynamic and intermediate branches and the phase-plane orbits."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba as nb
import numpy as np

from .. import friction as fr
from ..materials import Material, rad
from .kernels import (
    _GL_W,
    _GL_X,
    _THETA_TAIL,
    I_HSTART,
    LOG_GAP_MIN,
    M_ELL,
    M_QINT,
    _acosh_us_over_gap,
    _brent,
    _check_flux,
    _check_material,
    _check_points,
    _coef,
    _ell_of_Q,
    _p2_dyn,
    _pack,
    _pint2,
    _Q_int,
    _Q_minus,
    _r_theta,
    _range,
    _solution,
    _theta_m,
    _w_of_theta,
)
from .levees import LeveeProfile, _levee_width, minimal_levee, reconstruct_velocity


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


def steady_channel(material: Material, QM: float, n: int = 401) -> ChannelSolution:
    """The unique steady leveed channel carrying mass flux ``QM`` [kg/s] (section 3.3).

    ``n`` sets the number of points of the returned profile (half channel:
    ~n/4 in the intermediate layer, ~3n/4 in the core).  Raises ValueError for
    QM <= 0, a slope where nu <= 0, no hysteresis (h* >= h_start) or kappa != 1.
    """
    _check_material(material, need_kappa_one=True)
    q = _check_flux(QM)
    n = _check_points(n)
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
    Q_max = _check_flux(Q_max, "Q_max")
    P, PX, Hmin, Hmax = _pack_ext(material)
    Qmin = _Q_int(Hmax, P)
    if Q_max <= Qmin:
        raise ValueError(f"Q_max = {Q_max:.6g} kg/s must exceed Q_min = {Qmin:.6g} kg/s (valid range (Q_min, inf))")
    m = _check_points(n)
    ell_end = float(_ell_of_Q(Q_max, PX, LOG_GAP_MIN))
    # a coarse ell grid, then interpolate ell(Q) on a uniform Q grid (Q(ell) is smooth and monotonic)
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
    n = _check_points(n)
    Q_low = Qmin * 1e-3 if Q_low is None else _check_flux(Q_low, "Q_low")
    if not Q_low < Qmin:
        raise ValueError(f"Q_low = {Q_low:.6g} kg/s must lie below Q_min, the top of the intermediate branch: "
                         f"valid range (0, {Qmin:.6g}) kg/s")
    H_low = _brent(M_QINT, Hmax, P[I_HSTART] * (1 - 1e-13), P, Q_low, 1e-18, 4e-16, 300)
    Hs = np.linspace(Hmax, H_low, n)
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


def velocity_section(sol: "ChannelSolution", nz: int = 60, lam: float = None, n_levee: int = 120) -> dict:
    """The whole cross-section (channel plus minimal levees) of a viscous solution (figs 3.12c, 3.13).

    Returns y [m] across the section, the thickness h(y) [m], z nodes [m] and
    u(y, z) [m/s] by (A 1)-(A 3) (NaN above the free surface, 0 in the levees);
    for an inviscid channel use :func:`inviscid_section`."""
    if not isinstance(sol, ChannelSolution):
        raise ValueError("sol must be a ChannelSolution from steady_channel(); "
                         "use inviscid_section() for InviscidChannel")
    mat = sol.material
    lev = minimal_levee(mat, sol.H, n=n_levee)
    yl = -sol.W / 2 - lev.s[::-1]
    y = np.concatenate([yl[:-1], sol.y, (sol.W / 2 + lev.s)[1:]])
    h = np.concatenate([lev.h[::-1][:-1], np.full(sol.y.size, sol.H), lev.h[1:]])
    ub = np.concatenate([np.zeros(lev.s.size - 1), sol.u, np.zeros(lev.s.size - 1)])
    z = np.linspace(0.0, sol.H, nz)
    U = reconstruct_velocity(ub[None, :], h[None, :], z[:, None], lam)
    return {"y": y, "h": h, "z": z, "u": U, "u_bar": ub, "W_total": sol.W_total}
