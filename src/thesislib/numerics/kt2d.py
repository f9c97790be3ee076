r"""2-D Kurganov-Tadmor (2000) kernels for the depth-averaged avalanche equations.

Conserved fields U = (h, m, n) = (h, hu, hv) on a uniform grid, x (index i,
downslope) by y (index j, cross-slope), stored with two ghost cells on every
side (arrays of shape (nx + 4, ny + 4)).  One stage of the scheme is

    1. :func:`fill_ghosts`     zero-gradient extrapolation (outflow) on all sides;
    2. :func:`primitives`      u, v, c = sqrt(g cos h), h^{3/2}, at-rest flags, and
                               per-row maxima of |u| + c, |v| + c and h for the step;
    3. :func:`face_fluxes`     KT convective fluxes minus the viscous fluxes
                               nu h^{3/2} (symmetric strain rate, ch. 3 eqs 2.3-2.4),
                               on every x-face and y-face (each cell's limited slopes
                               computed once per direction and used by both of its faces);
    4. :func:`update`          flux divergence, gravity, inflow source, the SSP-RK2
                               combination, the wet/dry threshold and the friction
                               projection (see :mod:`.core`).

Each kernel runs ``prange`` over rows i with a serial inner loop over j, and
writes each output element from exactly one iteration, so results are
bit-for-bit repeatable for any thread count (no parallel reductions: the
per-row maxima are reduced serially by the caller).

Viscous fluxes on an x-face (i+1/2, j), with c_f = nu * face_coef(h_i^{3/2}, h_{i+1}^{3/2}):
    P_m = c_f (u_{i+1} - u_i)/dx,
    P_n = c_f (1/2) [(u_{i,j+1} - u_{i,j-1} + u_{i+1,j+1} - u_{i+1,j-1})/(4 dy) + (v_{i+1} - v_i)/dx]
and symmetrically on y-faces.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .core import (face_coef, face_speeds, gt_max, kt_flux, limited_slope, project_cell, rest_flag, rest_is_fixed,
                   same_bits, ssp_combine)

G = 2  # ghost cells per side

_opts = dict(cache=True, error_model="numpy", boundscheck=False)


@nb.njit(**_opts)
def fill_ghosts(h, m, n):
    """Zero-gradient (extrapolation) ghost cells on all four sides."""
    NX, NY = h.shape
    for a in (h, m, n):
        for i in range(G, NX - G):
            for g in range(G):
                a[i, g] = a[i, G]
                a[i, NY - 1 - g] = a[i, NY - 1 - G]
        for g in range(G):
            for j in range(NY):
                a[g, j] = a[G, j]
                a[NX - 1 - g, j] = a[NX - 1 - G, j]


@nb.njit(inline="always", **_opts)
def _prims_cells(h, m, n, h_dry, sqrt_gc, u, v, c, h15, st):
    """u, v (zero below h_dry), c = sqrt(g cos h), h^{3/2} and the rest flag of the cells of 1-D
    views of the fields (a row, or a segment of one).  The loop runs over the views' own length:
    LLVM vectorises it so, and not over a range j0 <= j < j1 of a 2-D array (4 times slower)."""
    for j in range(h.shape[0]):
        hh = h[j]
        wet = hh > h_dry
        inv = 1.0 / (hh if wet else 1.0)
        if not wet:
            inv = 0.0
        mm = m[j]
        nn = n[j]
        sq = math.sqrt(hh if hh > 0.0 else 0.0)
        u[j] = mm * inv
        v[j] = nn * inv
        c[j] = sqrt_gc * sq
        h15[j] = hh * sq
        st[j] = rest_flag(hh, mm == 0.0 and nn == 0.0, h_dry)


@nb.njit(inline="always", **_opts)
def _prims_seg(i, j0, j1, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st):
    """:func:`_prims_cells` of the cells j0 <= j < j1 of padded row i."""
    _prims_cells(h[i, j0:j1], m[i, j0:j1], n[i, j0:j1], h_dry, sqrt_gc, u[i, j0:j1], v[i, j0:j1], c[i, j0:j1],
                 h15[i, j0:j1], st[i, j0:j1])


@nb.njit(**_opts)
def _prims_row(i, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, rowmax):
    """:func:`_prims_cells` of every cell of padded row i, then rowmax[i] = (max |u| + c,
    max |v| + c, max h) over its interior cells (zeros in a ghost row), folded from the stored
    values into four accumulators each (:func:`.core.gt_max`: the bits of one fold in cell order;
    the loop of the primitives alone runs twice as fast as with the fold in it)."""
    NX, NY = h.shape
    _prims_cells(h[i], m[i], n[i], h_dry, sqrt_gc, u[i], v[i], c[i], h15[i], st[i])
    a0 = a1 = a2 = a3 = 0.0
    b0 = b1 = b2 = b3 = 0.0
    q0 = q1 = q2 = q3 = 0.0
    if i >= G and i < NX - G:
        j = G
        while j + 4 <= NY - G:
            a0 = gt_max(a0, abs(u[i, j]) + c[i, j])
            a1 = gt_max(a1, abs(u[i, j + 1]) + c[i, j + 1])
            a2 = gt_max(a2, abs(u[i, j + 2]) + c[i, j + 2])
            a3 = gt_max(a3, abs(u[i, j + 3]) + c[i, j + 3])
            b0 = gt_max(b0, abs(v[i, j]) + c[i, j])
            b1 = gt_max(b1, abs(v[i, j + 1]) + c[i, j + 1])
            b2 = gt_max(b2, abs(v[i, j + 2]) + c[i, j + 2])
            b3 = gt_max(b3, abs(v[i, j + 3]) + c[i, j + 3])
            q0 = gt_max(q0, h[i, j])
            q1 = gt_max(q1, h[i, j + 1])
            q2 = gt_max(q2, h[i, j + 2])
            q3 = gt_max(q3, h[i, j + 3])
            j += 4
        while j < NY - G:
            a0 = gt_max(a0, abs(u[i, j]) + c[i, j])
            b0 = gt_max(b0, abs(v[i, j]) + c[i, j])
            q0 = gt_max(q0, h[i, j])
            j += 1
    rowmax[i, 0] = gt_max(gt_max(a0, a1), gt_max(a2, a3))
    rowmax[i, 1] = gt_max(gt_max(b0, b1), gt_max(b2, b3))
    rowmax[i, 2] = gt_max(gt_max(q0, q1), gt_max(q2, q3))


@nb.njit(**_opts)
def _flux_row(i, jlo, jhi, ylo, yhi, carry, S, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy,
              FXh, FXm, FXn, FYh, FYm, FYn):
    """Faces of padded row i: the x-faces to row i + 1 in the columns jlo <= j < jhi and, in an
    interior row, the y-faces between columns j and j + 1 for ylo <= j < yhi.

    Each cell's limited slopes are computed once per direction (the same operations on the same
    values as one computation per face, so the same bits): ``S[0:3, j]`` (h, u, v) holds on return
    the x-slopes of row i + 1 in the columns jlo <= j < jhi, and with ``carry`` it holds on entry
    those of row i (a previous call for row i - 1 over the same columns); along the row, the y-slope
    of the right cell of a face is carried to the next face, whose left cell it is."""
    NX, NY = h.shape
    nx = NX - 2 * G
    visc = nu > 0.0
    idx = 1.0 / dx
    idy = 1.0 / dy
    q4dx = 0.25 / dx
    q4dy = 0.25 / dy
    # ---- x-faces between rows i and i + 1
    for j in range(jlo, jhi):
        h0 = h[i, j]
        h1 = h[i + 1, j]
        u0 = u[i, j]
        u1 = u[i + 1, j]
        v0 = v[i, j]
        v1 = v[i + 1, j]
        if carry:
            sh0 = S[0, j]
            su0 = S[1, j]
            sv0 = S[2, j]
        else:
            sh0 = limited_slope(h[i - 1, j], h0, h1, theta)
            su0 = limited_slope(u[i - 1, j], u0, u1, theta)
            sv0 = limited_slope(v[i - 1, j], v0, v1, theta)
        sh1 = limited_slope(h0, h1, h[i + 2, j], theta)
        su1 = limited_slope(u0, u1, u[i + 2, j], theta)
        sv1 = limited_slope(v0, v1, v[i + 2, j], theta)
        S[0, j] = sh1
        S[1, j] = su1
        S[2, j] = sv1
        hL = h0 + 0.5 * sh0
        uL = u0 + 0.5 * su0
        vL = v0 + 0.5 * sv0
        hR = h1 - 0.5 * sh1
        uR = u1 - 0.5 * su1
        vR = v1 - 0.5 * sv1
        aL = abs(u0) + c[i, j]
        aR = abs(u1) + c[i + 1, j]
        a = aL if aL > aR else aR
        am, ah = face_speeds(a, st[i, j], st[i + 1, j], u0, u1, u0 * u0 + v0 * v0, u1 * u1 + v1 * v1, c[i, j],
                             c[i + 1, j], rules)
        fh, fm, fn = kt_flux(hL, uL, vL, hR, uR, vR, am, ah, half_gc)
        if visc:
            cf = nu * face_coef(h15[i, j], h15[i + 1, j])
            ux = (u1 - u0) * idx
            vx = (v1 - v0) * idx
            uy = (u[i, j + 1] - u[i, j - 1] + u[i + 1, j + 1] - u[i + 1, j - 1]) * q4dy
            fm -= cf * ux
            fn -= cf * 0.5 * (uy + vx)
        FXh[i - 1, j - G] = fh
        FXm[i - 1, j - G] = fm
        FXn[i - 1, j - G] = fn
    # ---- y-faces within row i
    if i >= G and i < nx + G and 1 <= ylo < yhi:  # (ylo >= 1: the unsigned index j - 1 below)
        j = ylo
        th = limited_slope(h[i, j - 1], h[i, j], h[i, j + 1], theta)
        tu = limited_slope(u[i, j - 1], u[i, j], u[i, j + 1], theta)
        tv = limited_slope(v[i, j - 1], v[i, j], v[i, j + 1], theta)
        # unsigned column indices: with a run-time first column (the active set's runs) the signed ones
        # carry numba's negative-index wraparound into every load and store, and the loop ran 1.5 times
        # slower (docs/performance.md, section 4); the same indices, so the same values
        one = np.uint64(1)
        two = np.uint64(2)
        for jj in range(ylo, yhi):
            j = np.uint64(jj)
            j1 = j + one
            j2 = j + two
            jm = j - one
            h0 = h[i, j]
            h1 = h[i, j1]
            u0 = u[i, j]
            u1 = u[i, j1]
            v0 = v[i, j]
            v1 = v[i, j1]
            hL = h0 + 0.5 * th
            uL = u0 + 0.5 * tu
            vL = v0 + 0.5 * tv
            th = limited_slope(h0, h1, h[i, j2], theta)
            tu = limited_slope(u0, u1, u[i, j2], theta)
            tv = limited_slope(v0, v1, v[i, j2], theta)
            hR = h1 - 0.5 * th
            uR = u1 - 0.5 * tu
            vR = v1 - 0.5 * tv
            aL = abs(v0) + c[i, j]
            aR = abs(v1) + c[i, j1]
            a = aL if aL > aR else aR
            am, ah = face_speeds(a, st[i, j], st[i, j1], v0, v1, u0 * u0 + v0 * v0, u1 * u1 + v1 * v1, c[i, j],
                                 c[i, j1], rules)
            # normal velocity v, tangential u
            fh, fn, fm = kt_flux(hL, vL, uL, hR, vR, uR, am, ah, half_gc)
            if visc:
                cf = nu * face_coef(h15[i, j], h15[i, j1])
                vy = (v1 - v0) * idy
                uy = (u1 - u0) * idy
                vx = (v[i + 1, j] - v[i - 1, j] + v[i + 1, j1] - v[i - 1, j1]) * q4dx
                fn -= cf * vy
                fm -= cf * 0.5 * (uy + vx)
            FYh[i - G, jm] = fh
            FYm[i - G, jm] = fm
            FYn[i - G, jm] = fn


#: rows of one chunk of the parallel face-flux kernel (the x-slopes are carried from row to row
#: within a chunk and computed afresh at its first row)
FLUX_CHUNK = 16


@nb.njit(**_opts)
def _flux_rows(i0, i1, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy, FXh, FXm, FXn, FYh, FYm, FYn):
    """:func:`_flux_row` for the padded rows i0 <= i < i1 over every column, the x-slopes carried."""
    NY = h.shape[1]
    S = np.empty((3, NY))
    for i in range(i0, i1):
        _flux_row(i, G, NY - G, 1, NY - G, i > i0, S, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy,
                  FXh, FXm, FXn, FYh, FYm, FYn)


@nb.njit(**_opts)
def _update_row(i, jlo, jhi, track, tcol, bi, chg, fix, h0, m0, n0, h, m, n, u, v, c, FXh, FXm, FXn, FYh, FYm, FYn,
                src, qsrc, a0, a1, dt, dx, dy, g_sin, gc, h_dry, law, p, ho, mo, no):
    """The cells jlo <= j < jhi of padded interior row i.  With ``track`` (the active set,
    :func:`update_tiles`), the tile (bi, tcol[j - G]) of a cell is marked changed (``chg`` = 1)
    when its output differs from its stage input, and not fixed (``fix`` = 0) unless it is a
    fixed point of every later stage with the same stencil inputs."""
    idx = 1.0 / dx
    idy = 1.0 / dy
    tau_gc = a1 * dt * gc
    ii = i - G  # interior row
    for j in range(jlo, jhi):
        J = j - G
        rh = -(FXh[i - 1, J] - FXh[i - 2, J]) * idx - (FYh[ii, j - 1] - FYh[ii, j - 2]) * idy + qsrc * src[ii, J]
        rm = -(FXm[i - 1, J] - FXm[i - 2, J]) * idx - (FYm[ii, j - 1] - FYm[ii, j - 2]) * idy + g_sin * h[i, j]
        rn = -(FXn[i - 1, J] - FXn[i - 2, J]) * idx - (FYn[ii, j - 1] - FYn[ii, j - 2]) * idy
        hn = ssp_combine(a0, h0[i, j], a1, h[i, j], dt, rh)
        mq = ssp_combine(a0, m0[i, j], a1, m[i, j], dt, rm)
        nq = ssp_combine(a0, n0[i, j], a1, n[i, j], dt, rn)
        uu = u[i, j]
        vv = v[i, j]
        mq, nq = project_cell(law, p, tau_gc, h_dry, hn, mq, nq, math.sqrt(mq * mq + nq * nq),
                              math.sqrt(uu * uu + vv * vv), c[i, j], m[i, j] == 0.0 and n[i, j] == 0.0)
        if track:
            hs = h[i, j]
            ms = m[i, j]
            ns = n[i, j]
            bj = tcol[J]
            if not (same_bits(hn, hs) and same_bits(mq, ms) and same_bits(nq, ns)):
                chg[bi, bj] = 1
                fix[bi, bj] = 0
            elif fix[bi, bj] and not (
                    # the stage left the cell as it was; it does so in every later stage with the same
                    # stencil (core.rest_is_fixed), given U0 = U on the cell (stage 2) and no source
                    same_bits(h0[i, j], hs) and same_bits(m0[i, j], ms) and same_bits(n0[i, j], ns)
                    and src[ii, J] == 0.0 and rest_is_fixed(law, p, gc, h_dry, hs, ms, ns, rh, rm, rn)):
                fix[bi, bj] = 0
        ho[i, j] = hn
        mo[i, j] = mq
        no[i, j] = nq


# ---------------------------------------------------------------------------
# drivers: a parallel (prange over rows) and a serial variant of each kernel.
# Both run the same row kernels, so they give identical results; the serial
# one avoids the thread start-up cost on small grids.
@nb.njit(parallel=True, **_opts)
def primitives(i1, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, rowmax):
    """Velocities (zero below h_dry), wave speed, h^{3/2}, at-rest flag, row maxima of the padded rows
    0 <= i < i1 (``i1`` = h.shape[0]: every row; the other rows are left as they are).

    rowmax[i, 0] = max_j(|u| + c), rowmax[i, 1] = max_j(|v| + c), rowmax[i, 2] = max_j h
    over interior cells of padded row i."""
    for i in nb.prange(i1):
        _prims_row(i, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, rowmax)


@nb.njit(**_opts)
def primitives_serial(i1, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, rowmax):
    for i in range(i1):
        _prims_row(i, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, rowmax)


@nb.njit(parallel=True, **_opts)
def face_fluxes(i1, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy, FXh, FXm, FXn, FYh, FYm, FYn):
    """Total (convective minus viscous) fluxes on every face of the padded rows 1 <= i < i1
    (``i1`` = nx + 2 = h.shape[0] - 2: every face; a smaller ``i1`` leaves the other faces as they are).

    FX*[i - 1, j - G] is the flux through the face between padded cells (i, j)
    and (i + 1, j), i = 1 .. nx + 1; FY*[i - G, j - 1] the flux between (i, j)
    and (i, j + 1), j = 1 .. ny + 1."""
    for k in nb.prange((i1 - 1 + FLUX_CHUNK - 1) // FLUX_CHUNK):
        lo = 1 + k * FLUX_CHUNK
        _flux_rows(lo, min(lo + FLUX_CHUNK, i1), h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy,
                   FXh, FXm, FXn, FYh, FYm, FYn)


@nb.njit(**_opts)
def face_fluxes_serial(i1, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy, FXh, FXm, FXn, FYh, FYm, FYn):
    _flux_rows(1, i1, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy, FXh, FXm, FXn, FYh, FYm, FYn)


@nb.njit(parallel=True, **_opts)
def update(h0, m0, n0, h, m, n, u, v, c, FXh, FXm, FXn, FYh, FYm, FYn,
           src, qsrc, a0, a1, dt, dx, dy, g_sin, gc, h_dry, law, p, ho, mo, no):
    """One SSP-RK2 stage: U_out = a0 U0 + a1 (U + dt L(U)), then threshold and friction.

    L(U) is the flux divergence plus gravity g sin(zeta) h (downslope) plus the
    inflow ``qsrc * src`` (mass only).  Friction acts over tau = a1 dt with the
    coefficient from the stage-start state (U): mu_start(h) for a cell at rest,
    mu_b(h, Fr) otherwise (see :mod:`.core`).  Interior cells only."""
    notc = np.zeros(1, dtype=np.int64)  # the active-set arguments of _update_row, unused here
    nofl = np.zeros((1, 1), dtype=np.uint8)
    for i in nb.prange(G, h.shape[0] - G):
        _update_row(i, G, h.shape[1] - G, False, notc, 0, nofl, nofl, h0, m0, n0, h, m, n, u, v, c,
                    FXh, FXm, FXn, FYh, FYm, FYn, src, qsrc, a0, a1, dt, dx, dy, g_sin, gc, h_dry, law, p, ho, mo, no)


@nb.njit(**_opts)
def update_serial(h0, m0, n0, h, m, n, u, v, c, FXh, FXm, FXn, FYh, FYm, FYn,
                  src, qsrc, a0, a1, dt, dx, dy, g_sin, gc, h_dry, law, p, ho, mo, no):
    notc = np.zeros(1, dtype=np.int64)
    nofl = np.zeros((1, 1), dtype=np.uint8)
    for i in range(G, h.shape[0] - G):
        _update_row(i, G, h.shape[1] - G, False, notc, 0, nofl, nofl, h0, m0, n0, h, m, n, u, v, c,
                    FXh, FXm, FXn, FYh, FYm, FYn, src, qsrc, a0, a1, dt, dx, dy, g_sin, gc, h_dry, law, p, ho, mo, no)


# ---------------------------------------------------------------------------
# the active set (numerics.driver, "Active set"): the same row kernels on runs of tiles.
# ``runs[r]`` = (i0, i1, j0, j1): the interior cells i0 <= i < i1, j0 <= j < j1 of a run of
# consecutive computed tiles of one tile row (maximal: the tile left of it is not computed);
# ``cedge``: the first column of every tile column (and ny); ``trow``/``tcol``: the tile row of
# each row and the tile column of each column; ``comp[bi, bj]``: tile (bi, bj) is computed.
@nb.njit(**_opts)
def _flux_run(r, runs, cedge, trow, tcol, comp, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy,
              FXh, FXm, FXn, FYh, FYm, FYn):
    """The faces that the cells of run r need, each face computed by exactly one run: below each
    of its rows and right of each of its columns (the faces its tiles own), left of its first
    column (the tile there is not computed), and above its first row where the tile above is
    not computed."""
    i0 = runs[r, 0] + G
    i1 = runs[r, 1] + G
    j0 = runs[r, 2] + G
    j1 = runs[r, 3] + G
    bi = trow[runs[r, 0]]
    S = np.empty((3, h.shape[1]))
    for bj in range(tcol[runs[r, 2]], tcol[runs[r, 3] - 1] + 1):
        if bi == 0 or comp[bi - 1, bj] == 0:
            _flux_row(i0 - 1, cedge[bj] + G, cedge[bj + 1] + G, j0, j0, False, S, h, u, v, c, h15, st, rules, theta,
                      half_gc, nu, dx, dy, FXh, FXm, FXn, FYh, FYm, FYn)
    for i in range(i0, i1):
        _flux_row(i, j0, j1, j0 - 1, j1, i > i0, S, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy,
                  FXh, FXm, FXn, FYh, FYm, FYn)


@nb.njit(parallel=True, **_opts)
def face_fluxes_tiles(runs, cedge, trow, tcol, comp, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy,
                      FXh, FXm, FXn, FYh, FYm, FYn):
    """:func:`face_fluxes` on the faces that the runs of computed tiles need (:func:`_flux_run`);
    the other faces keep their values."""
    for r in nb.prange(runs.shape[0]):
        _flux_run(r, runs, cedge, trow, tcol, comp, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy,
                  FXh, FXm, FXn, FYh, FYm, FYn)


@nb.njit(**_opts)
def face_fluxes_tiles_serial(runs, cedge, trow, tcol, comp, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx,
                             dy, FXh, FXm, FXn, FYh, FYm, FYn):
    for r in range(runs.shape[0]):
        _flux_run(r, runs, cedge, trow, tcol, comp, h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy,
                  FXh, FXm, FXn, FYh, FYm, FYn)


@nb.njit(inline="always", **_opts)
def _fold_columns(ca, cb, cq, h, u, v, c):
    """ca[j] <- gt_max(ca[j], |u[j]| + c[j]), cb with |v| + c, cq with h: column maxima of 1-D
    views, updated by one row (an elementwise loop over the views, which LLVM vectorises)."""
    for j in range(h.shape[0]):
        cc = c[j]
        ca[j] = gt_max(ca[j], abs(u[j]) + cc)
        cb[j] = gt_max(cb[j], abs(v[j]) + cc)
        cq[j] = gt_max(cq[j], h[j])


@nb.njit(**_opts)
def _prims_run(r, runs, cedge, trow, tcol, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, tmax):
    """:func:`_prims_seg` of the rows of run r, then tmax[bi, bj] = (max |u| + c, max |v| + c,
    max h) of each of its tiles: the column maxima over the run's rows (:func:`_fold_columns`),
    then those of each tile's columns (:func:`.core.gt_max` from +0.0 throughout: the bits of the
    row maxima of :func:`primitives` over the same cells, whatever the grouping)."""
    i0 = runs[r, 0] + G
    i1 = runs[r, 1] + G
    j0 = runs[r, 2] + G
    j1 = runs[r, 3] + G
    acc = np.zeros((3, j1 - j0))
    ca, cb, cq = acc[0], acc[1], acc[2]
    for i in range(i0, i1):
        _prims_seg(i, j0, j1, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st)
        _fold_columns(ca, cb, cq, h[i, j0:j1], u[i, j0:j1], v[i, j0:j1], c[i, j0:j1])
    bi = trow[runs[r, 0]]
    for bj in range(tcol[runs[r, 2]], tcol[runs[r, 3] - 1] + 1):
        a = 0.0
        b = 0.0
        q = 0.0
        for k in range(cedge[bj] + G - j0, cedge[bj + 1] + G - j0):
            a = gt_max(a, ca[k])
            b = gt_max(b, cb[k])
            q = gt_max(q, cq[k])
        tmax[bi, bj, 0] = a
        tmax[bi, bj, 1] = b
        tmax[bi, bj, 2] = q


@nb.njit(**_opts)
def _prims_frame(h, m, n, h_dry, sqrt_gc, u, v, c, h15, st):
    """:func:`_prims_cells` of the ghost cells (the frame of G cells around the interior)."""
    NX, NY = h.shape
    k = slice(G, NX - G)
    for g in range(G):
        for i in (g, NX - 1 - g):  # a ghost row
            _prims_cells(h[i], m[i], n[i], h_dry, sqrt_gc, u[i], v[i], c[i], h15[i], st[i])
        for j in (g, NY - 1 - g):  # a ghost column of the interior rows
            _prims_cells(h[k, j], m[k, j], n[k, j], h_dry, sqrt_gc, u[k, j], v[k, j], c[k, j], h15[k, j], st[k, j])


@nb.njit(parallel=True, **_opts)
def primitives_tiles(runs, cedge, trow, tcol, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, tmax):
    """:func:`primitives` on the ghost cells and the cells of the runs of tiles, with the maxima
    per tile (:func:`_prims_run`) instead of per row; the other cells and tiles keep their values
    (the driver's ``_dirty``: those of the same state)."""
    _prims_frame(h, m, n, h_dry, sqrt_gc, u, v, c, h15, st)
    for r in nb.prange(runs.shape[0]):
        _prims_run(r, runs, cedge, trow, tcol, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, tmax)


@nb.njit(**_opts)
def primitives_tiles_serial(runs, cedge, trow, tcol, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, tmax):
    _prims_frame(h, m, n, h_dry, sqrt_gc, u, v, c, h15, st)
    for r in range(runs.shape[0]):
        _prims_run(r, runs, cedge, trow, tcol, h, m, n, h_dry, sqrt_gc, u, v, c, h15, st, tmax)


@nb.njit(parallel=True, **_opts)
def update_tiles(runs, trow, tcol, chg, fix, h0, m0, n0, h, m, n, u, v, c, FXh, FXm, FXn, FYh, FYm, FYn,
                 src, qsrc, a0, a1, dt, dx, dy, g_sin, gc, h_dry, law, p, ho, mo, no):
    """:func:`update` on the cells of the runs of computed tiles, with the tiles' flags (``chg``:
    some cell's output differs from its stage input, bit for bit; ``fix``, to be 1 on entry:
    every cell is a fixed point of every later stage with the same stencil inputs)."""
    for r in nb.prange(runs.shape[0]):
        bi = trow[runs[r, 0]]
        for i in range(runs[r, 0] + G, runs[r, 1] + G):
            _update_row(i, runs[r, 2] + G, runs[r, 3] + G, True, tcol, bi, chg, fix, h0, m0, n0, h, m, n, u, v, c,
                        FXh, FXm, FXn, FYh, FYm, FYn, src, qsrc, a0, a1, dt, dx, dy, g_sin, gc, h_dry, law, p,
                        ho, mo, no)


@nb.njit(**_opts)
def update_tiles_serial(runs, trow, tcol, chg, fix, h0, m0, n0, h, m, n, u, v, c, FXh, FXm, FXn, FYh, FYm, FYn,
                        src, qsrc, a0, a1, dt, dx, dy, g_sin, gc, h_dry, law, p, ho, mo, no):
    for r in range(runs.shape[0]):
        bi = trow[runs[r, 0]]
        for i in range(runs[r, 0] + G, runs[r, 1] + G):
            _update_row(i, runs[r, 2] + G, runs[r, 3] + G, True, tcol, bi, chg, fix, h0, m0, n0, h, m, n, u, v, c,
                        FXh, FXm, FXn, FYh, FYm, FYn, src, qsrc, a0, a1, dt, dx, dy, g_sin, gc, h_dry, law, p,
                        ho, mo, no)


def alloc(nx: int, ny: int) -> dict:
    """Work arrays for a padded nx x ny grid."""
    P = (nx + 2 * G, ny + 2 * G)
    w = {k: np.zeros(P) for k in ("u", "v", "c", "h15", "st")}
    w["rowmax"] = np.zeros((P[0], 3))
    for k in ("FXh", "FXm", "FXn"):
        w[k] = np.zeros((nx + 1, ny))
    for k in ("FYh", "FYm", "FYn"):
        w[k] = np.zeros((nx, ny + 1))
    return w
