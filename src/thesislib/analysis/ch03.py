r"""Chapter 3 analysis: the steady theory's curves and tables, and the measurements on the 2-D runs.

Steady theory (sections 3.3-3.5): the branches of fig. 3.10, the kappa check
(sections 3.5.1, 4.5) and the derived steady quantities.

2-D runs of :mod:`thesislib.models.avalanche2d` (section 4): results
``results/ch03/avalanche2d/<run>`` of the runs ``qm85``, ``flux_change``,
``qm16``, ``mangeney2007`` (under ``ch03: simulations: runs:`` of the active
config), read through :mod:`thesislib.results`.

Measured quantities (one definition each, used by the figures, the table and the
notebook):

* section: the column of cells whose centre is nearest the cross-section
  position (x = 1.75 m for the QM = 85 g/s runs: the first probe of the run);
* channel thickness H: h at the centre cell (y nearest 0) of the section;
* moving width W: dy times the number of cells of the contiguous moving region
  of the section around its fastest cell.  Static cells are held at exactly
  zero momentum by the friction step of :mod:`thesislib.numerics`, so "moving"
  needs no threshold; the resolution of W is one cell, dy, on both sides taken
  together;
* W_10 %: the width of the part of the section where u >= 0.1 max u, with
  linear interpolation between cell centres (sub-cell resolution, compared
  with the same quantity of the BVP profile);
* wave period (QM = 16 g/s): the median interval between successive upward
  crossings of the probe thickness through the level halfway between the
  trough (the 10th percentile) and the crest (the 90th percentile) over the
  window ``t >= t_periodic`` (default 150 s, after the first five or six waves).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd

from .. import channel as ch
from .. import data, results
from .. import friction as fr
from ..materials import GLASS_FELIX2004, GLASS_MANGENEY2007, SAND_TAKAGI2011, rad
from ..models import avalanche2d as av
from . import CM, G_PER_S, MM, frame_index, velocity

CHAPTER, MODEL = "ch03", "avalanche2d"
SAND = SAND_TAKAGI2011
GLASS = GLASS_FELIX2004
T_PERIODIC = 150.0  # start of the window in which the QM = 16 g/s period is measured [s]
SIM_RUNS = ("qm85", "flux_change", "qm16", "mangeney2007")


# ------------------------------------------------------------------ steady theory
def options(config) -> dict:
    """Resolution options of the chapter-3 steady figures (``figures: ch03:`` of the config)."""
    o = {"n_branch": 200, "n_profile": 401, "nz": 60, "Q_max_sand": 200.0, "Q_max_glass": 60.0}
    o.update(((config or {}).get("figures", {}) or {}).get("ch03", {}) or {})
    return o


def fig3_10_data(config=None, mat=SAND, Q_max=None) -> dict:
    """The curves of fig. 3.10 (dynamic and intermediate branches) [SI]."""
    o = options(config)
    Q_max = (o["Q_max_sand"] if mat is SAND else o["Q_max_glass"]) / G_PER_S if Q_max is None else Q_max
    n = int(o["n_branch"])
    return {"dynamic": ch.dynamic_branch(mat, Q_max, n=n),
            "intermediate": ch.intermediate_branch(mat, n=max(n // 2, 2))}


def kappa_check_rows(kappas=(1.0, 0.3, 0.1, 0.03, 0.01, 3e-3, 1e-3)) -> pd.DataFrame:
    rows = []
    for m in (SAND, GLASS, GLASS_MANGENEY2007):
        for k in kappas:
            mm = m.replace(kappa=k)
            Hmin, Hmax = ch.existence_range(mm)
            hs = fr.h_star(mm)
            rows.append(
                {
                    "material": m.name,
                    "kappa [-]": k,
                    "h* [mm]": hs * MM,
                    "H_min [mm]": Hmin * MM,
                    "H_max [mm]": Hmax * MM,
                    "H_min/h* - 1 [%]": (Hmin / hs - 1) * 100,
                    "H_max/h* - 1 [%]": (Hmax / hs - 1) * 100,
                }
            )
    return pd.DataFrame(rows)


def derived_rows(mat) -> dict:
    t = fr.thresholds(mat)
    Hmin, Hmax = ch.existence_range(mat)
    co_min = ch.coefficients(mat, Hmin)
    big = ch.steady_channel(mat, 0.25, n=2)  # H within round-off of H_min
    return {
        "material": mat.name,
        "zeta [deg]": rad(mat.zeta),
        "h_stop [mm]": t["h_stop"] * MM,
        "h* [mm]": t["h_star"] * MM,
        "h_start [mm]": t["h_start"] * MM,
        "nu [m^1.5/s]": t["nu"],
        "H_min [mm]": Hmin * MM,
        "H_max [mm]": Hmax * MM,
        "Q_min [g/s]": ch.Q_min(mat) * G_PER_S,
        "u_steady(H_min) [m/s]": co_min.u_steady,
        "W_inner(H_min) [cm]": big.W_inner * CM,
        "W_outer(H_min) [cm]": co_min.W_outer * CM,
        "W_levee(H_min) [cm]": ch.minimal_levee(mat, Hmin, n=2).width * CM,
    }


# ------------------------------------------------------------------ result files
def result_path(run: str):
    """Absolute path of a chapter-3 run's result file."""
    return results.result_path(CHAPTER, MODEL, run)


