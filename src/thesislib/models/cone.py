r"""Chapter 4: axisymmetric spreading of a granular flow down a cone (eqs 3.3-3.4, gate 4.3).

Geometry (ch. 4 section 3, fig. 4.6)
    r is the distance from the apex along the generatrix of a cone of slope
    zeta; a circle r = const has perimeter 2 pi r cos(zeta), so the developed
    (unrolled) cone is a flat disk with a removed wedge of angle
    2 pi (1 - cos zeta) and the polar angle runs over 0 <= theta <= 2 pi cos(zeta).
    The cone is developable: in (r, theta) its metric is exactly the flat polar
    one, so the depth-averaged equations are the planar ones in polar
    coordinates with gravity g sin(zeta) along e_r and g cos(zeta) normal to the
    surface.

Equations (ch. 4 eqs 3.3-3.4, axisymmetric, u_theta = 0)
    h_t + (1/r) (r h u)_r = 0,
    (h u)_t + (1/r) (r h u^2)_r + (g cos(zeta) h^2/2)_r
        = g h cos(zeta) (tan zeta - mu_b(h, Fr))
          + (1/r) (r nu h^{3/2} u_r)_r - nu h^{3/2} u / r^2,
    Fr = |u| / sqrt(g h cos zeta)  (3.6),
with the three-regime basal friction mu_b of :mod:`thesislib.friction`
("basal" law: dynamic 3.7 for Fr >= beta*, intermediate 3.8 for 0 < Fr < beta*,
static up to mu_start(h) 3.9 at rest) and nu of
:func:`thesislib.friction.nu` (3.10; the thesis includes the viscous terms,
section 3: "are also incorporated in our model for the radial spreading";
``viscous: false`` drops them).  The two viscous terms are (1/r)(r tau_rr)_r -
tau_thth/r with the depth-averaged in-plane stresses nu h^{3/2} u_r and
nu h^{3/2} u/r (strain rates e_rr = u_r, e_thth = u/r of a radial flow).
Multiplying by r gives the conservative form solved by
:mod:`thesislib.numerics.ktradial` (finite volumes on annuli, KT 2000 fluxes,
theta = 2, SSP-RK2, CFL 0.225), where the pressure leaves the hoop source
g cos(zeta) h^2/(2 r).

Gate (ch. 4 eqs 4.1-4.3)
    Steady mass conservation (r h u)_r = 0 and the flux through the gate circle
    Q = 2 pi R_gate h_gate u_gate cos(zeta) (4.2), with the gate Froude number
    Fr (= 1 in the thesis), give u_gate = (Q Fr^2 g / (2 pi R_gate))^{1/3} (4.3a),
    h_gate = Q / (2 pi R_gate u_gate cos zeta) (4.3b).  The gate face carries
    the physical flux of the gate state, so the volume inflow is exactly Q.

Grid.  The thesis discretises the whole cone, Lr = 508.4 mm, in nr = 2000
points; upstream of the gate the cone stays empty.  Here the cell width is the
thesis's dr = Lr/nr and the stored grid starts at the gate, r in
[R_gate, R_gate + n dr] with n = round((Lr - R_gate)/dr) (the outer boundary
lies within dr/2 of Lr), so that the gate is a cell face.  The cone starts
empty (h = u = 0, ch. 4 section 4.1).  Zero-gradient outflow at the rim.

Critical radius (ch. 4 section 4.1)
    Every step records the front r_front (outer face of the outermost cell with
    h > h_front, default one grain diameter, 0.2 mm) and the minimum Froude
    number of the cells thicker than h_front behind it (static cells count as
    Fr = 0).  Cells thinner than that at the tip are the scheme's precursor of
    the wet/dry front: just wetted by numerical diffusion, they have little
    momentum and a spurious Fr below beta* for a step or two, whereas the
    continuum Fr tends to infinity at the front (section 4.1).  ``diag_skip``
    leaves the cells next to the gate out (used for the inviscid comparison,
    where the drop from Fr = 1 at the gate is a jump inside the first cell).
    The theoretical r_crit is the front position when that minimum
    first reaches beta*; :func:`thesislib.fingering.critical_radius` extracts it
    (linear interpolation between steps).  ``stop_after_crit`` (s) ends a run
    that long after the crossing (the r_crit sweep of fig. 4.8 uses 0).

Output (:data:`SCHEMA`, written by :func:`thesislib.results.write` as NetCDF): r, frames of
h and hu at ``output_times``, the per-step diagnostics (t, r_front, Fr_min, r_Frmin, wet and
static cell counts), the volume budget, the final state, and the run record ``info``.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass

import numpy as np

from .. import friction as fr
from .. import results
from ..materials import GLASS_CONE, Material, rad
from ..numerics import CFL_THESIS, H_DRY, THETA_THESIS
from ..numerics.ktradial import KTRadial, developed_cone_angle  # noqa: F401  (the radial solver; re-exported)
from .base import FaceRules, ModelParams
from .registry import register_model
from .runner import Frames, Runner, Series

FORMAT = "thesislib.cone/1"
MIN_CELLS_PER_GATE_RADIUS = 10  # dr <= R_gate/10: the 1/r geometry at the gate is resolved
# the front is where the layer is one grain thick: the smallest flowing bead, 200 um
# (data/ch4_cone_geometry.csv, flow_grain_diameter_min); thinner layers are the
# numerical precursor of the wet/dry front (cells just wetted by the scheme's
# diffusion, with little momentum and a spuriously low Fr), not a granular layer
H_FRONT = 200e-6


# ---------------------------------------------------------------------------
# gate condition (4.3) and the developed cone (fig. 4.6)
def gate_state(Q: float, R_gate: float, zeta: float, g: float = 9.81, Fr: float = 1.0) -> tuple[float, float]:
    """(h_gate [m], u_gate [m/s]) of eqs (4.3a-b) for volume flux Q [m^3/s] through the gate circle."""
    for name, v, rng in (("volume flux Q", Q, "(0, inf) m^3/s"), ("gate radius R_gate", R_gate, "(0, inf) m"),
                         ("gate Froude number Fr", Fr, "(0, inf)")):
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be > 0 (valid range {rng}), got {v!r}")
    if not (0.0 <= zeta < 0.5 * math.pi):
        raise ValueError(f"slope zeta must lie in [0, 90) deg, got {rad(zeta)!r} deg")
    u = (Q * Fr * Fr * g / (2.0 * math.pi * R_gate)) ** (1.0 / 3.0)
    h = Q / (2.0 * math.pi * R_gate * u * math.cos(zeta))
    return h, u


def removed_wedge_angle(zeta: float) -> float:
    """Angle 2 pi (1 - cos zeta) of the wedge removed from the flat disk (fig. 4.6) [rad]."""
    return 2.0 * math.pi * (1.0 - math.cos(zeta))


def cone_slope_from_geometry(base_radius: float, height: float) -> tuple[float, float]:
    """(zeta [rad], slant length [m]) of a cone of given base radius and height."""
    return math.atan2(height, base_radius), math.hypot(height, base_radius)


# ---------------------------------------------------------------------------
# parameters
@dataclass(frozen=True)
class ConeParams(ModelParams, FaceRules):
    """Parameters of one chapter-4 run (SI units; Q the volume flux in m^3/s)."""

    MODEL = "cone"
    CONFIG_KEYS = ("Q_cm3s", "R_gate_mm", "Lr_mm")

    material: Material = GLASS_CONE
    Q: float = 37e-6
    R_gate: float = 0.085
    Fr_gate: float = 1.0
    Lr: float = 0.5084
    nr: int = 2000  # cells over the whole cone [0, Lr] (the thesis's nr); dr = Lr/nr
    t_end: float = 30.0
    output_times: tuple = ()
    stop_after_crit: float | None = None  # end the run this long [s] after Fr_min reaches beta*; None: run to t_end
    cfl: float = CFL_THESIS
    theta: float = THETA_THESIS
    h_dry: float = H_DRY
    h_front: float = H_FRONT  # thickness that marks the front and the cells where Fr_min is sought [m]
    dt_max: float | None = None  # the thesis's cap is 1e-4 s; None: CFL/viscous limits alone
    viscous: bool = True
    diag_every: int = 1  # record the front/Fr diagnostics every this many steps
    diag_skip: float = 0.0  # leave the cells within this distance [m] of the gate out of Fr_min (0: none)
    output_dtype: str = "float64"
    name: str = ""

    @property
    def dr(self) -> float:
        return self.Lr / self.nr

    @property
    def n_cells(self) -> int:
        """Cells stored, from the gate to the rim."""
        return int(round((self.Lr - self.R_gate) / self.dr))

    @property
    def r_outer(self) -> float:
        return self.R_gate + self.n_cells * self.dr

    def grid(self) -> np.ndarray:
        """Cell-centre radii [m]."""
        return self.R_gate + (np.arange(self.n_cells) + 0.5) * self.dr

    def validate(self) -> None:
        """Raise ValueError for every inconsistent parameter, before any computation."""
        if not isinstance(self.material, Material):
            raise ValueError(f"material must be a thesislib.materials.Material, got {type(self.material).__name__}")
        if not (math.isfinite(self.Q) and self.Q > 0):
            raise ValueError(f"volume flux Q must be > 0 m^3/s (valid range (0, inf)), got {self.Q!r}")
        self.check_common()  # cfl, theta, h_dry, dt_max, t_end, output_times, output_dtype
        for pname in ("Lr", "Fr_gate"):
            v = getattr(self, pname)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{pname} must be a positive finite number, got {v!r}")
        if not (math.isfinite(self.R_gate) and 0.0 < self.R_gate < self.Lr):
            raise ValueError(f"gate radius R_gate = {self.R_gate!r} m lies outside the domain: "
                             f"valid range (0, Lr) = (0, {self.Lr!r}) m")
        if int(self.nr) != self.nr or self.nr < 4:
            raise ValueError(f"nr must be an integer >= 4, got {self.nr!r}")
        if self.dr * MIN_CELLS_PER_GATE_RADIUS > self.R_gate or self.n_cells < MIN_CELLS_PER_GATE_RADIUS:
            raise ValueError(
                f"the grid does not resolve the gate: dr = Lr/nr = {self.dr:.4g} m must be at most "
                f"R_gate/{MIN_CELLS_PER_GATE_RADIUS} = {self.R_gate / MIN_CELLS_PER_GATE_RADIUS:.4g} m and the "
                f"domain beyond the gate must hold >= {MIN_CELLS_PER_GATE_RADIUS} cells: need "
                f"nr >= {math.ceil(MIN_CELLS_PER_GATE_RADIUS * self.Lr / min(self.R_gate, self.Lr - self.R_gate))}"
            )
        if not (self.h_front >= self.h_dry and math.isfinite(self.h_front)):
            raise ValueError(f"h_front must lie in [h_dry, inf) = [{self.h_dry!r}, inf) m, got {self.h_front!r}")
        if self.stop_after_crit is not None and not (self.stop_after_crit >= 0):
            raise ValueError(f"stop_after_crit must be >= 0 s or None, got {self.stop_after_crit!r}")
        if not (0.0 <= self.diag_skip < self.Lr - self.R_gate):
            raise ValueError(f"diag_skip must lie in [0, Lr - R_gate) m, got {self.diag_skip!r}")
        if int(self.diag_every) != self.diag_every or self.diag_every < 1:
            raise ValueError(f"diag_every must be an integer >= 1, got {self.diag_every!r}")
        if self.material.zeta3 is None:
            raise ValueError(f"material {self.material.name!r} has no static friction law (zeta3); the cone needs it")
        # the friction law (and nu > 0) holds for zeta1 < zeta < zeta2: ValueError naming zeta and the range
        fr.check_slope(self.material, what="the basal friction law and nu")

    def nu(self) -> float:
        return float(fr.nu(self.material)) if self.viscous else 0.0

    def gate(self) -> tuple[float, float]:
        """(h_gate, u_gate) of eq. (4.3)."""
        m = self.material
        return gate_state(self.Q, self.R_gate, m.zeta, m.g, self.Fr_gate)

    @classmethod
    def _convert(cls, d: dict) -> None:
        """The flux as ``Q_cm3s`` [cm^3/s], lengths as ``R_gate_mm``, ``Lr_mm`` [mm]."""
        if "Q_cm3s" in d:
            d["Q"] = float(d.pop("Q_cm3s")) * 1e-6
        for k in ("R_gate", "Lr"):
            if f"{k}_mm" in d:
                d[k] = float(d.pop(f"{k}_mm")) * 1e-3


def make_solver(p: ConeParams) -> KTRadial:
    p.validate()
    m = p.material
    s = KTRadial(p.n_cells, p.dr, p.R_gate, g=m.g, zeta=m.zeta, nu=p.nu(), law="basal",
                 params=fr.friction_params(m), theta=p.theta, cfl=p.cfl, h_dry=p.h_dry, dt_max=p.dt_max,
                 gate=p.gate())
    p.apply_face_rules(s)
    return s






DIAG_FIELDS = ("t", "r_front", "Fr_min", "r_Fr_min", "n_wet", "n_static")

# result arrays: dimensions, CF units, long names (thesislib.results)
_V = results.Var
SCHEMA = {
    "r": _V(("r",), "m", "distance from the apex along the generatrix (cell centre)"),
    "t": _V(("time",), "s", "time of the output frame", name="time"),
    "h": _V(("time", "r"), "m", "flow thickness"),
    "hu": _V(("time", "r"), "m2 s-1", "radial volume flux per unit length of circle h u"),
    "volume": _V(("time",), "m3", "volume of material on the cone"),
    "inflow_volume": _V(("time",), "m3", "volume supplied through the gate since t = 0"),
    "outflow_volume": _V(("time",), "m3", "volume that left the cone at the rim since t = 0"),
    "diag_t": _V(("diag_time",), "s", "time of the front diagnostics (end of the step)", name="diag_time"),
    "diag_r_front": _V(("diag_time",), "m", "front position: outer face of the outermost cell with h > h_front"),
    "diag_Fr_min": _V(("diag_time",), "1", "minimum Froude number behind the front (static cells count as 0)"),
    "diag_r_Fr_min": _V(("diag_time",), "m", "position of the minimum Froude number"),
    "diag_n_wet": _V(("diag_time",), "1", "number of cells thicker than h_front behind the front"),
    "diag_n_static": _V(("diag_time",), "1", "number of those cells at rest"),
    "final_h": _V(("r",), "m", "flow thickness at the end of the run"),
    "final_hu": _V(("r",), "m2 s-1", "radial volume flux per unit length of circle at the end of the run"),
}


class FrontDiagnostics(Series):
    """The front diagnostics (r_front, Fr_min, r_Fr_min, n_wet, n_static) every ``diag_every`` steps
    and at the last step; the first time Fr_min <= beta* is the run's ``t_crit`` (record), and with
    ``stop_after_crit`` the run ends that long after it (also after a restart past the crossing)."""

    def __init__(self, p: ConeParams, record, beta_star: float):
        super().__init__("diag", record, (len(DIAG_FIELDS) - 1,), t_key="diag_t", v_key="diag_v",
                         every_steps=p.diag_every, at_stop=True, on_record=self._crossing)
        self.p, self.beta_star = p, beta_star

    def _stop_after(self, run, t_crit: float) -> None:
        if self.p.stop_after_crit is not None:
            run.t_stop = min(self.p.t_end, t_crit + self.p.stop_after_crit)

    def start(self, run):
        if math.isfinite(run.record["t_crit"]):
            self._stop_after(run, run.record["t_crit"])

    def _crossing(self, row, run):
        if not math.isfinite(run.record["t_crit"]) and row[1] <= self.beta_star:
            run.record["t_crit"] = run.solver.t
            self._stop_after(run, run.solver.t)


def run(p: ConeParams, out: str | os.PathLike | None = None, **options) -> dict:
    """Run one simulation; returns the result dict (also written to ``out`` if given).

    ``options`` are those of :meth:`thesislib.models.runner.Runner.run` (``checkpoint``,
    ``checkpoint_every``, ``checkpoint_every_sim``, ``restart``, ``progress``, ``stop_after_steps``).
    A restarted run gives bit-for-bit the result of an uninterrupted one (same thread count)."""
    solver = make_solver(p)
    skip_cells = int(math.ceil(p.diag_skip / p.dr - 1e-9))
    out_dtype = np.dtype(p.output_dtype)
    beta_star = p.material.beta_star

    def frame():
        h, hu = solver.get_state()
        return {"t": solver.t, "h": h.astype(out_dtype), "hu": hu.astype(out_dtype), "volume": solver.volume(),
                "inflow_volume": solver.inflow_volume, "outflow_volume": solver.outflow_volume}

    n = p.n_cells
    frames = Frames("frames", p.output_times, record=frame, items={
        "t": ((), np.float64), "h": ((n,), out_dtype), "hu": ((n,), out_dtype),
        "volume": ((), np.float64), "inflow_volume": ((), np.float64), "outflow_volume": ((), np.float64)})
    diag = FrontDiagnostics(p, lambda: solver.diagnostics(p.h_front, skip_cells), beta_star)
    events = {float(p.t_end), *(float(t) for t in p.output_times if 0.0 < t < p.t_end)}
    runner = Runner(solver, p, trackers=[diag, frames], events=events, record={"t_crit": math.nan},
                    desc=p.name or "cone")
    if not runner.run(**options):
        return runner.interruption()
    h_gate, u_gate = p.gate()
    info = runner.info(FORMAT)
    info.update({
        "nu": p.nu(),
        "dr": p.dr,
        "n_cells": p.n_cells,
        "r_outer": p.r_outer,
        "h_gate": h_gate,
        "u_gate": u_gate,
        "beta_star": beta_star,
        "t_crit_step": runner.record["t_crit"],  # first recorded time with Fr_min <= beta*
        "t_final": solver.t,
        "final_volume": solver.volume(),
        "inflow_volume": solver.inflow_volume,
        "outflow_volume": solver.outflow_volume,
    })
    rec = runner.results()
    dv = rec.pop("diag_v")
    diag_cols = {f"diag_{k}": dv[:, j - 1].copy() for j, k in enumerate(DIAG_FIELDS) if j > 0}
    h_f, hu_f = solver.get_state()
    res = {"r": p.grid(), **rec, **diag_cols, "final_h": h_f, "final_hu": hu_f,
           "params": json.dumps(info, sort_keys=True)}
    if out is not None:
        results.write(out, res, info, SCHEMA, model="cone")
    res["info"] = info
    return res


load = results.load  # read a result file (``info``: the parsed run record)

register_model("cone", chapter="ch04", params=ConeParams, run=run, multithreaded=False,
               warm=lambda: warm())  # warm(): below, with the numba-cache helpers


# ---------------------------------------------------------------------------
# numba caches
def warm() -> None:
    """Compile/load the radial kernels once (tiny grid, basal friction, viscous)."""
    s = make_solver(ConeParams(nr=100, R_gate=0.085, Lr=0.5084))
    s.step(dt_limit=1e-4)
    s.diagnostics(H_FRONT)
