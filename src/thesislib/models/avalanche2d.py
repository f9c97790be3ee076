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

Output (:data:`SCHEMA`, written by :func:`thesislib.results.write` as NetCDF): x, y, t and
h, hu, hv at the requested times (shape (nt, nx, ny)), the volume budget at those times,
optional point probes at every step, the final state, and the run record ``info`` (every
parameter; steps, which time-step limit bound, threads).  :func:`load` reads it.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass

import numpy as np

from .. import friction as fr
from .. import results
from ..materials import SAND_TAKAGI2011, Material
from ..numerics import CFL_THESIS, H_DRY, KT2D, THETA_THESIS
from .base import FaceRules, ModelParams
from .registry import register_model
from .runner import Frames, Runner, Series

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
class Avalanche2DParams(ModelParams, FaceRules):
    """Parameters of one chapter-3 run (SI units; QM in kg/s)."""

    MODEL = "avalanche2d"
    TUPLE_FIELDS = ("schedule", "output_times", "probes")
    CONFIG_KEYS = ("schedule_gs",)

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
    active_set: bool | None = None  # skip provably unchanged tiles (numerics.driver; bit-identical either
    # way); None: KT2D's default, on for grids of at least numerics.solver.ACTIVE_MIN_CELLS cells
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
        for pname in ("Lx", "Ly", "R"):
            v = getattr(self, pname)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{pname} must be a positive finite number, got {v!r}")
        if int(self.nx) != self.nx or int(self.ny) != self.ny or self.nx < 4 or self.ny < 4:
            raise ValueError(f"nx and ny must be integers >= 4, got nx = {self.nx!r}, ny = {self.ny!r}")
        self.check_common()  # cfl, theta, h_dry, dt_max, t_end, output_times, output_dtype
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
        for xy in self.probes:
            px, py = xy
            if not (0 <= px <= self.Lx and abs(py) <= 0.5 * self.Ly):
                raise ValueError(f"probe {xy!r} lies outside the domain")
        # the friction law (steady uniform flow, and nu > 0 for the viscous model) holds only for
        # zeta1 < zeta < zeta2, viscous or not: ValueError naming zeta and its valid range
        fr.check_slope(self.material, what="avalanche2d (the basal friction law and nu)")
        if self.material.zeta3 is None:
            raise ValueError(f"material {self.material.name!r} has no static friction law (zeta3); "
                             "avalanche2d needs it")

    def nu(self) -> float:
        return float(fr.nu(self.material)) if self.viscous else 0.0

    def qm_at(self, t: float) -> float:
        q = self.schedule[0][1]
        for t0, qm in self.schedule:
            if t >= t0:
                q = qm
        return float(q)

    @classmethod
    def _convert(cls, d: dict) -> None:
        """``schedule_gs``: the schedule with Q_M in g/s, [[t, QM_g_per_s], ...]."""
        if "schedule_gs" in d:
            d["schedule"] = tuple((float(t), float(q) * 1e-3) for t, q in d.pop("schedule_gs"))


def make_solver(p: Avalanche2DParams) -> KT2D:
    p.validate()
    x, y = p.grid()
    m = p.material
    s = KT2D(p.nx, p.ny, p.dx, p.dy, g=m.g, zeta=m.zeta, nu=p.nu(), law="basal",
             params=fr.friction_params(m), theta=p.theta, cfl=p.cfl, h_dry=p.h_dry,
             dt_max=p.dt_max, src=inflow_shape(x, y, p.x0, p.R), active_set=p.active_set)
    p.apply_face_rules(s)
    return s


def _events(p: Avalanche2DParams) -> np.ndarray:
    ev = {float(p.t_end)}
    ev.update(float(t) for t, _ in p.schedule if 0.0 < t < p.t_end)
    ev.update(float(t) for t in p.output_times if 0.0 < t < p.t_end)
    return np.array(sorted(ev))


def _probe_index(p: Avalanche2DParams):
    x, y = p.grid()
    return [(int(np.argmin(np.abs(x - px))), int(np.argmin(np.abs(y - py)))) for px, py in p.probes]


