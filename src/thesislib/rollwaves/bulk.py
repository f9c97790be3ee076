r"""Inviscid travelling roll waves of the bulk flow (chapter 5, section 4.1).

In the frame ``xi = x - u_w t`` moving with the wave, mass (3.9) integrates to

    h (u_w - u) = Q1                                                   (4.3)

and momentum (3.10) with nu = 0 and chi = 1 becomes the autonomous ODE

    dh/dxi = g h^3 cos(zeta) (tan zeta - mu_b) / (g h^3 cos(zeta) - Q1^2)      (4.4)

with the dynamic friction law mu_b(h, Fr) of Pouliquen & Forterre (2002),
(3.12), evaluated by :func:`thesislib.friction.mu_dynamic_k`.  The denominator
vanishes at the critical thickness h* = (Q1^2/(g cos zeta))^(1/3) (4.10); a
smooth profile through it needs mu_b(h*, Fr*) = tan zeta (4.11), whence

    Fr* = beta h*/(L gamma)                        (4.12)
    u*  = Fr* sqrt(g h* cos zeta)                  (4.13)
    u_w = u* (1 + 1/Fr*)                           (4.14)
    Q1  = h*^(3/2) sqrt(g cos zeta) = h* u*/Fr*    (4.15)
    u(h) = u* (1 + 1/Fr* - h*/(Fr* h))             (4.16)

and, with s = h/h*, the ODE reads

    dh/dxi = (mu2 - tan zeta) h^3 f1(h) / ((h^3 - h*^3) f2(h))            (4.17)
    f1 = s^(5/2) - (1 + 1/Fr*) s + 1/Fr*                                   (4.18)
    f2 = gamma s^(5/2) + (1 + 1/Fr*) s - 1/Fr*                             (4.19)

whose value at h = h* follows from L'Hopital's rule,

    dh/dxi|h* = (mu2 - tan zeta)/(2 Fr* (gamma + 1)) (Fr* - 2/3)           (4.20)

positive only when h* > h*_min = 2 L gamma/(3 beta) (4.21).

Numerical construction
----------------------
With t = sqrt(s) both the numerator and the denominator of (4.17) contain the
factor (t - 1) exactly:

    f1 = (t - 1)(t^4 + t^3 + t^2 - a t - a),   s^3 - 1 = (t - 1)(t^5 + ... + 1),

a = 1/Fr*.  The library integrates the cancelled form, which equals (4.17)
everywhere, reduces to (4.20) at t = 1 without a special case, and has no
round-off loss near the critical point.  Its second factor
g1(t) = t^4 + t^3 + t^2 - a t - a is convex with g1(0) < 0, so it has exactly
one root in (0, 1) when Fr* > 2/3: t_min^2 h* = h_min, the second root of f1.
Because dh/dxi > 0 on (h_min, inf), the profile is the quadrature

    xi(h) = int_{h+}^{h} (dxi/dh) dh,   h+ <= h <= h-,

carried out with composite Gauss-Legendre rules in y = log(h - h_min) (so that
the logarithmic growth of the wavelength as h+ -> h_min is resolved).  Every
mean over a wavelength is then a quadrature in h: the mean flux (4.24) is
q = u_w <h> - Q1 because h u = h u_w - Q1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba as nb
import numpy as np

from ..friction import mu_dynamic_k
from ..materials import Material
from .checks import check_count, check_thickness

# Gauss-Legendre rule used in every sub-interval
GL_ORDER = 8
_GL_X, _GL_W = np.polynomial.legendre.leggauss(GL_ORDER)
DEFAULT_SUBINTERVALS = 48


# ---------------------------------------------------------------------------
# critical state (4.10)-(4.15)
def _check_material(m: Material) -> None:
    if not (m.zeta1 < m.zeta < m.zeta2):
        raise ValueError(
            f"slope zeta = {math.degrees(m.zeta):.4g} deg must lie in (zeta1, zeta2) = "
            f"({math.degrees(m.zeta1):.4g}, {math.degrees(m.zeta2):.4g}) deg for travelling roll waves"
        )
    if m.Gamma != 0.0:
        raise ValueError(
            f"the chapter 5 travelling waves use the Pouliquen & Forterre (2002) law with Gamma = 0; "
            f"material {m.name!r} has Gamma = {m.Gamma:g}"
        )


def h_star_min(material: Material) -> float:
    """Smallest critical thickness with roll waves, h*_min = 2 L gamma/(3 beta) (4.21) [m].

    It is the thickness of the steady uniform flow with Froude number 2/3.
    """
    _check_material(material)
    return 2.0 * material.L * material.gamma / (3.0 * material.beta)


def froude_star(material: Material, h_star) -> np.ndarray | float:
    """Critical Froude number Fr* = beta h*/(L gamma) (4.12); h* (scalar or array) finite and > 0 [m].

    It is also the Froude number of the steady uniform flow of thickness h* in the flow rule, so
    Fr0 = froude_star(material, h0) is the inflow's."""
    _check_material(material)
    return material.beta * check_thickness(h_star, "h*") / (material.L * material.gamma)


