"""The browsable site of the reproduction, ``build/site/`` (``thesislib site``; the Snakemake rule ``site``).

Static HTML with relative links only, no script or style from the network, so that a copy of
``build/site/`` reads offline:

* ``index.html``: what the thesis found, in a few sentences, the key figures, links;
* ``chapters/NN_*.html``: the four executed chapter notebooks (``build/chapters/``), with their
  local MathJax (``chapters/mathjax/``);
* ``gallery.html``: every registered figure (``figures/<chapter>/<name>.{png,pdf}``) with its
  caption, its config (the ``figures: <chapter>:`` options), the grids of the simulations it
  plots (from the config's runs) and its provenance record (:mod:`thesislib.provenance`);
* ``tables.html``: every registered table rendered, with its caption and its CSV and LaTeX files;
* ``reproduction.pdf``: the manuscript (``build/paper/reproduction.pdf``), when it was built.

A registered figure or table whose file is missing is listed as "not built", without a link.
:func:`local_links` lists the relative links of a page (the test checks that every one resolves).
"""

from __future__ import annotations

import html
import re
import shutil
from pathlib import Path

CHAPTER_TITLES = {
    "ch02": "Chapter 2: Deriving the governing equations of motion",
    "ch03": "Chapter 3: Self-channelisation and levee formation in monodisperse granular flows",
    "ch04": "Chapter 4: Granular fingering on a cone",
    "ch05": "Chapter 5: Bidisperse granular roll waves",
    "summary": "Summary: the master reproduction table",
}

# the figures of the front page (those that exist are shown)
KEY_FIGURES = (
    ("ch03", "fig3_10_sand_thickness_width"),
    ("ch03", "fig3_15_qm85_thickness"),
    ("ch04", "fig4_8_rcrit_fingers"),
    ("ch05", "fig5_12_pde_periodic"),
)

# run parameters that describe a simulation's grid (the models' Params fields)
GRID_KEYS = ("nx", "ny", "nr", "Lx", "Ly", "Lr", "L")

FINDINGS = """
<p>The thesis (F. M. Rocha, <em>Dense granular flows: self-channelisation, fingering and bidisperse
roll waves</em>) studies two processes in dense granular avalanches with a depth-averaged model whose
basal friction is hysteretic (a non-monotonic friction law with static, intermediate and dynamic
regimes).</p>
<ul>
<li><strong>Self-channelisation (chapter 3).</strong> Frictional hysteresis and a depth-averaged
lateral viscous stress together select a unique steady leveed channel: static levees confine a
flowing channel of uniform thickness whose width is set by a force balance, not by the front.
Time-dependent simulations converge to that steady state, follow changes of the supply flux, and
below a critical flux turn into periodic erosion-deposition avalanches.</li>
<li><strong>Fingering on a cone (chapter 4).</strong> A monodisperse flow spreading down a rough
cone thins and slows until its front breaks into fingers; the axisymmetric model predicts the
radius where this happens, and the chapter-3 channel with minimal levees the number of fingers.</li>
<li><strong>Bidisperse roll waves (chapter 5).</strong> Travelling-wave solutions of the bulk flow
with size segregation give distinct regimes of the concentration profile, and time-dependent
simulations show the concertina effect that gathers the large, more frictional particles at the
wave crests.</li>
</ul>
<p>This site shows what the repository <code>thesislib</code> reproduces: every figure and table is
computed by the Snakemake workflow from the library, and each chapter notebook ends with a table of
the reproduced values against the thesis's and the experiments'. Where the two differ, the
notebooks and the manuscript say by how much and why.</p>
"""

STYLE = """
body { font-family: sans-serif; max-width: 72em; margin: 0 auto; padding: 0 1em 3em; line-height: 1.45;
       color: #222; }
nav { padding: .6em 0; border-bottom: 1px solid #ccc; margin-bottom: 1em; }
nav a { margin-right: 1.2em; }
h1 { font-size: 1.6em; } h2 { margin-top: 1.6em; border-bottom: 1px solid #eee; }
.figures { display: flex; flex-wrap: wrap; gap: 1em; }
.key { flex: 1 1 30em; }
.key img { max-width: 100%; border: 1px solid #ddd; }
figure img { max-width: min(100%, 44em); max-height: 32em; border: 1px solid #ddd; }
ul.toc { columns: 2; }
figure { margin: 1.5em 0; padding: .8em; border: 1px solid #e4e4e4; }
figcaption { margin-top: .4em; }
dl.meta { display: grid; grid-template-columns: 8em 1fr; gap: .2em .8em; font-size: .9em; }
dl.meta dt { font-weight: bold; } dl.meta dd { margin: 0; }
code { font-size: .9em; word-break: break-all; }
table.data { border-collapse: collapse; font-size: .85em; margin: .5em 0; display: block; overflow-x: auto; }
table.data th, table.data td { border: 1px solid #ccc; padding: .2em .5em; text-align: left; }
table.data th { background: #f3f3f3; }
.missing { color: #a00; }
"""

