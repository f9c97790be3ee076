"""The overlay of user-digitised points (:mod:`thesislib.digitised`) on a figure that takes them."""

from __future__ import annotations

from ..analysis.digitised import load_checked, slots


def overlay(axes, figure: str):
    """Draw the points of ``data/digitised/<figure>.csv``, when the file exists, on the panels
    (``axes[slot.panel]``) of the figure's slots (:mod:`thesislib.analysis.digitised`), as open
    black diamonds labelled with their source; returns the loaded file or None."""
    d = load_checked(figure)
    if d is None:
        return None
    known = slots(figure)
    for name, ds in d.datasets.items():
        ax = axes[known[name].panel]
        ax.plot(ds.x, ds.y, "D", mfc="none", mec="k", ms=3.5, mew=0.8, label=f"digitised: {d.paper}")
        ax.legend(fontsize=6)
    return d
