"""Independent check of the steady channel: scipy ``solve_bvp`` of (3.5)-(3.8).

This does not use the semi-analytic construction of :mod:`.steady` (no
matching condition, no log gap, no quadrature): the boundary-value problem
(3.5)-(3.8) is solved directly on the half channel, with the thickness H and
the width W as unknown parameters and the basal friction of
:func:`thesislib.friction.mu_basal`.  The chapter 3 notebook and the test suite
both compare :func:`thesislib.channel.steady_channel` against it.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import integrate

from .. import friction as fr
from ..materials import Material


def direct_bvp(material: Material, fluxes, H0: float, W0: float, tol: float = 1e-6) -> list:
    """solve_bvp of (3.5)-(3.8) on the half channel s = yhat/(W/2) in [0, 1], continued in Q_M.

    Unknowns u, p = du/dyhat and q = int_0^yhat u, with u' = (W/2) p,
    p' = (W/2) K (mu_b(H, Fr) - tan zeta) (3.5), q' = (W/2) u; boundary conditions
    u(0) = p(0) = q(0) = 0 (3.6)-(3.7), p(1) = 0 (symmetry) and 2 rho H q(1) = Q_M (3.8).
    The first flux starts from H0, W0 [m] and a smooth guess; each next flux from the
    previous solution.  Returns one ``scipy`` result per flux (``.p = [H, W]``,
    ``.sol(s)``, ``.status`` 0 when converged).
    """
    nu = fr.nu(material)
    g, cz, tz, rho = material.g, math.cos(material.zeta), material.tan_zeta, material.rho
    s = np.linspace(0, 1, 400)
    umax = float(fr.u_steady(material, H0))
    u = umax * np.sin(0.5 * np.pi * np.minimum(1.5 * s, 1)) ** 2
    Y = np.vstack([u, np.gradient(u, s) / (W0 / 2), integrate.cumulative_trapezoid(u, s, initial=0) * W0 / 2])
    x, p = s, [H0, W0]
    out = []
    for Q in np.atleast_1d(np.asarray(fluxes, dtype=float)):

        def f(s, Y, p):
            H, W = p
            Fr = np.abs(Y[0]) / np.sqrt(g * H * cz)
            return np.vstack(
                [W / 2 * Y[1],
                 W / 2 * 2 * g * cz / (nu * np.sqrt(H)) * (fr.mu_basal(H, Fr, material) - tz),
                 W / 2 * Y[0]]
            )

        def bc(Ya, Yb, p, Q=Q):
            return np.array([Ya[0], Ya[1], Ya[2], Yb[1], 2 * rho * p[0] * Yb[2] - Q])

        r = integrate.solve_bvp(f, bc, x, Y, p=p, tol=tol, max_nodes=100000)
        out.append(r)
        if r.status != 0:
            break
        x = np.linspace(0, 1, 600)
        Y, p = r.sol(x), r.p
    return out
