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
from .core import LAW_DYNAMIC, cell_params, limited_slope
from .kt1d import cell_primitives, face_fluxes_range, update_cell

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


@nb.njit(inline="always", cache=True)
def scalar_face_flux(phi, i, f, theta, kind, A):
    """f g(phi^up) through the face between padded cells i and i + 1 whose mass flux is f."""
    p0 = phi[i]
    p1 = phi[i + 1]
    if f >= 0.0:
        pu = p0 + 0.5 * limited_slope(phi[i - 1], p0, p1, theta)
    else:
        pu = p1 - 0.5 * limited_slope(p0, p1, phi[i + 2], theta)
    return f * g_transport(pu, kind, A)


@nb.njit(inline="always", cache=True)
def scalar_cell(h0i, phi0i, hi, r, FhL, FhR, FpL, FpR, a0, a1, lam, h_dry):
    """One cell of :func:`scalar_update` (increment form, module doc; r = the stage's own phi,
    lam = dt/dx, F*L and F*R the fluxes through its left and right faces); returns
    (phi_new clipped to [0, 1], 1 if it was clipped else 0)."""
    dR = FpR - FhR * r
    dL = FpL - FhL * r
    hn = a0 * h0i + a1 * (hi - lam * (FhR - FhL))
    num = a0 * h0i * (phi0i - r) - a1 * lam * (dR - dL)
    if hn > h_dry:
        v = r + num / hn
    else:
        v = r
    if v < 0.0:
        return 0.0, 1
    if v > 1.0:
        return 1.0, 1
    return v, 0


@nb.njit(**_opts)
def scalar_fluxes(phi, Fh, theta, kind, A, Fp):
    """Fp[i - 1] = Fh[i - 1] g(phi^up) through the face between padded cells i and i + 1."""
    NX = phi.shape[0]
    nx = NX - 2 * G
    for i in range(1, nx + 2):
        Fp[i - 1] = scalar_face_flux(phi, i, Fh[i - 1], theta, kind, A)


@nb.njit(**_opts)
def scalar_update(h0, phi0, h, phi, Fh, Fp, a0, a1, dt, dx, h_dry, phin):
    """One SSP-RK2 stage of phi in increment form (module doc); writes the interior of phin and
    returns the number of cells whose value had to be clipped to [0, 1]."""
    NX = phi.shape[0]
    nx = NX - 2 * G
    lam = dt / dx
    nclip = 0
    for i in range(G, nx + G):
        v, cl = scalar_cell(h0[i], phi0[i], h[i], phi[i], Fh[i - 2], Fh[i - 1], Fp[i - 2], Fp[i - 1], a0, a1, lam,
                            h_dry)
        nclip += cl
        phin[i] = v
    return nclip


BLOCK = 512  # cells per block of :func:`stage` (its SCRATCH_ROWS rows of scratch, ~50 kB, stay in the caches)
SCRATCH_ROWS = 12


@nb.njit(inline="always", cache=True)
def _block_scalar_faces(nf, pb, Fh, theta, kind, A, out):
    """out[k] = :func:`scalar_face_flux` of the block's face k (between block cells k + 1 and k + 2
    of ``pb``, whose mass flux is Fh[k]), 0 <= k < nf."""
    for k in range(nf):
        out[k] = scalar_face_flux(pb, k + 1, Fh[k], theta, kind, A)


@nb.njit(inline="always", cache=True)
def _block_scalar_cells(nb_, h0b, p0b, hb, pb, Fh, Fp, a0, a1, lam, h_dry, out):
    """out[k] = :func:`scalar_cell` of the block's cell k (padded block index k + G); returns the
    number of clipped values."""
    nclip = 0
    for k in range(nb_):
        v, cl = scalar_cell(h0b[k], p0b[k], hb[k + G], pb[k + G], Fh[k], Fh[k + 1], Fp[k], Fp[k + 1], a0, a1, lam,
                            h_dry)
        nclip += cl
        out[k] = v
    return nclip


