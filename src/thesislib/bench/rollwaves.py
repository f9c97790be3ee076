"""Benchmarks of the chapter 5 travelling-wave theory (``thesislib bench --only rollwaves``)."""

from __future__ import annotations

import numpy as np

from ..materials import bidisperse_mixture
from ..paths import load_config
from ..rollwaves.families import same_flux_family
from ..rollwaves.phase_diagram import phase_diagram
from . import register_bench, timeit


@register_bench("rollwaves")
def bench_rollwaves(quick: bool) -> dict:
    cfg = (load_config() or {}).get("figures", {}).get("ch05", {})
    n_fam = int(cfg.get("family_members", 8))
    nf = int(cfg.get("phase_nf", 40))
    nA = int(cfg.get("phase_nA", 40))
    fmax = float(cfg.get("phase_fmax_hz", 5.0))
    if quick:
        nf, nA = 10, 10
    m5 = bidisperse_mixture(0.5)
    m8 = bidisperse_mixture(0.8)
    t_fam = timeit(lambda: same_flux_family(m5, 2e-3, n=n_fam), repeat=3 if quick else 5)
    f = np.linspace(fmax / nf, fmax, nf)
    A = np.linspace(0.0, 1.0, nA)
    t_pd = timeit(lambda: phase_diagram(m8, 2e-3, 0.8, f, A), repeat=1 if quick else 3)
    return {
        "rollwaves_family_fig5_7_s": t_fam,
        "rollwaves_family_fig5_7_members": n_fam,
        "rollwaves_phase_diagram_fig5_11_s": t_pd,
        "rollwaves_phase_diagram_fig5_11_grid": f"{nf}x{nA}",
    }
