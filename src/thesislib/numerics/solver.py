r"""The 2-D and 1-D Kurganov-Tadmor solvers: :class:`KT2D` and :class:`KT1D`.

Both are thin subclasses of the driver :class:`.driver.Solver` (SSP-RK2 stages, time
step, volume budget; the contract is documented there): they hold the padded state
(two ghost cells per side, zero-gradient outflow boundaries), and supply the hooks
that call the array kernels of :mod:`.kt2d` / :mod:`.kt1d` (boundary fill and
primitives, face fluxes with the net boundary outflow rate, the stage update with
gravity g sin(zeta) h downslope, the mass source ``qsrc * src`` and the friction
projection).

Friction is given as a law name (``"none"``, ``"basal"``, ``"dynamic"``,
``"coulomb"``) and the packed parameters of
:func:`thesislib.friction.friction_params` (for ``"coulomb"``: ``[tan delta]``),
packed and checked by :func:`.options.pack_friction`.
"""

from __future__ import annotations

import numpy as np

from . import kt1d, kt2d
from .core import CFL_THESIS, H_DRY, THETA_THESIS
from .driver import REASONS, Solver

__all__ = ["KT1D", "KT2D", "REASONS", "PARALLEL_MIN_CELLS", "ACTIVE_MIN_CELLS", "ACTIVE_MAX_FRACTION"]

# below this many cells the serial variants of the 2-D kernels are used (same results):
# on small grids the start-up of the thread pool costs more than the work
PARALLEL_MIN_CELLS = 20_000
# from this many cells KT2D uses the active set by default (same results): measured on run qm85
# at t = 80 s (2 threads, loaded machine), full-domain over active-set time 0.80-0.87 on 250 x 75
# and 1.14-1.53 on 1000 x 300 (active fraction 0.65 and 0.54): on small grids the bookkeeping costs more
ACTIVE_MIN_CELLS = 100_000
#: :attr:`.driver.Solver.active_max_fraction` of :class:`KT2D`: above this fraction of the cells computed, the
#: active set's tile kernels and bookkeeping may cost more than the full-domain kernels save (thesis grid,
#: 1000 x 300: at 0.54 of the cells, the developed qm85 channel, a step through the tiles took 0.90-0.96 of
#: the full-domain time on one thread and 0.82-0.96 on two since the y-faces' unsigned indices; 0.4 before,
#: when the tiles were slower: docs/performance.md, section 4)
ACTIVE_MAX_FRACTION = 0.55


