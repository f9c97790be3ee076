"""The ``thesislib`` command's errors: one line ``thesislib: error: ...`` on stderr, exit status 2,
no traceback, checked before computing, and no output left half-written."""

from __future__ import annotations

import dataclasses
import os
import subprocess
import sys

from pathlib import Path

import pytest

from thesislib import cli, figures, tables
from thesislib.models import registry
from thesislib.outputs import OutputError, check_writable, staged

TINY_AV = ("ch03:\n  simulations:\n    defaults: {material: sand, zeta_deg: 32.0, Lx: 0.3, Ly: 0.2, nx: 30, ny: 20}\n"
           "    runs:\n      tiny: {schedule_gs: [[0, 85]], t_end: 0.5}\n")


def _error(capsys) -> str:
    """The one stderr line of a refused command (checked to be one line, no traceback)."""
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("thesislib: error: ") and "Traceback" not in err
    return lines[0]


@pytest.fixture
def no_compute(monkeypatch):
    """Replace the table ch02/derived_thresholds and the avalanche2d simulation by functions that
    fail the test when called: an error must be found before any computation."""
    def boom(*a, **k):
        raise AssertionError("computed before the error was found")

    key = ("ch02", "derived_thresholds")
    monkeypatch.setitem(tables._TABLES, key, dataclasses.replace(tables._TABLES[key], func=boom))
    monkeypatch.setitem(registry._MODELS, "avalanche2d", dataclasses.replace(registry._MODELS["avalanche2d"],
                                                                             run=boom))


def test_missing_config_file(tmp_path, capsys, no_compute):
    rc = cli.main(["table", "ch02", "derived_thresholds", "--out", str(tmp_path / "t.csv"),
                   "--config", str(tmp_path / "missing.yaml")])
    assert rc == 2 and "missing.yaml does not exist" in _error(capsys)


def test_malformed_yaml(tmp_path, capsys, no_compute):
    bad = tmp_path / "bad.yaml"
    bad.write_text("ch03: {simulations: [\n")
    rc = cli.main(["simulate", "avalanche2d", "--config", str(bad), "--run", "a", "--out", str(tmp_path / "a.nc")])
    assert rc == 2 and "bad.yaml: malformed YAML at line" in _error(capsys)


def test_yaml_of_the_wrong_shape(tmp_path, capsys, no_compute):
    bad = tmp_path / "list.yaml"
    bad.write_text("- figures\n- ch03\n")
    rc = cli.main(["table", "ch02", "derived_thresholds", "--out", str(tmp_path / "t.csv"), "--config", str(bad)])
    assert rc == 2 and "must be a mapping of sections" in _error(capsys)


def test_unknown_run(tmp_path, capsys, no_compute):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(TINY_AV)
    rc = cli.main(["simulate", "avalanche2d", "--config", str(cfg), "--run", "nope", "--out", str(tmp_path / "a.nc")])
    assert rc == 2 and "run 'nope' is not defined" in _error(capsys) and not (tmp_path / "a.nc").exists()


def test_simulations_typo_and_bad_parameter_are_refused_before_computing(tmp_path, capsys, no_compute):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(TINY_AV.replace("defaults:", "default:"))
    args = ["simulate", "avalanche2d", "--config", str(cfg), "--run", "tiny", "--out", str(tmp_path / "a.nc")]
    assert cli.main(args) == 2 and "unknown key(s) ['default']" in _error(capsys)
    cfg.write_text(TINY_AV.replace("t_end: 0.5", "t_end: 0.5, viscous: no_thanks"))
    assert cli.main(args) == 2 and "viscous must be true or false, got 'no_thanks'" in _error(capsys)
    cfg.write_text(TINY_AV.replace("zeta_deg: 32.0", "zeta_deg: 20.0")
                   .replace("t_end: 0.5", "t_end: 0.5, viscous: false"))
    assert cli.main(args) == 2 and "zeta must lie in (zeta1, zeta2)" in _error(capsys)


def test_unknown_figure_and_table(tmp_path, capsys):
    assert cli.main(["figure", "ch02", "no_such_figure", "--out", str(tmp_path / "f.pdf")]) == 2
    assert "no figure ch02/no_such_figure; known figures:" in _error(capsys)
    assert cli.main(["table", "ch09", "nope", "--out", str(tmp_path / "t.csv")]) == 2
    assert "no table ch09/nope; known tables:" in _error(capsys)
    assert cli.main(["table", "ch02", "derived_thresholds", "--out", str(tmp_path / "t.xls")]) == 2
    assert "unknown table format '.xls'" in _error(capsys)
    assert list(tmp_path.iterdir()) == []


def test_unknown_figure_option(tmp_path, capsys):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("figures:\n  ch02:\n    n_point: 10\n")
    rc = cli.main(["figure", "ch02", "fig2a_mu_of_I", "--out", str(tmp_path / "f.png"), "--config", str(cfg)])
    assert rc == 2
    assert "unknown figure option(s) ['n_point'] under figures: ch02:; valid: ['n_points']" in _error(capsys)


