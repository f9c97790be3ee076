"""Experimental (and quoted literature) values from ``data/``, with provenance.

Every file in ``data/`` is one dataset: a YAML metadata block written in lines
that start with ``"# "``, followed by an ordinary CSV table. The metadata says
where each value comes from (``source``: the original paper; ``quoted_in``: the
chapter, section and figure of the thesis that quotes it;
``quotes``: the verbatim passages) and gives, for every column, the unit *as
quoted in the thesis*, a description and the name of its uncertainty column
(or ``null``). The files keep the thesis's units; :func:`load` converts to SI.

>>> ds = load("ch3_red_sand_channels")            # doctest: +SKIP
>>> ds.column("mass_flux")                        # kg/s  # doctest: +SKIP
>>> ds.column("mass_flux", si=False)              # g/s, as in the file  # doctest: +SKIP
>>> ds.uncertainty("channel_width")               # m  # doctest: +SKIP

The data folder is ``$THESISLIB_DATA`` when that variable is set, otherwise
the repository's ``data/`` next to ``src/`` (which works for a source checkout
and an editable install).

Only numpy, pandas and pyyaml are used, so this module has no dependence on
the rest of :mod:`thesislib`.
"""

from __future__ import annotations

import copy
import io
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pandas as pd
import yaml

__all__ = [
    "Dataset",
    "DatasetError",
    "DatasetFormatError",
    "UnknownDatasetError",
    "REQUIRED_KEYS",
    "SI_UNITS",
    "data_dir",
    "list_datasets",
    "load",
    "to_si",
]

#: Metadata keys every data file must have.
REQUIRED_KEYS = ("title", "kind", "source", "quoted_in", "description", "columns")
#: Keys every entry of ``columns`` must have.
REQUIRED_COLUMN_KEYS = ("unit", "description", "uncertainty_column")
#: Allowed values of the ``kind`` key.
KINDS = ("experiment", "simulation", "setup")
#: Unit written for non-numeric (label) columns.
TEXT_UNIT = "text"

_DEG = math.pi / 180.0

#: unit as written in a data file -> (SI unit, conversion to SI).
SI_UNITS: dict[str, tuple[str, Callable[[np.ndarray], np.ndarray]]] = {
    "kg/s": ("kg/s", lambda v: v * 1.0),
    "g/s": ("kg/s", lambda v: v * 1e-3),
    "m": ("m", lambda v: v * 1.0),
    "cm": ("m", lambda v: v * 1e-2),
    "mm": ("m", lambda v: v * 1e-3),
    "um": ("m", lambda v: v * 1e-6),
    "µm": ("m", lambda v: v * 1e-6),
    "rad": ("rad", lambda v: v * 1.0),
    "deg": ("rad", lambda v: v * _DEG),
    "m3/s": ("m3/s", lambda v: v * 1.0),
    "cm3/s": ("m3/s", lambda v: v * 1e-6),
    "m3": ("m3", lambda v: v * 1.0),
    "cm3": ("m3", lambda v: v * 1e-6),
    "m/s": ("m/s", lambda v: v * 1.0),
    "s": ("s", lambda v: v * 1.0),
    "1/s": ("1/s", lambda v: v * 1.0),
    "frames/s": ("1/s", lambda v: v * 1.0),
    "1": ("1", lambda v: v * 1.0),
    "%": ("1", lambda v: v * 1e-2),
}

_ENV = "THESISLIB_DATA"
_SUFFIX = ".csv"


class DatasetError(Exception):
    """Base class of the errors raised by this module."""


class UnknownDatasetError(DatasetError, LookupError):
    """No data file of that name; the message lists the available datasets."""


class DatasetFormatError(DatasetError, ValueError):
    """A data file's metadata or table does not follow the format."""


def data_dir() -> Path:
    """The folder holding the data files: ``$THESISLIB_DATA`` or the repository's ``data/``."""
    env = os.environ.get(_ENV)
    if env:
        path = Path(env).expanduser()
        if not path.is_dir():
            raise DatasetError(f"{_ENV}={env!r} is not a directory")
        return path
    # src/thesislib/data.py -> repository root is two levels above the package
    path = Path(__file__).resolve().parent.parent.parent / "data"
    if not path.is_dir():
        raise DatasetError(
            f"data folder not found at {path}; set {_ENV} to the folder holding the data files"
        )
    return path


def list_datasets() -> list[str]:
    """Names (file stems) of all datasets in :func:`data_dir`, sorted."""
    return sorted(p.stem for p in data_dir().glob("*" + _SUFFIX) if p.is_file() and p.stem not in NOT_DATASETS)