PAGES = (("index.html", "Home"), ("gallery.html", "Figures"), ("tables.html", "Tables"))


def chapter_title(chapter: str) -> str:
    """The heading of a chapter key (``ch03``), as the site and the Snakemake report group by it."""
    return CHAPTER_TITLES.get(chapter, chapter)


def rst_escape(text: str) -> str:
    """``text`` as literal reStructuredText (the Snakemake report's captions are RST)."""
    out = re.sub(r"([\\*_`|])", r"\\\1", " ".join(str(text).split()))
    if re.match(r"(\(?[0-9A-Za-z#]{1,3}[.)]|[-+])\s", out):  # a leading "(a) " or "1. " would start a list
        out = "\\" + out
    return out


def _e(text) -> str:
    return html.escape(str(text), quote=True)


def _page(title: str, body: str, extra_links: list[tuple[str, str]] = ()) -> str:
    links = list(PAGES) + list(extra_links)
    nav = " ".join(f'<a href="{href}">{_e(name)}</a>' for href, name in links)
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>{_e(title)}</title>\n<link rel=\"stylesheet\" href=\"style.css\">\n</head>\n<body>\n"
            f"<nav>{nav}</nav>\n<h1>{_e(title)}</h1>\n{body}\n</body>\n</html>\n")


def _copy(src: Path, dst: Path) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(src, dst)


def _grids(spec, config: dict) -> list[str]:
    """One line per distinct grid of the simulations a figure or table reads (``model: nx=..., ...``)."""
    from .simulate import run_params

    inputs = getattr(spec, "inputs", None)
    if inputs is None:
        inputs = getattr(spec.func, "inputs", None)
    paths = inputs(config) if callable(inputs) else []
    grids: dict[str, list[str]] = {}
    for p in paths:
        parts = Path(str(p)).parts
        if len(parts) < 4 or parts[0] != "results":
            continue
        model, run = parts[2], Path(parts[3]).stem
        try:
            par = run_params(config, model, run)
        except (KeyError, ValueError):
            continue
        grid = ", ".join(f"{k} = {par[k]:g}" if isinstance(par[k], (int, float)) else f"{k} = {par[k]}"
                         for k in GRID_KEYS if k in par)
        grids.setdefault(f"{model}: {grid}", []).append(run)
    return [f"{key} (run{'s' if len(runs) > 1 else ''} {', '.join(runs)})" for key, runs in grids.items()]


def _meta(items: list[tuple[str, str]]) -> str:
    return "<dl class=\"meta\">" + "".join(f"<dt>{_e(k)}</dt><dd>{v}</dd>" for k, v in items) + "</dl>"


def _provenance(path: Path) -> str:
    from . import provenance

    try:
        rec = provenance.read(path)
    except (OSError, ValueError):
        rec = {}
    if not rec:
        return "<span class=\"missing\">no provenance record</span>"
    return "; ".join(f"{_e(k)} <code>{_e(v)}</code>" for k, v in rec.items() if k != "target")


def _toc(chapters) -> str:
    items = "".join(f"<li><a href=\"#{_e(c)}\">{_e(chapter_title(c))}</a></li>" for c in dict.fromkeys(chapters))
    return f"<ul class=\"toc\">{items}</ul>"


