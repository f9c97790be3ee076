r"""Axisymmetric (radial) Kurganov-Tadmor (2000) solver :class:`KTRadial` for the cone model.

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

The solver :class:`KTRadial` is a thin subclass of the driver :class:`.driver.Solver`:
it supplies the gate fill, the radial face fluxes (boundary rates: the gate inflow
r_0 F^h_0 and the rim outflow r_N F^h_N, scaled by the developed cone's angle
2 pi cos(zeta), ch. 4 fig. 4.6) and the stage kernel :func:`update`.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from . import kt1d
from .core import CFL_THESIS, H_DRY, THETA_THESIS, face_coef, project_cell, ssp_combine
from .driver import Solver
from .solver import KT1D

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
def face_fluxes(h, u, c, h15, st, rules, theta, half_gc, nu, dr, gate_fh, gate_fm, Fh, Fm):
    """Fluxes through the nr + 1 faces; face k lies between padded cells k + 1 and k + 2.

    The KT fluxes of :func:`.kt1d.face_fluxes` (the radial factors enter in
    :func:`update`), except at face 0 (the gate), which carries the physical flux
    of the gate state (``gate_fh``, ``gate_fm``) plus the viscous flux."""
    kt1d.face_fluxes(h, u, c, h15, st, rules, theta, half_gc, nu, dr, Fh, Fm)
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
        k = i - G  # interior index
        r = rc[k]
        inv_vol = 1.0 / (r * dr)
        hh = h[i]
        uu = u[i]
        rh = -(rf[k + 1] * Fh[k + 1] - rf[k] * Fh[k]) * inv_vol
        rm = -(rf[k + 1] * Fm[k + 1] - rf[k] * Fm[k]) * inv_vol + half_gc * hh * hh / r + g_sin * hh
        if nu > 0.0:
            rm -= nu * h15[i] * uu / (r * r)
        hn = ssp_combine(a0, h0[i], a1, hh, dt, rh)
        mq = ssp_combine(a0, m0[i], a1, m[i], dt, rm)
        mq, _nq = project_cell(law, p, tau_gc, h_dry, hn, mq, 0.0, abs(mq), abs(uu), c[i], m[i] == 0.0)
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


def developed_cone_angle(zeta: float) -> float:
    """Opening angle 2 pi cos(zeta) of the developed cone (polar range of theta) [rad]."""
    return 2.0 * math.pi * math.cos(zeta)


class KTRadial(Solver):
    """Axisymmetric KT solver on n cells of width dr from r0 (the kernels above).

    Shares the state layout of :class:`.solver.KT1D`; the volume is 2 pi cos(zeta) sum h r dr
    [m^3] and the budget counts the gate inflow and the rim outflow.  ``qsrc`` of
    :meth:`step` is unused (the inflow is the gate, :meth:`set_gate`)."""

    def __init__(self, n, dr, r0, *, g=9.81, zeta=0.0, nu=0.0, law="none", params=None,
                 theta=THETA_THESIS, cfl=CFL_THESIS, h_dry=H_DRY, dt_max=None, gate=(0.0, 0.0)):
        if int(n) < 2:
            raise ValueError(f"the number of cells must be >= 2, got {n}")
        if not (dr > 0 and math.isfinite(dr)):
            raise ValueError(f"dr must be > 0 m, got {dr!r}")
        if not (r0 > 0 and math.isfinite(r0)):
            raise ValueError(f"the inner radius r0 must be > 0 m (the apex r = 0 is singular), got {r0!r}")
        self.nx, self.dr, self.r0 = int(n), float(dr), float(r0)
        self._init_common(g, zeta, nu, law, params, theta, cfl, h_dry, dt_max)
        self.rc = self.r0 + (np.arange(self.nx) + 0.5) * self.dr
        self.rf = self.r0 + np.arange(self.nx + 1) * self.dr
        P = self.nx + 4
        self.h, self.m = np.zeros(P), np.zeros(P)
        self._h1, self._m1 = np.zeros(P), np.zeros(P)
        self.w = alloc(self.nx)
        self._init_grid((self.dr,), self.dr)
        self._src_max = 0.0
        self._src_integral = 0.0
        self.angle = developed_cone_angle(self.zeta)  # 2 pi cos(zeta)
        self._budget_scale = self.angle
        self.set_gate(*gate)

    @property
    def shape(self):
        return (self.nx,)

    @staticmethod
    def _interior(a):
        return a[2:-2]

    def set_gate(self, h_gate: float, u_gate: float) -> None:
        """Gate state (ghost cells and the physical flux through the gate face)."""
        if not (h_gate >= 0 and math.isfinite(h_gate) and math.isfinite(u_gate)):
            raise ValueError(f"gate state must be finite with h_gate >= 0, got ({h_gate!r}, {u_gate!r})")
        self.h_gate, self.u_gate = float(h_gate), float(u_gate)
        self.m_gate = self.h_gate * self.u_gate
        self.gate_fh = self.m_gate
        self.gate_fm = self.m_gate * self.u_gate + self.half_gc * self.h_gate**2
        self.gate_speed = abs(self.u_gate) + self.sqrt_gc * math.sqrt(self.h_gate)

    def set_source(self, src):
        """Not available: the cone's inflow is the gate (:meth:`set_gate`)."""
        raise ValueError("KTRadial has no mass source: its inflow is the gate state (use set_gate)")

    def gate_flux(self) -> float:
        """Volume inflow rate through the gate, 2 pi cos(zeta) R h_g u_g [m^3/s]."""
        return self.angle * self.r0 * self.gate_fh

    set_state = KT1D.set_state  # same state layout as the 1-D solver
    get_state = KT1D.get_state

    def volume(self) -> float:
        """2 pi cos(zeta) sum_i h_i r_i dr [m^3] (the annulus areas of the developed cone)."""
        return self.angle * float(np.sum(self.h[2:-2] * self.rc)) * self.dr

    # ---- driver hooks (thesislib.numerics.driver)
    def _fields(self):
        return self.h, self.m

    def _fields1(self):
        return self._h1, self._m1

    def _fill(self, U, t):
        h, m = U
        w = self.w
        fill_ghosts(h, m, self.h_gate, self.m_gate)
        kt1d.primitives(h, m, self.h_dry, self.sqrt_gc, w["u"], w["c"], w["h15"], w["st"], w["rowmax"])

    def _speeds(self):
        ax, _, hmax = self.w["rowmax"]
        ax = max(float(ax), self.gate_speed if self.gate_fh != 0.0 else 0.0)
        hmax = max(float(hmax), self.h_gate if self.gate_fh != 0.0 else 0.0)
        return ax / self.dr, hmax

    def _face_fluxes(self, U):
        """Face fluxes of the stage state; returns (gate inflow, rim outflow) rates / (2 pi cos zeta) [m^2/s]."""
        w = self.w
        face_fluxes(U[0], w["u"], w["c"], w["h15"], w["st"], self.face_rules, self.theta, self.half_gc, self.nu,
                    self.dr, self.gate_fh, self.gate_fm, w["Fh"], w["Fm"])
        return self.rf[0] * float(w["Fh"][0]), self.rf[-1] * float(w["Fh"][-1])

    def _stage_update(self, U0, U, a0, a1, dt, qsrc, Uout):
        w = self.w
        update(*U0, *U, w["u"], w["h15"], w["c"], w["Fh"], w["Fm"], self.rc, self.rf, a0, a1, dt,
               self.dr, self.g_sin, self.gc, self.half_gc, self.nu, self.h_dry, self.law, self.p, *Uout)

    # the hooks on explicit arrays (for tests of a single stage)
    def _prims(self, h, m):
        self._fill((h, m), self.t)

    def _fluxes(self, h):
        return self._face_fluxes((h,))

    def _update(self, h0, m0, h, m, a0, a1, dt, ho, mo):
        self._stage_update((h0, m0), (h, m), a0, a1, dt, 0.0, (ho, mo))

    def diagnostics(self, h_front: float | None = None, skip: int = 0) -> tuple[float, float, float, int, int]:
        """(r_front, Fr_min behind the front, r of the minimum, cells counted, of which at rest),
        counting the cells thicker than ``h_front`` (default h_dry) from cell ``skip`` on."""
        d = self.w["diag"]
        diagnostics(self.h, self.m, self.h_dry if h_front is None else float(h_front), self.sqrt_gc,
                    self.rf, int(skip), d)
        return float(d[0]), float(d[1]), float(d[2]), int(d[3]), int(d[4])
