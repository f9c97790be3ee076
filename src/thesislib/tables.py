"""Tables of the thesis (parameters and derived quantities) as workflow outputs.

A table function takes the workflow ``config`` (a dict, possibly empty) and
returns a :class:`pandas.DataFrame`; :func:`register_table` makes it a
Snakemake target ``tables/<chapter>/<name>.{csv,tex}``.  Values are stored in
the units named in the column headers (conversions from SI happen here).
The derived and comparison tables are computed by :mod:`thesislib.analysis`;
this module imports no figure module (figures and tables both sit on top of
analysis).  Tables that read simulation results name them through an
``inputs`` attribute (a callable of the config returning Snakemake targets).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import pandas as pd

from . import friction as fr
from . import reproduced
from .analysis import ch03 as an3
from .analysis import ch04 as an4
from .analysis import ch05 as an5
from .analysis import digitised as an_dig
from .analysis import face_rules as anfr
from .materials import CH5_TABLE1, GLASS_CONE, GLASS_FELIX2004, SAND_TAKAGI2011, Material, rad


@dataclass(frozen=True)
class TableSpec:
    chapter: str
    name: str
    func: Callable
    caption: str


_TABLES: dict[tuple[str, str], TableSpec] = {}


def register_table(chapter: str, name: str, caption: str):
    def deco(func):
        _TABLES[(chapter, name)] = TableSpec(chapter, name, func, caption)
        return func

    return deco


def registry() -> dict[tuple[str, str], TableSpec]:
    """All registered tables (every one is defined in this module)."""
    return dict(sorted(_TABLES.items()))


def get(chapter: str, name: str) -> TableSpec:
    reg = registry()
    try:
        return reg[(chapter, name)]
    except KeyError:
        known = ", ".join(f"{c}/{n}" for c, n in reg)
        raise KeyError(f"no table {chapter}/{name}; known tables: {known}") from None


# ------------------------------------------------------------------ writers
def _latex_escape(s: str) -> str:
    for a, b in (("\\", r"\textbackslash{}"), ("&", r"\&"), ("%", r"\%"), ("_", r"\_"), ("#", r"\#")):
        s = s.replace(a, b)
    return s


def _fmt(v) -> str:
    if isinstance(v, float):
        if math.isnan(v):
            return "--"
        return f"{v:.4g}"
    return _latex_escape(str(v))


def to_latex(df: pd.DataFrame, caption: str, label: str) -> str:
    """A plain LaTeX tabular (booktabs) with a caption; no extra dependency."""
    cols = [str(c) for c in df.columns]
    lines = [
        r"\begin{table}",
        r"\centering",
        rf"\caption{{{_latex_escape(caption)}}}",
        rf"\label{{{label}}}",
        r"\begin{tabular}{" + "l" * len(cols) + "}",
        r"\toprule",
        " & ".join(_latex_escape(c) for c in cols) + r" \\",
        r"\midrule",
    ]
    for _, row in df.iterrows():
        lines.append(" & ".join(_fmt(v) for v in row.tolist()) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}", r"\end{table}", ""]
    return "\n".join(lines)


TABLE_FORMATS = (".csv", ".tex")


def check_formats(paths) -> None:
    """ValueError naming the first path whose suffix is not a table format (:data:`TABLE_FORMATS`)."""
    for p in [paths] if isinstance(paths, (str, Path)) else paths:
        if Path(p).suffix not in TABLE_FORMATS:
            raise ValueError(f"unknown table format {Path(p).suffix!r} of {str(p)!r}; valid: {list(TABLE_FORMATS)}")


def write(df: pd.DataFrame, paths, caption: str, label: str, provenance=None) -> None:
    """Write ``df`` to each path, CSV or LaTeX from the suffix (checked first: nothing is written
    when one suffix is unknown); ``provenance`` (a :class:`thesislib.provenance.Record`) heads
    the file as comment lines, ``#`` in CSV, ``%`` in LaTeX."""
    from .provenance import comment_lines

    check_formats(paths)
    for p in [paths] if isinstance(paths, (str, Path)) else paths:
        p = Path(p)
        p.parent.mkdir(parents=True, exist_ok=True)
        if p.suffix == ".csv":
            body = df.to_csv(index=False, float_format="%.6g", lineterminator="\n")
            p.write_text(comment_lines(provenance, "#") + body, encoding="utf-8")
        else:
            p.write_text(comment_lines(provenance, "%") + to_latex(df, caption, label), encoding="utf-8")


