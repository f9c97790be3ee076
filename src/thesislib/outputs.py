"""Output files of the ``thesislib`` command: checked before computing, written all or none.

:func:`check_writable` refuses, before any work, an output path that cannot be written (its
directory is not writable, it is a directory, a parent is a file).  :func:`staged` hands the
writer temporary paths beside the outputs and renames them onto the outputs only when every
one was written: when one output fails, none of them is left behind.
"""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path


class OutputError(ValueError):
    """An output path that cannot be written: one line naming the path and why."""


def check_writable(paths, what: str = "output file") -> list[Path]:
    """The paths as :class:`~pathlib.Path`; OutputError naming the first one that cannot be written."""
    out = []
    for p in [paths] if isinstance(paths, (str, os.PathLike)) else paths:
        p = Path(p)
        if p.is_dir():
            raise OutputError(f"{what} {p} is a directory; give a file name")
        if p.exists() and not os.access(p, os.W_OK):
            raise OutputError(f"{what} {p} exists and is not writable")
        parent, missing = p.parent, []
        while not parent.exists():  # the nearest existing ancestor must be a writable directory
            missing.append(parent)
            parent = parent.parent
        if not parent.is_dir():
            raise OutputError(f"{what} {p}: {parent} is a file, not a directory")
        if not os.access(parent, os.W_OK | os.X_OK):
            raise OutputError(f"{what} {p}: directory {parent} is not writable")
        _probe(p, missing, what)
        out.append(p)
    return out


def _probe(p: Path, missing: list[Path], what: str) -> None:
    """Create the missing directories and a probe file beside ``p`` (removed at once): the
    permission bits alone do not tell (root, read-only or virtual file systems such as /proc).
    On failure the directories created here are removed again."""
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=p.parent, prefix=f".{p.name}.probe-")
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        for d in missing:  # deepest first
            try:
                d.rmdir()
            except OSError:
                pass
        raise OutputError(f"{what} {p} cannot be written: {exc.strerror or exc}") from None


def _temporary(p: Path) -> Path:
    """A hidden temporary beside ``p`` with the same suffix (writers choose the format from it)."""
    return p.with_name(f".{p.stem}.part-{os.getpid()}{p.suffix}")


@contextmanager
def staged(paths, what: str = "output file"):
    """Context manager yielding temporary paths for ``paths`` (checked by :func:`check_writable`,
    parent directories created); on success they are renamed onto ``paths``, on any error they
    are removed (and so is every output already renamed), and the error propagates."""
    finals = check_writable(paths, what)
    temps = []
    for p in finals:
        p.parent.mkdir(parents=True, exist_ok=True)
        temps.append(_temporary(p))
    done: list[Path] = []
    try:
        yield temps
        for t, p in zip(temps, finals):
            os.replace(t, p)
            done.append(p)
    except BaseException:
        for t in temps:
            t.unlink(missing_ok=True)
        for p in done:
            p.unlink(missing_ok=True)
        raise
