# The whole reproduction: every computed figure and table of the thesis, the
# executed chapter notebooks (HTML) and, later, the paper.
#
#   snakemake --cores all                                  default (laptop) resolution
#   snakemake --cores all --configfile config/paper.yaml   the thesis's resolution
#   snakemake -n                                           list every job
#
# The figures and tables are enumerated from thesislib's registries, so a
# figure function registered in src/thesislib/figures/chXX.py is a target.

from pathlib import Path

from thesislib import config as thesis_config
from thesislib import figures as thesis_figures
from thesislib import reproduced as thesis_reproduced
from thesislib import results as thesis_results
from thesislib import simulate as thesis_simulate
from thesislib import site as thesis_site
from thesislib import tables as thesis_tables
from thesislib.models import registry as thesis_models


configfile: "config/config.yaml"


# the thesislib commands merge config files in order, later ones overriding: the
# default config/config.yaml first, then every --configfile given on the command
# line (workflow.configfiles lists the command-line files before the default)
DEFAULT_CONFIG = Path(workflow.basedir, "config", "config.yaml").resolve()
CONFIG_ARGS = " ".join(
    ["config/config.yaml"] + [str(p) for p in workflow.configfiles if Path(p).resolve() != DEFAULT_CONFIG]
)
# seconds one notebook cell may take (config key notebook_cell_timeout_s; config/paper.yaml raises it)
NOTEBOOK_TIMEOUT_S = thesis_config.notebook_timeout(config)
# Every thesislib command runs its numba kernels on the job's own threads ({threads}: 1 unless the
# rule or a profile's set-threads says more).  Without it numba takes every core for each job, and a
# parallel kernel beside another job waits for its second thread at every region: a thesis-grid 2-D
# step took 12.6-20.0 ms on 2 threads beside one other job against 11.4-11.5 ms on one
# (docs/performance.md section 4).  The results do not depend on the thread count.
NUMBA_THREADS = "NUMBA_NUM_THREADS={threads} "
FIGURES = [f"{c}/{n}" for (c, n) in thesis_figures.registry()]
TABLES = [f"{c}/{n}" for (c, n) in thesis_tables.registry()]
NOTEBOOKS = sorted(p.stem for p in Path(workflow.basedir, "chapters").glob("[0-9][0-9]_*.py"))
# every simulation is its own job: <chapter>: simulations: runs: in the config, one NetCDF
# result file results/<chapter>/<model>/<run>.nc each (thesislib.results.result_path), for every
# model of the registry (thesislib.models.registry), enumerated by thesislib.simulate.simulations
SIM_MODELS = thesis_models.models()  # model name -> ModelSpec (chapter, multithreaded, ...)
SIMULATIONS = [
    str(thesis_results.result_path(chapter, model, run, relative=True))
    for chapter, model, run in thesis_simulate.simulations(config)
]
RESULT_SUFFIX = thesis_results.SUFFIX
# at the grid2x and paper resolutions the workflow also writes the small committed summaries
# reproduced/<resolution>/<chapter>_comparison.csv (thesislib.reproduced; commit them after the run)
RESOLUTION = thesis_reproduced.resolution_of(config)
SUMMARIES = (
    [str(thesis_reproduced.summary_path(RESOLUTION, c, relative=True)) for c in thesis_reproduced.COMPARISONS]
    if RESOLUTION in thesis_reproduced.SUMMARISED
    else []
)
# and at the paper resolution those of the runs beyond the thesis (thesislib summarise <name>):
# the chapter-5 coupled-friction pairs and the 2-D cone runs, each from the analysis that reads it
from thesislib.analysis import ch04_cone2d as _an4c
from thesislib.analysis import ch05 as _an5

BEYOND_SUMMARIES = {
    "ch05_coupling": (_an5.COUPLING_SUMMARY, _an5.coupling_summary_inputs),
    "ch04_cone2d": (_an4c.PAPER_SUMMARY, _an4c.paper_inputs),
}
if RESOLUTION == "paper":
    SUMMARIES += [str(path) for path, _ in BEYOND_SUMMARIES.values()]