def _gallery(root: Path, out: Path, config: dict) -> tuple[str, int]:
    from . import figures

    opts = (config or {}).get("figures") or {}
    parts, n_built, current = [], 0, None
    for (chapter, name), spec in figures.registry().items():
        if chapter != current:
            current = chapter
            parts.append(f"<h2 id=\"{_e(chapter)}\">{_e(chapter_title(chapter))}</h2>")
        png, pdf = (root / "figures" / chapter / f"{name}.{ext}" for ext in ("png", "pdf"))
        rel = f"figures/{chapter}/{name}"
        chapter_opts = opts.get(chapter) or {}
        cfg = (", ".join(f"{k} = {v}" for k, v in chapter_opts.items()) or "none")
        grids = _grids(spec, config)
        grid = "<br>".join(_e(g) for g in grids) if grids else "theory only (no simulation); points per curve " \
            "from the options above"
        if png.is_file():
            n_built += 1
            _copy(png, out / f"{rel}.png")
            files = f"<a href=\"{rel}.png\">PNG</a>"
            if pdf.is_file():
                _copy(pdf, out / f"{rel}.pdf")
                files += f" · <a href=\"{rel}.pdf\">PDF</a>"
            img = f"<a href=\"{rel}.png\"><img src=\"{rel}.png\" alt=\"{_e(name)}\" loading=\"lazy\"></a>"
            prov = _provenance(png)
        else:
            files, img, prov = "<span class=\"missing\">not built</span>", "", "—"
        meta = _meta([("files", files), ("config", f"<code>figures: {_e(chapter)}:</code> {_e(cfg)}"),
                      ("grid", grid), ("provenance", prov)])
        parts.append(f"<figure id=\"{_e(chapter)}-{_e(name)}\">{img}<figcaption><strong>{_e(chapter)}/"
                     f"{_e(name)}</strong>: {_e(spec.caption)}{meta}</figcaption></figure>")
    return _toc(c for c, _ in figures.registry()) + "\n".join(parts), n_built


def _tables(root: Path, out: Path, config: dict) -> tuple[str, int]:
    from . import tables

    parts, n_built, current = [], 0, None
    for (chapter, name), spec in tables.registry().items():
        if chapter != current:
            current = chapter
            parts.append(f"<h2 id=\"{_e(chapter)}\">{_e(chapter_title(chapter))}</h2>")
        csv, tex = (root / "tables" / chapter / f"{name}.{ext}" for ext in ("csv", "tex"))
        rel = f"tables/{chapter}/{name}"
        grids = _grids(spec, config)
        if csv.is_file():
            n_built += 1
            _copy(csv, out / f"{rel}.csv")
            files = f"<a href=\"{rel}.csv\">CSV</a>"
            if tex.is_file():
                _copy(tex, out / f"{rel}.tex")
                files += f" · <a href=\"{rel}.tex\">LaTeX</a>"
            df = tables.read_csv(csv)
            body = df.to_html(index=False, na_rep="—", classes="data", border=0, float_format=lambda v: f"{v:.6g}")
            prov = _provenance(csv)
        else:
            files, body, prov = "<span class=\"missing\">not built</span>", "", "—"
        items = [("files", files)] + ([("grid", "<br>".join(_e(g) for g in grids))] if grids else [])
        meta = _meta(items + [("provenance", prov)])
        parts.append(f"<section id=\"{_e(chapter)}-{_e(name)}\"><h3>{_e(chapter)}/{_e(name)}</h3>"
                     f"<p>{_e(spec.caption)}</p>{meta}{body}</section>")
    return _toc(c for c, _ in tables.registry()) + "\n".join(parts), n_built


def _chapters(chapters_dir: Path, out: Path) -> list[str]:
    """Copy the rendered notebooks and their MathJax into ``out/chapters``; their names."""
    names = []
    for page in sorted(chapters_dir.glob("[0-9][0-9]_*.html")) if chapters_dir.is_dir() else []:
        _copy(page, out / "chapters" / page.name)
        names.append(page.name)
    mathjax = chapters_dir / "mathjax"
    if names and mathjax.is_dir():
        shutil.copytree(mathjax, out / "chapters" / "mathjax", dirs_exist_ok=True)
    return names