def check_h_star(material: Material, h_star: float) -> float:
    """Raise ValueError unless h* > h*_min (4.21) (roll waves exist)."""
    h_star = float(h_star)
    hmin = h_star_min(material)
    if not (np.isfinite(h_star) and h_star > hmin):
        fr = material.beta * h_star / (material.L * material.gamma)
        raise ValueError(
            f"critical thickness h* = {h_star * 1e3:.6g} mm is not above h*_min = 2 L gamma/(3 beta) = "
            f"{hmin * 1e3:.6g} mm for {material.name!r}: Fr* = {fr:.4g} <= 2/3, "
            f"the uniform flow is stable and there are no roll waves (valid range h* > {hmin * 1e3:.6g} mm)"
        )
    return h_star


@dataclass(frozen=True)
class CriticalState:
    """The constants of the waves with critical thickness h* (4.10)-(4.15), SI."""

    h_star: float
    Fr_star: float
    u_star: float
    speed: float  # u_w (4.14)
    Q1: float  # (4.15)
    h_min: float  # second root of f1 (thinnest trough)
    h_max: float  # peak reached from h_min through the jump (4.9)
    h_zero: float  # u = 0 there (4.22)
    slope_critical: float  # (4.20)
    gamma: float
    mu2_minus_tan: float


@nb.njit(cache=True)
def _g1(t, a):
    return t * t * (t * t + t + 1.0) - a * (t + 1.0)


@nb.njit(cache=True)
def _t_min_k(a):
    """Root of g1(t) = t^4 + t^3 + t^2 - a(t + 1) in (0, 1), by safeguarded Newton."""
    lo, hi = 0.0, 1.0
    t = 0.5
    for _ in range(200):
        f = _g1(t, a)
        if f > 0.0:
            hi = t
        else:
            lo = t
        df = 4.0 * t**3 + 3.0 * t * t + 2.0 * t - a
        tn = t - f / df if df != 0.0 else 0.5 * (lo + hi)
        if not (lo < tn < hi):
            tn = 0.5 * (lo + hi)
        if abs(tn - t) <= 1e-16 * max(1.0, abs(t)):
            t = tn
            break
        t = tn
    return t


def jump_peak(h_plus, h_star):
    """Peak (backward) thickness h- from the trough h+ through the shock (4.9), with Q1^2/(g cos zeta) = h*^3.

    h+ (scalar or array) and h* must be finite and > 0 [m]."""
    check_thickness(h_plus, "h+")
    check_thickness(h_star, "h*")
    return _jump_peak(h_plus, h_star)


def _jump_peak(h_plus, h_star):
    """(4.9) without the input checks (for the quadrature and root-finding loops, whose inputs are valid)."""
    hp = np.asarray(h_plus, dtype=float)
    return 0.5 * (-hp + np.sqrt(hp * hp + 8.0 * h_star**3 / hp))


def jump_trough(h_minus, h_star):
    """Trough (forward) thickness h+ from the peak h- through the shock (4.8); h-, h* finite and > 0 [m]."""
    hm = check_thickness(h_minus, "h-")
    check_thickness(h_star, "h*")  # validate only: h_star**3 keeps its type (float or array)
    return 0.5 * (-hm + np.sqrt(hm * hm + 8.0 * h_star**3 / hm))