class KT2D(Solver):
    """The 2-D KT solver on an nx x ny grid of cells dx x dy (x downslope).

    ``active_set``: skip the tiles of :attr:`ACTIVE_TILE` cells that are provably left unchanged
    (dry or held at rest, in an unchanged neighbourhood; :mod:`.driver`, "Active set"); the
    results are bit-identical to full-domain stepping (False).  None (default): on for grids of
    at least :data:`ACTIVE_MIN_CELLS` cells, where it pays (``thesislib bench --only
    avalanche2d``, key ``avalanche2d_active_speedup``)."""

    #: cells per active-set tile, (rows along x, columns along y)
    ACTIVE_TILE = (16, 2)
    active_max_fraction = ACTIVE_MAX_FRACTION

    def __init__(self, nx, ny, dx, dy, *, g=9.81, zeta=0.0, nu=0.0, law="none", params=None,
                 theta=THETA_THESIS, cfl=CFL_THESIS, h_dry=H_DRY, dt_max=None, src=None, active_set=None):
        if int(nx) < 2 or int(ny) < 2:
            raise ValueError(f"nx and ny must be >= 2, got {nx}, {ny}")
        if not (dx > 0 and dy > 0):
            raise ValueError(f"dx and dy must be > 0 m, got {dx!r}, {dy!r}")
        self.nx, self.ny, self.dx, self.dy = int(nx), int(ny), float(dx), float(dy)
        self._init_common(g, zeta, nu, law, params, theta, cfl, h_dry, dt_max)
        P = (self.nx + 4, self.ny + 4)
        self.h, self.m, self.n = np.zeros(P), np.zeros(P), np.zeros(P)
        self._h1, self._m1, self._n1 = np.zeros(P), np.zeros(P), np.zeros(P)
        self.w = kt2d.alloc(self.nx, self.ny)
        self.parallel = None  # None: parallel kernels when nx * ny >= PARALLEL_MIN_CELLS
        self._init_grid((self.dx, self.dy), self.dx * self.dy)
        self.set_source(src)
        if active_set is None:
            active_set = self.nx * self.ny >= ACTIVE_MIN_CELLS
        self._init_active(active_set, self.ACTIVE_TILE)
        self.w["tmax"] = np.zeros((*self._tile_grid, 3))  # maxima per tile (kt2d.primitives_tiles)
        self._tmax_ok = False  # w["tmax"] holds the maxima of the stored primitives (else w["rowmax"])

    @property
    def shape(self):
        return (self.nx, self.ny)

    @staticmethod
    def _interior(a):
        return a[2:-2, 2:-2]

    def set_state(self, h, hu=None, hv=None):
        h = np.asarray(h, dtype=np.float64)
        if h.shape != (self.nx, self.ny):
            raise ValueError(f"h must have shape {(self.nx, self.ny)}, got {h.shape}")
        if np.any(h < 0) or not np.all(np.isfinite(h)):
            raise ValueError("h must be finite and >= 0 m")
        hu = np.zeros_like(h) if hu is None else np.asarray(hu, dtype=np.float64)
        hv = np.zeros_like(h) if hv is None else np.asarray(hv, dtype=np.float64)
        dry = h <= self.h_dry
        self._interior(self.h)[...] = h
        self._interior(self.m)[...] = np.where(dry, 0.0, hu)
        self._interior(self.n)[...] = np.where(dry, 0.0, hv)
        self.reset_active()

    def get_state(self):
        return (self._interior(self.h).copy(), self._interior(self.m).copy(), self._interior(self.n).copy())

    def _par(self):
        if self.parallel is None:
            return self.nx * self.ny >= PARALLEL_MIN_CELLS
        return bool(self.parallel)

    # ---- driver hooks (thesislib.numerics.driver)
    def _fields(self):
        return self.h, self.m, self.n

    def _fields1(self):
        return self._h1, self._m1, self._n1

    def _fill(self, U, t):
        """Ghost cells and primitives of U.  With the active set, after a stage on tiles, only in the
        tiles that the stages since the last fill computed (``_dirty``, :mod:`.driver`, "Active
        set"): elsewhere U is the state whose primitives the work arrays hold, bit for bit; the
        maxima of the time step are then kept per tile."""
        w = self.w
        kt2d.fill_ghosts(*U)
        prims = (w["u"], w["v"], w["c"], w["h15"], w["st"])
        d = self._dirty
        if d is None or not self._active_set:
            (kt2d.primitives if self._par() else kt2d.primitives_serial)(U[0].shape[0], *U, self.h_dry, self.sqrt_gc,
                                                                         *prims, w["rowmax"])
            self._tmax_ok = False
        else:
            runs = d if self._tmax_ok else self._all_runs
            (kt2d.primitives_tiles if self._par() else kt2d.primitives_tiles_serial)(
                runs, self._tile_edges[1], self._tile_of[0], self._tile_of[1], *U, self.h_dry, self.sqrt_gc, *prims,
                w["tmax"])
            self._tmax_ok = True
        if self._active_set:
            self._dirty = self._no_runs  # the primitives are those of U

    def _row_maxima(self):
        """(max |u| + c, max |v| + c, max h) over the interior, from the maxima per row or per tile
        of the last ``_fill`` (each folded from +0.0 with ``gt_max``: the same values)."""
        if self._tmax_ok:
            tm = self.w["tmax"]
            return float(tm[:, :, 0].max()), float(tm[:, :, 1].max()), float(tm[:, :, 2].max())
        rm = self.w["rowmax"][2:-2]
        return float(rm[:, 0].max()), float(rm[:, 1].max()), float(rm[:, 2].max())

    def _speeds(self):
        ax, ay, hmax = self._row_maxima()
        return ax / self.dx + ay / self.dy, hmax

    def _face_fluxes(self, U):
        """Fluxes on every face (on the faces of the active tiles when the driver gives them; the
        others keep their values, which are those of the current state); returns (0, net outflow
        rate through the four sides [m^3/s])."""
        w = self.w
        args = (U[0], w["u"], w["v"], w["c"], w["h15"], w["st"], self.face_rules, self.theta, self.half_gc,
                self.nu, self.dx, self.dy, w["FXh"], w["FXm"], w["FXn"], w["FYh"], w["FYm"], w["FYn"])
        act = self._act
        if act is None:
            (kt2d.face_fluxes if self._par() else kt2d.face_fluxes_serial)(U[0].shape[0] - 2, *args)
        elif act.runs.size:
            (kt2d.face_fluxes_tiles if self._par() else kt2d.face_fluxes_tiles_serial)(
                act.runs, self._tile_edges[1], self._tile_of[0], self._tile_of[1], act.comp, *args)
        FXh, FYh = w["FXh"], w["FYh"]
        return 0.0, ((float(np.sum(FXh[-1])) - float(np.sum(FXh[0]))) * self.dy +
                     (float(np.sum(FYh[:, -1])) - float(np.sum(FYh[:, 0]))) * self.dx)

    def _stage_update(self, U0, U, a0, a1, dt, qsrc, Uout):
        w = self.w
        args = (*U0, *U, w["u"], w["v"], w["c"], w["FXh"], w["FXm"], w["FXn"], w["FYh"], w["FYm"], w["FYn"], self.src,
                qsrc, a0, a1, dt, self.dx, self.dy, self.g_sin, self.gc, self.h_dry, self.law, self.p, *Uout)
        act = self._act
        if act is None:
            (kt2d.update if self._par() else kt2d.update_serial)(*args)
        elif act.runs.size:
            (kt2d.update_tiles if self._par() else kt2d.update_tiles_serial)(
                act.runs, self._tile_of[0], self._tile_of[1], act.chg, act.fix, *args)

    def max_speeds(self):
        """(max |u| + c, max |v| + c, max h) of the current state."""
        self._fill(self._fields(), self.t)
        return self._row_maxima()


