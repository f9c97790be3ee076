"""Regression case of the erosion-deposition regime: the 1-D analogue of the Q_M = 16 g/s run
(thesislib.analysis.face_rules.line_run) under each face-rule scheme.

These are REGRESSION VALUES, not physical reference values: the numbers below were produced by
this code (commit dfa3df7, thesislib.analysis.face_rules.line_table((1e-2,))) on the grid
named here, dx = 1 cm (250 cells on 2.5 m), t = 0-200 s, measured at x = 1.25 m over 100-200 s
with thesislib.analysis.ch03.wave_period.  They record which wave state each scheme reaches, so
that a change of the face speeds (numerics.core.face_speeds) or of anything else in the 1-D
kernels cannot move it silently.  The physics behind them (module doc of analysis.face_rules):
the basal law of sand at 32 deg (ch. 3 eqs 2.7-2.12) with nu of eq. 2.15, the y = 0 section of the
inflow of eq. 4.6 carrying q = 1e-4 m^2/s (the 2-D run's centre-line flux), from an empty line.
On this coarse grid every scheme reaches periodic erosion-deposition waves; the rules lengthen the
period by 5-8 % (1.74 s against 1.61-1.65 s).  The converged values (dx = 2.5, 1.25, 0.625 mm)
are in table ch03/face_rules_1d and the chapter-3 notebook.

Tolerances: the period to 1 % (the spread of the individual intervals is 0.1-0.6 %; the rules
move it by 5-8 %), the wave count to +-1, deposit and crest to 0.05 mm (about 1 % of each).
"""

from __future__ import annotations

import pytest

from thesislib.analysis import face_rules as fr_an

# scheme -> (period [s], number of intervals, deposit [mm], crest [mm]) at dx = 1 cm (see the docstring)
REGRESSION_1CM = {
    "rules": (1.7405, 57, 6.41, 8.29),
    "slowoff": (1.6407, 60, 6.45, 8.31),
    "heldoff": (1.6125, 61, 6.41, 8.28),
    "kt": (1.6523, 60, 6.41, 8.27),
}


@pytest.fixture(scope="module")
def runs():
    return {sc: fr_an.line_measure(fr_an.line_run(1e-2, sc)) for sc in fr_an.SCHEMES}


@pytest.mark.parametrize("scheme", list(REGRESSION_1CM))
def test_wave_state_of_each_scheme(runs, scheme):
    period, n, deposit, crest = REGRESSION_1CM[scheme]
    m = runs[scheme]
    assert m["period_s"] == pytest.approx(period, rel=0.01)
    assert m["period_std_s"] < 0.01 * m["period_s"]  # periodic waves, not an irregular state
    assert abs(m["n_waves"] - n) <= 1
    assert m["deposit_m"] * 1e3 == pytest.approx(deposit, abs=0.05)
    assert m["crest_m"] * 1e3 == pytest.approx(crest, abs=0.05)
    assert 65.0 < m["arrival_s"] < 80.0  # the front reaches the probe before the window opens


def test_the_rules_select_a_longer_period(runs):
    """The held-face and slow-face rules together lengthen the period beyond the spread of the
    other three schemes (the scheme dependence the study documents)."""
    others = [runs[s]["period_s"] for s in ("slowoff", "heldoff", "kt")]
    assert runs["rules"]["period_s"] > 1.04 * max(others)


def test_line_run_refuses_an_unknown_scheme_or_grid():
    with pytest.raises(ValueError, match="scheme must be one of"):
        fr_an.line_run(1e-2, "upwind")
    with pytest.raises(ValueError, match="dx must divide"):
        fr_an.line_run(0.3)


