"""``thesislib simulate MODEL --config ... --run NAME --out FILE``: one simulation per call.

Each Snakemake simulation rule calls this once per run.  The models are those of
:mod:`thesislib.models.registry` (each registered with its chapter); a run's parameters
come from the merged config files, under the model's chapter:

    ch03:
      simulations:
        defaults:            # shared by every run (any Avalanche2DParams field)
          material: sand     # preset name (thesislib.materials.PRESETS) or a dict
          zeta_deg: 32.0
          Lx: 2.5
          Ly: 0.3
          nx: 250
          ny: 75
        runs:
          qm85:
            schedule_gs: [[0, 85], [100, 0]]     # (t_start s, Q_M g/s)
            t_end: 110.0
            output_times: [20, 60, 80, 100, 105.3, 110]
            probes: [[1.75, 0.0]]

The result is a NetCDF file (:mod:`thesislib.results`), by convention
``results/<chapter>/<model>/<run>.nc`` (:func:`thesislib.results.result_path`).
"""

from __future__ import annotations

from .config import ConfigError, cone2d_study_runs, load_config, scheme_study_runs
from .outputs import check_writable
from .models import registry


def chapter_of(model: str) -> str:
    """The config section (and result folder) of a registered model."""
    return registry.get(model).chapter


SIMULATION_KEYS = ("defaults", "runs")  # the keys of ``<chapter>: simulations:``


def _section(config: dict, model: str) -> dict:
    """``<chapter>: simulations:`` of ``config`` for ``model``, its keys checked (ConfigError naming the valid ones)."""
    chapter = chapter_of(model)
    key_s = registry.get(model).section  # "simulations" unless the model has its own section
    sec = ((config or {}).get(chapter) or {}).get(key_s) or {}
    if not isinstance(sec, dict):
        raise ConfigError(f"{chapter}: {key_s}: must be a mapping with keys {list(SIMULATION_KEYS)}, "
                          f"got a {type(sec).__name__}")
    bad = sorted(set(sec) - set(SIMULATION_KEYS), key=str)
    if bad:
        raise ConfigError(f"unknown key(s) {bad} under {chapter}: {key_s}: in the config; "
                          f"valid: {list(SIMULATION_KEYS)}")
    for key in SIMULATION_KEYS:
        if sec.get(key) is not None and not isinstance(sec[key], dict):
            raise ConfigError(f"{chapter}: {key_s}: {key}: must be a mapping, got a {type(sec[key]).__name__}")
    return sec


def simulations(config: dict) -> list[tuple[str, str, str]]:
    """``(chapter, model, run)`` of every run under ``<chapter>: <section>: runs:`` of ``config``, for
    every model of the registry, in registry and config order (each section's keys checked by
    :func:`_section`).  The one enumeration of a config's simulation jobs: the workflow's
    ``SIMULATIONS`` (Snakefile) and table summary/paper_runs (:func:`thesislib.reproduced.paper_runs`)
    read it.  The runs of the studies (``scheme_study``, ``cone2d_study``) are not among them: their
    own rules list those."""
    return [(chapter_of(m), m, str(r)) for m in registry.models() for r in (_section(config, m).get("runs") or {})]


def run_names(config: dict, model: str) -> list[str]:
    """The runs defined under ``<chapter>: simulations: runs:`` of ``config`` for ``model``."""
    return list(_runs(config, model))


def _runs(config: dict, model: str) -> dict:
    """The runs of ``<chapter>: simulations: runs:`` and those of ``<chapter>: scheme_study:``
    (:func:`thesislib.config.scheme_study_runs`, avalanche2d only) and of ``ch04: cone2d_study:``
    (:func:`thesislib.config.cone2d_study_runs`, cone2d only)."""
    runs = dict(_section(config, model).get("runs") or {})
    if model == "avalanche2d":
        runs.update(scheme_study_runs(config, chapter_of(model)))
    elif model == "cone2d":
        runs.update(cone2d_study_runs(config, chapter_of(model)))
    return runs


