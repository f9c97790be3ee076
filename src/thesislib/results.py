"""Result files of the simulations: where they are, how to read them, one policy when missing.

Every simulation writes one file ``results/<chapter>/<model>/<run><SUFFIX>``
(``thesislib simulate``, the Snakemake ``simulate`` rule).  Readers go through
this module only:

* :func:`result_path` - the path of a run's file (relative to the repository root
  when ``relative=True``: the Snakemake target);
* :func:`load` - a result file as a dict of NumPy arrays by name, plus ``info``
  (the run's parameter record);
* :func:`load_run` - the same by (chapter, model, run), raising
  :class:`MissingResultError` that names the Snakemake target when the file is absent.
"""

from __future__ import annotations

from pathlib import Path

SUFFIX = ".npz"


class MissingResultError(FileNotFoundError):
    """A simulation result that has not been made; the message names the Snakemake target."""


def result_path(chapter: str, model: str, run: str, *, relative: bool = False) -> Path:
    """``results/<chapter>/<model>/<run><SUFFIX>`` (absolute unless ``relative``)."""
    rel = Path("results") / chapter / model / f"{run}{SUFFIX}"
    if relative:
        return rel
    from .paths import repo_root

    return repo_root() / rel


def load(path) -> dict:
    """Read one result file: arrays by name and ``info`` (the parsed parameter record)."""
    from .models.runio import load_result

    return load_result(path)


def load_run(chapter: str, model: str, run: str) -> dict:
    """:func:`load` of a run by name; :class:`MissingResultError` names the target that makes it."""
    p = result_path(chapter, model, run)
    if not p.is_file():
        target = result_path(chapter, model, run, relative=True)
        raise MissingResultError(f"{p} is missing: make it with `snakemake {target} --cores all`")
    return load(p)
