"""Measurements of the coupling comparison (thesislib.analysis.ch05, issue 14) on synthetic
records whose answers are known exactly."""

from __future__ import annotations

import numpy as np
import pytest

from thesislib.analysis import ch05 as an5


def test_crest_concentrations_pick_the_crest_of_each_wave():
    """A sawtooth train of three waves (slow rise, steep drop at each front): phi at the crest is
    the value placed there, one per complete wave between consecutive fronts."""
    x = np.linspace(0.0, 1.0, 1001)
    lam = 0.25
    xi = np.mod(x, lam) / lam  # 0 behind a front, 1 just before the next
    h = 1e-3 + 2e-3 * xi
    phi = 0.8 - 0.3 * xi  # lowest (large-rich) at the crest
    c = an5.crest_concentrations(x, h, phi)
    assert c.size == 3  # fronts at 0.25, 0.5, 0.75 and 1: three complete waves
    crest_i = [int(np.argmax(np.where((x > a) & (x < a + lam), h, -1))) for a in (0.25, 0.5, 0.75)]
    assert np.all(np.diff(crest_i) == 250)
    np.testing.assert_array_equal(c, phi[crest_i])


def test_surface_particle_motion_known_kinematics():
    """Two particles at 0.3 m/s with an oscillating separation 0.05 (1 + 0.5 sin(2 pi t)): speed
    ratio to a 0.5 m/s wave 0.6; separation range 0.5-1.5 of the initial; NaN rows (not released
    or out of the domain) ignored."""
    t = np.arange(0.0, 4.0001, 0.01)
    x0 = 1.0 + 0.3 * t
    x1 = x0 + 0.05 * (1.0 + 0.5 * np.sin(2 * np.pi * t))
    P = np.column_stack([x0, x1])
    P[-20:] = np.nan
    m = an5.surface_particle_motion({"st_t": t, "st_particles": P}, wave_speed=0.5)
    assert m["duration"] == pytest.approx(t[-21])
    assert m["s_min"] == pytest.approx(0.5, abs=1e-3)
    assert m["s_max"] == pytest.approx(1.5, abs=1e-3)
    # the mean of the two least-squares slopes: 0.3 exactly for x0; x1 adds a small slope from the sine
    tt = t[:-20]
    extra = np.polyfit(tt, 0.025 * np.sin(2 * np.pi * tt), 1)[0] / 2
    assert m["speed"] == pytest.approx(0.3 + extra, rel=1e-12)
    assert m["speed_ratio"] == pytest.approx((0.3 + extra) / 0.5, rel=1e-12)


def test_probe_wave_pieces_match_probe_wave_amplitudes():
    t = np.linspace(0.0, 3.0, 3001)
    h = 2e-3 + 1e-3 * np.sin(2 * np.pi * 2.0 * t)
    pieces = an5.probe_wave_pieces(t, h)
    amp = an5.probe_wave_amplitudes(t, h)
    assert len(pieces) == amp.size == 4  # upward crossings of the mean at 0.5, 1, ..., 2.5 s: 4 complete waves
    np.testing.assert_array_equal(amp, [h[a:b].max() - h[a:b].min() for a, b in pieces])


def _table(rows):
    """A coupling_comparison-shaped frame with the given (run, quantity, effective, local) rows."""
    import pandas as pd

    cols = ["run", "quantity", "effective", "local", "effective (10 000 cells)", "local (10 000 cells)",
            "inviscid travelling wave (effective)", "experiment", "note"]
    return pd.DataFrame([{**dict.fromkeys(cols, ""), "run": r, "quantity": q, "effective": e, "local": lo}
                         for r, q, e, lo in rows], columns=cols)


def test_with_thesis_grid_matches_rows_by_run_and_quantity():
    """The 50 000-cell columns come from the summary row of the same run and quantity, as written
    (strings, trailing zeros kept); a row the summary lacks gets empty cells; they follow the
    other grids' columns; no summary: empty columns."""
    df = _table([("a01", "wave speed [m/s]", "0.5421", "0.5390"), ("a01", "max phi", "1.0000", "0.9000"),
                 ("a05", "wave speed [m/s]", "0.5500", "0.5400")])
    summ = _table([("a05", "wave speed [m/s]", "0.5510", "0.5420"), ("a01", "wave speed [m/s]", "0.5430", "0.5400")])
    out = an5.with_thesis_grid(df, (summ.astype(str), {}))
    assert list(out["effective (50 000 cells)"]) == ["0.5430", "", "0.5510"]
    assert list(out["local (50 000 cells)"]) == ["0.5400", "", "0.5420"]
    cols = list(out.columns)
    assert cols.index("effective (50 000 cells)") == cols.index("local (10 000 cells)") + 1
    assert cols.index("local (50 000 cells)") == cols.index("effective (50 000 cells)") + 1
    assert list(out["effective"]) == list(df["effective"])  # the default grid's own values untouched
    empty = an5.with_thesis_grid(df, None)
    assert set(empty["effective (50 000 cells)"]) == {""} and set(empty["local (50 000 cells)"]) == {""}