def read_csv(path, **kwargs) -> pd.DataFrame:
    """Read a table written by :func:`write`: the leading ``#`` provenance lines skipped (only
    those: a ``#`` inside a value is kept, as pandas' ``comment="#"`` would not)."""
    with Path(path).open(encoding="utf-8") as fh:
        skip = 0
        for line in fh:
            if not line.startswith("#"):
                break
            skip += 1
    return pd.read_csv(path, skiprows=skip, **kwargs)


# ------------------------------------------------------------ parameter tables
def material_parameter_rows(mat: Material) -> dict:
    row = {
        "material": mat.name,
        "zeta [deg]": rad(mat.zeta),
        "zeta1 [deg]": rad(mat.zeta1),
        "zeta2 [deg]": rad(mat.zeta2),
        "zeta3 [deg]": rad(mat.zeta3) if mat.zeta3 is not None else float("nan"),
        "beta [-]": mat.beta,
        "L [mm]": mat.L * 1e3,
        "Gamma [-]": mat.Gamma,
        "Lambda [-]": mat.Lambda if mat.Lambda is not None else float("nan"),
        "beta* [-]": mat.beta_star,
        "kappa [-]": mat.kappa,
        "d [mm]": mat.d * 1e3 if mat.d is not None else float("nan"),
        "rho [kg/m3]": mat.rho,
    }
    return row


def derived_threshold_rows(mat: Material) -> dict:
    t = fr.thresholds(mat)
    return {
        "material": mat.name,
        "zeta [deg]": rad(mat.zeta),
        "gamma [-]": t["gamma"],
        "beta* [-]": t["beta_star"],
        "h_stop [mm]": t["h_stop"] * 1e3,
        "h* [mm]": t["h_star"] * 1e3,
        "h_start [mm]": t.get("h_start", float("nan")) * 1e3,
        "nu [m^1.5/s]": t["nu"],
    }


@register_table("ch03", "table3_1_parameters",
                "Chapter 3 table 1: friction-law parameters for sand (Takagi et al. 2011) and glass beads (Felix & "
                "Thomas 2004).")
def table3_1(config=None) -> pd.DataFrame:
    return pd.DataFrame([material_parameter_rows(m) for m in (SAND_TAKAGI2011, GLASS_FELIX2004)])


@register_table("ch02", "derived_thresholds",
                "Derived thresholds h_stop = gamma L, h* = Lambda h_stop, h_start and the viscosity coefficient nu "
                "(2.1.61) for the chapter-3 materials at their slope angles.")
def derived_thresholds(config=None) -> pd.DataFrame:
    return pd.DataFrame([derived_threshold_rows(m) for m in (SAND_TAKAGI2011, GLASS_FELIX2004)])


@register_table("ch04", "table4_1_parameters",
                "Chapter 4 table 1: friction-law parameters of the glass beads on the cone (beta* given directly), "
                "with derived thresholds.")
def table4_1(config=None) -> pd.DataFrame:
    row = material_parameter_rows(GLASS_CONE)
    row.update({k: v for k, v in derived_threshold_rows(GLASS_CONE).items() if k not in row})
    return pd.DataFrame([row])


@register_table("ch05", "table5_1_parameters",
                "Chapter 5 table 1: pure-phase parameters of the small (S) and large (L) particles; mixtures follow "
                "(3.14)-(3.17).")