@nb.njit(inline="always", cache=True)
def _block_bulk_cells(nb_, i0, h0b, m0b, hb, mb, ub, cb, Fh, Fm, a0, a1, dt, idx, g_sin, tau_gc, h_dry, law, p,
                      hout, mout):
    """(hout[k], mout[k]) = :func:`.kt1d.update_cell` of the block's cell k (no mass source)."""
    for k in range(nb_):
        hn, mq = update_cell(h0b[k], m0b[k], hb[k + G], mb[k + G], ub[k + G], cb[k + G], Fh[k], Fh[k + 1], Fm[k],
                             Fm[k + 1], 0.0, a0, a1, dt, idx, g_sin, tau_gc, h_dry, law, cell_params(p, i0 + k))
        hout[k] = hn
        mout[k] = mq


@nb.njit(**_opts)
def stage_block(i0, i1, h0, m0, phi0, phiR0, h, m, phi, phiR, rules, theta, half_gc, nu, sqrt_gc, a0, a1, dt, dx,
                g_sin, gc, h_dry, law, p, kind, A, tracer, ho, mo, pho, phRo, bnd, scratch):
    """The whole SSP-RK2 stage of the padded cells i0 <= i < i1 of the roll-wave model in one pass
    over the block (at most :data:`BLOCK` cells), loop after loop, each over the block into
    ``scratch`` (:data:`SCRATCH_ROWS` rows of at least i1 - i0 + 2 G):
    the bulk primitives (:func:`.kt1d.cell_primitives`) of the block and its stencil halo, the
    face fluxes (:func:`.kt1d.face_fluxes_range`), the concentration face fluxes (:func:`scalar_face_flux`),
    :func:`scalar_cell` for phi (and phi_R if ``tracer``), the bulk cell :func:`.kt1d.update_cell`
    (no mass source), and last the copy of the new values into the outputs.  Cell by cell these
    are the operations of :func:`.kt1d.primitives`, :func:`.kt1d.face_fluxes`, :func:`scalar_fluxes`,
    :func:`scalar_update` and :func:`.kt1d.update`, so the result is theirs bit for bit.

    Why loops over scratch rows: each loop reads arrays it does not write (the outputs may be the
    start-of-step arrays, stage 2, hence the final copy) and the friction law is a compile-time
    constant in the bulk loop for the dynamic law (the roll-wave model's), so LLVM vectorises them
    (SIMD; IEEE operations lane by lane, no reassociation or contraction: the same bits), which
    made the roll-wave step about 1.5 times faster (docs/performance.md, section 3).

    Each cell reads only its own cell of (h0, m0, phi0, phiR0), so the outputs may be those
    arrays.  The fluxes through the boundary faces go to ``bnd`` (phi left, right; phi_R left,
    right; h left, right) when the block holds the first or last interior cell.  Returns the
    number of clipped values."""
    NX = h.shape[0]
    j0 = i0 - G
    j1 = i1 + G
    n = j1 - j0  # block cells with the halo
    nb_ = i1 - i0  # cells updated
    nf = nb_ + 1  # faces of those cells
    su = scratch[0]
    sc = scratch[1]
    sh = scratch[2]
    ss = scratch[3]
    sFh = scratch[4]
    sFm = scratch[5]
    sP = scratch[6]
    sQ = scratch[7]
    sho = scratch[8]
    smo = scratch[9]
    spo = scratch[10]
    sqo = scratch[11]
    hb = h[j0:j1]
    mb = m[j0:j1]
    for k in range(n):
        uu, cc, hq, sf = cell_primitives(hb[k], mb[k], h_dry, sqrt_gc)
        su[k] = uu
        sc[k] = cc
        sh[k] = hq
        ss[k] = sf
    # face k of sFh, sFm (between block cells k + 1 and k + 2) is the left face of cell i0 + k
    face_fluxes_range(1, nf + 1, hb, su, sc, sh, ss, rules, theta, half_gc, nu, dx, sFh, sFm)
    idx = 1.0 / dx
    lam = dt / dx
    tau_gc = a1 * dt * gc
    h0b = h0[i0:i1]
    _block_scalar_faces(nf, phi[j0:j1], sFh, theta, kind, A, sP)
    nclip = _block_scalar_cells(nb_, h0b, phi0[i0:i1], hb, phi[j0:j1], sFh, sP, a0, a1, lam, h_dry, spo)
    if tracer:
        _block_scalar_faces(nf, phiR[j0:j1], sFh, theta, kind, A, sQ)
        nclip += _block_scalar_cells(nb_, h0b, phiR0[i0:i1], hb, phiR[j0:j1], sFh, sQ, a0, a1, lam, h_dry, sqo)
    if law == LAW_DYNAMIC:  # the same loop with the law a constant: LLVM drops the other laws' branches
        _block_bulk_cells(nb_, i0, h0b, m0[i0:i1], hb, mb, su, sc, sFh, sFm, a0, a1, dt, idx, g_sin, tau_gc, h_dry,
                          LAW_DYNAMIC, p, sho, smo)
    else:
        _block_bulk_cells(nb_, i0, h0b, m0[i0:i1], hb, mb, su, sc, sFh, sFm, a0, a1, dt, idx, g_sin, tau_gc, h_dry,
                          law, p, sho, smo)
    for k in range(nb_):
        ho[i0 + k] = sho[k]
        mo[i0 + k] = smo[k]
        pho[i0 + k] = spo[k]
    if tracer:
        for k in range(nb_):
            phRo[i0 + k] = sqo[k]
    if i0 == G:
        bnd[0] = sP[0]
        bnd[2] = sQ[0] if tracer else 0.0
        bnd[4] = sFh[0]
    if i1 == NX - G:
        bnd[1] = sP[nb_]
        bnd[3] = sQ[nb_] if tracer else 0.0
        bnd[5] = sFh[nb_]
    return nclip


