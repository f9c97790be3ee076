"""Chapter 4 beyond the thesis: the finger measurements of the 2-D runs (thesislib.analysis.ch04_cone2d)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from thesislib.analysis import ch04_cone2d as c2


def test_azimuthal_runs_are_periodic():
    m = np.array([1, 1, 0, 0, 1, 1, 1, 0, 1], bool)  # the run 8, 0, 1 wraps round the seam
    assert sorted(c2.azimuthal_runs(m).tolist()) == [3, 3]
    assert c2.azimuthal_runs(np.ones(5, bool)).tolist() == [5]
    assert c2.azimuthal_runs(np.zeros(5, bool)).size == 0


def test_fingers_on_a_circle():
    nt, r, dth = 64, 0.4, 2 * math.pi * math.cos(0.5) / 64
    h = np.zeros(nt)
    for k in range(8):  # 8 fingers of 3 cells, one straddling the seam
        h[(8 * k + np.arange(-1, 2)) % nt] = 1e-3
    hu = np.where(h > 0, 1e-5, 0.0)
    f = c2.fingers_at(h, hu, np.zeros(nt), r, dth, 2e-4)
    assert f["n"] == 8
    assert f["width"] == pytest.approx(3 * r * dth, rel=1e-14)
    assert f["spacing"] == pytest.approx(nt * r * dth / 8, rel=1e-14)
    # a static levee cell beside each finger: wet, not flowing
    h2 = h.copy()
    h2[(8 * np.arange(8) + 2) % nt] = 1e-3
    f2 = c2.fingers_at(h2, hu, np.zeros(nt), r, dth, 2e-4)
    assert f2["n"] == 8 and f2["wet_width"] == pytest.approx(4 * r * dth, rel=1e-14)


def test_narrowest_passage_to_the_bottom():
    # flow on every circle: the smallest total flowing width n * width, and its radius
    prof = pd.DataFrame({"r": [0.2, 0.3, 0.4, 0.5], "n": [1, 2, 1, 1], "width": [0.9, 0.1, 0.15, 2.0]})
    p = c2.passage_to_bottom(prof)
    assert p["passage_width"] == pytest.approx(0.15, rel=1e-15) and p["r_passage"] == 0.4
    # one circle where nothing flows: no passage
    prof.loc[1, "n"] = 0
    assert math.isnan(c2.passage_to_bottom(prof)["passage_width"])


def test_adjustment_region():
    prof = pd.DataFrame({"r": np.arange(10) * 0.01 + 0.2, "n": [0, 3, 9, 14, 16, 18, 19, 18, 19, 19]})
    a = c2.adjustment(prof, 0.2, 0.29)
    assert a["n_bottom"] == 19 and a["r_settled"] == pytest.approx(0.25)  # n within 1 of 19 from r = 0.25 on


# ------------------------------------------------------------------ the study (ch04: cone2d_study:)
def _study_cfg():
    from thesislib.config import load_config
    from thesislib.paths import repo_root

    cfg = load_config([str(repo_root() / "config" / "test.yaml")])
    cfg["ch04"]["cone2d_study"] = {"variants": {"a30": {"perturbation": 0.3}, "coarse": {"ntheta": 32}},
                                   "study": {"q37": ["a30", "coarse"]}}
    return cfg


def test_study_runs_are_the_base_run_with_the_variant():
    from thesislib.config import ConfigError, cone2d_study_jobs
    from thesislib.simulate import run_params

    cfg = _study_cfg()
    jobs = cone2d_study_jobs(cfg)
    assert list(jobs) == ["cs_q37_a30", "cs_q37_coarse"]
    p = run_params(cfg, "cone2d", "cs_q37_a30")  # the defaults, the base entry, then the variant
    assert (p["perturbation"], p["Q_cm3s"], p["ntheta"], p["name"]) == (0.3, 37, 64, "cs_q37_a30")
    assert run_params(cfg, "cone2d", "cs_q37_coarse")["ntheta"] == 32
    assert c2.study_names(cfg) == {"q37": ("q37", "reference"), "cs_q37_a30": ("q37", "a30"),
                                   "cs_q37_coarse": ("q37", "coarse")}
    for bad, word in (({"study": {"q99": ["a30"]}}, "q99"), ({"study": {"q37": ["nope"]}}, "nope"),
                      ({"sweep": {}}, "keys")):
        cfg2 = _study_cfg()
        cfg2["ch04"]["cone2d_study"] = {**cfg2["ch04"]["cone2d_study"], **bad}
        with pytest.raises(ConfigError, match=word):
            cone2d_study_jobs(cfg2)


def test_study_summary_round_trip(tmp_path, monkeypatch):
    """The summary written from the results is what study_rows reads back when the results are gone,
    marked stale once the numerics hash differs."""
    from thesislib import reproduced, results
    from thesislib.models import cone2d
    from thesislib.simulate import run_params

    cfg = _study_cfg()
    monkeypatch.setattr(c2.paths, "repo_root", lambda: tmp_path)
    made = {}
    for name in ("q37", "cs_q37_a30"):
        p = cone2d.Cone2DParams.from_dict({**run_params(cfg, "cone2d", name), "t_end": 0.2, "output_times": [0.2]})
        made[name] = cone2d.run(p, out=None, progress=False)
    monkeypatch.setattr(results, "load_run", lambda ch, model, run: made[run] if run in made else
                        (_ for _ in ()).throw(results.MissingResultError(run)))
    live = c2.study_rows(cfg)
    assert list(live["run"]) == ["cs_q37_a30", "q37"] and set(live["source"]) == {"results/"}
    assert list(live["perturbation"]) == [0.3, 0.02]
    out = tmp_path / c2.STUDY_SUMMARY
    c2.save_study_summary(cfg, ["config/test.yaml"], out)
    df, meta = reproduced.read_summary(out)
    assert meta["numerics_hash"] == reproduced.numerics_hash() and set(meta["wall_s"]) == {"q37", "cs_q37_a30"}
    made.clear()  # the results are gone: the rows come from the summary
    back = c2.study_rows(cfg)
    assert list(back["run"]) == list(live["run"]) and set(back["source"]) == {str(c2.STUDY_SUMMARY)}
    pd.testing.assert_series_equal(back["r_front_mean_end"], live["r_front_mean_end"], check_exact=False, rtol=1e-12)
    monkeypatch.setattr(reproduced, "numerics_hash", lambda root=None: "changed")
    assert all("stale" in s for s in c2.study_rows(cfg)["source"])
    assert len(c2.study_table_rows(back)) == 2


def test_movie_command_writes_a_stamped_gif(tmp_path, capsys):
    """`thesislib movie`: a GIF with one frame per output time and the provenance record in its comment,
    the same bytes twice; a missing or non-cone2d result is refused in one line, nothing written."""
    from PIL import Image

    from thesislib import cli, provenance
    from thesislib.models import cone2d

    res = tmp_path / "tiny.nc"
    cone2d.run(cone2d.Cone2DParams.from_dict({"Q_cm3s": 37, "nr": 64, "ntheta": 32, "perturbation_modes": 4,
                                              "t_end": 0.2, "output_times": [0.1, 0.2]}), out=res, progress=False)
    outs = []
    for k in range(2):
        out = tmp_path / f"m{k}.gif"
        assert cli.main(["movie", str(res), "--out", str(out), "--rule", "t"]) == 0
        outs.append(out.read_bytes())
        with Image.open(out) as im:
            assert im.n_frames == 2
        rec = provenance.read(out)
        assert rec["rule"] == "t" and rec["target"] == str(out)
    assert outs[0].replace(b"m0.gif", b"m1.gif") == outs[1]
    capsys.readouterr()
    assert cli.main(["movie", str(tmp_path / "no.nc"), "--out", str(tmp_path / "x.gif")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "does not exist" in err
    assert not (tmp_path / "x.gif").exists()


def test_study_findings_fit_and_grid_rows():
    """study_findings: the least-squares line through exact points r = 10 Q + 40 (mm, cm3/s) and the
    grid-refinement rows of the runs present."""
    rows = []
    for q in (15.0, 22.0, 29.0, 37.0):
        rows.append({"run": f"q{q:g}", "base": f"q{q:g}", "variant": "reference", "Q": q * 1e-6, "perturbation": 0.02,
                     "t_end": 30.0, "r_crit_2d": (10 * q + 40) * 1e-3, "n_bottom": 0, "width_bottom": math.nan})
    rows.append({"run": "cs_q37_fine", "base": "q37", "variant": "fine", "Q": 37e-6, "perturbation": 0.02,
                 "t_end": 30.0, "r_crit_2d": 0.4105, "n_bottom": 2, "width_bottom": 0.05})
    f = c2.study_findings(pd.DataFrame(rows)).set_index("quantity")["value"]
    assert f["r_crit 2-D(Q) slope, 2 % gate (reference runs) [mm per cm3/s]"] == pytest.approx(10.0, rel=1e-12)
    assert f["r_crit 2-D(Q) intercept, 2 % gate (reference runs) [mm]"] == pytest.approx(40.0, rel=1e-12)
    assert f["r_crit 2-D, Q = 37, 2 % gate, dr = 1 mm [mm]"] == pytest.approx(410.5, rel=1e-12)
    assert f["r_crit 2-D, Q = 37, 2 % gate, dr = 2 mm [mm]"] == pytest.approx(410.0, rel=1e-12)
    assert "r_crit 2-D, Q = 37, 2 % gate, dr = 4 mm [mm]" not in f  # no such run
    assert f["fingers at the bottom max, Q = 37, 30 s, amplitude <= 2 %"] == 2
    assert c2.study_findings(pd.DataFrame()).empty
