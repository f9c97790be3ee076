"""Root conftest: collect chapters/NN_*.py (jupytext py:percent) as nbval notebooks."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent
os.environ.setdefault("THESISLIB_ROOT", str(ROOT))
os.environ.setdefault("THESISLIB_CONFIG", "config/test.yaml")
os.environ.setdefault("MPLBACKEND", "Agg")


def pytest_collect_file(file_path: Path, parent):
    if file_path.suffix != ".py" or file_path.parent.name != "chapters" or not file_path.name[:2].isdigit():
        return None
    import jupytext
    from nbval.plugin import IPyNbFile

    nb = jupytext.read(file_path)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    out = ROOT / "build" / "nbval" / (file_path.stem + ".ipynb")
    out.parent.mkdir(parents=True, exist_ok=True)
    jupytext.write(nb, out, fmt="ipynb")
    return IPyNbFile.from_parent(parent, path=out)
