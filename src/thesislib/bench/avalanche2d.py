"""Benchmark of the chapter 3 2-D avalanche model (``thesislib bench --only avalanche2d``)."""

from __future__ import annotations

import math
import time

import numba
import numpy as np

from .. import channel as ch
from ..models.avalanche2d import Avalanche2DParams, make_solver, run
from ..paths import load_config
from ..simulate import run_params
from . import register_bench


def developed_channel_state(p: Avalanche2DParams, QM: float | None = None):
    """A developed leveed channel on the grid of ``p`` (for benchmarks): the steady
    BVP section of :func:`thesislib.channel.steady_channel` for Q_M (default: the
    schedule's first flux) from the source down to the bottom, thickness H and
    velocity u(y) in the channel, static levees half as steep as the minimal
    levee (appendix B), dry elsewhere."""
    m = p.material
    sol = ch.steady_channel(m, p.schedule[0][1] if QM is None else QM)
    lev = ch.minimal_levee(m, sol.H)
    x, y = p.grid()
    s_out = np.abs(y) - 0.5 * sol.W
    hy = np.where(s_out <= 0, sol.H, np.interp(s_out / 2.0, lev.s, lev.h, right=0.0))
    uy = np.where(s_out <= 0, np.interp(y, sol.y, sol.u), 0.0)
    h = np.where(x[:, None] >= p.x0, hy[None, :], 0.0)
    return h, h * uy[None, :]


@register_bench("avalanche2d")
def bench_avalanche2d(quick: bool) -> dict:
    """Cell-updates/s (one cell, one full SSP-RK2 step) on a developed channel."""
    if quick:
        p = Avalanche2DParams(nx=400, ny=120)
        nsteps = 10
    else:
        p = Avalanche2DParams()
        nsteps = 20
    s = make_solver(p)
    h, hu = developed_channel_state(p)
    qsrc = p.qm_at(0.0) / p.material.rho
    nmax = numba.config.NUMBA_NUM_THREADS
    out = {}
    dts = []
    for label, nt in (("all", nmax), ("1thread", 1)):
        numba.set_num_threads(nt)
        s.set_state(h, hu)
        s.step(qsrc=qsrc)  # compile / warm caches
        best = math.inf
        for _ in range(3):
            s.set_state(h, hu)
            t0 = time.perf_counter()
            for _ in range(nsteps):
                dt, reason = s.step(qsrc=qsrc)
                dts.append(dt)
            best = min(best, time.perf_counter() - t0)
        out[f"avalanche2d_cell_updates_per_s_{label}"] = p.nx * p.ny * nsteps / best
    numba.set_num_threads(nmax)
    s.set_state(h, hu)
    dt0, reason = s.step(qsrc=qsrc)
    out["avalanche2d_dt_over_1e-4"] = dt0 / 1e-4
    out["avalanche2d_dt_binding"] = reason
    out["avalanche2d_grid"] = f"{p.nx}x{p.ny}"
    out["avalanche2d_threads_all"] = nmax
    if not quick:
        # wall time of one fig. 3.14 run (run qm85 of the active config, default config/config.yaml) with
        # numba's full thread count; grids below PARALLEL_MIN_CELLS (250 x 75 is) use the serial kernels
        pq = Avalanche2DParams.from_dict(run_params(load_config(), "avalanche2d", "qm85"))
        t0 = time.perf_counter()
        r = run(pq, out=None, progress=False)
        out["avalanche2d_fig3_14_run_wall_s"] = time.perf_counter() - t0
        out["avalanche2d_fig3_14_run_grid"] = f"{pq.nx}x{pq.ny}"
        out["avalanche2d_fig3_14_run_steps"] = r["info"]["nsteps"]
    return out
