"""The 2-D cone runs of config/paper.yaml (508 x 768 cells): their committed summary
reproduced/paper/ch04_cone2d_comparison.csv (thesislib.analysis.ch04_cone2d.save_paper_summary) and the
rows it adds to table and figure ch04/cone2d_fingers at the other resolutions."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from thesislib import reproduced, results
from thesislib.analysis import ch04_cone2d as c2
from thesislib.config import load_config
from thesislib.paths import repo_root

CONFIGS = ["config/config.yaml", "config/paper.yaml"]


def _paper():
    return load_config([str(repo_root() / c) for c in CONFIGS])


def test_paper_summary_refuses_another_resolution_and_no_runs(tmp_path, monkeypatch):
    """Only the thesis resolution is summarised (one line naming --config); at it, with no run under
    results/, the error names the snakemake command that makes them; nothing is written."""
    out = tmp_path / "ch04_cone2d_comparison.csv"
    default = load_config([str(repo_root() / "config/config.yaml")])
    with pytest.raises(ValueError, match=r"--config must be the thesis resolution .* this one is 'default'"):
        c2.save_paper_summary(default, ["config/config.yaml"], out)
    monkeypatch.setattr(results, "result_path", lambda c, m, r, relative=False:
                        Path(f"results/{c}/{m}/{r}.nc") if relative else tmp_path / f"{r}.nc")
    want = r"no cone2d run .* \(snakemake results/ch04/cone2d/q10.nc results/ch04/cone2d/q12.nc .* config/paper.yaml\)$"
    with pytest.raises(results.MissingResultError, match=want):
        c2.save_paper_summary(_paper(), CONFIGS, out)
    assert not out.exists()


def test_the_paper_config_lists_ten_runs_on_its_grid():
    """config/paper.yaml: the four cone2d runs of config/config.yaml and its own six, all on 508 x 768 with
    96 modes, by increasing flux (what the summary's ``missing`` and order follow)."""
    from thesislib.simulate import run_params

    cfg = _paper()
    names = c2.runs(cfg)
    assert names == ["q10", "q12", "q15", "q18", "q22", "q25", "q29", "q33", "q35", "q37"]
    for r in names:
        p = run_params(cfg, "cone2d", r)
        assert (p["nr"], p["ntheta"], p["perturbation_modes"]) == (508, 768, 96), r


def test_paper_summary_grows_run_by_run(tmp_path, monkeypatch):
    """A run summarised now replaces its committed row; the committed rows of the other runs are kept
    with their header entries (made_by, grids, wall_s) in flux order, and ``missing`` lists the rest;
    a result on another grid is refused by name.  The measurements are stubbed: this tests the
    book-keeping (the measurements themselves: tests/analysis/test_ch04_beyond.py)."""
    cfg = _paper()
    grid = {"nr": 508, "ntheta": 768}
    monkeypatch.setattr(results, "result_path", lambda c, m, r, relative=False: tmp_path / f"{r}.nc")
    monkeypatch.setattr(results, "read_info", lambda p: {"params": dict(grid), "wall_s_total": 100.0})
    monkeypatch.setattr(results, "read_revision", lambda p: f"rev-{p.stem}")
    monkeypatch.setattr(c2.an4, "sweep", lambda config: pd.DataFrame())
    monkeypatch.setattr(c2, "get_run", lambda config, r, compute_missing=False: {"run": r})
    monkeypatch.setattr(c2, "params_of", lambda d: type("P", (), {"Q": float(d["run"][1:]) * 1e-6})())
    monkeypatch.setattr(c2, "axisymmetric_rcrit", lambda config, Q: 0.25)
    monkeypatch.setattr(c2, "row", lambda r, d, rc: {"run": r, "Q": float(r[1:]) * 1e-6, **grid,
                                                     "r_crit_2d": 0.1 + float(r[1:]) * 1e-3, "r_crit_axi": rc})
    out = tmp_path / "summary.csv"
    (tmp_path / "q37.nc").write_text("")
    c2.save_paper_summary(cfg, CONFIGS, out)
    df, meta = reproduced.read_summary(out)
    assert list(df["run"]) == ["q37"] and meta["grids"] == {"q37": "508 x 768"}
    assert meta["missing"] == ["q10", "q12", "q15", "q18", "q22", "q25", "q29", "q33", "q35"]
    assert meta["resolution"] == "paper" and meta["chapter"] == "ch04" and "summarise ch04_cone2d" in meta["remake"]
    (tmp_path / "q37.nc").unlink()
    for r in ("q10", "q22"):
        (tmp_path / f"{r}.nc").write_text("")
    c2.save_paper_summary(cfg, CONFIGS, out)
    df, meta = reproduced.read_summary(out)
    assert list(df["run"]) == ["q10", "q22", "q37"]
    np.testing.assert_array_equal(df["r_crit_2d"], [0.1 + 10e-3, 0.1 + 22e-3, 0.1 + 37e-3])  # float round trip
    assert meta["made_by"] == {"q10": "rev-q10", "q22": "rev-q22", "q37": "rev-q37"}
    assert meta["wall_s_total"] == 300.0 and len(meta["missing"]) == 7
    grid["ntheta"] = 512  # a result made on another grid than the config's
    with pytest.raises(ValueError, match=r"result of run 'q10' was made on another grid.*ntheta = 512 \(config: 768\)"):
        c2.save_paper_summary(cfg, CONFIGS, out)
    assert list(reproduced.read_summary(out)[0]["run"]) == ["q10", "q22", "q37"]  # unchanged


def _rows(*spec):
    return pd.DataFrame([{"run": r, "Q": q * 1e-6, "nr": nr, "ntheta": nt, "r_crit_2d": rc}
                         for r, q, nr, nt, rc in spec])


def test_paper_rows_follow_the_config_rows_with_their_source(monkeypatch):
    """Below the config's own rows (source results/) come the summary's rows of other (run, grid);
    a summary row of the same run and grid as a live one is dropped; at the thesis resolution the table
    is its own runs only; the source names the summary, its revision and, once the numerics change,
    that it is stale."""
    live = _rows(("q15", 15, 254, 256, 0.16), ("q37", 37, 254, 256, 0.28))
    summ = (_rows(("q10", 10, 508, 768, 0.12), ("q37", 37, 508, 768, 0.29), ("q15", 15, 254, 256, 9.9)),
            {"git_revision": "abcdef0123", "numerics_hash": reproduced.numerics_hash()})
    out = c2.with_paper_rows(live, {"resolution": "default"}, summ)
    assert list(zip(out["run"], out["ntheta"])) == [("q15", 256), ("q37", 256), ("q10", 768), ("q37", 768)]
    assert list(out["source"][:2]) == ["results/"] * 2
    assert set(out["source"][2:]) == {"reproduced/paper/ch04_cone2d_comparison.csv (made by abcdef0)"}
    assert list(out["r_crit_2d"]) == [0.16, 0.28, 0.12, 0.29]
    only = c2.with_paper_rows(live, {"resolution": "paper"}, summ)
    assert list(only["run"]) == ["q15", "q37"] and set(only["source"]) == {"results/"}
    assert len(c2.with_paper_rows(live, {"resolution": "default"}, None)) == 2
    monkeypatch.setattr(reproduced, "numerics_hash", lambda root=None: "changed")
    assert all("stale" in s for s in c2.paper_rows(live, summ)["source"])


def test_paper_summary_inputs_at_every_resolution():
    """The table and figure read the committed summary at any resolution but the thesis's own (the small
    CI configuration's ``resolution: test`` included), where it exists; never a reason to make it."""
    from thesislib import figures, tables

    have = (repo_root() / c2.PAPER_SUMMARY).exists()
    cfg = load_config([str(repo_root() / "config/test.yaml")])
    for res, reads in (("default", have), ("test", have), ("grid2x", have), ("paper", False)):
        cfg["resolution"] = res
        for got in (tables.get("ch04", "cone2d_fingers").func.inputs(cfg),
                    figures.get("ch04", "cone2d_fingers").inputs(cfg)):
            assert (c2.PAPER_SUMMARY.as_posix() in got) == reads, res
            assert "results/ch04/cone2d/q37.nc" in got


def test_the_axisymmetric_model_on_the_same_radial_grid_is_the_uniform_2d_run():
    """Azimuthally uniform data (no perturbation, the steady gate): the 2-D run's Fr_min = beta* crossing
    (time and mean front) is that of the axisymmetric model on the same radial grid, which
    axisymmetric_same_grid runs (the 2-D model is the radial solver column by column: dt fixed by dt_max,
    tests/models/test_cone2d.py).  At 10 cm3/s on this coarse grid (dr = 1.7 mm) it comes within 0.4 s."""
    from thesislib.models import cone2d

    p = cone2d.Cone2DParams(Q=10e-6, nr=300, ntheta=8, perturbation=0.0, perturbation_modes=1, dt_max=1e-4,
                            t_end=1.0)
    b = c2.break_up(cone2d.run(p, out=None, progress=False))
    a = c2.axisymmetric_same_grid(p)
    assert 0.0 < b["t_Fr_beta"] < 1.0
    assert a["t_Fr_beta_axi_grid"] == b["t_Fr_beta"]
    assert a["r_Fr_beta_axi_grid"] == pytest.approx(b["r_front_Fr_beta"], rel=1e-12)  # (the mean over 8 columns)
    # another gate state is another run: the thesis's Fr = 1 gate crosses elsewhere
    a1 = c2.axisymmetric_same_grid(dataclasses.replace(p, gate_state="critical"))
    assert a1["t_Fr_beta_axi_grid"] != a["t_Fr_beta_axi_grid"]


def test_the_table_shows_a_summary_row_like_a_live_one(tmp_path, monkeypatch):
    """A real (tiny) run measured, written as the summary and read back gives the same table row as the
    run itself, but for its source; the r_crit of the axisymmetric sweep is interpolated linearly in Q."""
    from thesislib.models import cone2d
    from thesislib.simulate import run_params

    cfg = load_config([str(repo_root() / "config/test.yaml")])
    p = cone2d.Cone2DParams.from_dict({**run_params(cfg, "cone2d", "q37"), "t_end": 0.3, "output_times": [0.3]})
    d = cone2d.run(p, out=None, progress=False)
    sw = pd.DataFrame({"Q": [30e-6, 40e-6], "r_crit": [0.20, 0.30], "gate_crossing": [False, False]})
    monkeypatch.setattr(c2.an4, "sweep", lambda config: sw)
    rc = c2.axisymmetric_rcrit(cfg, p.Q)
    assert rc == pytest.approx(0.20 + 0.10 * (37 - 30) / 10, rel=1e-12)
    live = pd.DataFrame([c2.row("q37", d, rc)])
    out = tmp_path / "s.csv"
    reproduced.write_summary(out, live.assign(nr=508), {"git_revision": "0123456789",
                                                         "numerics_hash": reproduced.numerics_hash()})
    ref = reproduced.read_summary(out)
    both = c2.table_rows(c2.with_paper_rows(live, cfg, ref))
    assert list(both["grid nr x ntheta"]) == [f"{p.nr} x {p.ntheta}", f"508 x {p.ntheta}"]
    a, b = both.drop(columns=["grid nr x ntheta", "source"]).iloc[0], both.drop(
        columns=["grid nr x ntheta", "source"]).iloc[1]
    for k in a.index:
        if isinstance(a[k], float) and math.isnan(a[k]):
            assert math.isnan(float(b[k])), k
        else:
            assert a[k] == b[k], k
