r"""Travelling-wave solutions for the depth-averaged small-particle concentration (ch. 5, section 5).

The large-particle transport equation (3.7) with the quadratic flux
G(phi) = A phi (1 - phi) (3.8) becomes, in the frame of a bulk wave,

    d/dxi (h phi (u - u_w)) - d/dxi (h u G(phi)) = 0                   (5.1)
    Q1 phi + h u G(phi) = Q2                                           (5.2)

with Q2 >= 0 the upstream small-particle flux relative to the wave.  (5.2) is
a quadratic in phi with roots (P = A h u)

    phi(1,2) = ((P + Q1) -/+ sqrt(D)) / (2 P),  D = (P + Q1)^2 - 4 P Q2      (5.3)-(5.5)

(phi(1) is evaluated as 2 Q2/((P + Q1) + sqrt D), which is exact and well
behaved as A -> 0).  The bifurcation P = Q1 happens at

    h_b = h* (1 + A)/(A (1 + Fr*))                                      (5.14)

where the free-surface velocity u(1 + A) equals u_w (5.15).  The
characteristic speeds (5.17) of the two roots are u_w -/+ sqrt(D)/h (5.18),
(5.19), so an internal shock needs phi(2) behind it and phi(1) ahead of it
(causality).  Three regimes follow from where h_b lies:

1. h < h_b on the whole wave: 'continuous' solutions phi(1), 0 <= Q2 <= Q1;
2. h+ < h_b < h-: continuous phi(1) (Q2 <= Q1) and 'full internal shock'
   solutions (5.20), Q2 = Q1, phi = 1 behind a shock at xi_s >= xi_b and
   phi = Q1/(A h u) ahead of it;
3. h > h_b on the whole wave: continuous phi(1) up to Q2* (5.21), the
   'partial internal shock' solutions (5.22) at Q2 = Q2* =
   (A h+ u+/4)(1 + Q1/(A h+ u+))^2, phi(2) behind and phi(1) ahead, and,
   for even larger fluxes, continuous solutions on the second root.

The solution that forms from an inflow (h0, phi0) has the inflow's mean
small-particle flux q0S = q0 (phi0 - G(phi0)) (section 5.4); over a wave the
mean flux (5.23) is q^S = u_w <h phi> - Q2 (since h u (phi - G) = h u_w phi - Q2
by (5.2) and (4.3)).  q^S increases with Q2 on phi(1), decreases with Q2 on
phi(2) and increases with the shock position, so each match is one root.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from ..profiles import G_quadratic
from .bulk import CriticalState, InviscidWave
from .checks import check_nonnegative, check_phi, check_shear, check_thickness

CONTINUOUS = "continuous"
FULL_SHOCK = "full internal shock"
PARTIAL_SHOCK = "partial internal shock"
CONTINUOUS_ROOT2 = "continuous (second root)"
KINDS = (CONTINUOUS, FULL_SHOCK, PARTIAL_SHOCK, CONTINUOUS_ROOT2)




def _P(wave: InviscidWave, A: float, h):
    return A * np.asarray(h, dtype=float) * wave.velocity(h)


def concentration_roots(wave: InviscidWave, A: float, Q2: float, h):
    """(phi(1), phi(2)) at thicknesses h of the wave, (5.3)-(5.4); NaN where D < 0 (no real root).

    A in [0, 1], Q2 finite and >= 0 [m^2/s], h finite and > 0 [m].  For Q2 <= Q1 and h on the
    wave (u > 0), D >= (P - Q1)^2 >= 0 and both roots are real."""
    A = check_shear(A)
    Q2 = check_nonnegative(Q2, "Q2 (small-particle flux relative to the wave, 5.2)", "m^2/s")
    return _roots(wave, A, Q2, check_thickness(h, "h"))


def _roots(wave: InviscidWave, A: float, Q2: float, h):
    """:func:`concentration_roots` without the input checks (for the quadrature loops, whose inputs are valid)."""
    P = _P(wave, A, h)
    Q1 = wave.Q1
    D = (P + Q1) ** 2 - 4.0 * P * Q2
    # D vanishes exactly at h+ for Q2 = Q2* (5.21): clip its round-off
    D = np.where((D < 0) & (D > -1e-12 * (P + Q1) ** 2), 0.0, D)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):  # phi(2) -> inf as A h u -> 0
        sD = np.sqrt(D)
        phi1 = 2.0 * Q2 / ((P + Q1) + sD)
        phi2 = ((P + Q1) + sD) / (2.0 * P)
    return phi1, phi2


def discriminant(wave: InviscidWave, A: float, Q2: float, h):
    """D(h) (5.5); A in [0, 1], Q2 finite and >= 0 [m^2/s], h finite and > 0 [m]."""
    Q2 = check_nonnegative(Q2, "Q2 (small-particle flux relative to the wave, 5.2)", "m^2/s")
    P = _P(wave, check_shear(A), check_thickness(h, "h"))
    return (P + wave.Q1) ** 2 - 4.0 * P * Q2


def bifurcation_thickness(state: CriticalState | InviscidWave, A: float) -> float:
    """h_b = h* (1 + A)/(A (1 + Fr*)) (5.14); infinite for A = 0 [m]."""
    A = check_shear(A)
    cs = state.state if isinstance(state, InviscidWave) else state
    if A == 0.0:
        return math.inf
    return cs.h_star * (1.0 + A) / (A * (1.0 + cs.Fr_star))


def shear_at_bifurcation(state: CriticalState | InviscidWave, h: float) -> float:
    """The A for which h_b = h (inverse of 5.14): A = h*/(h (1 + Fr*) - h*).

    A lies in (0, 1] (3.5) only for h >= 2 h*/(1 + Fr*), the bifurcation thickness of A = 1."""
    cs = state.state if isinstance(state, InviscidWave) else state
    h = float(h)
    h1 = 2.0 * cs.h_star / (1.0 + cs.Fr_star)
    if not (math.isfinite(h) and h >= h1):
        raise ValueError(
            f"thickness h must lie in [2 h*/(1 + Fr*), inf) = [{h1 * 1e3:.6g} mm, inf) (finite) for the shear at "
            f"bifurcation to lie in (0, 1], got {h!r} m"
        )
    return cs.h_star / (h * (1.0 + cs.Fr_star) - cs.h_star)


def regime(wave: InviscidWave, A: float) -> int:
    """1 (h < h_b everywhere), 2 (h_b inside (h+, h-)) or 3 (h > h_b everywhere)."""
    hb = bifurcation_thickness(wave, A)
    if hb >= wave.h_minus:
        return 1
    if hb <= wave.h_plus:
        return 3
    return 2


def Q2_star(wave: InviscidWave, A: float) -> float:
    """Q2* = (A h+ u+/4)(1 + Q1/(A h+ u+))^2 (5.21): D(h+) = 0."""
    A = check_shear(A)
    P = float(_P(wave, A, wave.h_plus))
    if P == 0.0:
        return math.inf
    try:
        return 0.25 * P * (1.0 + wave.Q1 / P) ** 2
    except OverflowError:  # A so small that Q2* ~ Q1^2/(4 A h+ u+) exceeds the float range: its limit A -> 0
        return math.inf


def inflow_small_flux(q0: float, phi0: float, A: float) -> float:
    """q0S = h0 u0 phi0 - h0 u0 G(phi0) (section 5.4) [m^2/s]; q0 finite and >= 0 [m^2/s]."""
    q0 = check_nonnegative(q0, "q0 (inflow flux)", "m^2/s")
    phi0 = check_phi(phi0)
    A = check_shear(A)
    return q0 * (phi0 - A * phi0 * (1.0 - phi0))


@dataclass(frozen=True)
class ConcentrationSolution:
    """A travelling-wave concentration profile on a bulk wave.

    ``kind`` is one of :data:`KINDS`; ``Q2`` its constant (5.2); shock
    solutions have the shock at thickness ``h_shock`` (xi = ``xi_shock``)
    with branch ``behind`` for xi <= xi_s and ``ahead`` for xi > xi_s
    (branches: 'one' = 1, 'root1' = phi(1), 'root2' = phi(2))."""

    wave: InviscidWave = field(repr=False)
    A: float
    kind: str
    Q2: float
    behind: str
    ahead: str
    h_shock: float

    def _branch(self, name, h):
        h = np.asarray(h, dtype=float)
        if name == "one":
            return np.ones_like(h)
        p1, p2 = _roots(self.wave, self.A, self.Q2, h)
        if name == "root1":
            # at Q2 = Q1 (full shock) phi(1) = min(1, Q1/(A h u)) exactly (5.12)
            return p1
        return p2

    def phi_of_h(self, h):
        """Concentration at the point of the wave with thickness h."""
        h = np.asarray(h, dtype=float)
        return np.where(h <= self.h_shock, self._branch(self.behind, h), self._branch(self.ahead, h))

    @property
    def xi_shock(self) -> float:
        w = self.wave
        if self.h_shock >= w.h_minus:
            return w.wavelength
        if self.h_shock <= w.h_plus:
            return 0.0
        return float(w.xi_of_h(self.h_shock))

    @property
    def phi(self) -> np.ndarray:
        """phi at the profile points wave.h."""
        return self.phi_of_h(self.wave.h)

    @property
    def eta(self) -> np.ndarray:
        """Interface height eta = h phi (3.6) at the profile points [m]."""
        return self.wave.h * self.phi

    def local_Q2(self, h=None):
        """Q1 phi + h u G(phi) (5.2) at thicknesses h (default: the profile points)."""
        h = self.wave.h if h is None else np.asarray(h, dtype=float)
        phi = self.phi_of_h(h)
        return self.wave.Q1 * phi + h * self.wave.velocity(h) * G_quadratic(phi, self.A)

    @property
    def mean_small_flux(self) -> float:
        """q^S over one wavelength (5.23) [m^2/s]."""
        return small_flux(self.wave, self.A, self.Q2, self.behind, self.ahead, self.h_shock)


def _int_h_phi(wave, A, Q2, branch, h_lo, h_hi):
    nodes, w = wave.quadrature(h_lo, h_hi)
    if nodes.size == 0:
        return 0.0
    if branch == "one":
        return float(np.dot(w, nodes))
    p1, p2 = _roots(wave, A, Q2, nodes)
    return float(np.dot(w, nodes * (p1 if branch == "root1" else p2)))


def small_flux(wave, A, Q2, behind, ahead, h_shock) -> float:
    """q^S = u_w <h phi> - Q2 of a (possibly shocked) solution (5.23)."""
    hs = min(max(h_shock, wave.h_plus), wave.h_minus)
    i_hphi = _int_h_phi(wave, A, Q2, behind, None, hs) if hs > wave.h_plus else 0.0
    i_hphi += _int_h_phi(wave, A, Q2, ahead, hs, None) if hs < wave.h_minus else 0.0
    return wave.speed * i_hphi / wave.wavelength - Q2


def continuous_solution(wave: InviscidWave, A: float, Q2: float) -> ConcentrationSolution:
    """Continuous solution on the first root phi(1) with constant Q2 (cases 1-3)."""
    A = check_shear(A)
    Q2 = float(Q2)
    qmax = Q2_star(wave, A) if regime(wave, A) == 3 else wave.Q1
    if not (0.0 <= Q2 <= qmax * (1 + 1e-14)):
        raise ValueError(f"Q2 = {Q2:.6g} m^2/s must lie in [0, {qmax:.6g}] for a continuous phi(1) solution")
    return ConcentrationSolution(wave, A, CONTINUOUS, min(Q2, qmax), "root1", "root1", math.inf)


def root2_solution(wave: InviscidWave, A: float, Q2: float) -> ConcentrationSolution:
    """Continuous solution on the second root phi(2) (case 3 only), Q2 in [Q1, Q2*]."""
    A = check_shear(A)
    if regime(wave, A) != 3:
        raise ValueError("second-root solutions exist only in case 3 (h > h_b on the whole wave)")
    qs = Q2_star(wave, A)
    if not (wave.Q1 <= Q2 <= qs * (1 + 1e-14)):
        raise ValueError(f"Q2 = {Q2:.6g} must lie in [Q1, Q2*] = [{wave.Q1:.6g}, {qs:.6g}] m^2/s")
    return ConcentrationSolution(wave, A, CONTINUOUS_ROOT2, min(float(Q2), qs), "root2", "root2", math.inf)


def full_shock_solution(wave: InviscidWave, A: float, h_shock: float) -> ConcentrationSolution:
    """Full internal shock (5.20) at thickness h_shock in [h_b, h-] (case 2): phi = 1 behind, Q1/(A h u) ahead."""
    A = check_shear(A)
    if regime(wave, A) != 2:
        raise ValueError("full internal shock solutions exist only in case 2 (h+ < h_b < h-)")
    hb = bifurcation_thickness(wave, A)
    if not (hb <= h_shock <= wave.h_minus):
        raise ValueError(f"h_shock = {h_shock:.6g} m must lie in [h_b, h-] = [{hb:.6g}, {wave.h_minus:.6g}] m")
    return ConcentrationSolution(wave, A, FULL_SHOCK, wave.Q1, "one", "root1", float(h_shock))


def partial_shock_solution(wave: InviscidWave, A: float, h_shock: float) -> ConcentrationSolution:
    """Partial internal shock (5.22) at thickness h_shock in [h+, h-] (case 3): phi(2) behind, phi(1) ahead,
    Q2 = Q2*."""
    A = check_shear(A)
    if regime(wave, A) != 3:
        raise ValueError("partial internal shock solutions exist only in case 3 (h > h_b on the whole wave)")
    if not (wave.h_plus <= h_shock <= wave.h_minus):
        raise ValueError(f"h_shock = {h_shock:.6g} m must lie in [h+, h-] = [{wave.h_plus:.6g}, {wave.h_minus:.6g}] m")
    return ConcentrationSolution(wave, A, PARTIAL_SHOCK, Q2_star(wave, A), "root2", "root1", float(h_shock))


def flux_thresholds(wave: InviscidWave, A: float) -> dict:
    """Mean small-particle fluxes at the borders between solution classes for this wave and A."""
    A = check_shear(A)
    r = regime(wave, A)
    out = {"regime": r, "q": wave.mean_flux}
    if r == 1:
        out["continuous_max"] = wave.mean_flux  # Q2 = Q1: phi = 1 everywhere
    elif r == 2:
        out["continuous_max"] = small_flux(wave, A, wave.Q1, "root1", "root1", math.inf)
        out["full_shock_max"] = wave.mean_flux
    else:
        qs = Q2_star(wave, A)
        out["continuous_max"] = small_flux(wave, A, qs, "root1", "root1", math.inf)
        out["partial_shock_max"] = small_flux(wave, A, qs, "root2", "root2", math.inf)
        out["root2_max"] = wave.mean_flux
    return out


def solution_class(wave: InviscidWave, A: float, phi0: float, q0: float | None = None) -> str:
    """Kind of the solution with the inflow small-particle flux (without constructing it)."""
    q0 = wave.mean_flux if q0 is None else check_nonnegative(q0, "q0 (inflow flux)", "m^2/s")
    qS = inflow_small_flux(q0, phi0, A)
    th = flux_thresholds(wave, A)
    if qS <= th["continuous_max"]:
        return CONTINUOUS
    if th["regime"] == 2:
        return FULL_SHOCK
    if qS <= th["partial_shock_max"]:
        return PARTIAL_SHOCK
    return CONTINUOUS_ROOT2


def flux_matched_solution(wave: InviscidWave, A: float, phi0: float, q0: float | None = None) -> ConcentrationSolution:
    """The solution whose mean small-particle flux (5.23) equals the inflow's, q0 (phi0 - G(phi0)).

    ``q0`` defaults to the wave's mean flux (equal to the inflow flux for a
    member of :func:`thesislib.rollwaves.same_flux_family`)."""
    A = check_shear(A)
    phi0 = check_phi(phi0)
    q0 = wave.mean_flux if q0 is None else check_nonnegative(q0, "q0 (inflow flux)", "m^2/s")
    qS = inflow_small_flux(q0, phi0, A)
    if not (0.0 <= qS <= wave.mean_flux * (1 + 1e-12)):
        raise ValueError(
            f"inflow small-particle flux {qS:.6g} m^2/s exceeds the wave's mean flux {wave.mean_flux:.6g} m^2/s"
        )
    kind = solution_class(wave, A, phi0, q0)
    r = regime(wave, A)
    tol = dict(xtol=1e-16, rtol=1e-13)
    if kind == CONTINUOUS:
        qtop = wave.Q1 if r != 3 else Q2_star(wave, A)
        f = lambda Q2: small_flux(wave, A, Q2, "root1", "root1", math.inf) - qS  # noqa: E731
        if f(qtop) <= 0:
            return continuous_solution(wave, A, qtop)
        return continuous_solution(wave, A, brentq(f, 0.0, qtop, **tol) if qS > 0 else 0.0)
    if kind == FULL_SHOCK:
        hb = bifurcation_thickness(wave, A)
        f = lambda hs: small_flux(wave, A, wave.Q1, "one", "root1", hs) - qS  # noqa: E731
        if f(wave.h_minus) <= 0:
            return full_shock_solution(wave, A, wave.h_minus)
        return full_shock_solution(wave, A, brentq(f, hb, wave.h_minus, **tol))
    qs = Q2_star(wave, A)
    if kind == PARTIAL_SHOCK:
        f = lambda hs: small_flux(wave, A, qs, "root2", "root1", hs) - qS  # noqa: E731
        if f(wave.h_minus) <= 0:
            return partial_shock_solution(wave, A, wave.h_minus)
        return partial_shock_solution(wave, A, brentq(f, wave.h_plus, wave.h_minus, **tol))
    f = lambda Q2: small_flux(wave, A, Q2, "root2", "root2", math.inf) - qS  # noqa: E731
    if f(wave.Q1) <= 0:
        return root2_solution(wave, A, wave.Q1)
    return root2_solution(wave, A, brentq(f, wave.Q1, qs, **tol))
