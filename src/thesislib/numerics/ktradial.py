r"""Axisymmetric (radial) Kurganov-Tadmor (2000) stage kernels for the cone model.

The state is (h, m) = (h, h u_r) on the cells of a radial grid r in [r_0, r_N]
(r_0 = R_gate, uniform width dr), stored with two ghost cells per side as in
:mod:`.kt1d`.  The equations (ch. 4 eqs 3.3-3.4, derivation in
:mod:`thesislib.models.cone`) are written in the conservative radial form

    (r h)_t   + (r h u)_r                           = 0,
    (r h u)_t + (r [h u^2 + g cos(zeta) h^2/2])_r  = g cos(zeta) h^2/2
                + r g h (sin(zeta) - mu_b cos(zeta) e_r)
                + (r nu h^{3/2} u_r)_r - nu h^{3/2} u / r,

and discretised by finite volumes on the annuli [r_{i-1/2}, r_{i+1/2}], whose
area per unit angle is exactly r_i dr (r_i the cell centre):

    dh_i/dt  = -(r_{i+1/2} F^h_{i+1/2} - r_{i-1/2} F^h_{i-1/2}) / (r_i dr),
    dm_i/dt  = -(r_{i+1/2} F^m_{i+1/2} - r_{i-1/2} F^m_{i-1/2}) / (r_i dr)
               + g cos(zeta) h_i^2 / (2 r_i) + g sin(zeta) h_i - nu h^{3/2}_i u_i / r_i^2
               [- friction, by the projection of :func:`.core.friction_factor`],

with the KT face fluxes F = (F^h, F^m) of :func:`.core.kt_flux` (generalised
minmod reconstruction of h and u, :func:`.core.limited_slope`) and the viscous
face flux -nu <h^{3/2}> (u_{i+1} - u_i)/dr (harmonic mean,
:func:`.core.face_coef`) inside F^m.  The face radii telescope, so the volume
2 pi cos(zeta) sum_i h_i r_i dr changes only by the boundary fluxes (round-off
conservation, tested), and a flat layer at rest feels no pressure force: the
pressure parts of the face fluxes, (r_{i+1/2} - r_{i-1/2}) g cos(zeta) h^2/2,
cancel the hoop-pressure source g cos(zeta) h_i^2 dr/2 exactly.  (GeoClaw's 1-D
radial option, ``clawpack/geoclaw`` ``src/1d_classic/shallow/src1.f90``, adds the
same geometry as the non-conservative split sources -h u/r and -h u^2/r; the
annulus form here is the conservative equivalent.)

Boundaries.  Face 0 is the gate r = R_gate: the ghost cells hold the gate
state (h_g, h_g u_g) for the reconstruction, and the gate face carries the
physical flux of that state, F^h = h_g u_g, F^m = h_g u_g^2 + g cos(zeta) h_g^2/2
(plus the viscous flux), which is the upwind flux of a supercritical (Fr >= 1)
inflow: every characteristic enters the domain.  The volume inflow is then
exactly 2 pi cos(zeta) R_gate h_g u_g = Q.  The outer face r_N has
zero-gradient (outflow) ghost cells and the KT flux.  Faces between two static
cells carry no numerical mass diffusion (as in :mod:`.kt1d`).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from . import kt1d
from .core import face_coef, friction_factor

G = 2
_opts = dict(cache=True, error_model="numpy", boundscheck=False)


@nb.njit(**_opts)
def fill_ghosts(h, m, h_gate, m_gate):
    """Gate state in the inner ghost cells, zero-gradient ghost cells outside."""
    NX = h.shape[0]
    for g in range(G):
        h[g] = h_gate
        m[g] = m_gate
        h[NX - 1 - g] = h[NX - 1 - G]
        m[NX - 1 - g] = m[NX - 1 - G]


@nb.njit(**_opts)
def face_fluxes(h, u, c, h15, st, fr_slow, theta, half_gc, nu, dr, gate_fh, gate_fm, Fh, Fm):
    """Fluxes through the nr + 1 faces; face k lies between padded cells k + 1 and k + 2.

    The KT fluxes of :func:`.kt1d.face_fluxes` (the radial factors enter in
    :func:`update`), except at face 0 (the gate), which carries the physical flux
    of the gate state (``gate_fh``, ``gate_fm``) plus the viscous flux."""
    kt1d.face_fluxes(h, u, c, h15, st, fr_slow, theta, half_gc, nu, dr, Fh, Fm)
    fm = gate_fm
    if nu > 0.0:
        cf = nu * face_coef(h15[1], h15[2])
        fm -= cf * ((u[2] - u[1]) * (1.0 / dr))
    Fh[0] = gate_fh
    Fm[0] = fm


@nb.njit(**_opts)
def update(h0, m0, h, m, u, h15, c, Fh, Fm, rc, rf, a0, a1, dt, dr, g_sin, gc, half_gc, nu, h_dry, law, p, ho, mo):
    """One SSP-RK2 stage: U_out = a0 U0 + a1 (U + dt L(U)), then the friction projection.

    ``rc`` cell-centre radii (nr), ``rf`` face radii (nr + 1)."""
    NX = h.shape[0]
    nx = NX - 2 * G
    tau_gc = a1 * dt * gc
    for i in range(G, nx + G):
        I = i - G
        r = rc[I]
        inv_vol = 1.0 / (r * dr)
        hh = h[i]
        uu = u[i]
        rh = -(rf[I + 1] * Fh[I + 1] - rf[I] * Fh[I]) * inv_vol
        rm = -(rf[I + 1] * Fm[I + 1] - rf[I] * Fm[I]) * inv_vol + half_gc * hh * hh / r + g_sin * hh
        if nu > 0.0:
            rm -= nu * h15[i] * uu / (r * r)
        hn = a0 * h0[i] + a1 * (hh + dt * rh)
        mq = a0 * m0[i] + a1 * (m[i] + dt * rm)
        if hn > h_dry:
            at_rest = m[i] == 0.0
            Fr = 0.0
            if not at_rest:
                Fr = abs(uu) / c[i]
            qn = abs(mq)
            f = friction_factor(law, p, tau_gc, hn, qn, at_rest, Fr)
            mq *= f
        else:
            mq = 0.0
        ho[i] = hn
        mo[i] = mq


@nb.njit(**_opts)
def diagnostics(h, m, h_front, sqrt_gc, rf, i0, out):
    """Front and Froude-minimum diagnostics of the interior state.

    out[0] = r_front, the outer face of the outermost cell with h > h_front (r_0 if none);
    out[1] = min Fr over the cells i0 <= i <= front with h > h_front (i0 = 0: from the gate),
             static cells counting as Fr = 0 (inf if none);
    out[2] = radius (cell centre) of that minimum;
    out[3] = number of such cells; out[4] = number of them at rest."""
    NX = h.shape[0]
    nx = NX - 2 * G
    k_front = -1
    for i in range(nx - 1, -1, -1):
        if h[i + G] > h_front:
            k_front = i
            break
    out[0] = rf[k_front + 1]
    fmin = np.inf
    rmin = np.nan
    nwet = 0
    nst = 0
    for i in range(i0, k_front + 1):
        hh = h[i + G]
        if hh > h_front:
            nwet += 1
            mm = m[i + G]
            if mm == 0.0:
                nst += 1
                fr = 0.0
            else:
                fr = abs(mm / hh) / (sqrt_gc * math.sqrt(hh))
            if fr < fmin:
                fmin = fr
                rmin = 0.5 * (rf[i] + rf[i + 1])
    out[1] = fmin
    out[2] = rmin
    out[3] = nwet
    out[4] = nst


def alloc(nr: int) -> dict:
    P = nr + 2 * G
    w = {k: np.zeros(P) for k in ("u", "c", "h15", "st")}
    w["rowmax"] = np.zeros(3)
    w["Fh"] = np.zeros(nr + 1)
    w["Fm"] = np.zeros(nr + 1)
    w["diag"] = np.zeros(5)
    return w