def table5_1(config=None) -> pd.DataFrame:
    c = CH5_TABLE1
    return pd.DataFrame(
        [
            {"constituent": "small (S)", "zeta1 [deg]": rad(c.zeta1_S), "zeta2 [deg]": rad(c.zeta2_S),
             "beta [-]": c.beta_S, "L [mm]": c.L_S * 1e3},
            {"constituent": "large (L)", "zeta1 [deg]": rad(c.zeta1_L), "zeta2 [deg]": rad(c.zeta2_L),
             "beta [-]": c.beta_L, "L [mm]": c.L_L * 1e3},
        ]
    ).assign(**{"zeta [deg]": rad(c.zeta), "chi [-]": c.chi})


# ------------------------------------------------------------ derived and comparison tables
@register_table("ch03", "kappa_check",
                "H_min and H_max relative to h* for kappa = 1 ... 1e-3 (sand, glass beads, and the Mangeney et al. "
                "2007 law).")
def table_kappa(config=None) -> pd.DataFrame:
    return an3.kappa_check_rows()


@register_table("ch03", "derived_steady",
                "Derived steady-channel quantities (section 3.3-3.5): thresholds, nu, existence range, Q_min and the "
                "boundary-layer widths (3.27)-(3.28) at H_min for sand and glass beads.")
def table_derived(config=None) -> pd.DataFrame:
    return pd.DataFrame([an3.derived_rows(m) for m in (an3.SAND, an3.GLASS)])


@register_table("ch03", "simulation_comparison",
                "Chapter 3 section 4: computed values of the 2-D runs (grid in the 'grid' column) against the steady "
                "theory (thesislib.channel), the thesis's statements and the quoted data.")
def table_simulation_comparison(config=None) -> pd.DataFrame:
    # a row per user-digitised point of figs 3.10 and 3.12 (data/digitised/, when present)
    # the qm16 period and deposit rows quote the face rules' effect on their grid and on the thesis grid
    study = anfr.study_rows(config)  # once: it continues the qm85 deposits of the study runs present
    rows = anfr.with_scheme_notes(comparison("ch03", config), study, thesis_nx=anfr.thesis_nx(config))
    # the face-rule scheme study (rows per scheme and grid) and a row per user-digitised point of
    # figs 3.10 and 3.12 (data/digitised/, when present)
    extra = anfr.comparison_rows(config, study) + an_dig.comparison_rows(CH03_DIGITISED, config)
    if extra:
        rows = pd.concat([rows, pd.DataFrame(extra)], ignore_index=True)
    return reproduced.thesis_grid_column("ch03", rows, config)


CH03_DIGITISED = ("fig3_10_sand_thickness_width", "fig3_12_glass")
table_simulation_comparison.inputs = lambda config: (comparison_inputs("ch03", config)
                                                     + an_dig.inputs(*CH03_DIGITISED)(config) + summary_inputs("ch03")
                                                     + anfr.study_inputs(config) + anfr.summary_inputs())


@register_table("ch04", "cone_geometry",
                "Chapter 4 section 2: the cone geometry as quoted, and what follows from it (slope and slant length "
                "from base radius and height; the developed cone).")
def table_cone_geometry(config=None) -> pd.DataFrame:
    return an4.cone_geometry_rows()


@register_table("ch04", "rcrit_fingers",
                "Chapter 4 section 4: critical radius and number of fully developed fingers of the axisymmetric model "
                "for each flux of the sweep (grid in the 'nr' column).")
def table_rcrit_fingers(config=None) -> pd.DataFrame:
    return reproduced.thesis_grid_column("ch04", an4.rcrit_fingers_rows(an4.sweep(config)), config)


table_rcrit_fingers.inputs = lambda config: an4.inputs_sweep(config) + summary_inputs("ch04")


