"""Committed summaries of the runs at other resolutions, and the convergence tables built on them.

A full thesis-resolution run (``config/paper.yaml``) takes hours and its fields are hundreds of
megabytes, so the repository commits only what the comparisons need:
``reproduced/<resolution>/<chapter>_comparison.csv``, the chapter's comparison table computed by
the same function as ``tables/<chapter>/<table>.csv`` (same columns), from the results of that
resolution.  Every summary begins with ``#`` comment lines recording what made it: the git
revision, the config files, the resolution, the grids, the wall time of every run it reads and
a hash of the numerics sources (:func:`numerics_hash`).  ``tests/test_reproduced.py`` fails when
the numerics sources change after a summary was made: rerun it then (the command is in the
summary's header and in :data:`REMAKE`).  The one exception: a change proven to give the same
results bit for bit (a refactor, a faster kernel) is declared in
``reproduced/numerics_equivalence.json`` (:data:`EQUIVALENCE_FILE`) with its evidence, and the
summaries made before it stay current (:func:`numerics_class`, :func:`is_stale`).

Resolutions (config files):

* ``default`` - ``config/config.yaml`` (the laptop grids; never summarised, always recomputed);
* ``grid2x`` - ``config/grid2x.yaml``: twice the default resolution in every direction;
* ``paper`` - ``config/paper.yaml``: the thesis's own grids.

The chapter comparison tables gain a thesis-grid column from ``reproduced/paper`` when the
workflow runs at another resolution (:func:`thesis_grid_column`), and the registered
``convergence`` tables put the value of every comparison row on the three grids side by side
with the observed order of convergence (:func:`observed_order`).
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from . import outputs
from .paths import repo_root

RESOLUTIONS = ("default", "grid2x", "paper")
SUMMARISED = ("grid2x", "paper")  # resolutions whose summaries are committed
CONFIG_FILE = {"default": "config/config.yaml", "grid2x": "config/grid2x.yaml", "paper": "config/paper.yaml"}
# the sources whose change can change a simulation result (the numerics and the models on them)
NUMERICS_SOURCES = ("src/thesislib/numerics", "src/thesislib/models", "src/thesislib/friction.py",
                    "src/thesislib/materials.py")
REMAKE = "snakemake {target} --cores all --configfile {config}"  # (the target first: --configfile takes several files)


@dataclass(frozen=True)
class Comparison:
    """How a chapter's comparison table is summarised and compared across grids: the registered
    table, the columns that identify a row, the columns of computed values, and the column (or
    config key) that names the grid of a row."""

    table: str
    keys: tuple
    values: tuple
    grid: str


COMPARISONS = {
    "ch03": Comparison("simulation_comparison", ("quantity", "run"), ("computed",), "grid"),
    "ch04": Comparison("rcrit_fingers", ("Q [cm3/s]",), ("r_crit [mm]", "t_crit [s]", "n fingers"), "nr"),
    "ch05": Comparison("pde_wave_comparison", ("run", "quantity"), ("PDE",), "note"),
}


def is_paper(config) -> bool:
    """The config is the thesis resolution (``resolution: paper``, config/paper.yaml); any other value,
    the small CI configuration's ``test`` included, or no config, is not (unlike :func:`resolution_of`,
    which refuses a resolution it does not know)."""
    return str((config or {}).get("resolution", "default")) == "paper"


def resolution_of(config) -> str:
    """The ``resolution`` key of a merged config (``default`` when absent)."""
    res = str((config or {}).get("resolution", "default"))
    if res not in RESOLUTIONS:
        raise ValueError(f"resolution must be one of {', '.join(RESOLUTIONS)}, got {res!r}")
    return res


def summary_path(resolution: str, chapter: str, *, relative: bool = False) -> Path:
    """``reproduced/<resolution>/<chapter>_comparison.csv`` (absolute unless ``relative``)."""
    if resolution not in SUMMARISED:
        raise ValueError(f"resolution must be one of {', '.join(SUMMARISED)} (summarised), got {resolution!r}")
    if chapter not in COMPARISONS:
        raise ValueError(f"chapter must be one of {', '.join(COMPARISONS)}, got {chapter!r}")
    rel = Path("reproduced") / resolution / f"{chapter}_comparison.csv"
    return rel if relative else repo_root() / rel


def numerics_hash(root: Path | None = None) -> str:
    """SHA-256 over the numerics sources (:data:`NUMERICS_SOURCES`: every ``*.py`` under them, by
    relative path and content, in sorted order)."""
    root = Path(root) if root is not None else repo_root()
    files = []
    for src in NUMERICS_SOURCES:
        p = root / src
        files.extend(sorted(p.rglob("*.py")) if p.is_dir() else [p])
    h = hashlib.sha256()
    for f in sorted(files, key=lambda q: q.relative_to(root).as_posix()):
        h.update(f.relative_to(root).as_posix().encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


# ------------------------------------------------------------------------------ file format
def write_summary(path, df: pd.DataFrame, meta: dict) -> None:
    """Write ``df`` as CSV after one ``# key: <json>`` line per entry of ``meta``; all or nothing."""
    header = "".join(f"# {k}: {json.dumps(v, sort_keys=True)}\n" for k, v in meta.items())
    with outputs.staged([path]) as (tmp,):
        Path(tmp).write_text(header + df.to_csv(index=False))


