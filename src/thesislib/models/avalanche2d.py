r"""Chapter 3: the 2-D viscous depth-averaged avalanche model with an inflow source.

Equations (ch. 3 eqs 2.2-2.6, conservative form 4.1-4.5), U = (h, hu, hv):
    h_t + (hu)_x + (hv)_y = S_inflow,
    (hu)_t + (hu^2 + g cos(zeta) h^2/2)_x + (huv)_y
        = g h cos(zeta) (tan zeta - mu_b e1)
          + [nu h^{3/2} u_x]_x + [nu h^{3/2} (u_y + v_x)/2]_y,
    (hv)_t + (huv)_x + (hv^2 + g cos(zeta) h^2/2)_y
        = -g h cos(zeta) mu_b e2
          + [nu h^{3/2} (u_y + v_x)/2]_x + [nu h^{3/2} v_y]_y,
with the three-regime friction mu_b of :mod:`thesislib.friction` (eqs 2.7-2.12,
direction e of eq. 2.6) and nu from :func:`thesislib.friction.nu` (2.15).
Solved with :class:`thesislib.numerics.KT2D` (KT 2000, theta = 2, SSP-RK2,
CFL 0.225, h_dry = 1e-5 m as in the thesis, section 4.1) on x in [0, Lx]
(downslope), y in [-Ly/2, Ly/2]; zero-gradient (outflow) ghost cells on every
side, so mass leaving through the bottom x = Lx is an outflow (the flow does
not reach the other sides, where h = 0 trivially, as in the thesis).

Inflow (ch. 3 eqs 4.6-4.9)
    S_inflow = S~ (R^2 - (x - x0)^2 - y^2)^2 inside the circle of radius R
    centred at (x0, 0), S~ = 3 Q_M/(pi rho R^6), so that its integral is
    Q = Q_M/rho.  On the grid the cell-centre values of (R^2 - r^2)^2 are
    normalised so that the discrete source integrates to Q exactly (the mass
    budget then closes to round-off); :func:`inflow_normalisation` gives S~
    for comparison.  Q_M(t) follows a piecewise-constant schedule
    ((t0, QM0), (t1, QM1), ...), e.g. 85 g/s until 100 s and then 0 (fig. 3.14).

Differences from the thesis (kept honest, see the chapter notebook):
    * static cells are held at exactly zero momentum by the friction projection
      and do not exchange mass through numerical diffusion, so levees do not
      creep and the thesis's 1e-4 s cap is not needed (``dt_max=1e-4``
      restores it for comparison);
    * below h_dry only the momentum is set to zero; the thickness is kept, so
      mass is conserved exactly (the thesis zeroes both);
    * the tangential momentum flux is the mass flux times the upwind tangential
      velocity instead of the KT central value: KT's diffusion at the speed
      |u| + c would act as a lateral stress a few times nu h^{3/2} u_y at the
      channel edges on the thesis grid, and static levees would absorb it
      (see :mod:`thesislib.numerics.core`);
    * KT local speeds are taken from the two cells next to a face (an upper
      bound of the face values' spectral radius), avoiding square roots per face.

Output: a compressed ``.npz`` with x, y, t and h, hu, hv at the requested
times (shape (nt, nx, ny)), the volume budget at those times, optional point
probes at every step, and ``params`` (a JSON record of every parameter and of
the run: steps, which time-step limit bound, threads).  :func:`load` reads it.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import friction as fr
from ..materials import PRESETS, SAND_TAKAGI2011, Material, deg
from ..numerics import CFL_THESIS, H_DRY, KT2D, THETA_THESIS
from .runio import RunLoop, atomic_savez, load_result

FORMAT = "thesislib.avalanche2d/1"


def inflow_normalisation(QM: float, rho: float, R: float) -> float:
    """S~ = 3 Q_M/(pi rho R^6) (ch. 3 eq. 4.9) [m^-3 s^-1]."""
    return 3.0 * QM / (math.pi * rho * R**6)


def inflow_shape(x: np.ndarray, y: np.ndarray, x0: float, R: float) -> np.ndarray:
    """(R^2 - r^2)^2 at the cell centres inside the circle (eq. 4.6), normalised
    so that sum(shape) dx dy = 1 [m^-2]."""
    dx = float(x[1] - x[0])
    dy = float(y[1] - y[0])
    X, Y = np.meshgrid(x, y, indexing="ij")
    r2 = (X - x0) ** 2 + Y**2
    w = np.where(r2 <= R * R, (R * R - r2) ** 2, 0.0)
    return w / (np.sum(w) * dx * dy)


@dataclass(frozen=True)
class Avalanche2DParams:
    """Parameters of one chapter-3 run (SI units; QM in kg/s)."""

    material: Material = SAND_TAKAGI2011
    Lx: float = 2.5
    Ly: float = 0.3
    nx: int = 1000
    ny: int = 300
    R: float = 0.025
    x0: float = 0.15
    schedule: tuple = ((0.0, 0.085),)  # (t_start [s], Q_M [kg/s]), piecewise constant
    t_end: float = 100.0
    output_times: tuple = ()
    cfl: float = CFL_THESIS
    theta: float = THETA_THESIS
    h_dry: float = H_DRY
    dt_max: float | None = None  # the thesis's cap is 1e-4 s; None: CFL alone
    viscous: bool = True
    probes: tuple = ()  # (x, y) points whose h, hu, hv are recorded every step
    output_dtype: str = "float32"
    name: str = ""

    @property
    def dx(self) -> float:
        return self.Lx / self.nx

    @property
    def dy(self) -> float:
        return self.Ly / self.ny

    def grid(self):
        x = (np.arange(self.nx) + 0.5) * self.dx
        y = -0.5 * self.Ly + (np.arange(self.ny) + 0.5) * self.dy
        return x, y

    def validate(self) -> None:
        """Raise ValueError for every inconsistent parameter, before any computation."""
        for pname in ("Lx", "Ly", "R", "t_end"):
            v = getattr(self, pname)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{pname} must be a positive finite number, got {v!r}")
        if int(self.nx) != self.nx or int(self.ny) != self.ny or self.nx < 4 or self.ny < 4:
            raise ValueError(f"nx and ny must be integers >= 4, got nx = {self.nx!r}, ny = {self.ny!r}")
        if not (0.0 < self.cfl <= 0.5):
            raise ValueError(f"cfl must lie in (0, 0.5], got {self.cfl!r} (the thesis uses 0.225)")
        if not (1.0 <= self.theta <= 2.0):
            raise ValueError(f"theta must lie in [1, 2], got {self.theta!r}")
        if not (self.h_dry > 0):
            raise ValueError(f"h_dry must be > 0 m, got {self.h_dry!r}")
        if self.dt_max is not None and not (self.dt_max > 0):
            raise ValueError(f"dt_max must be > 0 s or None, got {self.dt_max!r}")
        # inflow circle inside the domain and resolved by the grid
        if self.x0 - self.R < 0 or self.x0 + self.R > self.Lx or self.R > 0.5 * self.Ly:
            raise ValueError(
                f"the inflow circle (x0 = {self.x0!r} m, R = {self.R!r} m, centred at y = 0) falls off the domain "
                f"[0, {self.Lx!r}] x [{-0.5 * self.Ly!r}, {0.5 * self.Ly!r}] m: need R <= x0 <= Lx - R and R <= Ly/2"
            )
        hmax = max(self.dx, self.dy)
        if self.R < 2.0 * hmax:
            raise ValueError(
                f"the grid does not resolve the inflow circle: R = {self.R!r} m must be at least 2 cells, "
                f"R >= 2 max(dx, dy) = {2 * hmax:.4g} m (refine nx, ny)"
            )
        # schedule
        if len(self.schedule) == 0:
            raise ValueError("schedule must contain at least one (t_start, QM) pair")
        ts = [float(a) for a, _ in self.schedule]
        if ts[0] != 0.0 or any(b <= a for a, b in zip(ts, ts[1:])):
            raise ValueError(f"schedule times must start at 0 and increase strictly, got {ts}")
        for _, q in self.schedule:
            if not (math.isfinite(q) and q >= 0):
                raise ValueError(f"schedule mass fluxes QM must be finite and >= 0 kg/s, got {q!r}")
        for t in self.output_times:
            if not (0.0 <= t <= self.t_end):
                raise ValueError(f"output_times must lie in [0, t_end = {self.t_end!r}] s, got {t!r}")
        for xy in self.probes:
            px, py = xy
            if not (0 <= px <= self.Lx and abs(py) <= 0.5 * self.Ly):
                raise ValueError(f"probe {xy!r} lies outside the domain")
        if self.output_dtype not in ("float32", "float64"):
            raise ValueError(f"output_dtype must be 'float32' or 'float64', got {self.output_dtype!r}")
        # the viscous model holds only where nu > 0, i.e. zeta1 < zeta < zeta2
        if self.viscous:
            fr.nu(self.material)  # raises ValueError naming zeta and its valid range
        if self.material.zeta3 is None:
            raise ValueError(f"material {self.material.name!r} has no static friction law (zeta3); avalanche2d needs it")

    def nu(self) -> float:
        return float(fr.nu(self.material)) if self.viscous else 0.0

    def qm_at(self, t: float) -> float:
        q = self.schedule[0][1]
        for t0, qm in self.schedule:
            if t >= t0:
                q = qm
        return float(q)

    def to_json(self) -> dict:
        d = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.name == "material":
                v = v.as_dict(degrees=True)
            elif isinstance(v, tuple):
                v = [list(a) if isinstance(a, (tuple, list)) else a for a in v]
            d[f.name] = v
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "Avalanche2DParams":
        """Build from a config dict: ``material`` a preset name (``sand``, ``glass``, ...)
        or a dict of Material fields (angles in degrees), ``zeta_deg`` optional,
        ``schedule`` as [[t, QM_g_per_s], ...] under ``schedule_gs`` or in kg/s under ``schedule``."""
        d = dict(d)
        mat = d.pop("material", "sand")
        if isinstance(mat, str):
            if mat not in PRESETS:
                raise ValueError(f"material must be one of {sorted(PRESETS)}, got {mat!r}")
            mat = PRESETS[mat]
        elif isinstance(mat, dict):
            md = dict(mat)
            for k in ("zeta", "zeta1", "zeta2", "zeta3"):
                if md.get(k) is not None:
                    md[k] = deg(md[k])
            mat = Material(**md)
        if "zeta_deg" in d:
            mat = mat.at_slope(float(d.pop("zeta_deg")))
        if "schedule_gs" in d:
            d["schedule"] = tuple((float(t), float(q) * 1e-3) for t, q in d.pop("schedule_gs"))
        for k in ("schedule", "output_times", "probes"):
            if k in d:
                d[k] = tuple(tuple(a) if isinstance(a, (list, tuple)) else float(a) for a in d[k])
        known = {f.name for f in dataclasses.fields(cls)}
        bad = set(d) - known
        if bad:
            raise ValueError(f"unknown avalanche2d parameters {sorted(bad)}; known: {sorted(known)}")
        return cls(material=mat, **d)


def make_solver(p: Avalanche2DParams) -> KT2D:
    p.validate()
    x, y = p.grid()
    m = p.material
    return KT2D(p.nx, p.ny, p.dx, p.dy, g=m.g, zeta=m.zeta, nu=p.nu(), law="basal",
                params=fr.friction_params(m), theta=p.theta, cfl=p.cfl, h_dry=p.h_dry,
                dt_max=p.dt_max, src=inflow_shape(x, y, p.x0, p.R))


def _events(p: Avalanche2DParams) -> np.ndarray:
    ev = {float(p.t_end)}
    ev.update(float(t) for t, _ in p.schedule if 0.0 < t < p.t_end)
    ev.update(float(t) for t in p.output_times if 0.0 < t < p.t_end)
    return np.array(sorted(ev))


def _probe_index(p: Avalanche2DParams):
    x, y = p.grid()
    return [(int(np.argmin(np.abs(x - px))), int(np.argmin(np.abs(y - py)))) for px, py in p.probes]


def _probe_array(v, n):
    return np.array(v, dtype=np.float64).reshape(len(v), n, 3)




def simulate_from_dict(d: dict, out, *, checkpoint=None, checkpoint_every: float = 600.0, restart=None,
                       progress: bool = True) -> dict:
    """The ``thesislib simulate avalanche2d`` entry point: a merged config dict of one run."""
    return run(Avalanche2DParams.from_dict(d), out=out, checkpoint=checkpoint, checkpoint_every=checkpoint_every,
               restart=restart, progress=progress)


def run(p: Avalanche2DParams, out: str | os.PathLike | None = None, *, checkpoint: str | os.PathLike | None = None,
        checkpoint_every: float = 600.0, restart: str | os.PathLike | None = None, progress: bool = True,
        stop_after_steps: int | None = None) -> dict:
    """Run one simulation; returns the result dict (also written to ``out`` if given).

    ``checkpoint``: file rewritten every ``checkpoint_every`` wall-clock seconds
    (and when ``stop_after_steps`` interrupts the run); ``restart``: a
    checkpoint of the same parameters to continue from.  A restarted run gives
    bit-for-bit the result of an uninterrupted one (same thread count)."""
    import numba

    solver = make_solver(p)
    pj = json.dumps(p.to_json(), sort_keys=True)
    out_dtype = np.dtype(p.output_dtype)
    frames: list = []
    budget: list = []
    probe_t: list = []
    probe_v: list = []
    out_times = sorted(float(t) for t in p.output_times)
    k_out = 0
    pidx = _probe_index(p)
    dt_min, dt_max_seen = math.inf, 0.0
    if restart is not None:
        ck = np.load(restart, allow_pickle=False)
        if str(ck["params"]) != pj:
            raise ValueError(f"restart file {restart} was written for different parameters")
        solver.set_state(ck["h"], ck["hu"], ck["hv"])
        solver.load_state_dict(json.loads(str(ck["solver"])))
        k_out = int(ck["k_out"])
        frames = [tuple(f) for f in zip(ck["h_out"], ck["hu_out"], ck["hv_out"])][:k_out]
        budget = [tuple(b) for b in ck["budget"]][:k_out]
        probe_t = list(ck["probe_t"])
        probe_v = list(ck["probe_v"])
        dt_min, dt_max_seen = float(ck["dt_range"][0]), float(ck["dt_range"][1])
    v0 = 0.0  # the run starts from an empty chute (h = 0, m = 0), ch. 3 section 4.1

    def record():
        h, hu, hv = solver.get_state()
        frames.append((h.astype(out_dtype), hu.astype(out_dtype), hv.astype(out_dtype)))
        budget.append((solver.t, solver.volume(), solver.inflow_volume, solver.outflow_volume))

    while k_out < len(out_times) and out_times[k_out] <= solver.t:
        record()
        k_out += 1

    def write_checkpoint(path):
        e = np.zeros((0, p.nx, p.ny), dtype=out_dtype)
        h, hu, hv = solver.get_state()
        atomic_savez(
            Path(path), params=np.array(pj), h=h, hu=hu, hv=hv, k_out=np.array(k_out),
            solver=np.array(json.dumps(solver.state_dict())),
            h_out=np.array([f[0] for f in frames]) if frames else e,
            hu_out=np.array([f[1] for f in frames]) if frames else e,
            hv_out=np.array([f[2] for f in frames]) if frames else e,
            budget=np.array(budget).reshape(-1, 4), probe_t=np.array(probe_t),
            probe_v=_probe_array(probe_v, len(pidx)), dt_range=np.array([dt_min, dt_max_seen]),
        )

    events = _events(p)
    loop = RunLoop(progress=progress, t_end=p.t_end, t0=solver.t, desc=p.name or "avalanche2d", checkpoint=checkpoint,
                   checkpoint_every=checkpoint_every, stop_after_steps=stop_after_steps,
                   write_checkpoint=write_checkpoint)
    while solver.t < p.t_end:
        nxt = float(events[np.searchsorted(events, solver.t, side="right")])
        qsrc = p.qm_at(solver.t) / p.material.rho
        t_before = solver.t
        dt, reason = solver.step(qsrc=qsrc, dt_limit=nxt - solver.t)
        if abs(nxt - solver.t) <= 1e-12 * max(1.0, nxt):
            solver.t = nxt
        if reason != "event":  # steps shortened to land on an event are not representative
            dt_min, dt_max_seen = min(dt_min, dt), max(dt_max_seen, dt)
        if pidx:
            probe_t.append(solver.t)
            probe_v.append([(solver.h[i + 2, j + 2], solver.m[i + 2, j + 2], solver.n[i + 2, j + 2]) for i, j in pidx])
        while k_out < len(out_times) and out_times[k_out] <= solver.t:
            record()
            k_out += 1
        if loop.after_step(solver.t - t_before, solver.t < p.t_end):
            return {"interrupted": True, "t": solver.t, "nsteps": solver.nsteps}
    loop.close()
    x, y = p.grid()
    nt = len(frames)
    e = np.zeros((0, p.nx, p.ny), dtype=out_dtype)
    b = np.array(budget).reshape(-1, 4)
    info = {
        "format": FORMAT,
        "params": p.to_json(),
        "nu": p.nu(),
        "nsteps": solver.nsteps,
        "binding": solver.binding,
        "dt_min": dt_min,  # over steps not shortened to land on an output/schedule time
        "dt_max": dt_max_seen,
        "threads": numba.get_num_threads(),
        "wall_s_this_session": loop.wall_s(),
        "initial_volume": v0,
        "final_volume": solver.volume(),
        "inflow_volume": solver.inflow_volume,
        "outflow_volume": solver.outflow_volume,
    }
    res = {
        "x": x, "y": y, "t": b[:, 0].copy(),
        "h": np.array([f[0] for f in frames]) if nt else e,
        "hu": np.array([f[1] for f in frames]) if nt else e,
        "hv": np.array([f[2] for f in frames]) if nt else e,
        "volume": b[:, 1].copy(), "inflow_volume": b[:, 2].copy(), "outflow_volume": b[:, 3].copy(),
        "probe_xy": np.array(p.probes, dtype=float).reshape(-1, 2),
        "probe_t": np.array(probe_t), "probe_v": _probe_array(probe_v, len(pidx)),
        "params": json.dumps(info, sort_keys=True),
        "final_h": solver.get_state()[0], "final_hu": solver.get_state()[1], "final_hv": solver.get_state()[2],
    }
    if out is not None:
        atomic_savez(Path(out), **res)
    res["info"] = info
    return res


load = load_result  # read a result file (``info``: the parsed parameter record)