@register_table("ch05", "pde_wave_comparison",
                "Section 6 PDE runs against the inviscid travelling waves (same inflow flux and forcing "
                "frequency or front spacing) and the measured wave speeds and amplitudes.")
def table_pde_wave_comparison(config=None) -> pd.DataFrame:
    return reproduced.thesis_grid_column("ch05", comparison("ch05", config), config)


table_pde_wave_comparison.inputs = lambda config: comparison_inputs("ch05", config) + summary_inputs("ch05")


# ------------------------------------------------------------------ resolutions and convergence
#: the runs of the chapter comparisons whose rows carry their run's name (a summary may grow run by run)
RUN_ROWS = {"ch03": an3.SIM_RUNS, "ch05": an5.PDE_RUNS}


def comparison(chapter: str, config=None, runs=None) -> pd.DataFrame:
    """The chapter's comparison rows at the config's own resolution, without the thesis-grid
    column: what ``reproduced/<resolution>/<chapter>_comparison.csv`` holds
    (:mod:`thesislib.reproduced`).  Chapter 4: the r_crit sweep and the two measured fluxes.
    ``runs``: chapters 3 and 5, the rows of these runs only (default: every run, :data:`RUN_ROWS`)."""
    if chapter == "ch03":
        return pd.DataFrame(an3.comparison_rows({r: an3.load_run(r) for r in (runs or an3.SIM_RUNS)}))
    if chapter == "ch04":
        runs = an4.sweep_runs(config) + an4.measured_flux_runs(config)
        return an4.rcrit_fingers_rows(an4.sweep(config, runs=runs))
    if chapter == "ch05":
        return an5.pde_comparison({r: an5.load_sim(r) for r in (runs or an5.PDE_RUNS)})
    raise ValueError(f"chapter must be one of {', '.join(reproduced.COMPARISONS)}, got {chapter!r}")


# the generated tables a chapter notebook reads (when present; else the committed summary they are made
# from): inputs of the workflow's notebook rule, so that a render never runs before them
NOTEBOOK_READS = {"ch03": [("ch03", "face_rules_1d")]}


def notebook_inputs(notebook: str) -> list[str]:
    """Snakemake targets of the generated tables the chapter notebook ``notebook`` (e.g.
    ``03_self_channelisation``) reads: :data:`NOTEBOOK_READS` of its chapter."""
    chapter = "ch" + notebook.split("_", 1)[0]
    return [f"tables/{c}/{n}.csv" for c, n in NOTEBOOK_READS.get(chapter, []) if (c, n) in _TABLES]


def comparison_inputs(chapter: str, config) -> list:
    """Snakemake targets of the runs :func:`comparison` reads."""
    if chapter == "ch03":
        return an3.inputs(*an3.SIM_RUNS)(config)
    if chapter == "ch04":
        return an4.inputs_sweep(config) + an4.inputs_measured(config)
    return an5.sim_inputs(*an5.PDE_RUNS)(config)


def summary_inputs(chapter: str) -> list:
    """The committed summaries of ``chapter`` that exist (inputs of the tables that read them)."""
    paths = [reproduced.summary_path(r, chapter, relative=True) for r in reproduced.SUMMARISED]
    return [str(p) for p in paths if (reproduced.repo_root() / p).exists()]


def _register_convergence(chapter: str, what: str):
    @register_table(chapter, "convergence",
                    f"{what} on the default grid, twice the default grid and the thesis grid (committed summaries "
                    "reproduced/<resolution>/ for the grids the workflow did not run itself), the relative change "
                    "from each grid to the next and the observed order of convergence where three grids give one.")
    def table(config=None) -> pd.DataFrame:
        return reproduced.convergence_rows(chapter, comparison(chapter, config), config,
                                           grid_cells=lambda res, row: reproduced.grid_cells(chapter, res, row))

    table.inputs = lambda config: comparison_inputs(chapter, config) + summary_inputs(chapter)
    return table


