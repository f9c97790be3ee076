"""``thesislib simulate MODEL --config ... --run NAME --out FILE``: one simulation per call.

Each Snakemake simulation rule calls this once per run.  The run's parameters
come from the merged config files:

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

Model names map to a config section: ``avalanche2d`` -> ``ch03``.
"""

from __future__ import annotations

import argparse

# model name -> chapter section of the config
MODELS = {"avalanche2d": "ch03", "cone": "ch04", "rollwaves1d": "ch05"}
# model name -> module providing ``simulate_from_dict(d, out, checkpoint, checkpoint_every,
# restart, progress)`` (d: the merged run dict of :func:`run_params`)
MODULES = {"avalanche2d": "thesislib.models.avalanche2d", "cone": "thesislib.models.cone", "rollwaves1d": "thesislib.models.rollwaves1d"}
# models whose kernels run in parallel (numba prange); the others are serial, so
# Snakemake gives each of their jobs one core and runs several at once
MULTITHREADED = {"avalanche2d"}


def run_params(config: dict, model: str, run: str) -> dict:
    """Merged parameter dict of one run (defaults overridden by the run's entry)."""
    if model not in MODELS:
        raise ValueError(f"model must be one of {sorted(MODELS)}, got {model!r}")
    sec = (config or {}).get(MODELS[model], {}).get("simulations", {})
    runs = sec.get("runs", {}) or {}
    if run not in runs:
        raise ValueError(
            f"run {run!r} is not defined under {MODELS[model]}: simulations: runs: in the config "
            f"(defined: {sorted(runs)})"
        )
    d = dict(sec.get("defaults", {}) or {})
    d.update(runs[run] or {})
    d.setdefault("name", run)
    return d


def _cmd_simulate(args) -> int:
    from .paths import load_config_files

    cfg = load_config_files(args.config)
    d = run_params(cfg, args.model, args.run)
    if args.threads:
        import numba

        numba.set_num_threads(args.threads)
    import importlib
    from pathlib import Path

    mod = importlib.import_module(MODULES[args.model])
    restart = None
    if args.checkpoint and args.restart and Path(args.checkpoint).exists():
        restart = args.checkpoint
    mod.simulate_from_dict(d, out=args.out, checkpoint=args.checkpoint, checkpoint_every=args.checkpoint_every,
                           restart=restart, progress=not args.no_progress)
    if args.checkpoint:
        Path(args.checkpoint).unlink(missing_ok=True)  # the run finished: the result file is complete
    return 0


def add_subparser(subparsers) -> None:
    s = subparsers.add_parser("simulate", help="run one simulation of a model and write its result file")
    s.add_argument("model", choices=sorted(MODELS))
    s.add_argument("--config", nargs="*", default=[], help="workflow config files (YAML), merged in order")
    s.add_argument("--run", required=True, help="run name under <chapter>: simulations: runs:")
    s.add_argument("--out", required=True, help="result file (.npz)")
    s.add_argument("--checkpoint", default=None, help="checkpoint file, rewritten every --checkpoint-every s")
    s.add_argument("--checkpoint-every", type=float, default=600.0, help="wall-clock seconds between checkpoints")
    s.add_argument("--restart", action="store_true", help="continue from --checkpoint if it exists")
    s.add_argument("--threads", type=int, default=0, help="numba threads (0: numba's default)")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    s.set_defaults(handler=_cmd_simulate)
