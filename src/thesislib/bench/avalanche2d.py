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
    """Cell-updates/s (one cell, one full SSP-RK2 step) on a developed channel; the active-set
    speedup (:func:`bench_active_set`)."""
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
    out.update(bench_active_set(quick))
    return out


def _bilinear(z: np.ndarray, x0, y0, x1, y1) -> np.ndarray:
    """z on the cell centres (x0, y0) interpolated bilinearly (separably) to (x1, y1), constant beyond."""
    zx = np.stack([np.interp(x1, x0, z[:, j]) for j in range(z.shape[1])], axis=1)
    return np.stack([np.interp(y1, y0, zx[i]) for i in range(zx.shape[0])], axis=0)


def channel_state_qm85(p: Avalanche2DParams, t: float = 80.0):
    """(h, hu, hv) of run qm85 at time ``t`` (the developed 85 g/s channel of fig. 3.14, with static
    levees and dry margins) on the grid of ``p``: the frame nearest ``t`` of the workflow's result
    ``results/ch03/avalanche2d/qm85.nc`` when it exists, else of that run (active config) computed
    up to ``t``; interpolated bilinearly when the grids differ; and where the source is dry."""
    from .. import results

    path = results.result_path("ch03", "avalanche2d", "qm85")
    if path.exists():
        d = results.load(path)
        k = int(np.argmin(np.abs(np.asarray(d["t"]) - t)))
        x0, y0 = d["x"], d["y"]
        fields = [np.asarray(d[f][k], dtype=np.float64) for f in ("h", "hu", "hv")]
    else:
        pq = Avalanche2DParams.from_dict({**run_params(load_config(), "avalanche2d", "qm85"), "t_end": t,
                                          "output_times": [t], "output_dtype": "float64", "probes": []})
        r = run(pq, out=None, progress=False)
        x0, y0 = pq.grid()
        fields = [r[f][-1] for f in ("h", "hu", "hv")]
    x1, y1 = p.grid()
    if fields[0].shape != (p.nx, p.ny) or not (np.allclose(x0, x1) and np.allclose(y0, y1)):
        fields = [_bilinear(f, x0, y0, x1, y1) for f in fields]
    h, hu, hv = fields
    return h, np.where(h > p.h_dry, hu, 0.0), np.where(h > p.h_dry, hv, 0.0)


def bench_active_set(quick: bool) -> dict:
    """Full-domain time over active-set time of the same steps from the same state (bit-identical
    results, checked): run qm85 at t = 80 s (:func:`channel_state_qm85`) on the thesis grid
    1000 x 300 (``quick``: the default grid 250 x 75), stepped at 85 g/s until the levees are held
    again (the active fraction, cells computed over cells, settles), then timed both ways."""
    p = Avalanche2DParams(nx=250, ny=75) if quick else Avalanche2DParams()
    nsteps = 100 if quick else 20
    qsrc = p.qm_at(0.0) / p.material.rho
    s = make_solver(p)
    s.active_set = True  # to settle (the default is off on small grids)
    s.active_max_fraction = None  # the active set itself, not its switch to the full domain
    s.set_state(*channel_state_qm85(p))
    block = 200 if quick else 100
    frac = []
    for _ in range(20):  # settle: blocks of steps until the active fraction changes by < 0.01
        a0, n0 = s.active_cells, s.active_total
        for _ in range(block):
            s.step(qsrc=qsrc)
        frac.append((s.active_cells - a0) / (s.active_total - n0))
        if len(frac) >= 2 and abs(frac[-1] - frac[-2]) < 0.01:
            break
    state = [a.copy() for a in s.get_state()]
    clock = s.state_dict()
    times, ends = {}, {}
    for on in (False, True, False, True):  # interleaved, best of two each
        s.set_state(*state)
        s.load_state_dict(clock)
        s.active_set = on
        s.step(qsrc=qsrc)  # the first stage after a reset computes every cell
        a0, n0 = s.active_cells, s.active_total
        t0 = time.perf_counter()
        for _ in range(nsteps):
            s.step(qsrc=qsrc)
        wall = time.perf_counter() - t0
        times[on] = min(wall, times.get(on, math.inf))
        ends[on] = [a.copy() for a in s.get_state()] + [np.array(s.t)]
        if on:
            active = (s.active_cells - a0) / (s.active_total - n0)
    same = all(np.array_equal(a, b) for a, b in zip(ends[False], ends[True]))
    return {
        "avalanche2d_active_speedup": times[False] / times[True],
        "avalanche2d_active_fraction": active,
        "avalanche2d_active_settle_steps": block * len(frac),
        "avalanche2d_active_bit_identical": bool(same),
        "avalanche2d_active_grid": f"{p.nx}x{p.ny}",
        "avalanche2d_active_steps_timed": nsteps,
        "avalanche2d_active_threads": numba.get_num_threads(),
    }
