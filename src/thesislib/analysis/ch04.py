r"""Chapter 4 analysis: the cone geometry, the critical radius and finger numbers of the sweep.

Results ``results/ch04/cone/<run>`` of :mod:`thesislib.models.cone` (run ``q37``
and the sweep ``rcrit_q*`` under ``ch04: simulations: runs:``) are read through
:mod:`thesislib.results`; r_crit and the number of fingers (4.4)-(4.6) come
from :mod:`thesislib.fingering`.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .. import data, results
from .. import fingering as fg
from ..materials import Material, rad
from ..models import cone
from ..numerics import H_DRY
from ..paths import load_config
from ..simulate import run_params
from . import CM3, MM

CHAPTER, MODEL = "ch04", "cone"
MEASURED_PREFIX = "meas_q"  # the runs at the two fluxes of fig. 4.5
SWEEP_PREFIX = "rcrit_q"
MAIN_RUN = "q37"


# ------------------------------------------------------------------ runs
def config_or_active(config) -> dict:
    """The given config, or the active workflow config when it has no ``ch04`` section."""
    if (config or {}).get("ch04"):
        return config
    return load_config()


def _runs(config) -> dict:
    return ((config_or_active(config)).get("ch04", {}) or {}).get("simulations", {}).get("runs", {}) or {}


def sweep_runs(config) -> list[str]:
    """The r_crit sweep runs of the config (names ``rcrit_q*``), by increasing flux."""
    config = config_or_active(config)
    names = [r for r in _runs(config) if r.startswith(SWEEP_PREFIX)]
    return sorted(names, key=lambda r: float(run_params(config, "cone", r).get(
        "Q_cm3s", run_params(config, "cone", r).get("Q", 0) * CM3)))


def inputs_main(config) -> list[str]:
    """Snakemake targets of fig. 4.7 (the run ``q37`` when the config defines it)."""
    return results.targets(CHAPTER, MODEL, [MAIN_RUN]) if MAIN_RUN in _runs(config) else []


def inputs_sweep(config) -> list[str]:
    """Snakemake targets of the sweep runs (fig. 4.8, table ``ch04/rcrit_fingers``)."""
    return results.targets(CHAPTER, MODEL, sweep_runs(config))


def inputs_measured(config) -> list[str]:
    """Snakemake targets of the runs at the two measured fluxes (:func:`measured_flux_runs`)."""
    return results.targets(CHAPTER, MODEL, measured_flux_runs(config))


def result_path(run: str):
    """Absolute path of a chapter-4 run's result file."""
    return results.result_path(CHAPTER, MODEL, run)


def get_run(config, run: str, compute_missing: bool = False) -> dict:
    """``results/ch04/cone/<run>`` through :func:`thesislib.results.load_run`; when it is missing,
    :class:`~thesislib.results.MissingResultError` (naming the Snakemake target), or with
    ``compute_missing`` (the chapter notebook only) the run computed now from the config."""
    try:
        return results.load_run(CHAPTER, MODEL, run)
    except results.MissingResultError:
        if not compute_missing:
            raise
    return cone.run(cone.ConeParams.from_dict(run_params(config_or_active(config), "cone", run)), out=None,
                    progress=False)


def params_of(d: dict) -> cone.ConeParams:
    """The :class:`~thesislib.models.cone.ConeParams` recorded in a result."""
    return cone.ConeParams.from_dict(d["info"]["params"])


def grid_label(d: dict) -> str:
    i = d["info"]
    return f"nr = {i['params']['nr']} (dr = {i['dr'] * MM:.3g} mm)"


# ------------------------------------------------------------------ profiles, sweep
def froude_profile(h, hu, material: Material, h_dry: float = H_DRY) -> np.ndarray:
    """Fr(r) = |u|/sqrt(g h cos zeta) on wet cells, NaN on dry ones (for plots)."""
    h = np.asarray(h, dtype=np.float64)
    hu = np.asarray(hu, dtype=np.float64)
    wet = h > h_dry
    out = np.full(h.shape, np.nan)
    out[wet] = np.abs(hu[wet] / h[wet]) / np.sqrt(material.g * math.cos(material.zeta) * h[wet])
    return out


def measured_flux_runs(config) -> list[str]:
    """The runs at the two fluxes whose critical radius the text quotes (names ``meas_q*``)."""
    return [r for r in _runs(config) if r.startswith(MEASURED_PREFIX)]