def test_study_rows_take_the_committed_summary_for_runs_not_made_here(tmp_path, monkeypatch):
    """study_rows: a run of the config without a result comes from the committed summary (column
    source), and comparison_rows turns the qm16 and qm85 rows into table rows per scheme."""
    import pandas as pd

    from thesislib import paths

    monkeypatch.setattr(paths, "repo_root", lambda: tmp_path)
    monkeypatch.setattr(fr_an, "load_run", lambda name: (_ for _ in ()).throw(fr_an.results.MissingResultError(name)))
    rows = pd.DataFrame([
        {"run": "ss_qm16_kt_default", "base": "qm16", "scheme": "kt", "label": fr_an.SCHEME_LABELS["kt"],
         "grid": "default", "nx": 250, "ny": 75, "period_s": 4.2, "period_std_s": 0.02, "n_waves": 23,
         "deposit_mm": 5.0, "crest_mm": 7.0, "arrival_s": 88.0},
        {"run": "ss_qm85_rules_default", "base": "qm85", "scheme": "rules", "label": fr_an.SCHEME_LABELS["rules"],
         "grid": "default", "nx": 250, "ny": 75, "H_mm": 7.9, "W_cm": 11.6, "W10_cm": 11.57, "W_bvp_cm": 12.17,
         "creep_pct": 0.0, "moving_cells": 0, "dh_dt_um_s": 0.0}])
    path = fr_an.save_summary(rows, fr_an.STUDY_SUMMARY, "test summary", commit="abc")
    assert path.read_text().startswith("# test summary\n# commit abc")
    cfg = {"ch03": {"simulations": {"runs": {"qm16": {}, "qm85": {}}},
                    "scheme_study": {"schemes": {"kt": {}, "rules": {}}, "base": {"qm16": {}, "qm85": {}},
                                     "grid_sizes": {"default": [250, 75]},
                                     "grids": {"default": {"qm16": ["kt"], "qm85": ["rules"]}}}}}
    df = fr_an.study_rows(cfg)
    assert list(df["run"]) == ["ss_qm16_kt_default", "ss_qm85_rules_default"]
    assert set(df["source"]) == {str(fr_an.STUDY_SUMMARY)}
    cmp = fr_an.comparison_rows(cfg)
    assert [r["run"] for r in cmp] == ["ss_qm16_kt_default"] * 2 + ["ss_qm85_rules_default"]
    assert cmp[0]["computed"] == 4.2 and cmp[0]["reference value"] == pytest.approx(11.5, abs=0.5)
    assert cmp[2]["computed"] == 0.0 and cmp[2]["grid"] == "250 x 75"


def test_the_tables_list_the_committed_summaries_they_read(tmp_path, monkeypatch):
    """Tables ch03/scheme_study, ch03/simulation_comparison and ch03/face_rules_1d name the committed
    summaries they read as inputs, so that Snakemake remakes them when one changes; not when the
    summary is absent, and the 1-D table not when the config runs the 1-D study itself."""
    from thesislib import paths, tables

    study, line = tables.get("ch03", "scheme_study").func, tables.get("ch03", "face_rules_1d").func
    cfg = paths.load_config()  # the repository's, whose committed summaries exist
    assert str(fr_an.STUDY_SUMMARY) in study.inputs(cfg)
    assert str(fr_an.STUDY_SUMMARY) in tables.get("ch03", "simulation_comparison").func.inputs(cfg)
    assert line.inputs(cfg) == [str(fr_an.LINE_SUMMARY)]
    assert line.inputs({"ch03": {"scheme_study": {"line_dx_mm": [2.5]}}}) == []
    monkeypatch.setattr(paths, "repo_root", lambda: tmp_path)  # a tree without the summaries
    assert fr_an.summary_inputs() == [] and line.inputs({"ch03": {"scheme_study": {"grids": {}}}}) == []