def run_params(config: dict, model: str, run: str) -> dict:
    """Merged parameter dict of one run (defaults overridden by the run's entry).

    Raises :class:`~thesislib.config.ConfigError` (a ValueError) for an unknown key under
    ``<chapter>: simulations:`` (valid: ``defaults``, ``runs``) and for an undefined run."""
    chapter = chapter_of(model)
    sec = _section(config, model)
    runs = _runs(config, model)
    if run not in runs:
        raise ConfigError(
            f"run {run!r} is not defined under {chapter}: {registry.get(model).section}: runs: in the config "
            f"(defined: {sorted(runs)})"
        )
    entry = runs[run] or {}
    if not isinstance(entry, dict):
        raise ConfigError(f"{chapter}: simulations: runs: {run}: must be a mapping of parameters, "
                          f"got a {type(entry).__name__}")
    d = dict(sec.get("defaults") or {})
    d.update(entry)
    d.setdefault("name", run)
    return d


def _cmd_simulate(args) -> int:
    """Exit status: 0 done; 2 a user error, e.g. a bad checkpoint (one line: what to delete); 3 inadmissible state
    (h < 0 or not finite: time, cell, variable); 128 + signal number after SIGINT/SIGTERM
    (checkpoint written: rerun with --restart)."""
    import sys
    from pathlib import Path

    from .models.runner import Interrupted, StateError

    if args.restart and not args.checkpoint:
        raise ConfigError("--restart needs --checkpoint FILE (the checkpoint to continue from)")
    if args.threads < 0:
        raise ConfigError(f"--threads must be an integer >= 0 (0: numba's default), got {args.threads}")
    if not args.checkpoint_every > 0:
        raise ConfigError(f"--checkpoint-every must be > 0 s, got {args.checkpoint_every}")
    if not args.checkpoint_every_sim >= 0:
        raise ConfigError(f"--checkpoint-every-sim must be >= 0 s (0: off), got {args.checkpoint_every_sim}")
    cfg = load_config(args.config)
    d = run_params(cfg, args.model, args.run)
    registry.get(args.model).params.from_dict(d).validate()  # every parameter, before any computation
    check_writable(args.out, "result file")
    if args.checkpoint:
        check_writable(args.checkpoint, "checkpoint file")
    if args.threads:
        import numba

        numba.set_num_threads(args.threads)
    restart = None
    if args.checkpoint and args.restart and Path(args.checkpoint).exists():
        restart = args.checkpoint
    try:
        registry.get(args.model).simulate(d, out=args.out, checkpoint=args.checkpoint,
                                          checkpoint_every=args.checkpoint_every, restart=restart,
                                          progress=not args.no_progress, checkpoint_every_sim=args.checkpoint_every_sim)
    except StateError as exc:
        print(f"thesislib: error: {exc}", file=sys.stderr)
        return 3
    except Interrupted as exc:
        hint = "; rerun with --restart to continue" if exc.checkpoint is not None else ""
        print(f"thesislib: {args.model} run {args.run!r} {exc}{hint}", file=sys.stderr)
        return 128 + exc.signum
    if args.checkpoint:
        Path(args.checkpoint).unlink(missing_ok=True)  # the run finished: the result file is complete
    return 0


def add_subparser(subparsers) -> None:
    s = subparsers.add_parser("simulate", help="run one simulation of a model and write its result file")
    s.add_argument("model", choices=sorted(registry.models()))
    s.add_argument("--config", nargs="*", default=[], help="workflow config files (YAML), merged in order")
    s.add_argument("--run", required=True, help="run name under <chapter>: simulations: runs:")
    s.add_argument("--out", required=True, help="result file (NetCDF, results/<chapter>/<model>/<run>.nc)")
    s.add_argument("--checkpoint", default=None, help="checkpoint file, rewritten every --checkpoint-every s, "
                   "every --checkpoint-every-sim s of simulated time and on SIGINT/SIGTERM")
    s.add_argument("--checkpoint-every", type=float, default=600.0, help="wall-clock seconds between checkpoints")
    s.add_argument("--checkpoint-every-sim", type=float, default=0.0,
                   help="simulated seconds between checkpoints (0: off)")
    s.add_argument("--restart", action="store_true", help="continue from --checkpoint if it exists")
    s.add_argument("--threads", type=int, default=0, help="numba threads (0: numba's default)")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    s.set_defaults(handler=_cmd_simulate)
