"""The committed summaries of other resolutions (thesislib.reproduced) and the convergence tables."""

import math
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from thesislib import cli, reproduced, simulate

ROOT = Path(__file__).resolve().parents[1]


def test_committed_summaries_are_not_stale():
    """Every summary under reproduced/ was made by the numerics sources of this commit, or by sources
    declared, with evidence, to give the same results (reproduced/numerics_equivalence.json); when
    this fails, remake the summary with the command in its header (``remake``) and commit it."""
    found = sorted((ROOT / "reproduced").glob("*/*_comparison.csv"))
    assert found, "no committed summary under reproduced/"
    for p in found:
        _, meta = reproduced.read_summary(p)
        assert not reproduced.is_stale(meta, ROOT), (
            f"{p.relative_to(ROOT)} is stale (the numerics changed since it was made): {meta['remake']}")
        assert meta["resolution"] == p.parent.name and meta["chapter"] == p.name.split("_")[0]
        for key in ("git_revision", "configs", "grids", "wall_s", "wall_s_total"):
            assert key in meta, (p, key)


def test_committed_study_summaries_are_not_stale():
    """The committed summaries of the studies beyond the thesis (the chapter-3 face-rule study, the
    chapter-4 2-D cone study) were made, or summarised, by the numerics sources of this commit; when
    this fails, remake the study with the command in its header (``remake``)."""
    from thesislib.analysis import ch04_cone2d, face_rules

    for rel in (face_rules.STUDY_SUMMARY, ch04_cone2d.STUDY_SUMMARY):
        _, meta = reproduced.read_summary(ROOT / rel)
        assert not reproduced.is_stale(meta, ROOT), f"{rel} is stale (the numerics changed since): {meta['remake']}"
        for key in ("study", "git_revision", "configs", "grids", "wall_s", "remake"):
            assert key in meta, (rel, key)
    # the 1-D analogue of the face-rule study (its runs are made by the summarise command itself)
    _, meta = reproduced.read_summary(ROOT / face_rules.LINE_SUMMARY)
    assert not reproduced.is_stale(meta, ROOT), \
        f"{face_rules.LINE_SUMMARY} is stale (the numerics changed since): {face_rules.LINE_REMAKE}"
    for key in ("study", "git_revision", "configs", "dx_mm", "wall_s", "remake"):
        assert key in meta, (face_rules.LINE_SUMMARY, key)