def test_coupling_summary_refuses_another_resolution_and_missing_runs(tmp_path, monkeypatch):
    """Only the thesis resolution is summarised (one line naming --config); at it, with no complete
    pair under results/, the error names the command that makes them; nothing is written."""
    from thesislib import results
    from thesislib.config import load_config
    from thesislib.paths import repo_root

    out = tmp_path / "ch05_coupling_comparison.csv"
    default = load_config([str(repo_root() / "config/config.yaml")])
    with pytest.raises(ValueError, match=r"--config must be the thesis resolution .* this one is 'default'"):
        an5.save_coupling_summary(default, ["config/config.yaml"], out)
    paper = load_config([str(repo_root() / "config/config.yaml"), str(repo_root() / "config/paper.yaml")])
    monkeypatch.setattr(results, "result_path", lambda c, m, r, relative=False: tmp_path / f"{r}.nc")
    (tmp_path / "a01.nc").write_text("only one of the pair")
    with pytest.raises(results.MissingResultError, match="no complete pair.*snakemake results/ch05"):
        an5.save_coupling_summary(paper, ["config/config.yaml", "config/paper.yaml"], out)
    assert not out.exists()


def test_coupling_summary_grows_pair_by_pair(tmp_path, monkeypatch):
    """A pair summarised now replaces its committed rows; the committed rows of the other pairs are
    kept with their header entries (made_by, grids, wall_s), in the order of COUPLED_RUNS, and
    ``missing`` lists the pairs with no row.  The measurements are stubbed: this tests the book-keeping."""
    from thesislib import reproduced, results
    from thesislib.config import load_config
    from thesislib.paths import repo_root

    paper = load_config([str(repo_root() / "config/config.yaml"), str(repo_root() / "config/paper.yaml")])
    nx = paper["ch05"]["simulations"]["defaults"]["nx"]
    monkeypatch.setattr(results, "result_path", lambda c, m, r, relative=False: tmp_path / f"{r}.nc")
    monkeypatch.setattr(results, "read_info", lambda p: {"params": {"nx": nx}, "wall_s_total": 10.0})
    monkeypatch.setattr(results, "read_revision", lambda p: f"rev-{p.stem}")
    monkeypatch.setattr(an5, "load_sim", lambda r: {"run": r})
    monkeypatch.setattr(an5, "coupling_comparison", lambda runs: _table(
        [(r, "wave speed [m/s]", f"0.5{i}0", f"0.4{i}0") for i, r in enumerate(an5.COUPLED_RUNS) if r in runs]))
    out = tmp_path / "summary.csv"
    for r in ("a05", "a05_local"):
        (tmp_path / f"{r}.nc").write_text("")
    an5.save_coupling_summary(paper, ["config/config.yaml", "config/paper.yaml"], out)
    df, meta = reproduced.read_summary(out, dtype=str)
    assert list(df["run"]) == ["a05"] and meta["missing"] == ["a01", "random_phi08", "random_phi04"]
    assert meta["grids"] == {"a05": f"nx = {nx}", "a05_local": f"nx = {nx}"}
    for r in ("a05", "a05_local"):
        (tmp_path / f"{r}.nc").unlink()
    for r in ("a01", "a01_local", "random_phi04", "random_phi04_local"):
        (tmp_path / f"{r}.nc").write_text("")
    an5.save_coupling_summary(paper, ["config/config.yaml", "config/paper.yaml"], out)
    df, meta = reproduced.read_summary(out, dtype=str)
    assert list(df["run"]) == ["a01", "a05", "random_phi04"]
    assert list(df["effective"]) == ["0.500", "0.510", "0.530"]  # the kept row (a05) as written, trailing zero too
    assert list(meta["made_by"]) == ["a01", "a01_local", "a05", "a05_local", "random_phi04", "random_phi04_local"]
    assert meta["made_by"]["a05_local"] == "rev-a05_local" and meta["wall_s_total"] == 60.0
    assert meta["missing"] == ["random_phi08"] and meta["resolution"] == "paper" and meta["chapter"] == "ch05"


def test_the_coupling_table_inputs_at_every_resolution():
    """The table reads the committed thesis-grid summary at any resolution but the thesis's own, the
    small CI configuration's ``resolution: test`` included (no error), and its eight runs always."""
    from thesislib import tables
    from thesislib.paths import repo_root

    inputs = tables.get("ch05", "coupling_comparison").func.inputs
    have = (repo_root() / an5.COUPLING_SUMMARY).exists()
    for res, reads in (("default", have), ("test", have), ("grid2x", have), ("paper", False)):
        got = inputs({"resolution": res})
        assert len([p for p in got if p.startswith("results/ch05/rollwaves1d/")]) == 8
        assert (an5.COUPLING_SUMMARY.as_posix() in got) == reads, res
    assert not an5.is_thesis_resolution(None) and an5.is_thesis_resolution({"resolution": "paper"})
