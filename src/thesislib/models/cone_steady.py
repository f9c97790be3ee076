r"""Steady axisymmetric flow down the cone (ch. 4 eqs 3.3-3.4 with d/dt = 0) and the onset radius.

The thesis's conclusions (ch. 4 section 5) ask for "steady axisymmetric solutions ... to reveal the
origin of the offset in the r_crit(Q) curve"; this module computes them with the friction law and
the gate state (4.3) of :mod:`thesislib.models.cone`.

Equations.  Steady mass conservation (4.1) with the gate flux (4.2) gives r h u = q = Q/(2 pi cos zeta)
everywhere, so h = q/(r u).  Steady momentum (3.4), with gc = g cos(zeta), tau = r nu h^{3/2} u_r:

    q u_r + r gc h h_r = r g h (sin zeta - mu cos zeta) + tau_r - nu h^{3/2} u / r,

and h_r = -h/r - h u_r/u.  Inviscid (nu = 0) this is the first-order ODE

    u_r = [g sin zeta - gc mu + gc h/r] u / (u^2 - gc h) = u N / (u^2 (1 - Fr^{-2})),   (S1)

singular at Fr = 1.  Viscous it is the second-order system u_r = tau/(r nu h^{3/2}),

    tau_r = u_r (q - r gc h^2/u) - gc h^2 - r g h (sin zeta - mu cos zeta) + nu h^{3/2} u / r.  (S2)

Which solution.  At the gate Fr = 1 and mu_D(h_gate, 1) > tan zeta, so N < 0: a steady flow cannot
stay supercritical (S1 has no regular solution leaving Fr = 1 downstream); the thesis observes that
h, u and Fr "rapidly adjust to the steady solution of (3.3)-(3.4)" whatever the gate values (section
4.1).  That solution is subcritical.  Subcritical steady flow is controlled from downstream: the
linearisation of (S1) about the local balance N = 0 grows downstream (dN/du < 0 and 1 - Fr^{-2} < 0:
d(du)/dr = +|dN/du| du / (u (Fr^{-2} - 1)) > 0), on a relaxation length short compared with r, so
that integrating *upstream* every solution collapses onto one curve, the slow manifold (the steady
analogue of the flow rule; with inertia, pressure gradient and the hoop term h/r it is not exactly
N = 0).  It is computed by integrating (S1) from r_end,
beyond the onset, towards the gate, starting on the local balance N = 0; the start's error decays
like exp(-(r_end - r)/ell) and the result is checked to be independent of r_end (:func:`inviscid`
reports the change with a second r_end).  Friction is the dynamic law mu_D (3.7) throughout: the
steady solution is sought while Fr >= beta*, and the onset radius r_star is where Fr first falls to
beta* (the intermediate, velocity-weakening branch 3.8 takes over there; beyond r_star the
continuation of mu_D only serves as the start of the upstream integration).

Viscous.  (S2) as a boundary-value problem on [R_gate, r_end] (``scipy.integrate.solve_bvp``): the gate
velocity u(R_gate) = u_gate of (4.3) (the time-dependent model's ghost-cell gate state) and, at r_end,
u = the inviscid manifold's velocity; the viscous stress turns the inviscid adjustment at the gate
into a boundary layer of width ~ nu h^{1/2}/u.

Analytic limit.  Without inertia, pressure gradient and hoop term, N = 0 reduces to mu_D(h, Fr) =
tan zeta: the steady uniform flow rule h = h_flow_rule(Fr) (:func:`thesislib.friction.h_flow_rule`),
so the onset lies where the local flow rule reaches Fr = beta*, at the thickness h* and
r_eq = q / (h* beta* sqrt(gc h*)) (:func:`flow_rule_onset`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_bvp, solve_ivp

from .. import friction as fr
from ..materials import GLASS_CONE, Material
from .cone import gate_state

R_GATE = 0.085  # ch. 4 section 4.1


@dataclass(frozen=True)
class SteadyProfile:
    """A steady axisymmetric solution: r, h, u, Fr on [R_gate, r_end] (increasing r) and the onset."""

    Q: float
    r: np.ndarray
    h: np.ndarray
    u: np.ndarray
    Fr: np.ndarray
    r_star: float  # first radius with Fr = beta* (nan if none on the interval)
    viscous: bool
    r_star_check: float = math.nan  # r_star with a different start/end radius (independence check)


def _consts(m: Material, Q: float):
    if not (math.isfinite(Q) and Q > 0):
        raise ValueError(f"volume flux Q must be > 0 m^3/s (valid range (0, inf)), got {Q!r}")
    fr.check_slope(m, what="the steady cone solution")
    cz = math.cos(m.zeta)
    return Q / (2.0 * math.pi * cz), m.g * cz, m.g * math.sin(m.zeta)


def _mu(m: Material, h, Fr):
    return fr.mu_dynamic(h, Fr, m)


def flow_rule_onset(Q: float, m: Material = GLASS_CONE) -> float:
    """Onset radius of the analytic limit: the local flow rule mu_D(h, Fr) = tan zeta reaches Fr = beta*,
    r_eq = q/(h* beta* sqrt(g cos zeta h*)), h* = h_flow_rule(beta*), q = Q/(2 pi cos zeta) [m]."""
    q, gc, _ = _consts(m, Q)
    hs = float(fr.h_flow_rule(m, m.beta_star))
    return q / (hs * m.beta_star * math.sqrt(gc * hs))


def local_balance_u(Q: float, r: float, m: Material = GLASS_CONE) -> float:
    """Velocity of the local balance N = 0 of (S1), mu_D(h, Fr) = tan zeta + h/r, h = q/(r u) [m/s]."""
    q, gc, gs = _consts(m, Q)
    tz = math.tan(m.zeta)

    def N(lnu):
        u = math.exp(lnu)
        h = q / (r * u)
        return tz + h / r - float(_mu(m, h, u / math.sqrt(gc * h)))

    # mu_D increases with u at fixed q, r (Fr up, h down): one root; bracket in ln u
    a, b = math.log(1e-6), math.log(10.0)
    fa, fb = N(a), N(b)
    if not (fa > 0 > fb):
        raise ValueError(f"no local friction balance at r = {r!r} m for Q = {Q!r} m^3/s")
    for _ in range(200):
        c = 0.5 * (a + b)
        fc = N(c)
        if fc > 0:
            a = c
        else:
            b = c
        if b - a < 1e-15:
            break
    return math.exp(0.5 * (a + b))


def _rhs_inviscid(m: Material, q, gc, gs):
    def f(r, y):
        u = y[0]
        h = q / (r * u)
        Fr2 = u * u / (gc * h)
        mu = float(_mu(m, h, math.sqrt(Fr2)))
        return [(gs - gc * mu + gc * h / r) / (u * (1.0 - 1.0 / Fr2))]

    return f


def _onset(r, Fr, beta_star) -> float:
    """First radius (from the gate) where Fr falls to beta*, linear interpolation; nan if none."""
    idx = np.flatnonzero(Fr <= beta_star)
    if idx.size == 0:
        return math.nan
    k = int(idx[0])
    if k == 0:
        return float(r[0])
    w = (Fr[k - 1] - beta_star) / (Fr[k - 1] - Fr[k])
    return float(r[k - 1] + w * (r[k] - r[k - 1]))


def _manifold(Q, m, R_gate, r_end, n):
    q, gc, gs = _consts(m, Q)
    u_end = local_balance_u(Q, r_end, m)
    r_eval = np.linspace(r_end, R_gate, n)

    def near_critical(r, y):  # stop if the upstream integration approaches Fr = 1 (singular point)
        u = y[0]
        h = q / (r * u)
        return u * u / (gc * h) - 0.99

    near_critical.terminal = True
    sol = solve_ivp(_rhs_inviscid(m, q, gc, gs), (r_end, R_gate), [u_end], method="LSODA", t_eval=r_eval,
                    rtol=1e-10, atol=1e-14, events=near_critical)
    if not sol.success:
        raise RuntimeError(f"steady inviscid integration failed for Q = {Q!r} m^3/s: {sol.message}")
    r = sol.t[::-1]
    u = sol.y[0][::-1]
    h = q / (r * u)
    return r, h, u, u / np.sqrt(gc * h)


def default_r_end(Q: float, m: Material = GLASS_CONE) -> float:
    """Start of the upstream integration: twice the flow-rule onset radius (beyond the onset)."""
    return 2.0 * flow_rule_onset(Q, m)


def inviscid(Q: float, m: Material = GLASS_CONE, R_gate: float = R_GATE, r_end: float | None = None,
             n: int = 4001) -> SteadyProfile:
    """The inviscid steady solution (S1): the slow manifold integrated upstream from ``r_end``
    (default :func:`default_r_end`) to the gate; ``r_star_check`` repeats it from 1.5 r_end."""
    r_end = default_r_end(Q, m) if r_end is None else float(r_end)
    if not (r_end > R_gate):
        raise ValueError(f"r_end must exceed R_gate = {R_gate!r} m, got {r_end!r}")
    r, h, u, F = _manifold(Q, m, R_gate, r_end, n)
    r2, _, _, F2 = _manifold(Q, m, R_gate, 1.5 * r_end, n)
    return SteadyProfile(Q=Q, r=r, h=h, u=u, Fr=F, r_star=_onset(r, F, m.beta_star), viscous=False,
                         r_star_check=_onset(r2, F2, m.beta_star))


def viscous(Q: float, m: Material = GLASS_CONE, R_gate: float = R_GATE, r_end: float | None = None,
            Fr_gate: float = 1.0, n: int = 2001, tol: float = 1e-8) -> SteadyProfile:
    """The viscous steady solution (S2) with u(R_gate) = u_gate of (4.3) and u(r_end) on the inviscid
    manifold (``r_end`` default :func:`default_r_end`); ``r_star_check`` with r_end 1.25 times larger."""
    r_end = default_r_end(Q, m) if r_end is None else float(r_end)
    prof = _viscous(Q, m, R_gate, r_end, Fr_gate, n, tol)
    chk = _viscous(Q, m, R_gate, 1.25 * r_end, Fr_gate, n, tol)
    return SteadyProfile(Q=Q, r=prof[0], h=prof[1], u=prof[2], Fr=prof[3], viscous=True,
                         r_star=_onset(prof[0], prof[3], m.beta_star), r_star_check=_onset(chk[0], chk[3], m.beta_star))


def _viscous(Q, m, R_gate, r_end, Fr_gate, n, tol):
    q, gc, gs = _consts(m, Q)
    nu = float(fr.nu(m))
    _h_g, u_g = gate_state(Q, R_gate, m.zeta, m.g, Fr_gate)
    ri, hi, ui, _ = _manifold(Q, m, R_gate, r_end, n)
    u_end = float(ui[-1])

    def rhs(r, y):
        u, tau = y
        u = np.maximum(u, 1e-12)
        h = q / (r * u)
        h15 = h * np.sqrt(h)
        ur = tau / (r * nu * h15)
        mu = _mu(m, h, u / np.sqrt(gc * h))
        taur = ur * (q - r * gc * h * h / u) - gc * h * h - r * h * (gs - gc * mu) + nu * h15 * u / r
        return np.vstack([ur, taur])

    def bc(ya, yb):
        return np.array([ya[0] - u_g, yb[0] - u_end])

    # initial guess: the inviscid manifold, with the gate value blended in over the first 2 mm
    r0 = np.concatenate([R_gate + np.geomspace(1e-6, 2e-3, 200) - 1e-6, ri[ri > R_gate + 2e-3]])
    u0 = np.interp(r0, ri, ui)
    wgt = np.exp(-(r0 - R_gate) / 5e-4)
    u0 = wgt * u_g + (1 - wgt) * u0
    h0 = q / (r0 * u0)
    tau0 = r0 * nu * h0 * np.sqrt(h0) * np.gradient(u0, r0)
    sol = solve_bvp(rhs, bc, r0, np.vstack([u0, tau0]), tol=tol, max_nodes=200000)
    if not sol.success:
        raise RuntimeError(f"steady viscous BVP failed for Q = {Q!r} m^3/s: {sol.message}")
    r = np.unique(np.concatenate([sol.x, np.linspace(R_gate, r_end, n)]))
    u = sol.sol(r)[0]
    h = q / (r * u)
    return r, h, u, u / np.sqrt(gc * h)