def read_summary(path, dtype=None) -> tuple[pd.DataFrame, dict]:
    """The table and the header record of a summary written by :func:`write_summary` (``dtype``: that
    of :func:`pandas.read_csv`, e.g. ``str`` to keep formatted values as written, empty cells "")."""
    meta = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            key, _, val = line[1:].strip().partition(": ")
            try:
                meta[key] = json.loads(val)
            except json.JSONDecodeError:  # a header line that is not one of ours: kept as text
                meta[key] = val
    # only the header lines are skipped (``comment="#"`` would also cut a value holding a #)
    if dtype is str:
        return pd.read_csv(path, skiprows=len(meta), dtype=str, keep_default_na=False), meta
    return pd.read_csv(path, skiprows=len(meta), dtype=dtype), meta


def load_summary(resolution: str, chapter: str):
    """``(table, record)`` of a committed summary, or None where it has not been made."""
    p = summary_path(resolution, chapter)
    return read_summary(p) if p.exists() else None


def committed_summaries(chapter: str) -> list[tuple[str, pd.DataFrame | None]]:
    """For each committed resolution (:data:`SUMMARISED`): a line saying which summary of the chapter
    it is and which commit made it (or that none is committed yet), and its table (None if absent);
    what a chapter notebook shows when it cannot build the convergence table."""
    out = []
    for res in SUMMARISED:
        got = load_summary(res, chapter)
        if got is None:
            out.append((f"no committed {res} summary of chapter {chapter[2:].lstrip('0')} yet", None))
        else:
            rel = summary_path(res, chapter, relative=True).as_posix()
            out.append((f"{res} ({rel}, made by {str(got[1].get('git_revision', ''))[:7]}):", got[0]))
    return out


EQUIVALENCE_FILE = "reproduced/numerics_equivalence.json"
EQUIVALENCE_KEYS = ("numerics_hash", "same_results_as", "revision_before", "change", "evidence")
_HEX64 = re.compile(r"[0-9a-f]{64}")


def numerics_equivalences(root: Path | None = None) -> list[dict]:
    """The declarations of :data:`EQUIVALENCE_FILE` (none when the file is absent): a JSON list of
    entries with the keys :data:`EQUIVALENCE_KEYS`, each saying that the numerics sources of hash
    ``numerics_hash`` give, bit for bit, the results of those of hash ``same_results_as`` (the sources
    of git revision ``revision_before``); ``change`` says what changed, ``evidence`` the commands that
    proved it and what they printed (``tests/reference/compare_revisions.py`` at the thesis's cell
    counts, the reference runs of ``tests/test_reference_runs.py``).  A malformed file: ValueError."""
    root = Path(root) if root is not None else repo_root()
    p = root / EQUIVALENCE_FILE
    if not p.exists():
        return []
    entries = json.loads(p.read_text())
    if not isinstance(entries, list):
        raise ValueError(f"{EQUIVALENCE_FILE} must hold a JSON list of entries, got {type(entries).__name__}")
    for k, e in enumerate(entries):
        missing = [key for key in EQUIVALENCE_KEYS if not (isinstance(e, dict) and str(e.get(key, "")).strip())]
        if missing:
            raise ValueError(f"{EQUIVALENCE_FILE} entry {k} lacks {', '.join(missing)}")
        for key in ("numerics_hash", "same_results_as"):
            if not _HEX64.fullmatch(str(e[key])):
                raise ValueError(f"{EQUIVALENCE_FILE} entry {k}: {key} must be a SHA-256 (64 hex digits), "
                                 f"got {e[key]!r}")
    return entries


