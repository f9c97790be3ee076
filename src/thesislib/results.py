"""Result files of the simulations: self-describing NetCDF, where they are, how to read them.

Every simulation writes one file ``results/<chapter>/<model>/<run><SUFFIX>``
(``thesislib simulate``, the Snakemake ``simulate`` rule): NetCDF-4 (xarray, h5netcdf engine)
with named dimensions (``time``, ``x``, ``y`` or ``r``, ``probe``, ``probe_time``, ...), CF
``units`` and ``long_name`` on every variable and coordinate, and as global attributes the
run's parameter record (``params``, JSON), its run record (``info``, JSON: steps, binding
time-step limits, budgets), ``thesislib_version`` and ``git_revision``.  Anyone opens a run
with ``xarray.open_dataset(path)``.  Readers in this package go through this module only:

* :func:`result_path` - the path of a run's file (relative to the repository root
  when ``relative=True``: the Snakemake target);
* :func:`load` - a result file as a dict of NumPy arrays by the names the model's ``run()``
  returns, plus ``info`` (the parsed run record);
* :func:`open_dataset` - the file as an :class:`xarray.Dataset`;
* :func:`load_run` - :func:`load` by (chapter, model, run), raising
  :class:`MissingResultError` that names the Snakemake target when the file is absent;
* :func:`write` - what the models call to write a result (atomically: temporary file + rename).

Arrays whose last-but-some axis runs over quantities of different units (e.g. the probe
records (h, hu, hv)) are stored as one variable per quantity (``parts`` of :class:`Var`) and
stacked again by :func:`load`, bit for bit, dtypes kept.
"""

from __future__ import annotations

import json
import os
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

SUFFIX = ".nc"
_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"


class MissingResultError(FileNotFoundError):
    """A simulation result that has not been made; the message names the Snakemake target."""


@dataclass(frozen=True)
class Var:
    """How one result array is stored: its dimensions, CF units and long name; ``name`` the
    NetCDF name if not the result key (e.g. ``time`` for ``t``); ``parts`` ((name, units,
    long_name), ...) stores it as one variable per index of axis ``axis``."""

    dims: tuple
    units: str = ""
    long_name: str = ""
    name: str | None = None
    parts: tuple = ()
    axis: int = -1


def result_path(chapter: str, model: str, run: str, *, relative: bool = False) -> Path:
    """``results/<chapter>/<model>/<run><SUFFIX>`` (absolute unless ``relative``)."""
    rel = Path("results") / chapter / model / f"{run}{SUFFIX}"
    if relative:
        return rel
    from .paths import repo_root

    return repo_root() / rel


# what a simulation's result never reads, so that its change does not make the result's revision
# "-dirty": the committed summaries (written by ``thesislib summarise`` in the same clone while other
# runs go on there)
RESULT_REVISION_IGNORE = ("reproduced",)


def git_revision(ignore=()) -> str:
    """``git rev-parse HEAD`` of the source tree (``-dirty`` with uncommitted changes), else ``unknown``.

    ``ignore``: files or folders whose change does not count, given absolute or relative to the
    repository root (a committed summary being remade: Snakemake removes a job's output before the job
    runs; :data:`RESULT_REVISION_IGNORE` for a simulation's result)."""
    return revision_of(Path(__file__).resolve().parent, ignore)