def build(out, root=None, config: dict | None = None, pdf=None, chapters_dir=None) -> Path:
    """Write the site into ``out`` (created; files already there are replaced) from the
    figures, tables and rendered chapters under ``root`` (default: the repository), with
    ``config`` (the merged workflow config) for the figures' options and grids, and the PDF
    ``pdf`` when given and present.  Returns the path of ``index.html``."""
    from .paths import repo_root

    root = Path(root) if root is not None else repo_root()
    out = Path(out)
    config = config or {}
    chapters_dir = Path(chapters_dir) if chapters_dir is not None else root / "build" / "chapters"
    out.mkdir(parents=True, exist_ok=True)
    (out / "style.css").write_text(STYLE.lstrip(), encoding="utf-8")

    gallery, n_fig = _gallery(root, out, config)
    tables_html, n_tab = _tables(root, out, config)
    chapter_pages = _chapters(chapters_dir, out)
    pdf_link = []
    if pdf is not None and Path(pdf).is_file():
        _copy(Path(pdf), out / "reproduction.pdf")
        pdf_link = [("reproduction.pdf", "Manuscript (PDF)")]

    (out / "gallery.html").write_text(_page("Figure gallery", f"<p>{n_fig} figures built. Each carries "
                                            "its caption, the config options and simulation grids that made it, "
                                            "and its provenance record (git revision, config files, rule).</p>"
                                            + gallery, pdf_link), encoding="utf-8")
    (out / "tables.html").write_text(_page("Tables", f"<p>{n_tab} tables built, each as CSV (with a "
                                           "<code>#</code> provenance header) and LaTeX.</p>" + tables_html,
                                           pdf_link), encoding="utf-8")

    key = []
    for chapter, name in KEY_FIGURES:
        rel = f"figures/{chapter}/{name}.png"
        if (out / rel).is_file():
            from . import figures

            cap = figures.registry()[(chapter, name)].caption
            key.append(f"<div class=\"key\"><a href=\"gallery.html#{chapter}-{name}\"><img src=\"{rel}\" "
                       f"alt=\"{_e(name)}\"></a><p>{_e(cap)}</p></div>")
    chapters_list = "".join(
        f"<li><a href=\"chapters/{n}\">{_e(chapter_title('ch' + n[:2]))}</a> (executed notebook)</li>"
        for n in chapter_pages) or "<li class=\"missing\">the chapter notebooks are not rendered yet</li>"
    pdf_item = ("<li><a href=\"reproduction.pdf\">The manuscript (PDF)</a>: the thesis's claims, how they are "
                "reproduced, and where and why the reproduction differs.</li>" if pdf_link else
                "<li class=\"missing\">The manuscript (PDF) is not built yet.</li>")
    body = (FINDINGS + "<h2>Key figures</h2><div class=\"figures\">" + "".join(key) + "</div>"
            "<h2>Read on</h2><ul>" + chapters_list + pdf_item
            + f"<li><a href=\"gallery.html\">All {n_fig} figures</a>, with caption, config and grid</li>"
            + f"<li><a href=\"tables.html\">All {n_tab} tables</a>, rendered, as CSV and LaTeX</li></ul>")
    index = out / "index.html"
    index.write_text(_page("thesislib: a reproduction of F. M. Rocha's thesis on dense granular flows", body,
                           pdf_link), encoding="utf-8")
    return index


_LINK = re.compile(r"""(?:href|src)\s*=\s*["']([^"']+)["']""", re.I)


def local_links(page) -> list[str]:
    """The links (``href``/``src``) of an HTML page that point at local files (no scheme, no
    bare fragment), without their query or fragment."""
    text = Path(page).read_text(encoding="utf-8", errors="replace")
    out = []
    for link in _LINK.findall(text):
        if re.match(r"^[a-z][a-z0-9+.-]*:", link, re.I) or link.startswith(("#", "//")):
            continue
        out.append(re.split(r"[?#]", link, maxsplit=1)[0])
    return [x for x in out if x]


def add_subparser(sub) -> None:
    s = sub.add_parser("site", help="build the static site (build/site/)")
    s.add_argument("--out", default="build/site", help="output folder")
    s.add_argument("--config", nargs="*", default=[], help="workflow config files (YAML), merged in order")
    s.add_argument("--pdf", nargs="*", default=[], help="the manuscript PDF to include (when it exists)")
    s.add_argument("--root", default=None, help="repository root (figures/, tables/, build/chapters/)")
    s.set_defaults(handler=_cmd_site)


def _cmd_site(args) -> int:
    from .config import load_config
    from .outputs import check_writable

    cfg = load_config(args.config)
    check_writable(Path(args.out) / "index.html", "site page")
    index = build(args.out, root=args.root, config=cfg, pdf=args.pdf[0] if args.pdf else None)
    print(index)
    return 0
