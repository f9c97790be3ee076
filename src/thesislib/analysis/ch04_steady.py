r"""Chapter 4 beyond the thesis: steady axisymmetric solutions and the offset of r_crit(Q).

For each flux of the r_crit sweep (and the two measured fluxes) the steady onset radius r* where the
steady Froude number first falls to beta* (:mod:`thesislib.models.cone_steady`, inviscid and viscous)
is set against the time-dependent runs of :mod:`thesislib.models.cone` (results
``results/ch04/cone/<run>``: r_crit, the front at the crossing, and r_Fr_min, where the minimum lies)
and the measured critical radii (data/ch4_critical_radius.csv).  The decomposition

    r_crit = r* + (r_Fr_min - r*) + (r_crit - r_Fr_min)

splits the time-dependent critical radius into the steady onset, the delay of the unsteady profile
behind it, and the length of the front ahead of the minimum (the thesis's suspected cause of the
offset, ch. 4 section 5).
"""

from __future__ import annotations

import math

import pandas as pd

from .. import fingering as fg
from .. import results
from ..models import cone_steady as cs
from . import CM3, MM
from . import ch04 as an4

MEAS_RUNS = ("meas_q11_93", "meas_q35_16")


def inputs(config) -> list[str]:
    """Snakemake targets: the sweep runs and the runs at the measured fluxes (when configured)."""
    runs = an4._runs(config)
    return an4.inputs_sweep(config) + results.targets(an4.CHAPTER, an4.MODEL,
                                                          [r for r in MEAS_RUNS if r in runs])


def steady_onset(Q: float, material=None) -> dict:
    """Steady onset radii for one flux (SI): flow-rule limit, inviscid and viscous r*, the gate Froude
    number of the inviscid manifold, and the change of r* with the integration's end radius."""
    m = material if material is not None else cs.GLASS_CONE
    a = cs.inviscid(Q, m)
    v = cs.viscous(Q, m)
    return {"Q": Q, "r_eq": cs.flow_rule_onset(Q, m), "r_star_inviscid": a.r_star, "r_star_viscous": v.r_star,
            "Fr_gate_manifold": float(a.Fr[0]),
            "r_star_check": max(abs(a.r_star_check - a.r_star), abs(v.r_star_check - v.r_star))}


def comparison(config, compute_missing: bool = False) -> pd.DataFrame:
    """One row per time-dependent run (sweep and measured fluxes, by Q): steady r* against r_crit,
    r_Fr_min; SI columns; missing results as :func:`thesislib.analysis.ch04.get_run`."""
    config = an4.config_or_active(config)
    runs = an4.sweep_runs(config) + [r for r in MEAS_RUNS if r in an4._runs(config)]
    rows = []
    for run in runs:
        d = an4.get_run(config, run, compute_missing)
        c = fg.critical_radius(d)
        p = an4.params_of(d)
        row = {"run": run, **steady_onset(c.Q, p.material), "r_crit": c.r_crit, "r_Fr_min": c.r_Fr_min,
               "t_crit": c.t_crit, "nr": p.nr, "dr": p.dr}
        rows.append(row)
    df = pd.DataFrame(rows).sort_values("Q").reset_index(drop=True)
    df["delay"] = df["r_Fr_min"] - df["r_star_viscous"]
    df["front_lag"] = df["r_crit"] - df["r_Fr_min"]
    return df


def fits(df: pd.DataFrame) -> pd.DataFrame:
    """Linear fits r = slope Q + intercept (mm, cm^3/s) of the columns of :func:`comparison` over the
    sweep runs, and of the two measured critical radii."""
    sw = df[df["run"].str.startswith(an4.SWEEP_PREFIX)]
    Q = sw["Q"].to_numpy() * CM3
    out = []
    for col, label in (("r_eq", "flow-rule onset r_eq"), ("r_star_inviscid", "steady onset r* (inviscid)"),
                       ("r_star_viscous", "steady onset r* (viscous)"), ("r_Fr_min", "time-dependent r_Fr_min"),
                       ("r_crit", "time-dependent r_crit"), ("front_lag", "front lag r_crit - r_Fr_min"),
                       ("delay", "delay r_Fr_min - r*")):
        s, i0 = fg.linear_fit(Q, sw[col].to_numpy() * MM) if len(sw) >= 2 else (math.nan, math.nan)
        out.append({"quantity": label, "slope [mm per cm3/s]": s, "intercept [mm]": i0})
    meas = an4.measured_critical_radius()
    qm, rm = meas["volume_flux"].to_numpy() * CM3, meas["critical_radius"].to_numpy() * MM
    s = (rm[1] - rm[0]) / (qm[1] - qm[0])
    out.append({"quantity": "measured r_crit (2 points)", "slope [mm per cm3/s]": s,
                "intercept [mm]": rm[0] - s * qm[0]})
    return pd.DataFrame(out)


def table_rows(df: pd.DataFrame) -> pd.DataFrame:
    """Rows of ``ch04/steady_onset`` (display units) from :func:`comparison`, with the measured r_crit at
    the two quoted fluxes."""
    meas = an4.measured_critical_radius()
    mq = {round(float(q) * CM3, 2): float(r) * MM for q, r in zip(meas["volume_flux"], meas["critical_radius"])}
    return pd.DataFrame({
        "Q [cm3/s]": df["Q"] * CM3,
        "flow-rule onset r_eq [mm]": df["r_eq"] * MM,
        "steady r* inviscid [mm]": df["r_star_inviscid"] * MM,
        "steady r* viscous [mm]": df["r_star_viscous"] * MM,
        "Fr at the gate, steady manifold": df["Fr_gate_manifold"],
        "time-dependent r_Fr_min [mm]": df["r_Fr_min"] * MM,
        "time-dependent r_crit [mm]": df["r_crit"] * MM,
        "delay r_Fr_min - r* [mm]": df["delay"] * MM,
        "front lag r_crit - r_Fr_min [mm]": df["front_lag"] * MM,
        "measured r_crit [mm]": [mq.get(round(q * CM3, 2), math.nan) for q in df["Q"]],
        "r* change with r_end [mm]": df["r_star_check"] * MM,
        "nr": df["nr"],
    })


def profiles(Q: float, material=None) -> dict:
    """Steady inviscid and viscous profiles (SI arrays) for the figure."""
    m = material if material is not None else cs.GLASS_CONE
    a, v = cs.inviscid(Q, m), cs.viscous(Q, m)
    return {"inviscid": a, "viscous": v, "r_eq": cs.flow_rule_onset(Q, m), "beta_star": m.beta_star}