def numerics_class(h: str, root: Path | None = None) -> set:
    """``h`` and every numerics hash declared (:func:`numerics_equivalences`, in either direction and
    through chains of declarations) to give the same results as ``h``."""
    links = {}
    for e in numerics_equivalences(root):
        links.setdefault(e["numerics_hash"], set()).add(e["same_results_as"])
        links.setdefault(e["same_results_as"], set()).add(e["numerics_hash"])
    seen, todo = {h}, [h]
    while todo:
        for nxt in links.get(todo.pop(), ()):
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def same_numerics(a, b, root: Path | None = None) -> bool:
    """The numerics of hash ``a`` and of hash ``b`` give the same results: equal, or declared so."""
    return a == b or (a is not None and b in numerics_class(a, root))


def is_stale(meta: dict, root: Path | None = None) -> bool:
    """True when the numerics sources changed since the summary was made (unless the change is
    declared, with its evidence, to give the same results: :func:`numerics_class`)."""
    return not same_numerics(meta.get("numerics_hash"), numerics_hash(root), root)


def summary_record(chapter: str, config: dict, configs, runs: dict, made_by: dict | None = None,
                   out=None) -> dict:
    """The header of a chapter summary: what made it (``runs``: run name -> result ``info``;
    ``made_by``: run name -> the git revision of the code that ran it, when known).  ``git_revision``
    is the revision of the tree that summarised the runs (a change of the summary ``out`` itself does not
    make it dirty)."""
    from .results import git_revision

    res = resolution_of(config)
    walls = {r: _wall_s(info) for r, info in runs.items()}
    return {
        "chapter": chapter,
        "resolution": res,
        "git_revision": git_revision(ignore=[out] if out else ()),
        **({"made_by": dict(made_by)} if made_by else {}),
        "numerics_hash": numerics_hash(),
        "configs": [_relative(c) for c in configs],
        "grids": {r: _grid(info) for r, info in runs.items()},
        "wall_s": walls,
        "wall_s_total": float(sum(w for w in walls.values() if w is not None)),
        "remake": REMAKE.format(config=CONFIG_FILE[res], target=summary_path(res, chapter, relative=True)),
    }


PARTIAL_REMAKE = "thesislib summarise {chapter} --partial --config config/config.yaml {config} --out {target}"
GRID_KEYS = ("nx", "ny", "nr", "ntheta")  # the grid parameters a result must share with the config to be summarised


def check_grid(run: str, info: dict, expected: dict) -> None:
    """Refuse a result made on another grid than the config's run (e.g. a default-resolution result
    under results/ when summarising the paper config): one line naming the run and both grids."""
    got = info.get("params", {})
    bad = {k: (got.get(k), expected[k]) for k in GRID_KEYS if k in expected and got.get(k) != expected[k]}
    if bad:
        diff = ", ".join(f"{k} = {a} (config: {b})" for k, (a, b) in bad.items())
        raise ValueError(f"result of run {run!r} was made on another grid than the config's: {diff}; "
                         f"run it with this config first")


