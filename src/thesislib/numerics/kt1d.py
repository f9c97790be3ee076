r"""1-D Kurganov-Tadmor (2000) kernels: the same point kernels as :mod:`.kt2d`.

Fields (h, m) = (h, hu) on a uniform grid with two ghost cells per side
(arrays of length nx + 4).  The 1-D roll-wave model and the axisymmetric
cone model build on these; a 2-D run that is uniform in y reproduces a 1-D
run bit for bit (tested), because both execute the same operations in the
same order.  Viscous flux: nu h^{3/2} du/dx (ch. 3 eq. 2.3 without y).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .core import cell_params, face_coef, face_speeds, kt_flux, limited_slope, project_cell, rest_flag, ssp_combine

G = 2
_opts = dict(cache=True, error_model="numpy", boundscheck=False)


@nb.njit(**_opts)
def fill_ghosts(h, m):
    """Zero-gradient (extrapolation) ghost cells at both ends."""
    NX = h.shape[0]
    for g in range(G):
        h[g] = h[G]
        m[g] = m[G]
        h[NX - 1 - g] = h[NX - 1 - G]
        m[NX - 1 - g] = m[NX - 1 - G]


@nb.njit(**_opts)
def primitives(h, m, h_dry, sqrt_gc, u, c, h15, st, rowmax):
    """u (zero below h_dry), c, h^{3/2}, at-rest flags; rowmax = (max |u| + c, 0, max h)."""
    NX = h.shape[0]
    ax = 0.0
    hm = 0.0
    for i in range(NX):
        hh = h[i]
        wet = hh > h_dry
        inv = 1.0 / (hh if wet else 1.0)
        if not wet:
            inv = 0.0
        mm = m[i]
        uu = mm * inv
        sq = math.sqrt(hh if hh > 0.0 else 0.0)
        cc = sqrt_gc * sq
        u[i] = uu
        c[i] = cc
        h15[i] = hh * sq
        st[i] = rest_flag(hh, mm == 0.0, h_dry)
        if i >= G and i < NX - G:
            sx = abs(uu) + cc
            if sx > ax:
                ax = sx
            if hh > hm:
                hm = hh
    rowmax[0] = ax
    rowmax[1] = 0.0
    rowmax[2] = hm


@nb.njit(**_opts)
def face_fluxes(h, u, c, h15, st, rules, theta, half_gc, nu, dx, Fh, Fm):
    """Fluxes F*[i - 1] through the face between padded cells i and i + 1, i = 1 .. nx + 1."""
    NX = h.shape[0]
    nx = NX - 2 * G
    visc = nu > 0.0
    idx = 1.0 / dx
    for i in range(1, nx + 2):
        h0 = h[i]
        h1 = h[i + 1]
        u0 = u[i]
        u1 = u[i + 1]
        hL = h0 + 0.5 * limited_slope(h[i - 1], h0, h1, theta)
        uL = u0 + 0.5 * limited_slope(u[i - 1], u0, u1, theta)
        hR = h1 - 0.5 * limited_slope(h0, h1, h[i + 2], theta)
        uR = u1 - 0.5 * limited_slope(u0, u1, u[i + 2], theta)
        aL = abs(u0) + c[i]
        aR = abs(u1) + c[i + 1]
        a = aL if aL > aR else aR
        am, ah = face_speeds(a, st[i], st[i + 1], u0, u1, u0 * u0, u1 * u1, c[i], c[i + 1], rules)
        fh, fm, _fn = kt_flux(hL, uL, 0.0, hR, uR, 0.0, am, ah, half_gc)
        if visc:
            cf = nu * face_coef(h15[i], h15[i + 1])
            fm -= cf * ((u1 - u0) * idx)
        Fh[i - 1] = fh
        Fm[i - 1] = fm


@nb.njit(**_opts)
def update(h0, m0, h, m, u, c, Fh, Fm, src, qsrc, a0, a1, dt, dx, g_sin, gc, h_dry, law, p, ho, mo):
    """One SSP-RK2 stage (see :func:`thesislib.numerics.kt2d.update`): :func:`.core.ssp_combine` of the
    flux divergence plus gravity and the source, then :func:`.core.project_cell`.  ``p``: one packed
    friction row, or one row per padded cell (2-D; :func:`.core.cell_params`)."""
    NX = h.shape[0]
    nx = NX - 2 * G
    idx = 1.0 / dx
    tau_gc = a1 * dt * gc
    for i in range(G, nx + G):
        k = i - G  # interior index
        rh = -(Fh[i - 1] - Fh[i - 2]) * idx + qsrc * src[k]
        rm = -(Fm[i - 1] - Fm[i - 2]) * idx + g_sin * h[i]
        hn = ssp_combine(a0, h0[i], a1, h[i], dt, rh)
        mq = ssp_combine(a0, m0[i], a1, m[i], dt, rm)
        uu = u[i]
        pi = cell_params(p, i)
        mq, _nq = project_cell(law, pi, tau_gc, h_dry, hn, mq, 0.0, math.sqrt(mq * mq), math.sqrt(uu * uu), c[i],
                               m[i] == 0.0)
        ho[i] = hn
        mo[i] = mq


def alloc(nx: int) -> dict:
    P = nx + 2 * G
    w = {k: np.zeros(P) for k in ("u", "c", "h15", "st")}
    w["rowmax"] = np.zeros(3)
    w["Fh"] = np.zeros(nx + 1)
    w["Fm"] = np.zeros(nx + 1)
    return w
