r"""Chapter 2 analysis: the dam-break verification run against Ritter's solution.

The run ``ritter`` under ``ch02: simulations: runs:`` of :mod:`thesislib.models.dambreak`
(the frictionless shallow-water equations, ch. 2 section 2.1.6 eqs (2.1.58)-(2.1.59) with
zeta = 0, mu = 0, nu = 0) is read through :mod:`thesislib.results`; :func:`ritter_comparison`
measures its depth against :func:`thesislib.models.dambreak.ritter` at every output time.
"""

from __future__ import annotations

import math

import numpy as np

from .. import results
from ..models.dambreak import ritter

CHAPTER, MODEL, RUN = "ch02", "dambreak", "ritter"


def inputs(config) -> list[str]:
    """Snakemake target of fig. ch02/fig2_ritter_dambreak (the run ``ritter`` when the config defines it)."""
    runs = ((config or {}).get(CHAPTER, {}) or {}).get("simulations", {}).get("runs", {}) or {}
    return results.targets(CHAPTER, MODEL, [RUN]) if RUN in runs else []


def load_ritter() -> dict:
    """``results/ch02/dambreak/ritter.nc`` (:class:`~thesislib.results.MissingResultError` names the target)."""
    return results.load_run(CHAPTER, MODEL, RUN)


def ritter_comparison(d: dict) -> dict:
    """Depth of a dam-break result ``d`` against Ritter's solution at each output time.

    Returns ``x`` [m], ``t`` [s], ``h`` and ``h_exact`` (nt, nx) [m], ``l1`` (nt,) = sum |h - h_exact| dx
    [m^2], ``l1_rel`` = l1 / (h0 L) and the analytic front positions ``x_front`` = x_dam + 2 sqrt(g h0) t [m]."""
    p = d["info"]["params"]
    x, t, h = d["x"], np.asarray(d["t"], dtype=np.float64), np.asarray(d["h"], dtype=np.float64)
    dx = p["L"] / p["nx"]
    he = np.array([ritter(x, tk, h0=p["h0"], x_dam=p["x_dam"], g=p["g"])[0] for tk in t]).reshape(h.shape)
    l1 = np.sum(np.abs(h - he), axis=1) * dx
    return {"x": x, "t": t, "h": h, "h_exact": he, "l1": l1, "l1_rel": l1 / (p["h0"] * p["L"]),
            "x_front": p["x_dam"] + 2.0 * math.sqrt(p["g"] * p["h0"]) * t, "params": p}
