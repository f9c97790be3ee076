"""One missing-result policy: figures and tables that read simulation results raise
MissingResultError naming the Snakemake target; none of them runs a simulation."""

import shutil
from pathlib import Path

import pytest

from thesislib import figures, results, tables
from thesislib.cli import load_config

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def empty_root(tmp_path, monkeypatch):
    """A repository root without results/ (its config and data are the real ones)."""
    for f in ("Snakefile", "pyproject.toml"):
        shutil.copy(ROOT / f, tmp_path / f)
    shutil.copytree(ROOT / "config", tmp_path / "config")
    monkeypatch.setenv("THESISLIB_ROOT", str(tmp_path))
    monkeypatch.setenv("THESISLIB_CONFIG", "config/config.yaml config/test.yaml")
    return tmp_path


CFG = [str(ROOT / "config" / "config.yaml"), str(ROOT / "config" / "test.yaml")]

FIGURES = [
    ("ch02", "fig2_ritter_dambreak", "results/ch02/dambreak/ritter"),
    ("ch03", "fig3_14_qm85_velocity", "results/ch03/avalanche2d/qm85"),
    ("ch03", "fig3_19_qm16_probe", "results/ch03/avalanche2d/qm16"),
    ("ch04", "fig4_7_axisymmetric_q37", "results/ch04/cone/q37"),  # used to run the simulation
    ("ch04", "fig4_8_rcrit_fingers", "results/ch04/cone/rcrit_q"),
    ("ch05", "fig5_12_pde_periodic", "results/ch05/rollwaves1d/a01"),
]
TABLES = [
    ("ch03", "simulation_comparison", "results/ch03/avalanche2d/qm85"),
    ("ch04", "rcrit_fingers", "results/ch04/cone/rcrit_q"),  # used to run the sweep
    ("ch05", "pde_wave_comparison", "results/ch05/rollwaves1d/a01"),
    ("summary", "reproduction", "results/ch03/avalanche2d/qm85"),  # reads the chapter tables
]


@pytest.mark.parametrize("chapter,name,target", FIGURES)
def test_figure_with_a_missing_result_names_the_target(empty_root, chapter, name, target):
    spec = figures.get(chapter, name)
    cfg = load_config(CFG)
    declared = spec.inputs(cfg)
    assert declared and all(str(results.result_path(*Path(p).parts[1:3], Path(p).stem, relative=True)) == p
                            for p in declared)
    with pytest.raises(results.MissingResultError, match=f"snakemake {target}"):
        spec.func(config=cfg)


@pytest.mark.parametrize("chapter,name,target", TABLES)
def test_table_with_a_missing_result_names_the_target(empty_root, chapter, name, target):
    func = tables.get(chapter, name).func
    cfg = load_config(CFG)
    assert func.inputs(cfg)
    with pytest.raises(results.MissingResultError, match=f"snakemake {target}"):
        func(config=cfg)


def test_table_registry_needs_no_figure_module():
    import subprocess
    import sys

    code = ("import sys; from thesislib import tables; tables.registry(); "
            "print(any(m.startswith('thesislib.figures') for m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "False"
