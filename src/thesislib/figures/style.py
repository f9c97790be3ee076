"""Shared plotting conventions (SI inside the library, conversions here only)."""

from __future__ import annotations

import matplotlib.pyplot as plt

from ..analysis import CM, G_PER_S, MM  # noqa: F401  (unit factors, defined once in thesislib.analysis)

SAND_COLOUR = "tab:blue"
GLASS_COLOUR = "tab:red"

RC = {
    "figure.dpi": 100,
    "font.size": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "axes.grid": False,
    "lines.linewidth": 1.4,
}


def new_figure(ncols: int = 1, nrows: int = 1, width: float = 3.4, height: float = 2.8, **kw):
    """A figure with ``nrows x ncols`` axes of the given size per panel (inches)."""
    with plt.rc_context(RC):
        fig, axes = plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows), constrained_layout=True, **kw)
    return fig, axes


def panel_label(ax, label: str) -> None:
    ax.text(0.02, 0.97, f"({label})", transform=ax.transAxes, va="top", ha="left", fontweight="bold")
