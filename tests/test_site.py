"""The static site (thesislib.site, ``thesislib site``) built from small stand-in inputs, and the
Snakemake report's caption template (report/figure.rst) for every registered figure."""

import html
import re
from pathlib import Path
from types import SimpleNamespace

import matplotlib
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from thesislib import cli, figures, provenance, site, tables  # noqa: E402
from thesislib.config import load_config  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
BUILT_FIGURES = (("ch02", "fig2a_mu_of_I"), ("ch03", "fig3_15_qm85_thickness"))


@pytest.fixture
def standin(tmp_path):
    """A repository-like folder with two figures, one table, one rendered chapter with a MathJax
    stand-in, and a PDF stand-in; the config is config/config.yaml + config/test.yaml, as the workflow merges them."""
    root = tmp_path / "repo"
    for chapter, name in BUILT_FIGURES:
        fig, ax = plt.subplots(figsize=(2, 1.5))
        ax.plot([0, 1], [0, 1])
        rec = provenance.record(f"{chapter}/{name}", "figure", [str(ROOT / "config/test.yaml")], root=ROOT)
        figures.save(fig, [root / "figures" / chapter / f"{name}.{e}" for e in ("png", "pdf")], provenance=rec)
    spec = tables.get("ch02", "derived_thresholds")
    tables.write(spec.func(config={}), [root / "tables/ch02/derived_thresholds.csv",
                                        root / "tables/ch02/derived_thresholds.tex"], spec.caption, "t",
                 provenance=provenance.record("ch02/derived_thresholds", "table", [], root=ROOT))
    chapters = root / "build" / "chapters"
    (chapters / "mathjax").mkdir(parents=True)
    (chapters / "mathjax" / "MathJax.js").write_text("/* stand-in */\n")
    (chapters / "02_governing_equations.html").write_text(
        '<html><head><script src="mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe"></script></head>'
        '<body><a href="#sec">x</a></body></html>\n')
    pdf = root / "build" / "paper" / "reproduction.pdf"
    pdf.parent.mkdir(parents=True)
    pdf.write_bytes(b"%PDF-1.4 stand-in\n")
    return root, load_config([str(ROOT / "config/config.yaml"), str(ROOT / "config/test.yaml")]), pdf


def _pages(out: Path) -> list[Path]:
    return sorted(p for p in out.rglob("*.html"))


def test_every_local_link_resolves_and_nothing_comes_from_the_network(standin, tmp_path):
    root, cfg, pdf = standin
    out = tmp_path / "site"
    index = site.build(out, root=root, config=cfg, pdf=pdf)
    assert index == out / "index.html"
    pages = _pages(out)
    assert {p.relative_to(out).as_posix() for p in pages} == {
        "index.html", "gallery.html", "tables.html", "chapters/02_governing_equations.html"}
    n_links = 0
    for page in pages:
        text = page.read_text()
        # no script, style sheet or image from elsewhere (a copy of build/site reads offline)
        assert not re.search(r"""(src|href)=["'](https?:)?//""", text.split("<body>")[0]), page
        assert not re.search(r"""<(img|script)[^>]+src=["'](https?:)?//""", text), page
        for link in site.local_links(page):
            n_links += 1
            assert (page.parent / link).resolve().is_file(), f"{page.name}: broken link {link}"
    assert n_links >= 20
    index_links = set(site.local_links(out / "index.html"))
    assert {"gallery.html", "tables.html", "reproduction.pdf", "chapters/02_governing_equations.html",
            "style.css", "figures/ch03/fig3_15_qm85_thickness.png"} <= index_links
    assert (out / "reproduction.pdf").read_bytes() == pdf.read_bytes()


def test_gallery_has_caption_config_and_grid_for_every_figure(standin, tmp_path):
    root, cfg, pdf = standin
    out = tmp_path / "site"
    site.build(out, root=root, config=cfg, pdf=pdf)
    gallery = (out / "gallery.html").read_text()
    reg = figures.registry()
    for (chapter, name), spec in reg.items():
        assert f'id="{chapter}-{name}"' in gallery
        assert site._e(spec.caption) in gallery
    assert gallery.count("not built") == len(reg) - len(BUILT_FIGURES)
    # the chapter-2 options of config/test.yaml, and the grid of the run the figure plots
    n_points = cfg["figures"]["ch02"]["n_points"]
    assert f"<code>figures: ch02:</code> n_points = {n_points}" in gallery
    qm85 = {**cfg["ch03"]["simulations"]["defaults"], **cfg["ch03"]["simulations"]["runs"]["qm85"]}
    entry = gallery.split('id="ch03-fig3_15_qm85_thickness"')[1].split("</figure>")[0]
    assert f"avalanche2d: nx = {qm85['nx']}, ny = {qm85['ny']}" in entry and "run qm85" in entry
    assert "rule <code>figure</code>" in entry and "config/test.yaml@" in entry  # the provenance record
    tables_page = (out / "tables.html").read_text()
    assert site._e(tables.get("ch02", "derived_thresholds").caption) in tables_page
    assert "sand (Takagi et al. 2011)" in tables_page and "rule <code>table</code>" in tables_page


def test_without_the_pdf_the_site_says_so(standin, tmp_path):
    root, cfg, pdf = standin
    out = tmp_path / "site"
    site.build(out, root=root, config=cfg, pdf=tmp_path / "absent.pdf")
    assert "reproduction.pdf" not in site.local_links(out / "index.html")
    assert "not built yet" in (out / "index.html").read_text() and not (out / "reproduction.pdf").exists()


def test_the_command_builds_the_site(standin, tmp_path, capsys):
    root, cfg, pdf = standin
    out = tmp_path / "cmd"
    configs = [str(ROOT / "config/config.yaml"), str(ROOT / "config/test.yaml")]
    assert cli.main(["site", "--out", str(out), "--root", str(root), "--config", *configs, "--pdf", str(pdf)]) == 0
    assert (out / "index.html").is_file() and (out / "reproduction.pdf").is_file()
    # the same inputs give the same pages
    again = tmp_path / "again"
    assert cli.main(["site", "--out", str(again), "--root", str(root), "--config", *configs, "--pdf", str(pdf)]) == 0
    for p in _pages(out):
        assert p.read_bytes() == (again / p.relative_to(out)).read_bytes()


@pytest.mark.filterwarnings("ignore::PendingDeprecationWarning")  # docutils' writer_name, as Snakemake calls it
def test_report_caption_template_renders_every_caption():
    """report/figure.rst as Snakemake renders it (Jinja2, then docutils), for every registered
    figure: the caption's words come through and docutils reports no markup error."""
    import jinja2
    from docutils.core import publish_parts

    template = jinja2.Environment().from_string((ROOT / "report" / "figure.rst").read_text())
    for (chapter, name), spec in figures.registry().items():
        params = SimpleNamespace(caption=site.rst_escape(spec.caption), configs="config/config.yaml")
        smk = SimpleNamespace(params=params, wildcards=SimpleNamespace(chapter=chapter, name=name), rule="figure")
        body = publish_parts(template.render(snakemake=smk), writer_name="html",
                             settings_overrides={"report_level": 5})["body"]
        assert "system-message" not in body and "problematic" not in body, name
        words = re.sub(r"<[^>]+>", "", body)
        assert " ".join(spec.caption.split()) in " ".join(html.unescape(words).split()), name
