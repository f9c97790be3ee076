"""The inviscid (nu = 0) channel family (section 3.2, 3.9-3.11) and its cross-section (fig. 3.7)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import friction as fr
from ..materials import Material
from .kernels import _check_flux
from .levees import _levee_width, minimal_levee, reconstruct_velocity


@dataclass(frozen=True)
class InviscidChannel:
    """Inviscid plug-flow channel (3.9)-(3.11): width W, plug velocity u, minimal levee width."""

    QM: float
    H: float
    W: float
    u: float
    W_levee: float

    @property
    def W_total(self) -> float:
        return self.W + 2.0 * self.W_levee


def inviscid_channel(material: Material, QM: float, H: float) -> InviscidChannel:
    """The inviscid (nu = 0) channel of thickness H in [h*, h_start] carrying QM:
    u = u_steady(H) (3.9), W = QM/(rho H u_steady) (3.11)."""
    if material.zeta3 is None:
        raise ValueError(f"material {material.name!r} has no static friction law (zeta3)")
    fr.check_slope(material, what="steady uniform flow")
    fr.check_hysteresis(material)
    q = _check_flux(QM)
    H = float(H)
    hs, hst = fr.h_star(material), fr.h_start(material)
    if not (hs * (1 - 1e-12) <= H <= hst * (1 + 1e-12)):
        raise ValueError(
            f"thickness H = {H * 1e3:.6g} mm must lie in [h*, h_start] = [{hs * 1e3:.6g}, {hst * 1e3:.6g}] mm "
            "for the inviscid family"
        )
    H = min(max(H, hs), hst)
    us = float(fr.u_steady(material, H))
    return InviscidChannel(QM=q, H=H, W=q / (material.rho * H * us), u=us, W_levee=_levee_width(material, H))




def inviscid_section(material: Material, ch: InviscidChannel, nz: int = 60, lam: float = None, n_levee: int = 120,
                     n_channel: int = 50) -> dict:
    """Cross-section of an inviscid channel: plug velocity with contact discontinuities (fig. 3.7)."""
    lev = minimal_levee(material, ch.H, n=n_levee)
    yc = np.linspace(-ch.W / 2, ch.W / 2, n_channel)
    y = np.concatenate([-ch.W / 2 - lev.s[::-1], yc, ch.W / 2 + lev.s])
    h = np.concatenate([lev.h[::-1], np.full(yc.size, ch.H), lev.h])
    ub = np.concatenate([np.zeros(lev.s.size), np.full(yc.size, ch.u), np.zeros(lev.s.size)])
    z = np.linspace(0.0, ch.H, nz)
    U = reconstruct_velocity(ub[None, :], h[None, :], z[:, None], lam)
    return {"y": y, "h": h, "z": z, "u": U, "u_bar": ub, "W_total": ch.W_total}
