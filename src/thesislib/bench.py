"""Benchmarks (not tests): ``thesislib bench [--quick]`` prints them as JSON.

Modules register benchmark functions with :func:`register_bench`; each takes
``quick: bool`` and returns a dict of named measurements.
"""

from __future__ import annotations

import importlib
import json
import platform
import time
from typing import Callable

_BENCHES: dict[str, Callable[[bool], dict]] = {}

BENCH_MODULES = ("thesislib.friction_bench", "thesislib.channel", "thesislib.rollwaves", "thesislib.models.avalanche2d",
                 "thesislib.models.cone", "thesislib.models.rollwaves1d")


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
    for mod in BENCH_MODULES:
        try:
            importlib.import_module(mod)
        except ModuleNotFoundError as exc:
            if exc.name is None or not mod.startswith(exc.name):
                raise
    out = {"machine": platform.platform(), "processor": platform.processor() or platform.machine(), "quick": quick}
    for name, func in sorted(_BENCHES.items()):
        if only and name not in only:
            continue
        out.update(func(quick))
    return out


def main(quick: bool = False, only: list[str] | None = None) -> None:
    print(json.dumps(run_all(quick, only), indent=2, sort_keys=True))