def inputs(*runs):
    """The ``inputs`` callable of a figure or table reading these runs: their Snakemake targets."""
    return lambda config: results.targets(CHAPTER, MODEL, runs)


def load_run(run: str) -> dict:
    """``results/ch03/avalanche2d/<run>`` through :func:`thesislib.results.load_run`
    (:class:`~thesislib.results.MissingResultError` names the Snakemake target when absent)."""
    return results.load_run(CHAPTER, MODEL, run)


def params_of(d: dict):
    """The :class:`~thesislib.models.avalanche2d.Avalanche2DParams` recorded in a result."""
    return av.Avalanche2DParams.from_dict(d["info"]["params"])


def grid_label(d: dict) -> str:
    p = d["info"]["params"]
    dx, dy = p["Lx"] / p["nx"], p["Ly"] / p["ny"]
    return f"grid {p['nx']} x {p['ny']} (dx = {dx * CM:.3g} cm, dy = {dy * MM:.3g} mm)"


# ------------------------------------------------------------------ measurements
def section_x(d: dict) -> float:
    """The cross-section position: the run's first probe."""
    return float(d["probe_xy"][0, 0])


def section(d: dict, t: float, x: float | None = None) -> dict:
    """h, u, hu across the slope at the cell column nearest x (default: the first probe) at output time t."""
    x = section_x(d) if x is None else x
    h_dry = d["info"]["params"]["h_dry"]
    i = int(np.argmin(np.abs(d["x"] - x)))
    k = frame_index(d, t)
    h = d["h"][k, i].astype(np.float64)
    hu = d["hu"][k, i].astype(np.float64)
    return {"x": float(d["x"][i]), "t": float(d["t"][k]), "y": d["y"], "h": h, "hu": hu, "u": velocity(h, hu, h_dry)}


def moving_width(sec: dict) -> float:
    """dy times the number of cells in the contiguous run of cells with non-zero momentum
    (exactly zero when static) around the fastest cell; slowly slumping cells on the outer
    levee flanks, separated from the channel by static cells, are not part of the channel."""
    dy = float(sec["y"][1] - sec["y"][0])
    mov = sec["hu"] != 0.0
    if not np.any(mov):
        return 0.0
    j = int(np.argmax(sec["u"]))
    jl = jr = j
    while jr + 1 < len(mov) and mov[jr + 1]:
        jr += 1
    while jl - 1 >= 0 and mov[jl - 1]:
        jl -= 1
    return dy * (jr - jl + 1)


def centre_thickness(sec: dict) -> float:
    return float(sec["h"][int(np.argmin(np.abs(sec["y"])))])


