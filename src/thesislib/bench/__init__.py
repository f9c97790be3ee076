"""Benchmarks (not tests): ``thesislib bench [--quick] [--only NAME ...]`` prints them as JSON.

One module per subject (every module of this package, :func:`modules`: friction,
channel, rollwaves, avalanche2d, cone, rollwaves1d, ...) registers its benchmark with
:func:`register_bench`; each takes ``quick: bool`` and returns a dict of
measurements keyed ``<model>_<quantity>[_<unit>]`` (e.g.
``avalanche2d_cell_updates_per_s_1thread``, ``channel_steady_call_s``).
Benchmarks sit above the models and analysis in the import order: nothing in
the library imports this package except :mod:`thesislib.cli`.
"""

from __future__ import annotations

import importlib
import json
import pkgutil
import platform
import time
from typing import Callable

_BENCHES: dict[str, Callable[[bool], dict]] = {}



def modules() -> list[str]:
    """The benchmark modules: every module of this package (a new subject is one new file)."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__))


def register_bench(name: str):
    def deco(func):
        _BENCHES[name] = func
        return func

    return deco


def timeit(func, repeat: int = 5) -> float:
    """Best wall time of ``repeat`` calls [s]."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - t0)
    return best


def run_all(quick: bool = False, only: list[str] | None = None) -> dict:
    for mod in modules():
        importlib.import_module(f"{__name__}.{mod}")
    unknown = sorted(set(only or ()) - set(_BENCHES))
    if unknown:
        raise ValueError(f"unknown benchmark(s) {', '.join(unknown)} for --only (valid: {', '.join(sorted(_BENCHES))})")
    out = {"machine": platform.platform(), "processor": platform.processor() or platform.machine(), "quick": quick}
    for name, func in sorted(_BENCHES.items()):
        if only and name not in only:
            continue
        out.update(func(quick))
    return out


def main(quick: bool = False, only: list[str] | None = None) -> None:
    print(json.dumps(run_all(quick, only), indent=2, sort_keys=True))
