r"""Chapter 4 section 4: the critical radius and the number of fully developed fingers.

Critical radius (section 4.1)
    The theoretical r_crit is the position of the granular front when the
    minimum Froude number behind it first reaches beta*, i.e. when the
    velocity-weakening intermediate friction becomes active.  The axisymmetric
    runs of :mod:`thesislib.models.cone` record, every step, the front r_front(t)
    and the minimum Fr_min(t); :func:`critical_radius` finds the first step with
    Fr_min <= beta* and interpolates t and r_front linearly between it and the
    step before (the crossing level beta* exactly).

Number of fingers (section 4.2, eqs 4.4-4.6)
    Q = n Q_finger                                  (4.4)
    2 pi r_crit cos(zeta) = n W_total               (4.5)
    =>  Q / (2 pi r_crit cos zeta) = Q_finger / W_total(Q_finger)   (4.6)
    Each finger is the steady leveed channel of chapter 3 on a plane at the
    cone's slope (:func:`thesislib.channel.steady_channel`, width of the moving
    channel plus two minimal levees, W_total = W + 2 W_levee, appendix B).  The
    flux per unit width q(Q_f) = Q_f/W_total(Q_f) increases monotonically with
    Q_f (checked on the bracket) towards the uniform-layer limit H u_steady(H),
    so (4.6) has one root Q_finger when the flux per unit perimeter is below that
    limit; n = Q/Q_finger (4.4), a real number (the thesis plots it as such).
    Volume fluxes here, m^3/s; the channel solver takes the mass flux rho Q (rho
    cancels: Q_M = rho H int u dy).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import channel as ch
from .materials import GLASS_CONE, Material


# ---------------------------------------------------------------------------
# critical radius
@dataclass(frozen=True)
class CriticalRadius:
    Q: float  # volume flux [m^3/s]
    r_crit: float  # front position when Fr_min first reaches beta* [m] (nan if never)
    t_crit: float  # time of that crossing [s]
    r_Fr_min: float  # where the minimum lies at the crossing [m]
    beta_star: float


def crossing(t, r_front, fr_min, level: float) -> tuple[float, float, int]:
    """(t_c, r_front(t_c), k) at the first sample k with fr_min[k] <= level, with t and
    r_front interpolated linearly between samples k - 1 and k; (nan, nan, -1) if none."""
    t = np.asarray(t, dtype=float)
    r_front = np.asarray(r_front, dtype=float)
    f = np.asarray(fr_min, dtype=float)
    if not (t.shape == r_front.shape == f.shape):
        raise ValueError("t, r_front and fr_min must have the same shape")
    idx = np.flatnonzero(f <= level)
    if idx.size == 0:
        return math.nan, math.nan, -1
    k = int(idx[0])
    if k == 0 or not np.isfinite(f[k - 1]):
        return float(t[k]), float(r_front[k]), k
    w = (f[k - 1] - level) / (f[k - 1] - f[k])  # in (0, 1]
    return float(t[k - 1] + w * (t[k] - t[k - 1])), float(r_front[k - 1] + w * (r_front[k] - r_front[k - 1])), k


def critical_radius(result: dict) -> CriticalRadius:
    """r_crit of a run of :mod:`thesislib.models.cone` (a loaded or returned result dict)."""
    info = result["info"]
    bs = float(info["beta_star"])
    tc, rc, k = crossing(result["diag_t"], result["diag_r_front"], result["diag_Fr_min"], bs)
    rmin = float(result["diag_r_Fr_min"][k]) if k >= 0 else math.nan
    return CriticalRadius(Q=float(info["params"]["Q"]), r_crit=rc, t_crit=tc, r_Fr_min=rmin, beta_star=bs)


def linear_fit(x, y) -> tuple[float, float]:
    """Least-squares (slope, intercept) of y = slope x + intercept over the finite pairs."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 2:
        raise ValueError("a linear fit needs at least two finite points")
    a, b = np.polyfit(x[ok], y[ok], 1)
    return float(a), float(b)


# ---------------------------------------------------------------------------
# number of fingers
def perimeter_flux(Q: float, r_crit: float, zeta: float) -> float:
    """Volume flux per unit perimeter of the front at the split, Q/(2 pi r_crit cos zeta) [m^2/s]."""
    if not (math.isfinite(Q) and Q > 0):
        raise ValueError(f"volume flux Q must be > 0 m^3/s (valid range (0, inf)), got {Q!r}")
    if not (math.isfinite(r_crit) and r_crit > 0):
        raise ValueError(f"critical radius r_crit must be > 0 m (valid range (0, inf)), got {r_crit!r}")
    return Q / (2.0 * math.pi * r_crit * math.cos(zeta))


def finger_width(Q_finger: float, material: Material = GLASS_CONE) -> float:
    """W_total(Q_finger) [m]: channel plus two minimal levees of the ch. 3 steady channel on a
    plane at the material's slope, carrying the volume flux Q_finger [m^3/s]."""
    if not (math.isfinite(Q_finger) and Q_finger > 0):
        raise ValueError(f"finger flux Q_finger must be > 0 m^3/s (valid range (0, inf)), got {Q_finger!r}")
    return float(ch.steady_channel(material, material.rho * Q_finger, n=3).W_total)


def width_flux(Q_finger: float, material: Material = GLASS_CONE) -> float:
    """Q_finger / W_total(Q_finger) [m^2/s], the right-hand side of (4.6)."""
    return Q_finger / finger_width(Q_finger, material)


@dataclass(frozen=True)
class FingerNumber:
    Q: float
    r_crit: float
    q_perimeter: float  # Q/(2 pi r_crit cos zeta) [m^2/s]
    Q_finger: float  # root of (4.6) [m^3/s]
    W_total: float  # W_total(Q_finger) [m]
    n: float  # Q/Q_finger (4.4)


def finger_number(Q: float, r_crit: float, material: Material = GLASS_CONE, *,
                  Q_lo: float = 1e-9, Q_hi: float = 1e-4, rtol: float = 1e-10) -> FingerNumber:
    """Solve (4.6) for Q_finger by bisection in log Q_finger on [Q_lo, Q_hi], then n = Q/Q_finger (4.4).

    Raises ValueError when Q/(2 pi r_crit cos zeta) is outside the range of
    Q_f/W_total(Q_f) on the bracket (no finger carries that flux per width)."""
    q = perimeter_flux(Q, r_crit, material.zeta)
    if not (0 < Q_lo < Q_hi):
        raise ValueError(f"need 0 < Q_lo < Q_hi, got {Q_lo!r}, {Q_hi!r}")
    f_lo = width_flux(Q_lo, material) - q
    f_hi = width_flux(Q_hi, material) - q
    if not (f_lo < 0 < f_hi):
        raise ValueError(
            f"the flux per unit perimeter Q/(2 pi r_crit cos zeta) = {q:.4g} m^2/s is outside the range "
            f"[{f_lo + q:.4g}, {f_hi + q:.4g}] m^2/s of Q_finger/W_total(Q_finger) for Q_finger in "
            f"[{Q_lo:.3g}, {Q_hi:.3g}] m^3/s: eq. (4.6) has no root"
        )
    a, b = math.log(Q_lo), math.log(Q_hi)
    while b - a > rtol:
        c = 0.5 * (a + b)
        if width_flux(math.exp(c), material) - q < 0:
            a = c
        else:
            b = c
    Qf = math.exp(0.5 * (a + b))
    return FingerNumber(Q=Q, r_crit=r_crit, q_perimeter=q, Q_finger=Qf, W_total=finger_width(Qf, material),
                        n=Q / Qf)
