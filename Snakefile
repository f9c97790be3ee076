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

from thesislib import figures as thesis_figures
from thesislib import results as thesis_results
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
FIGURES = [f"{c}/{n}" for (c, n) in thesis_figures.registry()]
TABLES = [f"{c}/{n}" for (c, n) in thesis_tables.registry()]
NOTEBOOKS = sorted(p.stem for p in Path(workflow.basedir, "chapters").glob("[0-9][0-9]_*.py"))
# every simulation is its own job: <chapter>: simulations: runs: in the config, one NetCDF
# result file results/<chapter>/<model>/<run>.nc each (thesislib.results.result_path), for every
# model of the registry (thesislib.models.registry)
SIM_MODELS = thesis_models.models()  # model name -> ModelSpec (chapter, multithreaded, ...)
SIMULATIONS = [
    str(thesis_results.result_path(spec.chapter, model, run, relative=True))
    for model, spec in SIM_MODELS.items()
    for run in (config.get(spec.chapter, {}).get("simulations", {}).get("runs", {}) or {})
]
RESULT_SUFFIX = thesis_results.SUFFIX


wildcard_constraints:
    chapter="ch0[2-5]",
    model="|".join(SIM_MODELS),
    run="[A-Za-z0-9_]+",
    name="[A-Za-z0-9_.-]+",
    nb="[0-9][0-9]_[A-Za-z0-9_]+",


def figure_inputs(wildcards):
    spec = thesis_figures.get(wildcards.chapter, wildcards.name)
    return spec.inputs(config)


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


rule warm_numba:
    output:
        "build/numba_warm.stamp",
    log:
        "build/logs/warm_numba.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        "thesislib warm --stamp {output} > {log} 2>&1"


rule simulate:
    input:
        warm="build/numba_warm.stamp",
    output:
        "results/{chapter}/{model}/{run}" + RESULT_SUFFIX,
    params:
        configs=CONFIG_ARGS,
        checkpoint="results/{chapter}/{model}/{run}.ckpt.npz",
        # a checkpoint every 2 wall-clock minutes and every 10 s of simulated time (the runs last
        # 14-300 s simulated and minutes to hours of wall clock), and on SIGINT/SIGTERM
        every="--checkpoint-every 120 --checkpoint-every-sim 10",
    threads: lambda wildcards: workflow.cores if SIM_MODELS[wildcards.model].multithreaded else 1
    resources:
        runtime=720,
    log:
        "build/logs/simulations/{chapter}/{model}/{run}.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        "thesislib simulate {wildcards.model} --config {params.configs} --run {wildcards.run} "
        "--out {output} --checkpoint {params.checkpoint} {params.every} --restart --threads {threads} > {log} 2>&1"


rule figure:
    input:
        warm="build/numba_warm.stamp",
        data=figure_inputs,
    output:
        pdf="figures/{chapter}/{name}.pdf",
        png="figures/{chapter}/{name}.png",
    params:
        configs=CONFIG_ARGS,
    log:
        "build/logs/figures/{chapter}/{name}.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        "thesislib figure {wildcards.chapter} {wildcards.name} --config {params.configs} "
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
        "thesislib table {wildcards.chapter} {wildcards.name} --config {params.configs} "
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
        "thesislib mathjax build/chapters > {log} 2>&1"


# the same code (thesislib.render) as tests/test_notebook_render.py: executed with the
# inline backend, figures inline as PNG, math by the local MathJax, no CDN script
rule notebook:
    input:
        source="chapters/{nb}.py",
        warm="build/numba_warm.stamp",
        mathjax="build/chapters/mathjax",
        results=SIMULATIONS,  # notebooks read the simulation results when present
    output:
        ipynb="build/notebooks/{nb}.ipynb",
        html="build/chapters/{nb}.html",
    params:
        configs=CONFIG_ARGS,
    log:
        "build/logs/notebooks/{nb}.log",
    conda:
        "envs/thesislib.yaml"
    shell:
        "thesislib render-notebook {input.source} --root . --config {params.configs} --timeout 1800 "
        "--ipynb {output.ipynb} --html {output.html} > {log} 2>&1"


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
