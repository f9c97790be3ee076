"""The workflow configuration: YAML files merged in order (later files override, recursively).

``thesislib.paths`` (the active configuration), ``thesislib.simulate`` and
``thesislib.cli`` read configurations through :func:`load_config`.

Numbers are read as YAML 1.2 reads them: ``1e-4`` is the float 1e-4 (PyYAML's YAML 1.1
rules would read it as the string ``"1e-4"``).  Every error in a config file (a missing
file, malformed YAML, a file or a section of the wrong shape) is a :class:`ConfigError`,
one line naming the file and what is wrong.
"""

from __future__ import annotations

import math
import re

import yaml


class ConfigError(ValueError):
    """A config file that cannot be used: one line naming the file, the key and what is wrong."""


class Loader(yaml.SafeLoader):
    """PyYAML's SafeLoader with the YAML 1.2 floats: ``1e-4``, ``2E5``, ``-3e+2`` are floats."""


# YAML 1.2 core schema floats (an exponent without a dot is allowed); YAML 1.1 needs the dot
Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |[-+]?\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def loads(text: str, source: str = "<string>"):
    """Parse YAML text with :class:`Loader`; malformed YAML is a :class:`ConfigError` naming ``source``."""
    try:
        return yaml.load(text, Loader=Loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"config file {source}: malformed YAML{where}: {problem}") from None


def merge(a: dict, b: dict) -> dict:
    """``a`` updated by ``b``; nested dicts are merged key by key, every other value is replaced."""
    out = dict(a)
    for k, v in b.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def check_shape(cfg, source: str = "the config") -> dict:
    """Refuse a config of the wrong shape: the file must be a mapping, ``figures:`` a mapping of
    chapters to mappings of options, every chapter section (``chNN:``) a mapping and its
    ``simulations:`` a mapping whose ``runs:`` maps run names to mappings of parameters."""
    if cfg is None:
        return {}
    if not isinstance(cfg, dict):
        raise ConfigError(f"{source} must be a mapping of sections (figures:, ch03:, ...), "
                          f"got a {type(cfg).__name__}")
    figs = cfg.get("figures")
    if figs is not None:
        if not isinstance(figs, dict):
            raise ConfigError(f"{source}: figures: must be a mapping of chapters (ch02:, ...), "
                              f"got a {type(figs).__name__}")
        for ch, opts in figs.items():
            if opts is not None and not isinstance(opts, dict):
                raise ConfigError(f"{source}: figures: {ch}: must be a mapping of options, got a {type(opts).__name__}")
    for key, sec in cfg.items():
        if not (isinstance(key, str) and re.fullmatch(r"ch\d\d", key)) or sec is None:
            continue
        if not isinstance(sec, dict):
            raise ConfigError(f"{source}: {key}: must be a mapping (simulations: ...), got a {type(sec).__name__}")
        sims = sec.get("simulations")
        if sims is None:
            continue
        if not isinstance(sims, dict):
            raise ConfigError(f"{source}: {key}: simulations: must be a mapping with defaults: and runs:, "
                              f"got a {type(sims).__name__}")
        defaults = sims.get("defaults")
        if defaults is not None and not isinstance(defaults, dict):
            raise ConfigError(f"{source}: {key}: simulations: defaults: must be a mapping of parameters, "
                              f"got a {type(defaults).__name__}")
        runs = sims.get("runs")
        if runs is None:
            continue
        if not isinstance(runs, dict):
            raise ConfigError(f"{source}: {key}: simulations: runs: must be a mapping of run names, "
                              f"got a {type(runs).__name__}")
        for run, d in runs.items():
            if d is not None and not isinstance(d, dict):
                raise ConfigError(f"{source}: {key}: simulations: runs: {run}: must be a mapping of parameters, "
                                  f"got a {type(d).__name__}")
    return cfg


NOTEBOOK_TIMEOUT_DEFAULT_S = 1800.0


def notebook_timeout(cfg) -> float:
    """Seconds one cell of a chapter notebook may take when the workflow renders it
    (``thesislib render-notebook --timeout``): the config key ``notebook_cell_timeout_s``
    (default :data:`NOTEBOOK_TIMEOUT_DEFAULT_S`); a value that is not a number > 0: ConfigError."""
    v = (cfg or {}).get("notebook_cell_timeout_s", NOTEBOOK_TIMEOUT_DEFAULT_S)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not (v > 0 and math.isfinite(v)):
        raise ConfigError(f"notebook_cell_timeout_s must be a number of seconds > 0, got {v!r}")
    return float(v)


def load_config(paths: list[str] | None) -> dict:
    """Merge YAML config files in order (later files override, recursively).

    Raises :class:`ConfigError` for a missing or unreadable file, malformed YAML or a file of
    the wrong shape (:func:`check_shape`)."""
    cfg: dict = {}
    for p in paths or []:
        try:
            with open(p) as fh:
                text = fh.read()
        except FileNotFoundError:
            raise ConfigError(f"config file {p} does not exist") from None
        except IsADirectoryError:
            raise ConfigError(f"config file {p} is a directory, not a YAML file") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise ConfigError(f"config file {p} cannot be read: {exc}") from None
        cfg = merge(cfg, check_shape(loads(text, str(p)), f"config file {p}"))
    return cfg


