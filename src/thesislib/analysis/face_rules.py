r"""The face rules of the central scheme and the erosion-deposition period (chapter 3, section 4).

Two rules of :func:`thesislib.numerics.core.face_speeds` keep levees exactly static: the
held-face rule (no mass diffusion between cells at rest; between a moving and a held cell at
the moving cell's own speed) and the slow-face rule (between two moving cells below
Fr = beta*, the mass diffusion scaled by max(Fr)/beta*).  They are run parameters
(``held_face``, ``slow_face``); the four schemes compared here are :data:`SCHEMES`.

The 1-D analogue of the Q_M = 16 g/s run (:func:`line_run`)
    The chapter-3 model on a line (x downslope, no y): the basal law of sand on zeta = 32 deg
    (ch. 3 eqs 2.7-2.12, velocity weakening for 0 < Fr < beta*) and the viscous term
    nu h^{3/2} u_x with nu of eq. 2.15, solved by :class:`thesislib.numerics.KT1D` (the same
    kernels as the 2-D solver), from an empty line 2.5 m long.  The source is the y = 0
    section of the 2-D inflow (eq. 4.6): (R^2 - (x - x0)^2)^2 inside |x - x0| < R, R = 2.5 cm,
    x0 = 15 cm, normalised to a volume flux per unit width q.  q = 1e-4 m^2/s
    (:data:`LINE_Q`): the time-mean centre-line flux hu of the 2-D run at the probe
    x = 1.25 m on its default 250 x 75 grid (8.5e-5 m^2/s over 100-200 s, 9.7e-5 over 150-300 s),
    rounded.  The uniform flow of that flux lies in the velocity-weakening regime (below
    q* = h* beta* sqrt(g cos(zeta) h*) = 1.8e-4 m^2/s), where no steady flow is stable.
    Measurements (:func:`line_measure`): the period, deposit (trough, 10th percentile) and
    crest (90th percentile) of h(t) at x = 1.25 m over a window (:func:`.ch03.wave_period`),
    and the front arrival (:func:`.ch03.arrival_time`).

The 2-D scheme study (:func:`study_rows`)
    The runs ``ss_<base>_<scheme>_<grid>`` of ``ch03: scheme_study:`` in the config
    (:func:`thesislib.config.scheme_study_runs`).  qm16: period, deposit, crest over
    :data:`STUDY_WINDOW` at the probe x = 1.25 m, front arrival; qm85: thickness, moving width
    and W_10 % at t = 91 s (:func:`.ch03.channel_comparison`) and the levee creep at t = 110 s
    (10 s after the inflow stops): the largest speed anywhere in % of the BVP centre velocity,
    the number of cells still moving, and the largest rate of change of h [um/s] when the
    deposit is continued for :data:`CREEP_S` s under the same scheme (:func:`.ch03.creep_check`),
    which also shows mass moved by numerical diffusion between cells held at zero momentum.
    Rows of runs whose results are absent come from the committed summary :data:`STUDY_SUMMARY`
    (made by :func:`save_summary` from the runs of this study, with the commit in its header and
    each run's wall time), so that the table shows every grid run.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pandas as pd

from .. import friction as fr
from .. import paths, results
from ..config import scheme_study_jobs
from ..materials import SAND_TAKAGI2011
from ..models import avalanche2d as av
from ..numerics import KT1D
from . import CM, MM, frame_index, velocity
from .ch03 import arrival_time, channel_comparison, creep_check, load_run, params_of, wave_period

#: scheme name -> (held_face, slow_face)
SCHEMES = {"rules": (True, True), "slowoff": (True, False), "heldoff": (False, True), "kt": (False, False)}
SCHEME_LABELS = {"rules": "both rules (default)", "slowoff": "slow-face rule off", "heldoff": "held-face rule off",
                 "kt": "both off (standard KT)"}
STUDY_WINDOW = (100.0, 200.0)  # window of the qm16 period, deposit and crest [s]
CREEP_S = 2.0  # continuation of the qm85 deposit for the thickness creep [s]
LINE_Q = 1.0e-4  # volume flux per unit width of the 1-D analogue [m^2/s] (module doc)
LINE_LX = 2.5
LINE_PROBE = 1.25
STUDY_SUMMARY = Path("reproduced") / "scheme_study" / "ch03_scheme_study.csv"  # relative to the repository root
LINE_SUMMARY = Path("reproduced") / "scheme_study" / "ch03_face_rules_1d.csv"
LINE_TABLE = Path("tables") / "ch03" / "face_rules_1d.csv"


def scheme_of(held_face: bool, slow_face: bool) -> str:
    """The name in :data:`SCHEMES` of a pair of switches."""
    return next(k for k, v in SCHEMES.items() if v == (bool(held_face), bool(slow_face)))


# ------------------------------------------------------------------ the 1-D analogue
def line_source(x: np.ndarray, x0: float = 0.15, R: float = 0.025) -> np.ndarray:
    """The y = 0 section of the 2-D inflow shape (ch. 3 eq. 4.6), normalised to sum * dx = 1 [1/m]
    (:func:`thesislib.models.avalanche2d.inflow_shape` on a row y = 0 with a second row at
    y = 1 m, outside the circle, and dy = 1 m)."""
    return av.inflow_shape(np.asarray(x, dtype=np.float64), np.array([0.0, 1.0]), x0, R)[:, 0]


def line_run(dx: float, scheme: str = "rules", *, q: float = LINE_Q, Lx: float = LINE_LX, t_end: float = 200.0,
             probe_x: float = LINE_PROBE, material=SAND_TAKAGI2011, x0: float = 0.15, R: float = 0.025) -> dict:
    """The 1-D analogue of the Q_M = 16 g/s run (module doc) with the face rules of ``scheme``:
    ``t``, ``h`` (at the probe, every step), ``x``, ``final_h``, ``nsteps``, ``wall_s``."""
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {sorted(SCHEMES)}, got {scheme!r}")
    nx = int(round(Lx / dx))
    if not (nx >= 8 and abs(nx * dx - Lx) < 1e-9 * Lx):
        raise ValueError(f"dx must divide Lx = {Lx!r} m into at least 8 cells, got dx = {dx!r} m")
    x = (np.arange(nx) + 0.5) * dx
    s = KT1D(nx, dx, g=material.g, zeta=material.zeta, nu=float(fr.nu(material)), law="basal",
             params=fr.friction_params(material), src=line_source(x, x0, R))
    s.set_face_rules(*SCHEMES[scheme])
    ip = int(np.argmin(np.abs(x - probe_x))) + 2
    ts, hs = [], []
    t0 = time.perf_counter()
    while s.t < t_end:
        s.step(qsrc=q, dt_limit=t_end - s.t)
        ts.append(s.t)
        hs.append(s.h[ip])
    return {"t": np.array(ts), "h": np.array(hs), "x": x, "final_h": s.get_state()[0], "nsteps": s.nsteps,
            "wall_s": time.perf_counter() - t0, "dx": dx, "scheme": scheme, "q": q}


def line_dxs(config=None) -> tuple:
    """The dx [m] of the 1-D convergence study: ``ch03: scheme_study: line_dx_mm:`` of the config;
    empty when the config does not set it (the table is then the committed summary)."""
    mm = ((_config(config).get("ch03") or {}).get("scheme_study") or {}).get("line_dx_mm") or []
    return tuple(float(v) / MM for v in mm)


def line_study(config=None) -> pd.DataFrame:
    """Table ``ch03/face_rules_1d``: the 1-D runs on :func:`line_dxs` when the config sets them, else the
    committed summary :data:`LINE_SUMMARY` (column ``source`` says which)."""
    dxs = line_dxs(config)
    if dxs:
        out = line_table(dxs)
        out["source"] = "computed"
        return out
    from .. import reproduced

    out = reproduced.read_summary(paths.repo_root() / LINE_SUMMARY)[0]
    out["source"] = str(LINE_SUMMARY)
    return out


def window_waves(t, h, window=STUDY_WINDOW) -> dict:
    """:func:`.ch03.wave_period` of h(t) over ``window`` = (t_from, t_to)."""
    t = np.asarray(t, dtype=np.float64)
    sel = t <= window[1] + 1e-9
    return wave_period(t[sel], np.asarray(h, dtype=np.float64)[sel], t_from=window[0])


def line_measure(r: dict, window=STUDY_WINDOW) -> dict:
    """Period (median, mean, std, count), deposit and crest [m] over ``window`` and the arrival [s]."""
    w = window_waves(r["t"], r["h"], window)
    return {"period_s": w["period"], "period_mean_s": w["period_mean"], "period_std_s": w["period_std"],
            "n_waves": w["n_waves"], "deposit_m": w["trough"], "crest_m": w["crest"],
            "arrival_s": arrival_time(r["t"], r["h"])}


def line_table(dxs=(2.5e-3, 1.25e-3, 6.25e-4), schemes=tuple(SCHEMES), t_end: float = 200.0,
               window=STUDY_WINDOW) -> pd.DataFrame:
    """The 1-D analogue under each scheme on each dx (the convergence study)."""
    rows = []
    for dx in dxs:
        for sc in schemes:
            r = line_run(dx, sc, t_end=t_end)
            m = line_measure(r, window)
            rows.append({"case": f"{sc} {dx * MM:g} mm", "scheme": sc, "label": SCHEME_LABELS[sc], "dx_mm": dx * MM,
                         "nx": len(r["x"]),
                         "period_s": m["period_s"], "period_mean_s": m["period_mean_s"],
                         "period_std_s": m["period_std_s"], "n_waves": m["n_waves"],
                         "deposit_mm": m["deposit_m"] * MM, "crest_mm": m["crest_m"] * MM,
                         "arrival_s": m["arrival_s"], "wall_s": r["wall_s"]})
    return pd.DataFrame(rows)


def line_rows() -> tuple[pd.DataFrame, str]:
    """The 1-D convergence table and where it comes from: the generated ``tables/ch03/face_rules_1d.csv``
    when present, else the committed summary :data:`LINE_SUMMARY` (an empty frame when neither exists)."""
    from .. import reproduced

    table, summary = paths.repo_root() / LINE_TABLE, paths.repo_root() / LINE_SUMMARY
    if table.exists():
        return pd.read_csv(table, comment="#"), str(LINE_TABLE)
    if summary.exists():
        return reproduced.read_summary(summary)[0], str(LINE_SUMMARY)
    return pd.DataFrame(), ""


# ------------------------------------------------------------------ the 2-D scheme study
def _config(config) -> dict:
    """The given config, or the active workflow config when it has no ``ch03: scheme_study:``."""
    if ((config or {}).get("ch03") or {}).get("scheme_study"):
        return config
    return paths.load_config()


def thesis_nx(config=None) -> int:
    """Cells along the flow of the study's thesis grid (``grid_sizes: thesis:`` of ``ch03: scheme_study:``)."""
    return int(_config(config)["ch03"]["scheme_study"]["grid_sizes"]["thesis"][0])


