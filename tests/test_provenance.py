"""Provenance records in the generated figures and tables (thesislib.provenance): written into the
PNG/PDF/SVG metadata and the CSV/LaTeX headers, read back, and deterministic for the same inputs."""

import hashlib
import subprocess
from pathlib import Path

import pandas as pd
import pytest

from thesislib import cli, figures, provenance, tables

ROOT = Path(__file__).resolve().parents[1]
OPTS = {"figures": {"ch02": {"n_points": 50}}}


def _sha(p: Path) -> str:
    return hashlib.sha256(p.read_bytes()).hexdigest()


def _head() -> str:
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True,
                          check=True).stdout.strip()


def test_record_names_revision_configs_and_rule(tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("figures: {}\n")
    rec = provenance.record("ch02/x", "figure", [str(ROOT / "config/config.yaml"), str(cfg)], root=ROOT)
    assert rec.rule == "figure" and rec.target == "ch02/x"
    assert rec.git.removesuffix("-dirty") == _head()
    first, second = rec.configs.split(",")
    assert first == "config/config.yaml@" + _sha(ROOT / "config/config.yaml")[:12]  # relative to the repository
    assert second == f"{cfg.as_posix()}@{_sha(cfg)[:12]}"  # outside it: as given
    assert provenance.record("t", None, [], root=tmp_path).git == "unknown"  # not a git checkout
    assert provenance.record("t", None, [], root=ROOT).rule == "command line"


def test_figure_metadata_is_written_read_back_and_deterministic(tmp_path):
    rec = provenance.record("ch02/fig2f_segregation_flux", "figure", [str(ROOT / "config/config.yaml")], root=ROOT)
    hashes = []
    for i in range(2):
        paths = [tmp_path / f"{i}.pdf", tmp_path / f"{i}.png", tmp_path / f"{i}.svg"]
        figures.save(figures.make("ch02", "fig2f_segregation_flux", config=OPTS), paths, provenance=rec)
        hashes.append([_sha(p) for p in paths])
    assert hashes[0] == hashes[1]
    want = dict(rec.items())
    for suffix in ("pdf", "png", "svg"):
        assert provenance.read(tmp_path / f"0.{suffix}") == want, suffix
    pdf = (tmp_path / "0.pdf").read_bytes()
    assert b"CreationDate" not in pdf and b"ModDate" not in pdf
    # without a record the files carry none
    figures.save(figures.make("ch02", "fig2f_segregation_flux", config=OPTS), tmp_path / "bare.png")
    assert provenance.read(tmp_path / "bare.png") == {}


def test_table_header_is_written_read_back_and_deterministic(tmp_path):
    rec = provenance.record("ch02/derived_thresholds", "table", [str(ROOT / "config/config.yaml")], root=ROOT)
    spec = tables.get("ch02", "derived_thresholds")
    df = spec.func(config={})
    hashes = []
    for i in range(2):
        paths = [tmp_path / f"{i}.csv", tmp_path / f"{i}.tex"]
        tables.write(df, paths, spec.caption, "tab:x", provenance=rec)
        hashes.append([_sha(p) for p in paths])
    assert hashes[0] == hashes[1]
    csv, tex = tmp_path / "0.csv", tmp_path / "0.tex"
    assert provenance.read(csv) == dict(rec.items()) == provenance.read(tex)
    assert csv.read_text().startswith("# provenance: thesislib\n")
    assert tex.read_text().startswith("% provenance: thesislib\n")
    back = tables.read_csv(csv)
    assert list(back.columns) == list(df.columns) and len(back) == len(df)
    assert list(back["material"]) == list(df["material"])
    # the LaTeX body follows the comments unchanged
    assert tex.read_text().split("\\begin{table}", 1)[1] == tables.to_latex(df, spec.caption, "tab:x").split(
        "\\begin{table}", 1)[1]


def test_read_csv_keeps_a_hash_inside_a_value(tmp_path):
    df = pd.DataFrame({"name": ["run #1", "b"], "x [-]": [1.5, 2.0]})
    rec = provenance.record("t/t", "table", [], root=ROOT)
    tables.write(df, tmp_path / "t.csv", "c", "l", provenance=rec)
    back = tables.read_csv(tmp_path / "t.csv")
    assert back["name"].tolist() == ["run #1", "b"] and back["x [-]"].tolist() == [1.5, 2.0]


def test_cli_writes_the_rule_and_configs(tmp_path):
    cfg = str(ROOT / "config/test.yaml")
    png, pdf = tmp_path / "f.png", tmp_path / "f.pdf"
    assert cli.main(["figure", "ch02", "fig2f_segregation_flux", "--config", cfg, "--rule", "figure",
                     "--out", str(pdf), str(png)]) == 0
    for p in (png, pdf):
        rec = provenance.read(p)
        assert rec["rule"] == "figure" and rec["target"] == "ch02/fig2f_segregation_flux"
        assert rec["configs"] == "config/test.yaml@" + _sha(ROOT / "config/test.yaml")[:12]
    csv = tmp_path / "t.csv"
    assert cli.main(["table", "ch02", "derived_thresholds", "--out", str(csv)]) == 0
    assert provenance.read(csv)["rule"] == "command line"


def test_unknown_suffix_is_refused(tmp_path):
    with pytest.raises(ValueError, match="no provenance reader for '.txt'"):
        provenance.read(tmp_path / "a.txt")