def threshold_width(y, u, frac: float = 0.1) -> float:
    """Width of the region u >= frac max(u) around the maximum, linear interpolation between samples."""
    y = np.asarray(y, dtype=np.float64)
    u = np.asarray(u, dtype=np.float64)
    um = float(u.max())
    if not um > 0:
        return 0.0
    lev = frac * um
    j = int(np.argmax(u))
    jr = j
    while jr + 1 < len(u) and u[jr + 1] >= lev:
        jr += 1
    jl = j
    while jl - 1 >= 0 and u[jl - 1] >= lev:
        jl -= 1
    if jr + 1 >= len(u) or jl - 1 < 0:
        return float("nan")  # reaches the boundary
    yr = y[jr] + (y[jr + 1] - y[jr]) * (u[jr] - lev) / (u[jr] - u[jr + 1])
    yl = y[jl] - (y[jl] - y[jl - 1]) * (u[jl] - lev) / (u[jl] - u[jl - 1])
    return float(yr - yl)


def steady_theory(material, QM: float, n: int = 401):
    return ch.steady_channel(material, QM, n=n)


def channel_comparison(d: dict, t: float, QM: float) -> dict:
    """Computed H, W, W_10 %, u_c at the section at time t against the steady BVP for Q_M."""
    return channel_comparison_of(section(d, t), params_of(d).material, QM)


def channel_comparison_of(sec: dict, mat, QM: float) -> dict:
    """:func:`channel_comparison` of a section ``sec`` (:func:`section`) of a run of material ``mat``."""
    sol = steady_theory(mat, QM)
    yb = np.linspace(-0.5 * sol.W, 0.5 * sol.W, 4001)
    ub = np.interp(yb, sol.y, sol.u)
    return {
        "t": sec["t"], "x": sec["x"], "QM": QM,
        "H": centre_thickness(sec), "H_bvp": sol.H,
        "W": moving_width(sec), "W_bvp": sol.W, "dy": float(sec["y"][1] - sec["y"][0]),
        "W10": threshold_width(sec["y"], sec["u"]), "W10_bvp": threshold_width(yb, ub),
        "u_c": float(sec["u"].max()), "u_c_bvp": sol.u_centre,
        "flux": float(np.sum(sec["hu"])) * float(sec["y"][1] - sec["y"][0]) * mat.rho,
    }


DEVELOPMENT_X = (1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.4)  # sections along the chute [m] (ch03 notebook)


def development_rows(d: dict, t: float, QM: float, xs=DEVELOPMENT_X, material=None) -> pd.DataFrame:
    """The steady channel along the chute: :func:`channel_comparison` at the cell columns nearest
    each x in ``xs`` at time ``t`` (centre velocity u_c, centre thickness H, W_10 %, mass flux),
    with the excess of u_c and H over the BVP for ``QM`` in per cent (``material``: the run's by
    default).  The BVP is the x-invariant channel; these rows show how far downstream of the
    source a section must lie to approach it."""
    mat = params_of(d).material if material is None else material
    rows = []
    for x in xs:
        c = channel_comparison_of(section(d, t, x=x), mat, QM)
        rows.append({"x_m": c["x"], "t_s": c["t"], "u_c_m_s": c["u_c"],
                     "u_c_excess_pct": (c["u_c"] / c["u_c_bvp"] - 1) * 100, "H_mm": c["H"] * MM,
                     "H_excess_pct": (c["H"] / c["H_bvp"] - 1) * 100, "W10_cm": c["W10"] * CM,
                     "W10_bvp_cm": c["W10_bvp"] * CM, "flux_g_s": c["flux"] * G_PER_S})
    return pd.DataFrame(rows)


FLUX_PROFILE_TIMES = (100.0, 150.0, 200.0)  # steady states for the fluxes of the schedule just before


def flux_change_states(d: dict):
    """(t, Q_M) of the three steady states of the flux-change run: each profile time with the
    flux in force just before it (85, 70, 100 g/s for the schedule 85 -> 70 (100 s) -> 100 (150 s))."""
    p = params_of(d)
    return [(t, p.qm_at(t - 1e-9)) for t in FLUX_PROFILE_TIMES]