#: CSV files of data/ that are not datasets of this format: ``thesis_numbers.csv`` is the catalogue of
#: every number the thesis states (its own format, read by :mod:`thesislib.analysis.summary`).
NOT_DATASETS = ("thesis_numbers",)


def to_si(values: Any, unit: str) -> tuple[np.ndarray, str]:
    """Convert ``values`` given in ``unit`` (as written in a data file) to SI.

    Returns ``(array, si_unit)``. Raises :class:`DatasetFormatError` for a unit
    that is not in :data:`SI_UNITS`.
    """
    try:
        si_unit, conv = SI_UNITS[unit]
    except KeyError:
        raise DatasetFormatError(
            f"unknown unit {unit!r}; known units: {', '.join(sorted(SI_UNITS))} (and {TEXT_UNIT!r} for labels)"
        ) from None
    return conv(np.asarray(values, dtype=float)), si_unit


@dataclass(frozen=True, eq=False)
class Dataset:
    """One data file: its metadata, the table as written, and the table in SI units.

    Attributes
    ----------
    name : file stem, e.g. ``"ch3_red_sand_channels"``
    meta : the YAML metadata (title, kind, source, quoted_in, description, columns, quotes)
    raw : the table exactly as in the file (thesis units)
    table : the same table with every numeric column converted to SI; uncertainty
        columns are converted with their value column's unit; text columns unchanged
    units_si : column -> SI unit (``"text"`` for label columns)
    """

    name: str
    meta: dict
    raw: pd.DataFrame
    table: pd.DataFrame
    units_si: dict

    @property
    def columns(self) -> list[str]:
        return list(self.raw.columns)

    @property
    def units(self) -> dict:
        """Column -> unit as written in the file (as quoted in the thesis)."""
        return {c: self.meta["columns"][c]["unit"] for c in self.raw.columns}

    def _check(self, name: str) -> None:
        if name not in self.raw.columns:
            raise KeyError(
                f"dataset {self.name!r} has no column {name!r}; columns: {', '.join(self.raw.columns)}"
            )

    def column(self, name: str, si: bool = True) -> np.ndarray:
        """Values of one column: in SI (default) or, with ``si=False``, in the file's units."""
        self._check(name)
        frame = self.table if si else self.raw
        return frame[name].to_numpy(copy=True)

    def unit(self, name: str, si: bool = True) -> str:
        """Unit of one column: SI (default) or as written in the file."""
        self._check(name)
        return self.units_si[name] if si else self.meta["columns"][name]["unit"]

    def uncertainty(self, name: str, si: bool = True) -> np.ndarray:
        """Uncertainty of a value column (NaN where none is stated or it has no uncertainty column)."""
        self._check(name)
        unc = self.meta["columns"][name].get("uncertainty_column")
        if unc is None:
            return np.full(len(self.raw), np.nan)
        return self.column(unc, si=si).astype(float)

    def __repr__(self) -> str:  # short: the frames are large to print
        return (f"Dataset(name={self.name!r}, kind={self.meta.get('kind')!r}, rows={len(self.raw)}, "
                f"columns={self.columns})")


def _split(text: str, path: Path) -> tuple[str, str]:
    """Split a file into its YAML metadata (``# `` prefix removed) and its CSV part."""
    meta_lines: list[str] = []
    lines = text.splitlines(keepends=True)
    i = 0
    while i < len(lines) and lines[i].startswith("#"):
        line = lines[i].rstrip("\r\n")
        if line == "#":
            meta_lines.append("")
        elif line.startswith("# "):
            meta_lines.append(line[2:])
        else:
            raise DatasetFormatError(f"{path.name}: metadata line {i + 1} must start with '# ': {line!r}")
        i += 1
    if not meta_lines:
        raise DatasetFormatError(f"{path.name}: no metadata block (lines starting with '# ') at the top")
    return "\n".join(meta_lines) + "\n", "".join(lines[i:])


