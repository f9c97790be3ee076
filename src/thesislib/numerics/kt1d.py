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

from .core import (cell_params, face_coef, face_speeds, gt_max, kt_flux, limited_slope, project_cell, rest_flag,
                   ssp_combine)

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


@nb.njit(inline="always", cache=True)
def cell_primitives(hh, mm, h_dry, sqrt_gc):
    """(u, c, h^{3/2}, rest flag) of one cell: u = m/h (zero at or below h_dry), c = sqrt(g cos(zeta) h)."""
    wet = hh > h_dry
    inv = 1.0 / (hh if wet else 1.0)
    if not wet:
        inv = 0.0
    uu = mm * inv
    sq = math.sqrt(hh if hh > 0.0 else 0.0)
    return uu, sqrt_gc * sq, hh * sq, rest_flag(hh, mm == 0.0, h_dry)


@nb.njit(inline="always", cache=True)
def fold_maxima(ax, um, hm, hh, uu, cc):
    """(max |u| + c, max |u|, max h) updated with one cell (:func:`gt_max`: exact, order-free)."""
    au = abs(uu)
    return gt_max(ax, au + cc), gt_max(um, au), gt_max(hm, hh)


@nb.njit(**_opts)
def primitives_range(i0, i1, h, m, h_dry, sqrt_gc, u, c, h15, st, out):
    """:func:`cell_primitives` of the padded cells i0 <= i < i1 into u, c, h15, st;
    out = (max |u| + c, max |u|, max h) over those of them that are interior cells of h."""
    NX = h.shape[0]
    ax = 0.0
    um = 0.0
    hm = 0.0
    for i in range(i0, i1):
        hh = h[i]
        uu, cc, hq, sf = cell_primitives(hh, m[i], h_dry, sqrt_gc)
        u[i] = uu
        c[i] = cc
        h15[i] = hq
        st[i] = sf
        if i >= G and i < NX - G:
            ax, um, hm = fold_maxima(ax, um, hm, hh, uu, cc)
    out[0] = ax
    out[1] = um
    out[2] = hm


@nb.njit(**_opts)
def primitives(h, m, h_dry, sqrt_gc, u, c, h15, st, rowmax):
    """u (zero below h_dry), c, h^{3/2}, at-rest flags; rowmax = (max |u| + c, max |u|, max h)
    over the interior."""
    primitives_range(0, h.shape[0], h, m, h_dry, sqrt_gc, u, c, h15, st, rowmax)


#: cells per block of :func:`maxima_range`
MAXIMA_BLOCK = 256


@nb.njit(**_opts)
def maxima_range(i0, i1, h, m, h_dry, sqrt_gc, out):
    """out = (max |u| + c, max |u|, max h) over the padded cells i0 <= i < i1 (the maxima of
    :func:`primitives` without storing the primitives).  By blocks of :data:`MAXIMA_BLOCK` cells:
    |u| + c and |u| of :func:`cell_primitives` into two scratch rows (a loop LLVM vectorises; it
    does not vectorise a max reduction), then each maximum folded into four accumulators
    (:func:`gt_max`, so the same bits as one fold in cell order)."""
    sx = np.empty(MAXIMA_BLOCK)
    sa = np.empty(MAXIMA_BLOCK)
    a0 = a1 = a2 = a3 = 0.0
    u0 = u1 = u2 = u3 = 0.0
    q0 = q1 = q2 = q3 = 0.0
    for b in range(i0, i1, MAXIMA_BLOCK):
        n = min(MAXIMA_BLOCK, i1 - b)
        hs = h[b:b + n]
        ms = m[b:b + n]
        for k in range(n):
            uu, cc, _hq, _sf = cell_primitives(hs[k], ms[k], h_dry, sqrt_gc)
            au = abs(uu)
            sa[k] = au
            sx[k] = au + cc
        k = 0
        while k + 4 <= n:
            a0 = gt_max(a0, sx[k])
            a1 = gt_max(a1, sx[k + 1])
            a2 = gt_max(a2, sx[k + 2])
            a3 = gt_max(a3, sx[k + 3])
            u0 = gt_max(u0, sa[k])
            u1 = gt_max(u1, sa[k + 1])
            u2 = gt_max(u2, sa[k + 2])
            u3 = gt_max(u3, sa[k + 3])
            q0 = gt_max(q0, hs[k])
            q1 = gt_max(q1, hs[k + 1])
            q2 = gt_max(q2, hs[k + 2])
            q3 = gt_max(q3, hs[k + 3])
            k += 4
        while k < n:
            a0 = gt_max(a0, sx[k])
            u0 = gt_max(u0, sa[k])
            q0 = gt_max(q0, hs[k])
            k += 1
    out[0] = gt_max(gt_max(a0, a1), gt_max(a2, a3))
    out[1] = gt_max(gt_max(u0, u1), gt_max(u2, u3))
    out[2] = gt_max(gt_max(q0, q1), gt_max(q2, q3))