def merge_runs(new: pd.DataFrame, meta: dict, old, order, members=None) -> tuple[pd.DataFrame, dict]:
    """A chapter summary that grows run by run (``thesislib summarise <chapter> --partial``).

    ``new``, ``meta``: the rows and header (:func:`summary_record`) of the runs summarised now;
    ``old``: the committed summary ``(table, header)`` or None; ``order``: the chapter's runs.  The
    result holds the new rows and, for every other run, the committed rows with their header
    entries (``made_by``, ``grids``, ``wall_s``; ``made_by`` falls back to the old summary's
    ``git_revision``), ordered by ``order``; ``missing`` lists the runs in neither.  A stale
    committed summary (other numerics) cannot lend its rows: ValueError.  ``members``: the names under
    which a row's run appears in the header (default: the run itself; e.g. a pair of runs whose
    rows carry the first name)."""
    members = members or (lambda r: (r,))
    now = list(meta.get("grids", {}))
    keep = pd.DataFrame(columns=new.columns)
    made_by, grids, walls = dict(meta.get("made_by") or {}), dict(meta["grids"]), dict(meta["wall_s"])
    if old is not None:
        old_df, old_meta = old
        kept = [r for r in dict.fromkeys(old_df["run"].astype(str)) if r not in now]
        if kept and not same_numerics(old_meta.get("numerics_hash"), meta["numerics_hash"]):
            raise ValueError(f"the committed summary is stale (made by other numerics): its rows of {kept} "
                             f"cannot be kept; summarise every run again")
        keep = old_df[old_df["run"].astype(str).isin(kept)]
        for n in (n for r in kept for n in members(r)):
            made_by[n] = (old_meta.get("made_by") or {}).get(n) or old_meta.get("git_revision", "")
            grids[n] = (old_meta.get("grids") or {}).get(n, "")
            walls[n] = (old_meta.get("wall_s") or {}).get(n)
    out = pd.concat([d for d in (new, keep) if len(d)], ignore_index=True) if len(keep) else new.copy()
    rank = {r: i for i, r in enumerate(order)}
    out = out.iloc[sorted(range(len(out)), key=lambda i: rank.get(str(out["run"].iloc[i]), len(rank)))]
    out = out.reset_index(drop=True)
    have = set(out["run"].astype(str))
    merged = dict(meta)
    names = [n for r in order for n in members(r)]
    merged.update({"made_by": {n: made_by[n] for n in names if n in made_by},
                   "grids": {n: grids[n] for n in names if n in grids},
                   "wall_s": {n: walls[n] for n in names if n in walls}})
    merged["wall_s_total"] = float(sum(w for w in merged["wall_s"].values() if w is not None))
    missing = [r for r in order if r not in have]
    if missing:
        merged["missing"] = missing
    return out, merged


def _relative(path) -> str:
    """A config path relative to the repository root where it lies inside it."""
    p = Path(path)
    try:
        return p.resolve().relative_to(repo_root().resolve()).as_posix()
    except ValueError:
        return str(path)


def _wall_s(info: dict):
    w = info.get("wall_s_total", info.get("wall_s_this_session"))
    return None if w is None else float(w)


def _grid(info: dict) -> str:
    p = info.get("params", {})
    if "ny" in p:
        return f"{p['nx']} x {p['ny']}"
    if "ntheta" in p:
        return f"{p['nr']} x {p['ntheta']}"
    for k in ("nx", "nr"):
        if k in p:
            return f"{k} = {p[k]}"
    return ""


# ------------------------------------------------------------------------------ the tables
MODEL_OF = {"ch03": "avalanche2d", "ch04": "cone", "ch05": "rollwaves1d"}
GRID_KEY = {"ch03": "nx", "ch04": "nr", "ch05": "nx"}  # cells along the flow (the refinement is uniform)


def resolution_config(resolution: str) -> dict:
    """The merged config of a resolution: config/config.yaml, then its own file."""
    from .config import load_config

    root = repo_root()
    files = [root / CONFIG_FILE["default"]]
    if resolution != "default":
        files.append(root / CONFIG_FILE[resolution])
    return load_config([str(f) for f in files])


def grid_cells(chapter: str, resolution: str, row) -> int | None:
    """Cells along the flow of the run of a comparison row at ``resolution`` (from the config
    files; chapter 4: the sweep's common ``nr``); None where the run is not defined."""
    from .simulate import run_params

    cfg = resolution_config(resolution)
    runs = ((cfg.get(chapter, {}) or {}).get("simulations", {}) or {}).get("runs", {}) or {}
    run = str(row["run"]) if "run" in getattr(row, "index", ()) else next(iter(sorted(runs)), None)
    if run not in runs:
        return None
    n = run_params(cfg, MODEL_OF[chapter], run).get(GRID_KEY[chapter])
    return None if n is None else int(n)