def _parse_meta(meta_text: str, path: Path) -> dict:
    try:
        meta = yaml.safe_load(meta_text)
    except yaml.YAMLError as exc:
        raise DatasetFormatError(f"{path.name}: metadata is not valid YAML: {exc}") from None
    if not isinstance(meta, dict):
        raise DatasetFormatError(f"{path.name}: metadata must be a YAML mapping")
    missing = [k for k in REQUIRED_KEYS if k not in meta or meta[k] in (None, "", {}, [])]
    if missing:
        raise DatasetFormatError(f"{path.name}: metadata lacks required key(s): {', '.join(missing)}")
    if meta["kind"] not in KINDS:
        raise DatasetFormatError(f"{path.name}: kind must be one of {KINDS}, not {meta['kind']!r}")
    quoted_in = meta["quoted_in"]
    if not isinstance(quoted_in, dict) or not quoted_in.get("chapter") or not quoted_in.get("section"):
        raise DatasetFormatError(f"{path.name}: quoted_in must be a mapping with the thesis 'chapter' and 'section'")
    cols = meta["columns"]
    if not isinstance(cols, dict):
        raise DatasetFormatError(f"{path.name}: 'columns' must map column names to their description")
    for cname, spec in cols.items():
        if not isinstance(spec, dict):
            raise DatasetFormatError(
                f"{path.name}: column {cname!r}: expected a mapping with unit, description, uncertainty_column"
            )
        lacking = [k for k in REQUIRED_COLUMN_KEYS if k not in spec]
        if lacking:
            raise DatasetFormatError(f"{path.name}: column {cname!r} lacks {', '.join(lacking)}")
        unit = spec["unit"]
        if unit is None or str(unit).strip() == "":
            raise DatasetFormatError(f"{path.name}: column {cname!r} has no unit")
        unit = str(unit)
        spec["unit"] = unit
        if unit != TEXT_UNIT and unit not in SI_UNITS:
            raise DatasetFormatError(
                f"{path.name}: column {cname!r} has unknown unit {unit!r}; "
                f"known: {', '.join(sorted(SI_UNITS))}, {TEXT_UNIT}"
            )
        unc = spec["uncertainty_column"]
        if unc is not None:
            if unc not in cols:
                raise DatasetFormatError(f"{path.name}: column {cname!r}: uncertainty column {unc!r} is not described")
            if str(cols[unc].get("unit")) != unit:
                raise DatasetFormatError(
                    f"{path.name}: uncertainty column {unc!r} has unit {cols[unc].get('unit')!r}, "
                    f"but its value column {cname!r} has {unit!r}"
                )
            if unit == TEXT_UNIT:
                raise DatasetFormatError(f"{path.name}: text column {cname!r} cannot have an uncertainty column")
    return meta


def _parse_table(csv_text: str, meta: dict, path: Path) -> pd.DataFrame:
    if not csv_text.strip():
        raise DatasetFormatError(f"{path.name}: no CSV table after the metadata")
    cols = meta["columns"]
    dtypes = {c: str for c, s in cols.items() if s["unit"] == TEXT_UNIT}
    try:
        raw = pd.read_csv(
            io.StringIO(csv_text), dtype=dtypes, keep_default_na=False, na_values=["nan", "NaN", ""]
        )
    except (pd.errors.ParserError, ValueError) as exc:
        raise DatasetFormatError(f"{path.name}: cannot parse the CSV table: {exc}") from None
    header = list(raw.columns)
    undescribed = [c for c in header if c not in cols]
    absent = [c for c in cols if c not in header]
    if undescribed:
        raise DatasetFormatError(
            f"{path.name}: column(s) {', '.join(undescribed)} have no entry (unit) in the metadata"
        )
    if absent:
        raise DatasetFormatError(f"{path.name}: metadata describes column(s) {', '.join(absent)} absent from the table")
    for c in header:
        if cols[c]["unit"] == TEXT_UNIT:
            continue
        try:
            raw[c] = pd.to_numeric(raw[c], errors="raise").astype(float)
        except (ValueError, TypeError):
            raise DatasetFormatError(
                f"{path.name}: column {c!r} (unit {cols[c]['unit']!r}) holds non-numeric values"
            ) from None
    return raw


def _convert(raw: pd.DataFrame, meta: dict) -> tuple[pd.DataFrame, dict]:
    cols = meta["columns"]
    table = raw.copy()
    units_si: dict[str, str] = {}
    for c in raw.columns:
        unit = cols[c]["unit"]
        if unit == TEXT_UNIT:
            units_si[c] = TEXT_UNIT
            continue
        values, si_unit = to_si(raw[c].to_numpy(), unit)
        table[c] = values
        units_si[c] = si_unit
    return table, units_si


def _resolve(name: str) -> Path:
    stem = name[: -len(_SUFFIX)] if name.endswith(_SUFFIX) else name
    available = list_datasets()
    if stem not in available:
        raise UnknownDatasetError(
            f"unknown dataset {name!r} in {data_dir()}; available datasets: {', '.join(available) or '(none)'}"
        )
    return data_dir() / (stem + _SUFFIX)


def load(name: str) -> Dataset:
    """Load one dataset by name (file stem, with or without ``.csv``)."""
    path = _resolve(name)
    text = path.read_text(encoding="utf-8")
    meta_text, csv_text = _split(text, path)
    meta = _parse_meta(meta_text, path)
    raw = _parse_table(csv_text, meta, path)
    table, units_si = _convert(raw, meta)
    return Dataset(name=path.stem, meta=copy.deepcopy(meta), raw=raw, table=table, units_si=units_si)