@nb.njit(**_opts)
def maxima(h, m, h_dry, sqrt_gc, out):
    """:func:`maxima_range` over the interior cells."""
    maxima_range(G, h.shape[0] - G, h, m, h_dry, sqrt_gc, out)


@nb.njit(parallel=True, **_opts)
def maxima_parallel(h, m, h_dry, sqrt_gc, out, nch):
    """:func:`maxima` with the interior split into ``nch`` chunks (one per thread; max is exact and
    order-free, so the result does not depend on the split)."""
    NX = h.shape[0]
    n = NX - 2 * G
    part = np.zeros((nch, 3))
    for k in nb.prange(nch):
        maxima_range(G + (n * k) // nch, G + (n * (k + 1)) // nch, h, m, h_dry, sqrt_gc, part[k])
    ax = 0.0
    um = 0.0
    hm = 0.0
    for k in range(nch):
        if part[k, 0] > ax:
            ax = part[k, 0]
        if part[k, 1] > um:
            um = part[k, 1]
        if part[k, 2] > hm:
            hm = part[k, 2]
    out[0] = ax
    out[1] = um
    out[2] = hm


@nb.njit(inline="always", **_opts)
def face_fluxes_range(i0, i1, h, u, c, h15, st, rules, theta, half_gc, nu, dx, Fh, Fm):
    """Fluxes F*[i - 1] through the face between padded cells i and i + 1, i0 <= i < i1.

    Inlined into its njit callers (``inline="always"``), so that the loop is compiled, and
    vectorised by LLVM, in the caller's context, e.g. over the scratch rows of
    :func:`.kt1d_scalars.stage_block` (a called kernel, or the body as a separate inlined
    per-face function, measured 20-30 % slower there)."""
    visc = nu > 0.0
    idx = 1.0 / dx
    for i in range(i0, i1):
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
def face_fluxes(h, u, c, h15, st, rules, theta, half_gc, nu, dx, Fh, Fm):
    """Fluxes F*[i - 1] through the face between padded cells i and i + 1, i = 1 .. nx + 1."""
    face_fluxes_range(1, h.shape[0] - 2 * G + 2, h, u, c, h15, st, rules, theta, half_gc, nu, dx, Fh, Fm)


@nb.njit(inline="always", cache=True)
def update_cell(h0i, m0i, hi, mi, ui, ci, FhL, FhR, FmL, FmR, sq, a0, a1, dt, idx, g_sin, tau_gc, h_dry, law, p):
    """One cell of an SSP-RK2 stage: (h, m) out from the start-of-step values (h0i, m0i), the stage
    values (hi, mi, ui, ci), the fluxes through its left and right faces and the mass source
    ``sq`` = qsrc * src (see :func:`update`)."""
    rh = -(FhR - FhL) * idx + sq
    rm = -(FmR - FmL) * idx + g_sin * hi
    hn = ssp_combine(a0, h0i, a1, hi, dt, rh)
    mq = ssp_combine(a0, m0i, a1, mi, dt, rm)
    mq, _nq = project_cell(law, p, tau_gc, h_dry, hn, mq, 0.0, math.sqrt(mq * mq), math.sqrt(ui * ui), ci,
                           mi == 0.0)
    return hn, mq


@nb.njit(**_opts)
def update(h0, m0, h, m, u, c, Fh, Fm, src, qsrc, a0, a1, dt, dx, g_sin, gc, h_dry, law, p, ho, mo):
    """One SSP-RK2 stage (see :func:`thesislib.numerics.kt2d.update`): :func:`.core.ssp_combine` of the
    flux divergence plus gravity and the source, then :func:`.core.project_cell` (:func:`update_cell`).
    ``p``: one packed friction row, or one row per padded cell (2-D; :func:`.core.cell_params`)."""
    NX = h.shape[0]
    nx = NX - 2 * G
    idx = 1.0 / dx
    tau_gc = a1 * dt * gc
    for i in range(G, nx + G):
        k = i - G  # interior index
        hn, mq = update_cell(h0[i], m0[i], h[i], m[i], u[i], c[i], Fh[i - 2], Fh[i - 1], Fm[i - 2], Fm[i - 1],
                             qsrc * src[k], a0, a1, dt, idx, g_sin, tau_gc, h_dry, law, cell_params(p, i))
        ho[i] = hn
        mo[i] = mq


def alloc(nx: int) -> dict:
    P = nx + 2 * G
    w = {k: np.zeros(P) for k in ("u", "c", "h15", "st")}
    w["rowmax"] = np.zeros(3)
    w["Fh"] = np.zeros(nx + 1)
    w["Fm"] = np.zeros(nx + 1)
    return w