# the movie of the 2-D cone run q37 (thesislib.figures.ch04_beyond.write_movie), when the config defines it
CONE2D_MOVIES = [
    f"figures/ch04/cone2d_movie_{r}.gif"
    for r in (config.get("ch04", {}).get("simulations_cone2d", {}).get("runs", {}) or {})
    if r == "q37"
]


wildcard_constraints:
    chapter="ch0[2-5]|summary",  # summary: the master reproduction table (tables/summary/)
    model="|".join(SIM_MODELS),
    run="[A-Za-z0-9_]+",
    name="[A-Za-z0-9_.-]+",
    nb="[0-9][0-9]_[A-Za-z0-9_]+",


def figure_inputs(wildcards):
    spec = thesis_figures.get(wildcards.chapter, wildcards.name)
    return spec.inputs(config)


# the Snakemake report: the workflow's description, a category per chapter, captions in RST
report: "report/workflow.rst"


def report_category(wildcards):
    return thesis_site.chapter_title(wildcards.chapter)


def rst_escape(text):
    """A caption as literal reStructuredText (``*``, ``_``, backquotes and ``|`` are markup there)."""
    return thesis_site.rst_escape(text)


def table_inputs(wildcards):
    func = thesis_tables.get(wildcards.chapter, wildcards.name).func
    inputs = getattr(func, "inputs", None)
    return inputs(config) if inputs else []


rule all:
    input:
        SIMULATIONS,
        expand("figures/{fig}.{ext}", fig=FIGURES, ext=["pdf", "png"]),
        expand("tables/{tab}.{ext}", tab=TABLES, ext=["csv", "tex"]),
        expand("build/chapters/{nb}.html", nb=NOTEBOOKS),
        SUMMARIES,
        "build/paper/reproduction.pdf",
        "build/site",
        CONE2D_MOVIES,


rule warm_numba:
    output:
        "build/numba_warm.stamp",
    log:
        "build/logs/warm_numba.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib warm --stamp {output} > {log} 2>&1"


# one rule per registered model, simulate_<model> (e.g. simulate_avalanche2d), so that a cluster
# profile sets each model's runtime, memory and threads (profiles/slurm); every run is its own job
for _model, _spec in SIM_MODELS.items():

    rule:
        name:
            f"simulate_{_model}"
        input:
            warm="build/numba_warm.stamp",
        output:
            f"results/{_spec.chapter}/{_model}/{{run}}" + RESULT_SUFFIX,
        params:
            model=_model,
            configs=CONFIG_ARGS,
            checkpoint=f"results/{_spec.chapter}/{_model}/{{run}}.ckpt.npz",
            # a checkpoint every 2 wall-clock minutes and every 10 s of simulated time (the runs last
            # 14-300 s simulated and minutes to hours of wall clock), and on SIGINT/SIGTERM
            every="--checkpoint-every 120 --checkpoint-every-sim 10",
        threads: workflow.cores if _spec.multithreaded else 1
        resources:
            runtime=720,
        log:
            f"build/logs/simulations/{_spec.chapter}/{_model}/{{run}}.log",
        conda:
            "envs/thesislib.yaml"
        shell:
            NUMBA_THREADS + "thesislib simulate {params.model} --config {params.configs} --run {wildcards.run} "
            "--out {output} --checkpoint {params.checkpoint} {params.every} --restart --threads {threads} > {log} 2>&1"


