"""Tests of thesislib.data and of the files in data/ (independent of the rest of thesislib)."""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest

from thesislib import data

REPO = Path(__file__).resolve().parent.parent
DATASETS = data.list_datasets()
EXPECTED = {
    "ch3_red_sand_channels": 4,
    "ch3_takagi2011_thickness": 1,
    "ch3_takagi2011_wave_period": 1,
    "ch3_felix_thomas2004_thickness": 2,
    "ch3_mangeney2007_simulation": 1,
    "ch3_russell2019_hstar_ratio": 1,
    "ch4_cone_geometry": 1,
    "ch4_critical_radius": 2,
    "ch4_finger_width": 1,
    "ch5_chute_setup": 1,
    "ch5_rollwave_experiments": 2,
    "ch5_forterre_pouliquen2003_stability": 1,
}
DEG = math.pi / 180


@pytest.fixture(autouse=True)
def _repo_data(monkeypatch):
    """Use the repository's data/ unless a test sets THESISLIB_DATA itself."""
    monkeypatch.delenv("THESISLIB_DATA", raising=False)


def _thesis_path() -> Path | None:
    for p in (
        REPO / "shared" / "thesis" / "rocha-thesis.txt",
        REPO / "thesis" / "rocha-thesis.txt",
        REPO.parent / "shared" / "thesis" / "rocha-thesis.txt",
    ):
        if p.is_file():
            return p
    return None


def _norm(s: str) -> str:
    return re.sub(r"\s+", " ", s).strip()


# --- every file --------------------------------------------------------------------------

def test_expected_datasets_present():
    assert set(EXPECTED) <= set(DATASETS)
    assert DATASETS == sorted(DATASETS)


@pytest.mark.parametrize("name", DATASETS)
def test_dataset_loads_with_metadata(name):
    ds = data.load(name)
    assert ds.name == name
    for key in data.REQUIRED_KEYS:
        assert ds.meta[key], key
    assert ds.meta["kind"] in ("experiment", "simulation", "setup")
    assert ds.meta["quoted_in"]["chapter"] and ds.meta["quoted_in"]["section"]
    assert ds.meta["quotes"], "every dataset quotes the thesis text it comes from"
    assert len(ds.raw) > 0
    assert list(ds.raw.columns) == list(ds.table.columns) == list(ds.meta["columns"])
    if name in EXPECTED:
        assert len(ds.raw) == EXPECTED[name]


@pytest.mark.parametrize("name", DATASETS)
def test_every_column_has_unit_and_si_unit(name):
    ds = data.load(name)
    for c in ds.columns:
        spec = ds.meta["columns"][c]
        assert spec["unit"], c
        assert spec["description"], c
        assert "uncertainty_column" in spec, c
        assert spec.get("uncertainty"), f"{c}: say what the uncertainty is, or 'not stated'"
        assert ds.units_si[c] in {"text"} | {si for si, _ in data.SI_UNITS.values()}
        unc = spec["uncertainty_column"]
        if unc is not None:
            assert ds.meta["columns"][unc]["unit"] == spec["unit"]
            assert ds.units_si[unc] == ds.units_si[c]


@pytest.mark.parametrize("name", DATASETS)
def test_si_table_is_raw_times_factor(name):
    ds = data.load(name)
    for c in ds.columns:
        unit = ds.unit(c, si=False)
        if unit == "text":
            assert list(ds.table[c]) == list(ds.raw[c])
            continue
        expected, _ = data.to_si(ds.raw[c].to_numpy(), unit)
        np.testing.assert_allclose(ds.column(c), expected, equal_nan=True)
        np.testing.assert_array_equal(ds.column(c, si=False), ds.raw[c].to_numpy())


def test_uncertainty_columns_nan_when_not_stated():
    ds = data.load("ch3_felix_thomas2004_thickness")
    assert np.isnan(ds.column("thickness_unc")).all()
    assert ds.meta["columns"]["thickness"]["uncertainty"] == "not stated"
    # a column without an uncertainty column gives NaN as well
    assert np.isnan(ds.uncertainty("mass_flux")).all()


# --- provenance: the quotes are verbatim, and every number comes from a quote ------------

@pytest.mark.parametrize("name", DATASETS)
def test_quotes_are_verbatim(name):
    thesis = _thesis_path()
    if thesis is None:
        pytest.skip("thesis text not available")
    lines = thesis.read_text(encoding="utf-8").split("\n")
    full = _norm("\n".join(lines))
    ds = data.load(name)
    for q in ds.meta["quotes"]:
        text = _norm(q["text"])
        assert text in full, f"not verbatim in the thesis: {q['text'][:70]!r}"


@pytest.mark.parametrize("name", DATASETS)
def test_every_number_appears_in_a_quote(name):
    ds = data.load(name)
    quoted = {float(x) for q in ds.meta["quotes"] for x in re.findall(r"\d+(?:\.\d+)?", q["text"])}
    for c in ds.columns:
        if ds.unit(c, si=False) == "text":
            continue
        for v in ds.column(c, si=False):
            if not np.isnan(v):
                assert v in quoted, f"{name}.{c} = {v} is not in any quoted passage"