def critical_state(material: Material, h_star: float) -> CriticalState:
    """Constants of the roll waves with critical thickness ``h_star`` [m] (must exceed h*_min)."""
    _check_material(material)
    h_star = check_h_star(material, h_star)
    m = material
    gam = m.gamma
    Fr = float(froude_star(m, h_star))
    c = math.sqrt(m.g * h_star * math.cos(m.zeta))
    u_star = Fr * c
    a = 1.0 / Fr
    t = _t_min_k(a)
    hmin = h_star * t * t
    d = m.mu2 - m.tan_zeta
    return CriticalState(
        h_star=h_star,
        Fr_star=Fr,
        u_star=u_star,
        speed=u_star + c,
        Q1=h_star * c,
        h_min=hmin,
        h_max=float(_jump_peak(hmin, h_star)),
        h_zero=h_star / (1.0 + Fr),
        slope_critical=d / (2.0 * Fr * (gam + 1.0)) * (Fr - 2.0 / 3.0),
        gamma=gam,
        mu2_minus_tan=d,
    )


def h_min(material: Material, h_star: float) -> float:
    """Thinnest possible trough h_min(h*): the root of f1 (4.18) below h* [m]."""
    return critical_state(material, h_star).h_min


def h_max(material: Material, h_star: float) -> float:
    """Peak thickness of the wave whose trough is h_min (jump condition 4.9) [m]."""
    return critical_state(material, h_star).h_max


def velocity(material: Material, h_star: float, h):
    """Depth-averaged velocity u(h) = u* (1 + 1/Fr* - h*/(Fr* h)) along a wave (4.16) [m/s]; h finite, > 0 [m]."""
    cs = critical_state(material, h_star)
    h = check_thickness(h, "h")
    return cs.u_star * (1.0 + 1.0 / cs.Fr_star - h_star / (cs.Fr_star * h))


def critical_slope(material: Material, h_star: float) -> float:
    """dh/dxi at the critical point from L'Hopital's rule (4.20)."""
    return critical_state(material, h_star).slope_critical


def dh_dxi_thesis(material: Material, h_star: float, h):
    """The ODE (4.17)-(4.19) as written in the thesis; at h = h* exactly, (4.20); h finite, > 0 [m]."""
    cs = critical_state(material, h_star)
    h = check_thickness(h, "h")
    s = h / h_star
    a = 1.0 / cs.Fr_star
    f1 = s**2.5 - (1.0 + a) * s + a
    f2 = cs.gamma * s**2.5 + (1.0 + a) * s - a
    with np.errstate(invalid="ignore", divide="ignore"):
        out = cs.mu2_minus_tan * h**3 * f1 / ((h**3 - h_star**3) * f2)
    return np.where(h == h_star, cs.slope_critical, out)


def dh_dxi_friction(material: Material, h_star: float, h):
    """The ODE (4.4) evaluated from first principles: u from (4.3), Fr from (3.13),
    mu_b from :func:`thesislib.friction.mu_dynamic_k`; h finite and > 0 [m].  At h = h* exactly,
    where (4.4) is 0/0, the limit (4.20)."""
    cs = critical_state(material, h_star)
    m = material
    h = np.atleast_1d(check_thickness(h, "h"))
    u = cs.speed - cs.Q1 / h
    gc = m.g * math.cos(m.zeta)
    Fr = u / np.sqrt(gc * h)
    mu = np.array([mu_dynamic_k(hi, fi, m.mu1, m.mu2, m.beta, m.L, 0.0) for hi, fi in zip(h, Fr)])
    with np.errstate(invalid="ignore", divide="ignore"):
        out = gc * h**3 * (m.tan_zeta - mu) / (gc * h**3 - cs.Q1**2)
    return np.where(h == h_star, cs.slope_critical, out)


