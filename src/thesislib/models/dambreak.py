r"""Chapter 2 verification: the frictionless dam break on a dry bed (Ritter 1892), the worked
example of ``docs/architecture.md`` (a new model is this one file plus its registration).

Equations: the depth-averaged mass and momentum balances of ch. 2 section 2.1.6, eqs
(2.1.58)-(2.1.59) (the 1-D form of ch. 3 eqs 2.2-2.3), with the shape factor chi = 1, on a
horizontal bed (zeta = 0, b = 0), without friction (mu = 0 in the source term S of
eq. 2.1.60) and without the viscous term (nu = 0):

    h_t + (hu)_x = 0,        (hu)_t + (hu^2 + g h^2/2)_x = 0,

i.e. the shallow-water equations.  Initial state: h = h0 for x < x_dam, a dry bed h = 0
beyond, u = 0.  Ritter's similarity solution (:func:`ritter`), with c0 = sqrt(g h0):

    h = h0                                 for x - x_dam <= -c0 t,
    h = (2 c0 - (x - x_dam)/t)^2 / (9 g),  u = 2/3 (c0 + (x - x_dam)/t)   for -c0 t < x - x_dam < 2 c0 t,
    h = 0                                  beyond the front x - x_dam = 2 c0 t,

so that h = 4 h0/9 and u = 2 c0/3 at the dam for every t > 0.

Solved with :class:`thesislib.numerics.KT1D` (friction law ``"none"``, zeta = 0, nu = 0) on
x in [0, L] with zero-gradient ghost cells at both ends (neither the rarefaction's tail nor the
front reaches an end while L is long enough; :meth:`DamBreakParams.validate` checks that).

Output (:data:`SCHEMA`, NetCDF through :func:`thesislib.results.write`): x, t and h, hu at the
output times (shape (nt, nx)), the volume on the domain and the volume that left it at those
times, the final state, and the run record ``info``.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

from .. import results
from ..numerics import CFL_THESIS, H_DRY, KT1D, THETA_THESIS
from .base import ModelParams
from .registry import register_model
from .runner import Frames, Runner

FORMAT = "thesislib.dambreak/1"


def ritter(x, t: float, *, h0: float, x_dam: float, g: float = 9.81):
    """Ritter's (1892) dam-break solution on a dry bed: (h [m], u [m/s]) at positions x [m], time t [s]."""
    x = np.asarray(x, dtype=np.float64)
    if not t > 0.0:
        return np.where(x < x_dam, h0, 0.0), np.zeros_like(x)
    c0 = math.sqrt(g * h0)
    xi = np.clip((x - x_dam) / t, -c0, 2.0 * c0)  # similarity variable, limited to the fan
    fan = (xi > -c0) & (xi < 2.0 * c0)
    h = np.where(fan, (2.0 * c0 - xi) ** 2 / (9.0 * g), np.where(xi <= -c0, h0, 0.0))
    u = np.where(fan, 2.0 / 3.0 * (c0 + xi), 0.0)
    return h, u


@dataclass(frozen=True)
class DamBreakParams(ModelParams):
    """Parameters of one dam-break run (SI units)."""

    MODEL = "dambreak"

    g: float = 9.81  # gravitational acceleration [m/s^2]
    h0: float = 0.01  # depth behind the dam [m]
    L: float = 1.0  # domain [0, L] [m]
    x_dam: float = 0.5  # position of the dam [m]
    nx: int = 400
    t_end: float = 0.5
    output_times: tuple = ()
    cfl: float = CFL_THESIS
    theta: float = THETA_THESIS
    h_dry: float = H_DRY
    dt_max: float | None = None
    output_dtype: str = "float64"
    name: str = ""

    @property
    def dx(self) -> float:
        return self.L / self.nx

    def grid(self) -> np.ndarray:
        """Cell centres [m]."""
        return (np.arange(self.nx) + 0.5) * self.dx

    def validate(self) -> None:
        """Raise ValueError for every inconsistent parameter, before any computation."""
        for pname in ("g", "h0", "L"):
            v = getattr(self, pname)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{pname} must be a positive finite number, got {v!r}")
        if not (isinstance(self.nx, int) and self.nx >= 4):
            raise ValueError(f"nx must be an integer >= 4, got {self.nx!r}")
        if not (0.0 < self.x_dam < self.L):
            raise ValueError(f"x_dam must lie in (0, L = {self.L!r}) m, got {self.x_dam!r}")
        self.check_common()  # cfl, theta, h_dry, dt_max, t_end, output_times, output_dtype, name
        if not self.h_dry < self.h0:
            raise ValueError(f"h_dry must be below h0 = {self.h0!r} m, got {self.h_dry!r}")
        c0 = math.sqrt(self.g * self.h0)
        if self.x_dam - c0 * self.t_end < 0.0 or self.x_dam + 2.0 * c0 * self.t_end > self.L:
            raise ValueError(f"t_end must be at most {min(self.x_dam / c0, (self.L - self.x_dam) / (2 * c0)):.4g} s "
                             f"(the wave reaches an end of [0, L]), got {self.t_end!r}")


