"""The rendered chapters, as a reader opens them: every figure inline, nothing from the network.

Each chapter is rendered once (module-scoped fixture) on the test configuration by
:func:`thesislib.render.render_notebook`, the code of the Snakefile ``notebook`` rule
(``thesislib render-notebook``), into a temporary folder with its local MathJax.

The figures are counted independently of the outputs: every call of a figure function
(``<module>.fig...(...)``, ``<module>.plot_...(...)``) in a code cell, found in the cell's
syntax tree, makes one figure; a call under an ``if`` (a figure drawn only when its
simulation result is present) may make none.  Each cell must show exactly its figures as
PNG images (no ``<Figure size ...>`` text in their place, no figure shown twice), and the
HTML page must hold one ``<img src="data:image/png;base64,...">`` per image output.
"""

from __future__ import annotations

import ast
import re
from html.parser import HTMLParser
from pathlib import Path

import pytest

from thesislib import render

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = sorted((ROOT / "chapters").glob("[0-9][0-9]_*.py"))
CONFIGS = ("config/config.yaml", "config/test.yaml")
FIGURE_CALL = re.compile(r"^(fig\d|fig_|plot_)")
FIGURE_TEXT = re.compile(r"<Figure size \d+(\.\d+)?x\d+(\.\d+)? with \d+ Axes>")
IMG_PNG = re.compile(r"<img\b[^>]*\bsrc=\"data:image/png;base64,")


def figure_calls(source: str) -> tuple[int, int]:
    """(unconditional, conditional) calls of figure functions in a cell's code."""
    tree = ast.parse(source)
    counts = [0, 0]

    def visit(node, conditional):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
            return  # definitions make no figure when the cell runs
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and FIGURE_CALL.match(node.func.attr):
            counts[conditional] += 1
        cond = conditional or isinstance(node, (ast.If, ast.IfExp, ast.For, ast.While, ast.Try))
        for child in ast.iter_child_nodes(node):
            visit(child, cond)

    visit(tree, False)
    return counts[0], counts[1]


def test_figure_calls_counter():
    src = "show(figs.fig3_6(cfg))\nif ok:\n    show(sim.plot_x(r))\n    show(sim.plot_y(r))\nfigs.result_path('a')\n"
    assert figure_calls(src) == (1, 2)
    assert figure_calls("def f():\n    return ch02.fig2a(c)\n") == (0, 0)


class _Resources(HTMLParser):
    """Every script (src and inline text) and stylesheet link of a page."""

    def __init__(self):
        super().__init__()
        self.urls: list[tuple[str, str]] = []
        self.inline_scripts: list[str] = []
        self._in_script = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "script":
            self._in_script = True
            if a.get("src") is not None:
                self.urls.append(("script src", a["src"]))
        elif tag == "link" and a.get("href") is not None:
            self.urls.append(("link href", a["href"]))

    def handle_endtag(self, tag):
        if tag == "script":
            self._in_script = False

    def handle_data(self, data):
        if self._in_script:
            self.inline_scripts.append(data)


@pytest.fixture(scope="module")
def out_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("chapters")
    render.copy_mathjax(out)
    return out


@pytest.fixture(scope="module", params=CHAPTERS, ids=[p.stem for p in CHAPTERS])
def rendered(request, out_dir):
    src = request.param
    html = out_dir / f"{src.stem}.html"
    nb = render.render_notebook(src, html, root=ROOT, configs=CONFIGS)
    return src, nb, html


def test_figures_inline(rendered):
    src, nb, html = rendered
    page = html.read_text(encoding="utf-8")
    n_images, n_required = 0, 0
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        uncond, cond = figure_calls(cell.source)
        images = [o for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
        as_text = [o for o in cell.get("outputs", []) if "image/png" not in o.get("data", {})
                   and FIGURE_TEXT.search(str(o.get("data", {}).get("text/plain", "")))]
        where = f"{src.name}, cell {i}: {cell.source[:60]!r}"
        assert not as_text, f"{where}: a figure shown as text, not as an image"
        if cond == 0:
            assert len(images) == uncond, f"{where}: {len(images)} images for {uncond} figures"
        else:
            assert uncond <= len(images) <= uncond + cond, f"{where}: {len(images)} images, {uncond}+{cond} figures"
        n_images += len(images)
        n_required += uncond
    assert n_required >= 1
    assert n_images >= n_required
    assert len(IMG_PNG.findall(page)) == n_images
    assert not FIGURE_TEXT.search(page.replace("&lt;", "<").replace("&gt;", ">"))


def test_nothing_from_the_network(rendered):
    src, nb, html = rendered
    page = html.read_text(encoding="utf-8")
    parser = _Resources()
    parser.feed(page)
    for kind, url in parser.urls:
        assert not re.match(r"^([a-z][a-z0-9+.-]*:|//)", url, re.I), f"{html.name}: {kind}={url} is not a relative URL"
        target = html.parent / url.split("?")[0].split("#")[0]
        assert target.is_file(), f"{html.name}: {kind}={url} does not resolve to a file next to the page"
    for text in parser.inline_scripts:
        assert "http://" not in text and "https://" not in text, f"{html.name}: an inline script loads a URL"
    # the math is typeset by the local MathJax
    assert ("script src", render.MATHJAX_URL) in parser.urls
    assert "$" in "".join(c.source for c in nb.cells if c.cell_type == "markdown")