def test_scheme_effects_are_the_factorial_main_effects():
    """scheme_effects on exact data: period = p0 + a*held + b*slow + c*held*slow per grid gives
    rules - kt = a + b + c and the main effects a + c/2 and b + c/2 (the mean change when a rule is
    switched on, the other on or off); the gap ratio is |rules - kt| over that of the coarser grid;
    a grid with only two schemes has no main effects."""
    import pandas as pd

    a, b, c, p0 = 0.4, 0.05, -0.02, 4.2
    rows = []
    for nx, ny, scale in ((250, 75, 1.0), (500, 150, 0.5)):
        for sc, (held, slow) in fr_an.SCHEMES.items():
            rows.append({"scheme": sc, "nx": nx, "ny": ny, "deposit_mm": 5.0 + 0.1 * held,
                         "period_s": p0 + scale * (a * held + b * slow + c * held * slow)})
    rows.append({"scheme": "rules", "nx": 1000, "ny": 300, "period_s": p0 + 0.1, "deposit_mm": 5.0})
    rows.append({"scheme": "kt", "nx": 1000, "ny": 300, "period_s": p0, "deposit_mm": 5.0})
    out = fr_an.scheme_effects(pd.DataFrame(rows), "nx", "2-D")
    per = out[out["quantity"] == "period [s]"].set_index("grid")
    assert list(per.index) == ["250 x 75", "500 x 150", "1000 x 300"]
    assert per.loc["500 x 150", "case"] == "2-D, 500 x 150, period" and out["case"].is_unique
    assert per.loc["250 x 75", "rules - kt"] == pytest.approx(a + b + c)
    assert per.loc["250 x 75", "held effect"] == pytest.approx(a + c / 2)
    assert per.loc["250 x 75", "slow effect"] == pytest.approx(b + c / 2)
    assert per.loc["500 x 150", "held effect"] == pytest.approx((a + c / 2) / 2)
    assert per.loc["500 x 150", "gap ratio"] == pytest.approx(0.5)
    assert per.loc["1000 x 300", "gap ratio"] == pytest.approx(0.1 / (0.5 * (a + b + c)))
    assert per["gap ratio"].isna().iloc[0] and per["held effect"].isna().iloc[2]
    assert per.loc["250 x 75", "min"] == pytest.approx(p0)
    assert per.loc["250 x 75", "max"] == pytest.approx(p0 + a + b + c)
    dep = out[out["quantity"] == "deposit [mm]"].set_index("grid")
    assert dep.loc["250 x 75", "held effect"] == pytest.approx(0.1)
    assert dep.loc["250 x 75", "slow effect"] == pytest.approx(0.0, abs=1e-12)
    assert "crest [mm]" not in set(out["quantity"])  # no crest column: no crest rows