table_ch03_convergence = _register_convergence("ch03", "Chapter 3 section 4: every compared quantity of the 2-D runs")
table_ch04_convergence = _register_convergence("ch04", "Chapter 4 section 4: r_crit, t_crit and the finger number")
table_ch05_convergence = _register_convergence("ch05", "Chapter 5 section 6: wave speed, wavelength and amplitude")


@register_table("ch03", "inviscid_glass",
                "Section 3.2, fig. 3.7: the widest (H = h*) and narrowest (H = h_start) inviscid channels of glass "
                "beads at 25 deg and 12 g/s, with the parameters of ch. 3 table 1 and with beta = 0.136 of ch. 4 "
                "table 1.")
def table_inviscid_glass(config=None) -> pd.DataFrame:
    return an3.inviscid_glass_rows()

# ------------------------------------------------------------ the master reproduction table (chapter "summary")
from .analysis import summary as _summary  # noqa: E402  (one block, appended)
from .paths import repo_root as _repo_root  # noqa: E402


def chapter_tables(config=None, keys=None) -> dict:
    """{(chapter, name): DataFrame} of the registered chapter tables ``keys`` (default: those the master
    table reads, :func:`thesislib.analysis.summary.needed_tables`), each made by its own table function."""
    keys = keys or _summary.needed_tables()
    # the tables that read results first: a missing result is reported before any theory is computed
    order = sorted(keys, key=lambda k: getattr(get(*k).func, "inputs", None) is None)
    return {key: get(*key).func(config) for key in order}


def thesis_grid_tables(root=None) -> dict:
    """{chapter: DataFrame} of ``reproduced/paper/<chapter>_comparison.csv`` (the thesis-resolution
    summaries, :mod:`thesislib.reproduced`; a chapter whose file is missing has not been run at the
    thesis resolution yet).  ``root``: another repository root (tests)."""
    out = {}
    for chapter in _summary.COMPARISON_TABLES:
        p = reproduced.summary_path("paper", chapter, relative=True)
        p = (Path(root) if root is not None else _repo_root()) / p
        if p.is_file():
            out[chapter] = reproduced.read_summary(p)[0]
    return out


@register_table("summary", "reproduction",
                "Every number the thesis states (data/thesis_numbers.csv) beside the value reproduced on the default "
                "grid and on the thesis grid (reproduced/paper/), the relative difference and why they differ.")
def table_reproduction(config=None) -> pd.DataFrame:
    return _summary.reproduction_rows(_summary.read_numbers(), chapter_tables(config), thesis_grid_tables())


@register_table("summary", "paper_runs",
                "The measured cost of config/paper.yaml: every simulation of it with its grid, wall time (one run, "
                "summed over checkpoint restarts; threads and the load beside it vary) and the revision that made it, "
                "from the headers of the committed summaries reproduced/paper/; status 'not made yet' where a summary "
                "lists the run as missing, 'not summarised' where none keeps it; last rows: the totals by chapter.")
def table_paper_runs(config=None) -> pd.DataFrame:
    df = reproduced.paper_runs()
    made = df["wall_s"].notna()
    out = pd.DataFrame({"chapter": df["chapter"], "model": df["model"], "run": df["run"], "grid": df["grid"],
                        "wall time [s]": df["wall_s"].round(1), "made by": df["made_by"],
                        "recorded in": df["summary"], "status": df["status"]})
    by = [(f"chapter {c[2:].lstrip('0')}", df["chapter"] == c) for c in dict.fromkeys(df["chapter"])]
    totals = [{"chapter": label, "model": "", "run": f"{int((sel & made).sum())} of {int(sel.sum())} runs measured",
               "grid": "", "wall time [s]": round(float(df.loc[sel & made, "wall_s"].sum()), 1),
               "made by": "", "recorded in": "",
               "status": f"sum of the runs measured, one after the other: "
                         f"{float(df.loc[sel & made, 'wall_s'].sum()) / 3600.0:.2f} h"}
              for label, sel in [*by, ("all", pd.Series(True, index=df.index))]]
    return pd.concat([out, pd.DataFrame(totals)], ignore_index=True)


