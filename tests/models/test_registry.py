"""The one model registry (thesislib.models.registry), read by simulate, the CLI and the Snakefile."""

from __future__ import annotations

import pytest

from thesislib import cli, simulate
from thesislib.models import avalanche2d, cone, cone2d, registry, rollwaves1d


def test_every_model_is_registered_with_its_chapter():
    m = registry.models()
    assert {k: v.chapter for k, v in m.items()} == {"avalanche2d": "ch03", "cone": "ch04", "rollwaves1d": "ch05",
                                                        "dambreak": "ch02", "cone2d": "ch04"}
    # two models of one chapter: the second has its own config section (ch04: simulations_cone2d:)
    assert m["cone"].section == "simulations" and m["cone2d"].section == "simulations_cone2d"
    assert m["avalanche2d"].params is avalanche2d.Avalanche2DParams and m["avalanche2d"].multithreaded
    assert m["cone"].run is cone.run and not m["cone"].multithreaded
    assert callable(m["rollwaves1d"].warm) and callable(m["cone"].warm) and m["avalanche2d"].warm is None
    assert rollwaves1d.run is m["rollwaves1d"].run


def test_simulate_and_cli_read_the_registry():
    sub = [a for a in cli.build_parser()._actions if a.dest == "command"][0]
    choices = sub.choices["simulate"]._actions
    model_arg = [a for a in choices if a.dest == "model"][0]
    assert sorted(model_arg.choices) == sorted(registry.models())
    with pytest.raises(ValueError,
                       match=r"model must be one of \['avalanche2d', 'cone', 'cone2d', 'dambreak', 'rollwaves1d'\]"):
        simulate.run_params({}, "nope", "r")


def test_registering_a_name_twice_from_another_module_is_refused():
    spec = registry.get("cone")

    def run_other(p, out=None, **options):
        return None

    with pytest.raises(ValueError, match="already registered"):
        registry.register_model("cone", chapter="ch04", params=spec.params, run=run_other)


def test_warm_all_runs_every_registered_warm(monkeypatch):
    calls = []
    monkeypatch.setattr(cone, "warm", lambda: calls.append("cone"))
    monkeypatch.setattr(cone2d, "warm", lambda: calls.append("cone2d"))
    monkeypatch.setattr(rollwaves1d, "warm", lambda: calls.append("rollwaves1d"))
    assert registry.warm_all() == ["cone", "cone2d", "rollwaves1d"] and calls == ["cone", "cone2d", "rollwaves1d"]