@nb.njit(**_opts)
def stage_chunk(i0, i1, h0, m0, phi0, phiR0, h, m, phi, phiR, rules, theta, half_gc, nu, sqrt_gc, a0, a1, dt, dx,
                g_sin, gc, h_dry, law, p, kind, A, tracer, ho, mo, pho, phRo, bnd):
    """:func:`stage_block` over the cells i0 <= i < i1, block after block (one scratch, reused)."""
    scratch = np.empty((SCRATCH_ROWS, BLOCK + 2 * G))
    nclip = 0
    for b0 in range(i0, i1, BLOCK):
        b1 = min(b0 + BLOCK, i1)
        nclip += stage_block(b0, b1, h0, m0, phi0, phiR0, h, m, phi, phiR, rules, theta, half_gc, nu, sqrt_gc,
                             a0, a1, dt, dx, g_sin, gc, h_dry, law, p, kind, A, tracer, ho, mo, pho, phRo, bnd,
                             scratch)
    return nclip


@nb.njit(**_opts)
def stage(h0, m0, phi0, phiR0, h, m, phi, phiR, rules, theta, half_gc, nu, sqrt_gc, a0, a1, dt, dx, g_sin, gc,
          h_dry, law, p, kind, A, tracer, ho, mo, pho, phRo, bnd):
    """One stage of the roll-wave model over every interior cell (:func:`stage_block`); returns
    the number of clipped values."""
    return stage_chunk(G, h.shape[0] - G, h0, m0, phi0, phiR0, h, m, phi, phiR, rules, theta, half_gc, nu,
                       sqrt_gc, a0, a1, dt, dx, g_sin, gc, h_dry, law, p, kind, A, tracer, ho, mo, pho, phRo, bnd)


@nb.njit(parallel=True, **_opts)
def stage_parallel(h0, m0, phi0, phiR0, h, m, phi, phiR, rules, theta, half_gc, nu, sqrt_gc, a0, a1, dt, dx, g_sin,
                   gc, h_dry, law, p, kind, A, tracer, ho, mo, pho, phRo, bnd, nch):
    """:func:`stage` with the interior split into ``nch`` chunks (one per thread): every cell
    executes the same operations whatever the split (the clipped count is an integer sum), so
    the result does not depend on the thread count."""
    n = h.shape[0] - 2 * G
    nclip = 0
    for k in nb.prange(nch):
        nclip += stage_chunk(G + (n * k) // nch, G + (n * (k + 1)) // nch, h0, m0, phi0, phiR0, h, m, phi, phiR,
                             rules, theta, half_gc, nu, sqrt_gc, a0, a1, dt, dx, g_sin, gc, h_dry, law, p, kind, A,
                             tracer, ho, mo, pho, phRo, bnd)
    return nclip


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
    """Work arrays of the roll-wave stage: ``bnd``, the boundary fluxes of :func:`stage_block`."""
    return {"bnd": np.zeros(6)}
