"""The workflow skeleton: registries, CLI, Snakemake DAG, deterministic figures."""

import hashlib
import subprocess
import sys
from pathlib import Path

import pytest

from thesislib import figures, tables
from thesislib.cli import load_config, main

ROOT = Path(__file__).resolve().parents[1]

CH02_FIGURES = {
    "fig2a_mu_of_I",
    "fig2b_velocity_profiles",
    "fig2c_friction_law",
    "fig2d_hstop_hstart",
    "fig2e_nu",
    "fig2f_segregation_flux",
}


def test_every_chapter2_figure_is_registered():
    names = {n for (c, n) in figures.registry() if c == "ch02"}
    assert CH02_FIGURES <= names


def test_parameter_tables_are_registered():
    reg = tables.registry()
    for key in [("ch02", "derived_thresholds"), ("ch03", "table3_1_parameters"), ("ch04", "table4_1_parameters"),
                ("ch05", "table5_1_parameters")]:
        assert key in reg


def test_figures_are_deterministic(tmp_path):
    out = []
    for i in range(2):
        paths = [tmp_path / f"{i}.pdf", tmp_path / f"{i}.png", tmp_path / f"{i}.svg"]
        fig = figures.make("ch02", "fig2f_segregation_flux", config={"figures": {"ch02": {"n_points": 50}}})
        figures.save(fig, paths)
        out.append([hashlib.sha256(p.read_bytes()).hexdigest() for p in paths])
    assert out[0] == out[1]
    assert b"CreationDate" not in (tmp_path / "0.pdf").read_bytes()


def test_cli_table_writes_csv_and_latex(tmp_path):
    csv, tex = tmp_path / "t.csv", tmp_path / "t.tex"
    assert main(["table", "ch02", "derived_thresholds", "--out", str(csv), str(tex)]) == 0
    df = tables.read_csv(csv)  # the provenance header (# lines) skipped
    assert list(df["material"]) == ["sand (Takagi et al. 2011)", "glass beads (Felix & Thomas 2004)"]
    # h* = 1.34 h_stop in the written table, to its printed precision
    assert (df["h* [mm]"] / df["h_stop [mm]"]).round(4).tolist() == [1.34, 1.34]
    assert r"\begin{tabular}" in tex.read_text() and r"\toprule" in tex.read_text()


def test_config_merging(tmp_path):
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    a.write_text("figures:\n  ch02:\n    n_points: 10\n    other: 1\n")
    b.write_text("figures:\n  ch02:\n    n_points: 20\n")
    assert load_config([str(a), str(b)]) == {"figures": {"ch02": {"n_points": 20, "other": 1}}}


def test_unknown_figure_names_the_known_ones():
    with pytest.raises(KeyError, match="fig2a_mu_of_I"):
        figures.get("ch02", "no_such_figure")


def test_snakemake_dry_run_lists_every_target():
    res = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--forceall", "--cores", "1", "--quiet", "rules"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr
    n_fig = len(figures.registry())
    n_tab = len(tables.registry())
    n_nb = len(list((ROOT / "chapters").glob("[0-9][0-9]_*.py")))
    text = res.stdout + res.stderr
    # one job per figure, per table and per notebook
    counts = {}
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit():
            counts[parts[0]] = int(parts[1])
    assert counts.get("figure") == n_fig
    assert counts.get("table") == n_tab
    assert counts.get("notebook") == n_nb
    # one simulate job per run of every registered model, each writing its NetCDF result file
    from thesislib import results
    from thesislib.models import registry
    from thesislib.simulate import run_names

    cfg = load_config([str(ROOT / "config/config.yaml")])
    targets = [results.result_path(spec.chapter, m, r, relative=True)
               for m, spec in registry.models().items() for r in run_names(cfg, m)]
    # (one rule simulate_<model> per model, so that a cluster profile sizes each model's jobs)
    for m in registry.models():
        assert counts.get(f"simulate_{m}", 0) == len(run_names(cfg, m))
    assert sum(counts.get(f"simulate_{m}", 0) for m in registry.models()) == len(targets) > 0
    assert all(str(t).endswith(".nc") for t in targets)