def summary_path() -> Path:
    """The committed summary of the study runs (:data:`STUDY_SUMMARY` in the repository)."""
    return paths.repo_root() / STUDY_SUMMARY


def study_names(config=None) -> dict:
    """Run name -> (base, scheme, grid) of the study runs of ``config`` (default: the active one)."""
    return {name: job[:3] for name, job in scheme_study_jobs(_config(config)).items()}


def study_inputs(config) -> list[str]:
    """Snakemake targets of the study runs of the config (table ``ch03/scheme_study``)."""
    return results.targets("ch03", "avalanche2d", list(study_names(config)))


def summary_inputs() -> list[str]:
    """The committed summary of the 2-D study runs if it exists (:data:`STUDY_SUMMARY`): an input of the
    tables that read it, never a reason to make the study."""
    return paths.existing_inputs(STUDY_SUMMARY)


def line_inputs(config) -> list[str]:
    """Inputs of table ``ch03/face_rules_1d``: the committed 1-D summary when the config runs no 1-D study."""
    return [] if line_dxs(config) else paths.existing_inputs(LINE_SUMMARY)


def study_measure(d: dict) -> dict:
    """The measurements of one study result (module doc): qm16-type runs (constant inflow) and
    qm85-type runs (inflow stopped) by their schedule."""
    p = params_of(d)
    out = {"nx": p.nx, "ny": p.ny, "held_face": p.held_face, "slow_face": p.slow_face,
           "wall_s": float(d["info"].get("wall_s_this_session", float("nan"))),
           "threads": float(d["info"].get("threads", float("nan")))}
    t_stop = next((t for t, qm in p.schedule if qm == 0.0), math.inf)
    if math.isinf(t_stop):
        t = np.asarray(d["probe_t"], dtype=np.float64)
        h = np.asarray(d["probe_v"][:, 0, 0], dtype=np.float64)
        w = window_waves(t, h)
        out.update(period_s=w["period"], period_std_s=w["period_std"], n_waves=w["n_waves"],
                   deposit_mm=w["trough"] * MM, crest_mm=w["crest"] * MM, arrival_s=arrival_time(t, h))
    else:
        c = channel_comparison(d, 91.0, p.schedule[0][1])
        k = frame_index(d, float(d["t"][-1]))
        hh = d["h"][k].astype(np.float64)
        sp = np.hypot(velocity(hh, d["hu"][k], p.h_dry), velocity(hh, d["hv"][k], p.h_dry))
        # the deposit continued for CREEP_S seconds under the run's scheme: mass moved by numerical
        # diffusion between cells held at rest changes h with zero momentum, which the speed does not show
        cc = creep_check(d, duration=CREEP_S, caps=(None,)).iloc[0]
        dh = float(cc["max |h change| [mm]"]) / MM / CREEP_S
        out.update(H_mm=c["H"] * MM, W_cm=c["W"] * CM, W10_cm=c["W10"] * CM, W_bvp_cm=c["W_bvp"] * CM,
                   creep_pct=float(sp.max()) / c["u_c_bvp"] * 100, moving_cells=int(np.count_nonzero(sp > 0)),
                   dh_dt_um_s=dh * 1e6)
    return out