def test_unwritable_output_is_refused_before_computing(tmp_path, capsys, no_compute):
    blocker = tmp_path / "blocker"
    blocker.write_text("a file where a directory should be\n")
    good, bad = tmp_path / "a.csv", blocker / "b.tex"
    assert cli.main(["table", "ch02", "derived_thresholds", "--out", str(good), str(bad)]) == 2
    assert "blocker is a file, not a directory" in _error(capsys) and not good.exists()
    (tmp_path / "d.csv").mkdir()
    assert cli.main(["table", "ch02", "derived_thresholds", "--out", str(tmp_path / "d.csv")]) == 2
    assert "d.csv is a directory; give a file name" in _error(capsys)
    cfg = tmp_path / "c.yaml"
    cfg.write_text(TINY_AV)
    assert cli.main(["simulate", "avalanche2d", "--config", str(cfg), "--run", "tiny", "--out",
                     str(blocker / "tiny.nc")]) == 2
    assert "result file" in _error(capsys)
    assert cli.main(["simulate", "avalanche2d", "--config", str(cfg), "--run", "tiny", "--out",
                     str(tmp_path / "tiny.nc"), "--checkpoint", str(blocker / "ck.nc")]) == 2
    assert "checkpoint file" in _error(capsys)


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="needs Linux /proc (a file system where mkdir fails)")
def test_a_directory_that_cannot_be_created_is_refused_before_computing(tmp_path, capsys, no_compute):
    """The permission bits say /proc is writable for root; the probe file finds out that it is not
    (found trying the CLI as a user: the run was computed before its result failed to be written)."""
    cfg = tmp_path / "c.yaml"
    cfg.write_text(TINY_AV)
    assert cli.main(["simulate", "avalanche2d", "--config", str(cfg), "--run", "tiny", "--out",
                     "/proc/thesislib-nope/tiny.nc"]) == 2
    assert "result file /proc/thesislib-nope/tiny.nc cannot be written" in _error(capsys)
    good = tmp_path / "a.csv"
    assert cli.main(["table", "ch02", "derived_thresholds", "--out", str(good), "/proc/thesislib-nope/b.tex"]) == 2
    assert "cannot be written" in _error(capsys) and not good.exists()
    assert not list(tmp_path.glob(".*probe*"))


def test_read_only_directory_is_refused(tmp_path, monkeypatch):
    # os.access as for a user without write permission (root may write anywhere)
    monkeypatch.setattr("thesislib.outputs.os.access", lambda path, mode: False)
    with pytest.raises(OutputError, match=r"f.pdf: directory .* is not writable"):
        check_writable([tmp_path / "f.pdf"])
    (tmp_path / "g.pdf").write_text("")
    with pytest.raises(OutputError, match="g.pdf exists and is not writable"):
        check_writable([tmp_path / "g.pdf"])


def test_restart_needs_checkpoint(tmp_path, capsys, no_compute):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(TINY_AV)
    rc = cli.main(["simulate", "avalanche2d", "--config", str(cfg), "--run", "tiny", "--out",
                   str(tmp_path / "a.nc"), "--restart"])
    assert rc == 2 and "--restart needs --checkpoint" in _error(capsys)


def test_one_failed_output_leaves_none_behind(tmp_path, capsys, monkeypatch):
    # b.xyz is refused before computing; a writer failing on the second output after the first
    # was written leaves neither behind (a.pdf must not remain)
    a, b = tmp_path / "a.pdf", tmp_path / "b.xyz"
    rc = cli.main(["figure", "ch02", "fig2a_mu_of_I", "--out", str(a), str(b)])
    assert rc == 2 and "unknown figure format '.xyz'" in _error(capsys)
    assert list(tmp_path.iterdir()) == []
    save = figures.save

    def save_then_fail(fig, paths, **kwargs):  # kwargs: the provenance record
        save(fig, paths[:1], **kwargs)
        assert paths[0].exists()  # the temporary of a.pdf was written
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(figures, "save", save_then_fail)
    with pytest.raises(OSError):  # not a user's error: the traceback is kept
        cli.main(["figure", "ch02", "fig2a_mu_of_I", "--out", str(a), str(tmp_path / "b.png")])
    assert list(tmp_path.iterdir()) == []


def test_staged_renames_all_or_removes_all(tmp_path):
    a, b = tmp_path / "sub" / "a.txt", tmp_path / "b.txt"
    b.write_text("old\n")
    with pytest.raises(RuntimeError):
        with staged([a, b]) as (ta, tb):
            ta.write_text("new a\n")
            raise RuntimeError("the second writer fails")
    assert not a.exists() and b.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.rglob("*") if p.is_file()) == ["b.txt"]  # no temporary left
    with staged([a, b]) as (ta, tb):
        assert ta.suffix == ".txt" and ta.parent == a.parent
        ta.write_text("new a\n")
        tb.write_text("new b\n")
    assert a.read_text() == "new a\n" and b.read_text() == "new b\n"
    assert sorted(p.name for p in tmp_path.rglob("*") if p.is_file()) == ["a.txt", "b.txt"]


def test_debug_keeps_the_traceback(tmp_path, monkeypatch):
    monkeypatch.setenv("THESISLIB_DEBUG", "1")
    with pytest.raises(ValueError, match="no table ch09/nope"):
        cli.main(["table", "ch09", "nope", "--out", str(tmp_path / "t.csv")])


def test_the_command_exits_2_without_traceback(tmp_path):
    env = dict(os.environ)
    env.pop("THESISLIB_DEBUG", None)
    res = subprocess.run([sys.executable, "-m", "thesislib.cli", "simulate", "cone", "--config",
                          str(tmp_path / "none.yaml"), "--run", "q", "--out", str(tmp_path / "q.nc")],
                         capture_output=True, text=True, env=env, timeout=300)
    assert res.returncode == 2, res.stderr
    assert res.stderr.strip().splitlines() == [f"thesislib: error: config file {tmp_path / 'none.yaml'} does not exist"]
    assert res.stdout == ""