def sweep(config, compute_missing: bool = False, runs=None) -> pd.DataFrame:
    """r_crit and the finger number of every sweep run, or of ``runs`` (SI columns); missing
    results as :func:`get_run`."""
    config = config_or_active(config)
    rows = []
    for r in (sweep_runs(config) if runs is None else runs):
        d = get_run(config, r, compute_missing)
        c = fg.critical_radius(d)
        p = params_of(d)
        row = {"run": r, "Q": c.Q, "r_crit": c.r_crit, "t_crit": c.t_crit, "r_Fr_min": c.r_Fr_min,
               "nr": p.nr, "dr": p.dr, "gate_crossing": bool(c.r_Fr_min < p.R_gate + 5 * p.dr)}
        try:
            f = fg.finger_number(c.Q, c.r_crit, p.material)
            row.update(Q_finger=f.Q_finger, W_total=f.W_total, n=f.n, q_perimeter=f.q_perimeter)
        except ValueError:
            row.update(Q_finger=math.nan, W_total=math.nan, n=math.nan, q_perimeter=math.nan)
        rows.append(row)
    return pd.DataFrame(rows)


def measured_critical_radius() -> pd.DataFrame:
    return data.load("ch4_critical_radius").table


# ------------------------------------------------------------------ geometry
def cone_geometry() -> dict:
    """Quoted geometry (data/ch4_cone_geometry.csv, SI) and what follows from it: the slope and slant
    from base radius and height, and the developed cone (removed wedge 2 pi (1 - cos zeta), angle
    2 pi cos zeta, fig. 4.6)."""
    t = data.load("ch4_cone_geometry").table.iloc[0]
    zeta_geom, slant = cone.cone_slope_from_geometry(float(t["base_radius"]), float(t["height"]))
    return {
        "base_radius": float(t["base_radius"]), "height": float(t["height"]),
        "zeta": float(t["inclination"]), "zeta_from_geometry": zeta_geom, "slant": slant,
        "Lr": float(t["model_domain_length"]), "R_gate": float(t["model_gate_radius"]),
        "gate_diameter": float(t["gate_diameter"]),
        "removed_wedge": cone.removed_wedge_angle(float(t["inclination"])),
        "developed_angle": cone.developed_cone_angle(float(t["inclination"])),
    }


# ------------------------------------------------------------------ table rows
def cone_geometry_rows() -> pd.DataFrame:
    """Rows of ``ch04/cone_geometry``: quantity, value (display units), note."""
    g = cone_geometry()
    z = g["zeta"]
    rows = [
        ("base radius [mm]", g["base_radius"] * MM, "quoted"),
        ("height [mm]", g["height"] * MM, "quoted"),
        ("inclination zeta [deg]", rad(z), "quoted"),
        ("zeta from base radius and height [deg]", rad(g["zeta_from_geometry"]), "atan(height/base radius)"),
        ("slant length from base radius and height [mm]", g["slant"] * MM, "hypot(height, base radius)"),
        ("model domain L_r [mm]", g["Lr"] * MM, "quoted ('the same length as the cone')"),
        ("gate radius R_gate [mm]", g["R_gate"] * MM, "quoted (model)"),
        ("gate diameter / 2 [mm]", g["gate_diameter"] / 2 * MM, "quoted diameter 79 mm; R_gate is along r"),
        ("developed cone: removed wedge 2 pi (1 - cos zeta) [deg]", rad(g["removed_wedge"]), "fig. 4.6"),
        ("developed cone: angle 2 pi cos zeta [deg]", rad(g["developed_angle"]), "perimeter 2 pi r cos zeta"),
    ]
    return pd.DataFrame(rows, columns=["quantity", "value", "note"])


def rcrit_fingers_rows(sw: pd.DataFrame) -> pd.DataFrame:
    """Rows of ``ch04/rcrit_fingers`` (display units) from a :func:`sweep`."""
    return pd.DataFrame({
        "Q [cm3/s]": sw["Q"] * CM3, "r_crit [mm]": sw["r_crit"] * MM, "t_crit [s]": sw["t_crit"],
        "r of Fr_min [mm]": sw["r_Fr_min"] * MM, "Q_finger [cm3/s]": sw["Q_finger"] * CM3,
        "W_total [mm]": sw["W_total"] * MM, "n fingers": sw["n"], "nr": sw["nr"],
        "crossing at the gate (spurious)": sw["gate_crossing"],
    })