def study_rows(config=None) -> pd.DataFrame:
    """One row per study run of ``config`` (default: the active one) whose result exists, plus the
    rows of the committed summary (:func:`summary_path`) of runs without a result here (column
    ``source``)."""
    rows = []
    for name, (base, scheme, grid) in study_names(config).items():
        try:
            d = load_run(name)
        except results.MissingResultError:
            continue
        rows.append({"run": name, "base": base, "scheme": scheme, "label": SCHEME_LABELS.get(scheme, scheme),
                     "grid": grid, **study_measure(d), "source": "results/"})
    df = pd.DataFrame(rows)
    path = summary_path()
    if path.exists():
        ref = pd.read_csv(path, comment="#")
        have = set(df["run"]) if len(df) else set()
        ref = ref[~ref["run"].isin(have)].assign(source=str(STUDY_SUMMARY))
        df = pd.concat([df, ref], ignore_index=True) if len(df) else ref.reset_index(drop=True)
    if len(df):
        rank = {k: i for i, k in enumerate(SCHEMES)}
        df = df.assign(_r=df["scheme"].map(rank)).sort_values(["base", "nx", "_r"]).drop(columns="_r")
    return df.reset_index(drop=True)


def comparison_rows(config=None, study: pd.DataFrame | None = None) -> list[dict]:
    """Rows of ``ch03/simulation_comparison`` from the scheme study (:func:`study_rows`): the qm16
    period and deposit, and the qm85 levee creep, per scheme and grid (the same columns as
    :func:`.ch03.comparison_rows`; the reference is Takagi et al. (2011) for the period, h_stop for
    the deposit, 1 % of the channel velocity for the creep); ``study``: the study rows when the
    caller has them already."""
    from .. import data

    df = study_rows(config) if study is None else study
    if not len(df):
        return []
    mat = SAND_TAKAGI2011
    takagi = float(data.load("ch3_takagi2011_wave_period").table["wave_period"].iloc[0])
    w0, w1 = STUDY_WINDOW
    rows = []
    for _, r in df.iterrows():
        grid = f"{int(r['nx'])} x {int(r['ny'])}"
        src = "" if r["source"] == "results/" else f"; from {r['source']}"
        base = {"run": r["run"], "grid": grid}
        if r["base"] == "qm16":
            rows.append({**base, "quantity": f"scheme study: wave period [s], x = 1.25 m, {w0:g}-{w1:g} s, "
                                             f"{r['label']}",
                         "thesis / reference": "thesis: withheld; Takagi et al. (2011) experiment: about 11.5 s",
                         "reference value": takagi, "computed": r["period_s"],
                         "rel. diff": (r["period_s"] - takagi) / takagi,
                         "note": f"median of {int(r['n_waves'])} intervals, std {r['period_std_s']:.2f} s{src}"})
            rows.append({**base, "quantity": f"scheme study: deposit (10th percentile) [mm], {r['label']}",
                         "thesis / reference": "h_stop", "reference value": float(fr.h_stop(mat)) * MM,
                         "computed": r["deposit_mm"],
                         "rel. diff": (r["deposit_mm"] - float(fr.h_stop(mat)) * MM) / (float(fr.h_stop(mat)) * MM),
                         "note": f"crest {r['crest_mm']:.2f} mm, front arrival {r['arrival_s']:.1f} s{src}"})
        elif r["base"] == "qm85":
            rows.append({**base, "quantity": f"scheme study: levee creep at 110 s [% of the BVP u(0)], {r['label']}",
                         "thesis / reference": "thesis: levee creep < 1 % of the channel velocity",
                         "reference value": 1.0, "computed": r["creep_pct"], "rel. diff": r["creep_pct"] - 1.0,
                         "note": f"{int(r['moving_cells'])} cells moving, largest |dh/dt| {r['dh_dt_um_s']:.3g} um/s "
                                 f"in the deposit continued {CREEP_S:g} s; moving width W = {r['W_cm']:.1f} cm at 91 s "
                                 f"(BVP {r['W_bvp_cm']:.2f} cm), W_10% = {r['W10_cm']:.2f} cm{src}"})
    return rows