rule figure:
    input:
        warm="build/numba_warm.stamp",
        data=figure_inputs,
    output:
        # in the Snakemake report (snakemake --report build/report.html): one caption template,
        # report/figure.rst, reading the registered caption from params; a category per chapter
        pdf=report("figures/{chapter}/{name}.pdf", caption="report/figure.rst", category=report_category,
                   labels=lambda w: {"figure": w.name, "format": "PDF"}),
        png=report("figures/{chapter}/{name}.png", caption="report/figure.rst", category=report_category,
                   labels=lambda w: {"figure": w.name, "format": "PNG"}),
    params:
        configs=CONFIG_ARGS,
        caption=lambda w: rst_escape(thesis_figures.get(w.chapter, w.name).caption),
    log:
        "build/logs/figures/{chapter}/{name}.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib figure {wildcards.chapter} {wildcards.name} --config {params.configs} --rule figure "
        "--out {output.pdf} {output.png} > {log} 2>&1"


rule table:
    input:
        warm="build/numba_warm.stamp",
        data=table_inputs,
    output:
        csv="tables/{chapter}/{name}.csv",
        tex="tables/{chapter}/{name}.tex",
    params:
        configs=CONFIG_ARGS,
    log:
        "build/logs/tables/{chapter}/{name}.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib table {wildcards.chapter} {wildcards.name} --config {params.configs} --rule table "
        "--out {output.csv} {output.tex} > {log} 2>&1"


# MathJax for the rendered chapters, from the installed jupyter-server-mathjax: the pages load
# build/chapters/mathjax/MathJax.js by a relative URL, so that a copy of build/ reads offline
rule mathjax:
    output:
        directory("build/chapters/mathjax"),
    log:
        "build/logs/mathjax.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib mathjax build/chapters > {log} 2>&1"


# the same code (thesislib.render) as tests/test_notebook_render.py: executed with the
# inline backend, figures inline as PNG, math by the local MathJax, no CDN script
rule notebook:
    input:
        source="chapters/{nb}.py",
        warm="build/numba_warm.stamp",
        mathjax="build/chapters/mathjax",
        results=SIMULATIONS,  # notebooks read the simulation results when present
        tables=lambda wildcards: thesis_tables.notebook_inputs(wildcards.nb),  # and these generated tables
    output:
        ipynb="build/notebooks/{nb}.ipynb",
        html="build/chapters/{nb}.html",
    params:
        configs=CONFIG_ARGS,
        timeout=NOTEBOOK_TIMEOUT_S,
    log:
        "build/logs/notebooks/{nb}.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib render-notebook {input.source} --root . --config {params.configs} --timeout {params.timeout} "
        "--ipynb {output.ipynb} --html {output.html} > {log} 2>&1"


# the committed summary of a chapter's runs at the grid2x or paper resolution (never at the default
# one: the wildcard admits only the config's own resolution, so a default run cannot overwrite them)
rule summary:
    input:
        warm="build/numba_warm.stamp",
        data=lambda wildcards: thesis_tables.comparison_inputs(wildcards.chapter, config),
    output:
        "reproduced/{resolution}/{chapter}_comparison.csv",
    wildcard_constraints:
        resolution=RESOLUTION,
        # the chapters with a comparison table (not the other summaries there, e.g. ch05_coupling's)
        chapter="|".join(thesis_reproduced.COMPARISONS),
    params:
        configs=CONFIG_ARGS,
    log:
        "build/logs/summaries/{resolution}/{chapter}.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib summarise {wildcards.chapter} --config {params.configs} --out {output} > {log} 2>&1"

# the committed summaries of the runs beyond the thesis at the paper resolution (BEYOND_SUMMARIES);
# each grows run by run: the runs present now, the committed rows of the others
rule summary_beyond:
    input:
        warm="build/numba_warm.stamp",
        data=lambda wildcards: BEYOND_SUMMARIES[wildcards.name][1](config),
    output:
        "reproduced/paper/{name}_comparison.csv",
    wildcard_constraints:
        name="|".join(BEYOND_SUMMARIES) if RESOLUTION == "paper" else "(?!)",
    params:
        configs=CONFIG_ARGS,
    log:
        "build/logs/summaries/paper/{name}.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib summarise {wildcards.name} --config {params.configs} --out {output} > {log} 2>&1"


