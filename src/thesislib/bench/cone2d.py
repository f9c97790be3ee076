"""Benchmark of the 2-D developed-cone model (``thesislib bench --only cone2d``).

The step of :class:`~thesislib.numerics.ktpolar.KTPolar` on the grid of ``config/paper.yaml`` (508 x 768,
423 rows from the gate) early in a run, when the front is near the gate: every row computed against the
rows beyond the front skipped (:mod:`thesislib.numerics.ktpolar`, "The rows beyond the front"; the same
results, checked here bit for bit), one thread.  ``--quick``: 254 x 256."""

from __future__ import annotations

import math
import time

import numba
import numpy as np

from ..models.cone2d import Cone2DParams, make_solver
from . import register_bench


@register_bench("cone2d")
def bench_cone2d(quick: bool) -> dict:
    """ms per step, every row and the rows up to the front, and their ratio, from the same state."""
    kw = dict(nr=254, ntheta=256, perturbation_modes=32) if quick else dict(nr=508, ntheta=768, perturbation_modes=96)
    p = Cone2DParams(Q=35.16e-6, **kw)
    nmax = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        s = make_solver(p)
        s.advance(0.5)  # the front a few centimetres from the gate
        state = [a.copy() for a in s.get_state()]
        clock = s.state_dict()
        nsteps = 50 if quick else 100
        rows = s.nx + 2  # the padded end of the interior rows (ktpolar.G = 2)
        times, ends, computed = {}, {}, None
        for every in (True, False, True, False):  # interleaved, best of two each
            s.set_state(*state)
            s.load_state_dict(clock)
            if every:
                s._rows = lambda: rows
            else:
                s.__dict__.pop("_rows", None)
                computed = s._rows() - 2
            t0 = time.perf_counter()
            for _ in range(nsteps):
                s.step()
            wall = time.perf_counter() - t0
            times[every] = min(wall, times.get(every, math.inf))
            ends[every] = [a.copy() for a in s.get_state()] + [np.array([s.t, s.outflow_volume, s.inflow_volume])]
    finally:
        numba.set_num_threads(nmax)
    same = all(a.tobytes() == b.tobytes() for a, b in zip(ends[True], ends[False]))
    return {
        "cone2d_step_ms_every_row_1thread": 1e3 * times[True] / nsteps,
        "cone2d_step_ms_to_the_front_1thread": 1e3 * times[False] / nsteps,
        "cone2d_rows_speedup": times[True] / times[False],
        "cone2d_rows_computed_fraction": computed / s.nx,
        "cone2d_rows_bit_identical": bool(same),
        "cone2d_grid": f"{p.nr} x {p.ntheta} ({s.nx} x {s.ny} cells from the gate), t = 0.5 s",
    }