def probe_series(d: dict, k: int = 0):
    """(t, h) of probe k, every time step."""
    return np.asarray(d["probe_t"], dtype=np.float64), np.asarray(d["probe_v"][:, k, 0], dtype=np.float64)


def wave_period(t, h, t_from: float = T_PERIODIC) -> dict:
    """Period of the erosion-deposition waves from a thickness record h(t) (module doc):
    upward crossings of the mid level between the 10th and 90th percentiles for t >= t_from."""
    t = np.asarray(t, dtype=np.float64)
    h = np.asarray(h, dtype=np.float64)
    sel = t >= t_from
    if np.count_nonzero(sel) < 10:
        raise ValueError(f"the record has too few samples after t_from = {t_from} s")
    ts, hs = t[sel], h[sel]
    lo, hi = np.percentile(hs, [10, 90])
    lev = 0.5 * (lo + hi)
    up = np.nonzero((hs[:-1] < lev) & (hs[1:] >= lev))[0]
    tc = ts[up] + (lev - hs[up]) * (ts[up + 1] - ts[up]) / (hs[up + 1] - hs[up])
    dtc = np.diff(tc)
    out = {"t_from": t_from, "level": lev, "trough": lo, "crest": hi, "crossings": tc, "n_waves": int(len(dtc)),
           "crest_max": float(hs.max()), "trough_min": float(hs.min())}
    if len(dtc) == 0:
        out.update(period=float("nan"), period_mean=float("nan"), period_std=float("nan"))
    else:
        out.update(period=float(np.median(dtc)), period_mean=float(np.mean(dtc)), period_std=float(np.std(dtc)))
    return out


def arrival_time(t, h, h_min: float = 1e-4) -> float:
    """First time the probe thickness exceeds h_min (the front reaches the probe)."""
    t = np.asarray(t)
    k = np.nonzero(np.asarray(h) > h_min)[0]
    return float(t[k[0]]) if len(k) else float("nan")


def space_time(d: dict, t0: float, t1: float, y: float = 0.0):
    """Output frames in [t0, t1]: (t, x, h(x, y, t)) along the row nearest y."""
    j = int(np.argmin(np.abs(d["y"] - y)))
    k = np.nonzero((d["t"] >= t0) & (d["t"] <= t1))[0]
    return d["t"][k], d["x"], d["h"][k, :, j].astype(np.float64)


# ------------------------------------------------------------------ section 4.5: Mangeney et al. (2007)
def mangeney_comparison(d: dict, t: float | None = None) -> dict:
    """Channel thickness, widths and shear layer of the inviscid run at the probe section."""
    mat = params_of(d).material
    t = float(d["t"][-1]) if t is None else t
    sec = section(d, t)
    W = moving_width(sec)
    W90 = threshold_width(sec["y"], sec["u"], 0.9)
    hs = float(fr.h_stop(mat))
    H = centre_thickness(sec)
    return {"t": sec["t"], "x": sec["x"], "H": H, "h_stop": hs, "H/h_stop": H / hs, "h_start": float(fr.h_start(mat)),
            "W": W, "W90": W90, "shear_layer": 0.5 * (W - W90), "dy": float(sec["y"][1] - sec["y"][0]),
            "u_c": float(sec["u"].max())}


# ------------------------------------------------------------------ the comparison table
def _row(quantity, run, d, thesis, ref, computed, note=""):
    rel = (computed - ref) / ref if (isinstance(ref, float) and math.isfinite(ref) and ref != 0) else float("nan")
    return {"quantity": quantity, "run": run, "grid": "" if d is None else "{nx} x {ny}".format(**d["info"]["params"]),
            "thesis / reference": thesis, "reference value": ref, "computed": computed, "rel. diff": rel, "note": note}


