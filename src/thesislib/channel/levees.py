"""Minimal static levees (appendix B, B 3-B 4) and the velocity reconstruction u(y, z) (appendix A, A 1-A 3)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import friction as fr
from .. import profiles
from ..materials import Material
from .kernels import _GL64_W, _GL64_X, _GL_W, _GL_X, _check_points


@dataclass(frozen=True)
class LeveeProfile:
    """Minimal levee (appendix B): thickness h [m] at distance ``s`` [m] outward from the channel edge."""

    H: float
    s: np.ndarray
    h: np.ndarray
    width: float


def _levee_width(material: Material, H: float) -> float:
    # h = H - s^2: dh = -2 s ds removes the sqrt singularity at h_start
    tz = material.tan_zeta
    S = math.sqrt(H)
    s = 0.5 * S * (_GL64_X + 1.0)
    ms = np.asarray(fr.mu_start(H - s * s, material))
    return float(0.5 * S * np.sum(_GL64_W * 2.0 * s / np.sqrt(ms * ms - tz * tz)))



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
    sig = np.linspace(0.0, S, _check_points(n))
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