class KT1D(Solver):
    """The 1-D KT solver on nx cells of width dx (same point kernels as :class:`KT2D`)."""

    def __init__(self, nx, dx, *, g=9.81, zeta=0.0, nu=0.0, law="none", params=None,
                 theta=THETA_THESIS, cfl=CFL_THESIS, h_dry=H_DRY, dt_max=None, src=None):
        if int(nx) < 2:
            raise ValueError(f"nx must be >= 2, got {nx}")
        if not dx > 0:
            raise ValueError(f"dx must be > 0 m, got {dx!r}")
        self.nx, self.dx = int(nx), float(dx)
        self._init_common(g, zeta, nu, law, params, theta, cfl, h_dry, dt_max)
        P = self.nx + 4
        self.h, self.m = np.zeros(P), np.zeros(P)
        self._h1, self._m1 = np.zeros(P), np.zeros(P)
        self.w = kt1d.alloc(self.nx)
        self._init_grid((self.dx,), self.dx)
        self.set_source(src)

    @property
    def shape(self):
        return (self.nx,)

    @staticmethod
    def _interior(a):
        return a[2:-2]

    def set_state(self, h, hu=None):
        h = np.asarray(h, dtype=np.float64)
        if h.shape != (self.nx,):
            raise ValueError(f"h must have shape {(self.nx,)}, got {h.shape}")
        if np.any(h < 0) or not np.all(np.isfinite(h)):
            raise ValueError("h must be finite and >= 0 m")
        hu = np.zeros_like(h) if hu is None else np.asarray(hu, dtype=np.float64)
        self.h[2:-2] = h
        self.m[2:-2] = np.where(h <= self.h_dry, 0.0, hu)

    def get_state(self):
        return self.h[2:-2].copy(), self.m[2:-2].copy()

    # ---- driver hooks (thesislib.numerics.driver)
    def _fields(self):
        return self.h, self.m

    def _fields1(self):
        return self._h1, self._m1

    def _fill(self, U, t):
        w = self.w
        kt1d.fill_ghosts(*U)
        kt1d.primitives(*U, self.h_dry, self.sqrt_gc, w["u"], w["c"], w["h15"], w["st"], w["rowmax"])

    def _speeds(self):
        ax, _, hmax = self.w["rowmax"]
        return float(ax) / self.dx, float(hmax)

    def _face_fluxes(self, U):
        """Fluxes on the nx + 1 faces; returns (0, net outflow rate through both ends [m^2/s])."""
        w = self.w
        kt1d.face_fluxes(U[0], w["u"], w["c"], w["h15"], w["st"], self.face_rules, self.theta, self.half_gc, self.nu,
                         self.dx, w["Fh"], w["Fm"])
        return 0.0, float(w["Fh"][-1]) - float(w["Fh"][0])

    def _stage_update(self, U0, U, a0, a1, dt, qsrc, Uout):
        w = self.w
        kt1d.update(*U0, *U, w["u"], w["c"], w["Fh"], w["Fm"], self.src, qsrc, a0, a1, dt, self.dx,
                    self.g_sin, self.gc, self.h_dry, self.law, self.p, *Uout)