# the manuscript (paper/main.typ, Typst) compiled with the repository root as the Typst root
# (thesislib.paper): it depends on its sources and on every figure and table they read.  An
# input that no registered figure or table makes is left to `thesislib paper`, which refuses it
# with one line naming it.
from thesislib import paper as thesis_paper

PAPER_SOURCES = [str(p) for p in thesis_paper.sources(workflow.basedir)]
PAPER_INPUTS = [p for p in thesis_paper.inputs(workflow.basedir) if thesis_paper.target_of(p)]


rule paper:
    input:
        sources=PAPER_SOURCES,
        data=PAPER_INPUTS,
    output:
        "build/paper/reproduction.pdf",
    log:
        "build/logs/paper.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib paper --root . --out {output} > {log} 2>&1"

# ---------------------------------------------------------------- the static site (thesislib.site)
# build/site/: front page, the executed chapters (with their MathJax), the figure gallery, the
# tables and the manuscript PDF; relative links only, so that a copy reads offline. The PDF is an
# input as soon as a rule of the workflow makes it (the manuscript rule).
PAPER_PDF = "build/paper/reproduction.pdf"


def site_pdf(wildcards):
    made = any(str(f) == PAPER_PDF for r in workflow.rules for f in r.output)
    return [PAPER_PDF] if made else []


rule site:
    input:
        figures=expand("figures/{fig}.{ext}", fig=FIGURES, ext=["pdf", "png"]),
        tables=expand("tables/{tab}.{ext}", tab=TABLES, ext=["csv", "tex"]),
        chapters=expand("build/chapters/{nb}.html", nb=NOTEBOOKS),
        mathjax="build/chapters/mathjax",
        pdf=site_pdf,
    output:
        directory("build/site"),
    params:
        configs=CONFIG_ARGS,
    log:
        "build/logs/site.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib site --out {output} --config {params.configs} --pdf {input.pdf} > {log} 2>&1"

# ---------------------------------------------------------------- ch04 beyond the thesis: movie of a 2-D cone run
rule cone2d_movie:
    input:
        "results/ch04/cone2d/{run}" + RESULT_SUFFIX,
    output:
        "figures/ch04/cone2d_movie_{run}.gif",
    params:
        configs=CONFIG_ARGS,
    log:
        "build/logs/figures/ch04/cone2d_movie_{run}.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib movie {input} --out {output} --rule cone2d_movie --config {params.configs} > {log} 2>&1"

# ---- the 2-D cone study (ch04: cone2d_study: in the config; table ch04/cone2d_study): the runs
# cs_<base>_<variant> are ordinary cone2d runs (rule simulate_cone2d); config/cone2d_study.yaml lists them
# (with their base runs, the study's reference rows)
from thesislib.analysis.ch04_cone2d import study_inputs as _cone2d_study_inputs

CONE2D_STUDY = _cone2d_study_inputs(config) if config.get("ch04", {}).get("cone2d_study", {}).get("study") else []


rule cone2d_study:
    input:
        CONE2D_STUDY,
    output:
        "reproduced/cone2d_study/ch04_cone2d_study.csv",
    params:
        configs=CONFIG_ARGS,
    log:
        "build/logs/summaries/cone2d_study.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        NUMBA_THREADS + "thesislib summarise cone2d_study --out {output} --config {params.configs} > {log} 2>&1"


# ---- the face-rule scheme study (ch03: scheme_study: in the config; table ch03/scheme_study):
# the runs ss_<base>_<scheme>_<grid> are ordinary avalanche2d runs (rule simulate), enumerated here
from thesislib.config import scheme_study_runs as _scheme_study_runs

SCHEME_STUDY = [
    str(thesis_results.result_path("ch03", "avalanche2d", run, relative=True)) for run in _scheme_study_runs(config)
]


rule scheme_study:
    input:
        SCHEME_STUDY,
        "tables/ch03/scheme_study.csv",
