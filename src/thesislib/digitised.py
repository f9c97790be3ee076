"""Points digitised by a user from the thesis's published figures (``data/digitised/<figure>.csv``).

The thesis quotes few of the experimental points its figures show (data/README.md, "What the
thesis does not quote"), and no digitised values of them are published; the repository does not
make any up.  A user who digitises a published figure (e.g. with WebPlotDigitizer) puts the export
at ``data/digitised/<figure>.csv``, where ``<figure>`` is the registered figure's name (e.g.
``fig3_10_sand_thickness_width``); the figure then overlays the points and the chapter's
comparison table gains a row per point (:mod:`thesislib.analysis.digitised` says which figures
take which datasets).

The file is WebPlotDigitizer's CSV export, after a provenance header of ``# key: value`` lines::

    # source_figure: thesis fig. 3.10(a) (Rocha 2019, J. Fluid Mech. 876, fig. 10a)
    # paper: Takagi, McElwaine & Huppert 2011, Phys. Rev. E 83, 031306
    # tool: WebPlotDigitizer 4.6 (automeris.io), manual mode
    # datasets: H (x: g/s, y: mm); W (x: g/s, y: cm)
    H,,W,
    X,Y,X,Y
    20.1,8.2,20.3,3.1
    ...

i.e. the "Export all data" format (a row of dataset names, each followed by an empty cell, a row
of axis names, then the values, a dataset's column left empty below its last point), or the
single-dataset "Download .CSV" format (bare ``x,y`` rows, no header), whose dataset is then the
one named under ``datasets:``.  Required keys: ``source_figure``, ``paper``, ``tool`` and
``datasets`` (each dataset with the units of its x and y values as read off the published axes).
The loader refuses, with one line naming the file and the key, a file that breaks these rules.
"""

from __future__ import annotations

import csv
import io
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

REQUIRED = ("source_figure", "paper", "tool", "datasets")
_DATASET = re.compile(r"^\s*([^()]+?)\s*\(\s*x:\s*([^,]+?)\s*,\s*y:\s*([^)]+?)\s*\)\s*$")


@dataclass(frozen=True)
class Dataset:
    name: str
    x: np.ndarray
    y: np.ndarray
    x_unit: str
    y_unit: str


@dataclass(frozen=True)
class Digitised:
    figure: str
    path: Path
    source_figure: str
    paper: str
    tool: str
    datasets: dict[str, Dataset] = field(default_factory=dict)

    def source(self) -> str:
        """One line for a legend or a table: the figure, the paper, the tool."""
        return f"digitised from {self.source_figure} ({self.paper}; {self.tool})"


def digitised_dir() -> Path:
    """``<data folder>/digitised`` (the data folder of :func:`thesislib.data.data_dir`)."""
    from .data import data_dir

    return data_dir() / "digitised"


def path(figure: str) -> Path:
    return digitised_dir() / f"{figure}.csv"


def present(figure: str) -> list[str]:
    """``[path]`` when the file of ``figure`` exists, else ``[]`` (a Snakemake input list)."""
    p = path(figure)
    return [str(p)] if p.is_file() else []


def _number(cell: str, where: str) -> float:
    try:
        v = float(cell)
    except ValueError:
        raise ValueError(f"{where}: {cell!r} is not a number") from None
    if not math.isfinite(v):
        raise ValueError(f"{where}: {cell!r} is not a finite number")
    return v


def parse(p, figure: str | None = None) -> Digitised:
    """Read a digitised file (format in the module docstring); ValueError naming the file and key."""
    p = Path(p)
    figure = figure or p.stem
    header, body = {}, []
    for line in p.read_text(encoding="utf-8-sig").splitlines():
        if line.startswith("#") and not body:
            k, sep, v = line[1:].strip().partition(":")
            if sep:
                header[k.strip()] = v.strip()
        elif line.strip():
            body.append(line)
    for k in REQUIRED:
        if not header.get(k):
            raise ValueError(f"{p}: the provenance header lacks '# {k}: ...' (required: {', '.join(REQUIRED)})")
    units = {}
    for part in header["datasets"].split(";"):
        m = _DATASET.match(part)
        if not m:
            raise ValueError(f"{p}: datasets: {part.strip()!r} must read '<name> (x: <unit>, y: <unit>)'")
        units[m.group(1)] = (m.group(2), m.group(3))
    rows = list(csv.reader(io.StringIO("\n".join(body))))
    if not rows:
        raise ValueError(f"{p}: no digitised points after the header")
    columns: list[tuple[str, int]] = []  # (dataset, 0 for x / 1 for y) per CSV column
    first_is_number = bool(re.match(r"^\s*[-+]?(\d|\.\d)", rows[0][0]))  # WebPlotDigitizer's names are text
    if first_is_number:  # the single-dataset export: bare x,y rows
        if len(units) != 1:
            raise ValueError(f"{p}: a file without WebPlotDigitizer's dataset header holds one dataset; "
                             f"datasets: names {len(units)}")
        name = next(iter(units))
        columns = [(name, 0), (name, 1)]
        data_rows = rows
    else:
        if len(rows) < 2:
            raise ValueError(f"{p}: the dataset-name row must be followed by the axis row (X,Y,...)")
        names, current = rows[0], None
        for i, cell in enumerate(names):
            if cell.strip():
                current = cell.strip()
                columns.append((current, 0))
            elif current is not None and columns and columns[-1] == (current, 0):
                columns.append((current, 1))
            else:
                raise ValueError(f"{p}: column {i + 1} of the dataset-name row belongs to no dataset")
        data_rows = rows[2:]
        unknown = sorted({c[0] for c in columns} - set(units))
        if unknown:
            raise ValueError(f"{p}: datasets {unknown} are not described under datasets: "
                             f"(described: {sorted(units)})")
    values: dict[str, list[list[float]]] = {}
    for r, row in enumerate(data_rows, start=len(rows) - len(data_rows) + 1):
        pts: dict[str, list] = {}
        for (name, axis), cell in zip(columns, row):
            if cell.strip():
                pts.setdefault(name, [None, None])[axis] = _number(cell, f"{p}: row {r}")
        for name, (x, y) in pts.items():
            if x is None or y is None:
                raise ValueError(f"{p}: row {r}: dataset {name!r} has an x without a y or a y without an x")
            values.setdefault(name, []).append([x, y])
    datasets = {}
    for name in dict.fromkeys(c[0] for c in columns):
        xy = np.array(values.get(name, []), dtype=float).reshape(-1, 2)
        if len(xy) == 0:
            raise ValueError(f"{p}: dataset {name!r} has no points")
        datasets[name] = Dataset(name, xy[:, 0], xy[:, 1], *units[name])
    return Digitised(figure, p, header["source_figure"], header["paper"], header["tool"], datasets)


def load(figure: str) -> Digitised | None:
    """The digitised points of ``figure`` (:func:`parse`), or None when there is no file."""
    p = path(figure)
    return parse(p, figure) if p.is_file() else None
