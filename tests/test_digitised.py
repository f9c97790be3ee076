"""The slot for user-digitised points (thesislib.digitised, analysis.digitised, figures.digitised),
tested with files this test writes itself in a temporary folder (none is committed as data)."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from thesislib import channel as ch  # noqa: E402
from thesislib import digitised, figures, tables  # noqa: E402
from thesislib import friction as fr  # noqa: E402
from thesislib.analysis import digitised as an_dig  # noqa: E402
from thesislib.analysis.ch03 import SAND  # noqa: E402

HEADER = ("# source_figure: thesis fig. 3.10 (test input)\n"
          "# paper: Takagi, McElwaine & Huppert 2011 (test input)\n"
          "# tool: WebPlotDigitizer 4.6\n")
# WebPlotDigitizer's "Export all data": dataset names, axis names, values (W has one point fewer)
EXPORT_ALL = HEADER + ("# datasets: H (x: g/s, y: mm); W (x: g/s, y: cm)\n"
                       "H,,W,\nX,Y,X,Y\n40,9.5,40,4.0\n80,9.0,80,6.5\n120,8.8,,\n")
FIG = "fig3_10_sand_thickness_width"


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.setattr(digitised, "digitised_dir", lambda: tmp_path)
    return tmp_path


def test_absent_file_changes_nothing(folder):
    assert digitised.load(FIG) is None and digitised.present(FIG) == []
    assert an_dig.comparison_rows([FIG]) == []
    assert figures.get("ch03", FIG).inputs({}) == []


def test_export_all_format_is_read(folder):
    (folder / f"{FIG}.csv").write_text(EXPORT_ALL)
    d = digitised.load(FIG)
    assert d.source_figure == "thesis fig. 3.10 (test input)" and d.tool == "WebPlotDigitizer 4.6"
    assert list(d.datasets) == ["H", "W"]
    np.testing.assert_array_equal(d.datasets["H"].x, [40, 80, 120])
    np.testing.assert_array_equal(d.datasets["H"].y, [9.5, 9.0, 8.8])
    np.testing.assert_array_equal(d.datasets["W"].x, [40, 80])
    assert (d.datasets["W"].x_unit, d.datasets["W"].y_unit) == ("g/s", "cm")
    # the figure and the table name the file as a Snakemake input
    assert figures.get("ch03", FIG).inputs({}) == [str(folder / f"{FIG}.csv")]
    assert str(folder / f"{FIG}.csv") in tables.get("ch03", "simulation_comparison").func.inputs({})


def test_single_dataset_format_is_read(folder):
    (folder / "fig3_12_glass.csv").write_text(HEADER + "# datasets: H (x: g/s, y: mm)\n8.0,3.1\n17.5,3.4\n")
    d = an_dig.load_checked("fig3_12_glass")
    np.testing.assert_array_equal(d.datasets["H"].x, [8.0, 17.5])
    np.testing.assert_array_equal(d.datasets["H"].y, [3.1, 3.4])


def test_comparison_rows_one_per_point(folder):
    (folder / f"{FIG}.csv").write_text(EXPORT_ALL)
    rows = an_dig.comparison_rows([FIG])
    assert len(rows) == 5
    h40 = ch.steady_channel(SAND, 0.040)
    first, fourth = rows[0], rows[3]
    assert first["reference value"] == 9.5 and first["computed"] == pytest.approx(h40.H * 1e3, rel=1e-12)
    assert first["rel. diff"] == pytest.approx((first["computed"] - 9.5) / 9.5, rel=1e-12)
    assert fourth["reference value"] == 4.0 and fourth["computed"] == pytest.approx(h40.W * 1e2, rel=1e-12)
    assert "Takagi" in first["thesis / reference"] and "user-digitised" in first["note"]
    # section 3.3: above Q_min the channel has a dynamic core and H in (H_min, H_max); below it the
    # whole channel is intermediate and H in [H_max, h_start)
    H_min, H_max = ch.existence_range(SAND)
    assert "dynamic regime" in first["note"] and H_min * 1e3 < first["computed"] < H_max * 1e3
    (folder / f"{FIG}.csv").write_text(HEADER + "# datasets: H (x: g/s, y: mm)\n"
                                       f"{0.5 * ch.Q_min(SAND) * 1e3:.6g},9.0\n")
    row, = an_dig.comparison_rows([FIG])
    assert "intermediate regime" in row["note"]
    assert H_max * 1e3 <= row["computed"] < fr.h_start(SAND) * 1e3


def test_figure_overlays_the_points(folder):
    (folder / f"{FIG}.csv").write_text(EXPORT_ALL)
    fig = figures.make("ch03", FIG, config={"figures": {"ch03": {"n_branch": 20}}})
    a, b = fig.axes[:2]
    marked = [(ax, ln) for ax in (a, b) for ln in ax.get_lines() if ln.get_marker() == "D"]
    assert [ax for ax, _ in marked] == [a, b]
    np.testing.assert_array_equal(marked[0][1].get_xdata(), [40, 80, 120])
    np.testing.assert_array_equal(marked[1][1].get_ydata(), [4.0, 6.5])
    assert "digitised" in marked[0][1].get_label()


@pytest.mark.parametrize("text, message", [
    (HEADER.replace("# tool: WebPlotDigitizer 4.6\n", "") + "# datasets: H (x: g/s, y: mm)\n1,2\n",
     r"lacks '# tool: \.\.\.'"),
    (HEADER + "# datasets: H (x: g/s, y: m)\n40,0.0095\n", r"dataset 'H' must be in x: g/s, y: mm"),
    (HEADER + "# datasets: h (x: g/s, y: mm)\n40,9.5\n", r"dataset 'h' is not one that fig3_10_sand_thickness_width "
     r"takes \(valid: \['H', 'W'\]\)"),
    (HEADER + "# datasets: H (x: g/s, y: mm)\nH,,W,\nX,Y,X,Y\n1,2,3,4\n", r"datasets \['W'\] are not described"),
    (HEADER + "# datasets: H (x: g/s, y: mm)\n40,abc\n", r"row 1: 'abc' is not a number"),
    (HEADER + "# datasets: H in mm\n40,9\n", r"must read '<name> \(x: <unit>, y: <unit>\)'"),
])
def test_malformed_files_are_refused_in_one_line(folder, text, message):
    (folder / f"{FIG}.csv").write_text(text)
    with pytest.raises(ValueError, match=message) as exc:
        an_dig.load_checked(FIG)
    assert "\n" not in str(exc.value) and f"{FIG}.csv" in str(exc.value)


def test_a_figure_without_slots_refuses_a_file(folder):
    (folder / "fig2a_mu_of_I.csv").write_text(HEADER + "# datasets: H (x: g/s, y: mm)\n1,2\n")
    with pytest.raises(ValueError, match="takes no digitised points"):
        an_dig.load_checked("fig2a_mu_of_I")