def comparison_rows(runs: dict) -> list[dict]:
    """Rows of ``ch03/simulation_comparison`` for the runs present in ``runs``
    (keys ``qm85``, ``flux_change``, ``qm16``, ``mangeney2007``; values: loaded results)."""
    rows = []
    d = runs.get("qm85")
    if d is not None:
        mat = params_of(d).material
        sch = params_of(d).schedule
        t_stop = next((t for t, q in sch if q == 0.0), math.inf)
        before = d["t"][d["t"] < t_stop - 1e-9]
        tq = 91.0 if np.any(np.abs(d["t"] - 91.0) < 1e-6) else float(before[-1])  # a steady time before the stop
        c = channel_comparison(d, tq, sch[0][1])
        at = f"x = {c['x']:.3g} m, t = {c['t']:g} s"
        rows += [
            _row(f"steady channel thickness H [mm], {at}", "qm85", d,
                 "BVP H (thesis: withheld, 'good agreement'); issue: within 1 %", c["H_bvp"] * MM, c["H"] * MM,
                 "h at the centre cell"),
            _row(f"moving width W [cm], {at}", "qm85", d, "BVP W; issue: within 5 %", c["W_bvp"] * CM, c["W"] * CM,
                 f"cells with non-zero momentum x dy; resolution dy = {c['dy'] * MM:.3g} mm "
                 "(the edge cells, where the BVP u is below 1 % of u_c, are held static)"),
            _row(f"width where u >= 0.1 u_max [cm], {at}", "qm85", d, "same measure of the BVP profile",
                 c["W10_bvp"] * CM, c["W10"] * CM, "linear interpolation between cell centres (sub-cell)"),
            _row(f"centre-line velocity [m/s], {at}", "qm85", d, "BVP u(0)", c["u_c_bvp"], c["u_c"], ""),
            _row(f"mass flux through the section [g/s], {at}", "qm85", d, "inflow Q_M",
                 params_of(d).schedule[0][1] * G_PER_S, c["flux"] * G_PER_S, "the channel carries the whole inflow"),
        ]
        t_end = float(d["t"][-1])
        if t_end > t_stop:
            s110 = section(d, t_end)
            k = frame_index(d, t_end)
            at_end = f"x = {s110['x']:.3g} m, t = {t_end:g} s"
            h = d["h"][k].astype(np.float64)
            sp = np.hypot(velocity(h, d["hu"][k], 1e-5), velocity(h, d["hv"][k], 1e-5))
            rows += [
                _row(f"central deposit after drainage [mm], {at_end}", "qm85", d, "'just above h_stop'",
                     float(fr.h_stop(mat)) * MM, centre_thickness(s110) * MM,
                     f"between h_stop and h* = {fr.h_star(mat) * MM:.2f} mm"),
                _row(f"super-elevated levee crest after drainage [mm], {at_end}", "qm85", d,
                     "'close to the original flow thickness H'", c["H_bvp"] * MM, float(s110["h"].max()) * MM, ""),
                _row(f"largest speed anywhere in the deposit at t = {t_end:g} s [% of the BVP u(0)]", "qm85", d,
                     "thesis: levee creep < 1 % of the channel velocity at dt = 1e-4 s, scaling with dt", 1.0,
                     float(sp.max()) / c["u_c_bvp"] * 100,
                     f"{t_end - t_stop:g} s after the inflow stops: {int(np.count_nonzero(sp > 0))} cells still move "
                     f"({int(np.count_nonzero(sp > 1e-12))} faster than 1e-12 m/s): "
                     "flank cells that slumped during the drainage, decelerating to rest "
                     "(notebook: creep check, which continues the deposit); every other "
                     "cell holds exactly zero momentum. No creep at any step (the thesis capped dt at 1e-4 s to limit "
                     "its creep)"),
            ]
        info = d["info"]
        rows.append(_row("time step / 1e-4 s (range over the run)", "qm85", d, "thesis: capped at 1e-4 s", 1.0,
                         info["dt_min"] / 1e-4,
                         f"{info['dt_min'] / 1e-4:.1f}-{info['dt_max'] / 1e-4:.1f}; binding: "
                         + ", ".join(f"{k} {v}" for k, v in info["binding"].items() if v)))
    d = runs.get("flux_change")
    if d is not None:
        for (t, qm) in flux_change_states(d):
            c = channel_comparison(d, t, qm)
            at = f"{qm * G_PER_S:g} g/s, x = {c['x']:.3g} m, t = {t:g} s"
            rows += [
                _row(f"fig 3.16 moving width W [cm], {at}", "flux_change", d, "steady BVP W (thesis: withheld)",
                     c["W_bvp"] * CM, c["W"] * CM, f"resolution dy = {c['dy'] * MM:.3g} mm"),
                _row(f"fig 3.16 width where u >= 0.1 u_max [cm], {at}", "flux_change", d,
                     "same measure of the BVP profile", c["W10_bvp"] * CM, c["W10"] * CM, ""),
                _row(f"fig 3.16 thickness H [mm], {at}", "flux_change", d,
                     "BVP H; thesis: H_before, H_after 'virtually the same'", c["H_bvp"] * MM, c["H"] * MM, ""),
            ]
    d = runs.get("qm16")
    if d is not None:
        mat = params_of(d).material
        t, h = probe_series(d)
        per = wave_period(t, h)
        takagi = float(data.load("ch3_takagi2011_wave_period").table["wave_period"].iloc[0])
        rows += [
            _row("erosion-deposition wave period [s], x = 1.25 m, y = 0", "qm16", d,
                 "thesis's simulated period withheld in this copy; Takagi et al. (2011) experiment: about 11.5 s",
                 takagi, per["period"], f"median of {per['n_waves']} intervals after {per['t_from']:g} s; mean "
                 f"{per['period_mean']:.2f} +- {per['period_std']:.2f} s. "
                 "The thesis also finds its period 'significantly' shorter than 11.5 s"),
            _row("front arrival at x = 1.25 m, y = 0 [s]", "qm16", d,
                 "78 s (fig 3.19 caption); 'approximately 90 s' (text)", 78.0, arrival_time(t, h),
                 "the thesis gives two values; the arrival depends on the grid "
                 "(the front speed converges slowly under refinement)"),
            _row("deposit (trough) thickness between waves [mm], after 150 s", "qm16", d,
                 f"'just over [withheld]', between h_stop = {fr.h_stop(mat) * MM:.2f} "
                 f"and h* = {fr.h_star(mat) * MM:.2f} mm",
                 float(fr.h_stop(mat)) * MM, per["trough"] * MM, "10th percentile of h(t)"),
            _row("total thickness at the wave crests [mm], after 150 s", "qm16", d, "'approximately 8 mm'", 8.0,
                 per["crest"] * MM, f"90th percentile; highest {per['crest_max'] * MM:.2f} mm"),
        ]
    d = runs.get("mangeney2007")
    if d is not None:
        c = mangeney_comparison(d)
        ref = data.load("ch3_mangeney2007_simulation").table.iloc[0]
        ft = data.load("ch3_felix_thomas2004_thickness").table
        at = f"x = {c['x']:.3g} m, t = {c['t']:g} s"
        rows += [
            _row(f"§4.5 inviscid channel thickness H [mm], {at}", "mangeney2007", d,
                 "Mangeney et al. (2007): 1.03 h_stop = 2.754 mm (their grid 400 x 300)", float(ref["thickness"]) * MM,
                 c["H"] * MM, ""),
            _row(f"§4.5 H / h_stop, {at}", "mangeney2007", d, "1.03", float(ref["thickness_over_hstop"]), c["H/h_stop"],
                 f"h_stop = {c['h_stop'] * MM:.3f} mm; inviscid steady family spans [h*, h_start] = "
                 f"[{c['h_stop'] * MM:.3f}, {c['h_start'] * MM:.3f}] mm"),
        ]
        for _, r in ft.iterrows():
            rows.append(_row(f"§4.5 H vs Félix & Thomas (2004) at {r['mass_flux'] * G_PER_S:g} g/s [mm]",
                             "mangeney2007", d, "experiment (thicker than the inviscid model)",
                             float(r["thickness"]) * MM, c["H"] * MM, ""))
        rows.append(_row(f"§4.5 shear-layer width [mm], {at}", "mangeney2007", d,
                         "Mangeney et al.: W_boundary ~ 2.2 mm = 3.3 of their cells",
                         float(ref["boundary_layer_width"]) * MM, c["shear_layer"] * MM,
                         f"(W_moving - W_{{u>=0.9u_max}})/2; {c['shear_layer'] / c['dy']:.2f} cells of dy = "
                         f"{c['dy'] * MM:.3g} mm: set by the grid, as the thesis argues"))
    return rows


