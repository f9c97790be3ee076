"""Figures of the thesis: one module per chapter, one function per figure.

Each figure function takes keyword options (resolution etc. from the workflow
config) and returns a :class:`matplotlib.figure.Figure`.  Functions register
themselves with :func:`register`, which is what the Snakefile and the
``thesislib figure`` command read: ``snakemake -n`` lists every registered
figure.  Figures that plot simulation results name their input files through
``inputs`` (a callable of the config returning paths), so that Snakemake
tracks them.

The options of ``figures: <chapter>:`` in the config are those of :data:`FIGURE_OPTIONS`;
:func:`check_options` refuses any other (a typo would otherwise be ignored in silence) and
values of the wrong type, naming the option and the valid ones.

Saving goes through :func:`save`, which writes PDF/PNG/SVG without
timestamps, so that a rerun reproduces the files byte for byte, and with the
provenance record (:mod:`thesislib.provenance`) in their metadata.
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import matplotlib.pyplot as plt

CHAPTER_MODULES = ("ch02", "ch03", "ch03_sim", "ch04", "ch05")

# ``figures: <chapter>:`` options of the config, as the figure functions read them: integer
# counts (points per curve, members, samples) and numbers (or lists of numbers)
_COUNTS = ("n_points", "n_branch", "n_profile", "nz", "family_members", "fig5_8_members", "profile_points",
           "phase_nf", "phase_nA", "viscous_steps")
FIGURE_OPTIONS: dict[str, tuple[str, ...]] = {
    "ch02": ("n_points",),
    "ch03": ("n_branch", "n_profile", "nz", "Q_max_sand", "Q_max_glass"),
    "ch05": ("max_wavelength_m", "family_members", "fig5_6_trough_fractions", "fig5_8_members", "fig5_8_phi0",
             "fig5_9_Q2_ratios", "profile_points", "n_points", "phase_nf", "phase_nA", "phase_fmax_hz",
             "viscous_steps", "viscous_wavelength_m"),
}


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_options(config) -> None:
    """Refuse unknown chapters or options under ``figures:`` of ``config`` and values of the wrong
    type: ValueError naming the option and the valid ones (:data:`FIGURE_OPTIONS`)."""
    figs = (config or {}).get("figures") or {}
    if not isinstance(figs, dict):
        raise ValueError(f"figures: must be a mapping of chapters {sorted(FIGURE_OPTIONS)}, got {figs!r}")
    for chapter, opts in figs.items():
        if chapter not in FIGURE_OPTIONS:
            raise ValueError(f"unknown chapter {chapter!r} under figures: in the config; "
                             f"valid: {sorted(FIGURE_OPTIONS)}")
        opts = opts or {}
        if not isinstance(opts, dict):
            raise ValueError(f"figures: {chapter}: must be a mapping of options, got {opts!r}")
        valid = FIGURE_OPTIONS[chapter]
        bad = sorted(set(opts) - set(valid), key=str)
        if bad:
            raise ValueError(f"unknown figure option(s) {bad} under figures: {chapter}:; valid: {sorted(valid)}")
        for k, v in opts.items():
            if k in _COUNTS:
                if not (isinstance(v, int) and not isinstance(v, bool) and v >= 1):
                    raise ValueError(f"figures: {chapter}: {k} must be an integer >= 1, got {v!r}")
            elif not (_is_number(v) or (isinstance(v, list) and v and all(_is_number(a) for a in v))):
                raise ValueError(f"figures: {chapter}: {k} must be a finite number or a list of finite numbers, "
                                 f"got {v!r}")


@dataclass(frozen=True)
class FigureSpec:
    chapter: str
    name: str
    func: Callable
    caption: str
    inputs: Callable[[dict], list[str]] = field(default=lambda config: [])


_REGISTRY: dict[tuple[str, str], FigureSpec] = {}


def register(chapter: str, name: str, caption: str, inputs: Callable[[dict], list[str]] | None = None):
    """Decorator: register a figure function as ``figures/<chapter>/<name>.{pdf,png}``."""

    def deco(func):
        _REGISTRY[(chapter, name)] = FigureSpec(chapter, name, func, caption, inputs or (lambda config: []))
        return func

    return deco


def _load_all() -> None:
    for mod in CHAPTER_MODULES:
        try:
            importlib.import_module(f"{__name__}.{mod}")
        except ModuleNotFoundError as exc:  # a chapter not written yet
            if exc.name != f"{__name__}.{mod}":
                raise


def registry() -> dict[tuple[str, str], FigureSpec]:
    """All registered figures, keyed by (chapter, name)."""
    _load_all()
    return dict(sorted(_REGISTRY.items()))


def get(chapter: str, name: str) -> FigureSpec:
    reg = registry()
    try:
        return reg[(chapter, name)]
    except KeyError:
        known = ", ".join(f"{c}/{n}" for c, n in reg)
        raise KeyError(f"no figure {chapter}/{name}; known figures: {known}") from None


def make(chapter: str, name: str, **options):
    """Build one figure and return it (the ``figures:`` options of ``config`` checked first)."""
    spec = get(chapter, name)
    if options.get("config") is not None:
        check_options(options["config"])
    return spec.func(**options)


def check_formats(paths) -> None:
    """ValueError naming the first path whose suffix is not a format matplotlib writes."""
    from matplotlib.backend_bases import FigureCanvasBase

    known = FigureCanvasBase.get_supported_filetypes()
    for p in [paths] if isinstance(paths, (str, Path)) else paths:
        if Path(p).suffix.lower().lstrip(".") not in known:
            raise ValueError(f"unknown figure format {Path(p).suffix!r} of {str(p)!r}; valid: {sorted(known)}")


def save(fig, paths, provenance=None) -> list[Path]:
    """Save ``fig`` to each path (format from the suffix), without timestamps; ``provenance`` (a
    :class:`thesislib.provenance.Record`) goes into the PNG/PDF/SVG metadata.  150 dpi for the PNG
    and for the rasterized artists of a vector file (the dense meshes of the 2-D fields: drawn as
    vectors, one polygon per cell, the thesis-grid fields made PDFs of 40-110 MB that took minutes to
    write)."""
    from ..provenance import figure_metadata

    out = []
    for p in [paths] if isinstance(paths, (str, Path)) else paths:
        p = Path(p)
        p.parent.mkdir(parents=True, exist_ok=True)
        suffix = p.suffix.lower()
        md = figure_metadata(suffix, provenance)
        with plt.rc_context({"svg.hashsalt": "thesislib"}):
            fig.savefig(p, metadata=md, dpi=150)
        out.append(p)
    plt.close(fig)
    return out