def test_numerics_hash_changes_with_a_numerics_source(tmp_path):
    for src in reproduced.NUMERICS_SOURCES:
        (tmp_path / src).parent.mkdir(parents=True, exist_ok=True)
        if (ROOT / src).is_dir():
            shutil.copytree(ROOT / src, tmp_path / src, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(ROOT / src, tmp_path / src)
    h0 = reproduced.numerics_hash(tmp_path)
    assert h0 == reproduced.numerics_hash(ROOT)
    meta = {"numerics_hash": h0}
    assert not reproduced.is_stale(meta, tmp_path)
    f = tmp_path / "src/thesislib/numerics/core.py"
    f.write_text(f.read_text() + "\n# a change\n")
    assert reproduced.is_stale(meta, tmp_path)


def _entry(new, old, **kw):
    return {"numerics_hash": new, "same_results_as": old, "revision_before": "abc1234", "change": "a faster kernel",
            "evidence": "compare_revisions.py abc1234: identical", **kw}


def test_a_declared_equivalence_keeps_the_older_summaries_current(tmp_path):
    """reproduced/numerics_equivalence.json: a summary made by numerics hash a stays current under the
    numerics b when b is declared to give a's results (through a chain too, either direction); any
    other hash is stale; an entry without its evidence, or with a malformed hash, is refused."""
    import json

    a, b, c, d = ("a" * 64), ("b" * 64), ("c" * 64), ("d" * 64)
    assert reproduced.numerics_equivalences(tmp_path) == [] and reproduced.numerics_class(a, tmp_path) == {a}
    f = tmp_path / reproduced.EQUIVALENCE_FILE
    f.parent.mkdir(parents=True)
    f.write_text(json.dumps([_entry(b, a), _entry(c, b)]))
    assert reproduced.numerics_class(a, tmp_path) == {a, b, c} == reproduced.numerics_class(c, tmp_path)
    assert reproduced.same_numerics(a, c, tmp_path) and not reproduced.same_numerics(a, d, tmp_path)
    assert not reproduced.same_numerics(None, a, tmp_path)
    for bad, msg in (([_entry(b, a, evidence="")], "entry 0 lacks evidence"),
                     ([_entry(b, "7f3f")], "same_results_as must be a SHA-256"),
                     ({"numerics_hash": b}, "JSON list")):
        f.write_text(json.dumps(bad))
        with pytest.raises(ValueError, match=msg):
            reproduced.numerics_class(a, tmp_path)


def test_the_committed_equivalences_name_this_repository_s_hashes():
    """Every committed declaration links a numerics hash that a committed summary records or that is
    the current one (directly or through the other declarations), and names a revision of this
    repository's history, with its evidence."""
    import subprocess

    entries = reproduced.numerics_equivalences(ROOT)
    recorded = {reproduced.read_summary(p)[1].get("numerics_hash")
                for p in (ROOT / "reproduced").glob("*/*.csv")} | {reproduced.numerics_hash(ROOT)}
    shallow = subprocess.run(["git", "rev-parse", "--is-shallow-repository"], cwd=ROOT, capture_output=True,
                             text=True)
    full_history = shallow.returncode == 0 and shallow.stdout.strip() == "false"
    # linked to one of them directly or through a chain of declarations (one per proven change)
    reachable = set().union(*(reproduced.numerics_class(h, ROOT) for h in recorded))
    for e in entries:
        assert {e["numerics_hash"], e["same_results_as"]} <= reachable, e
        assert "compare_revisions.py" in e["evidence"] and "identical" in e["evidence"]
        if full_history:  # (a source tarball or a shallow clone cannot name old revisions)
            git = subprocess.run(["git", "cat-file", "-t", e["revision_before"]], cwd=ROOT, capture_output=True,
                                 text=True)
            assert git.stdout.strip() == "commit", (e["revision_before"], git.stderr)


def test_summary_round_trip(tmp_path):
    df = pd.DataFrame({"quantity": ["H [mm]", "W [cm]"], "run": ["qm85", "qm85"], "computed": [7.9, 11.6]})
    meta = {"chapter": "ch03", "grids": {"qm85": "1000 x 300"}, "wall_s_total": 12.5}
    p = tmp_path / "ch03_comparison.csv"
    reproduced.write_summary(p, df, meta)
    got, m = reproduced.read_summary(p)
    pd.testing.assert_frame_equal(got, df)
    assert m == meta
    assert p.read_text().startswith("# chapter: ")


@pytest.mark.parametrize("n, p", [((250, 500, 1000), 2.0), ((5000, 10000, 50000), 1.5), ((100, 300, 400), 0.7)])
def test_observed_order_recovers_the_order_of_a_richardson_sequence(n, p):
    f = [3.0 + 40.0 * k ** -p for k in n]
    assert reproduced.observed_order(f, n) == pytest.approx(p, rel=1e-9)


def test_observed_order_is_undefined_for_oscillating_or_unordered_grids():
    assert math.isnan(reproduced.observed_order([1.0, 2.0, 1.5], [1, 2, 4]))  # the differences change sign
    assert math.isnan(reproduced.observed_order([1.0, 1.0, 1.0], [1, 2, 4]))
    assert math.isnan(reproduced.observed_order([1.0, 0.5, 0.25], [4, 2, 8]))


def _fake_summaries(tmp_path, monkeypatch, tables):
    monkeypatch.setattr(reproduced, "repo_root", lambda: tmp_path)
    for res, df in tables.items():
        reproduced.write_summary(reproduced.summary_path(res, "ch03"), df, {"resolution": res})


def _table(values):
    return pd.DataFrame({"quantity": ["H", "W", "T"], "run": ["qm85", "qm85", "qm16"], "computed": values})


def test_thesis_grid_column_matches_rows_by_key(tmp_path, monkeypatch):
    paper = _table([7.91, 12.0, 4.1]).iloc[[2, 0]]  # another order, and one row missing
    _fake_summaries(tmp_path, monkeypatch, {"paper": paper})
    out = reproduced.thesis_grid_column("ch03", _table([7.9, 11.6, 4.7]), {"resolution": "default"})
    np.testing.assert_array_equal(out["computed (thesis grid)"].to_numpy(), [7.91, np.nan, 4.1])
    # at the thesis resolution itself the table is left as it is
    same = reproduced.thesis_grid_column("ch03", _table([1, 2, 3]), {"resolution": "paper"})
    assert list(same.columns) == ["quantity", "run", "computed"]


def test_convergence_rows_give_the_observed_order(tmp_path, monkeypatch):
    n = {"default": 250, "grid2x": 500, "paper": 1000}

    def vals(k):
        return [5.0 + 30.0 * k ** -1.0, 10.0 - 400.0 * k ** -2.0, 4.0]

    _fake_summaries(tmp_path, monkeypatch, {r: _table(vals(n[r])) for r in ("grid2x", "paper")})
    out = reproduced.convergence_rows("ch03", _table(vals(250)), {"resolution": "default"},
                                      grid_cells=lambda res, row: n[res])
    np.testing.assert_allclose(out["computed: observed order"].to_numpy()[:2], [1.0, 2.0], rtol=1e-9)
    assert math.isnan(out["computed: observed order"].to_numpy()[2])  # no change at all: no order
    np.testing.assert_allclose(out["computed [paper]"], vals(1000))
    rel = out["computed: rel. change grid2x -> paper"].to_numpy()
    np.testing.assert_allclose(rel[:2], [(vals(1000)[i] - vals(500)[i]) / abs(vals(500)[i]) for i in range(2)])


def test_convergence_rows_without_summaries_leave_the_other_grids_empty(tmp_path, monkeypatch):
    _fake_summaries(tmp_path, monkeypatch, {})
    out = reproduced.convergence_rows("ch03", _table([1.0, 2.0, 3.0]), {"resolution": "default"},
                                      grid_cells=lambda res, row: 1)
    assert out["computed [grid2x]"].isna().all() and out["computed [paper]"].isna().all()
    np.testing.assert_array_equal(out["computed [default]"], [1.0, 2.0, 3.0])


def test_grid_cells_read_the_resolution_configs():
    row = pd.Series({"run": "qm85"})
    assert [reproduced.grid_cells("ch03", r, row) for r in reproduced.RESOLUTIONS] == [250, 500, 1000]
    assert [reproduced.grid_cells("ch05", r, pd.Series({"run": "a01"})) for r in reproduced.RESOLUTIONS] == \
        [5000, 10000, 50000]
    assert reproduced.grid_cells("ch03", "paper", pd.Series({"run": "no_such_run"})) is None


def test_summarise_refuses_the_default_resolution(tmp_path, capsys):
    rc = cli.main(["summarise", "ch03", "--config", str(ROOT / "config/config.yaml"),
                   "--out", str(tmp_path / "reproduced/paper/ch03_comparison.csv")])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "resolution" in err[0] and "default" in err[0]
    assert not (tmp_path / "reproduced").exists()


def test_a_bad_resolution_is_one_clear_error():
    with pytest.raises(ValueError, match="resolution must be one of default, grid2x, paper"):
        reproduced.resolution_of({"resolution": "thesis"})


def test_comparable_value_reads_a_mean_with_its_spread():
    # chapter 5's random-forcing speeds are written "mean +- spread (n waves)": the mean is compared
    assert reproduced.comparable_value("0.494 +- 0.032 (39 waves)") == 0.494
    assert reproduced.comparable_value("-1.5e-3 ± 2e-4") == -1.5e-3
    assert reproduced.comparable_value(0.25) == 0.25 and reproduced.comparable_value("4.317") == 4.317
    for text in ("(input)", "~0.2", "", None):
        assert math.isnan(reproduced.comparable_value(text))


def test_summary_record_names_the_revision_of_each_run_and_of_the_summariser(monkeypatch):
    """A summary may be written by a later commit than the one that ran its results (same numerics):
    the header keeps both, the runs' revisions under made_by."""
    from thesislib import results

    monkeypatch.setattr(results, "git_revision", lambda ignore=(): "rev_summariser")
    runs = {"a01": {"params": {"nx": 50000}, "wall_s_total": 10.0},
            "a05": {"params": {"nx": 50000}, "wall_s_this_session": 5.0}}
    meta = reproduced.summary_record("ch05", {"resolution": "paper"}, ["config/paper.yaml"], runs,
                                     {"a01": "rev_a", "a05": "rev_b"})
    assert meta["git_revision"] == "rev_summariser" and meta["made_by"] == {"a01": "rev_a", "a05": "rev_b"}
    assert meta["grids"] == {"a01": "nx = 50000", "a05": "nx = 50000"} and meta["wall_s_total"] == 15.0
    assert "made_by" not in reproduced.summary_record("ch05", {"resolution": "paper"}, [], runs)


def _rows(runs, value):
    return pd.DataFrame([{"run": r, "quantity": q, "PDE": value} for r in runs for q in ("speed", "length")])


def test_a_summary_grows_run_by_run(monkeypatch):
    """merge_runs (thesislib summarise --partial): the runs summarised now replace their committed rows,
    the other committed runs keep theirs with their revision, grid and wall time, rows follow the
    chapter's run order, and runs in neither are listed as missing."""
    monkeypatch.setattr(reproduced, "numerics_hash", lambda root=None: "h1")
    order = ("a01", "a05", "random_phi08", "random_phi04")
    meta_now = {"git_revision": "rev2", "numerics_hash": "h1", "made_by": {"a05": "rev2"},
                "grids": {"a05": "nx = 50000"}, "wall_s": {"a05": 30.0}, "wall_s_total": 30.0}
    old = (_rows(["random_phi04", "a05"], "old"),
           {"git_revision": "rev1", "numerics_hash": "h1", "grids": {"a05": "nx = 50000", "random_phi04": "nx = 50000"},
            "wall_s": {"a05": 10.0, "random_phi04": 20.0}})
    df, meta = reproduced.merge_runs(_rows(["a05"], "new"), meta_now, old, order)
    assert df["run"].tolist() == ["a05", "a05", "random_phi04", "random_phi04"]
    assert df["PDE"].tolist() == ["new", "new", "old", "old"]
    assert meta["made_by"] == {"a05": "rev2", "random_phi04": "rev1"}
    assert meta["wall_s"] == {"a05": 30.0, "random_phi04": 20.0} and meta["wall_s_total"] == 50.0
    assert meta["missing"] == ["a01", "random_phi08"] and meta["git_revision"] == "rev2"
    # the first sitting: no committed summary
    df, meta = reproduced.merge_runs(_rows(["a05"], "new"), meta_now, None, order)
    assert df["run"].tolist() == ["a05", "a05"] and meta["missing"] == ["a01", "random_phi08", "random_phi04"]
    # complete: nothing missing
    full = {**meta_now, "grids": {r: "" for r in order}, "wall_s": {r: 1.0 for r in order}}
    _, meta = reproduced.merge_runs(_rows(order, "new"), full, old, order)
    assert "missing" not in meta
    # committed rows of other numerics cannot be kept
    stale = (old[0], {**old[1], "numerics_hash": "h0"})
    with pytest.raises(ValueError, match="stale"):
        reproduced.merge_runs(_rows(["a05"], "new"), meta_now, stale, order)


def test_a_result_on_another_grid_is_refused():
    reproduced.check_grid("a01", {"params": {"nx": 50000}}, {"nx": 50000, "A": 0.1})
    with pytest.raises(ValueError, match=r"'a01'.*nx = 5000 \(config: 50000\)"):
        reproduced.check_grid("a01", {"params": {"nx": 5000}}, {"nx": 50000})


def test_summarise_partial_is_refused_for_chapter_4(tmp_path, capsys):
    from thesislib import cli

    out = tmp_path / "reproduced/paper/ch04_comparison.csv"
    rc = cli.main(["summarise", "ch04", "--partial", "--config", str(ROOT / "config/config.yaml"),
                   str(ROOT / "config/paper.yaml"), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "--partial" in err[0] and not out.exists()


def test_committed_summaries_name_each_resolution(tmp_path, monkeypatch):
    _fake_summaries(tmp_path, monkeypatch, {"paper": _table([1.0, 2.0, 3.0])})
    (tmp_path / "reproduced/paper/ch03_comparison.csv").write_text(
        '# git_revision: "abcdef0123"\n' + _table([1.0, 2.0, 3.0]).to_csv(index=False))
    got = reproduced.committed_summaries("ch03")
    assert [line for line, _ in got] == ["no committed grid2x summary of chapter 3 yet",
                                        "paper (reproduced/paper/ch03_comparison.csv, made by abcdef0):"]
    assert got[0][1] is None and got[1][1]["computed"].tolist() == [1.0, 2.0, 3.0]


def test_paper_runs_reads_each_runs_wall_time_from_the_summary_of_its_model(tmp_path):
    """Table summary/paper_runs: a run's grid, wall time and revision come from the first committed
    summary of its own model that records it (the chapter comparison before a study beyond the thesis;
    a 2-D cone run and an axisymmetric one of the same name are told apart by the header's ``model``);
    a run listed as missing is 'not made yet', one no summary keeps 'not summarised'."""
    d = tmp_path / "reproduced" / "paper"
    d.mkdir(parents=True)
    reproduced.write_summary(d / "ch05_comparison.csv", pd.DataFrame({"run": ["a01"]}),
                             {"chapter": "ch05", "grids": {"a01": "nx = 50000"}, "wall_s": {"a01": 60.0},
                              "made_by": {"a01": "abcdef0123"}})
    reproduced.write_summary(d / "ch05_coupling_comparison.csv", pd.DataFrame({"run": ["a01"]}),
                             {"chapter": "ch05", "model": "rollwaves1d", "git_revision": "1234567890",
                              "grids": {"a01": "nx = 50000", "a01_local": "nx = 50000"},
                              "wall_s": {"a01": 30.0, "a01_local": 90.0}, "missing": ["a05"]})
    reproduced.write_summary(d / "ch04_cone2d_comparison.csv", pd.DataFrame({"run": ["q37"]}),
                             {"chapter": "ch04", "model": "cone2d", "grids": {"q37": "508 x 768"},
                              "wall_s": {"q37": 1500.0}, "made_by": {"q37": "fedcba9876"}, "missing": ["q10"]})
    cfg = {"ch04": {"simulations": {"runs": {"q37": {}}}, "simulations_cone2d": {"runs": {"q37": {}, "q10": {}}}},
           "ch05": {"simulations": {"runs": {"a01": {}, "a01_local": {}, "a05_local": {}, "x": {}}}}}
    df = reproduced.paper_runs(cfg, root=tmp_path).set_index(["model", "run"])
    assert df.loc[("rollwaves1d", "a01"), "wall_s"] == 60.0  # the chapter summary's, not the twin's re-run
    assert df.loc[("rollwaves1d", "a01"), "made_by"] == "abcdef0"
    assert df.loc[("rollwaves1d", "a01_local"), "made_by"] == "1234567"  # falls back to git_revision
    assert df.loc[("rollwaves1d", "a01_local"), "summary"] == "reproduced/paper/ch05_coupling_comparison.csv"
    assert df.loc[("cone2d", "q37"), "wall_s"] == 1500.0 and df.loc[("cone2d", "q37"), "grid"] == "508 x 768"
    assert math.isnan(df.loc[("cone", "q37"), "wall_s"]) and df.loc[("cone", "q37"), "status"] == "not summarised"
    assert df.loc[("cone2d", "q10"), "status"] == "not made yet"
    assert df.loc[("rollwaves1d", "a05_local"), "status"] == "not made yet"  # a missing pair: both its runs
    assert df.loc[("rollwaves1d", "x"), "status"] == "not summarised"
    assert list(df.reset_index()["chapter"]) == ["ch04"] * 3 + ["ch05"] * 4


def test_the_paper_runs_table_totals_the_committed_wall_times():
    """The totals of table summary/paper_runs are the sums of the wall times in the committed headers
    (read here directly), and every simulation of config/paper.yaml has a row."""
    from thesislib import tables

    df = tables.get("summary", "paper_runs").func()
    runs = df[~df["chapter"].str.startswith(("chapter", "all"))]
    assert len(runs) == len(simulate.simulations(reproduced.resolution_config("paper")))
    total = float(runs["wall time [s]"].sum())  # (NaN, the runs not measured, skipped)
    seen = {}
    for p in reproduced.paper_summary_files(ROOT):
        meta = reproduced.read_summary(p)[1]
        model = meta.get("model") or reproduced.MODEL_OF[meta["chapter"]]
        for r, w in meta["wall_s"].items():
            seen.setdefault((model, r), w)
    want = sum(seen.values())
    assert df.set_index("chapter").loc["all", "wall time [s]"] == pytest.approx(want, abs=0.1 * len(seen))
    assert total == pytest.approx(want, abs=0.1 * len(seen))
