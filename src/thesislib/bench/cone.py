"""Benchmark of the chapter 4 axisymmetric cone model (``thesislib bench --only cone``)."""

from __future__ import annotations

import math
import time

from ..models.cone import ConeParams, make_solver, run, warm
from . import register_bench


@register_bench("cone")
def bench_cone(quick: bool) -> dict:
    """Cell-updates/s of the radial SSP-RK2 step (serial kernels) and the wall time of one r_crit run."""
    p = ConeParams(Q=37e-6, nr=2000, t_end=12.0 if not quick else 3.0, stop_after_crit=0.0)
    warm()
    s = make_solver(p)
    s.advance(2.0)  # a developed flow behind the front
    h, hu = s.get_state()
    nsteps = 200 if quick else 2000
    best = math.inf
    for _ in range(3):
        s.set_state(h, hu)
        t0 = time.perf_counter()
        for _ in range(nsteps):
            s.step()
        best = min(best, time.perf_counter() - t0)
    t0 = time.perf_counter()
    r = run(p, progress=False)
    return {
        "cone_cell_updates_per_s_1thread": p.n_cells * nsteps / best,
        "cone_step_us_1thread": 1e6 * best / nsteps,
        "cone_grid": f"nr = {p.nr} ({p.n_cells} cells from the gate)",
        f"cone_run_Q37_to_{p.t_end:g}s_wall_s": time.perf_counter() - t0,
        "cone_run_steps": r["info"]["nsteps"],
        "cone_dt_binding": max(r["info"]["binding"], key=r["info"]["binding"].get),
    }