#: the measured quantities whose scheme dependence :func:`scheme_effects` gives, with their units
EFFECT_QUANTITIES = {"period": ("period_s", "s"), "deposit": ("deposit_mm", "mm"), "crest": ("crest_mm", "mm")}


def scheme_effects(df: pd.DataFrame, by: str, label: str) -> pd.DataFrame:
    """How much the face rules move each measured quantity, per grid: one row per value of ``by``
    (the grid: ``nx`` of the 2-D study rows, with ``ny``; ``dx_mm`` of the 1-D ones) and per
    quantity of :data:`EFFECT_QUANTITIES`.  Columns: ``case`` ("<label>, <grid>, <quantity>", a
    unique key); the schemes present, the smallest and largest value over them and the spread
    (largest minus smallest) in % of their mean; ``rules - kt``, both rules minus the standard KT
    speeds; where all four schemes were run (a two-level factorial design), the main effect of
    each rule, the mean change when it is switched on with the other rule either on or off:
    held = ((rules - heldoff) + (slowoff - kt)) / 2, slow = ((rules - slowoff) + (heldoff - kt)) / 2;
    ``gap ratio``, |rules - kt| on this grid over that on the next coarser grid (below 1: the
    rules' effect shrinks under refinement).  A grid with one scheme run has no spread (NaN)."""
    rows = []
    if not len(df):
        return pd.DataFrame(rows)
    for name, (col, unit) in EFFECT_QUANTITIES.items():
        if col not in df:
            continue
        prev = None
        for key, g in sorted(df.dropna(subset=[col]).groupby(by), key=lambda kv: kv[1]["nx"].iloc[0]):
            v = g.set_index("scheme")[col]
            nx = int(g["nx"].iloc[0])
            grid = f"{nx} x {int(g['ny'].iloc[0])}" if "ny" in g else f"dx = {key:g} mm ({nx} cells)"
            row = {"case": f"{label}, {grid}, {name}", "model": label, "grid": grid, "nx": nx,
                   "quantity": f"{name} [{unit}]",
                   "schemes": " ".join(k for k in SCHEMES if k in v.index),
                   "min": float(v.min()), "max": float(v.max()),
                   "spread_pct": float(100 * (v.max() - v.min()) / v.mean()) if len(v) > 1 else float("nan")}
            gap = float(v["rules"] - v["kt"]) if {"rules", "kt"} <= set(v.index) else float("nan")
            row["rules - kt"] = gap
            if set(SCHEMES) <= set(v.index):
                row["held effect"] = float((v["rules"] - v["heldoff"] + v["slowoff"] - v["kt"]) / 2)
                row["slow effect"] = float((v["rules"] - v["slowoff"] + v["heldoff"] - v["kt"]) / 2)
            else:
                row["held effect"] = row["slow effect"] = float("nan")
            coarser = prev is not None and prev != 0.0 and not math.isnan(prev)
            row["gap ratio"] = abs(gap) / abs(prev) if coarser else float("nan")
            prev = gap
            rows.append(row)
    return pd.DataFrame(rows)


