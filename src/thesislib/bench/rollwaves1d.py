"""Benchmark of the chapter 5 1-D roll-wave PDE model (``thesislib bench --only rollwaves1d``)."""

from __future__ import annotations

import math
import time

import numba

from ..models.rollwaves1d import RollWaves1DParams, RollWaveSolver
from . import register_bench

THESIS_CELLS = 50_000  # ch. 5 section 6: 0 <= x <= 5 m on 50 000 cells


@register_bench("rollwaves1d")
def bench_rollwaves1d(quick: bool) -> dict:
    """Cell-updates/s (one cell, one SSP-RK2 step of h, hu, phi, phi_R) on a developing roll-wave train
    with the tracer on, at the thesis's 50 000 cells (``quick``: 2000), on one numba thread and on
    numba's full thread count (the model's default kernels: parallel from
    :data:`thesislib.numerics.solver.PARALLEL_MIN_CELLS` cells on; the same results either way)."""
    nx = 2000 if quick else THESIS_CELLS
    p = RollWaves1DParams(nx=nx, t_end=1.0, A=0.5)
    s = RollWaveSolver(p)
    s.start_tracer(1.0, 1.2)
    for _ in range(50):
        s.step()
    st = s.full_state()
    nsteps = 200 if quick else 100
    nmax = numba.config.NUMBA_NUM_THREADS
    out = {}
    for label, nt in (("1thread", 1), ("all", nmax)):
        numba.set_num_threads(nt)
        s.restore(st)
        s.step()  # compile / warm caches
        best = math.inf
        for _ in range(3):
            s.restore(st)
            t0 = time.perf_counter()
            for _ in range(nsteps):
                s.step()
            best = min(best, time.perf_counter() - t0)
        out[f"rollwaves1d_cell_updates_per_s_{label}"] = p.nx * nsteps / best
    numba.set_num_threads(nmax)
    out.update({"rollwaves1d_grid": p.nx, "rollwaves1d_threads_all": nmax, "rollwaves1d_parallel_kernels": s._par(),
                "rollwaves1d_dt_binding": s.last_reason})
    return out
