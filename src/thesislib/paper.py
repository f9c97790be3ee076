"""The manuscript: ``paper/main.typ`` (Typst) compiled to ``build/paper/reproduction.pdf``.

    thesislib paper [--out build/paper/reproduction.pdf] [--root .]

The paper is compiled with the repository root as the Typst root, so that its sources read the
generated figures and tables by absolute paths, ``image("/figures/ch03/<name>.png")`` and
``gencsv("/tables/ch03/<name>.csv")`` (paper/lib.typ).  :func:`inputs` finds those paths in ``paper/**/*.typ`` (the
Snakemake rule ``paper`` depends on them); before compiling, :func:`check_inputs` refuses a
missing one with one line naming it and the Snakemake target that makes it.  The embedded Typst
fonts are used and the system's are ignored, and the document carries no date, so that the same
sources give the same bytes on every machine.  The PDF is written all or none
(:mod:`thesislib.outputs`).
"""

from __future__ import annotations

import re
from pathlib import Path

from .outputs import staged
from .paths import repo_root

MAIN = Path("paper") / "main.typ"
DEFAULT_OUT = Path("build") / "paper" / "reproduction.pdf"

# a generated input read by a Typst source: a string literal holding an absolute path from the
# repository root into figures/ or tables/, e.g. image("/figures/ch03/x.png"), gencsv("/tables/ch03/y.csv")
_INPUT = re.compile(r'"/((?:figures|tables)/[^"\s]+\.(?:png|svg|pdf|jpg|csv))"')


class PaperError(ValueError):
    """A paper input that is missing, or a source that does not compile: one line."""


SOURCE_SUFFIXES = (".typ", ".csv")


def sources(root: str | Path | None = None) -> list[Path]:
    """The sources of the paper, ``paper/**/*.typ`` and the tracked tables it reads
    (``paper/**/*.csv``), relative to the repository root."""
    root = Path(root) if root is not None else repo_root()
    return sorted(p.relative_to(root) for p in (root / "paper").rglob("*") if p.suffix in SOURCE_SUFFIXES)


def inputs(root: str | Path | None = None) -> list[str]:
    """Every generated figure and table that the paper's sources read, as paths relative to the
    repository root (``figures/<chapter>/<name>.png``, ``tables/<chapter>/<name>.csv``), sorted."""
    root = Path(root) if root is not None else repo_root()
    found = set()
    for src in (s for s in sources(root) if s.suffix == ".typ"):
        text = (root / src).read_text(encoding="utf-8")
        text = re.sub(r"(?m)^\s*//.*$", "", text)  # whole-line comments do not read files
        found.update(_INPUT.findall(text))
    return sorted(found)


def target_of(path: str) -> str:
    """The registered figure or table ``chapter/name`` that makes ``path``, or '' if none does."""
    from . import figures, tables

    parts = Path(path).parts
    if len(parts) != 3:
        return ""
    kind, chapter, name = parts[0], parts[1], Path(parts[2]).stem
    registry = figures.registry() if kind == "figures" else tables.registry()
    return f"{chapter}/{name}" if (chapter, name) in registry else ""


def check_inputs(root: str | Path | None = None) -> list[str]:
    """The paper's inputs (:func:`inputs`); PaperError naming the first missing one and the
    Snakemake command that makes it (or saying that no registered figure or table does)."""
    root = Path(root) if root is not None else repo_root()
    if not (root / MAIN).is_file():
        raise PaperError(f"{root / MAIN} is missing: the paper's main file")
    needed = inputs(root)
    for rel in needed:
        if not (root / rel).is_file():
            if target_of(rel):
                raise PaperError(f"the paper needs {rel}, which is missing: make it with "
                                 f"`snakemake {rel} --cores all`")
            raise PaperError(f"the paper needs {rel}, which is missing, and no registered figure or table makes it "
                             "(thesislib.figures / thesislib.tables; `thesislib list` lists them)")
    return needed


def compile_pdf(root: str | Path | None = None, sys_inputs: dict[str, str] | None = None) -> bytes:
    """The paper as PDF bytes, compiled from ``paper/main.typ`` with ``root`` as the Typst root."""
    import typst

    root = Path(root).resolve() if root is not None else repo_root()
    check_inputs(root)
    try:
        return typst.compile(str(root / MAIN), root=str(root), ignore_system_fonts=True,
                             sys_inputs=dict(sys_inputs or {}))
    except typst.TypstError as exc:
        raise PaperError(f"paper/main.typ does not compile: {_where(exc)}") from None


def _where(exc) -> str:
    """The Typst error as one line: its message and the source line it points at."""
    msg = " ".join(str(getattr(exc, "message", "") or exc).split())
    loc = re.search(r"┌─ (\S+:\d+:\d+)", str(getattr(exc, "diagnostic", "") or ""))
    return f"{msg} (at {loc.group(1)})" if loc else msg


def build(out: str | Path, root: str | Path | None = None, sys_inputs: dict[str, str] | None = None) -> Path:
    """Compile the paper and write it to ``out`` (all or none); the path written."""
    with staged([out], "paper") as (tmp,):
        pdf = compile_pdf(root, sys_inputs)
        tmp.write_bytes(pdf)
    return Path(out)


def _cmd_paper(args) -> int:
    print(build(args.out, args.root))
    return 0


def add_subparser(subparsers) -> None:
    s = subparsers.add_parser("paper", help="compile the manuscript paper/main.typ to PDF")
    s.add_argument("--out", default=str(DEFAULT_OUT), help=f"PDF to write (default {DEFAULT_OUT})")
    s.add_argument("--root", default=None, help="repository root, the Typst root (default: found from here)")
    s.set_defaults(handler=_cmd_paper)
