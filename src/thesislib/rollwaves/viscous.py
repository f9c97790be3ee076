r"""Viscous travelling roll waves as a boundary-value problem (chapter 5, appendix A).

With the viscous term of (3.10), nu h^(3/2) du/dx, the travelling-wave
equations (A 1)-(A 2) reduce, with h (u_w - u) = Q1 (A 3) and n = dh/dxi, to

    dh/dxi = n                                                              (A 6)
    dn/dxi = n^2/(2h) + g h^(3/2) cos(zeta)/(nu Q1)
             [ (1 - Q1^2/(g h^3 cos zeta)) n - tan zeta + mu_b(h) ]        (A 7)
    dm/dxi = (h u_w - Q1)/Lambda                                            (A 9)

where mu_b(h) is the dynamic law (3.12) at Fr = (u_w - Q1/h)/sqrt(g h cos zeta)
((A 5); evaluated by :func:`thesislib.friction.mu_dynamic_k`) and m (A 8) is
the running mean flux.  For a wavelength Lambda the boundary conditions

    h(0) = h(Lambda),  n(0) = n(Lambda) = 0,  m(0) = 0,  m(Lambda) = q0    (A 10)

fix the two unknowns u_w and Q1.  The first guess is a limit cycle of (A 6)-(A 7)
(Gray & Edwards 2014): with Q1 = h0 (u_w - u0) the uniform flow (h0, 0) is a
fixed point, which loses stability through a supercritical Hopf bifurcation at
the inviscid critical speed u_w = u0 + sqrt(g h0 cos zeta); for u_w slightly
below it a small stable limit cycle is reached by integrating forward in xi.
Its wavelength is then continued (geometrically) to the requested one,
each BVP (``scipy.integrate.solve_bvp``) starting from the previous solution.

The problem is solved in scaled variables s = xi/Lambda, H = h/h0, M = m/q0,
U = u_w/u0, Q = Q1/(h0 u0).  ``nu`` defaults to the coefficient (3.19)
(:func:`thesislib.friction.nu`); the PDE runs of section 6 use 1e-3 m^1.5/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba as nb
import numpy as np
from scipy.integrate import solve_bvp, solve_ivp

from ..friction import mu_dynamic_k
from ..friction import nu as nu_coefficient
from ..materials import Material
from .checks import check_count, check_positive
from .families import inflow_flux


@nb.njit(cache=True)
def _rhs_k(H, N, U, Q, lam, h0, u0, nu, gc, tanz, mu1, mu2, beta, L, dH, dN, dM):
    uw = U * u0
    Q1 = Q * h0 * u0
    q0 = h0 * u0
    for i in range(H.size):
        h = h0 * H[i]
        n = N[i]
        Fr = (uw - Q1 / h) / math.sqrt(gc * h)
        if Fr < 0.0:
            Fr = 0.0
        mu = mu_dynamic_k(h, Fr, mu1, mu2, beta, L, 0.0)
        dH[i] = lam * n / h0
        dN[i] = lam * (n * n / (2.0 * h) + gc * h**1.5 / (nu * Q1) * ((1.0 - Q1 * Q1 / (gc * h**3)) * n - tanz + mu))
        dM[i] = (h * uw - Q1) / q0


@dataclass(frozen=True)
class ViscousWave:
    """One period of a viscous travelling wave (trough at xi = 0 and xi = wavelength), SI."""

    material: Material = field(repr=False)
    h0: float
    nu: float
    wavelength: float
    speed: float
    Q1: float
    xi: np.ndarray = field(repr=False)
    h: np.ndarray = field(repr=False)
    n: np.ndarray = field(repr=False)
    m: np.ndarray = field(repr=False)
    mean_flux: float
    _sol: object = field(repr=False, default=None)

    @property
    def u(self) -> np.ndarray:
        return self.speed - self.Q1 / self.h

    @property
    def amplitude(self) -> float:
        return float(self.h.max() - self.h.min())


class _Problem:
    def __init__(self, material: Material, h0: float, nu: float):
        from ..friction import u_steady

        self.m = material
        self.h0 = float(h0)
        self.u0 = float(u_steady(material, h0))
        self.q0 = inflow_flux(material, h0)
        self.nu = float(nu)
        self.gc = material.g * math.cos(material.zeta)

    def rhs_xi(self, uw, Q1):
        m = self.m

        def f(x, y):
            h, n = y
            Fr = max((uw - Q1 / h) / math.sqrt(self.gc * h), 0.0)
            mu = mu_dynamic_k(h, Fr, m.mu1, m.mu2, m.beta, m.L, 0.0)
            fric = (1 - Q1**2 / (self.gc * h**3)) * n - m.tan_zeta + mu
            dn = n * n / (2 * h) + self.gc * h**1.5 / (self.nu * Q1) * fric
            return [n, dn]

        return f

    def fun(self, lam):
        """RHS in s for a fixed wavelength lam, or (lam = None) with lam = p[2] unknown."""
        m = self.m

        def f(s, y, p):
            H, N = np.ascontiguousarray(y[0]), np.ascontiguousarray(y[1])
            dH, dN, dM = np.empty_like(H), np.empty_like(H), np.empty_like(H)
            L_ = p[2] if lam is None else lam
            _rhs_k(H, N, p[0], p[1], L_, self.h0, self.u0, self.nu, self.gc, m.tan_zeta, m.mu1, m.mu2, m.beta, m.L,
                   dH, dN, dM)
            return np.vstack([dH, dN, dM])

        return f

    @staticmethod
    def bc(ya, yb, p):
        """(A 10) in scaled variables."""
        return np.array([ya[0] - yb[0], ya[1], yb[1], ya[2], yb[2] - 1.0])

    @staticmethod
    def bc_trough(Ht):
        """(A 10) plus a prescribed trough H(0) = Ht, the wavelength being the third unknown."""

        def bc(ya, yb, p):
            return np.array([ya[0] - yb[0], ya[1], yb[1], ya[2], yb[2] - 1.0, ya[0] - Ht])

        return bc


def limit_cycle_guess(material: Material, h0: float, nu: float | None = None, detuning: float = -1e-4,
                      n_periods: int = 120):
    """A limit cycle of (A 6)-(A 7) with Q1 = h0 (u_w - u0), u_w = (1 + detuning) (u0 + sqrt(g h0 cos zeta)).

    Returns (xi, h, n, u_w, Q1), one period from trough to trough."""
    nu = float(nu_coefficient(material)) if nu is None else float(nu)
    pb = _Problem(material, h0, nu)
    if not detuning < 0:
        raise ValueError(f"detuning must be < 0 (stable limit cycles lie just below the Hopf speed), got {detuning!r}")
    uw = (pb.u0 + math.sqrt(pb.gc * h0)) * (1.0 + detuning)
    Q1 = h0 * (uw - pb.u0)
    f = pb.rhs_xi(uw, Q1)
    # period of the linear oscillation: the fixed point's eigenvalues
    eps = 1e-7 * h0
    J = np.empty((2, 2))
    for k, d in enumerate(([eps, 0.0], [0.0, eps * 1e1])):
        fp = np.array(f(0, [h0 + d[0], d[1]]))
        fm = np.array(f(0, [h0 - d[0], -d[1]]))
        J[:, k] = (fp - fm) / (2 * (d[0] + d[1]))
    ev = np.linalg.eigvals(J)
    period = 2 * math.pi / abs(ev[0].imag) if abs(ev[0].imag) > 0 else 1.0
    sol = solve_ivp(f, (0, n_periods * period), [h0 * (1 + 0.02), 0.0], method="DOP853", rtol=1e-10, atol=1e-14,
                    max_step=period / 50, dense_output=True)
    h = sol.y[0]
    # last two troughs
    i = np.where((h[1:-1] < h[:-2]) & (h[1:-1] <= h[2:]))[0] + 1
    if i.size < 3 or not np.all(np.isfinite(h)):
        raise RuntimeError("no limit cycle found: adjust the detuning")
    a, b = sol.t[i[-2]], sol.t[i[-1]]
    xi = np.linspace(a, b, 200)
    y = sol.sol(xi)
    return xi - a, y[0], y[1], uw, Q1


def _solve(pb: _Problem, lam, s, Y, p, tol, max_nodes, bc=None):
    res = solve_bvp(pb.fun(lam), bc or pb.bc, s, Y, p=p, tol=tol, max_nodes=max_nodes)
    if not res.success:
        raise RuntimeError(f"viscous BVP failed (wavelength {lam if lam is not None else p[-1]:.4g} m): {res.message}")
    return res


def _to_wave(pb: _Problem, lam, res, npts=600) -> ViscousWave:
    s = np.union1d(np.linspace(0, 1, npts), res.x)  # the solver's mesh resolves the viscous shock
    Y = res.sol(s)
    uw, Q1 = res.p[0] * pb.u0, res.p[1] * pb.h0 * pb.u0
    return ViscousWave(pb.m, pb.h0, pb.nu, float(lam), float(uw), float(Q1), s * lam, Y[0] * pb.h0, Y[1], Y[2] * pb.q0,
                       float(Y[2, -1] * pb.q0), res)


def viscous_continuation(material: Material, h0: float, wavelength: float, nu: float | None = None, steps: int = 8,
                         detuning: float = -1e-4, tol: float = 1e-6, max_nodes: int = 100000,
                         switch_ratio: float = 2.0) -> list[ViscousWave]:
    """Viscous waves with the inflow flux q0 of h0, continued from a limit cycle to ``wavelength`` [m].

    1. limit cycle of (A 6)-(A 7) (:func:`limit_cycle_guess`), solved as the BVP (A 6)-(A 10)
       at its own wavelength, which gives it the flux q0;
    2. near the Hopf point the uniform flow (a solution for every wavelength)
       lies close to the small waves, so the branch is first followed by
       lowering the trough h(0) (the wavelength an unknown) until the wavelength
       reaches ``switch_ratio`` times that of the limit cycle;
    3. then continuation in the wavelength itself (``steps`` geometric steps),
       each BVP starting from the previous solution, as in the thesis.
    Returns the waves of every step of 3 (the last has the requested wavelength)."""
    wavelength = check_positive(wavelength, "wavelength", "m")
    nu = float(nu_coefficient(material)) if nu is None else check_positive(nu, "nu (viscosity coefficient)", "m^1.5/s")
    steps = check_count(steps, "steps (continuation steps)", 1)
    tol = check_positive(tol, "tol (BVP tolerance)", "")
    max_nodes = check_count(max_nodes, "max_nodes", 2)
    switch_ratio = check_positive(switch_ratio, "switch_ratio", "")
    detuning = float(detuning)
    if not (-1.0 < detuning < 0.0):
        raise ValueError(
            f"detuning must lie in (-1, 0) (stable limit cycles lie just below the Hopf speed), got {detuning!r}"
        )
    pb = _Problem(material, h0, nu)
    xi, h, n, uw, Q1 = limit_cycle_guess(material, h0, nu, detuning)
    lam = xi[-1]
    if not wavelength > switch_ratio * lam:
        raise ValueError(f"wavelength must exceed {switch_ratio * lam:.4g} m ({switch_ratio:g} x the limit cycle's)")
    s = xi / lam
    m = np.concatenate([[0.0], np.cumsum(np.diff(xi) * (0.5 * (h[1:] + h[:-1]) * uw - Q1))]) / lam
    Y = np.vstack([h / h0, n, m / pb.q0])
    p = np.array([uw / pb.u0, Q1 / (h0 * pb.u0)])
    res = _solve(pb, lam, s, Y, p, tol, max_nodes)
    # 2. trough continuation
    Ht = res.y[0, 0]
    dH = 1.0 - Ht
    tol_a = max(tol, 1e-4)  # the trough continuation only needs to stay on the branch
    res = _solve(pb, None, res.x, res.y, np.append(res.p, lam), tol_a, max_nodes, pb.bc_trough(Ht))
    for _ in range(200):
        if res.p[2] >= switch_ratio * lam:
            break
        dH *= 1.5
        try:
            new = _solve(pb, None, res.x, res.y, res.p, tol_a, max_nodes, pb.bc_trough(Ht - dH))
        except RuntimeError:
            dH /= 3.0
            continue
        if new.p[2] < res.p[2]:  # the wavelength must grow along the branch
            dH /= 3.0
            continue
        Ht -= dH
        res = new
    else:
        raise RuntimeError("trough continuation did not reach the switching wavelength")
    lam = res.p[2]
    res = _solve(pb, lam, res.x, res.y, res.p[:2], tol, max_nodes)
    out = []
    for lam_k in np.geomspace(lam, wavelength, int(steps) + 1)[1:]:
        res = _step(pb, lam, lam_k, res, tol, max_nodes)
        lam = lam_k
        out.append(_to_wave(pb, lam_k, res))
    return out


def _step(pb, lam_a, lam_b, res, tol, max_nodes, depth=0):
    """Continue from wavelength lam_a to lam_b, halving the (log) step when the solver fails."""
    try:
        return _solve(pb, lam_b, res.x, res.y, res.p, tol, max_nodes)
    except RuntimeError:
        if depth >= 6:
            raise
        mid = math.sqrt(lam_a * lam_b)
        res = _step(pb, lam_a, mid, res, tol, max_nodes, depth + 1)
        return _step(pb, mid, lam_b, res, tol, max_nodes, depth + 1)


def viscous_wave(material: Material, h0: float, wavelength: float, nu: float | None = None, steps: int = 8,
                 **kw) -> ViscousWave:
    """The viscous travelling wave of wavelength ``wavelength`` [m] with the flux of the inflow h0 [m]."""
    return viscous_continuation(material, h0, wavelength, nu, steps, **kw)[-1]
