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

Where the reproduction departs from the thesis: the limit (4.26) is
q_min(h*) = h_min u(h_min) (:func:`thesislib.rollwaves.bulk.q_min`), because
the wavelength diverges like log(1/(h+ - h_min)) while the rest of the profile
keeps a finite length.  For the chapter 5 mixtures q_min(h*) stays bounded
(it tends to about 0.4 q0 for h0 = 2 mm, phi0 = 0.5) while q0 is fixed, so
q_min(h*) < q0 for every h* > h0: mathematically h*_max is infinite and the
family goes on to ever longer waves, approaching h_min ever more closely (at
h* = 3.5 mm the trough is 1e-6 (h* - h_min) above h_min for a 1.9 m wave).  The
thesis's finite h*_max must come from evaluating q_min at some small but finite
h+ - h_min, which it does not state.  Here the family is cut where its
wavelength reaches ``max_wavelength`` (default: the 3.3 m chute of the
experiments, ch5_chute_setup), which also sets the minimum frequency of
figure 11.  The root in h+ is sought in z = log((h+ - h_min)/(h* - h_min)).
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
    jump_peak,
    InviscidWave,
    _build_wave,
    critical_state,
    h_star_min,
    wave_moments_eps,
)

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


def _wavelength_of(material, hs, q0, nsub):
    cs = critical_state(material, hs)
    eps = trough_for_flux(material, hs, q0, nsub)
    return np.inf if eps is None else wave_moments_eps(cs, eps, nsub)[0]


def h_star_max(material: Material, h0: float, max_wavelength: float = DEFAULT_MAX_WAVELENGTH,
               nsub: int = DEFAULT_SUBINTERVALS) -> float:
    """Largest h* of the inflow-h0 family whose wavelength does not exceed ``max_wavelength`` [m].

    (The exact (4.27) bound q_min(h*_max) = q0 is infinite for these
    materials; see the module notes.)"""
    max_wavelength = float(max_wavelength)
    if not (np.isfinite(max_wavelength) and max_wavelength > 0):
        raise ValueError(f"max_wavelength must be a positive length in m, got {max_wavelength!r}")
    q0 = inflow_flux(material, h0)
    def f(hs):  # log(wavelength/max); out-of-reach troughs (wavelengths of tens of metres) clamp to +50
        lam = _wavelength_of(material, hs, q0, nsub)
        return min(math.log(lam / max_wavelength), 50.0)

    lo = h0 * (1 + 1e-6)
    if f(lo) > 0:
        raise ValueError(f"max_wavelength = {max_wavelength:.6g} m is shorter than the shortest waves of the family")
    hi = 1.25 * h0
    while f(hi) < 0:
        lo, hi = hi, 1.25 * hi
        if hi > 1e3 * h0:
            raise RuntimeError("h*_max not bracketed")
    return brentq(f, lo, hi, xtol=1e-14, rtol=1e-12)


def trough_for_flux(material: Material, h_star: float, q0: float, nsub: int = DEFAULT_SUBINTERVALS, z_floor: float = Z_FLOOR):
    """eps+ = h+ - h_min of the wave with critical thickness h* and mean flux q0 (None if out of reach).

    Raises ValueError when q0 lies outside (q_min(h*), q_max(h*))."""
    cs = critical_state(material, h_star)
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
    h_star_max: float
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
    eps = trough_for_flux(material, hs, q0, nsub)
    if eps is None:
        return (hs, np.nan, np.nan, np.nan, cs.h_min, cs.h_max, cs.speed, np.nan, np.nan)
    lam, _, q = wave_moments_eps(cs, eps, nsub)
    hp = cs.h_min + eps
    return (hs, eps, hp, float(jump_peak(hp, hs)), cs.h_min, cs.h_max, cs.speed, lam, q)


def same_flux_family(material: Material, h0: float, n: int = 40, h_star=None,
                     max_wavelength: float = DEFAULT_MAX_WAVELENGTH, nsub: int = DEFAULT_SUBINTERVALS) -> WaveFamily:
    """The waves with the mean flux of the steady uniform inflow h0 [m], for ``n`` values of
    h* spread over (h0, h*_max] (4.27) (quadratically, denser near h0) with h*_max set by
    ``max_wavelength``, or for the given ``h_star`` values."""
    q0 = inflow_flux(material, h0)
    hsm = h_star_max(material, h0, max_wavelength, nsub)
    if h_star is None:
        if int(n) < 1:
            raise ValueError(f"n (family members) must be >= 1, got {n!r}")
        s = np.arange(1, int(n) + 1) / int(n)
        h_star = h0 + (hsm - h0) * s**2  # denser near h0, where the small waves change fastest
    h_star = np.atleast_1d(np.asarray(h_star, dtype=float))
    bad = h_star[(h_star <= h0) | (h_star > hsm * (1 + 1e-12))]
    if bad.size:
        raise ValueError(
            f"h* = {bad[0] * 1e3:.6g} mm is outside the range (h0, h*_max) = ({h0 * 1e3:.6g}, {hsm * 1e3:.6g}) mm "
            f"of waves with the inflow flux (4.27)"
        )
    rows = np.array([_member(material, hs, q0, nsub) for hs in h_star]).T
    return WaveFamily(material, float(h0), q0, hsm, *rows, nsub=nsub)


def wave_at_frequency(material: Material, h0: float, frequency: float, n: int = 400,
                      max_wavelength: float = DEFAULT_MAX_WAVELENGTH, nsub: int = DEFAULT_SUBINTERVALS,
                      h_star_end: float | None = None) -> InviscidWave:
    """The member of the inflow-h0 family with frequency u_w/wavelength = ``frequency`` [Hz].

    ``h_star_end`` (the family's h*_max, if already known) saves its computation."""
    frequency = float(frequency)
    if not (np.isfinite(frequency) and frequency > 0):
        raise ValueError(f"frequency must be > 0 Hz, got {frequency!r}")
    q0 = inflow_flux(material, h0)
    hsm = h_star_max(material, h0, max_wavelength, nsub) if h_star_end is None else float(h_star_end)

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
    wavelength = float(wavelength)
    if not (np.isfinite(wavelength) and wavelength > 0):
        raise ValueError(f"wavelength must be > 0 m, got {wavelength!r}")
    q0 = inflow_flux(material, h0)
    hs = h_star_max(material, h0, wavelength, nsub)
    cs = critical_state(material, hs)
    return _build_wave(material, cs, trough_for_flux(material, hs, q0, nsub), n, nsub)