# --- SI conversion against hand-converted values -----------------------------------------

def test_red_sand_si_values():
    ds = data.load("ch3_red_sand_channels")
    assert ds.units_si["mass_flux"] == "kg/s"
    assert ds.units_si["channel_width"] == "m"
    assert ds.units_si["inclination"] == "rad"
    np.testing.assert_allclose(ds.column("mass_flux"), [8.6e-3, 17.0e-3, 7.7e-3, 27.0e-3], rtol=1e-12)
    np.testing.assert_allclose(ds.column("mass_flux_unc"), [1e-4] * 4, rtol=1e-12)
    np.testing.assert_allclose(ds.column("channel_width"), [0.036, 0.044, 0.027, 0.057], rtol=1e-12)
    np.testing.assert_allclose(ds.uncertainty("channel_width"), [5e-4] * 4, rtol=1e-12)
    np.testing.assert_allclose(ds.column("total_width")[0], 0.05, rtol=1e-12)
    assert np.isnan(ds.column("total_width")[1:]).all()
    np.testing.assert_allclose(ds.column("inclination"), 34 * math.pi / 180, rtol=1e-12)
    np.testing.assert_allclose(ds.uncertainty("inclination"), 0.1 * math.pi / 180, rtol=1e-12)
    np.testing.assert_allclose(ds.column("grain_diameter_min"), 160e-6, rtol=1e-12)
    # the file itself keeps the thesis's units
    np.testing.assert_allclose(ds.column("mass_flux", si=False), [8.6, 17.0, 7.7, 27.0])
    np.testing.assert_allclose(ds.column("channel_width", si=False), [3.60, 4.40, 2.70, 5.70])
    assert ds.unit("mass_flux", si=False) == "g/s"
    assert list(ds.column("figure")) == ["1-3", "4a", "4b", "4c"]


def test_takagi_thickness():
    ds = data.load("ch3_takagi2011_thickness")
    np.testing.assert_allclose(ds.column("max_thickness"), [8.3e-3], rtol=1e-12)
    np.testing.assert_allclose(ds.uncertainty("max_thickness"), [0.4e-3], rtol=1e-12)
    np.testing.assert_allclose(ds.column("inclination"), [32 * DEG], rtol=1e-12)
    np.testing.assert_allclose(ds.column("grain_diameter_min"), [300e-6], rtol=1e-12)
    np.testing.assert_allclose(ds.column("grain_diameter_max"), [600e-6], rtol=1e-12)
    assert "Takagi" in ds.meta["source"] and "2011" in ds.meta["source"]


def test_takagi_period_felix_mangeney():
    period = data.load("ch3_takagi2011_wave_period")
    np.testing.assert_allclose(period.column("wave_period"), [11.5])
    assert np.isnan(period.uncertainty("wave_period")).all()
    ft = data.load("ch3_felix_thomas2004_thickness")
    np.testing.assert_allclose(ft.column("mass_flux"), [8e-3, 17.5e-3], rtol=1e-12)
    np.testing.assert_allclose(ft.column("thickness"), [3.12e-3, 3.37e-3], rtol=1e-12)
    mg = data.load("ch3_mangeney2007_simulation")
    assert mg.meta["kind"] == "simulation"
    np.testing.assert_allclose(mg.column("thickness"), [2.754e-3], rtol=1e-12)
    np.testing.assert_allclose(mg.column("boundary_layer_width"), [0.0022], rtol=1e-12)
    np.testing.assert_allclose(mg.column("mass_flux"), [12e-3], rtol=1e-12)
    np.testing.assert_allclose(mg.column("inclination"), [25 * DEG], rtol=1e-12)


def test_cone_values():
    geo = data.load("ch4_cone_geometry")
    np.testing.assert_allclose(geo.column("base_radius"), [0.4464], rtol=1e-12)
    np.testing.assert_allclose(geo.column("height"), [0.2444], rtol=1e-12)
    np.testing.assert_allclose(geo.column("inclination"), [28.6 * DEG], rtol=1e-12)
    np.testing.assert_allclose(geo.column("gate_diameter"), [0.079], rtol=1e-12)
    np.testing.assert_allclose(geo.column("model_gate_radius"), [0.085], rtol=1e-12)
    np.testing.assert_allclose(geo.column("model_domain_length"), [0.5084], rtol=1e-12)
    np.testing.assert_allclose(geo.column("hopper_fill_volume"), [500e-6], rtol=1e-12)
    assert geo.units_si["hopper_fill_volume"] == "m3"
    rc = data.load("ch4_critical_radius")
    assert rc.units_si["volume_flux"] == "m3/s"
    np.testing.assert_allclose(rc.column("volume_flux"), [11.93e-6, 35.16e-6], rtol=1e-12)
    np.testing.assert_allclose(rc.column("critical_radius"), [0.1722, 0.3027], rtol=1e-12)
    fw = data.load("ch4_finger_width")
    np.testing.assert_allclose(fw.column("mean_finger_width"), [0.018], rtol=1e-12)