def effects_table(config=None) -> pd.DataFrame:
    """Table ``ch03/scheme_effects``: :func:`scheme_effects` of the 1-D analogue (:func:`line_rows`)
    and of the 2-D qm16 runs (:func:`study_rows`), coarse grids first."""
    line, _ = line_rows()
    study = study_rows(config)
    parts = [scheme_effects(line, "dx_mm", "1-D analogue") if len(line) else pd.DataFrame(),
             qm16_effects(study)]
    parts = [p for p in parts if len(p)]
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


def qm16_effects(study: pd.DataFrame) -> pd.DataFrame:
    """:func:`scheme_effects` of the 2-D qm16 rows of the study rows ``study`` (:func:`study_rows`)."""
    return scheme_effects(study[study["base"] == "qm16"], "nx", "2-D qm16") if len(study) else pd.DataFrame()


def scheme_note(nx: int, quantity: str, effects: pd.DataFrame, where: str = "this grid") -> str:
    """A clause for a comparison row of the default qm16 run on a grid of ``nx`` cells: how much the
    face rules move ``quantity`` (a key of :data:`EFFECT_QUANTITIES`) on that grid, from ``effects``
    (:func:`qm16_effects`); empty when the study has no run on that grid.  ``where`` names the grid
    in the clause."""
    col, unit = EFFECT_QUANTITIES[quantity]
    sel = effects[(effects["nx"] == nx) & (effects["quantity"] == f"{quantity} [{unit}]")] if len(effects) else effects
    if not len(sel):
        return ""
    r = sel.iloc[0]
    w0, w1 = STUDY_WINDOW
    schemes = r["schemes"].split()
    if len(schemes) < 2:  # one scheme run on this grid: its value, no range and no difference
        label = SCHEME_LABELS.get(schemes[0], schemes[0])
        return (f"; face rules (scheme study on {where}, {w0:g}-{w1:g} s): only {label} run, "
                f"{r['min']:.2f} {unit} (table ch03/scheme_effects)")
    gap = r["rules - kt"]
    diff = f", both rules minus standard KT {gap:+.2f} {unit}" if math.isfinite(gap) else ""
    return (f"; face rules (scheme study on {where}, {w0:g}-{w1:g} s): {r['min']:.2f}-{r['max']:.2f} {unit} over "
            f"{len(schemes)} schemes{diff} (table ch03/scheme_effects)")


