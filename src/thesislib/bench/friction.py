"""Benchmark of the friction kernel (the innermost call of every solver)."""

from __future__ import annotations

import numpy as np

from .. import friction as fr
from ..materials import SAND_TAKAGI2011
from . import register_bench, timeit


@register_bench("friction")
def bench_friction(quick: bool) -> dict:
    n = 100_000 if quick else 1_000_000
    rng = np.random.default_rng(0)
    h = rng.uniform(1e-4, 2e-2, n)
    Fr = rng.uniform(0.0, 2.0, n)
    p = fr.friction_params(SAND_TAKAGI2011)
    out = np.empty(n)
    fr._mu_basal_array(h, Fr, p, out)  # compile / load cache
    t = timeit(lambda: fr._mu_basal_array(h, Fr, p, out))
    return {"friction_mu_basal_evals_per_s": n / t}