def _key_frame(df: pd.DataFrame, cmp: Comparison) -> pd.DataFrame:
    keyed = df.copy()
    for k in cmp.keys:
        keyed[k] = keyed[k].astype(str)
    return keyed.set_index(list(cmp.keys))


def thesis_grid_column(chapter: str, df: pd.DataFrame, config) -> pd.DataFrame:
    """``df`` (the chapter's comparison table) with the thesis-resolution value of every row beside
    its own: column ``<value> (thesis grid)`` from ``reproduced/paper`` (empty where the row or the
    summary is absent), unless the config is itself the thesis resolution."""
    if resolution_of(config) == "paper":
        return df
    cmp = COMPARISONS[chapter]
    got = load_summary("paper", chapter)
    out = df.copy()
    for v in cmp.values:
        col = f"{v} (thesis grid)"
        if got is None:
            out[col] = np.nan
            continue
        ref = _key_frame(got[0], cmp)[v]
        ref = ref[~ref.index.duplicated()]
        keys = pd.MultiIndex.from_frame(df[list(cmp.keys)].astype(str)) if len(cmp.keys) > 1 else \
            df[cmp.keys[0]].astype(str)
        out[col] = ref.reindex(keys).to_numpy()
    return out


def observed_order(f, n) -> float:
    """Observed order of convergence p from values ``f`` on three grids of ``n`` cells per
    direction (coarse to fine): the root of (f1 - f2)/(f2 - f3) = (n1^-p - n2^-p)/(n2^-p - n3^-p)
    (Richardson's model f(n) = f* + C n^-p; for the refinement ratio r = n2/n1 = n3/n2 it is
    log(|f1 - f2|/|f2 - f3|)/log r).  NaN where the differences change sign, one is zero or no
    root lies in 0.05 < p < 20."""
    from scipy.optimize import brentq

    f1, f2, f3 = (float(x) for x in f)
    n1, n2, n3 = (float(x) for x in n)
    if not all(math.isfinite(x) for x in (f1, f2, f3)) or not (0 < n1 < n2 < n3):
        return math.nan
    d12, d23 = f1 - f2, f2 - f3
    if d12 == 0.0 or d23 == 0.0 or (d12 > 0) != (d23 > 0):
        return math.nan
    ratio = d12 / d23

    def g(p):
        return (n1 ** -p - n2 ** -p) / (n2 ** -p - n3 ** -p) - ratio

    lo, hi = 0.05, 20.0
    if g(lo) * g(hi) > 0:
        return math.nan
    return float(brentq(g, lo, hi, xtol=1e-12))


_MEAN_PM = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(?:\+-|±)")


def comparable_value(x) -> float:
    """A comparison cell as a number: a plain number, or the mean of "mean +- spread (...)" (the
    random-forcing wave speeds of chapter 5); nan for anything else ("(input)", "~0.2", empty)."""
    if isinstance(x, str):
        m = _MEAN_PM.match(x)
        if m:
            return float(m.group(1))
    v = pd.to_numeric(pd.Series([x]), errors="coerce").iloc[0]
    return float(v)


