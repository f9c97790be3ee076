"""Root conftest: collect chapters/NN_*.py (jupytext py:percent) as nbval notebooks.

Each chapter notebook is read by jupytext and executed cell by cell by nbval
(``--nbval-lax`` in pyproject: every cell must run without error; cells
marked ``# NBVAL_CHECK_OUTPUT`` would be compared). No .ipynb is committed.
The notebooks run on the small configuration ``config/test.yaml``.
"""

from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parent
os.environ.setdefault("THESISLIB_ROOT", str(ROOT))
os.environ.setdefault("THESISLIB_CONFIG", "config/test.yaml")
os.environ.setdefault("MPLBACKEND", "Agg")


def _read_percent(path, as_version=4):
    import jupytext

    nb = jupytext.read(str(path))
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    return nb


def pytest_collect_file(file_path: Path, parent):
    if file_path.suffix != ".py" or file_path.parent.name != "chapters" or not file_path.name[:2].isdigit():
        return None
    import nbval.plugin as nbval_plugin

    class JupytextNotebook(nbval_plugin.IPyNbFile):
        """An nbval notebook read from a jupytext py:percent file."""

        def collect(self):
            real_read = nbval_plugin.nbformat.read
            nbval_plugin.nbformat.read = _read_percent
            try:
                return list(super().collect())
            finally:
                nbval_plugin.nbformat.read = real_read

    return JupytextNotebook.from_parent(parent, path=file_path)


def _is_chapter(path: Path) -> bool:
    return path.suffix == ".py" and path.parent.name == "chapters" and path.name[:2].isdigit()


def pytest_pycollect_makemodule(module_path: Path, parent):
    # a chapter named explicitly on the command line is a notebook, never a module to import
    if _is_chapter(module_path):
        import pytest

        class _NotAModule(pytest.File):
            def collect(self):
                return []

        return _NotAModule.from_parent(parent, path=module_path)
    return None