def make_solver(p: DamBreakParams) -> KT1D:
    """The KT1D solver of a run, holding the initial state (the dam just removed)."""
    p.validate()
    s = KT1D(p.nx, p.dx, g=p.g, zeta=0.0, nu=0.0, law="none", theta=p.theta, cfl=p.cfl, h_dry=p.h_dry,
             dt_max=p.dt_max)
    s.set_state(np.where(p.grid() < p.x_dam, p.h0, 0.0))
    return s


# result arrays: dimensions, CF units, long names (thesislib.results)
_V = results.Var
SCHEMA = {
    "x": _V(("x",), "m", "position of the cell centre"),
    "t": _V(("time",), "s", "time of the output frame", name="time"),
    "h": _V(("time", "x"), "m", "flow depth"),
    "hu": _V(("time", "x"), "m2 s-1", "volume flux per unit width h u"),
    "volume": _V(("time",), "m2", "volume per unit width on the domain"),
    "outflow_volume": _V(("time",), "m2", "volume per unit width that left the domain since t = 0"),
    "final_h": _V(("x",), "m", "flow depth at the end of the run"),
    "final_hu": _V(("x",), "m2 s-1", "volume flux per unit width at the end of the run"),
}




def run(p: DamBreakParams, out: str | os.PathLike | None = None, **options) -> dict:
    """Run one dam break; returns the result dict (also written to ``out`` if given).

    ``options`` are those of :meth:`thesislib.models.runner.Runner.run` (``checkpoint``,
    ``checkpoint_every``, ``checkpoint_every_sim``, ``restart``, ``progress``, ``stop_after_steps``).
    A restarted run gives bit-for-bit the result of an uninterrupted one (same thread count)."""
    solver = make_solver(p)
    dtype = np.dtype(p.output_dtype)
    v0 = solver.volume()

    def frame():
        h, hu = solver.get_state()
        return {"t": solver.t, "h": h.astype(dtype), "hu": hu.astype(dtype), "volume": solver.volume(),
                "outflow_volume": solver.outflow_volume}

    frames = Frames("frames", p.output_times, record=frame, items={
        "t": ((), np.float64), "h": ((p.nx,), dtype), "hu": ((p.nx,), dtype), "volume": ((), np.float64),
        "outflow_volume": ((), np.float64)})
    events = sorted({float(p.t_end), *(float(t) for t in p.output_times if 0.0 < t < p.t_end)})
    runner = Runner(solver, p, trackers=[frames], events=events, desc=p.name or "dambreak")
    if not runner.run(**options):
        return runner.interruption()
    info = runner.info(FORMAT)
    info.update({"initial_volume": v0, "final_volume": solver.volume(), "outflow_volume": solver.outflow_volume})
    h_f, hu_f = solver.get_state()
    res = {"x": p.grid(), **runner.results(), "final_h": h_f, "final_hu": hu_f}
    if out is not None:
        results.write(out, res, info, SCHEMA, model="dambreak")
    res["info"] = info
    return res


register_model("dambreak", chapter="ch02", params=DamBreakParams, run=run)
