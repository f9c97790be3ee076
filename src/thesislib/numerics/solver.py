r"""Time stepping around the KT kernels: SSP-RK2, the CFL step and mass budget.

:class:`KT2D` and :class:`KT1D` hold the padded state, call the kernels of
:mod:`.kt2d` / :mod:`.kt1d` and keep the volume budget (inflow and boundary
outflow, accumulated with the Runge-Kutta weights, so that
``volume() == volume0 + inflow - outflow`` to round-off).

Time step (the minimum of)
    CFL       dt = CFL / (max(|u| + c)/dx + max(|v| + c)/dy), c = sqrt(g cos(zeta) h);
              for CFL <= 1/2 the forward-Euler stage, hence SSP-RK2, keeps h >= 0
              (the KT coefficients are non-negative), so CFL must lie in (0, 1/2];
    viscous   dt = 1 / (4 nu sqrt(h_max) (1/dx^2 + 1/dy^2)), the explicit limit of
              the nu h^{3/2} strain-rate term (its largest eigenvalue is
              nu h^{1/2} |k|^2; the factor 4 instead of 2 covers the harmonic
              face mean, at most twice the smaller neighbour);
    inflow    dt = (CFL^2 / (g cos(zeta) S_max (1/dx + 1/dy)^2))^{1/3}, the step at
              which a source S_max filling a dry cell would reach the CFL limit
              (binds only on an empty domain);
    cap       an optional user maximum (the thesis's 1e-4 s), off by default;
    event     the next output time or change of the inflow schedule.
:attr:`binding` counts which one set each step.

Friction is given as a law name (``"none"``, ``"basal"``, ``"dynamic"``,
``"coulomb"``) and the packed parameters of
:func:`thesislib.friction.friction_params` (for ``"coulomb"``: ``[tan delta]``).
"""

from __future__ import annotations

import math

import numpy as np

from . import kt1d, kt2d
from .core import CFL_THESIS, H_DRY, LAWS, THETA_THESIS
from .options import check_options

# below this many cells the serial variants of the 2-D kernels are used (same results):
# on small grids the start-up of the thread pool costs more than the work
PARALLEL_MIN_CELLS = 20_000

REASONS = ("cfl", "viscous", "inflow", "cap", "event")


def _params(law, params):
    if law == "none":
        return np.zeros(8)
    if params is None:
        raise ValueError(f"friction law {law!r} needs params (thesislib.friction.friction_params(material))")
    p = np.zeros(8)
    a = np.asarray(params, dtype=np.float64).ravel()
    p[: a.size] = a
    if law == "coulomb" and not (p[0] >= 0.0):
        raise ValueError(f"the Coulomb coefficient tan(delta) must be >= 0, got {p[0]!r}")
    if law == "basal" and not np.isfinite(p[2]):
        raise ValueError("friction law 'basal' needs a static law (mu3 is NaN): use law 'dynamic'")
    return p


class _Base:
    def _init_common(self, g, zeta, nu, law, params, theta, cfl, h_dry, dt_max):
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
        self.p = _params(law, params)
        # slow-face rule of numerics.core.face_speeds: beta* of the basal law (off for the others)
        self.fr_slow = float(self.p[6]) if self.law == LAWS["basal"] else 0.0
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

    def _choose_dt(self, ax_dx, hmax, qsrc, dt_limit):
        cands = {}
        if ax_dx > 0.0:
            cands["cfl"] = self.cfl / ax_dx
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

    def volume(self) -> float:
        """Total volume sum(h) dx [dy] [m^3 (2-D) or m^2 (1-D)]."""
        return float(np.sum(self._interior(self.h))) * self._cell

    def state_dict(self) -> dict:
        """Exact state (for checkpoints)."""
        return {
            "t": self.t,
            "nsteps": self.nsteps,
            "inflow_volume": self.inflow_volume,
            "outflow_volume": self.outflow_volume,
            "binding": dict(self.binding),
        }

    def load_state_dict(self, d: dict) -> None:
        self.t = float(d["t"])
        self.nsteps = int(d["nsteps"])
        self.inflow_volume = float(d["inflow_volume"])
        self.outflow_volume = float(d["outflow_volume"])
        self.binding = {r: int(d["binding"].get(r, 0)) for r in REASONS}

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

    def _finish_step(self, dt, reason, qsrc, r0, r1):
        """Book-keeping after one SSP-RK2 step: volume budget (outflow averaged over the
        two stages), time, step count and which limit set dt."""
        self.outflow_volume += 0.5 * dt * (r0 + r1)
        self.inflow_volume += dt * qsrc * self._src_integral
        self.t += dt
        self.nsteps += 1
        self.binding[reason] += 1
        self.last_reason = reason
        return dt, reason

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