# ------------------------------------------------------------------ the face-rule scheme study
SCHEME_STUDY_KEYS = ("schemes", "base", "grid_sizes", "grids", "line_dx_mm")


def scheme_study_runs(cfg: dict, chapter: str = "ch03") -> dict:
    """Run name -> entry of the runs of ``<chapter>: scheme_study:`` (:func:`scheme_study_jobs`)."""
    return {name: job[3] for name, job in scheme_study_jobs(cfg, chapter).items()}


def scheme_study_jobs(cfg: dict, chapter: str = "ch03") -> dict:
    """The runs of ``<chapter>: scheme_study:`` (config/config.yaml): run name
    ``ss_<base>_<scheme>_<grid>`` -> (base, scheme, grid, entry), the entry being the base run's entry under
    ``<chapter>: simulations: runs:`` updated by ``base: <base>:`` (overrides), the scheme's switches
    (``schemes: <scheme>:``, e.g. ``{held_face: false, slow_face: false}``) and ``nx``, ``ny`` of
    ``grid_sizes: <grid>:``, for every base and scheme listed under ``grids: <grid>: <base>:``.
    An empty dict when the block is absent; :class:`ConfigError` (one line) for a reference to an
    undefined scheme, base run or grid."""
    sec = (cfg or {}).get(chapter) or {}
    st = sec.get("scheme_study")
    if not st:
        return {}
    where = f"{chapter}: scheme_study:"
    if not isinstance(st, dict) or set(st) - set(SCHEME_STUDY_KEYS):
        raise ConfigError(f"{where} must be a mapping with keys {list(SCHEME_STUDY_KEYS)}, got {st!r}")
    schemes = st.get("schemes") or {}
    base = st.get("base") or {}
    sizes = st.get("grid_sizes") or {}
    runs = ((sec.get("simulations") or {}).get("runs") or {})
    out = {}
    for grid, jobs in (st.get("grids") or {}).items():
        if grid not in sizes:
            raise ConfigError(f"{where} grids: {grid}: no such grid in grid_sizes (defined: {sorted(sizes)})")
        size = sizes[grid]
        if not (isinstance(size, (list, tuple)) and len(size) == 2):
            raise ConfigError(f"{where} grid_sizes: {grid}: must be [nx, ny], got {size!r}")
        for b, names in (jobs or {}).items():
            if b not in runs or b not in base:
                raise ConfigError(f"{where} grids: {grid}: {b}: base runs must be defined under "
                                  f"{chapter}: simulations: runs: and {where} base: (defined: {sorted(base)})")
            for s in names or []:
                if s not in schemes:
                    raise ConfigError(f"{where} grids: {grid}: {b}: unknown scheme {s!r} (defined: {sorted(schemes)})")
                out[f"ss_{b}_{s}_{grid}"] = (b, s, grid, {**(runs[b] or {}), **(base[b] or {}), **(schemes[s] or {}),
                                                          "nx": int(size[0]), "ny": int(size[1])})
    return out


# ------------------------------------------------------------------ the 2-D cone study (ch. 4, beyond the thesis)
CONE2D_STUDY_KEYS = ("variants", "study")


def cone2d_study_runs(cfg: dict, chapter: str = "ch04") -> dict:
    """Run name -> entry of the runs of ``<chapter>: cone2d_study:`` (:func:`cone2d_study_jobs`)."""
    return {name: job[2] for name, job in cone2d_study_jobs(cfg, chapter).items()}


def cone2d_study_jobs(cfg: dict, chapter: str = "ch04") -> dict:
    """The runs of ``<chapter>: cone2d_study:`` (config/config.yaml): run name ``cs_<base>_<variant>`` ->
    (base, variant, entry), the entry being the base run's entry under ``<chapter>: simulations_cone2d:
    runs:`` updated by the variant's overrides (``variants: <variant>:``, e.g. ``{nr: 508, ntheta: 512}``
    or ``{perturbation: 0.1}``), for every variant listed under ``study: <base>:``.  An empty dict when
    the block or its ``study:`` is absent; :class:`ConfigError` (one line) for an unknown key or a
    reference to an undefined base run or variant."""
    sec = (cfg or {}).get(chapter) or {}
    st = sec.get("cone2d_study")
    if not st:
        return {}
    where = f"{chapter}: cone2d_study:"
    if not isinstance(st, dict) or set(st) - set(CONE2D_STUDY_KEYS):
        raise ConfigError(f"{where} must be a mapping with keys {list(CONE2D_STUDY_KEYS)}, got {st!r}")
    variants = st.get("variants") or {}
    runs = ((sec.get("simulations_cone2d") or {}).get("runs") or {})
    out = {}
    for b, names in (st.get("study") or {}).items():
        if b not in runs:
            raise ConfigError(f"{where} study: {b}: base runs must be defined under {chapter}: simulations_cone2d: "
                              f"runs: (defined: {sorted(runs)})")
        for v in names or []:
            if v not in variants:
                raise ConfigError(f"{where} study: {b}: unknown variant {v!r} (defined: {sorted(variants)})")
            over = variants[v] or {}
            if not isinstance(over, dict):
                raise ConfigError(f"{where} variants: {v}: must be a mapping of cone2d parameters, got {over!r}")
            out[f"cs_{b}_{v}"] = (b, v, {**(runs[b] or {}), **over})
    return out
