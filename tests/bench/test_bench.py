"""The benchmark tree: one registry, keys <model>_<quantity>[_<unit>], clear errors."""

import pytest

from thesislib import bench


def test_every_subject_registers_one_benchmark():
    bench.run_all(quick=True, only=["friction"])  # imports every benchmark module
    subjects = ["avalanche2d", "channel", "cone", "cone2d", "friction", "rollwaves", "rollwaves1d"]
    assert sorted(bench._BENCHES) == bench.modules() == subjects


def test_keys_are_prefixed_by_the_subject():
    out = bench.run_all(quick=True, only=["friction"])
    keys = set(out) - {"machine", "processor", "quick"}
    assert keys == {"friction_mu_basal_evals_per_s"}
    assert out["friction_mu_basal_evals_per_s"] > 0


def test_unknown_benchmark_name_is_a_value_error():
    with pytest.raises(ValueError, match="unknown benchmark.*valid: .*avalanche2d"):
        bench.run_all(quick=True, only=["nonesuch"])