def convergence_rows(chapter: str, live: pd.DataFrame, config, *, grid_cells) -> pd.DataFrame:
    """The value of every comparison row on the default, twice-default and thesis grids.

    ``live``: the chapter's comparison table of the workflow's own resolution; the other columns
    come from the committed summaries (empty where not made).  ``grid_cells(resolution, row)``
    gives the number of cells per direction of a row's grid (for the observed order).  Columns:
    the keys, ``<value> [<res>]`` per resolution, the relative change from each grid to the next
    finer one and the observed order where three values exist."""
    cmp = COMPARISONS[chapter]
    own = resolution_of(config)
    tables = {own: live}
    for res in SUMMARISED:
        if res != own:
            got = load_summary(res, chapter)
            if got is not None:
                tables[res] = got[0]
    base = live[list(cmp.keys)].copy()
    keys = [tuple(str(x) for x in row) for row in base.itertuples(index=False)]
    out = base.copy()
    for v in cmp.values:
        cols = {}
        for res in RESOLUTIONS:
            col = f"{v} [{res}]"
            if res in tables:
                ref = _key_frame(tables[res], cmp)[v]
                ref = ref[~ref.index.duplicated()]
                idx = keys if len(cmp.keys) > 1 else [k[0] for k in keys]
                vals = ref.reindex(pd.MultiIndex.from_tuples(idx) if len(cmp.keys) > 1 else idx).to_numpy()
                out[col] = np.array([comparable_value(x) for x in vals], dtype=float)
            else:
                out[col] = np.nan
            cols[res] = col
        for a, b in (("default", "grid2x"), ("grid2x", "paper")):
            out[f"{v}: rel. change {a} -> {b}"] = (out[cols[b]] - out[cols[a]]) / out[cols[a]].abs()
        orders = []
        for i, row in out.iterrows():
            f = [row[cols[r]] for r in RESOLUTIONS]
            n = [grid_cells(r, live.iloc[i]) for r in RESOLUTIONS]
            ok = all(x is not None for x in n) and all(np.isfinite(f))
            orders.append(observed_order(f, n) if ok else math.nan)
        out[f"{v}: observed order"] = orders
    return out


# ------------------------------------------------------------------------------ the cost of config/paper.yaml
def paper_summary_files(root: Path | None = None) -> list[Path]:
    """The committed summaries under reproduced/paper/, the chapter comparisons first (their entry of a
    run made for both a chapter and a study beyond the thesis is the one counted), then the others."""
    d = (root or repo_root()) / "reproduced" / "paper"
    first = [d / f"{c}_comparison.csv" for c in COMPARISONS]
    rest = sorted(p for p in d.glob("*.csv") if p not in first)
    return [p for p in first if p.exists()] + rest


def paper_runs(config=None, root: Path | None = None) -> pd.DataFrame:
    """The measured cost of the paper config, run by run: for every simulation of the paper config
    (:func:`thesislib.simulate.simulations`, by chapter) the grid, wall time (``wall_s``, summed over
    checkpoint restarts) and revision that made it, from the header of the first committed summary of
    :func:`paper_summary_files` that records it (column ``summary``).  ``status``: ``measured``; ``not
    made yet`` (a summary lists it under ``missing``); ``not summarised`` (no summary keeps it: runs
    that no comparison reads).  Wall times are as measured (threads and what ran beside them vary:
    docs/performance.md section 4)."""
    root = root or repo_root()
    heads = [(p, read_summary(p)[1]) for p in paper_summary_files(root)]
    # the model of a summary's runs: its header's ``model``, else that of its chapter's comparison
    heads = [(p, m, m.get("model") or MODEL_OF.get(m.get("chapter"))) for p, m in heads]
    missing = {(mod, n) for _, m, mod in heads for r in (m.get("missing") or []) for n in (r, f"{r}_local")}
    rows = []
    from .simulate import simulations

    cfg = resolution_config("paper") if config is None else config
    for chapter, model, run in sorted(simulations(cfg), key=lambda x: x[0]):  # stable: config order kept
        got = next(((p, m) for p, m, mod in heads if mod == model and run in (m.get("wall_s") or {})), None)
        row = {"chapter": chapter, "model": model, "run": run, "grid": "", "wall_s": math.nan, "made_by": "",
               "summary": "", "status": "not made yet" if (model, run) in missing else "not summarised"}
        if got is not None:
            p, m = got
            w = m["wall_s"][run]
            row.update(grid=str((m.get("grids") or {}).get(run, "")), wall_s=math.nan if w is None else float(w),
                       made_by=str((m.get("made_by") or {}).get(run) or m.get("git_revision", ""))[:7],
                       summary=p.relative_to(root).as_posix(), status="measured")
        rows.append(row)
    return pd.DataFrame(rows, columns=["chapter", "model", "run", "grid", "wall_s", "made_by", "summary", "status"])
