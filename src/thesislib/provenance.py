"""Provenance of the generated files: which code, which configuration and which rule made them.

Every figure and table the workflow writes carries a small record (:class:`Record`):

* ``target``: what the file is (``ch02/fig2a_mu_of_I``);
* ``rule``: the Snakemake rule that made it (``figure``, ``table``), or ``command line``;
* ``git``: the git revision of the repository, with ``-dirty`` appended when the work tree differs
  from it (modified, staged or untracked files that git does not ignore), or ``unknown`` outside a
  git checkout;
* ``configs``: the workflow config files, merged in the order given, each with the first 12 hex
  digits of the SHA-256 of its contents (``config/config.yaml@1a2b3c4d5e6f``);
* ``thesislib``: the package version.

Where it is written (:func:`figure_metadata`, :func:`comment_lines`): the PNG text chunks
(``thesislib:<key>``), the PDF information dictionary (``Keywords``, one ``key=value; ...``
line, and ``Creator``), the SVG ``Description``, and the first lines of a table, ``# key: value``
in CSV and ``% key: value`` in LaTeX.  The record holds no time stamp: the same code, configs and
rule give the same bytes.  :func:`read` reads a record back from any of these files.

Readers of ``tables/*.csv`` skip the leading ``#`` lines: :func:`thesislib.tables.read_csv`
(pandas' ``comment="#"`` would also cut a value that contains ``#``).
"""

from __future__ import annotations

import functools
import hashlib
import re
import subprocess
from dataclasses import dataclass
from pathlib import Path

KEYS = ("target", "rule", "git", "configs", "thesislib")
PNG_PREFIX = "thesislib:"


@dataclass(frozen=True)
class Record:
    target: str
    rule: str
    git: str
    configs: str
    thesislib: str

    def items(self) -> list[tuple[str, str]]:
        return [(k, getattr(self, k)) for k in KEYS]

    def line(self) -> str:
        """The record on one line: ``target=...; rule=...; git=...; configs=...; thesislib=...``."""
        return "; ".join(f"{k}={v}" for k, v in self.items())


@functools.lru_cache(maxsize=None)
def git_revision(root: str) -> str:
    """``<sha>`` or ``<sha>-dirty`` of the checkout at ``root``; ``unknown`` without git or a checkout."""
    try:
        sha = subprocess.run(["git", "-C", root, "rev-parse", "HEAD"], capture_output=True, text=True,
                             timeout=30, check=True).stdout.strip()
        status = subprocess.run(["git", "-C", root, "status", "--porcelain"], capture_output=True, text=True,
                                timeout=60, check=True).stdout
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return f"{sha}-dirty" if status.strip() else sha


def _config_entry(path, root: Path) -> str:
    p = Path(path)
    full = p if p.is_absolute() else Path.cwd() / p
    try:
        shown = full.resolve().relative_to(root.resolve()).as_posix()
    except ValueError:
        shown = p.as_posix()
    try:
        digest = hashlib.sha256(full.read_bytes()).hexdigest()[:12]
    except OSError:
        digest = "missing"
    return f"{shown}@{digest}"


def record(target: str, rule: str | None = None, configs=(), root=None) -> Record:
    """The provenance record of ``target`` made by ``rule`` from the config files ``configs``
    (in merge order); ``root`` is the repository (default :func:`thesislib.paths.repo_root`)."""
    from . import __version__
    from .paths import repo_root

    root = Path(root) if root is not None else repo_root()
    cfgs = ",".join(_config_entry(c, root) for c in configs) or "none"
    return Record(target=target, rule=rule or "command line", git=git_revision(str(root)), configs=cfgs,
                  thesislib=__version__)


# ------------------------------------------------------------------ writers
def figure_metadata(suffix: str, rec: Record | None) -> dict | None:
    """The ``metadata`` argument of ``Figure.savefig`` for a file of this suffix: matplotlib's
    time stamps and version strings removed (deterministic bytes), the record added."""
    suffix = suffix.lower()
    if suffix == ".pdf":
        md = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None}
        if rec is not None:
            md.update(Creator=f"thesislib {rec.thesislib}, rule {rec.rule}", Title=rec.target, Keywords=rec.line())
        return md
    if suffix == ".png":
        md = {"Software": None}
        if rec is not None:
            md.update({PNG_PREFIX + k: v for k, v in rec.items()})
        return md
    if suffix == ".svg":
        md = {"Date": None, "Creator": None}
        if rec is not None:
            md.update(Title=rec.target, Description=rec.line())
        return md
    return None


def comment_lines(rec: Record | None, marker: str) -> str:
    """The record as comment lines ``<marker> key: value`` (with the trailing newline), or ``""``."""
    if rec is None:
        return ""
    return "".join(f"{marker} {k}: {v}\n" for k, v in [("provenance", "thesislib")] + rec.items())


# ------------------------------------------------------------------ reader
def _from_line(text: str) -> dict[str, str]:
    out = {}
    for part in text.split("; "):
        k, sep, v = part.partition("=")
        if sep and k in KEYS:
            out[k] = v
    return out


def _pdf_string(raw: bytes) -> str:
    """A PDF literal string's contents (the escapes matplotlib writes undone)."""
    return re.sub(rb"\\([()\\])", rb"\1", raw).decode("latin-1")


def read(path) -> dict[str, str]:
    """The provenance record of a PNG, GIF, PDF, SVG, CSV or LaTeX file as a dict (empty when it has none)."""
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix == ".gif":
        from PIL import Image

        with Image.open(p) as im:
            raw = im.info.get("comment", b"")
        return _from_line(raw.decode("utf-8") if isinstance(raw, bytes) else str(raw))
    if suffix == ".png":
        from PIL import Image

        with Image.open(p) as im:
            text = dict(getattr(im, "text", {}) or {})
        return {k[len(PNG_PREFIX):]: v for k, v in text.items() if k.startswith(PNG_PREFIX)}
    if suffix == ".pdf":
        m = re.search(rb"/Keywords \(((?:\\.|[^\\)])*)\)", p.read_bytes())
        return _from_line(_pdf_string(m.group(1))) if m else {}
    if suffix == ".svg":
        import html

        m = re.search(r"<dc:description>(.*?)</dc:description>", p.read_text(encoding="utf-8"), re.S)
        return _from_line(html.unescape(m.group(1))) if m else {}
    if suffix in (".csv", ".tex"):
        marker = "#" if suffix == ".csv" else "%"
        out = {}
        with p.open(encoding="utf-8") as fh:
            for line in fh:
                if not line.startswith(marker):
                    break
                k, _, v = line[len(marker):].strip().partition(": ")
                if k in KEYS:
                    out[k] = v
        return out
    raise ValueError(f"no provenance reader for {p.suffix!r} files ({p}); valid: .png, .gif, .pdf, .svg, .csv, .tex")