#: the qm16 rows of ``ch03/simulation_comparison`` (by the start of their quantity) that
#: :func:`with_scheme_notes` annotates, and the quantity of :data:`EFFECT_QUANTITIES` they measure
NOTED_ROWS = {"erosion-deposition wave period": "period", "deposit (trough) thickness": "deposit"}


def with_scheme_notes(rows: pd.DataFrame, study: pd.DataFrame, thesis_nx: int | None = None) -> pd.DataFrame:
    """The rows of ``ch03/simulation_comparison`` with :func:`scheme_note` appended to the note of the
    qm16 period and deposit rows (:data:`NOTED_ROWS`) for the grid of their run; ``study``: the
    study rows (:func:`study_rows`).  With ``thesis_nx`` (the cells along the thesis grid) the note
    also gives the rules' effect on the thesis grid, for the column ``computed (thesis grid)``,
    where the row's own grid is another one."""
    if not len(rows) or "quantity" not in rows:
        return rows
    effects = qm16_effects(study)
    out = rows.copy()
    for i, r in out.iterrows():
        key = next((v for k, v in NOTED_ROWS.items() if str(r["quantity"]).startswith(k)), None)
        if key and r.get("run") == "qm16" and " x " in str(r.get("grid", "")):
            nx = int(str(r["grid"]).split(" x ")[0])
            note = scheme_note(nx, key, effects)
            if thesis_nx and thesis_nx != nx:
                note += scheme_note(thesis_nx, key, effects, where="the thesis grid, column computed (thesis grid)")
            out.at[i, "note"] = f"{r['note']}{note}"
    return out