# ---------------------------------------------------------------------------
# numba kernels: dxi/dh in the cancelled form and the quadrature rules
@nb.njit(cache=True)
def dxi_dh_k(e, h_star, hmin, tm, a, gam, d):
    """1/(dh/dxi) of (4.17) at h = h_min + e, with the factor (t - 1) cancelled.

    t = sqrt(h/h*), a = 1/Fr*, d = mu2 - tan zeta, tm = sqrt(h_min/h*).  The
    quartic g1(t) is evaluated by its exact Taylor expansion about its root tm
    with t - tm = (e/h*)/(t + tm), so that it keeps full relative accuracy
    however close the trough comes to h_min."""
    h = hmin + e
    t = math.sqrt(h / h_star)
    t2 = t * t
    p5 = ((((t + 1.0) * t + 1.0) * t + 1.0) * t + 1.0) * t + 1.0
    f2 = gam * t2 * t2 * t + (1.0 + a) * t2 - a
    dl = (e / h_star) / (t + tm)
    c1 = ((4.0 * tm + 3.0) * tm + 2.0) * tm - a
    c2 = (6.0 * tm + 3.0) * tm + 1.0
    c3 = 4.0 * tm + 1.0
    g1 = dl * (c1 + dl * (c2 + dl * (c3 + dl)))
    return p5 * f2 / (d * t2 * t2 * t2 * g1)


@nb.njit(cache=True)
def _rule_k(y0, y1, h_star, hmin, tm, a, gam, d, nsub, glx, glw, nodes, weights):
    """Composite Gauss-Legendre rule for int F(h) dxi between h_min + exp(y0) and
    h_min + exp(y1), in the variable y = log(h - h_min): sum(w F(nodes))."""
    dy = (y1 - y0) / nsub
    K = glx.size
    for j in range(nsub):
        ya = y0 + j * dy
        for k in range(K):
            y = ya + 0.5 * dy * (glx[k] + 1.0)
            e = math.exp(y)
            nodes[j * K + k] = hmin + e
            weights[j * K + k] = 0.5 * dy * glw[k] * e * dxi_dh_k(e, h_star, hmin, tm, a, gam, d)


@nb.njit(cache=True)
def _xi_on_grid_k(ygrid, h_star, hmin, tm, a, gam, d, glx, glw, xi):
    """xi at each point of an increasing grid in y = log(h - h_min) (cumulative quadrature)."""
    K = glx.size
    xi[0] = 0.0
    for j in range(ygrid.size - 1):
        ya = ygrid[j]
        dy = ygrid[j + 1] - ya
        acc = 0.0
        for k in range(K):
            y = ya + 0.5 * dy * (glx[k] + 1.0)
            e = math.exp(y)
            acc += 0.5 * dy * glw[k] * e * dxi_dh_k(e, h_star, hmin, tm, a, gam, d)
        xi[j + 1] = xi[j] + acc


@nb.njit(cache=True)
def _moments_k(y0, y1, h_star, hmin, tm, a, gam, d, nsub, glx, glw):
    """(length, int h dxi) between h_min + exp(y0) and h_min + exp(y1); no allocation."""
    dy = (y1 - y0) / nsub
    lam = 0.0
    mh = 0.0
    for j in range(nsub):
        ya = y0 + j * dy
        for k in range(glx.size):
            y = ya + 0.5 * dy * (glx[k] + 1.0)
            e = math.exp(y)
            w = 0.5 * dy * glw[k] * e * dxi_dh_k(e, h_star, hmin, tm, a, gam, d)
            lam += w
            mh += w * (hmin + e)
    return lam, mh


def _nsub(y0: float, y1: float, nsub: int) -> int:
    """Sub-intervals for [y0, y1]: at least ``nsub`` and at most 0.25 wide in y = log(h - h_min)."""
    return max(int(nsub), int(4.0 * (y1 - y0)) + 1)


def _kargs(cs: "CriticalState"):
    return (cs.h_star, cs.h_min, math.sqrt(cs.h_min / cs.h_star), 1.0 / cs.Fr_star, cs.gamma, cs.mu2_minus_tan)


def check_h_plus(cs: CriticalState, h_plus: float) -> float:
    h_plus = float(h_plus)
    if not (np.isfinite(h_plus) and cs.h_min < h_plus < cs.h_star):
        raise ValueError(
            f"trough thickness h+ = {h_plus * 1e3:.6g} mm must lie in (h_min, h*) = "
            f"({cs.h_min * 1e3:.6g}, {cs.h_star * 1e3:.6g}) mm for h* = {cs.h_star * 1e3:.6g} mm"
        )
    return h_plus


