r"""Chapter 4 beyond the thesis: the depth-averaged flow on the whole developed cone ("pac-man" domain).

The thesis's conclusions ask for "two-dimensional depth-averaged simulations in the 'pac-man domain'
(see figure 6 of chapter 4)"; its section 4.2 suspects an adjustment region between the first
stopped material and the developed fingers behind the steeper r_crit(Q) and finger-number gradients.
This model is that simulation.

Domain (fig. 4.6).  The developed cone: the disk r <= L_r with the wedge 2 pi (1 - cos zeta) removed,
polar angle 0 <= theta < 2 pi cos zeta, the two edges identified (periodic); gravity g sin(zeta)
along e_r.  The equations are the axisymmetric ones of :mod:`thesislib.models.cone` (ch. 4 eqs
3.3-3.4) with the azimuthal velocity and theta derivatives restored (polar coordinates on the flat
developed surface; derivation and discretisation in :mod:`thesislib.numerics.ktpolar`), the same
three-regime friction with the exact static friction, the viscous in-plane stress nu h^{3/2} D.

Grid: the radial grid of :class:`~thesislib.models.cone.ConeParams` (``nr`` cells over the whole
cone, dr = L_r/nr, stored from the gate) times ``ntheta`` azimuthal cells.

Gate (4.3) with seeded perturbations.  The gate face carries, in each azimuthal cell j, the state
(h_g (1 + A xi_j), u_g): A = ``perturbation`` (relative amplitude), xi_j = sum_{k=1}^{K} cos(k phi_j +
psi_k) / max|.| with the azimuth phi = 2 pi theta/Theta and random phases psi_k (numpy
``default_rng(seed)``), K = ``perturbation_modes``; sum_j xi_j = 0 (discrete orthogonality), so the
inflow is Q.  ``gate_state``: "critical" is the thesis's Fr_gate (= 1); "steady" (default) puts the
gate on the steady axisymmetric solution, Fr_gate = its Froude number at R_gate
(:mod:`thesislib.models.cone_steady`), with the same flux Q.  The thesis observes that the flow
"rapidly adjust[s] to the steady solution ... regardless of the values set at the gate" (section 4.1),
and so it does: on its grid (nr = 2000) r_crit is the same with either gate; but on the coarse grids a
2-D run can afford (dr = 1-2 mm) the Fr = 1 gate's adjustment jump, inside the first cell,
undershoots to Fr < beta* and stops the flow at the gate, which the steady gate avoids.

Diagnostics (every ``diag_every`` steps): the front r_f(theta) (outer face of the outermost cell of
each column thicker than ``h_front``), its mean, minimum and maximum, the minimum Froude number of the
cells thicker than h_front beyond ``diag_skip`` from the gate (static cells count as 0), the number
of those cells and of those at rest.  The first time a cell beyond ``diag_skip`` is at rest is the
break-up (the experiment's t*: the first material stops); r_crit of the 2-D run is the mean front
then (as measured, ch. 4 eq. 2.1).  Fingers are counted by :mod:`thesislib.analysis.ch04_cone2d`.

Output (:data:`SCHEMA`): r, theta, frames of h, h u_r, h u_theta at ``output_times``, the diagnostics,
the volume budget, the final state, the gate thickness per azimuthal cell, and the run record.
"""

from __future__ import annotations

import functools
import json
import math
import os
from dataclasses import dataclass

import numba as nb
import numpy as np

from .. import friction as fr
from .. import results
from ..numerics.ktpolar import KTPolar
from . import cone_steady
from .cone import ConeParams, gate_state
from .registry import register_model
from .runner import Frames, Runner, Series

FORMAT = "thesislib.cone2d/1"
GATE_STATES = ("steady", "critical")
MIN_CELLS_PER_MODE = 4  # the shortest perturbation wave spans >= 4 azimuthal cells