def effects_inputs(config) -> list[str]:
    """Inputs of :func:`effects_table`: the study runs, the committed summaries, and the generated 1-D
    table when the config runs the 1-D study."""
    return (study_inputs(config) + summary_inputs()
            + ([str(LINE_TABLE)] if line_dxs(config) else line_inputs(config)))


STUDY_REMAKE = ("snakemake scheme_study --cores all --configfile config/scheme_study_default.yaml "
                "config/scheme_study_2x.yaml config/scheme_study_thesis.yaml && thesislib summarise "
                "scheme_study --out reproduced/scheme_study/ch03_scheme_study.csv --config config/config.yaml "
                "config/scheme_study_default.yaml config/scheme_study_2x.yaml config/scheme_study_thesis.yaml")


def _legacy_revision(meta: dict) -> str:
    """The commit named by a summary header in the older text form ("commit <rev>, written ...")."""
    import re

    for k, v in meta.items():  # (reproduced.read_summary splits a text line at its first ": ")
        m = re.match(r"commit ([0-9a-f]{7,40})\b", f"{k}: {v}")
        if m:
            return m.group(1)
    return ""


def save_study_summary(config, configs, out) -> Path:
    """Write the committed summary :data:`STUDY_SUMMARY` (``out``) of the 2-D study: the rows of the
    study runs present under results/ (:func:`study_rows`), and for the study's other runs the rows
    of the summary already committed, so that a summary grows grid by grid.  Its header records, per
    run, the git revision that made it (``made_by``: the result file's; a row carried over keeps its
    own), the grid, what the wall time measures, the numerics hash of the tree that summarised
    it, and under ``missing`` the study runs of ``config`` that have no row yet; all or nothing."""
    from .. import reproduced

    df = study_rows(config)
    have = df[df["source"] == "results/"] if len(df) else df
    if not len(have):
        raise results.MissingResultError("no scheme-study result under results/ch03/avalanche2d/: run "
                                         "`snakemake scheme_study --cores all --configfile ...` first")
    old_meta = reproduced.read_summary(summary_path())[1] if summary_path().exists() else {}
    old_made, legacy = old_meta.get("made_by") or {}, _legacy_revision(old_meta)
    made_by = {}
    for _, r in df.iterrows():
        if r["source"] == "results/":
            made_by[r["run"]] = results.read_revision(results.result_path("ch03", "avalanche2d", r["run"]))
        else:
            made_by[r["run"]] = old_made.get(r["run"]) or legacy
    meta = {"study": "ch03: scheme_study: (thesislib.analysis.face_rules.study_rows)",
            "git_revision": results.git_revision(ignore=[out]), "numerics_hash": reproduced.numerics_hash(),
            "configs": [reproduced._relative(c) for c in configs], "made_by": made_by,
            "grids": {r["run"]: f"{int(r['nx'])} x {int(r['ny'])}" for _, r in df.iterrows()},
            "wall_s": "column wall_s: the wall-clock seconds of each run's last leg on a shared 2-core machine, "
                      "on the number of threads in column threads (rows without it: 1 thread)",
            "remake": STUDY_REMAKE}
    missing = [name for name in study_names(config) if name not in set(df["run"])]
    if missing:
        meta["missing"] = missing
    reproduced.write_summary(out, df.drop(columns="source"), meta)
    return Path(out)