# ------------------------------------------------------------------ creep check (runs the solver)
def creep_check(d: dict, duration: float = 0.5, caps=(None, 2.5e-4)) -> pd.DataFrame:
    """Continue the final state of a run (e.g. the drained deposit of ``qm85`` at 110 s, no inflow)
    for ``duration`` seconds with each time-step cap in ``caps`` (None: CFL alone) and report the
    cells that still move at the end: a deposit at rest has none (or only speeds at the
    floating-point floor of the force balance); a speed that scaled with the step would be a
    time-step creep."""
    p = params_of(d)
    rows = []
    for cap in caps:
        s = av.make_solver(dataclasses.replace(p, dt_max=cap))
        s.set_state(d["final_h"], d["final_hu"], d["final_hv"])
        h0 = s.get_state()[0]
        s.advance(duration, qsrc=0.0)
        h, hu, hv = s.get_state()
        sp = np.hypot(velocity(h, hu, p.h_dry), velocity(h, hv, p.h_dry))
        mov = sp > 0
        rows.append({"dt cap [s]": "none (CFL)" if cap is None else f"{cap:g}", "steps": s.nsteps,
                     "moving cells": int(np.count_nonzero(mov)),
                     "cells faster than 1e-12 m/s": int(np.count_nonzero(sp > 1e-12)),
                     "thickness of moving cells [mm]": (f"{h[mov].min() * MM:.2f}-{h[mov].max() * MM:.2f}"
                                                        if np.any(mov) else ""),
                     "max speed [mm/s]": float(sp.max()) * 1e3,
                     "median speed of moving cells [mm/s]": float(np.median(sp[mov])) * 1e3 if np.any(mov) else 0.0,
                     "max |h change| [mm]": float(np.abs(h - h0).max()) * MM,
                     "sum |h change| dx dy [cm^3]": float(np.abs(h - h0).sum()) * p.dx * p.dy * 1e6})
    return pd.DataFrame(rows)


