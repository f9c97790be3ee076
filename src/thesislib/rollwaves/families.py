r"""Roll waves with the mean flux of a steady uniform inflow (chapter 5, section 4.2).

A steady uniform inflow of thickness h0 carries the flux

    q0 = h0 u0 = beta sqrt(g cos zeta)/(L gamma) h0^(5/2)          (4.23)

(u0 from the flow rule, :func:`thesislib.friction.u_steady`).  A train of
travelling waves forming from it has the same mean flux (4.24).  For a fixed
h*, q(h*, h+) increases monotonically with the trough h+ from
q_min(h*) (h+ -> h_min, 4.26) to q_max(h*) = h* u* (h+ -> h*, 4.25), and q
increases with h*; the waves with q = q0 therefore have

    h*_min < h0 < h* < h*_max,  q_min(h*_max) = q0                (4.27)

and, for each h* in that range, one trough h+ found by root finding.

The exact bound h*_max (:func:`h_star_max`).  The limit (4.26) is
q_min(h*) = h_min u(h_min) = u_w h_min - Q1 (:func:`thesislib.rollwaves.bulk.q_min`):
as h+ -> h_min the wavelength diverges like log(1/(h+ - h_min)) while the rest
of the profile keeps a finite length, so the mean (4.24) tends to the flux at
h_min (slowly: q - q_min is proportional to 1/wavelength).  Since h_min is the
second root of f1 (4.18), s = h_min/h* satisfies s (1 + 1/Fr*) - 1/Fr* = s^(5/2),
hence

    q_min(h*) = h* u* (s (1 + 1/Fr*) - 1/Fr*) = beta sqrt(g cos zeta)/(L gamma) h_min^(5/2),

the flux (4.23) of the steady uniform flow of thickness h_min: the velocity
(4.16) at h_min satisfies the flow rule (there dh/dxi has its pole, mu_b =
tan zeta).  (4.27)'s q_min(h*_max) = q0 is therefore h_min(h*_max) = h0.
With t = sqrt(h_min/h*) the root of t^4 + t^3 + t^2 = (t + 1)/Fr* (the cancelled
form of f1, :mod:`.bulk`) and h_c = L gamma/beta (the flow-rule thickness with
Fr = 1),

    h_min/h_c = (1 + t)/(1 + t + t^2),   1/Fr* = t^2 (1 + t + t^2)/(1 + t),

so h_min rises monotonically from h*_min = 2 h_c/3 (t = 1, Fr* = 2/3) to h_c
(t -> 0, Fr* -> inf) as h* grows.  h_min(h*) = h0 thus has a solution only when
the inflow's Froude number in the flow rule, Fr0 = beta h0/(L gamma) = h0/h_c,
lies in (2/3, 1); then (1 + t)/(1 + t + t^2) = Fr0 is the quadratic
Fr0 t^2 - (1 - Fr0) t - (1 - Fr0) = 0 and

    t = ((1 - Fr0) + sqrt((1 - Fr0)(1 + 3 Fr0)))/(2 Fr0),   h*_max = h0/t^2.

For Fr0 >= 1, q_min(h*) < q0 for every h* > h0 and h*_max is infinite.  At
h0 = 2 mm, Fr0 < 1 for phi0 below about 0.278 (phi0 = 0.2: Fr0 = 0.882,
h*_max = 10.42 mm) but not for the 40/60 (Fr0 = 1.22), 50/50 (1.45) and
80/20 (2.59) mixtures.

The chute-length cut (a choice of this repository, :func:`h_star_at_wavelength`).
Towards h*_max (finite or not) the trough approaches h_min and the
wavelength grows without bound (at h0 = 2 mm, phi0 = 0.5, h* = 3.5 mm, the
trough is 1e-6 (h* - h_min) above h_min for a 1.9 m wave).  The thesis does
not state where its families end; here a family ends at the smaller of h*_max
and the h* whose wavelength reaches ``max_wavelength`` (default: the 3.3 m
chute of the experiments, ch5_chute_setup), which also sets the minimum
frequency of figure 11.  Because the wavelength diverges at h*_max, a finite
``max_wavelength`` always gives the smaller of the two.  The root in h+ is
sought in z = log((h+ - h_min)/(h* - h_min)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from ..friction import u_steady
from ..materials import Material
from .bulk import (
    DEFAULT_SUBINTERVALS,
    InviscidWave,
    _build_wave,
    _jump_peak,
    critical_state,
    froude_star,
    h_star_min,
    wave_moments_eps,
)
from .checks import check_count, check_positive

Z_FLOOR = math.log(1e-300)


def inflow_flux(material: Material, h0: float) -> float:
    """q0 = h0 u0 of the steady uniform inflow (4.23) [m^2/s]; h0 must exceed h*_min."""
    h0 = float(h0)
    hmin = h_star_min(material)
    if not (np.isfinite(h0) and h0 > hmin):
        raise ValueError(
            f"inflow thickness h0 = {h0 * 1e3:.6g} mm is not above h*_min = {hmin * 1e3:.6g} mm for "
            f"{material.name!r}: the steady uniform inflow is stable (Fr <= 2/3) and forms no roll waves "
            f"(valid range h0 > {hmin * 1e3:.6g} mm)"
        )
    return h0 * float(u_steady(material, h0))


DEFAULT_MAX_WAVELENGTH = 3.3  # m, the length of the experimental chute (data/ch5_chute_setup.csv)


def h_star_max(material: Material, h0: float) -> float:
    """Exact upper bound h*_max of the critical thickness of the inflow-h0 family, q_min(h*_max) = q0 (4.27) [m].

    q_min(h*) is the flux of the steady uniform flow of thickness h_min(h*), so h*_max solves
    h_min(h*_max) = h0: with Fr0 = beta h0/(L gamma) and t = ((1 - Fr0) + sqrt((1 - Fr0)(1 + 3 Fr0)))/(2 Fr0),
    h*_max = h0/t^2.  ``math.inf`` when Fr0 >= 1 (no finite bound; e.g. every chapter 5 mixture
    with phi0 >= 0.28 at h0 = 2 mm).  Derivation in the module notes.  h0 must exceed h*_min."""
    inflow_flux(material, h0)  # validates h0 > h*_min, i.e. Fr0 > 2/3
    fr0 = float(froude_star(material, h0))
    if fr0 >= 1.0:
        return math.inf
    t = ((1.0 - fr0) + math.sqrt((1.0 - fr0) * (1.0 + 3.0 * fr0))) / (2.0 * fr0)
    return float(h0) / (t * t)


def _reaches_h_min(cs, q0) -> bool:
    """True when q_min(h*) >= q0: h* >= h*_max, no wave of this h* carries q0 (the limit wavelength is infinite)."""
    return cs.speed * cs.h_min - cs.Q1 >= q0


def _wavelength_of(material, hs, q0, nsub):
    cs = critical_state(material, hs)
    if _reaches_h_min(cs, q0):
        return np.inf
    eps = trough_for_flux(material, hs, q0, nsub)
    return np.inf if eps is None else wave_moments_eps(cs, eps, nsub)[0]


def h_star_at_wavelength(material: Material, h0: float, wavelength: float,
                         nsub: int = DEFAULT_SUBINTERVALS) -> float:
    """The h* of the inflow-h0 family member whose wavelength is ``wavelength`` [m] (the chute-length cut).

    A choice of this repository, not of the thesis (see the module notes): the family's wavelength
    grows from 0 at h* -> h0 without bound towards h*_max (4.27), so every wavelength in (0, inf)
    has one member, below h*_max; ``wavelength = inf`` returns h*_max itself (possibly ``math.inf``)."""
    wavelength = check_positive(wavelength, "wavelength", "m", allow_inf=True)
    nsub = check_count(nsub, "nsub (quadrature sub-intervals)", 1)
    q0 = inflow_flux(material, h0)
    hsm = h_star_max(material, h0)
    if wavelength == math.inf:
        return hsm

    def f(hs):  # log(wavelength/target); out-of-reach troughs (wavelengths of tens of metres) clamp to +50
        if hs >= hsm:
            return 50.0
        lam = _wavelength_of(material, hs, q0, nsub)
        return min(math.log(lam / wavelength), 50.0)

    lo = h0 * (1 + 1e-6)
    if f(lo) > 0:
        raise ValueError(f"wavelength = {wavelength:.6g} m is shorter than the shortest waves of the family "
                         f"(valid range: longer than the member at h* = h0 (1 + 1e-6))")
    hi = min(1.25 * h0, hsm)
    while f(hi) < 0:
        lo, hi = hi, min(1.25 * hi, hsm)
        if hi > 1e3 * h0:
            raise RuntimeError("h* of the wavelength not bracketed")
    return brentq(f, lo, hi, xtol=1e-14, rtol=1e-12)


def trough_for_flux(material: Material, h_star: float, q0: float, nsub: int = DEFAULT_SUBINTERVALS,
                    z_floor: float = Z_FLOOR):
    """eps+ = h+ - h_min of the wave with critical thickness h* and mean flux q0 (None if out of reach).

    Raises ValueError when q0 lies outside (q_min(h*), q_max(h*))."""
    cs = critical_state(material, h_star)
    nsub = check_count(nsub, "nsub (quadrature sub-intervals)", 1)
    q0 = float(q0)
    qmax = cs.h_star * cs.u_star
    qmin = cs.speed * cs.h_min - cs.Q1
    if not (qmin < q0 < qmax):
        raise ValueError(
            f"mean flux q0 = {q0:.6g} m^2/s is outside (q_min, q_max) = ({qmin:.6g}, {qmax:.6g}) m^2/s "
            f"for h* = {h_star * 1e3:.6g} mm: no wave of this h* carries it"
        )
    span = cs.h_star - cs.h_min
    f = lambda z: wave_moments_eps(cs, span * math.exp(z), nsub)[2] - q0  # noqa: E731
    z_hi = math.log1p(-1e-9)
    if f(z_hi) < 0:  # q0 within round-off of q_max: the uniform flow itself
        return span * math.exp(z_hi)
    # bracket downwards (most roots lie at z > -30; the floor is costly to integrate)
    z_top, z_lo = z_hi, -1.0
    while f(z_lo) > 0:
        if z_lo <= z_floor:
            return None
        z_top, z_lo = z_lo, max(4.0 * z_lo, z_floor)
    z = brentq(f, z_lo, z_top, xtol=1e-13, rtol=1e-13)
    return span * math.exp(z)


@dataclass(frozen=True)
class WaveFamily:
    """The one-parameter family of inviscid roll waves with the flux of the inflow h0 (arrays over h*)."""

    material: Material = field(repr=False)
    h0: float
    q0: float
    h_star_max: float  # the exact bound (4.27), math.inf where none exists
    h_star_end: float  # the last member: min(h_star_max, h* at max_wavelength)
    h_star: np.ndarray
    eps_plus: np.ndarray
    h_plus: np.ndarray
    h_minus: np.ndarray
    h_min: np.ndarray
    h_max: np.ndarray
    speed: np.ndarray
    wavelength: np.ndarray
    mean_flux: np.ndarray
    nsub: int = DEFAULT_SUBINTERVALS

    @property
    def amplitude(self) -> np.ndarray:
        return self.h_minus - self.h_plus

    @property
    def frequency(self) -> np.ndarray:
        return self.speed / self.wavelength

    @property
    def valid(self) -> np.ndarray:
        return np.isfinite(self.eps_plus)

    def wave(self, i: int, n: int = 400) -> InviscidWave:
        """The i-th member as a full :class:`InviscidWave`."""
        if not self.valid[i]:
            raise ValueError(f"family member {i} (h* = {self.h_star[i] * 1e3:.6g} mm) was out of reach")
        cs = critical_state(self.material, self.h_star[i])
        return _build_wave(self.material, cs, float(self.eps_plus[i]), n, self.nsub)


def _member(material, hs, q0, nsub):
    cs = critical_state(material, hs)
    eps = None if _reaches_h_min(cs, q0) else trough_for_flux(material, hs, q0, nsub)
    if eps is None:
        return (hs, np.nan, np.nan, np.nan, cs.h_min, cs.h_max, cs.speed, np.nan, np.nan)
    lam, _, q = wave_moments_eps(cs, eps, nsub)
    hp = cs.h_min + eps
    return (hs, eps, hp, float(_jump_peak(hp, hs)), cs.h_min, cs.h_max, cs.speed, lam, q)


def same_flux_family(material: Material, h0: float, n: int = 40, h_star=None,
                     max_wavelength: float = DEFAULT_MAX_WAVELENGTH, nsub: int = DEFAULT_SUBINTERVALS) -> WaveFamily:
    """The waves with the mean flux of the steady uniform inflow h0 [m], for ``n`` values of
    h* spread over (h0, h*_end] (quadratically, denser near h0), or for the given ``h_star`` values.

    The family ends at h*_end = min(h*_max, h* at ``max_wavelength``): h*_max is the exact bound
    (4.27) (:func:`h_star_max`), the wavelength cut a choice of this repository
    (:func:`h_star_at_wavelength`).  ``max_wavelength = inf`` ends it at h*_max, which must then be
    finite; members whose troughs lie closer to h_min than the quadrature reaches are NaN."""
    q0 = inflow_flux(material, h0)
    max_wavelength = check_positive(max_wavelength, "max_wavelength", "m", allow_inf=True)
    nsub = check_count(nsub, "nsub (quadrature sub-intervals)", 1)
    hsm = h_star_max(material, h0)
    hse = min(hsm, h_star_at_wavelength(material, h0, max_wavelength, nsub))
    if hse == math.inf:
        raise ValueError(
            f"max_wavelength = inf: the family of h0 = {h0 * 1e3:.6g} mm has no finite bound h*_max (Fr0 = "
            f"{float(froude_star(material, h0)):.4g} >= 1); give a finite max_wavelength in (0, inf) m"
        )
    if h_star is None:
        n = check_count(n, "n (family members)", 1)
        s = np.arange(1, n + 1) / n
        h_star = h0 + (hse - h0) * s**2  # denser near h0, where the small waves change fastest
    h_star = np.atleast_1d(np.asarray(h_star, dtype=float))
    bad = h_star[~((h_star > h0) & (h_star <= hse * (1 + 1e-12)))]
    if bad.size:
        raise ValueError(
            f"h* = {bad[0] * 1e3:.6g} mm is outside the range (h0, h*_end] = ({h0 * 1e3:.6g}, {hse * 1e3:.6g}] mm "
            f"of waves with the inflow flux (4.27) and wavelength <= max_wavelength"
        )
    rows = np.array([_member(material, hs, q0, nsub) for hs in h_star]).T
    return WaveFamily(material, float(h0), q0, hsm, hse, *rows, nsub=nsub)


def wave_at_frequency(material: Material, h0: float, frequency: float, n: int = 400,
                      max_wavelength: float = DEFAULT_MAX_WAVELENGTH, nsub: int = DEFAULT_SUBINTERVALS,
                      h_star_end: float | None = None) -> InviscidWave:
    """The member of the inflow-h0 family with frequency u_w/wavelength = ``frequency`` [Hz].

    The family ends at the member of wavelength ``max_wavelength`` (finite, > 0 m), which sets the
    lowest frequency; ``h_star_end`` (its h*, :func:`h_star_at_wavelength`, if already known) saves
    its computation."""
    frequency = check_positive(frequency, "frequency", "Hz")
    q0 = inflow_flux(material, h0)
    n = check_count(n, "n (profile points)", 2)
    nsub = check_count(nsub, "nsub (quadrature sub-intervals)", 1)
    if h_star_end is None:
        hsm = h_star_at_wavelength(material, h0, check_positive(max_wavelength, "max_wavelength", "m"), nsub)
    else:
        hsm = check_positive(h_star_end, "h_star_end", "m")

    def f_of(hs):
        cs = critical_state(material, hs)
        eps = trough_for_flux(material, hs, q0, nsub)
        if eps is None:
            return -np.inf
        lam = wave_moments_eps(cs, eps, nsub)[0]
        return math.log(cs.speed / lam)

    lo, hi = h0 * (1 + 1e-9), hsm
    fmax, fmin = math.exp(f_of(lo)), math.exp(f_of(hi))
    if not (fmin < frequency < fmax):
        raise ValueError(
            f"frequency = {frequency:.6g} Hz is outside the range ({fmin:.6g}, {fmax:.6g}) Hz of the waves "
            f"with the flux of the inflow h0 = {h0 * 1e3:.6g} mm"
        )
    hs = brentq(lambda x: f_of(x) - math.log(frequency), lo, hi, xtol=1e-15, rtol=1e-13)
    cs = critical_state(material, hs)
    return _build_wave(material, cs, trough_for_flux(material, hs, q0, nsub), n, nsub)


def wave_at_wavelength(material: Material, h0: float, wavelength: float, n: int = 400,
                       nsub: int = DEFAULT_SUBINTERVALS) -> InviscidWave:
    """The member of the inflow-h0 family with the given wavelength [m] (the wavelength grows along the family)."""
    wavelength = check_positive(wavelength, "wavelength", "m")
    n = check_count(n, "n (profile points)", 2)
    q0 = inflow_flux(material, h0)
    hs = h_star_at_wavelength(material, h0, wavelength, nsub)
    cs = critical_state(material, hs)
    return _build_wave(material, cs, trough_for_flux(material, hs, q0, nsub), n, nsub)
