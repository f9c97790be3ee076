r"""The one time-stepping driver of every Kurganov-Tadmor solver: :class:`Solver`.

The semi-discrete scheme dU/dt = L(U) (face fluxes, sources) is advanced by the
two-stage strong-stability-preserving Runge-Kutta method (SSP-RK2, Heun)

    U^(1)   = U^n + dt L(U^n)                          stage weights (a0, a1) = (0, 1),
    U^{n+1} = U^n/2 + (U^(1) + dt L(U^(1)))/2          stage weights (a0, a1) = (1/2, 1/2),

each stage ending with the friction projection of :func:`.core.project_cell`
over tau = a1 dt (module doc of :mod:`.core`: it holds a cell exactly at rest while
the driving force stays below the static friction, ch. 3 eq. 2.6).  The spatial
scheme is the Kurganov & Tadmor (2000) central scheme of ch. 3 section 4.1.

What a model supplies (the hooks; ``U`` is the tuple of padded state arrays)
    ``_fields()``, ``_fields1()``
        the state arrays U^n (updated in place by the second stage) and the
        buffers of the intermediate stage U^(1), e.g. ``(self.h, self.m)``;
    ``_fill(U, t)``
        the boundary fill (ghost cells of the stage state at time t) and the
        primitives of U into the work arrays (velocities, wave speed, rest flags);
    ``_speeds()``
        from those primitives: (sum over the directions d of max(|u_d| + c)/dx_d [1/s],
        max h [m]), for the CFL and viscous limits;
    ``_face_fluxes(U)``
        the face fluxes of U into the work arrays; returns the boundary rates
        (inflow, outflow) in the units of :meth:`volume` per second, divided by
        ``_budget_scale`` (the rates of the two stages are averaged with the
        stage weights, so that ``volume() == volume0 + inflow - outflow`` to round-off);
    ``_stage_update(U0, U, a0, a1, dt, qsrc, Uout)``
        one numba array kernel: the flux divergence plus the sources (gravity,
        the mass source ``qsrc * src``, geometric terms) combined by
        :func:`.core.ssp_combine` and, as the last operation on each cell, the
        friction projection :func:`.core.project_cell` (the post-stage hook:
        written into the kernel, so the cell is read and written once);
    optionally ``_stage(...)`` (default: ``_face_fluxes`` then ``_stage_update``;
    a model with more fields adds its updates there, returning
    ``(inflow, outflow, *extra)``), ``_begin_step(dt)`` and ``_end_step(dt, s0, s1)``
    (``s0``, ``s1``: what the two stages returned), e.g. to move particles.

What the driver does, in this order, in :meth:`Solver.step`
    1. ``_fill(U^n, t)``; 2. ``_speeds()`` and :meth:`_choose_dt` (below);
    3. ``_begin_step(dt)``; 4. stage 1 into ``_fields1()``; 5. ``_fill(U^(1), t + dt)`` and
    ``_speeds()``; 6. stage 2 into ``_fields()`` (with the positivity check, below: if it
    fails, U^n is restored and back to 3 with a shorter dt); 7. ``_end_step(dt, s0, s1)``; 8. the volume budget,
    ``t += dt``, the step count and the record of the binding limit.

Time step: the minimum of (``REASONS``, ties to the earlier)
    cfl       dt = CFL / sum_d (max(|u_d| + c)/dx_d), c = sqrt(g cos(zeta) h); for
              CFL <= 1/2 the forward-Euler stage, hence SSP-RK2, keeps h >= 0 (the KT
              coefficients are non-negative), so CFL must lie in (0, 1/2];
    viscous   dt = 1 / (4 nu sqrt(h_max) sum_d 1/dx_d^2), the explicit limit of the
              nu h^{3/2} strain-rate term (its largest eigenvalue is nu h^{1/2} |k|^2;
              the factor 4 instead of 2 covers the harmonic face mean, at most twice
              the smaller neighbour);
    inflow    dt = (CFL^2 / (g cos(zeta) S_max (sum_d 1/dx_d)^2))^{1/3}, the step at which
              a source S_max filling a dry cell would reach the CFL limit (binds only
              on an empty domain);
    cap       an optional user maximum ``dt_max`` (the thesis's 1e-4 s), off by default;
    event     ``dt_limit``: the next output time or change of the inflow schedule;
    positivity  the step is redone, shorter (dt <- min(dt/2, CFL/a1)), when the speeds of the
              intermediate state U^(1) give dt a1 > 1/2, a1 = sum_d max(|u_d| + c)/dx_d of U^(1),
              and stage 2 made h < 0 somewhere (U^n is kept for that case only).

Positivity (h >= 0 for every h_dry > 0).  Each stage is a forward-Euler step of the KT scheme,
which keeps h >= 0 when dt sum_d max(|u_d| + c)/dx_d <= 1/2 at the stage's own state (Kurganov &
Tadmor 2000; the reconstructed face velocities lie between the cell velocities and the mass
diffusion speed of :func:`.core.face_speeds` is at least their modulus); SSP-RK2 is a convex
combination of such steps.  The step chosen from U^n satisfies this for stage 1, not
necessarily for stage 2: a cell below h_dry (zero momentum) that stage 1 wets just above h_dry
receives a momentum dt * (flux divergence) that is independent of its tiny thickness, so its
velocity m/h in U^(1) can exceed the speeds of U^n by orders of magnitude (with h_dry = 1e-7 m
on a 40 x 8 grid, dt a1 reached 30 and h fell to -42 m by t = 18 s).  Where dt a1 > 1/2 the stage-2 result
is checked (h >= 0 in every cell) and the step redone with a shorter dt if it fails; the
shortened steps converge to the bound, within which h >= 0 is proven.  A step whose stage 2
keeps h >= 0 is taken unchanged, so every run that stayed non-negative before gives the same
result bit for bit (the reference runs, the thesis's h_dry = 1e-5 m); only steps that produced
h < 0 change.
:attr:`Solver.binding` counts which one set each step, :attr:`Solver.last_reason` the last.

Active set (``active_set``; solvers with tiled kernels, today :class:`.solver.KT2D`).  The grid
is cut into tiles (``_init_active``; KT2D: 16 x 2 cells, each at least 2 cells wide, so that the
stencil of a tile, 2 cells, lies within the tile and its neighbours).  A stage computes only the
tiles that are not *fixed*: a tile is fixed at stage s when its computation at s left every cell
unchanged bit for bit, with U0 = U on the tile, no mass source, and :func:`.core.rest_is_fixed`
true for every cell (at rest, zero mass rate, h = +0 or normal, and either dry, or free of force,
or held by the static friction with a relative margin of 1e-9, far above the ~1e-15 rounding of
a1 dt and of the friction impulse); it stays fixed while no tile of its neighbourhood (itself and
its 8 neighbours) has changed since s.  Why it is exact: the update of a cell is a function of the
state on its stencil, of dt and of the stage weights; for a cell that passes these tests it
depends on neither dt nor the stage (h + dt 0 = h, 0.5 h + 0.5 h = h, the held momentum is a zero
whose sign is that of the rate), so an unchanged stencil gives the same, unchanged, cell.  A
skipped tile keeps its state in U^n (stage 2 writes in place) and in the buffer of U^(1) (which
holds it since the previous step's stage 1, the tile having not changed since), and its faces
keep their fluxes (the same inputs gave them), so the boundary outflow, the volume budget, the
primitives and the time step are those of full-domain stepping.  The primitives, too, are computed
only where the state can have changed: the driver records in ``_dirty`` the runs of the tiles that
the stage since the last ``_fill`` computed (None: unknown, after a reset, a full-domain stage or a
second stage without a ``_fill``), and a ``_fill`` that reads it (KT2D) computes the primitives of
those tiles and of the ghost cells, and the maxima of the time step per tile; on every other tile
the state is the one whose primitives the work arrays hold (stage 1's output there is U^n; stage
2's, in place, is U^(1)), and a maximum is the same bits whatever the grouping
(:func:`.core.gt_max`).  When a stage computes more than :attr:`Solver.active_max_fraction` of the
cells (KT2D: 0.55, about where the tile kernels and the record cost more than they save), the next
``ACTIVE_FULL_STAGES`` stages use the full-domain kernels and then the record starts afresh: a
choice of speed, with the same results.  The record (``_stable_at``, ``_changed_at`` per tile) is not saved in a
checkpoint: :meth:`reset_active` forgets it on ``set_state``, :meth:`load_state_dict`, a step
redone by the positivity check and a switch of ``active_set``, and the next stage computes every
tile.  A subclass that overrides :meth:`_stage` (fields of its own) cannot use it, and one whose
``_fill`` makes ghost cells that are not functions of the interior state (time-dependent
boundary values) must not.

The split follows the usual one of conservation-law frameworks: Basilisk's
``conservation.h`` (the user supplies the fluxes) on ``predictor-corrector.h``
(the stepping), with friction applied after each stage like an event; PyClaw's
``dq_src`` source hook; py-pde's post-step hook.  Here the hooks are Python
methods that each call one numba array kernel over the whole grid (no per-cell
Python).

A new model: subclass :class:`Solver`, call :meth:`Solver._init_common` and
:meth:`Solver._init_grid` in ``__init__``, allocate the state and work arrays,
define ``shape`` (the interior grid shape) and ``_interior(a)`` (used by
:meth:`Solver.volume` and :meth:`Solver.set_source`), call ``set_source(src or None)``,
and supply the hooks above (the 1-D, 2-D and radial solvers of
:mod:`.solver` and :mod:`.ktradial` are complete examples of a few lines each).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .core import LAWS, LAW_BASAL, face_rules
from .options import check_options, pack_friction
from ..friction import P_BETA_STAR

REASONS = ("cfl", "viscous", "inflow", "cap", "event", "positivity")
POSITIVITY_BOUND = 0.5  # dt sum_d max(|u_d| + c)/dx_d at which a forward-Euler KT stage keeps h >= 0
MAX_RETRIES = 60  # halvings of a step before giving up (module doc, positivity)


@nb.njit(cache=True)
def _admissible(fields):
    """True when every value of every field (a tuple of C-contiguous arrays of one type) is
    finite and the first field (h) is >= 0: one pass with an early exit, the fast path of
    :meth:`Solver.invalid_cell`."""
    for k in range(len(fields)):
        a = fields[k].ravel()
        if k == 0:
            for v in a:
                if not (0.0 <= v < math.inf):  # NaN fails both comparisons
                    return False
        else:
            for v in a:
                if not (abs(v) < math.inf):
                    return False
    return True


@nb.njit(cache=True)
def _choose_tiles(stable_at, changed_at, e0, e1, comp, runs):
    """The tiles of a stage on a 2-D grid of tiles: comp[bi, bj] = 0 where the tile is fixed
    (stable_at >= 0) and no tile of its neighbourhood (itself and its 8 neighbours) has changed
    since (changed_at < stable_at), else 1; runs[:r] = (e0[bi], e0[bi + 1], e1[start], e1[stop])
    for the maximal runs start <= bj < stop of computed tiles of each tile row, row by row, left to
    right (``e0``/``e1``: the tile edges per axis).  Returns r."""
    TR, TC = stable_at.shape
    r = 0
    for bi in range(TR):
        i0 = max(bi - 1, 0)
        i1 = min(bi + 2, TR)
        start = -1
        for bj in range(TC + 1):
            on = False
            if bj < TC:
                s = stable_at[bi, bj]
                on = s < 0
                if not on:
                    near = changed_at[i0, max(bj - 1, 0)]
                    for ii in range(i0, i1):
                        for jj in range(max(bj - 1, 0), min(bj + 2, TC)):
                            near = max(near, changed_at[ii, jj])
                    on = not near < s
                comp[bi, bj] = 1 if on else 0
            if on and start < 0:
                start = bj
            elif not on and start >= 0:
                runs[r, 0] = e0[bi]
                runs[r, 1] = e0[bi + 1]
                runs[r, 2] = e1[start]
                runs[r, 3] = e1[bj]
                r += 1
                start = -1
    return r


@nb.njit(cache=True)
def _record_tiles(comp, chg, fix, k, changed_at, stable_at, ncells):
    """The record after stage k (:meth:`Solver._active_end`): on every computed tile, changed_at = k
    where it changed, stable_at = k where it is a fixed point, else -1.  Returns the cells computed."""
    done = 0
    TR, TC = comp.shape
    for bi in range(TR):
        for bj in range(TC):
            if comp[bi, bj] != 0:
                if chg[bi, bj] != 0:
                    changed_at[bi, bj] = k
                stable_at[bi, bj] = k if fix[bi, bj] != 0 else -1
                done += ncells[bi, bj]
    return done


class _ActiveTiles:
    """The tiles computed in one stage, for the kernels: ``comp`` (uint8 grid of tiles, 1 where
    computed), ``runs`` (int64 (R, 2 d): interior index ranges, lo/hi per axis, of the maximal runs
    of computed tiles along the last axis), and the flags the kernels write per tile, ``chg`` (1:
    changed) and ``fix`` (1 on entry; 0: not a fixed point)."""

    __slots__ = ("comp", "runs", "chg", "fix")

    def __init__(self, comp, runs):
        self.comp = comp
        self.runs = runs
        self.chg = np.zeros_like(comp)
        self.fix = np.ones_like(comp)


class Solver:
    """SSP-RK2 template around the KT kernels: time step, stages, volume budget (module doc)."""

    # ------------------------------------------------------------- set-up
    #: names of the fields of ``_fields()`` in messages (:meth:`invalid_cell`); the first is h
    _field_names: tuple = ("h", "hu", "hv")
    #: attributes that a stage changes besides the fields (counters); restored when a step is redone
    _retry_attrs: tuple = ()
    #: the tiles of the active set (module doc), set by :meth:`_init_active`; None: no active set
    _tiles = None
    _act = None  # the tiles to compute in the current stage (an _ActiveTiles), else None: every cell
    #: the runs of tiles (as ``_ActiveTiles.runs``) in which the state may differ from the one whose
    #: primitives the work arrays hold: the tiles computed since the last ``_fill``; None: unknown
    #: (every cell).  Kept by the driver, consumed by a ``_fill`` that computes only those (module
    #: doc, active set)
    _dirty = None
    _active_set = False
    #: the active set steps the full domain, with the full-domain kernels, for ACTIVE_FULL_STAGES
    #: stages after a stage that computed more than this fraction of the cells (the stage after a
    #: reset, which computes every tile, does not count); None: never.  A choice of speed only:
    #: either way the results are those of full-domain stepping (module doc, active set)
    active_max_fraction = None
    ACTIVE_FULL_STAGES = 200

    def _init_common(self, g, zeta, nu, law, params, theta, cfl, h_dry, dt_max):
        """Validate and store the physical and numerical options; zero the clock and budget."""
        check_options(cfl=cfl, theta=theta, h_dry=h_dry, nu=nu, law=law, dt_max=dt_max)
        self.g = float(g)
        self.zeta = float(zeta)
        self.gc = self.g * math.cos(self.zeta)
        self.g_sin = self.g * math.sin(self.zeta)
        self.sqrt_gc = math.sqrt(self.gc)
        self.half_gc = 0.5 * self.gc
        self.nu = float(nu)
        self.law_name = law
        self.law = LAWS[law]
        self.p = pack_friction(law, params)
        # slow-face rule of numerics.core.face_speeds: beta* of the basal law (off for the others)
        self.fr_slow = float(self.p[P_BETA_STAR]) if self.law == LAW_BASAL else 0.0
        self.set_face_rules()
        self.theta = float(theta)
        self.cfl = float(cfl)
        self.h_dry = float(h_dry)
        self.dt_max = dt_max
        self.t = 0.0
        self.nsteps = 0
        self.inflow_volume = 0.0
        self.outflow_volume = 0.0
        self.binding = {r: 0 for r in REASONS}
        self.last_reason = None
        self._budget_scale = 1.0

    def set_face_rules(self, held_face: bool = True, slow_face: bool = True) -> None:
        """Switch the held-face and slow-face rules of :func:`.core.face_speeds` (both on by
        default; both off: the standard KT local speeds on every face).  Sets
        :attr:`face_rules`, the packed argument of the face-flux kernels."""
        self.face_rules = face_rules(held_face, slow_face, self.fr_slow)
        self.held_face, self.slow_face = bool(held_face), bool(slow_face)

    def _init_grid(self, spacings, cell):
        """Grid constants of the time step: cell spacings (dx[, dy]) [m] and the cell measure
        ``cell`` that :meth:`volume` and :meth:`set_source` multiply by."""
        self._cell = cell
        self._inv_d2 = sum(1.0 / d**2 for d in spacings)
        self._inv_d = sum(1.0 / d for d in spacings)

    def _init_active(self, active_set: bool, tile: tuple) -> None:
        """Tiles of the active set (module doc): blocks of ``tile`` cells (per direction of
        ``shape``; a remainder of one cell is merged into the last block, so that every tile is at
        least 2 cells wide and the stencil of a tile lies within it and its neighbour tiles)."""
        if len(self.shape) != 2 or len(tile) != 2:
            raise ValueError(f"active-set tiles: a 2-D grid and a 2-D tile, got shape {self.shape!r}, tile {tile!r}")
        edges = []
        for n, t in zip(self.shape, tile):
            if int(t) < 2:
                raise ValueError(f"active-set tiles must be at least 2 cells wide, got {tile!r}")
            e = list(range(0, n, int(t))) + [n]
            if len(e) > 2 and e[-1] - e[-2] < 2:
                del e[-2]
            edges.append(np.array(e, dtype=np.int64))
        grid = tuple(len(e) - 1 for e in edges)
        idx = np.indices(grid).reshape(len(grid), -1).T
        bounds = np.empty((idx.shape[0], 2 * len(grid)), dtype=np.int64)
        for a, e in enumerate(edges):
            bounds[:, 2 * a] = e[idx[:, a]]
            bounds[:, 2 * a + 1] = e[idx[:, a] + 1]
        self._tiles = bounds
        self._tile_grid = grid
        self._tile_ncells = np.prod(bounds[:, 1::2] - bounds[:, 0::2], axis=1).reshape(grid)
        self._tile_edges = edges  # per axis: the first cell of every tile, and n
        # per axis: the tile of every cell
        self._tile_of = [np.repeat(np.arange(len(e) - 1, dtype=np.int64), np.diff(e)) for e in edges]
        self._tile_total = int(self._tile_ncells.sum())
        self._runs_buf = np.empty((grid[0] * ((grid[1] + 1) // 2), 4), dtype=np.int64)  # most runs a stage can have
        self._all_runs = self._choose(np.full(grid, -1, dtype=np.int64), np.zeros(grid, dtype=np.int64))[1]
        self._no_runs = self._all_runs[:0]
        self._kstage = 0
        self._reset_at = 0  # the stage that follows the last reset of the record (it computes every tile)
        self._full_until = 0  # stages before this one step the full domain (active_max_fraction)
        self.active_cells = 0  # cell-stages computed / possible since the solver was made (diagnostic)
        self.active_total = 0
        self.active_set = active_set

    @property
    def active_set(self) -> bool:
        """Active-set stepping on (module doc; bit-identical to full-domain stepping)."""
        return self._active_set

    @active_set.setter
    def active_set(self, on: bool) -> None:
        on = bool(on)
        if on and self._tiles is None:
            raise ValueError(f"active_set: {type(self).__name__} has no active-set kernels (use active_set=False)")
        if on and type(self)._stage is not Solver._stage:
            raise ValueError(f"active_set: {type(self).__name__} overrides _stage (fields the active set does not "
                             "track); use active_set=False")
        self._active_set = on
        self.reset_active()

    def reset_active(self) -> None:
        """Forget what the active set knows: the next stage computes every cell.  Called by
        ``set_state``, :meth:`set_source`, :meth:`load_state_dict` and a redone step; call it after
        writing into the state arrays directly or changing a physical or numerical parameter."""
        self._dirty = None  # and the next _fill computes every cell's primitives
        if self._tiles is not None:
            self._stable_at = np.full(self._tile_grid, -1, dtype=np.int64)
            self._changed_at = np.full(self._tile_grid, self._kstage - 1, dtype=np.int64)
            self._reset_at = self._kstage
            self._full_until = 0

    def active_fraction(self) -> float:
        """Cells computed over cells stepped, over every stage since the solver was made (1 without
        the active set)."""
        return self.active_cells / self.active_total if self.active_total else 1.0

    def _active_begin(self) -> None:
        """The tiles to compute in this stage: all but those that are fixed (their last computation,
        at stage s, left them unchanged and :func:`.core.rest_is_fixed` held for every cell) and
        whose neighbourhood (the tile and its neighbours) has not changed since stage s
        (:func:`_choose_tiles`, one numba pass over the grid of tiles)."""
        if not self._active_set:
            self._act = None
            return
        if self._full_until:  # stepping the full domain for a while (active_max_fraction)
            if self._kstage < self._full_until:
                self._act = None
                return
            self.reset_active()  # those stages kept no record: this one computes every tile
        comp, runs = self._choose(self._stable_at, self._changed_at)
        self._act = _ActiveTiles(comp, runs)

    def _choose(self, stable_at, changed_at):
        """(comp, runs) of :class:`_ActiveTiles` from a record (:func:`_choose_tiles`)."""
        comp = np.empty(self._tile_grid, dtype=np.uint8)
        r = _choose_tiles(stable_at, changed_at, self._tile_edges[0], self._tile_edges[1], comp, self._runs_buf)
        return comp, self._runs_buf[:r].copy()

    def _active_end(self) -> None:
        a = self._act
        k = self._kstage
        if a is not None:
            done = _record_tiles(a.comp, a.chg, a.fix, k, self._changed_at, self._stable_at, self._tile_ncells)
            total = self._tile_total
            # the tiles this stage wrote; after two stages without a _fill between them, unknown
            d = self._dirty
            self._dirty = a.runs if d is not None and d.shape[0] == 0 else None
            self.active_cells += done
            self.active_total += total
            self._act = None
            fmax = self.active_max_fraction
            if fmax is not None and k > self._reset_at and done > fmax * total:
                # more computed than pays: the full-domain kernels (the same results, without the
                # record's bookkeeping) for ACTIVE_FULL_STAGES stages, then a fresh record
                self._full_until = k + 1 + self.ACTIVE_FULL_STAGES
        elif self._active_set:  # a full-domain stage of active_max_fraction
            self._dirty = None
            n = self._tile_total
            self.active_cells += n
            self.active_total += n
        self._kstage = k + 1

    def _run_stage(self, U0, U, a0, a1, dt, qsrc, Uout):
        """:meth:`_stage` on the active set of this stage (every cell without it)."""
        if self._tiles is None:
            return self._stage(U0, U, a0, a1, dt, qsrc, Uout)
        self._active_begin()
        try:
            rates = self._stage(U0, U, a0, a1, dt, qsrc, Uout)
        except BaseException:
            self._act = None
            self.reset_active()
            raise
        self._active_end()
        return rates

    # ------------------------------------------------------------- hooks (module doc)
    def _fields(self):
        raise NotImplementedError

    def _fields1(self):
        raise NotImplementedError

    def _fill(self, U, t):
        raise NotImplementedError

    def _speeds(self):
        raise NotImplementedError

    def _face_fluxes(self, U):
        raise NotImplementedError

    def _stage_update(self, U0, U, a0, a1, dt, qsrc, Uout):
        raise NotImplementedError

    def _stage(self, U0, U, a0, a1, dt, qsrc, Uout):
        """One stage: face fluxes of U, then the update into Uout; returns the boundary rates."""
        rates = self._face_fluxes(U)
        self._stage_update(U0, U, a0, a1, dt, qsrc, Uout)
        return rates

    def _begin_step(self, dt):
        pass

    def _end_step(self, dt, s0, s1):
        pass

    # ------------------------------------------------------------- stepping
    def _choose_dt(self, a_dx, hmax, qsrc, dt_limit):
        """(dt, reason) from a_dx = sum_d max(|u_d| + c)/dx_d, h_max, the source rate and dt_limit."""
        cands = {}
        if a_dx > 0.0:
            cands["cfl"] = self.cfl / a_dx
        if self.nu > 0.0 and hmax > 0.0:
            cands["viscous"] = 1.0 / (4.0 * self.nu * math.sqrt(hmax) * self._inv_d2)
        smax = qsrc * self._src_max
        if smax > 0.0:
            cands["inflow"] = (self.cfl**2 / (self.gc * smax * self._inv_d**2)) ** (1.0 / 3.0)
        if self.dt_max is not None:
            cands["cap"] = float(self.dt_max)
        if dt_limit is not None and math.isfinite(dt_limit):
            cands["event"] = float(dt_limit)
        if not cands:
            raise ValueError("nothing limits the time step (dry, static domain without inflow): give dt_limit")
        reason = min(cands, key=lambda k: (cands[k], REASONS.index(k)))
        return cands[reason], reason

    def step(self, qsrc: float = 0.0, dt_limit: float | None = None):
        """One SSP-RK2 step (module doc); returns (dt, reason).

        ``qsrc``: the rate of the mass source qsrc * src [m/s per unit of src];
        ``dt_limit``: the largest step allowed by the caller (events) [s]."""
        U0 = self._fields()
        U1 = self._fields1()
        t = self.t
        self._fill(U0, t)
        a_dx, hmax = self._speeds()
        dt, reason = self._choose_dt(a_dx, hmax, qsrc, dt_limit)
        kept = {k: getattr(self, k) for k in self._retry_attrs}
        for _ in range(MAX_RETRIES + 1):
            self._begin_step(dt)
            s0 = self._run_stage(U0, U0, 0.0, 1.0, dt, qsrc, U1)
            self._fill(U1, t + dt)
            a_dx1 = self._speeds()[0]
            # stage 2 is proven to keep h >= 0 only within the bound; beyond it, keep U^n to redo the step
            # (a NaN speed is left to the caller's state check)
            guarded = dt * a_dx1 > POSITIVITY_BOUND
            saved = [a.copy() for a in U0] if guarded else None
            s1 = self._run_stage(U0, U1, 0.5, 0.5, dt, qsrc, U0)
            if not guarded or not (float(self._interior(U0[0]).min()) < 0.0):
                break
            # h < 0: back to U^n, redo the step with a shorter dt (it converges to the bound)
            for a, b in zip(U0, saved):
                a[...] = b
            for k, v in kept.items():
                setattr(self, k, v)
            self.reset_active()  # the state went back: the active set's record no longer applies
            self._fill(U0, t)  # the primitives of U^n again (the work arrays hold those of U^(1))
            dt = min(0.5 * dt, self.cfl / a_dx1) if a_dx1 < math.inf else 0.5 * dt
            reason = "positivity"
        else:
            raise FloatingPointError(f"t = {t!r} s: no time step >= {dt:.3g} s keeps h >= 0 "
                                     f"(stage-2 speeds {a_dx1!r} 1/s)")
        self._end_step(dt, s0, s1)
        # volume budget: boundary rates averaged with the stage weights, plus the source
        self.inflow_volume += self._budget_scale * 0.5 * dt * (s0[0] + s1[0]) + dt * qsrc * self._src_integral
        self.outflow_volume += self._budget_scale * 0.5 * dt * (s0[1] + s1[1])
        self.t += dt
        self.nsteps += 1
        self.binding[reason] += 1
        self.last_reason = reason
        return dt, reason

    def advance(self, t_end: float, qsrc: float = 0.0, callback=None) -> int:
        """Step until t == t_end exactly (the last step is shortened); returns steps taken."""
        k = 0
        while self.t < t_end:
            self.step(qsrc=qsrc, dt_limit=t_end - self.t)
            if self.t > t_end or (t_end - self.t) < 1e-12 * max(1.0, abs(t_end)):
                self.t = t_end
            k += 1
            if callback is not None:
                callback(self)
        return k

    # ------------------------------------------------------------- sources, volume, records
    def set_source(self, src):
        """Spatial shape of the mass source [1/m^2 in 2-D, 1/m in 1-D]; the source is qsrc * src [m/s]."""
        if src is None:
            src = np.zeros(self.shape)
        src = np.ascontiguousarray(src, dtype=np.float64)
        if src.shape != self.shape or np.any(src < 0) or not np.all(np.isfinite(src)):
            raise ValueError(f"src must be a finite non-negative array of shape {self.shape}")
        self.src = src
        self._src_max = float(src.max())
        self._src_integral = float(np.sum(src)) * self._cell
        self.reset_active()  # a fixed tile has no source

    def invalid_cell(self):
        """None when the state is admissible, else ``(variable, cell, value)`` of the first
        offending interior cell: h < 0, or a value of any field that is not finite.  ``variable``
        is one of :attr:`_field_names`, ``cell`` the interior index tuple.  (One numba pass over
        the padded arrays; the interior cell is located only when it fails.)"""
        U = tuple(self._fields())
        if _admissible(U):  # the padded arrays, ghost cells included, are admissible
            return None
        for k, (name, a) in enumerate(zip(self._field_names, U)):
            v = self._interior(a)
            lo, hi = float(v.min()), float(v.max())  # a NaN propagates into both
            if (lo >= 0.0 if k == 0 else lo > -math.inf) and hi < math.inf:
                continue
            bad = ~np.isfinite(v) | (v < 0.0) if k == 0 else ~np.isfinite(v)
            idx = np.unravel_index(int(np.argmax(bad)), v.shape)
            return name, tuple(int(i) for i in idx), float(v[idx])
        return None

    def volume(self) -> float:
        """Total volume sum(h) dx [dy] [m^3 (2-D) or m^2 (1-D)]."""
        return float(np.sum(self._interior(self.h))) * self._cell

    def state_dict(self) -> dict:
        """Exact state of the clock and the budget (for checkpoints; the fields are saved apart)."""
        return {
            "t": self.t,
            "nsteps": self.nsteps,
            "inflow_volume": self.inflow_volume,
            "outflow_volume": self.outflow_volume,
            "binding": dict(self.binding),
        }

    def load_state_dict(self, d: dict) -> None:
        """The clock and budget of :meth:`state_dict`; the active set starts afresh (it is rebuilt
        by the first stage, which computes every cell)."""
        self.reset_active()
        self.t = float(d["t"])
        self.nsteps = int(d["nsteps"])
        self.inflow_volume = float(d["inflow_volume"])
        self.outflow_volume = float(d["outflow_volume"])
        self.binding = {r: int(d["binding"].get(r, 0)) for r in REASONS}
