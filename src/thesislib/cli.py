"""The ``thesislib`` command, called by the Snakemake rules.

    thesislib list                                  every figure and table
    thesislib figure CHAPTER NAME --out F.pdf F.png [--config config/config.yaml ...]
    thesislib table CHAPTER NAME --out T.csv T.tex  [--config ...]
    thesislib bench [--quick] [--only NAME ...]      benchmarks as JSON
    thesislib warm                                   compile/load the numba caches (numerics, every model)
    thesislib simulate MODEL --config ... --run NAME --out F.nc   one simulation (registered models)
    thesislib site --out build/site [--config ...] [--pdf build/paper/reproduction.pdf]   the static site

Further subcommands (``simulate``; ``render-notebook`` and ``mathjax``) are added by their
modules (thesislib.simulate, thesislib.render) through :data:`SUBCOMMANDS`; the models are those
of :mod:`thesislib.models.registry`.

Errors a user can make (a missing or malformed config file, an unknown run, figure, table,
option or parameter, a value out of range, an unwritable output) end the command with one
line ``thesislib: error: <message>`` on stderr and exit status 2, without a traceback and
before any computation where they can be seen before it; outputs are written to temporaries
and renamed only when all of them were written (:mod:`thesislib.outputs`).  Set
``THESISLIB_DEBUG=1`` to get the traceback instead.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from pathlib import Path
from typing import Callable

import yaml

from .config import ConfigError
from .config import load_config  # noqa: F401  (re-exported: thesislib.cli.load_config)
from .outputs import OutputError, check_writable, staged

# name -> (module, function adding a subparser); the function registers its own handler
SUBCOMMANDS: dict[str, str] = {
    "simulate": "thesislib.simulate",
    "render-notebook": "thesislib.render",  # also adds ``mathjax``
    "paper": "thesislib.paper",  # the manuscript paper/main.typ -> build/paper/reproduction.pdf
    "site": "thesislib.site",
}


class UsageError(ValueError):
    """An unknown figure or table name (the registries raise KeyError)."""


def _lookup(get: Callable, chapter: str, name: str):
    try:
        return get(chapter, name)
    except KeyError as exc:
        raise UsageError(exc.args[0]) from None


def _cmd_list(args) -> int:
    from . import figures, tables

    for (c, n), spec in figures.registry().items():
        print(f"figure  {c}/{n}  {spec.caption}")
    for (c, n), spec in tables.registry().items():
        print(f"table   {c}/{n}  {spec.caption}")
    return 0


def _cmd_figure(args) -> int:
    import matplotlib

    matplotlib.use("Agg")  # files only: the figure modules leave the backend to their caller (a notebook: inline)
    from . import figures, provenance

    cfg = load_config(args.config)
    spec = _lookup(figures.get, args.chapter, args.name)
    figures.check_options(cfg)
    figures.check_formats(args.out)
    check_writable(args.out)
    fig = spec.func(config=cfg)
    rec = provenance.record(f"{args.chapter}/{args.name}", args.rule, args.config)
    with staged(args.out) as tmp:
        figures.save(fig, tmp, provenance=rec)
    return 0


def _cmd_movie(args) -> int:
    """A GIF of one 2-D cone run (thesislib.figures.ch04_beyond.write_movie), stamped with its provenance."""
    import matplotlib

    matplotlib.use("Agg")
    from . import provenance, results
    from .figures import ch04_beyond

    out = Path(args.out)
    if out.suffix.lower() != ".gif":
        raise UsageError(f"--out must be a .gif file, got {out}")
    if not 1 <= args.fps <= 60:
        raise UsageError(f"--fps must be an integer in [1, 60], got {args.fps}")
    from .models import cone2d

    if not Path(args.result).is_file():
        raise UsageError(f"result {args.result} does not exist (make it with `snakemake {args.result}`)")
    fmt = results.read_info(args.result).get("format")
    if fmt != cone2d.FORMAT:
        raise UsageError(f"result {args.result} is not a cone2d result (format {fmt!r}, expected {cone2d.FORMAT!r})")
    check_writable([out])
    rec = provenance.record(out.as_posix(), args.rule, args.config)
    with staged([out]) as (tmp,):
        ch04_beyond.write_movie(args.result, tmp, fps=args.fps, provenance=rec)
    return 0


def _cmd_table(args) -> int:
    from . import provenance, tables

    cfg = load_config(args.config)
    spec = _lookup(tables.get, args.chapter, args.name)
    tables.check_formats(args.out)
    check_writable(args.out)
    df = spec.func(config=cfg)
    rec = provenance.record(f"{args.chapter}/{args.name}", args.rule, args.config)
    with staged(args.out) as tmp:
        tables.write(df, tmp, spec.caption, f"tab:{args.chapter}:{args.name}", provenance=rec)
    return 0


#: the studies beyond the thesis with a committed summary: name -> (module of thesislib.analysis, the
#: name there of its path and of its writer ``save(config, configs, out)``, what it is)
_STUDIES = {"cone2d_study": ("ch04_cone2d", "STUDY_SUMMARY", "save_study_summary", "the cone2d study"),
            "scheme_study": ("face_rules", "STUDY_SUMMARY", "save_study_summary", "the scheme study"),
            "face_rules_1d": ("face_rules", "LINE_SUMMARY", "save_line_summary", "the 1-D face-rule study"),
            "ch05_coupling": ("ch05", "COUPLING_SUMMARY", "save_coupling_summary",
                              "the coupled-friction runs at the thesis grid"),
            "ch04_cone2d": ("ch04_cone2d", "PAPER_SUMMARY", "save_paper_summary",
                            "the 2-D cone runs of config/paper.yaml")}


def _cmd_summarise(args) -> int:
    """``reproduced/<resolution>/<chapter>_comparison.csv``: the chapter's comparison rows from the
    results of a grid2x or paper config, with what made them (thesislib.reproduced)."""
    from . import paths, reproduced, results, tables

    cfg = load_config(args.config)
    if args.chapter in _STUDIES:
        import importlib

        module, path_name, save_name, what = _STUDIES[args.chapter]
        study = importlib.import_module(f".analysis.{module}", __package__)
        want = getattr(study, path_name)
        if not Path(args.out).as_posix().endswith(want.as_posix()):
            raise UsageError(f"--out must be {want} for {what}, got {args.out}")
        check_writable([Path(args.out)])
        getattr(study, save_name)(cfg, args.config, args.out)
        return 0
    res = reproduced.resolution_of(cfg)
    if res not in reproduced.SUMMARISED:
        raise UsageError(f"--config must select a resolution of {', '.join(reproduced.SUMMARISED)} "
                         f"(e.g. config/config.yaml config/paper.yaml); this one is {res!r}")
    out = Path(args.out)
    want = reproduced.summary_path(res, args.chapter, relative=True)
    if out.as_posix() != want.as_posix() and not out.as_posix().endswith("/" + want.as_posix()):
        raise UsageError(f"--out must be {want} for chapter {args.chapter} at resolution {res}, got {out}")
    check_writable([out])
    targets = tables.comparison_inputs(args.chapter, cfg)
    if args.partial:
        if args.chapter not in tables.RUN_ROWS:
            raise UsageError(f"--partial is for chapters {', '.join(tables.RUN_ROWS)} (rows by run); "
                             f"summarise {args.chapter} from all its runs")
        targets = [t for t in targets if (paths.repo_root() / t).exists()]
        if not targets:
            raise UsageError(f"--partial: no result of chapter {args.chapter} under results/; run some first")
    from .simulate import run_params

    model = reproduced.MODEL_OF[args.chapter]
    runs = {}
    for t in targets:
        info = results.read_info(paths.repo_root() / t)
        if Path(t).stem in tables.RUN_ROWS.get(args.chapter, ()):
            reproduced.check_grid(Path(t).stem, info, run_params(cfg, model, Path(t).stem))
        runs[Path(t).stem] = info
    made_by = {Path(t).stem: results.read_revision(paths.repo_root() / t) for t in targets}
    meta = reproduced.summary_record(args.chapter, cfg, args.config, runs, made_by, out=out)
    if args.partial:
        df = tables.comparison(args.chapter, cfg, runs=list(runs))
        df, meta = reproduced.merge_runs(df, meta, reproduced.load_summary(res, args.chapter),
                                         tables.RUN_ROWS[args.chapter])
        meta["remake"] = reproduced.PARTIAL_REMAKE.format(chapter=args.chapter, config=reproduced.CONFIG_FILE[res],
                                                          target=want)
    else:
        df = tables.comparison(args.chapter, cfg)
    reproduced.write_summary(out, df, meta)
    return 0


def _cmd_bench(args) -> int:
    from . import bench

    bench.main(quick=args.quick, only=args.only)
    return 0


def _cmd_warm(args) -> int:
    """Compile (or load) every numba cache once, before parallel jobs start: the friction and
    profile kernels, :mod:`thesislib.numerics` and every registered model."""
    import numpy as np

    from . import channel, numerics, profiles, rollwaves
    from . import friction as fr
    from .materials import SAND_TAKAGI2011
    from .models import registry

    fr.mu_basal(np.array([1e-3]), np.array([0.5]), SAND_TAKAGI2011)
    fr.mu_dynamic(np.array([1e-3]), np.array([0.5]), SAND_TAKAGI2011)
    fr.mu_intermediate(np.array([1e-3]), np.array([0.05]), SAND_TAKAGI2011)
    fr.mu_start(np.array([1e-3]), SAND_TAKAGI2011)
    profiles.G_bagnold_k(0.5), profiles.G_quadratic_k(0.5, 0.5)
    for mod in (channel, numerics, rollwaves):  # the library's kernels outside the models
        if hasattr(mod, "warm"):
            mod.warm()
    registry.warm_all()  # every registered model's warm()
    if args.stamp:
        check_writable(args.stamp, "stamp file")
        Path(args.stamp).parent.mkdir(parents=True, exist_ok=True)
        Path(args.stamp).write_text("numba caches warmed\n")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="thesislib", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = p.add_subparsers(dest="command", required=True)

    s = sub.add_parser("list", help="list every figure and table")
    s.set_defaults(handler=_cmd_list)

    for kind, handler in (("figure", _cmd_figure), ("table", _cmd_table)):
        s = sub.add_parser(kind, help=f"make one {kind}")
        s.add_argument("chapter")
        s.add_argument("name")
        s.add_argument("--out", nargs="+", required=True, help="output files (format from the suffix)")
        s.add_argument("--config", nargs="*", default=[], help="workflow config files (YAML), merged in order")
        s.add_argument("--rule", default=None, help="the Snakemake rule calling this, for the provenance record")
        s.set_defaults(handler=handler)

    s = sub.add_parser("summarise", help="the committed summary of a chapter's runs at grid2x or paper resolution")
    s.add_argument("chapter", choices=["ch03", "ch04", "ch05", *_STUDIES],
                   help="a chapter, or cone2d_study: the 2-D cone study of config/cone2d_study.yaml, or "
                        "scheme_study: the chapter-3 face-rule study (its runs present, committed rows for the rest), "
                        "or face_rules_1d: its 1-D analogue (runs it, about 25 min on one core), or ch05_coupling / "
                        "ch04_cone2d: the coupled-friction pairs / the 2-D cone runs of config/paper.yaml present "
                        "(committed rows for the rest)")
    s.add_argument("--out", required=True, help="reproduced/<resolution>/<chapter>_comparison.csv "
                                                "(reproduced/cone2d_study/ch04_cone2d_study.csv, "
                                                "reproduced/scheme_study/ch03_scheme_study.csv, "
                                                "reproduced/scheme_study/ch03_face_rules_1d.csv, "
                                                "reproduced/paper/ch05_coupling_comparison.csv, "
                                                "reproduced/paper/ch04_cone2d_comparison.csv for the others)")
    s.add_argument("--config", nargs="*", default=[], help="workflow config files (YAML), merged in order")
    s.add_argument("--partial", action="store_true",
                   help="chapters 3 and 5: summarise the runs present under results/ and keep the committed "
                        "rows of the others (a summary that grows run by run over several sittings)")
    s.set_defaults(handler=_cmd_summarise)

    s = sub.add_parser("movie", help="a GIF of one 2-D cone run (results/ch04/cone2d/<run>.nc)")
    s.add_argument("result", help="a cone2d result file")
    s.add_argument("--out", required=True, help="the GIF to write")
    s.add_argument("--fps", type=int, default=4, help="frames per second (1-60)")
    s.add_argument("--config", nargs="*", default=[], help="workflow config files (for the provenance record)")
    s.add_argument("--rule", default=None, help="the Snakemake rule (for the provenance record)")
    s.set_defaults(handler=_cmd_movie)

    s = sub.add_parser("bench", help="benchmarks, printed as JSON")
    s.add_argument("--quick", action="store_true", help="small problems, under a minute")
    s.add_argument("--only", nargs="*", default=None, help="run only these benchmarks")
    s.set_defaults(handler=_cmd_bench)

    s = sub.add_parser("warm", help="compile or load the numba caches")
    s.add_argument("--stamp", default=None, help="file to touch when done")
    s.set_defaults(handler=_cmd_warm)

    for module in SUBCOMMANDS.values():
        try:
            mod = importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name == module:
                continue
            raise
        add: Callable = mod.add_subparser
        add(sub)
    return p


# the errors a user can make: reported in one line, exit status 2 (ConfigError, OutputError and
# UsageError are ValueErrors; MissingResultError is a FileNotFoundError)
USER_ERRORS = (ConfigError, OutputError, UsageError, ValueError, FileNotFoundError, IsADirectoryError,
               PermissionError, yaml.YAMLError)


def main(argv: list[str] | None = None) -> int:
    """Run one command; a user's error prints ``thesislib: error: <message>`` on stderr and returns 2
    (the traceback is kept with ``THESISLIB_DEBUG=1``)."""
    args = build_parser().parse_args(argv)
    try:
        return int(args.handler(args) or 0)
    except USER_ERRORS as exc:
        if os.environ.get("THESISLIB_DEBUG", "") not in ("", "0"):
            raise
        msg = " ".join(str(exc).split()) or type(exc).__name__  # one line
        print(f"thesislib: error: {msg}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