LINE_REMAKE = ("thesislib summarise face_rules_1d --out reproduced/scheme_study/ch03_face_rules_1d.csv "
               "--config config/config.yaml config/scheme_study_default.yaml")


def save_line_summary(config, configs, out) -> Path:
    """Write the committed summary :data:`LINE_SUMMARY` (``out``) of the 1-D study: the runs of
    :func:`line_table` on :func:`line_dxs` of the config (every scheme on each dx, one thread, about
    25 min), with the git revision and numerics hash of the tree that ran them, the configs, the dx
    and what the wall time measures in its header; all or nothing."""
    import datetime

    from .. import reproduced

    dxs = line_dxs(config)
    if not dxs:
        raise ValueError("the config sets no ch03: scheme_study: line_dx_mm: (the dx of the 1-D study); "
                         "use --config config/config.yaml config/scheme_study_default.yaml")
    t0 = time.perf_counter()
    df = line_table(dxs)
    meta = {"study": "ch03: scheme_study: line_dx_mm: (thesislib.analysis.face_rules.line_table)",
            "git_revision": results.git_revision(ignore=[out]), "numerics_hash": reproduced.numerics_hash(),
            "configs": [reproduced._relative(c) for c in configs], "dx_mm": [dx * MM for dx in dxs],
            "written_utc": f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M}",
            "wall_s": "column wall_s: the wall-clock seconds of each run on one thread of a shared 2-core "
                      f"machine; {time.perf_counter() - t0:.0f} s in all",
            "remake": LINE_REMAKE}
    reproduced.write_summary(out, df, meta)
    return Path(out)


def save_summary(df: pd.DataFrame, rel: Path, what: str, commit: str | None = None,
                 wall: str = "wall-clock seconds of each run (1 thread, shared 2-core machine)") -> Path:
    """Write a study table as a committed summary (:data:`STUDY_SUMMARY`, :data:`LINE_SUMMARY`)
    under the repository root, with a provenance header: what made it, the commit of the code
    that ran (default: this source tree's), the date, and what the column ``wall_s`` measures."""
    import datetime
    import platform

    path = paths.repo_root() / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    head = (f"# {what}\n# commit {commit or results.git_revision()}, written "
            f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC on {platform.machine()} "
            f"({platform.system()}); wall_s: {wall}\n")
    path.write_text(head + df.to_csv(index=False))
    return path
