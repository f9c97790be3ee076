r"""1-D kernels for scalar fields carried by the bulk flow of :mod:`.kt1d`.

The chapter-5 model transports the depth-averaged small-particle
concentration phi by the large-particle transport equation (ch. 5 eq. 3.7)

    (h phi)_t + (h u phi)_x - (h u G(phi))_x = 0,
    i.e.  (h phi)_t + (h u g(phi))_x = 0,   g(phi) = phi - G(phi),

with the segregation flux G of :mod:`thesislib.profiles` (quadratic
A phi (1 - phi), eq. 3.8, or Bagnold), and the red tracer field phi_R (6.3)-(6.4)
by the same equation.  For 0 <= A <= 1 the function g is increasing on [0, 1]
(g' = 1 - A + 2 A phi >= 0; Bagnold: g' = 5/3 (1 - (1 - phi)^{3/2}) >= 0) with
g(0) = 0 and g(1) = 1, so for a downslope mass flux every characteristic speed
u g'(phi) of the concentration is >= 0 and at most u g'(1) = u (1 + A), the
free-surface velocity (5/3 u for Bagnold).

Face flux (upwinded with the KT mass flux, as :func:`.core.kt_flux` does for
the tangential momentum)
    F^phi_{j+1/2} = F^h_{j+1/2} g(phi^{up}),  phi^{up} = phi^-_{j+1/2} if F^h >= 0 else phi^+_{j+1/2},
    phi^\pm the generalised-minmod reconstruction (:func:`.core.limited_slope`).
    Because g is monotone, this is the upwind (Godunov) flux of g for the
    given mass flux; it is consistent and conservative, and at the ends of the
    range g(0) = 0, g(1) = 1 pure regions stay pure.
Update (one SSP-RK2 stage, U_new = a0 U0 + a1 (U + dt L(U))) in increment form
    With the stage's new thickness h_new = a0 h0 + a1 (h - dt/dx [F^h]) and the
    conservative value (h phi)_new = a0 h0 phi0 + a1 (h phi - dt/dx [F^phi]),
    subtracting r h_new with the reference r = phi_j (the stage's own value):
        phi_new = r + {a0 h0 (phi0 - r) - a1 dt/dx [F^h (g(phi^up) - r)]} / h_new.
    This is algebraically the conservative update (the volume of small
    particles changes only by the boundary fluxes, to round-off), and with
    A = 0 a uniform phi gives g(phi^up) - r = 0 exactly, so it stays uniform
    bit for bit however h and u vary (passive advection).  h_new is computed
    here from the same mass fluxes, so the bulk kernels may overwrite h0 in
    place after this kernel has run.  The result is clipped to [0, 1] as a
    safeguard, and the clipped cells are counted: under the CFL condition on
    u (1 + A) the first-order update is a convex combination, and in the
    chapter-5 runs and tests the count stays zero (the scheme itself keeps the
    bounds).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from ..profiles import G_bagnold_k, G_quadratic_k
from .core import limited_slope

G = 2  # ghost cells per side, as in .kt1d
FLUX_QUADRATIC = 0
FLUX_BAGNOLD = 1
FLUXES = {"quadratic": FLUX_QUADRATIC, "bagnold": FLUX_BAGNOLD}
_opts = dict(cache=True, error_model="numpy", boundscheck=False)


@nb.njit(inline="always", cache=True)
def g_transport(phi, kind, A):
    """g(phi) = phi - G(phi): the concentration flux per unit mass flux."""
    if kind == FLUX_QUADRATIC:
        return phi - G_quadratic_k(phi, A)
    return phi - G_bagnold_k(phi)


@nb.njit(**_opts)
def fill_scalar_ghosts(phi, phi_in):
    """Inflow value ``phi_in`` in the upstream ghost cells, zero gradient (outflow) downstream."""
    NX = phi.shape[0]
    for g in range(G):
        phi[g] = phi_in
        phi[NX - 1 - g] = phi[NX - 1 - G]


@nb.njit(**_opts)
def scalar_fluxes(phi, Fh, theta, kind, A, Fp):
    """Fp[i - 1] = Fh[i - 1] g(phi^up) through the face between padded cells i and i + 1."""
    NX = phi.shape[0]
    nx = NX - 2 * G
    for i in range(1, nx + 2):
        p0 = phi[i]
        p1 = phi[i + 1]
        f = Fh[i - 1]
        if f >= 0.0:
            pu = p0 + 0.5 * limited_slope(phi[i - 1], p0, p1, theta)
        else:
            pu = p1 - 0.5 * limited_slope(p0, p1, phi[i + 2], theta)
        Fp[i - 1] = f * g_transport(pu, kind, A)


@nb.njit(**_opts)
def scalar_update(h0, phi0, h, phi, Fh, Fp, a0, a1, dt, dx, h_dry, phin):
    """One SSP-RK2 stage of phi in increment form (module doc); writes the interior of phin and
    returns the number of cells whose value had to be clipped to [0, 1]."""
    NX = phi.shape[0]
    nx = NX - 2 * G
    lam = dt / dx
    nclip = 0
    for i in range(G, nx + G):
        r = phi[i]
        dR = Fp[i - 1] - Fh[i - 1] * r
        dL = Fp[i - 2] - Fh[i - 2] * r
        hn = a0 * h0[i] + a1 * (h[i] - lam * (Fh[i - 1] - Fh[i - 2]))
        num = a0 * h0[i] * (phi0[i] - r) - a1 * lam * (dR - dL)
        if hn > h_dry:
            v = r + num / hn
        else:
            v = r
        if v < 0.0:
            v = 0.0
            nclip += 1
        elif v > 1.0:
            v = 1.0
            nclip += 1
        phin[i] = v
    return nclip


@nb.njit(**_opts)
def max_abs_interior(u):
    """max |u| over the interior cells."""
    NX = u.shape[0]
    m = 0.0
    for i in range(G, NX - G):
        a = abs(u[i])
        if a > m:
            m = a
    return m


@nb.njit(**_opts)
def surface_velocity(xp, h, m, dx, h_dry, ratio, out):
    """u_s = ratio * u at positions xp (linear interpolation between cell centres of the
    padded arrays; the ghost cells give the boundary values); NaN outside [0, nx dx]."""
    NX = h.shape[0]
    L = (NX - 2 * G) * dx
    for k in range(xp.size):
        x = xp[k]
        if not (x >= 0.0 and x <= L):
            out[k] = math.nan
            continue
        r = x / dx - 0.5 + G
        i = int(math.floor(r))
        w = r - i
        ua = m[i] / h[i] if h[i] > h_dry else 0.0
        ub = m[i + 1] / h[i + 1] if h[i + 1] > h_dry else 0.0
        out[k] = ratio * ((1.0 - w) * ua + w * ub)


def alloc(nx: int) -> dict:
    return {"Fp": np.zeros(nx + 1), "FpR": np.zeros(nx + 1)}
