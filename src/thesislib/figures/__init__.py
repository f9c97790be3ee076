"""Figures of the thesis: one module per chapter, one function per figure.

Each figure function takes keyword options (resolution etc. from the workflow
config) and returns a :class:`matplotlib.figure.Figure`.  Functions register
themselves with :func:`register`, which is what the Snakefile and the
``thesislib figure`` command read: ``snakemake -n`` lists every registered
figure.  Figures that plot simulation results name their input files through
``inputs`` (a callable of the config returning paths), so that Snakemake
tracks them.

Saving goes through :func:`save`, which writes PDF/PNG/SVG without
timestamps, so that a rerun reproduces the files byte for byte.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import matplotlib.pyplot as plt

CHAPTER_MODULES = ("ch02", "ch03", "ch03_sim", "ch04", "ch05")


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
    """Build one figure and return it."""
    return get(chapter, name).func(**options)


def save(fig, paths) -> list[Path]:
    """Save ``fig`` to each path (format from the suffix), without timestamps."""
    out = []
    for p in [paths] if isinstance(paths, (str, Path)) else paths:
        p = Path(p)
        p.parent.mkdir(parents=True, exist_ok=True)
        suffix = p.suffix.lower()
        if suffix == ".pdf":
            md = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None}
        elif suffix == ".png":
            md = {"Software": None}
        elif suffix == ".svg":
            md = {"Date": None, "Creator": None}
        else:
            md = None
        with plt.rc_context({"svg.hashsalt": "thesislib"}):
            fig.savefig(p, metadata=md, dpi=150 if suffix == ".png" else None)
        out.append(p)
    plt.close(fig)
    return out