@dataclass(frozen=True)
class Cone2DParams(ConeParams):
    """Parameters of one 2-D cone run (SI; fields of :class:`~thesislib.models.cone.ConeParams` plus the
    azimuthal grid and the gate perturbation)."""

    MODEL = "cone2d"

    nr: int = 254  # cells over the whole cone [0, Lr]: dr = 2 mm
    ntheta: int = 256
    t_end: float = 30.0
    perturbation: float = 0.02  # relative amplitude A of the gate thickness perturbation
    perturbation_modes: int = 32  # K azimuthal modes k = 1..K
    seed: int = 0
    gate_state: str = "steady"  # "steady": gate on the steady solution; "critical": Fr_gate of (4.3)
    diag_skip: float = 0.01  # the gate layer is left out of Fr_min and of the rest count [m]
    output_dtype: str = "float32"

    def validate(self) -> None:
        super().validate()
        if int(self.ntheta) != self.ntheta or self.ntheta < 8:
            raise ValueError(f"ntheta must be an integer >= 8, got {self.ntheta!r}")
        if not (math.isfinite(self.perturbation) and 0.0 <= self.perturbation < 1.0):
            raise ValueError(f"perturbation (relative gate amplitude) must lie in [0, 1), got {self.perturbation!r}")
        if int(self.perturbation_modes) != self.perturbation_modes or not (
                1 <= self.perturbation_modes <= self.ntheta // MIN_CELLS_PER_MODE):
            raise ValueError(f"perturbation_modes must be an integer in [1, ntheta/{MIN_CELLS_PER_MODE}] = "
                             f"[1, {self.ntheta // MIN_CELLS_PER_MODE}], got {self.perturbation_modes!r}")
        if int(self.seed) != self.seed or self.seed < 0:
            raise ValueError(f"seed must be an integer >= 0, got {self.seed!r}")
        if self.gate_state not in GATE_STATES:
            raise ValueError(f"gate_state must be one of {GATE_STATES}, got {self.gate_state!r}")

    def theta_grid(self) -> np.ndarray:
        """Azimuthal cell centres [rad], 0 <= theta < 2 pi cos zeta."""
        dth = 2.0 * math.pi * math.cos(self.material.zeta) / self.ntheta
        return (np.arange(self.ntheta) + 0.5) * dth

    def gate_froude(self) -> float:
        """Froude number of the gate state: Fr_gate, or that of the steady solution at R_gate."""
        if self.gate_state == "critical":
            return self.Fr_gate
        return _steady_gate_froude(self.Q, self.material, self.R_gate)

    def gate(self) -> tuple[float, float]:
        """(h_gate, u_gate) of eq. (4.3) with :meth:`gate_froude`."""
        m = self.material
        return gate_state(self.Q, self.R_gate, m.zeta, m.g, self.gate_froude())

    def gate_profile(self) -> np.ndarray:
        """Perturbed gate thickness per azimuthal cell, h_g (1 + A xi_j) (module doc) [m]."""
        h_g, _ = self.gate()
        return h_g * (1.0 + self.perturbation * perturbation_shape(self.ntheta, self.perturbation_modes, self.seed))


@functools.lru_cache(maxsize=64)
def _steady_gate_froude(Q: float, material, R_gate: float) -> float:
    return float(cone_steady.inviscid(Q, material, R_gate).Fr[0])


def perturbation_shape(ntheta: int, modes: int, seed: int) -> np.ndarray:
    """xi_j = sum_{k=1}^{K} cos(k phi_j + psi_k), scaled to max |xi| = 1 (phi_j = 2 pi (j + 1/2)/ntheta,
    psi_k uniform random with ``seed``); zero mean to round-off for K < ntheta."""
    rng = np.random.default_rng(int(seed))
    psi = rng.uniform(0.0, 2.0 * math.pi, int(modes))
    phi = 2.0 * math.pi * (np.arange(ntheta) + 0.5) / ntheta
    k = np.arange(1, int(modes) + 1)
    xi = np.cos(np.outer(phi, k) + psi).sum(axis=1)
    xi -= xi.mean()
    return xi / np.max(np.abs(xi))


def make_solver(p: Cone2DParams) -> KTPolar:
    p.validate()
    m = p.material
    _, u_g = p.gate()
    s = KTPolar(p.n_cells, p.ntheta, p.dr, p.R_gate, g=m.g, zeta=m.zeta, nu=p.nu(), law="basal",
                params=fr.friction_params(m), theta=p.theta, cfl=p.cfl, h_dry=p.h_dry, dt_max=p.dt_max,
                gate=(p.gate_profile(), u_g))
    p.apply_face_rules(s)  # held_face, slow_face (models.base.FaceRules, inherited from ConeParams)
    return s


@nb.njit(cache=True)
def diagnostics(h, m, n, h_front, sqrt_gc, rf, i0, out):
    """out = (mean, min, max of the front r_f(theta), Fr_min beyond cell i0 (static = 0), wet cells
    counted, of which at rest) over the interior of the padded arrays (module doc)."""
    G = 2
    nx = h.shape[0] - 2 * G
    ny = h.shape[1] - 2 * G
    s = 0.0
    rmin = np.inf
    rmax = -np.inf
    fmin = np.inf
    nwet = 0
    nst = 0
    for j in range(G, ny + G):
        kf = -1
        for i in range(nx - 1, -1, -1):
            if h[i + G, j] > h_front:
                kf = i
                break
        rfj = rf[kf + 1]
        s += rfj
        rmin = min(rmin, rfj)
        rmax = max(rmax, rfj)
        for i in range(i0, kf + 1):
            hh = h[i + G, j]
            if hh > h_front:
                nwet += 1
                mm = m[i + G, j]
                nn = n[i + G, j]
                if mm == 0.0 and nn == 0.0:
                    nst += 1
                    f = 0.0
                else:
                    f = math.sqrt(mm * mm + nn * nn) / hh / (sqrt_gc * math.sqrt(hh))
                if f < fmin:
                    fmin = f
    out[0] = s / ny
    out[1] = rmin
    out[2] = rmax
    out[3] = fmin
    out[4] = nwet
    out[5] = nst


DIAG_FIELDS = ("t", "r_front_mean", "r_front_min", "r_front_max", "Fr_min", "n_wet", "n_static")

_V = results.Var
SCHEMA = {
    "r": _V(("r",), "m", "distance from the apex along the generatrix (cell centre)"),
    "theta": _V(("theta",), "rad", "polar angle on the developed cone (cell centre), period 2 pi cos(zeta)"),
    "t": _V(("time",), "s", "time of the output frame", name="time"),
    "h": _V(("time", "r", "theta"), "m", "flow thickness"),
    "hu": _V(("time", "r", "theta"), "m2 s-1", "radial volume flux h u_r"),
    "hv": _V(("time", "r", "theta"), "m2 s-1", "azimuthal volume flux h u_theta"),
    "volume": _V(("time",), "m3", "volume of material on the cone"),
    "inflow_volume": _V(("time",), "m3", "volume supplied through the gate since t = 0"),
    "outflow_volume": _V(("time",), "m3", "volume that left the cone at the rim since t = 0"),
    "diag_t": _V(("diag_time",), "s", "time of the front diagnostics (end of the step)", name="diag_time"),
    "diag_r_front_mean": _V(("diag_time",), "m", "mean over theta of the front position"),
    "diag_r_front_min": _V(("diag_time",), "m", "minimum over theta of the front position"),
    "diag_r_front_max": _V(("diag_time",), "m", "maximum over theta of the front position"),
    "diag_Fr_min": _V(("diag_time",), "1", "minimum Froude number beyond diag_skip (static cells count as 0)"),
    "diag_n_wet": _V(("diag_time",), "1", "number of cells thicker than h_front beyond diag_skip"),
    "diag_n_static": _V(("diag_time",), "1", "number of those cells at rest"),
    "gate_h": _V(("theta",), "m", "gate thickness per azimuthal cell (perturbed eq. 4.3)"),
    "final_h": _V(("r", "theta"), "m", "flow thickness at the end of the run"),
    "final_hu": _V(("r", "theta"), "m2 s-1", "radial volume flux at the end of the run"),
    "final_hv": _V(("r", "theta"), "m2 s-1", "azimuthal volume flux at the end of the run"),
}


class BreakUp(Series):
    """The diagnostics every ``diag_every`` steps and at the last one; records the first time Fr_min
    reaches beta* (``t_crit``) and the first time a cell beyond diag_skip is at rest (``t_stop``)."""

    def __init__(self, p: Cone2DParams, record, beta_star: float):
        super().__init__("diag", record, (len(DIAG_FIELDS) - 1,), t_key="diag_t", v_key="diag_v",
                         every_steps=p.diag_every, at_stop=True, on_record=self._events)
        self.beta_star = beta_star

    def _events(self, row, run):
        t = run.solver.t
        if not math.isfinite(run.record["t_crit"]) and row[3] <= self.beta_star:
            run.record["t_crit"] = t
        if not math.isfinite(run.record["t_stop"]) and row[5] > 0:
            run.record["t_stop"] = t


def run(p: Cone2DParams, out: str | os.PathLike | None = None, **options) -> dict:
    """Run one 2-D cone simulation; returns the result dict (also written to ``out`` if given).
    ``options``: those of :meth:`thesislib.models.runner.Runner.run`."""
    solver = make_solver(p)
    skip_cells = int(math.ceil(p.diag_skip / p.dr - 1e-9))
    out_dtype = np.dtype(p.output_dtype)
    dbuf = np.zeros(6)

    def diag():
        diagnostics(solver.h, solver.m, solver.n, p.h_front, solver.sqrt_gc, solver.rf, skip_cells, dbuf)
        return dbuf.copy()

    def frame():
        h, hu, hv = solver.get_state()
        return {"t": solver.t, "h": h.astype(out_dtype), "hu": hu.astype(out_dtype), "hv": hv.astype(out_dtype),
                "volume": solver.volume(), "inflow_volume": solver.inflow_volume,
                "outflow_volume": solver.outflow_volume}

    shp = (p.n_cells, p.ntheta)
    frames = Frames("frames", p.output_times, record=frame, items={
        "t": ((), np.float64), "h": (shp, out_dtype), "hu": (shp, out_dtype), "hv": (shp, out_dtype),
        "volume": ((), np.float64), "inflow_volume": ((), np.float64), "outflow_volume": ((), np.float64)})
    tracker = BreakUp(p, diag, p.material.beta_star)
    events = {float(p.t_end), *(float(t) for t in p.output_times if 0.0 < t < p.t_end)}
    runner = Runner(solver, p, trackers=[tracker, frames], events=events,
                    record={"t_crit": math.nan, "t_stop": math.nan}, desc=p.name or "cone2d")
    if not runner.run(**options):
        return runner.interruption()
    h_gate, u_gate = p.gate()
    info = runner.info(FORMAT)
    info.update({
        "nu": p.nu(), "dr": p.dr, "dtheta": solver.dth, "n_cells": p.n_cells, "ntheta": p.ntheta,
        "r_outer": p.r_outer, "h_gate": h_gate, "u_gate": u_gate, "Fr_gate_used": p.gate_froude(),
        "beta_star": p.material.beta_star, "t_crit_step": runner.record["t_crit"],
        "t_stop_step": runner.record["t_stop"], "t_final": solver.t, "final_volume": solver.volume(),
        "inflow_volume": solver.inflow_volume, "outflow_volume": solver.outflow_volume,
    })
    rec = runner.results()
    dv = rec.pop("diag_v")
    diag_cols = {f"diag_{k}": dv[:, j - 1].copy() for j, k in enumerate(DIAG_FIELDS) if j > 0}
    h_f, hu_f, hv_f = solver.get_state()
    res = {"r": p.grid(), "theta": p.theta_grid(), **rec, **diag_cols, "gate_h": solver.h_gate.copy(),
           "final_h": h_f, "final_hu": hu_f, "final_hv": hv_f, "params": json.dumps(info, sort_keys=True)}
    if out is not None:
        results.write(out, res, info, SCHEMA, model="cone2d")
    res["info"] = info
    return res


load = results.load


def warm() -> None:
    """Compile/load the polar kernels once (tiny grid, serial and parallel variants)."""
    p = Cone2DParams(nr=100, ntheta=8, perturbation_modes=2, t_end=1e-3)
    s = make_solver(p)
    for par in (False, True):
        s.parallel = par
        s.step(dt_limit=1e-4)
    diagnostics(s.h, s.m, s.n, p.h_front, s.sqrt_gc, s.rf, 0, np.zeros(6))


SECTION = "simulations_cone2d"  # its runs: ch04: simulations_cone2d: (ch04: simulations: holds the cone's)
# one core per job (several runs side by side): on a shared machine the parallel kernels cost ~10 times the
# CPU of the serial ones (measured, 254 x 256 grid), so the jobs run serially
register_model("cone2d", chapter="ch04", params=Cone2DParams, run=run, multithreaded=False,
               warm=lambda: warm(), section=SECTION)
