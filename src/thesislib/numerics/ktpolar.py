r"""Kurganov-Tadmor solver on a polar grid of the developed cone (the "pac-man" domain): :class:`KTPolar`.

Geometry (ch. 4 section 3, fig. 4.6).  The cone of slope zeta is developable: cut along a generatrix
and unrolled it is the flat disk with a wedge of angle 2 pi (1 - cos zeta) removed, in polar
coordinates (r, theta) with 0 <= theta < Theta = 2 pi cos zeta (:func:`.ktradial.developed_cone_angle`)
and the two edges theta = 0 and theta = Theta identified.  The identification is a rotation of the
plane, which maps e_r to e_r and e_theta to e_theta, so (h, h u_r, h u_theta) are simply periodic in
theta with period Theta.  The metric is flat: the depth-averaged equations are the planar ones in polar
coordinates, with gravity g sin(zeta) along e_r and g cos(zeta) normal to the surface (grad of (3.2)
with M = r cos zeta in the cone's azimuth phi = theta / cos zeta).

Equations (conservative annulus form; u = u_r, v = u_theta, gc = g cos zeta, T = nu h^{3/2} D the
depth-averaged in-plane stress with the strain rates D of the velocity, as in :mod:`.kt2d`):

    h_t + (1/r)(r h u)_r + (1/r)(h v)_theta = 0,
    (h u)_t + (1/r)(r [h u^2 + gc h^2/2])_r + (1/r)(h u v)_theta
        = gc h^2/(2r) + h v^2/r + g h sin(zeta) - friction + (1/r)(r T_rr)_r + (1/r)(T_rt)_theta - T_tt/r,
    (h v)_t + (1/r)(r h u v)_r + (1/r)(h v^2 + gc h^2/2)_theta
        = -h u v/r - friction + (1/r)(r T_rt)_r + T_rt/r + (1/r)(T_tt)_theta,

with D_rr = u_r, D_tt = v_theta/r + u/r, D_rt = (v_r - v/r + u_theta/r)/2.  With v = 0 and no theta
dependence these are exactly the axisymmetric equations of :mod:`.ktradial` (T_rr = nu h^{3/2} u_r,
T_tt = nu h^{3/2} u/r).

Finite volumes on the cells [r_{i-1/2}, r_{i+1/2}] x [theta_{j-1/2}, theta_{j+1/2}] (area r_i dr dtheta):
the radial faces carry r_{i+1/2} F, the azimuthal faces G; the convective face fluxes F, G are the KT
fluxes of the 2-D kernels (:func:`.kt2d.face_fluxes` with r as x and theta as y: the same reconstruction
of h, u, v, :func:`.core.kt_flux`, :func:`.core.face_speeds` with the held-face and slow-face rules),
the polar viscous fluxes are subtracted by :func:`polar_face_terms`, and :func:`update` adds the
geometric sources, gravity, the SSP-RK2 combination and the exact static friction
(:func:`.core.project_cell`, vector projection).  Radial-face factors r_{i+1/2} telescope and the
azimuthal fluxes are periodic, so the volume dtheta sum_ij h_ij r_i dr changes only by the gate inflow
and the rim outflow: mass is conserved across the seam to round-off (tested).

A cell whose new thickness is at most h_dry stores the momentum (0.0, 0.0) whatever q* is
(:func:`.core.project_cell`): :func:`update` stores it without computing q* (the same bits).

The rows beyond the front.  The flow enters at the gate and spreads outwards, so for much of a run the
outer rows are dry: exactly +0.0 in h, h u_r and h u_theta.  A row whose stencil (the two rows on
either side) and whose step-start state are +0.0 leaves the stage as +0.0, whatever its face fluxes
(hn = a0 (+0) + a1 (+0 + dt (+-0)) = +0, and a cell at or below h_dry stores the momentum 0.0).  The
solver keeps ``_wet_end``, the first row from which on all six state buffers (U^n and U^(1)) hold +0.0:
:meth:`KTPolar.reset_active` (which ``set_state`` calls) sets U^(1) to +0.0 and finds it afresh from
the state, and each stage raises it from the rows it computed.  A stage computes the face fluxes and
the update of the rows before ``_wet_end + 2`` only, a fill the primitives of the rows before
``_wet_end`` (those of the rows beyond, the primitives of +0.0 computed by the first fill after a reset,
stay valid).  The other faces are not read (the rim flux is 0.0 while they are not computed), so the
results are those of stepping every row, bit for bit (tested).

Boundaries.  Inner face r = R_gate: the gate state (4.3) of each azimuthal cell j, (h_gj, u_g) with
v = 0 in the ghost cells, and the physical flux (h_gj u_g, h_gj u_g^2 + gc h_gj^2/2, 0) plus the viscous
flux through the gate face, as in :mod:`.ktradial` (every characteristic of a Fr >= 1 inflow enters).
Outer face: zero-gradient outflow.  Azimuth: periodic ghost cells (the seam).

Reproduction of the axisymmetric solver.  For theta-independent data and gate, every operation on a
cell is that of :func:`.ktradial.update` plus exact zeros (theta fluxes equal on both faces, v = 0), in
the same order: with the same time steps (the CFL limit here also counts the azimuthal speeds, so a
comparison fixes dt, e.g. by ``dt_max``) the result equals :class:`.ktradial.KTRadial`'s bit for bit
(tested).  Time step: CFL / (max(|u| + c)/dr + max((|v| + c)/(r dtheta))).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from . import kt2d
from .core import CFL_THESIS, H_DRY, THETA_THESIS, face_coef, project_cell, ssp_combine
from .driver import Solver
from .solver import KT2D
from .ktradial import developed_cone_angle

G = 2
_opts = dict(cache=True, error_model="numpy", boundscheck=False)
PARALLEL_MIN_CELLS = 20_000  # as numerics.solver: smaller grids run the serial kernels (same results)


@nb.njit(**_opts)
def fill_ghosts(h, m, n, h_gate, m_gate):
    """Gate state (per azimuthal cell, v = 0) in the inner ghost rows, zero-gradient outer ghost rows,
    then periodic ghost columns on every row (the seam)."""
    NX, NY = h.shape
    ny = NY - 2 * G
    for j in range(G, ny + G):
        for g in range(G):
            h[g, j] = h_gate[j - G]
            m[g, j] = m_gate[j - G]
            n[g, j] = 0.0
            h[NX - 1 - g, j] = h[NX - 1 - G, j]
            m[NX - 1 - g, j] = m[NX - 1 - G, j]
            n[NX - 1 - g, j] = n[NX - 1 - G, j]
    for a in (h, m, n):
        for i in range(NX):
            for g in range(G):
                a[i, g] = a[i, g + ny]
                a[i, ny + G + g] = a[i, G + g]


@nb.njit(**_opts)
def _face_row(i, u, v, h15, nu, dr, dth, rc, rf, gate_fh, gate_fm, FXh, FXm, FXn, FYm, FYn):
    NX, NY = u.shape
    nx = NX - 2 * G
    ny = NY - 2 * G
    if i == 1:  # the gate face: the physical flux of the gate state
        for j in range(G, ny + G):
            FXh[0, j - G] = gate_fh[j - G]
            FXm[0, j - G] = gate_fm[j - G]
            FXn[0, j - G] = 0.0
    if nu <= 0.0:
        return
    idr = 1.0 / dr
    # ---- radial face between padded rows i and i + 1 (face index i - 1)
    r = rf[i - 1]
    q4 = 0.25 / (dth * r)
    for j in range(G, ny + G):
        cf = nu * face_coef(h15[i, j], h15[i + 1, j])
        u0 = u[i, j]
        u1 = u[i + 1, j]
        v0 = v[i, j]
        v1 = v[i + 1, j]
        ut = (u[i, j + 1] - u[i, j - 1] + u[i + 1, j + 1] - u[i + 1, j - 1]) * q4  # u_theta / r
        FXm[i - 1, j - G] -= cf * ((u1 - u0) * idr)
        FXn[i - 1, j - G] -= cf * 0.5 * ((v1 - v0) * idr - 0.5 * (v0 + v1) / r + ut)
    # ---- azimuthal faces within interior row i
    if i >= G and i < nx + G:
        rr = rc[i - G]
        irt = 1.0 / (rr * dth)
        q4r = 0.25 * idr
        for j in range(1, ny + G):
            cf = nu * face_coef(h15[i, j], h15[i, j + 1])
            u0 = u[i, j]
            u1 = u[i, j + 1]
            v0 = v[i, j]
            v1 = v[i, j + 1]
            vr = (v[i + 1, j] - v[i - 1, j] + v[i + 1, j + 1] - v[i - 1, j + 1]) * q4r
            FYn[i - G, j - 1] -= cf * ((v1 - v0) * irt + 0.5 * (u0 + u1) / rr)
            FYm[i - G, j - 1] -= cf * 0.5 * (vr - 0.5 * (v0 + v1) / rr + (u1 - u0) * irt)


@nb.njit(parallel=True, **_opts)
def polar_face_terms(i1, u, v, h15, nu, dr, dth, rc, rf, gate_fh, gate_fm, FXh, FXm, FXn, FYm, FYn):
    """On the KT convective fluxes of the padded rows 1 <= i < i1 (:func:`.kt2d.face_fluxes`): the
    gate-face flux and minus the polar viscous fluxes (r-faces: T_rr, T_rt; theta-faces: T_rt, T_tt;
    module doc)."""
    for i in nb.prange(1, i1):
        _face_row(i, u, v, h15, nu, dr, dth, rc, rf, gate_fh, gate_fm, FXh, FXm, FXn, FYm, FYn)


@nb.njit(**_opts)
def polar_face_terms_serial(i1, u, v, h15, nu, dr, dth, rc, rf, gate_fh, gate_fm, FXh, FXm, FXn, FYm, FYn):
    for i in range(1, i1):
        _face_row(i, u, v, h15, nu, dr, dth, rc, rf, gate_fh, gate_fm, FXh, FXm, FXn, FYm, FYn)


@nb.njit(**_opts)
def _update_row(i, h0, m0, n0, h, m, n, u, v, h15, c, FXh, FXm, FXn, FYh, FYm, FYn, rc, rf, a0, a1, dt, dr,
                dth, g_sin, gc, half_gc, nu, h_dry, law, p, ho, mo, no):
    NY = h.shape[1]
    ny = NY - 2 * G
    k = i - G
    r = rc[k]
    inv_vol = 1.0 / (r * dr)
    irt = 1.0 / (r * dth)
    tau_gc = a1 * dt * gc
    r0 = rf[k]
    r1 = rf[k + 1]
    for j in range(G, ny + G):
        J = j - G
        hh = h[i, j]
        rh = -(r1 * FXh[k + 1, J] - r0 * FXh[k, J]) * inv_vol - (FYh[k, J + 1] - FYh[k, J]) * irt
        hn = ssp_combine(a0, h0[i, j], a1, hh, dt, rh)
        if not hn > h_dry:
            # dry after the stage: project_cell stores the momentum (0.0, 0.0) whatever q* is
            ho[i, j] = hn
            mo[i, j] = 0.0
            no[i, j] = 0.0
            continue
        uu = u[i, j]
        vv = v[i, j]
        rm = (-(r1 * FXm[k + 1, J] - r0 * FXm[k, J]) * inv_vol - (FYm[k, J + 1] - FYm[k, J]) * irt
              + half_gc * hh * hh / r + hh * vv * vv / r + g_sin * hh)
        rn = -(r1 * FXn[k + 1, J] - r0 * FXn[k, J]) * inv_vol - (FYn[k, J + 1] - FYn[k, J]) * irt - hh * uu * vv / r
        if nu > 0.0:
            vt = (v[i, j + 1] - v[i, j - 1]) * (0.5 / dth)  # v_theta
            rm -= nu * h15[i, j] * (uu + vt) / (r * r)  # - T_tt / r
            vr = (v[i + 1, j] - v[i - 1, j]) * (0.5 / dr)
            ut = (u[i, j + 1] - u[i, j - 1]) * (0.5 / dth)
            rn += nu * h15[i, j] * 0.5 * (vr - vv / r + ut / r) / r  # + T_rt / r
        mq = ssp_combine(a0, m0[i, j], a1, m[i, j], dt, rm)
        nq = ssp_combine(a0, n0[i, j], a1, n[i, j], dt, rn)
        mq, nq = project_cell(law, p, tau_gc, h_dry, hn, mq, nq, math.sqrt(mq * mq + nq * nq),
                              math.sqrt(uu * uu + vv * vv), c[i, j], m[i, j] == 0.0 and n[i, j] == 0.0)
        ho[i, j] = hn
        mo[i, j] = mq
        no[i, j] = nq


@nb.njit(parallel=True, **_opts)
def update(i1, h0, m0, n0, h, m, n, u, v, h15, c, FXh, FXm, FXn, FYh, FYm, FYn, rc, rf, a0, a1, dt, dr, dth,
           g_sin, gc, half_gc, nu, h_dry, law, p, ho, mo, no):
    """One SSP-RK2 stage on the interior cells of the padded rows G <= i < i1 (i1 = nr + G: every
    cell): flux divergence with the radial face factors, the geometric sources (hoop pressure
    gc h^2/(2r), centripetal h v^2/r, Coriolis-like -h u v/r, the viscous -T_tt/r and T_rt/r), gravity,
    :func:`.core.ssp_combine` and :func:`.core.project_cell`."""
    for i in nb.prange(G, i1):
        _update_row(i, h0, m0, n0, h, m, n, u, v, h15, c, FXh, FXm, FXn, FYh, FYm, FYn, rc, rf, a0, a1, dt, dr,
                    dth, g_sin, gc, half_gc, nu, h_dry, law, p, ho, mo, no)


@nb.njit(**_opts)
def update_serial(i1, h0, m0, n0, h, m, n, u, v, h15, c, FXh, FXm, FXn, FYh, FYm, FYn, rc, rf, a0, a1, dt, dr,
                  dth, g_sin, gc, half_gc, nu, h_dry, law, p, ho, mo, no):
    for i in range(G, i1):
        _update_row(i, h0, m0, n0, h, m, n, u, v, h15, c, FXh, FXm, FXn, FYh, FYm, FYn, rc, rf, a0, a1, dt, dr,
                    dth, g_sin, gc, half_gc, nu, h_dry, law, p, ho, mo, no)


class KTPolar(Solver):
    """KT solver on nr x ntheta cells of the developed cone: r in [r0, r0 + nr dr], theta periodic over
    2 pi cos(zeta) (module doc).  ``gate``: (h_gate, u_gate), h_gate a number or one value per
    azimuthal cell."""

    _field_names = ("h", "hu_r", "hu_theta")

    def __init__(self, nr, ntheta, dr, r0, *, g=9.81, zeta=0.0, nu=0.0, law="none", params=None,
                 theta=THETA_THESIS, cfl=CFL_THESIS, h_dry=H_DRY, dt_max=None, gate=(0.0, 0.0)):
        if int(nr) < 2 or int(ntheta) < 3:
            raise ValueError(f"the grid needs nr >= 2 and ntheta >= 3 cells, got {nr}, {ntheta}")
        if not (dr > 0 and math.isfinite(dr)):
            raise ValueError(f"dr must be > 0 m, got {dr!r}")
        if not (r0 > 0 and math.isfinite(r0)):
            raise ValueError(f"the inner radius r0 must be > 0 m (the apex r = 0 is singular), got {r0!r}")
        self.nx, self.ny, self.dr, self.r0 = int(nr), int(ntheta), float(dr), float(r0)
        self._init_common(g, zeta, nu, law, params, theta, cfl, h_dry, dt_max)
        self.angle = developed_cone_angle(self.zeta)  # 2 pi cos(zeta)
        self.dth = self.angle / self.ny
        self.rc = self.r0 + (np.arange(self.nx) + 0.5) * self.dr
        self.rf = self.r0 + np.arange(self.nx + 1) * self.dr
        self.thc = (np.arange(self.ny) + 0.5) * self.dth
        P = (self.nx + 4, self.ny + 4)
        self.h, self.m, self.n = np.zeros(P), np.zeros(P), np.zeros(P)
        self._h1, self._m1, self._n1 = np.zeros(P), np.zeros(P), np.zeros(P)
        self.w = kt2d.alloc(self.nx, self.ny)
        self.parallel = None  # None: parallel kernels with > 1 numba thread and nr * ntheta >= PARALLEL_MIN_CELLS
        self._init_grid((self.dr, self.r0 * self.dth), self.dr * self.dth)
        self._inv_rdth = 1.0 / (self.rc * self.dth)
        self._src_max = 0.0
        self._src_integral = 0.0
        self._budget_scale = self.dth
        self._wet_end = G  # every row from here on holds +0.0 in all six state buffers (module doc)
        self._prims_all = True  # the next fill computes the primitives of every row
        self.set_gate(*gate)

    @property
    def shape(self):
        return (self.nx, self.ny)

    @staticmethod
    def _interior(a):
        return a[2:-2, 2:-2]

    def _par(self):
        if self.parallel is None:  # parallel kernels only with several numba threads on a large grid
            return nb.get_num_threads() > 1 and self.nx * self.ny >= PARALLEL_MIN_CELLS
        return bool(self.parallel)

    def set_gate(self, h_gate, u_gate: float) -> None:
        """Gate state: thickness per azimuthal cell (or one number) and the radial velocity."""
        hg = np.broadcast_to(np.asarray(h_gate, dtype=np.float64), (self.ny,)).copy()
        if not (np.all(hg >= 0) and np.all(np.isfinite(hg)) and math.isfinite(u_gate)):
            raise ValueError(f"gate state must be finite with h_gate >= 0, got ({h_gate!r}, {u_gate!r})")
        self.h_gate, self.u_gate = hg, float(u_gate)
        self.m_gate = hg * self.u_gate
        self.gate_fh = self.m_gate.copy()
        self.gate_fm = self.m_gate * self.u_gate + self.half_gc * hg**2
        self.gate_speed = float(np.max(abs(self.u_gate) + self.sqrt_gc * np.sqrt(hg)))
        self._gate_on = bool(np.any(self.gate_fh != 0.0))

    def set_source(self, src):
        """Not available: the cone's inflow is the gate (:meth:`set_gate`)."""
        raise ValueError("KTPolar has no mass source: its inflow is the gate state (use set_gate)")

    def gate_flux(self) -> float:
        """Volume inflow rate through the gate, dtheta R sum_j h_gj u_g [m^3/s]."""
        return self.dth * self.r0 * float(np.sum(self.gate_fh))

    set_state = KT2D.set_state  # same state layout as the 2-D solver (interior nr x ntheta); it calls reset_active
    get_state = KT2D.get_state

    # ---- the rows beyond the front (module doc "The rows beyond the front")
    def reset_active(self) -> None:
        """As :meth:`.driver.Solver.reset_active`, and the first row beyond the front found afresh from the
        state (the stage buffers U^(1), which the next stage 1 writes before any reads them, set to +0.0)."""
        super().reset_active()
        self._prims_all = True
        for a in (self._h1, self._m1, self._n1):
            a[...] = 0.0
        self._wet_end = _zero_rows_from(G, self.nx + G, (self.h, self.m, self.n))

    def _rows(self) -> int:
        """The padded rows G <= i < end whose stage output may differ from +0.0: those within two rows of
        a row that is not +0.0 in some state buffer."""
        return min(self._wet_end + 2, self.nx + G)

    def volume(self) -> float:
        """dtheta sum_ij h_ij r_i dr [m^3] (the cells' areas on the developed cone = on the cone)."""
        return float(np.sum(self._interior(self.h) * self.rc[:, None])) * self.dr * self.dth

    # ---- driver hooks (thesislib.numerics.driver)
    _fields = KT2D._fields  # (h, h u_r, h u_theta) and the stage buffers, as the 2-D solver
    _fields1 = KT2D._fields1

    def _fill(self, U, t):
        w = self.w
        fill_ghosts(*U, self.h_gate, self.m_gate)
        # the rows from _wet_end on (and the outer ghost rows, their copies) are +0.0 in U and in the state
        # whose primitives the work arrays hold: after a reset, every row once
        NX = U[0].shape[0]
        i1 = NX if self._prims_all or self._wet_end >= self.nx + G else self._wet_end
        (kt2d.primitives if self._par() else kt2d.primitives_serial)(i1, *U, self.h_dry, self.sqrt_gc, w["u"],
                                                                     w["v"], w["c"], w["h15"], w["st"], w["rowmax"])
        self._prims_all = False

    def _speeds(self):
        rm = self.w["rowmax"][2:-2]
        ax = float(rm[:, 0].max())
        ay = float(np.max(rm[:, 1] * self._inv_rdth))
        hmax = float(rm[:, 2].max())
        if self._gate_on:
            ax = max(ax, self.gate_speed)
            hmax = max(hmax, float(self.h_gate.max()))
        return ax / self.dr + ay, hmax

    def _face_fluxes(self, U):
        """Face fluxes of the stage state; returns (gate inflow, rim outflow) rates / dtheta [m^3/s]."""
        w = self.w
        par = self._par()
        end = self._rows()  # the faces of rows 1 <= i < end: every face the update of those rows reads
        (kt2d.face_fluxes if par else kt2d.face_fluxes_serial)(
            end, U[0], w["u"], w["v"], w["c"], w["h15"], w["st"], self.face_rules, self.theta, self.half_gc, 0.0,
            self.dr, self.dth, w["FXh"], w["FXm"], w["FXn"], w["FYh"], w["FYm"], w["FYn"])
        (polar_face_terms if par else polar_face_terms_serial)(
            end, w["u"], w["v"], w["h15"], self.nu, self.dr, self.dth, self.rc, self.rf, self.gate_fh, self.gate_fm,
            w["FXh"], w["FXm"], w["FXn"], w["FYm"], w["FYn"])
        # the rim face (of row nx + G - 1) is computed when end = nx + G; else its cells are +0.0 and its flux 0.0
        rim = self.rf[-1] * float(np.sum(w["FXh"][-1])) if end == self.nx + G else 0.0
        return self.rf[0] * float(np.sum(w["FXh"][0])), rim

    def _stage_update(self, U0, U, a0, a1, dt, qsrc, Uout):
        w = self.w
        end = self._rows()
        (update if self._par() else update_serial)(
            end, *U0, *U, w["u"], w["v"], w["h15"], w["c"], w["FXh"], w["FXm"], w["FXn"], w["FYh"], w["FYm"], w["FYn"],
            self.rc, self.rf, a0, a1, dt, self.dr, self.dth, self.g_sin, self.gc, self.half_gc, self.nu, self.h_dry,
            self.law, self.p, *Uout)
        # rows beyond end were +0.0 and stay so; rows wet_end <= i < end may have become wet
        self._wet_end = max(self._wet_end, _zero_rows_from(self._wet_end, end, Uout))


def _zero_rows_from(lo: int, hi: int, arrays) -> int:
    """The first padded row r in [lo, hi] such that every interior cell of the rows r <= i < hi of every
    array holds +0.0 (bit pattern 0; -0.0 counts as not zero)."""
    for r in range(hi - 1, lo - 1, -1):
        if any(np.any(a[r, G:-G].view(np.int64)) for a in arrays):
            return r + 1
    return lo
