"""Which figures take digitised points (:mod:`thesislib.digitised`), and the comparison rows for them.

A :class:`Slot` names a dataset a figure accepts: the panel it is drawn on, the units of its x and
y values (those of the published figure's axes, which the reproduced figure uses too), and the
reproduced value at a digitised x (``model(x, config)``: the value in display units and a note).  The figure
overlays the points (:func:`thesislib.figures.digitised.overlay`); :func:`comparison_rows` gives a
row per point for the chapter's comparison table, in the columns of ``ch03/simulation_comparison``.
Slots are declared for the experiment figures the chapters compare with:

* ch. 3 fig. 3.10: Takagi et al.'s (2011) H(Q_M) [g/s, mm] and W(Q_M) [g/s, cm] on sand;
* ch. 3 fig. 3.12: Félix & Thomas's (2004) H(Q_M) [g/s, mm] and W_total(Q_M) [g/s, cm] on glass beads.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

from .. import channel as ch
from .. import digitised
from .ch03 import GLASS, SAND

G_PER_S, MM, CM = 1e3, 1e3, 1e2


@dataclass(frozen=True)
class Slot:
    figure: str
    dataset: str
    panel: int
    x_unit: str
    y_unit: str
    quantity: str
    model: Callable[[float, dict], tuple[float, str]]  # (value, a note on it)
    model_name: str


def _steady(mat, what):
    def model(Q_gs: float, config=None) -> tuple[float, str]:
        try:
            s = ch.steady_channel(mat, Q_gs / G_PER_S)
        except ValueError as exc:  # no steady channel at this flux (e.g. no h_start below Q_min)
            return float("nan"), f"no steady channel: {exc}"
        v = {"H": s.H * MM, "W": s.W * CM, "W_total": s.W_total * CM}[what]
        return v, f"{s.regime} regime"
    return model


SLOTS: tuple[Slot, ...] = (
    Slot("fig3_10_sand_thickness_width", "H", 0, "g/s", "mm", "sand, 32 deg: channel thickness H [mm]",
         _steady(SAND, "H"), "steady channel (thesislib.channel.steady_channel)"),
    Slot("fig3_10_sand_thickness_width", "W", 1, "g/s", "cm", "sand, 32 deg: channel width W [cm]",
         _steady(SAND, "W"), "steady channel (thesislib.channel.steady_channel)"),
    Slot("fig3_12_glass", "H", 0, "g/s", "mm", "glass beads, 25 deg: channel thickness H [mm]",
         _steady(GLASS, "H"), "steady channel (thesislib.channel.steady_channel)"),
    Slot("fig3_12_glass", "W_total", 1, "g/s", "cm", "glass beads, 25 deg: total width W_total [cm]",
         _steady(GLASS, "W_total"), "steady channel + 2 minimal levees (ChannelSolution.W_total)"),
)


def slots(figure: str) -> dict[str, Slot]:
    return {s.dataset: s for s in SLOTS if s.figure == figure}


def load_checked(figure: str) -> digitised.Digitised | None:
    """The digitised file of ``figure`` (or None), each dataset checked against the figure's slots:
    ValueError naming the file and the dataset or unit otherwise."""
    d = digitised.load(figure)
    if d is None:
        return None
    known = slots(figure)
    if not known:
        raise ValueError(f"{d.path}: figure {figure!r} takes no digitised points; figures that do: "
                         f"{sorted({s.figure for s in SLOTS})}")
    for name, ds in d.datasets.items():
        if name not in known:
            raise ValueError(f"{d.path}: dataset {name!r} is not one that {figure} takes (valid: {sorted(known)})")
        s = known[name]
        if (ds.x_unit, ds.y_unit) != (s.x_unit, s.y_unit):
            raise ValueError(f"{d.path}: dataset {name!r} must be in x: {s.x_unit}, y: {s.y_unit} (the axes of the "
                             f"figure), got x: {ds.x_unit}, y: {ds.y_unit}")
    return d


def inputs(*figures: str) -> Callable[[dict], list[str]]:
    """A Snakemake ``inputs`` callable: the digitised files of ``figures`` that exist."""
    return lambda config=None: [p for f in figures for p in digitised.present(f)]


def comparison_rows(figures, config=None) -> list[dict]:
    """One row per digitised point of ``figures`` (the columns of ``ch03/simulation_comparison``):
    the digitised y as the reference value and the reproduced value at the same x as computed."""
    rows = []
    for figure in figures:
        d = load_checked(figure)
        if d is None:
            continue
        known = slots(figure)
        for name, ds in d.datasets.items():
            s = known[name]
            for x, y in zip(ds.x, ds.y):
                v, how = s.model(float(x), config)
                rel = (v - y) / y if (y != 0 and math.isfinite(v)) else float("nan")
                rows.append({"quantity": f"{s.quantity} at Q_M = {x:.4g} {s.x_unit}", "run": "steady theory",
                             "grid": "", "thesis / reference": d.source(), "reference value": float(y),
                             "computed": v, "rel. diff": rel,
                             "note": f"{s.model_name}, {how}; user-digitised point, not data of the repository"})
    return rows
