"""Benchmark of the chapter 5 1-D roll-wave PDE model (``thesislib bench --only rollwaves1d``)."""

from __future__ import annotations

import math
import time

from ..models.rollwaves1d import RollWaves1DParams, RollWaveSolver
from . import register_bench


@register_bench("rollwaves1d")
def bench_rollwaves1d(quick: bool) -> dict:
    """Cell-updates/s (one cell, one SSP-RK2 step of h, hu, phi, phi_R; serial kernels) on a developed
    roll-wave train."""
    p = RollWaves1DParams(nx=2000 if quick else 20000, t_end=1.0, A=0.5)
    s = RollWaveSolver(p)
    s.start_tracer(1.0, 1.2)
    for _ in range(50):
        s.step()
    st = s.full_state()
    nsteps = 200 if quick else 400
    best = math.inf
    for _ in range(3):
        s.restore(st)
        t0 = time.perf_counter()
        for _ in range(nsteps):
            s.step()
        best = min(best, time.perf_counter() - t0)
    return {"rollwaves1d_cell_updates_per_s_1thread": p.nx * nsteps / best, "rollwaves1d_grid": p.nx,
            "rollwaves1d_dt_binding": s.last_reason}
