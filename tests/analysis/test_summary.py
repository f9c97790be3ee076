"""The master reproduction table (tables/summary/reproduction.csv): the thesis numbers in
data/thesis_numbers.csv are quoted verbatim, every [withheld] of chapter 3 has its row, and every
mapped value of the master table is the value of its chapter table (the same computation)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from thesislib import tables
from thesislib.analysis import summary as sm

NUMBERS = sm.read_numbers()
THESIS = sm.thesis_text_path()


@pytest.fixture(scope="module")
def text():
    if THESIS is None:
        pytest.skip("thesis text not available")
    return sm.ThesisText.read(THESIS)


def test_catalogue_format():
    assert tuple(NUMBERS.columns) == sm.NUMBER_COLUMNS
    assert NUMBERS["id"].is_unique
    assert set(NUMBERS["kind"]) <= set(sm.KINDS)
    assert set(NUMBERS["chapter"]) <= {"ch02", "ch03", "ch04", "ch05"}
    # one place maps every id: no number without a source entry, no entry without a number
    assert set(NUMBERS["id"]) == set(sm.SOURCES)
    for _, r in NUMBERS.iterrows():
        if r["thesis_value"]:
            assert math.isfinite(sm.parse_value(r["thesis_value"])), r["id"]
        else:
            assert sm.WITHHELD in r["fragment"] and sm.NOT_IN_TEXT in r["note"], r["id"]


def test_parse_value_and_rounding():
    assert sm.parse_value("10−4") == pytest.approx(1e-4)
    assert sm.parse_value("3.0 × 10−4") == pytest.approx(3e-4)
    assert sm.parse_value("50 000") == 50000.0
    assert math.isnan(sm.parse_value(""))
    assert sm.rounding_tolerance("7.9") == pytest.approx(0.05)
    assert sm.rounding_tolerance("5") == pytest.approx(0.5)
    assert sm.rounding_tolerance("3.0 × 10−4") == pytest.approx(0.05e-4)


def test_every_thesis_value_is_verbatim_in_the_text(text):
    for _, r in NUMBERS.iterrows():
        line = text.find(r["fragment"])
        assert line is not None, f"{r['id']}: fragment not in the thesis text"
        assert text.chapter_of(line) == r["chapter"], r["id"]
        assert r["page"] == text.page_of(line), r["id"]
        for col in ("thesis_value", "uncertainty"):
            if r[col]:
                assert r[col] in r["fragment"], f"{r['id']}: {col} {r[col]!r} not in its fragment"


def test_page_markers_are_the_printed_pages(text):
    # chapter 3 (the JFM paper) prints pages 12, 15, 16, 31 and 47 as bare lines in this text
    pages = [p for i, p in text.markers if text.chapter_of(i) == "ch03"]
    assert pages == [12, 15, 16, 31, 47]
    assert all(b > a for a, b in zip(pages, pages[1:]))


def test_every_withheld_of_chapter_3_has_its_row(text):
    flat = text.flat
    start = text.offsets[text.line_of_offset.index(next(i for i, n in text.chapters if n == "ch03"))]
    end = text.offsets[text.line_of_offset.index(next(i for i, n in text.chapters if n == "ch04"))]
    occurrences = [k for k in range(start, end) if flat.startswith(sm.WITHHELD, k)]
    assert len(occurrences) == len(text.withheld_lines("ch03")) > 0
    rows = NUMBERS[(NUMBERS["chapter"] == "ch03") & NUMBERS["fragment"].str.contains(sm.WITHHELD, regex=False)]
    firsts = []
    for _, r in rows.iterrows():
        assert r["thesis_value"] == "" and sm.NOT_IN_TEXT in r["note"], r["id"]
        k = flat.find(sm.normalise(r["fragment"]))
        firsts.append(k + r["fragment"].index(sm.WITHHELD))
    assert sorted(firsts) == occurrences


# --------------------------------------------------------------------------- agreement
THEORY = [k for k in sm.needed_tables() if getattr(tables.get(*k).func, "inputs", None) is None]
RESULTS = [k for k in sm.needed_tables() if k not in THEORY]


def _stand_in(key) -> pd.DataFrame:
    """A frame with the rows and columns the mapping reads from a results table, with distinct values
    (the real table needs simulation results, which the test suite does not make)."""
    rows = []
    for i, src in enumerate(s for s in sm.SOURCES.values() if isinstance(s, sm.Cell) and (s.chapter, s.table) == key):
        row = {c: (v[:-1] + " (stand-in)" if isinstance(v, str) and v.endswith("*") else v) for c, v in src.match}
        if row in [{c: r[c] for c in row} for r in rows]:
            continue
        rows.append({**row, src.column: 1.0 + 0.125 * i, "grid": "7 x 3"})
    return pd.DataFrame(rows)


@pytest.fixture(scope="module")
def chapter_tables():
    out = tables.chapter_tables(None, THEORY)
    out.update({k: _stand_in(k) for k in RESULTS})
    return out


def test_master_table_agrees_with_the_chapter_tables(chapter_tables, tmp_path):
    paper = _stand_in(("ch03", "simulation_comparison"))
    paper["computed"] = paper["computed"] * 2.0
    (tmp_path / "reproduced" / "paper").mkdir(parents=True)
    with open(tmp_path / "reproduced" / "paper" / "ch03_comparison.csv", "w") as f:
        f.write("# provenance: a header line that readers skip\n")
        paper.to_csv(f, index=False)
    thesis_grid = tables.thesis_grid_tables(tmp_path)
    assert set(thesis_grid) == {"ch03"}
    master = sm.reproduction_rows(NUMBERS, chapter_tables, thesis_grid).set_index("id")
    assert list(master.columns) == [c for c in sm.COLUMNS if c != "id"]
    assert len(master) == len(NUMBERS)
    mapped = 0
    for i, src in sm.SOURCES.items():
        row = master.loc[i]
        if isinstance(src, sm.Cell):
            df = chapter_tables[(src.chapter, src.table)]
            assert row["reproduced (default grid)"] == src.select(df), i
            if sm.COMPARISON_TABLES.get(src.chapter) == src.table:
                if src.chapter == "ch03":
                    assert row["reproduced (thesis grid)"] == src.select(thesis_grid["ch03"]), i
                else:
                    assert math.isnan(row["reproduced (thesis grid)"]) and "thesis grid not yet run" in row["status"]
            else:
                assert math.isnan(row["reproduced (thesis grid)"]), i
            mapped += 1
        elif isinstance(src, sm.Func):
            assert row["reproduced (default grid)"] == src.func(), i
            mapped += 1
        else:
            assert math.isnan(row["reproduced (default grid)"]) and row["status"].startswith("not reproduced"), i
        thesis = sm.parse_value(NUMBERS.set_index("id").loc[i, "thesis_value"])
        if math.isfinite(thesis) and thesis != 0 and math.isfinite(row["reproduced (default grid)"]):
            assert row["rel. diff (default grid)"] == pytest.approx(row["reproduced (default grid)"] / thesis - 1,
                                                                    abs=1e-15), i
    assert mapped > 100


def test_every_theory_difference_is_explained(chapter_tables):
    master = sm.reproduction_rows(NUMBERS, chapter_tables, {})
    live = master[[not (isinstance(sm.SOURCES[i], sm.Cell) and (sm.SOURCES[i].chapter, sm.SOURCES[i].table)
                        in RESULTS) for i in master["id"]]]
    differs = live[live["status"].str.startswith("differs")]
    assert len(differs) > 0
    assert (differs["explanation"].str.len() > 0).all(), list(differs["id"][differs["explanation"] == ""])
    # the thesis's own sand thresholds are reproduced within its rounding
    for i in ("ch3.sand_hstop", "ch3.sand_hstar", "ch3.sand_Hmin", "ch3.sand_Hmax", "ch3.table1_sand_zeta2"):
        assert master.set_index("id").loc[i, "status"].startswith("agrees"), i


def test_reproduction_table_is_registered_and_writes(chapter_tables, tmp_path):
    spec = tables.get("summary", "reproduction")
    assert spec.func is tables.table_reproduction
    from thesislib.cli import load_config
    from thesislib.paths import repo_root

    cfg = load_config([str(repo_root() / "config" / "config.yaml"), str(repo_root() / "config" / "test.yaml")])
    inputs = spec.func.inputs(cfg)
    assert inputs[0] == "data/thesis_numbers.csv"
    for key in RESULTS:
        assert set(tables.get(*key).func.inputs(cfg)) <= set(inputs)
    df = sm.reproduction_rows(NUMBERS, chapter_tables, {})
    tables.write(df, [tmp_path / "r.csv", tmp_path / "r.tex"], spec.caption, "tab:summary:reproduction")
    back = pd.read_csv(tmp_path / "r.csv", comment=None)
    assert len(back) == len(NUMBERS)
    assert np.allclose(back["reproduced (default grid)"], df["reproduced (default grid)"], rtol=1e-5, equal_nan=True)


def test_a_row_missing_from_a_chapter_table_is_reported_not_guessed(chapter_tables):
    key = ("ch03", "simulation_comparison")
    short = dict(chapter_tables)
    short[key] = chapter_tables[key][~chapter_tables[key]["run"].eq("qm16")]
    master = sm.reproduction_rows(NUMBERS, short, {}).set_index("id")
    row = master.loc["ch3.qm16_crest"]
    assert math.isnan(row["reproduced (default grid)"])
    assert row["status"].startswith("not computed (ch03/simulation_comparison: 0 rows match")