def test_rollwave_values():
    rw = data.load("ch5_rollwave_experiments")
    assert list(rw.column("mixture")) == ["80/20", "40/60"]
    np.testing.assert_allclose(rw.column("wave_speed"), [0.42, 0.34], rtol=1e-12)
    np.testing.assert_allclose(rw.uncertainty("wave_speed"), [0.035, 0.02], rtol=1e-12)
    np.testing.assert_allclose(rw.column("front_speed"), [0.18, 0.15], rtol=1e-12)
    np.testing.assert_allclose(rw.column("rollwave_amplitude"), [1e-3, 0.5e-3], rtol=1e-12)
    np.testing.assert_allclose(rw.column("small_fraction"), [0.8, 0.4], rtol=1e-12)
    assert np.isnan(rw.uncertainty("wavelength")).all()
    assert "approximate" in rw.meta["columns"]["wavelength"]["note"]
    chute = data.load("ch5_chute_setup")
    np.testing.assert_allclose(chute.column("chute_length"), [3.3])
    np.testing.assert_allclose(chute.column("inclination"), [29 * DEG], rtol=1e-12)
    np.testing.assert_allclose(chute.column("sidewall_spacing"), [0.078], rtol=1e-12)
    np.testing.assert_allclose(chute.column("gate_height"), [0.003], rtol=1e-12)
    np.testing.assert_allclose(chute.column("small_grain_diameter_min"), [75e-6], rtol=1e-12)


# --- API behaviour -----------------------------------------------------------------------

def test_unknown_name_lists_available():
    with pytest.raises(data.UnknownDatasetError) as err:
        data.load("ch3_no_such_dataset")
    msg = str(err.value)
    assert "ch3_no_such_dataset" in msg
    assert "ch3_red_sand_channels" in msg and "available" in msg
    assert isinstance(err.value, LookupError)


def test_name_with_suffix_and_unknown_column():
    ds = data.load("ch4_finger_width.csv")
    assert ds.name == "ch4_finger_width"
    with pytest.raises(KeyError, match="mean_finger_width"):
        ds.column("no_such_column")


def test_dataset_is_frozen():
    ds = data.load("ch4_finger_width")
    with pytest.raises(dataclasses.FrozenInstanceError):
        ds.name = "x"


def test_to_si_unknown_unit():
    with pytest.raises(data.DatasetFormatError, match="furlong"):
        data.to_si([1.0], "furlong")


GOOD = """\
# title: test
# kind: experiment
# source: A. Author 2000 A paper.
# quoted_in:
#   chapter: 3
#   section: 1
# description: a test file
# columns:
#   q:
#     unit: g/s
#     description: flux
#     uncertainty_column: q_unc
#   q_unc:
#     unit: g/s
#     description: its uncertainty
#     uncertainty_column: null
q,q_unc
1.5,0.1
"""


def _write(tmp_path, monkeypatch, text, name="t"):
    (tmp_path / f"{name}.csv").write_text(text, encoding="utf-8")
    monkeypatch.setenv("THESISLIB_DATA", str(tmp_path))


def test_env_var_selects_folder(tmp_path, monkeypatch):
    _write(tmp_path, monkeypatch, GOOD)
    assert data.list_datasets() == ["t"]
    assert data.data_dir() == tmp_path
    ds = data.load("t")
    np.testing.assert_allclose(ds.column("q"), [1.5e-3])
    np.testing.assert_allclose(ds.uncertainty("q"), [1e-4])


def test_missing_required_key(tmp_path, monkeypatch):
    _write(tmp_path, monkeypatch, GOOD.replace("# source: A. Author 2000 A paper.\n", ""))
    with pytest.raises(data.DatasetFormatError, match="source"):
        data.load("t")


def test_column_without_unit(tmp_path, monkeypatch):
    _write(tmp_path, monkeypatch,
           GOOD.replace("#     unit: g/s\n#     description: flux\n", "#     description: flux\n"))
    with pytest.raises(data.DatasetFormatError, match=r"'q'.*unit"):
        data.load("t")
    _write(tmp_path, monkeypatch,
           GOOD.replace("#     unit: g/s\n#     description: flux\n", "#     unit:\n#     description: flux\n"))
    with pytest.raises(data.DatasetFormatError, match=r"'q' has no unit"):
        data.load("t")


def test_undescribed_column_and_bad_unit(tmp_path, monkeypatch):
    _write(tmp_path, monkeypatch, GOOD.replace("q,q_unc\n1.5,0.1\n", "q,q_unc,extra\n1.5,0.1,2\n"))
    with pytest.raises(data.DatasetFormatError, match="extra"):
        data.load("t")
    _write(tmp_path, monkeypatch, GOOD.replace("unit: g/s", "unit: furlong/s"))
    with pytest.raises(data.DatasetFormatError, match="unknown unit"):
        data.load("t")