def test_scheme_note_gives_the_rules_effect_on_the_run_grid():
    """The qm16 comparison rows quote the face rules' effect on their own grid: the range over the
    schemes run there and both rules minus standard KT; nothing for a grid the study has not run."""
    import pandas as pd

    rows = pd.DataFrame([{"base": "qm16", "scheme": "rules", "nx": 250, "ny": 75, "period_s": 4.66, "deposit_mm": 5.57},
                         {"base": "qm16", "scheme": "kt", "nx": 250, "ny": 75, "period_s": 4.22, "deposit_mm": 5.03},
                         {"base": "qm85", "scheme": "kt", "nx": 250, "ny": 75, "H_mm": 7.9}])
    eff = fr_an.qm16_effects(rows)
    note = fr_an.scheme_note(250, "period", eff)
    assert "4.22-4.66 s over 2 schemes" in note and "standard KT +0.44 s" in note
    dep = fr_an.scheme_note(250, "deposit", eff)
    assert "5.03-5.57 mm" in dep and "+0.54 mm" in dep
    assert fr_an.scheme_note(1000, "period", eff) == "" and fr_an.scheme_note(250, "period", pd.DataFrame()) == ""
    # a grid with one scheme run: its value, no range over schemes and no rules-minus-KT difference
    one = fr_an.qm16_effects(pd.DataFrame([{"base": "qm16", "scheme": "kt", "nx": 1000, "ny": 300, "period_s": 4.2,
                                            "deposit_mm": 5.4}]))
    assert one["spread_pct"].isna().all() and (one["min"] == one["max"]).all()  # no spread over one scheme
    only = fr_an.scheme_note(1000, "period", one)
    assert "only both off (standard KT) run, 4.20 s" in only and "over" not in only and "nan" not in only
    # two schemes without both rules and KT: the range, no difference
    two = fr_an.qm16_effects(pd.DataFrame([{"base": "qm16", "scheme": s, "nx": 500, "ny": 150, "period_s": p,
                                            "deposit_mm": 5.4} for s, p in (("rules", 4.35), ("slowoff", 4.34))]))
    pair = fr_an.scheme_note(500, "period", two)
    assert "4.34-4.35 s over 2 schemes" in pair and "standard KT" not in pair and "nan" not in pair
    table = pd.DataFrame([
        {"quantity": "erosion-deposition wave period [s], x = 1.25 m, y = 0", "run": "qm16", "grid": "250 x 75",
         "note": "median"},
        {"quantity": "deposit (trough) thickness between waves [mm], after 150 s", "run": "qm16",
         "grid": "250 x 75", "note": "p10"},
        {"quantity": "front arrival at x = 1.25 m, y = 0 [s]", "run": "qm16", "grid": "250 x 75", "note": "a"},
        {"quantity": "erosion-deposition wave period [s], x = 1.25 m, y = 0", "run": "qm16", "grid": "1000 x 300",
         "note": "fine"}])
    noted = fr_an.with_scheme_notes(table, rows)
    assert noted["note"].tolist() == ["median" + note, "p10" + dep, "a", "fine"]
    # with the thesis grid's study runs: the default-grid rows also quote the rules' effect there (for
    # their thesis-grid column), the thesis-grid row only once
    with_thesis = pd.concat([rows, pd.DataFrame([
        {"base": "qm16", "scheme": "rules", "nx": 1000, "ny": 300, "period_s": 4.29, "deposit_mm": 5.55},
        {"base": "qm16", "scheme": "kt", "nx": 1000, "ny": 300, "period_s": 4.26, "deposit_mm": 5.48}])])
    fine = fr_an.qm16_effects(with_thesis)
    both = fr_an.with_scheme_notes(table, with_thesis, thesis_nx=1000)
    thesis = fr_an.scheme_note(1000, "period", fine, where="the thesis grid, column computed (thesis grid)")
    assert "scheme study on the thesis grid" in thesis and "4.26-4.29 s over 2 schemes" in thesis
    assert "standard KT +0.03 s" in thesis
    assert both["note"].tolist() == ["median" + note + thesis, "p10" + dep + fr_an.scheme_note(
        1000, "deposit", fine, where="the thesis grid, column computed (thesis grid)"), "a", "fine" + fr_an.scheme_note(
        1000, "period", fine)]
    assert fr_an.thesis_nx({"ch03": {"scheme_study": {"grid_sizes": {"thesis": [1000, 300]}}}}) == 1000


def test_the_study_summary_grows_grid_by_grid_and_keeps_each_rows_revision(tmp_path, monkeypatch):
    """save_study_summary (thesislib summarise scheme_study): rows of runs present under results/ are
    written with the revision in their result file, rows carried over from the committed summary keep
    theirs (from an older text header too), and a second pass keeps both; no result: one clear error."""
    import pandas as pd

    from thesislib import paths, reproduced

    monkeypatch.setattr(paths, "repo_root", lambda: tmp_path)
    monkeypatch.setattr(fr_an.results, "read_revision", lambda path: "rev_new")
    monkeypatch.setattr(fr_an.results, "git_revision", lambda ignore=(): "rev_head")
    base = {"base": "qm16", "label": "x", "nx": 500, "ny": 150, "period_s": 4.3, "deposit_mm": 5.5}
    old = pd.DataFrame([{"run": "ss_a", "scheme": "rules", "grid": "2x", **base},
                        {"run": "ss_b", "scheme": "kt", "grid": "2x", **base, "period_s": 4.2}])
    fr_an.save_summary(old, fr_an.STUDY_SUMMARY, "older summary", commit="abc1234")
    rows = [{"run": "ss_a", "scheme": "rules", "grid": "2x", **base, "period_s": 4.35, "source": "results/"},
            {"run": "ss_b", "scheme": "kt", "grid": "2x", **base, "period_s": 4.2, "source": str(fr_an.STUDY_SUMMARY)}]
    monkeypatch.setattr(fr_an, "study_rows", lambda config=None: pd.DataFrame(rows))
    out = tmp_path / fr_an.STUDY_SUMMARY
    # the config's study has a third run, not made yet: listed under `missing`
    names = {"ss_a": ("qm16", "rules", "2x"), "ss_b": ("qm16", "kt", "2x"), "ss_c": ("qm16", "kt", "thesis")}
    monkeypatch.setattr(fr_an, "study_names", lambda config=None: names)
    fr_an.save_study_summary({}, ["config/config.yaml"], out)
    df, meta = reproduced.read_summary(out)
    assert meta["missing"] == ["ss_c"]
    assert meta["made_by"] == {"ss_a": "rev_new", "ss_b": "abc1234"}
    assert meta["git_revision"] == "rev_head" and meta["grids"]["ss_a"] == "500 x 150"
    assert list(df["period_s"]) == [4.35, 4.2] and "source" not in df
    rows[0]["source"] = str(fr_an.STUDY_SUMMARY)  # a second pass: both carried over
    rows[1]["source"] = "results/"
    names.pop("ss_c")  # every run of the study has a row: no `missing` entry
    fr_an.save_study_summary({}, ["config/config.yaml"], out)
    assert reproduced.read_summary(out)[1]["made_by"] == {"ss_a": "rev_new", "ss_b": "rev_new"}
    assert "missing" not in reproduced.read_summary(out)[1]
    monkeypatch.setattr(fr_an, "study_rows", lambda config=None: pd.DataFrame(rows).assign(source="x"))
    with pytest.raises(fr_an.results.MissingResultError, match="no scheme-study result"):
        fr_an.save_study_summary({}, [], out)


