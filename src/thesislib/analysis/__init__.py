"""Measurements on results and the comparison rows of the tables and notebooks.

One module per chapter (:mod:`.ch02`, :mod:`.ch03`, :mod:`.ch04`, :mod:`.ch05`).  Analysis sits
between the results and their presentation::

    materials, friction, profiles -> channel, rollwaves, numerics -> models
        -> results -> analysis -> figures, tables -> cli

It reads simulation results through :mod:`thesislib.results` only (a missing
result raises :class:`thesislib.results.MissingResultError`, which names the
Snakemake target), may run a solver where a measurement needs one (the
chapter-3 creep check continues a deposit), and never imports
:mod:`thesislib.figures` or :mod:`thesislib.tables`.  Figure modules plot what
these functions return; table functions (:mod:`thesislib.tables`) turn it into
DataFrames.  Values are SI; the unit factors below are for display columns and
axis labels only.

Helpers shared by the chapters (one definition each): :func:`frame_index`
(the output frame at a time), :func:`velocity` (depth-averaged velocity,
zero on dry cells).
"""

from __future__ import annotations

import numpy as np

MM = 1e3  # metres -> millimetres
CM = 1e2  # metres -> centimetres
G_PER_S = 1e3  # kg/s -> g/s
CM3 = 1e6  # m^3 -> cm^3


def frame_index(d: dict, t: float) -> int:
    """Index of the output frame of result ``d`` at time ``t`` [s]; ValueError naming the output
    times when the run has no output within 1e-6 relative of t."""
    k = int(np.argmin(np.abs(d["t"] - t)))
    if abs(d["t"][k] - t) > 1e-6 * max(1.0, t):
        raise ValueError(f"the run has no output at t = {t} s (outputs: {list(np.round(d['t'], 4))})")
    return k


def velocity(h, hu, h_dry: float) -> np.ndarray:
    """Depth-averaged velocity hu/h on cells thicker than ``h_dry`` [m], 0 on dry cells."""
    h = np.asarray(h, dtype=np.float64)
    return np.where(h > h_dry, np.asarray(hu, dtype=np.float64) / np.maximum(h, h_dry), 0.0)
