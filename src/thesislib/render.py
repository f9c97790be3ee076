"""Render a chapter notebook to a self-contained HTML page, readable offline.

One implementation for the Snakemake ``notebook`` rule (through the
``thesislib render-notebook`` command) and for ``tests/test_render.py``:

1. read the jupytext py:percent chapter ``chapters/NN_*.py``;
2. execute it in a fresh ``python3`` kernel whose environment names the
   repository (``THESISLIB_ROOT``), the workflow configuration
   (``THESISLIB_CONFIG``, config files merged in order) and matplotlib's inline
   backend (``MPLBACKEND``), so that every figure a cell displays is stored in
   the notebook as a PNG, whatever backend the calling process uses;
3. write the executed notebook (``.ipynb``) and export it with nbconvert's
   ``lab`` template to HTML, the images inline (``data:image/png;base64``),
   the math typeset by a local copy of MathJax 2 (``mathjax/MathJax.js``,
   relative to the page, from the PyPI package ``jupyter-server-mathjax``;
   copied by :func:`copy_mathjax`, the ``thesislib mathjax`` command), and
   without the template's require.js and mermaid.js scripts, which load from a
   CDN and which no chapter needs.  The page loads nothing from the network.

Figures in the chapters are displayed once with :func:`show`.
"""

from __future__ import annotations

import os
import shutil
from importlib.util import find_spec
from pathlib import Path

INLINE_BACKEND = "module://matplotlib_inline.backend_inline"
MATHJAX_DIR = "mathjax"  # next to the HTML pages
MATHJAX_CONFIG = "TeX-AMS-MML_HTMLorMML-full,Safe"  # config files shipped by jupyter-server-mathjax
MATHJAX_URL = f"{MATHJAX_DIR}/MathJax.js?config={MATHJAX_CONFIG}"
TEMPLATE_FILE = "thesislib_offline.html.j2"
# nbconvert's lab template without the scripts it loads from CDNs (require.js; mermaid.js,
# imported from a CDN when a page holds a diagram), and with MathJax set to the one web font
# jupyter-server-mathjax ships (STIX-Web; the default TeX fonts are not in the package)
_TEMPLATE = """{%- extends 'index.html.j2' -%}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block html_head_js_mathjax -%}
{{ super() }}
<script type="text/x-mathjax-config">
MathJax.Hub.Config({
    "HTML-CSS": {availableFonts: [], webFont: "STIX-Web", imageFont: null, linebreaks: {automatic: true}},
    SVG: {font: "STIX-Web", linebreaks: {automatic: true}}
});
</script>
{%- endblock html_head_js_mathjax -%}
"""


def show(fig) -> None:
    """Display a matplotlib figure once in a notebook and close it (so that the
    inline backend does not display it a second time at the end of the cell)."""
    import matplotlib.pyplot as plt
    from IPython.display import display

    display(fig)
    plt.close(fig)


def mathjax_source() -> Path:
    """The MathJax 2 tree of the installed ``jupyter-server-mathjax`` (found without importing
    the package, which would import jupyter_server)."""
    spec = find_spec("jupyter_server_mathjax")
    if spec is None or not spec.submodule_search_locations:
        raise ModuleNotFoundError(
            "jupyter-server-mathjax is not installed (pip install jupyter-server-mathjax): "
            "it provides the local MathJax of the rendered chapters"
        )
    src = Path(next(iter(spec.submodule_search_locations))) / "static"
    if not (src / "MathJax.js").is_file():
        raise FileNotFoundError(f"no MathJax.js in {src}")
    return src


def copy_mathjax(dest_dir) -> Path:
    """Copy MathJax to ``<dest_dir>/mathjax`` (where the pages of :func:`to_html` look for it)."""
    dest = Path(dest_dir) / MATHJAX_DIR
    shutil.copytree(mathjax_source(), dest, dirs_exist_ok=True)
    return dest


def kernel_env(root, configs) -> dict[str, str]:
    """Environment of the kernel: this process's, with the repository root, the config files
    (space-separated, relative to the root or absolute) and the inline backend."""
    configs = [str(c) for c in configs]
    if any(" " in c for c in configs):
        raise ValueError(f"configs: config file paths must not contain spaces, got {configs}")
    env = dict(os.environ)
    env["THESISLIB_ROOT"] = str(Path(root).resolve())
    if configs:
        env["THESISLIB_CONFIG"] = " ".join(configs)
    else:
        env.pop("THESISLIB_CONFIG", None)
    env["MPLBACKEND"] = INLINE_BACKEND
    return env


def execute(source, *, root=".", configs=(), timeout=1800):
    """Read a jupytext chapter and execute it (working directory: the repository root);
    returns the executed notebook (nbformat)."""
    import jupytext
    from nbclient import NotebookClient

    if timeout is not None and timeout <= 0:
        raise ValueError(f"timeout: must be positive seconds (or None), got {timeout}")
    nb = jupytext.read(str(source))
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    root = Path(root).resolve()
    client = NotebookClient(nb, timeout=timeout, kernel_name="python3", resources={"metadata": {"path": str(root)}})
    client.execute(env=kernel_env(root, configs))
    return nb


def to_html(nb, html) -> Path:
    """Export an executed notebook to ``html`` (images inline, local MathJax, no CDN script)."""
    from jinja2 import DictLoader
    from nbconvert import HTMLExporter

    exporter = HTMLExporter(
        template_name="lab",
        template_file=TEMPLATE_FILE,
        extra_loaders=[DictLoader({TEMPLATE_FILE: _TEMPLATE})],
        mathjax_url=MATHJAX_URL,
    )
    body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": Path(html).stem}})
    html = Path(html)
    html.parent.mkdir(parents=True, exist_ok=True)
    html.write_text(body, encoding="utf-8")
    return html


def render_notebook(source, html, *, ipynb=None, root=".", configs=(), timeout=1800):
    """Execute ``source`` and write ``html`` (and the executed notebook to ``ipynb`` if given);
    returns the executed notebook.  MathJax is expected in ``<html's folder>/mathjax``
    (:func:`copy_mathjax`)."""
    import nbformat

    nb = execute(source, root=root, configs=configs, timeout=timeout)
    if ipynb is not None:
        Path(ipynb).parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, str(ipynb))
    to_html(nb, html)
    return nb


def _cmd_render(args) -> int:
    render_notebook(args.source, args.html, ipynb=args.ipynb, root=args.root, configs=args.config,
                    timeout=args.timeout)
    return 0


def _cmd_mathjax(args) -> int:
    print(copy_mathjax(args.dest))
    return 0


def add_subparser(subparsers) -> None:
    s = subparsers.add_parser("render-notebook", help="execute a chapter notebook and render it to HTML")
    s.add_argument("source", help="chapter notebook, jupytext py:percent (chapters/NN_name.py)")
    s.add_argument("--html", required=True, help="HTML page to write (MathJax expected in its folder/mathjax)")
    s.add_argument("--ipynb", default=None, help="executed notebook to write")
    s.add_argument("--config", nargs="*", default=[], help="workflow config files (YAML), merged in order")
    s.add_argument("--root", default=".", help="repository root (THESISLIB_ROOT of the kernel)")
    s.add_argument("--timeout", type=float, default=1800.0, help="seconds allowed per cell")
    s.set_defaults(handler=_cmd_render)

    s = subparsers.add_parser("mathjax", help="copy the local MathJax next to the rendered chapters")
    s.add_argument("dest", help="folder of the HTML pages (MathJax goes to DEST/mathjax)")
    s.set_defaults(handler=_cmd_mathjax)