table_paper_runs.inputs = lambda config: [p.relative_to(reproduced.repo_root()).as_posix()
                                          for p in reproduced.paper_summary_files()]


def summary_inputs_paper() -> list[str]:
    """The committed thesis-resolution summaries that exist (inputs of the master table)."""
    return [str(reproduced.summary_path("paper", c, relative=True)) for c in thesis_grid_tables()]


def _reproduction_inputs(config) -> list[str]:
    out = [f"data/{_summary.NUMBERS_FILE}"]
    for key in _summary.needed_tables():
        inputs = getattr(get(*key).func, "inputs", None)
        out += [p for p in (inputs(config) if inputs else []) if p not in out]
    out += summary_inputs_paper()
    return out


table_reproduction.inputs = _reproduction_inputs

# ------------------------------------------------------------------ ch04 beyond the thesis: steady onset
from .analysis import ch04_steady as an4s  # noqa: E402


@register_table("ch04", "steady_onset",
                "Beyond the thesis (ch. 4 section 5): steady axisymmetric onset radius r* (Fr first falls to beta*; "
                "inviscid and viscous, gate state 4.3) and its flow-rule limit, against the time-dependent r_Fr_min "
                "and r_crit (grid in the 'nr' column) and the measured r_crit.")
def table_steady_onset(config=None) -> pd.DataFrame:
    return an4s.table_rows(an4s.comparison(config))


table_steady_onset.inputs = an4s.inputs


@register_table("ch04", "steady_onset_fits",
                "Linear fits r = slope Q + intercept of the steady onset, the time-dependent radii and the two "
                "measured critical radii (the r_crit(Q) offset decomposed).")
def table_steady_onset_fits(config=None) -> pd.DataFrame:
    return an4s.fits(an4s.comparison(config))


table_steady_onset_fits.inputs = an4s.inputs


# ------------------------------------------------------------------ ch04 beyond the thesis: the 2-D cone
from .analysis import ch04_cone2d as an4c  # noqa: E402


@register_table("ch04", "cone2d_fingers",
                "Beyond the thesis: the 2-D developed-cone runs (grid and gate perturbation in their columns): "
                "break-up time and radius (mean front when the first material stops, as measured), fingers reaching "
                "the bottom, their width and spacing, against the axisymmetric r_crit and (4.4)-(4.6); below the "
                "config's own runs (source results/), those of config/paper.yaml (508 x 768 cells, 96 gate modes) "
                "from the committed summary reproduced/paper/ch04_cone2d_comparison.csv.")
def table_cone2d_fingers(config=None) -> pd.DataFrame:
    return an4c.table_rows(an4c.with_paper_rows(an4c.comparison(config), config, an4c.load_paper_summary()))


table_cone2d_fingers.inputs = lambda config: (an4c.inputs(config) + an4.inputs_sweep(config)
                                              + an4c.paper_summary_inputs(config))


@register_table("ch04", "cone2d_study",
                "Beyond the thesis: the 2-D cone runs under refinement of the grid and under changes of the gate "
                "perturbation (amplitude, modes, seed), of the run length and, at 30 % amplitude, of the flux, each "
                "beside its reference run of the default config: break-up, fingers at the bottom, the most flowing "
                "streams on one circle, the narrowest flowing passage, the front's azimuthal spread (column source: "
                "results/ or the committed summary reproduced/cone2d_study/).")
def table_cone2d_study(config=None) -> pd.DataFrame:
    return an4c.study_table_rows(an4c.study_rows(config))


table_cone2d_study.inputs = lambda config: an4c.study_inputs(config) + an4c.study_summary_inputs()