def test_thesis_resolution_config_overrides_the_default():
    # the commands that the rules run must merge config/config.yaml first, then --configfile,
    # so that `snakemake --configfile config/paper.yaml` really runs at the thesis's resolution
    res = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "-p", "--forceall", "--cores", "2",
         "--configfile", "config/paper.yaml"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr
    lines = (res.stdout + res.stderr).splitlines()
    cmds = [ln for ln in lines if "thesislib simulate" in ln or "thesislib figure" in ln]
    assert cmds
    for ln in cmds:
        cfgs = ln.split("--config ")[1].split(" --")[0].split()
        assert cfgs[0] == "config/config.yaml" and cfgs[-1].endswith("config/paper.yaml"), ln
    # every thesislib command runs numba on its job's threads: the multithreaded models' runs on the
    # 2 cores given, every other job on one (a parallel kernel beside another job on numba's default
    # of every core waits for its second thread at each region)
    from thesislib.models import registry

    multi = {m for m, spec in registry.models().items() if spec.multithreaded}
    jobs = [ln for ln in lines if ln.startswith("Shell command:") and " thesislib " in ln]
    assert len(jobs) > 100 and all(ln.startswith("Shell command: NUMBA_NUM_THREADS=") for ln in jobs)
    seen = set()
    for ln in jobs:
        n = int(ln.split("NUMBA_NUM_THREADS=")[1].split()[0])
        words = ln.split()
        what = words[words.index("thesislib") + 1]
        if what == "simulate":
            model = words[words.index("simulate") + 1]
            assert n == int(ln.split("--threads ")[1].split()[0]) == (2 if model in multi else 1), ln
            seen.add(n)
        else:
            assert n == 1, ln
    assert seen == {1, 2} and "avalanche2d" in multi
    # and the merged parameters of a run are the thesis grid
    from thesislib.simulate import run_params

    merged = load_config([str(ROOT / "config/config.yaml"), str(ROOT / "config/paper.yaml")])
    p = run_params(merged, "avalanche2d", "qm85")
    assert (p["nx"], p["ny"]) == (1000, 300)


def test_notebooks_wait_for_the_tables_they_read():
    # the chapter-3 notebook reads tables/ch03/face_rules_1d.csv (analysis.face_rules.line_rows) when it
    # exists: the notebook job must list it as an input, or a render can run before the table is made and
    # show the committed summary instead
    from thesislib.analysis import face_rules

    assert str(face_rules.LINE_TABLE) in tables.notebook_inputs("03_self_channelisation")
    assert tables.notebook_inputs("05_bidisperse_roll_waves") == []
    res = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--forceall", "--cores", "1",
         "build/chapters/03_self_channelisation.html"],
        cwd=ROOT, capture_output=True, text=True, timeout=300,
    )
    assert res.returncode == 0, res.stderr
    text = res.stdout + res.stderr
    jobs = text.split("\nrule ")
    nb_job = next(j for j in jobs if j.startswith("notebook:"))
    assert str(face_rules.LINE_TABLE) in nb_job.split("output:")[0]
    assert any(j.startswith("table:") and f"output: {face_rules.LINE_TABLE}" in j for j in jobs)


def test_paper_resolution_writes_the_summaries_beyond_the_thesis():
    # at the paper resolution the workflow also writes the committed summaries of the runs beyond the
    # thesis (rule summary_beyond), each with the command that grows it from the runs present
    from thesislib.analysis import ch04_cone2d, ch05

    want = {"ch04_cone2d": ch04_cone2d.PAPER_SUMMARY, "ch05_coupling": ch05.COUPLING_SUMMARY}
    res = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "-p", "--forceall", "--cores", "1",
         *[str(p) for p in want.values()], "--configfile", "config/paper.yaml"],
        cwd=ROOT, capture_output=True, text=True, timeout=300,
    )
    assert res.returncode == 0, res.stderr[-3000:]
    cmds = [ln.strip().removeprefix("Shell command: ").removeprefix("NUMBA_NUM_THREADS=1 ")
            for ln in (res.stdout + res.stderr).splitlines() if "thesislib summarise" in ln]
    for name, path in want.items():
        assert any(ln.startswith(f"thesislib summarise {name} --config config/config.yaml ")
                   and "config/paper.yaml --out " + path.as_posix() in ln for ln in cmds), (name, cmds)
    # the cone2d summary waits for the ten paper runs and the axisymmetric sweep
    assert (res.stdout + res.stderr).count("rule simulate_cone2d:") == 10
    # at the default resolution no rule writes them (the committed files are read, never remade)
    res = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--forceall", "--cores", "1", str(want["ch04_cone2d"])],
        cwd=ROOT, capture_output=True, text=True, timeout=300,
    )
    # (no rule while the file is absent; nothing to do once it is committed)
    assert "summary_beyond" not in res.stdout + res.stderr and "thesislib summarise" not in res.stdout + res.stderr