class KT2D(_Base):
    """The 2-D KT solver on an nx x ny grid of cells dx x dy (x downslope)."""

    def __init__(self, nx, ny, dx, dy, *, g=9.81, zeta=0.0, nu=0.0, law="none", params=None,
                 theta=THETA_THESIS, cfl=CFL_THESIS, h_dry=H_DRY, dt_max=None, src=None):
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
        self._cell = self.dx * self.dy
        self._inv_d2 = 1.0 / self.dx**2 + 1.0 / self.dy**2
        self._inv_d = 1.0 / self.dx + 1.0 / self.dy
        self.set_source(src)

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

    def get_state(self):
        return (self._interior(self.h).copy(), self._interior(self.m).copy(), self._interior(self.n).copy())

    def _par(self):
        if self.parallel is None:
            return self.nx * self.ny >= PARALLEL_MIN_CELLS
        return bool(self.parallel)

    def _prims(self, h, m, n):
        w = self.w
        kt2d.fill_ghosts(h, m, n)
        (kt2d.primitives if self._par() else kt2d.primitives_serial)(h, m, n, self.h_dry, self.sqrt_gc, w["u"], w["v"], w["c"], w["h15"], w["st"], w["rowmax"])

    def _fluxes(self, h):
        w = self.w
        (kt2d.face_fluxes if self._par() else kt2d.face_fluxes_serial)(h, w["u"], w["v"], w["c"], w["h15"], w["st"], self.fr_slow, self.theta, self.half_gc, self.nu,
                         self.dx, self.dy, w["FXh"], w["FXm"], w["FXn"], w["FYh"], w["FYm"], w["FYn"])
        FXh, FYh = w["FXh"], w["FYh"]
        return (float(np.sum(FXh[-1])) - float(np.sum(FXh[0]))) * self.dy + \
               (float(np.sum(FYh[:, -1])) - float(np.sum(FYh[:, 0]))) * self.dx

    def _update(self, h0, m0, n0, h, m, n, qsrc, a0, a1, dt, ho, mo, no):
        w = self.w
        (kt2d.update if self._par() else kt2d.update_serial)(h0, m0, n0, h, m, n, w["u"], w["v"], w["c"], w["FXh"], w["FXm"], w["FXn"],
                    w["FYh"], w["FYm"], w["FYn"], self.src, qsrc, a0, a1, dt, self.dx, self.dy,
                    self.g_sin, self.gc, self.h_dry, self.law, self.p, ho, mo, no)

    def max_speeds(self):
        """(max |u| + c, max |v| + c, max h) of the current state."""
        self._prims(self.h, self.m, self.n)
        rm = self.w["rowmax"][2:-2]
        return float(rm[:, 0].max()), float(rm[:, 1].max()), float(rm[:, 2].max())

    def step(self, qsrc: float = 0.0, dt_limit: float | None = None):
        """One SSP-RK2 step; returns (dt, reason)."""
        self._prims(self.h, self.m, self.n)
        rm = self.w["rowmax"][2:-2]
        ax, ay, hmax = float(rm[:, 0].max()), float(rm[:, 1].max()), float(rm[:, 2].max())
        dt, reason = self._choose_dt(ax / self.dx + ay / self.dy, hmax, qsrc, dt_limit)
        r0 = self._fluxes(self.h)
        self._update(self.h, self.m, self.n, self.h, self.m, self.n, qsrc, 0.0, 1.0, dt,
                     self._h1, self._m1, self._n1)
        self._prims(self._h1, self._m1, self._n1)
        r1 = self._fluxes(self._h1)
        self._update(self.h, self.m, self.n, self._h1, self._m1, self._n1, qsrc, 0.5, 0.5, dt,
                     self.h, self.m, self.n)
        return self._finish_step(dt, reason, qsrc, r0, r1)


class KT1D(_Base):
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
        self._cell = self.dx
        self._inv_d2 = 1.0 / self.dx**2
        self._inv_d = 1.0 / self.dx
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

    def _prims(self, h, m):
        w = self.w
        kt1d.fill_ghosts(h, m)
        kt1d.primitives(h, m, self.h_dry, self.sqrt_gc, w["u"], w["c"], w["h15"], w["st"], w["rowmax"])

    def _fluxes(self, h):
        w = self.w
        kt1d.face_fluxes(h, w["u"], w["c"], w["h15"], w["st"], self.fr_slow, self.theta, self.half_gc, self.nu, self.dx,
                         w["Fh"], w["Fm"])
        return float(w["Fh"][-1]) - float(w["Fh"][0])

    def _update(self, h0, m0, h, m, qsrc, a0, a1, dt, ho, mo):
        w = self.w
        kt1d.update(h0, m0, h, m, w["u"], w["c"], w["Fh"], w["Fm"], self.src, qsrc, a0, a1, dt, self.dx,
                    self.g_sin, self.gc, self.h_dry, self.law, self.p, ho, mo)

    def step(self, qsrc: float = 0.0, dt_limit: float | None = None):
        self._prims(self.h, self.m)
        ax, _, hmax = self.w["rowmax"]
        dt, reason = self._choose_dt(float(ax) / self.dx, float(hmax), qsrc, dt_limit)
        r0 = self._fluxes(self.h)
        self._update(self.h, self.m, self.h, self.m, qsrc, 0.0, 1.0, dt, self._h1, self._m1)
        self._prims(self._h1, self._m1)
        r1 = self._fluxes(self._h1)
        self._update(self.h, self.m, self._h1, self._m1, qsrc, 0.5, 0.5, dt, self.h, self.m)
        return self._finish_step(dt, reason, qsrc, r0, r1)
