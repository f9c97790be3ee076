"""Benchmark of the chapter 3 steady-channel theory (``thesislib bench --only channel``)."""

from __future__ import annotations

import numpy as np

from ..analysis import ch03 as an3
from ..channel import dynamic_branch, steady_channel
from ..materials import SAND_TAKAGI2011
from . import register_bench, timeit


@register_bench("channel")
def bench_channel(quick: bool) -> dict:
    steady_channel(SAND_TAKAGI2011, 0.05)  # compile
    dynamic_branch(SAND_TAKAGI2011, 0.2, n=5)
    rep = 3 if quick else 10
    t1 = timeit(lambda: steady_channel(SAND_TAKAGI2011, 0.05), repeat=rep)
    t2 = timeit(lambda: dynamic_branch(SAND_TAKAGI2011, 0.2, n=200), repeat=rep)
    t3 = timeit(lambda: [steady_channel(SAND_TAKAGI2011, q, n=2) for q in np.linspace(0.01, 0.2, 200)],
                repeat=1 if quick else 3)
    t4 = timeit(lambda: an3.fig3_10_data({}), repeat=rep)
    return {
        "channel_steady_call_s": t1,
        "channel_dynamic_branch_200_s": t2,
        "channel_H_of_QM_200_inversions_s": t3,
        "channel_fig3_10_curve_s": t4,
    }