# result arrays: dimensions, CF units, long names (thesislib.results)
_V = results.Var
SCHEMA = {
    "x": _V(("x",), "m", "downslope position of the cell centre"),
    "y": _V(("y",), "m", "cross-slope position of the cell centre"),
    "t": _V(("time",), "s", "time of the output frame", name="time"),
    "h": _V(("time", "x", "y"), "m", "flow thickness"),
    "hu": _V(("time", "x", "y"), "m2 s-1", "downslope volume flux per unit width h u"),
    "hv": _V(("time", "x", "y"), "m2 s-1", "cross-slope volume flux per unit width h v"),
    "volume": _V(("time",), "m3", "volume of material on the chute"),
    "inflow_volume": _V(("time",), "m3", "volume supplied by the inflow source since t = 0"),
    "outflow_volume": _V(("time",), "m3", "volume that left the domain since t = 0"),
    "probe_xy": _V(("probe", "xy"), axis=1, parts=(("probe_x", "m", "downslope position of the probe"),
                                                   ("probe_y", "m", "cross-slope position of the probe"))),
    "probe_t": _V(("probe_time",), "s", "time of the probe record (end of every step)", name="probe_time"),
    "probe_v": _V(("probe_time", "probe", "field"), axis=2, parts=(
        ("probe_h", "m", "flow thickness at the probe"),
        ("probe_hu", "m2 s-1", "downslope volume flux per unit width at the probe"),
        ("probe_hv", "m2 s-1", "cross-slope volume flux per unit width at the probe"))),
    "final_h": _V(("x", "y"), "m", "flow thickness at the end of the run"),
    "final_hu": _V(("x", "y"), "m2 s-1", "downslope volume flux per unit width at the end of the run"),
    "final_hv": _V(("x", "y"), "m2 s-1", "cross-slope volume flux per unit width at the end of the run"),
}




def run(p: Avalanche2DParams, out: str | os.PathLike | None = None, **options) -> dict:
    """Run one simulation; returns the result dict (also written to ``out`` if given).

    ``options`` are those of :meth:`thesislib.models.runner.Runner.run` (``checkpoint``,
    ``checkpoint_every``, ``checkpoint_every_sim``, ``restart``, ``progress``, ``stop_after_steps``).
    A restarted run gives bit-for-bit the result of an uninterrupted one (same thread count)."""
    solver = make_solver(p)
    out_dtype = np.dtype(p.output_dtype)
    pidx = _probe_index(p)
    pi = np.array([i for i, _ in pidx], dtype=np.intp) + 2
    pj = np.array([j for _, j in pidx], dtype=np.intp) + 2
    v0 = 0.0  # the run starts from an empty chute (h = 0, m = 0), ch. 3 section 4.1

    def frame():
        h, hu, hv = solver.get_state()
        return {"t": solver.t, "h": h.astype(out_dtype), "hu": hu.astype(out_dtype), "hv": hv.astype(out_dtype),
                "volume": solver.volume(), "inflow_volume": solver.inflow_volume,
                "outflow_volume": solver.outflow_volume}

    def probe():
        return np.stack([solver.h[pi, pj], solver.m[pi, pj], solver.n[pi, pj]], axis=1)

    grid = (p.nx, p.ny)
    frames = Frames("frames", p.output_times, record=frame, items={
        "t": ((), np.float64), "h": (grid, out_dtype), "hu": (grid, out_dtype), "hv": (grid, out_dtype),
        "volume": ((), np.float64), "inflow_volume": ((), np.float64), "outflow_volume": ((), np.float64)})
    probes = Series("probes", probe, (len(pidx), 3), t_key="probe_t", v_key="probe_v", enabled=bool(pidx))
    runner = Runner(solver, p, trackers=[probes, frames], events=_events(p), desc=p.name or "avalanche2d",
                    step=lambda r, dt_limit: solver.step(qsrc=p.qm_at(solver.t) / p.material.rho, dt_limit=dt_limit))
    if not runner.run(**options):
        return runner.interruption()
    x, y = p.grid()
    info = runner.info(FORMAT)
    info.update({
        "nu": p.nu(),
        "initial_volume": v0,
        "final_volume": solver.volume(),
        "inflow_volume": solver.inflow_volume,
        "outflow_volume": solver.outflow_volume,
    })
    h_f, hu_f, hv_f = solver.get_state()
    res = {"x": x, "y": y, **runner.results(), "probe_xy": np.array(p.probes, dtype=float).reshape(-1, 2),
           "final_h": h_f, "final_hu": hu_f, "final_hv": hv_f, "params": json.dumps(info, sort_keys=True)}
    if out is not None:
        results.write(out, res, info, SCHEMA, model="avalanche2d")
    res["info"] = info
    return res


load = results.load  # read a result file (``info``: the parsed run record)

register_model("avalanche2d", chapter="ch03", params=Avalanche2DParams, run=run,
               multithreaded=True)  # its kernels live in thesislib.numerics, warmed by numerics.warm()