@register_table("ch04", "cone2d_study_findings",
                "Beyond the thesis: what the 2-D cone study shows, as numbers: break-up radius and fingers at the "
                "bottom under grid refinement (dr = 4, 2, 1 mm) with the 2 % and the 30 % gate perturbation, their "
                "ranges over the 30 s runs at Q = 37 cm3/s by amplitude, and the fits r_crit = a Q + b across the "
                "fluxes (thesislib.analysis.ch04_cone2d.study_findings).")
def table_cone2d_study_findings(config=None) -> pd.DataFrame:
    return an4c.study_findings(an4c.study_rows(config))


table_cone2d_study_findings.inputs = table_cone2d_study.inputs


@register_table("ch05", "coupling_comparison",
                "Beyond the thesis (issue 14): the section-6 runs with the effectively monodisperse friction of phi0 "
                "(the thesis's model) and with the friction of the local concentration phi(x, t), beside the inviscid "
                "travelling wave of phi0 and the measured speeds, wavelength and amplitudes; 10 000-cell columns "
                "when the config/ch05_grid2.yaml runs are present, 50 000-cell (thesis grid) columns from the "
                "committed summary reproduced/paper/ch05_coupling_comparison.csv.")
def table_coupling_comparison(config=None) -> pd.DataFrame:
    runs = {r: an5.load_sim(r) for pair in an5.COUPLED_RUNS.items() for r in pair}
    for r in list(runs):
        d = an5.load_optional(r + an5.GRID2_SUFFIX)
        if d is not None:
            runs[r + an5.GRID2_SUFFIX] = d
    df = an5.coupling_comparison(runs)
    if an5.is_thesis_resolution(config):
        return df  # its own columns are the thesis grid
    return an5.with_thesis_grid(df, an5.load_coupling_summary())


def _coupling_inputs(config) -> list:
    # the committed thesis-grid summary, read by a run of another resolution when it has been made
    got = [an5.COUPLING_SUMMARY.as_posix()] if (not an5.is_thesis_resolution(config) and (
        reproduced.repo_root() / an5.COUPLING_SUMMARY).exists()) else []
    return list(an5.sim_inputs(*(r for pair in an5.COUPLED_RUNS.items() for r in pair))(config)) + got


table_coupling_comparison.inputs = _coupling_inputs

@register_table("ch03", "scheme_study",
                "The face rules of the central scheme (numerics.core.face_speeds) in the 2-D runs: qm16 wave period, "
                "deposit (10th percentile) and crest at x = 1.25 m over 100-200 s and front arrival; qm85 channel "
                "thickness and widths at 91 s and levee creep at 110 s; per scheme and grid (column source: "
                "results/ or the committed summary of runs not made here).")
def table_scheme_study(config=None) -> pd.DataFrame:
    return anfr.study_rows(config)


table_scheme_study.inputs = lambda config: anfr.study_inputs(config) + anfr.summary_inputs()


@register_table("ch03", "face_rules_1d",
                "The 1-D analogue of the 16 g/s run (the basal law of sand at 32 deg on a line, the y = 0 section "
                "of the inflow, q = 1e-4 m^2/s): wave period, deposit and crest at x = 1.25 m over 100-200 s "
                "per scheme and dx.")
def table_face_rules_1d(config=None) -> pd.DataFrame:
    return anfr.line_study(config)


table_face_rules_1d.inputs = anfr.line_inputs


@register_table("ch03", "scheme_effects",
                "How much the face rules move the erosion-deposition waves, per grid: period, deposit and crest at "
                "x = 1.25 m over 100-200 s of the 1-D analogue and of the 2-D qm16 runs, the range over the schemes "
                "run, both rules minus the standard KT speeds, the main effect of each rule where all four schemes "
                "were run, and the ratio of |rules - kt| to that on the next coarser grid.")
def table_scheme_effects(config=None) -> pd.DataFrame:
    return anfr.effects_table(config)


table_scheme_effects.inputs = anfr.effects_inputs
