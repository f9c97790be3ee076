"""The one registry of time-dependent models.

A model module registers itself with one line::

    register_model("cone", chapter="ch04", params=ConeParams, run=run, multithreaded=False, warm=warm)

and ``thesislib simulate`` (the model names and their config sections), ``thesislib warm``
(every model's numba kernels), the Snakefile (one result file per configured run, the
thread count of each job) and the benchmarks read it.  :mod:`thesislib.models` imports the
model modules, so ``import thesislib.models`` fills the registry.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable


@dataclass(frozen=True)
class ModelSpec:
    """One registered model.

    ``chapter``: the config section (``<chapter>: simulations:``) and the result folder;
    ``params``: its parameter class (``from_dict``, ``to_json``);
    ``run``: ``run(p, out=None, **options)``, ``p`` an instance of ``params`` and ``options`` those of
    :meth:`thesislib.models.runner.Runner.run`; :meth:`simulate` builds ``p`` from a config dict;
    ``multithreaded``: its kernels run in parallel (numba prange), so its Snakemake jobs get every core;
    ``warm``: compiles (or loads from the numba cache) its kernels on a tiny problem;
    ``section``: the key of its runs under the chapter (``<chapter>: <section>:``, default
    ``simulations``; a second model of a chapter has its own, e.g. ``simulations_cone2d``)."""

    name: str
    chapter: str
    params: type
    run: Callable
    multithreaded: bool = False
    warm: Callable[[], None] | None = None
    module: str = ""
    section: str = "simulations"

    def simulate(self, d: dict, out=None, **options) -> dict:
        """One run from ``d``, the merged run dict of :func:`thesislib.simulate.run_params`."""
        return self.run(self.params.from_dict(d), out=out, **options)


_MODELS: dict[str, ModelSpec] = {}


def register_model(name: str, *, chapter: str, params: type, run: Callable, multithreaded: bool = False,
                   warm: Callable[[], None] | None = None, section: str = "simulations") -> ModelSpec:
    """Register a model under ``name`` (one name, one model)."""
    old = _MODELS.get(name)
    spec = ModelSpec(name, chapter, params, run, bool(multithreaded), warm, getattr(run, "__module__", ""),
                     section)
    if old is not None and old.module != spec.module:
        raise ValueError(f"model name {name!r} is already registered by {old.module}")
    _MODELS[name] = spec
    return spec


def models() -> dict[str, ModelSpec]:
    """Every registered model by name (importing :mod:`thesislib.models` registers them)."""
    return dict(_MODELS)


def get(name: str) -> ModelSpec:
    """The registered model ``name``; ValueError listing the registered ones."""
    if name not in _MODELS:
        raise ValueError(f"model must be one of {sorted(_MODELS)}, got {name!r}")
    return _MODELS[name]


def warm_all() -> list[str]:
    """Run every registered model's ``warm`` (numba caches); returns the names warmed."""
    done = []
    for name, spec in sorted(_MODELS.items()):
        if spec.warm is not None:
            spec.warm()
            done.append(name)
    return done