def revision_of(here, ignore=()) -> str:
    """:func:`git_revision` of the git work tree holding the folder ``here``."""
    try:
        rev = subprocess.run(["git", "-C", str(here), "rev-parse", "HEAD"], capture_output=True, text=True,
                             timeout=10, check=True).stdout.strip()
        spec = []
        if ignore:
            top = Path(subprocess.run(["git", "-C", str(here), "rev-parse", "--show-toplevel"], capture_output=True,
                                      text=True, timeout=10, check=True).stdout.strip()).resolve()
            for p in ignore:
                q = Path(p) if Path(p).is_absolute() else top / p
                try:
                    spec.append(f":(top,exclude){q.resolve().relative_to(top).as_posix()}")
                except ValueError:  # outside the repository: its change cannot make the tree dirty
                    pass
        dirty = subprocess.run(["git", "-C", str(here), "status", "--porcelain", "--untracked-files=no"]
                               + (["--", ":/", *spec] if spec else []),
                               capture_output=True, text=True, timeout=10, check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return rev + ("-dirty" if dirty else "")


def to_dataset(arrays: dict, info: dict, schema: dict, *, model: str = ""):
    """The :class:`xarray.Dataset` of a result: every ndarray of ``arrays`` described by ``schema``."""
    import xarray as xr

    from . import __version__

    variables = {}
    for key, a in arrays.items():
        if not isinstance(a, np.ndarray):
            continue
        if key not in schema:
            raise KeyError(f"result array {key!r} has no entry in the model's result schema")
        v = schema[key]
        if len(v.dims) != a.ndim:
            raise ValueError(f"result array {key!r} has shape {a.shape}, its schema dims {v.dims}")
        if v.parts:
            axis = v.axis % a.ndim
            if a.shape[axis] != len(v.parts):
                raise ValueError(f"result array {key!r}: axis {axis} has {a.shape[axis]} entries, schema "
                                 f"{len(v.parts)} parts")
            dims = v.dims[:axis] + v.dims[axis + 1:]
            for k, (name, units, long_name) in enumerate(v.parts):
                variables[name] = xr.Variable(dims, np.take(a, k, axis=axis), {
                    "units": units, "long_name": long_name, "thesislib_key": key, "thesislib_axis": axis,
                    "thesislib_index": k})
        else:
            variables[v.name or key] = xr.Variable(v.dims, a, {"units": v.units, "long_name": v.long_name,
                                                                "thesislib_key": key})
    coords = {n: var for n, var in variables.items() if var.dims == (n,)}
    data = {n: var for n, var in variables.items() if n not in coords}
    attrs = {
        "Conventions": "CF-1.8",
        "title": f"thesislib {model} run {info.get('params', {}).get('name', '')}".strip(),
        "model": model,
        "format": str(info.get("format", "")),
        "params": json.dumps(info.get("params", {}), sort_keys=True),
        "info": json.dumps(info, sort_keys=True),
        "thesislib_version": __version__,
        "git_revision": git_revision(ignore=RESULT_REVISION_IGNORE),
    }
    return xr.Dataset(data_vars=data, coords=coords, attrs=attrs)


def tmp_path(path, suffix: str = ".tmp") -> Path:
    """The temporary file of an atomic write of ``path`` by this process: ``.<name>.<pid><suffix>``
    in the same folder (:func:`remove_stale_tmp` recognises it)."""
    path = Path(path)
    return path.with_name(f".{path.name}.{os.getpid()}{suffix}")


def remove_stale_tmp(path) -> list[Path]:
    """Delete the temporary files of atomic writes of ``path`` (:func:`tmp_path`) left by processes
    that no longer run (killed mid-write); returns the deleted paths."""
    path = Path(path)
    gone = []
    for f in path.parent.glob(f".{path.name}.*.tmp*"):
        pid = f.name[len(path.name) + 2:].split(".", 1)[0]
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            os.kill(int(pid), 0)
            continue  # that writer still runs
        except ProcessLookupError:
            pass
        except PermissionError:
            continue
        f.unlink(missing_ok=True)
        gone.append(f)
    return gone


def write(path, arrays: dict, info: dict, schema: dict, *, model: str = "") -> Path:
    """Write a result as NetCDF (h5netcdf), atomically: a temporary file in the same folder, then a rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ds = to_dataset(arrays, info, schema, model=model)
    enc = {}
    for n, var in ds.variables.items():
        e = {"_FillValue": None}
        if var.size > 0 and var.ndim > 0:
            e.update(compression="gzip", compression_opts=4)
        enc[n] = e
    remove_stale_tmp(path)
    tmp = tmp_path(path)
    try:
        ds.to_netcdf(tmp, engine="h5netcdf", encoding=enc)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def open_dataset(path):
    """A result file as an :class:`xarray.Dataset` (loaded into memory; the file is closed)."""
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


def read_info(path) -> dict:
    """The run record (``info``) of a result file, without reading its arrays."""
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return json.loads(ds.attrs["info"])


def read_revision(path) -> str:
    """The git revision of the code that wrote a result file (its ``git_revision`` attribute; "" if absent)."""
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return str(ds.attrs.get("git_revision", ""))


def _load_npz(path) -> dict:
    with np.load(path, allow_pickle=False) as z:
        d = {k: z[k] for k in z.files}
    d["info"] = json.loads(str(d.pop("params")))
    return d


def targets(chapter: str, model: str, runs) -> list[str]:
    """The Snakemake targets (paths relative to the repository root) of these runs' result files:
    what a figure's or table's ``inputs`` callable returns."""
    return [str(result_path(chapter, model, r, relative=True)) for r in runs]


def load(path) -> dict:
    """Read one result file: arrays by name and ``info`` (the parsed run record).

    NetCDF (this module's :func:`write`); a result ``.npz`` of earlier versions is read too."""
    with open(path, "rb") as fh:
        sig = fh.read(8)
    if sig != _HDF5_SIGNATURE:
        return _load_npz(path)
    import xarray as xr

    out, parts = {}, {}
    with xr.open_dataset(path, engine="h5netcdf", mask_and_scale=False, decode_times=False,
                         decode_timedelta=False, decode_coords=False) as ds:
        for name, var in ds.variables.items():
            key = var.attrs.get("thesislib_key", name)
            if "thesislib_index" in var.attrs:
                parts.setdefault(key, []).append((int(var.attrs["thesislib_index"]), int(var.attrs["thesislib_axis"]),
                                                  np.asarray(var.values)))
            else:
                out[key] = np.asarray(var.values)
        info = json.loads(ds.attrs.get("info", "{}"))
    for key, ps in parts.items():
        ps.sort(key=lambda p: p[0])
        out[key] = np.stack([p[2] for p in ps], axis=ps[0][1])
    out["info"] = info
    return out


def load_run(chapter: str, model: str, run: str) -> dict:
    """:func:`load` of a run by name; :class:`MissingResultError` names the target that makes it."""
    p = result_path(chapter, model, run)
    if not p.is_file():
        target = result_path(chapter, model, run, relative=True)
        raise MissingResultError(f"{p} is missing: make it with `snakemake {target} --cores all`")
    return load(p)