def wave_moments_eps(cs: CriticalState, eps_plus: float, nsub: int = DEFAULT_SUBINTERVALS):
    """(wavelength, mean thickness, mean flux) of the wave with trough h+ = h_min + eps_plus.

    Taking the distance to h_min as the argument keeps waves with troughs
    closer to h_min than double precision can resolve in h+ itself."""
    h_plus = cs.h_min + eps_plus
    hm = float(_jump_peak(h_plus, cs.h_star))
    y0, y1 = math.log(eps_plus), math.log(hm - cs.h_min)
    lam, mh = _moments_k(y0, y1, *_kargs(cs), _nsub(y0, y1, nsub), _GL_X, _GL_W)
    hbar = mh / lam
    return lam, hbar, cs.speed * hbar - cs.Q1


def wave_moments(cs: CriticalState, h_plus: float, nsub: int = DEFAULT_SUBINTERVALS):
    """(wavelength, mean thickness, mean flux) of the wave (cs, h+), no profile."""
    return wave_moments_eps(cs, float(h_plus) - cs.h_min, nsub)


@dataclass(frozen=True)
class InviscidWave:
    """One period of an inviscid roll wave, trough h+ at xi = 0, peak h- at xi = wavelength.

    Arrays ``xi``, ``h``, ``u`` sample the smooth part; the shock at xi =
    wavelength joins h- back to the trough h+ of the next wave.  All SI.
    ``eps_plus`` = h+ - h_min (kept separately for troughs very close to h_min).
    """

    material: Material = field(repr=False)
    state: CriticalState
    h_plus: float
    h_minus: float
    eps_plus: float
    wavelength: float
    mean_h: float
    mean_flux: float
    xi: np.ndarray = field(repr=False)
    h: np.ndarray = field(repr=False)
    u: np.ndarray = field(repr=False)
    nsub: int = DEFAULT_SUBINTERVALS

    @property
    def h_star(self) -> float:
        return self.state.h_star

    @property
    def speed(self) -> float:
        """Wave speed u_w (4.14) [m/s]."""
        return self.state.speed

    @property
    def Q1(self) -> float:
        return self.state.Q1

    @property
    def amplitude(self) -> float:
        """Peak minus trough, h- - h+ [m]."""
        return self.h_minus - self.h_plus

    @property
    def frequency(self) -> float:
        """f = u_w/wavelength [Hz]."""
        return self.speed / self.wavelength

    @property
    def xi_star(self) -> float:
        """Position of the critical point h = h*."""
        return float(self.xi_of_h(self.state.h_star))

    def velocity(self, h):
        """u(h) (4.16)."""
        cs = self.state
        return cs.u_star * (1.0 + 1.0 / cs.Fr_star - cs.h_star / (cs.Fr_star * np.asarray(h, dtype=float)))

    def _y(self, h: float) -> float:
        return math.log(self.eps_plus) if h <= self.h_plus else math.log(h - self.state.h_min)

    def xi_of_h(self, h):
        """Position of thickness h in [h+, h-] (quadrature of dxi/dh)."""
        h = np.atleast_1d(np.asarray(h, dtype=float))
        if np.any(h < self.h_plus * (1 - 1e-14)) or np.any(h > self.h_minus * (1 + 1e-14)):
            raise ValueError(f"h must lie in [h+, h-] = [{self.h_plus:.6g}, {self.h_minus:.6g}] m")
        out = np.empty(h.size)
        y0 = math.log(self.eps_plus)
        for i, hi in enumerate(np.minimum(h, self.h_minus)):
            y1 = self._y(hi)
            if hi <= self.h_plus:
                out[i] = 0.0
            else:
                out[i] = _moments_k(y0, y1, *_kargs(self.state), _nsub(y0, y1, self.nsub), _GL_X, _GL_W)[0]
        return out if out.size > 1 else out[0]

    def quadrature(self, h_lo: float | None = None, h_hi: float | None = None, nsub: int | None = None):
        """Nodes and weights with sum(w F(nodes)) = int_{xi(h_lo)}^{xi(h_hi)} F(h) dxi (default: one wavelength)."""
        nsub = self.nsub if nsub is None else int(nsub)
        y0 = math.log(self.eps_plus) if h_lo is None else self._y(float(h_lo))
        y1 = self._y(self.h_minus if h_hi is None else min(float(h_hi), self.h_minus))
        nsub = _nsub(y0, y1, nsub)
        nodes = np.empty(nsub * GL_ORDER)
        weights = np.empty(nsub * GL_ORDER)
        if y1 <= y0:
            return nodes[:0], weights[:0]
        _rule_k(y0, y1, *_kargs(self.state), nsub, _GL_X, _GL_W, nodes, weights)
        return nodes, weights

    def mean(self, F) -> float:
        """Mean over one wavelength of F(h) (a vectorised function of thickness)."""
        nodes, w = self.quadrature()
        return float(np.dot(w, F(nodes)) / self.wavelength)

    def periodic(self, n_waves: int = 3):
        """(xi, h, u) of ``n_waves`` consecutive periods (for plotting wave trains)."""
        xi = np.concatenate([self.xi + k * self.wavelength for k in range(n_waves)])
        return xi, np.tile(self.h, n_waves), np.tile(self.u, n_waves)