# ------------------------------------------- the inviscid glass channels of fig. 3.7 (section 3.2)
def inviscid_glass_rows(QM: float = 0.012) -> pd.DataFrame:
    """The end members H = h* and H = h_start of the inviscid family (3.9)-(3.11) for glass beads at
    25 deg and Q_M = 12 g/s (fig. 3.7), with the parameters of ch. 3 table 1 and, for comparison, with
    beta = 0.136, the value of ch. 4 table 1 for the glass beads on the cone (every other parameter of
    ch. 3 table 1 kept): u_steady is proportional to beta at fixed H, and h*, h_start do not depend on
    beta.  One row per parameter set; widths in cm, velocities in cm/s (the thesis's units)."""
    from ..materials import GLASS_CONE

    rows = []
    for label, mat in (("ch. 3 table 1", GLASS), (f"beta = {GLASS_CONE.beta:g} (ch. 4 table 1)",
                                                  GLASS.replace(beta=GLASS_CONE.beta))):
        lo = ch.inviscid_channel(mat, QM, fr.h_star(mat))
        hi = ch.inviscid_channel(mat, QM, fr.h_start(mat))
        rows.append({
            "parameters": label,
            "beta [-]": mat.beta,
            "h* [mm]": lo.H * MM,
            "W(h*) [cm]": lo.W * CM,
            "u_steady(h*) [cm/s]": lo.u * CM,
            "h_start [mm]": hi.H * MM,
            "W(h_start) [cm]": hi.W * CM,
            "u_steady(h_start) [cm/s]": hi.u * CM,
            "W(h*)/W(h_start) [-]": lo.W / hi.W,
        })
    return pd.DataFrame(rows)
