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
from .analysis import ch03 as an3
from .analysis import ch04 as an4
from .analysis import ch05 as an5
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


def write(df: pd.DataFrame, paths, caption: str, label: str) -> None:
    """Write ``df`` to each path, CSV or LaTeX from the suffix (checked first: nothing is written
    when one suffix is unknown)."""
    check_formats(paths)
    for p in [paths] if isinstance(paths, (str, Path)) else paths:
        p = Path(p)
        p.parent.mkdir(parents=True, exist_ok=True)
        if p.suffix == ".csv":
            df.to_csv(p, index=False, float_format="%.6g", lineterminator="\n")
        else:
            p.write_text(to_latex(df, caption, label))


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
    return pd.DataFrame(an3.comparison_rows({r: an3.load_run(r) for r in an3.SIM_RUNS}) + anfr.comparison_rows(config))


table_simulation_comparison.inputs = lambda config: an3.inputs(*an3.SIM_RUNS)(config) + anfr.study_inputs(config)


@register_table("ch04", "cone_geometry",
                "Chapter 4 section 2: the cone geometry as quoted, and what follows from it (slope and slant length "
                "from base radius and height; the developed cone).")
def table_cone_geometry(config=None) -> pd.DataFrame:
    return an4.cone_geometry_rows()


@register_table("ch04", "rcrit_fingers",
                "Chapter 4 section 4: critical radius and number of fully developed fingers of the axisymmetric model "
                "for each flux of the sweep (grid in the 'nr' column).")
def table_rcrit_fingers(config=None) -> pd.DataFrame:
    return an4.rcrit_fingers_rows(an4.sweep(config))


table_rcrit_fingers.inputs = an4.inputs_sweep


@register_table("ch05", "pde_wave_comparison",
                "Section 6 PDE runs against the inviscid travelling waves (same inflow flux and forcing "
                "frequency or front spacing) and the measured wave speeds and amplitudes.")
def table_pde_wave_comparison(config=None) -> pd.DataFrame:
    return an5.pde_comparison({r: an5.load_sim(r) for r in an5.PDE_RUNS})


table_pde_wave_comparison.inputs = an5.sim_inputs(*an5.PDE_RUNS)


@register_table("ch03", "scheme_study",
                "The face rules of the central scheme (numerics.core.face_speeds) in the 2-D runs: qm16 wave period, "
                "deposit (10th percentile) and crest at x = 1.25 m over 100-200 s and front arrival; qm85 channel "
                "thickness and widths at 91 s and levee creep at 110 s; per scheme and grid (column source: "
                "results/ or the committed summary of runs not made here).")
def table_scheme_study(config=None) -> pd.DataFrame:
    return anfr.study_rows(config)


table_scheme_study.inputs = anfr.study_inputs


@register_table("ch03", "face_rules_1d",
                "The 1-D analogue of the 16 g/s run (the basal law of sand at 32 deg on a line, the y = 0 section "
                "of the inflow, q = 1e-4 m^2/s): wave period, deposit and crest at x = 1.25 m over 100-200 s "
                "per scheme and dx.")
def table_face_rules_1d(config=None) -> pd.DataFrame:
    return anfr.line_table(anfr.line_dxs(config))