def _build_wave(material: Material, cs: CriticalState, eps_plus: float, n: int, nsub: int) -> InviscidWave:
    n = check_count(n, "n (profile points)", 2)
    nsub = check_count(nsub, "nsub (quadrature sub-intervals)", 1)
    h_plus = cs.h_min + eps_plus
    hm = float(_jump_peak(h_plus, cs.h_star))
    lam, hbar, q = wave_moments_eps(cs, eps_plus, nsub)
    y = np.linspace(math.log(eps_plus), math.log(hm - cs.h_min), int(n))
    hgrid = cs.h_min + np.exp(y)
    hgrid[0], hgrid[-1] = h_plus, hm
    xi = np.empty(hgrid.size)
    _xi_on_grid_k(y, *_kargs(cs), _GL_X, _GL_W, xi)
    u = cs.u_star * (1.0 + 1.0 / cs.Fr_star - cs.h_star / (cs.Fr_star * hgrid))
    return InviscidWave(material, cs, h_plus, hm, eps_plus, lam, hbar, q, xi, hgrid, u, nsub)


def inviscid_wave(material: Material, h_star: float, h_plus: float, n: int = 400,
                  nsub: int = DEFAULT_SUBINTERVALS) -> InviscidWave:
    """The inviscid roll wave with critical thickness ``h_star`` and trough ``h_plus`` [m].

    The peak h- follows from the jump condition (4.9); the smooth part from
    the ODE (4.17) integrated from h(0) = h+ to h(wavelength) = h- (through the
    critical point, where the slope is (4.20)); u from (4.16); the wave speed
    from (4.14); the mean flux (4.24).  ``n`` points sample the profile
    (uniformly in log(h - h_min)).
    """
    cs = critical_state(material, h_star)
    h_plus = check_h_plus(cs, h_plus)
    return _build_wave(material, cs, h_plus - cs.h_min, n, nsub)


def mean_flux(material: Material, h_star: float, h_plus: float, nsub: int = DEFAULT_SUBINTERVALS) -> float:
    """Mean flux q(h*, h+) over one wavelength (4.24) [m^2/s]."""
    cs = critical_state(material, h_star)
    nsub = check_count(nsub, "nsub (quadrature sub-intervals)", 1)
    return wave_moments(cs, check_h_plus(cs, h_plus), nsub)[2]


def q_max(material: Material, h_star: float) -> float:
    """Upper limit q(h*, h+ -> h*) = h* u* (4.25) [m^2/s]."""
    cs = critical_state(material, h_star)
    return cs.h_star * cs.u_star


def q_min(material: Material, h_star: float) -> float:
    """Lower limit q(h*, h+ -> h_min) (4.26) [m^2/s].

    As h+ -> h_min the wavelength grows like log(1/(h+ - h_min)) (dxi/dh has a
    simple pole at h_min) while the rest of the profile keeps a finite length,
    so the mean over a wavelength tends, slowly, to its value at h_min:
    q_min = h_min u(h_min) = u_w h_min - Q1.
    """
    cs = critical_state(material, h_star)
    return cs.speed * cs.h_min - cs.Q1
