"""Where the repository's folders are, and the active workflow configuration.

The Snakemake rules and the test suite set ``THESISLIB_ROOT`` and
``THESISLIB_CONFIG`` (a space-separated list of YAML files, merged in order);
without them the repository root is found by walking up from the working
directory (then from this file) to the folder that holds the ``Snakefile``,
and the default configuration ``config/config.yaml`` is used.
"""

from __future__ import annotations

import os
from pathlib import Path



def repo_root() -> Path:
    env = os.environ.get("THESISLIB_ROOT")
    if env:
        return Path(env).resolve()
    for start in (Path.cwd(), Path(__file__).resolve().parent):
        for p in (start, *start.parents):
            if (p / "Snakefile").is_file() and (p / "pyproject.toml").is_file():
                return p
    raise FileNotFoundError(
        "cannot find the repository root (a folder with Snakefile and pyproject.toml); set THESISLIB_ROOT"
    )


def existing_inputs(*rels) -> list[str]:
    """Those of the repository-relative paths ``rels`` that exist, as strings: the committed summaries a
    table or figure reads, listed as its inputs (so Snakemake remakes it when one changes) but never a
    reason to make them."""
    root = repo_root()
    return [str(r) for r in rels if (root / r).exists()]


def results_dir() -> Path:
    return repo_root() / "results"


def config_files() -> list[Path]:
    env = os.environ.get("THESISLIB_CONFIG")
    root = repo_root()
    if env:
        return [Path(p) if Path(p).is_absolute() else root / p for p in env.split()]
    return [root / "config" / "config.yaml"]


def load_config() -> dict:
    """The active workflow configuration (see module docstring)."""
    from .config import load_config as _load

    return _load([str(p) for p in config_files()])