def test_summarise_scheme_study_refuses_another_path(tmp_path, capsys):
    """`thesislib summarise scheme_study` writes only the study's own summary path: one clear line."""
    from thesislib import cli

    rc = cli.main(["summarise", "scheme_study", "--out", str(tmp_path / "summary.csv")])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and str(fr_an.STUDY_SUMMARY) in err[0]
    assert not (tmp_path / "summary.csv").exists()


def test_the_line_summary_records_what_made_it_and_reads_back(tmp_path, monkeypatch, capsys):
    """save_line_summary (thesislib summarise face_rules_1d): the rows of line_table on the config's dx,
    with the revision, numerics hash, configs and dx in the header; line_study and line_rows read it back
    (the header lines only); a config without line_dx_mm: one clear line, nothing written."""
    import pandas as pd

    from thesislib import cli, paths, reproduced

    monkeypatch.setattr(paths, "repo_root", lambda: tmp_path)
    monkeypatch.setattr(fr_an.results, "git_revision", lambda ignore=(): "rev_head")
    seen = {}

    def fake_table(dxs):
        seen["dxs"] = dxs
        return pd.DataFrame([{"case": "rules 2.5 mm", "scheme": "rules", "label": "a # b", "dx_mm": 2.5,
                              "period_s": 1.5, "wall_s": 1.0}])

    monkeypatch.setattr(fr_an, "line_table", fake_table)
    out = tmp_path / fr_an.LINE_SUMMARY
    cfg = {"ch03": {"scheme_study": {"line_dx_mm": [2.5, 1.25]}}}
    fr_an.save_line_summary(cfg, ["config/config.yaml"], out)
    assert seen["dxs"] == (2.5e-3, 1.25e-3)
    df, meta = reproduced.read_summary(out)
    assert meta["git_revision"] == "rev_head" and meta["dx_mm"] == [2.5, 1.25]
    assert meta["numerics_hash"] == reproduced.numerics_hash() and meta["remake"] == fr_an.LINE_REMAKE
    assert df["label"].tolist() == ["a # b"] and df["period_s"].tolist() == [1.5]
    got = fr_an.line_study({"ch03": {"scheme_study": {"grids": {}}}})  # a config without line_dx_mm
    assert got["label"].tolist() == ["a # b"] and got["source"].tolist() == [str(fr_an.LINE_SUMMARY)]
    rows, src = fr_an.line_rows()
    assert src == str(fr_an.LINE_SUMMARY) and rows["period_s"].tolist() == [1.5]
    out.unlink()
    plain = tmp_path / "plain.yaml"
    plain.write_text("ch03:\n  scheme_study:\n    grids: {}\n")
    rc = cli.main(["summarise", "face_rules_1d", "--out", str(out), "--config", str(plain)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "line_dx_mm" in err[0] and not out.exists()
