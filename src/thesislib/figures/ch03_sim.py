r"""Chapter 3 section 4: figures 3.14-3.19, the section 4.5 Mangeney et al. (2007)
comparison and the table ``ch03/simulation_comparison``, from the 2-D runs of
:mod:`thesislib.models.avalanche2d`.

Each figure reads result files ``results/ch03/avalanche2d/<run>.nc`` written by
the Snakemake rule ``simulate`` (runs ``qm85``, ``flux_change``, ``qm16``,
``mangeney2007`` under ``ch03: simulations: runs:`` of the active config) and
names them through ``inputs`` so that Snakemake makes the figure depend on them.
The plotting functions ``plot_*`` take the loaded result dicts themselves (what
:func:`thesislib.models.avalanche2d.load` or :func:`~thesislib.models.avalanche2d.run`
return), so that the chapter notebook can draw the same figures from a small run
computed on the spot when the results are absent.  Every figure states the grid.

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

import math

import numpy as np
import pandas as pd

from .. import channel as ch
from .. import data
from .. import friction as fr
from .. import results
from ..tables import register_table
from . import register
from .style import CM, G_PER_S, MM, RC, panel_label

RUNS_DIR = "results/ch03/avalanche2d"
U_MAX = 0.10  # colour scale of the velocity fields [m/s] (figs 3.14, 3.16, 3.17)
H_MAX = 0.010  # colour scale of the thickness fields [m] (figs 3.15, 3.16, 3.18)
T_PERIODIC = 150.0  # start of the window in which the QM = 16 g/s period is measured [s]


# ------------------------------------------------------------------ result files
def result_path(run: str):
    return results.result_path("ch03", "avalanche2d", run)


def _inputs(*runs):
    return lambda config: [str(results.result_path("ch03", "avalanche2d", r, relative=True)) for r in runs]


def load_run(run: str) -> dict:
    """Load ``results/ch03/avalanche2d/<run>.nc``; FileNotFoundError names the Snakemake target."""
    return results.load_run("ch03", "avalanche2d", run)


def params_of(d: dict):
    """The :class:`~thesislib.models.avalanche2d.Avalanche2DParams` recorded in a result."""
    from ..models import avalanche2d as av

    return av.Avalanche2DParams.from_dict(d["info"]["params"])


def grid_label(d: dict) -> str:
    p = d["info"]["params"]
    dx, dy = p["Lx"] / p["nx"], p["Ly"] / p["ny"]
    return f"grid {p['nx']} x {p['ny']} (dx = {dx * CM:.3g} cm, dy = {dy * MM:.3g} mm)"


def frame_index(d: dict, t: float) -> int:
    k = int(np.argmin(np.abs(d["t"] - t)))
    if abs(d["t"][k] - t) > 1e-6 * max(1.0, t):
        raise ValueError(f"the run has no output at t = {t} s (outputs: {list(np.round(d['t'], 4))})")
    return k


def velocity(h, hu, h_dry):
    """Depth-averaged velocity, 0 on dry cells."""
    h = np.asarray(h, dtype=np.float64)
    return np.where(h > h_dry, np.asarray(hu, dtype=np.float64) / np.maximum(h, h_dry), 0.0)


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
    mat = params_of(d).material
    sec = section(d, t)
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


# ------------------------------------------------------------------ drawing helpers
def _figure(width, height):
    import matplotlib.pyplot as plt

    with plt.rc_context(RC):
        fig = plt.figure(figsize=(width, height), constrained_layout=True)
    return fig


def _field(ax, d, t, which, vmax, xsec=None, label=None, cmap=None):
    k = frame_index(d, t)
    p = d["info"]["params"]
    h = d["h"][k].astype(np.float64)
    if which == "u":
        F = velocity(h, d["hu"][k], p["h_dry"])
        cmap = cmap or "magma_r"
        scale = 1.0
    else:
        F = h
        cmap = cmap or "viridis"
        scale = MM
    F = np.ma.masked_where(h <= p["h_dry"], F * scale)
    im = ax.imshow(F.T, origin="lower", extent=[0, p["Lx"], -0.5 * p["Ly"], 0.5 * p["Ly"]], aspect="auto",
                   interpolation="nearest", vmin=0, vmax=vmax * scale, cmap=cmap)
    if xsec is not None:
        ax.axvline(xsec, color="0.4", lw=0.6, ls="--")
    ax.text(0.995, 0.93, f"t = {d['t'][k]:g} s", transform=ax.transAxes, ha="right", va="top", fontsize=7)
    ax.set_ylabel("y [m]")
    if label:
        panel_label(ax, label)
    return im


def _fields_block(fig, subspec, d, times, which, labels, xsec=None):
    gs = subspec.subgridspec(len(times), 1)
    axes = [fig.add_subplot(gs[i]) for i in range(len(times))]
    vmax = U_MAX if which == "u" else H_MAX
    for ax, t, lab in zip(axes, times, labels):
        im = _field(ax, d, t, which, vmax, xsec=xsec, label=lab)
        ax.tick_params(labelbottom=False)
    axes[-1].tick_params(labelbottom=True)
    axes[-1].set_xlabel("x [m]")
    cb = fig.colorbar(im, ax=axes, shrink=0.9, extend="max", pad=0.01)
    cb.set_label(r"$\bar u$ [m/s]" if which == "u" else "h [mm]")
    return axes


# ------------------------------------------------------------------ figs 3.14 / 3.15
QM85_FIELD_TIMES = (20.0, 80.0, 105.0)
QM85_PROFILE_TIMES = (31.0, 41.0, 51.0, 61.0, 71.0, 81.0, 91.0)  # thesis: 31 ... 91 s every 10 s
QM85_DRAIN_TIMES = (100.0, 105.3, 110.0)


def _qm85_title(d: dict) -> str:
    sch = params_of(d).schedule
    stop = [t for t, q in sch if q == 0.0]
    tail = f" (inflow stopped at {stop[0]:g} s)" if stop else ""
    return f"Sand, 32°, $Q_M$ = {sch[0][1] * G_PER_S:g} g/s{tail}; {grid_label(d)}"


def plot_fig3_14(d: dict, field_times=QM85_FIELD_TIMES, profile_times=QM85_PROFILE_TIMES):
    import matplotlib.pyplot as plt

    QM = params_of(d).schedule[0][1]
    xs = section_x(d)
    fig = _figure(7.0, 6.2)
    gs = fig.add_gridspec(2, 1, height_ratios=[3.3, 2.5])
    _fields_block(fig, gs[0], d, field_times, "u", "abc", xsec=xs)
    ax = fig.add_subplot(gs[1])
    mat = params_of(d).material
    sol = steady_theory(mat, QM)
    cols = plt.cm.viridis(np.linspace(0, 0.9, len(profile_times)))
    for t, c in zip(profile_times, cols):
        s = section(d, t)
        ax.plot(s["y"] * CM, s["u"], "o", ms=2.2, color=c, label=f"{t:g} s")
    ax.plot(sol.y * CM, sol.u, "k-", lw=1.2, label="steady BVP")
    ax.set_xlim(-0.1 * CM, 0.1 * CM)
    ax.set_xlabel("y [cm]")
    ax.set_ylabel(r"$\bar u$ [m/s]")
    ax.set_title(f"x = {section(d, profile_times[0])['x']:.3g} m", fontsize=8)
    ax.legend(fontsize=6, ncol=2, loc="lower center")
    panel_label(ax, "d")
    fig.suptitle(_qm85_title(d), fontsize=8)
    return fig


def plot_fig3_15(d: dict, field_times=QM85_FIELD_TIMES, drain_times=QM85_DRAIN_TIMES):
    QM = params_of(d).schedule[0][1]
    xs = section_x(d)
    fig = _figure(7.0, 6.2)
    gs = fig.add_gridspec(2, 1, height_ratios=[3.3, 2.5])
    _fields_block(fig, gs[0], d, field_times, "h", "abc", xsec=xs)
    ax = fig.add_subplot(gs[1])
    mat = params_of(d).material
    sol = steady_theory(mat, QM)
    for t, c, mk in zip(drain_times, ("tab:blue", "tab:orange", "tab:green"), ("o", "s", "^")):
        s = section(d, t)
        ax.plot(s["y"] * CM, s["h"] * MM, mk, ms=2.2, color=c, label=f"{t:g} s")
    ax.axhline(sol.H * MM, color="k", lw=0.8, label="steady H (BVP)")
    ax.axhline(fr.h_stop(mat) * MM, color="0.5", lw=0.8, ls="--", label=r"$h_{stop}$")
    ax.set_xlim(-0.15 * CM, 0.15 * CM)
    ax.set_ylim(0, 1.15 * sol.H * MM)
    ax.set_xlabel("y [cm]")
    ax.set_ylabel("h [mm]")
    ax.set_title(f"x = {section(d, drain_times[0])['x']:.3g} m", fontsize=8)
    ax.legend(fontsize=6, loc="lower center")
    panel_label(ax, "d")
    fig.suptitle(_qm85_title(d), fontsize=8)
    return fig


@register("ch03", "fig3_14_qm85_velocity", inputs=_inputs("qm85"),
          caption="2-D run, sand at 32 deg, Q_M = 85 g/s (inflow stopped at 100 s): downslope velocity at (a) 20 s (front laying down levees), (b) 80 s (steady channel), (c) 105 s (draining); (d) u(y) at x = 1.75 m at t = 31-91 s (markers) against the steady BVP solution (line). The grid is printed on the figure.")
def fig3_14(config=None):
    return plot_fig3_14(load_run("qm85"))


@register("ch03", "fig3_15_qm85_thickness", inputs=_inputs("qm85"),
          caption="As fig. 3.14, thickness h at (a) 20, (b) 80, (c) 105 s; (d) h(y) at x = 1.75 m at t = 100, 105.3 and 110 s (drainage leaves super-elevated levees and a central deposit just above h_stop), with the steady BVP thickness H and h_stop.")
def fig3_15(config=None):
    return plot_fig3_15(load_run("qm85"))


# ------------------------------------------------------------------ fig 3.16
FLUX_FIELD_TIMES = (105.5, 155.0)
FLUX_PROFILE_TIMES = (100.0, 150.0, 200.0)  # steady states for the fluxes of the schedule just before


def flux_change_states(d: dict):
    """(t, Q_M) of the three steady states of the flux-change run: each profile time with the
    flux in force just before it (85, 70, 100 g/s for the schedule 85 -> 70 (100 s) -> 100 (150 s))."""
    p = params_of(d)
    return [(t, p.qm_at(t - 1e-9)) for t in FLUX_PROFILE_TIMES]


def plot_fig3_16(d: dict):
    xs = section_x(d)
    mat = params_of(d).material
    fig = _figure(7.0, 8.0)
    gs = fig.add_gridspec(5, 2, height_ratios=[1, 1, 1, 1, 2.6])
    fields = [(FLUX_FIELD_TIMES[0], "u", "a"), (FLUX_FIELD_TIMES[0], "h", "b"),
              (FLUX_FIELD_TIMES[1], "u", "c"), (FLUX_FIELD_TIMES[1], "h", "d")]
    for r, (t, which, lab) in enumerate(fields):
        ax = fig.add_subplot(gs[r, :])
        im = _field(ax, d, t, which, U_MAX if which == "u" else H_MAX, xsec=xs, label=lab)
        cb = fig.colorbar(im, ax=ax, extend="max", pad=0.01, aspect=8)
        cb.set_label(r"$\bar u$ [m/s]" if which == "u" else "h [mm]", fontsize=7)
        if r < 3:
            ax.tick_params(labelbottom=False)
        else:
            ax.set_xlabel("x [m]")
    ae, af = fig.add_subplot(gs[4, 0]), fig.add_subplot(gs[4, 1])
    for (t, qm), c, mk in zip(flux_change_states(d), ("tab:red", "tab:blue", "k"), ("o", "s", "^")):
        s = section(d, t)
        sol = steady_theory(mat, qm)
        ae.plot(s["y"] * CM, s["h"] * MM, mk, ms=2.0, color=c, label=f"{t:g} s")
        af.plot(s["y"] * CM, s["u"], mk, ms=2.0, color=c, label=f"{t:g} s")
        af.plot(sol.y * CM, sol.u, "-", color=c, lw=1.0, label=f"steady, {qm * G_PER_S:g} g/s")
    ae.axhline(fr.h_stop(mat) * MM, color="0.5", lw=0.8, ls="--", label=r"$h_{stop}$")
    ae.set_xlim(-0.15 * CM, 0.15 * CM)
    ae.set_ylim(0, 10)
    ae.set_xlabel("y [cm]")
    ae.set_ylabel("h [mm]")
    ae.legend(fontsize=6, loc="lower center")
    af.set_xlim(-0.1 * CM, 0.1 * CM)
    af.set_xlabel("y [cm]")
    af.set_ylabel(r"$\bar u$ [m/s]")
    af.set_ylim(0, 0.13)
    af.legend(fontsize=5.5, loc="upper right", ncol=2)  # clear of the panel label (upper left)
    for ax, lab in ((ae, "e"), (af, "f")):
        ax.set_title(f"x = {section(d, FLUX_PROFILE_TIMES[0])['x']:.3g} m", fontsize=8)
        panel_label(ax, lab)
    fig.suptitle("Sand, 32°, $Q_M$ = 85 -> 70 g/s at 100 s, 70 -> 100 g/s at 150 s; " + grid_label(d), fontsize=8)
    return fig


@register("ch03", "fig3_16_flux_changes", inputs=_inputs("flux_change"),
          caption="Changes of the inflow flux, sand at 32 deg: Q_M = 85 -> 70 g/s at 100 s and 70 -> 100 g/s at 150 s. Velocity (a, c) and thickness (b, d) at 105.5 s (the channel narrows by deposition on the inside of the levees) and 155 s (it widens by eroding them); (e) h(y) and (f) u(y) at x = 1.75 m at 100, 150, 200 s (markers) against the steady BVP for 85, 70 and 100 g/s (lines). The grid is printed on the figure.")
def fig3_16(config=None):
    return plot_fig3_16(load_run("flux_change"))


# ------------------------------------------------------------------ figs 3.17-3.19
QM16_FIELD_TIMES = (125.5, 127.3, 250.0)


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


def plot_fig3_17_18(d: dict, which: str):
    QM = params_of(d).schedule[0][1]
    fig = _figure(7.0, 3.6)
    gs = fig.add_gridspec(1, 1)
    _fields_block(fig, gs[0], d, QM16_FIELD_TIMES, which, "abc", xsec=section_x(d))
    fig.suptitle(f"Sand, 32°, $Q_M$ = {QM * G_PER_S:g} g/s (erosion-deposition waves); {grid_label(d)}", fontsize=8)
    return fig


def space_time(d: dict, t0: float, t1: float, y: float = 0.0):
    """Output frames in [t0, t1]: (t, x, h(x, y, t)) along the row nearest y."""
    j = int(np.argmin(np.abs(d["y"] - y)))
    k = np.nonzero((d["t"] >= t0) & (d["t"] <= t1))[0]
    return d["t"][k], d["x"], d["h"][k, :, j].astype(np.float64)


def plot_fig3_19(d: dict):
    mat = params_of(d).material
    t, h = probe_series(d)
    per = wave_period(t, h)
    px, py = d["probe_xy"][0]
    fig = _figure(7.0, 3.4)
    ax = fig.add_subplot(1, 1, 1)
    ax.plot(t, h * MM, "k-", lw=0.7)
    ax.axhline(fr.h_stop(mat) * MM, color="0.5", ls="--", lw=0.8, label=r"$h_{stop}$")
    ax.axhline(fr.h_star(mat) * MM, color="tab:blue", ls=":", lw=0.8, label=r"$h_*$")
    ax.axvline(per["t_from"], color="tab:red", lw=0.5, ls="-.", label=f"period measured after {per['t_from']:g} s")
    ax.set_xlim(0, t[-1])
    ax.set_ylim(0, max(10.0, 1.05 * h.max() * MM))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("h [mm]")
    ax.legend(loc="lower right", fontsize=6)
    ax.set_title(f"x = {px:g} m, y = {py:g} m: period T = {per['period']:.2f} s "
                 f"(median of {per['n_waves']} intervals, mean {per['period_mean']:.2f} ± {per['period_std']:.2f} s); "
                 f"{grid_label(d)}", fontsize=7)
    ts, xs, H = space_time(d, 200.0, 240.0)
    if len(ts) >= 4:
        ins = ax.inset_axes([0.065, 0.2, 0.2, 0.66])
        ins.imshow(H.T * MM, origin="lower", aspect="auto", extent=[ts[0], ts[-1], xs[0], xs[-1]],
                   cmap="viridis", vmin=0, vmax=H_MAX * MM, interpolation="nearest")
        ins.axhline(px, color="w", lw=0.5, ls="--")
        ins.set_xlabel("t [s]", fontsize=6, labelpad=1)
        ins.set_ylabel("x [m]", fontsize=6, labelpad=1)
        ins.tick_params(labelsize=5)
        ins.set_title("h(x, y = 0, t), 0-10 mm", fontsize=6, pad=2)
    return fig


@register("ch03", "fig3_17_qm16_velocity", inputs=_inputs("qm16"),
          caption="2-D run, sand at 32 deg, Q_M = 16 g/s: downslope velocity at (a) 125.5 s, (b) 127.3 s, (c) 250 s: erosion-deposition waves run over the deposit laid down by earlier waves and stop at its front. The grid is printed on the figure.")
def fig3_17(config=None):
    return plot_fig3_17_18(load_run("qm16"), "u")


@register("ch03", "fig3_18_qm16_thickness", inputs=_inputs("qm16"),
          caption="As fig. 3.17, thickness h at (a) 125.5 s, (b) 127.3 s, (c) 250 s.")
def fig3_18(config=None):
    return plot_fig3_17_18(load_run("qm16"), "h")


@register("ch03", "fig3_19_qm16_probe", inputs=_inputs("qm16"),
          caption="Q_M = 16 g/s: thickness at x = 1.25 m, y = 0 against time (every step) with h_stop and h*, the computed wave period (median interval between up-crossings of the mid level after 150 s; the thesis's own value is withheld in this copy; Takagi et al. 2011 measured about 11.5 s), and (inset) h along y = 0 against x and t over 200-240 s.")
def fig3_19(config=None):
    return plot_fig3_19(load_run("qm16"))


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


def plot_mangeney(d: dict):
    mat = params_of(d).material
    QM = params_of(d).schedule[0][1]
    tl = float(d["t"][-1])
    c = mangeney_comparison(d, tl)
    ref = data.load("ch3_mangeney2007_simulation").table.iloc[0]
    ft = data.load("ch3_felix_thomas2004_thickness").table
    fig = _figure(7.0, 5.6)
    gs = fig.add_gridspec(3, 2, height_ratios=[1, 1, 2.2])
    for r, (which, lab) in enumerate((("u", "a"), ("h", "b"))):
        ax = fig.add_subplot(gs[r, :])
        im = _field(ax, d, tl, which, 0.04 if which == "u" else 0.004, xsec=c["x"], label=lab)
        cb = fig.colorbar(im, ax=ax, extend="max", pad=0.01, aspect=8)
        cb.set_label(r"$\bar u$ [m/s]" if which == "u" else "h [mm]", fontsize=7)
        if r == 0:
            ax.tick_params(labelbottom=False)
        else:
            ax.set_xlabel("x [m]")
    ac = fig.add_subplot(gs[2, 0])
    ad = fig.add_subplot(gs[2, 1])
    sec = section(d, tl)
    hs = c["h_stop"]
    refs = [(hs, "0.4", "--", rf"$h_{{stop}}$ = {hs * MM:.3f} mm"),
            (float(ref["thickness"]), "tab:green", "-",
             f"Mangeney et al.: {ref['thickness'] * MM:.3f} mm = {ref['thickness_over_hstop']:g} $h_{{stop}}$")]
    for (_, row), ls in zip(ft.iterrows(), (":", "-.")):
        refs.append((float(row["thickness"]), "tab:red", ls,
                     f"Félix & Thomas, {row['mass_flux'] * G_PER_S:g} g/s: {row['thickness'] * MM:g} mm"))
    refs.append((c["h_start"], "tab:purple", ":", rf"$h_{{start}}$ = {c['h_start'] * MM:.3f} mm (inviscid family: [$h_*$, $h_{{start}}$])"))
    ac.plot(sec["y"] * CM, sec["h"] * MM, "ko", ms=2)
    ac2 = ac.twinx()
    ac2.plot(sec["y"] * CM, sec["u"], "s", color="tab:orange", ms=2)
    ac2.set_ylabel(r"$\bar u$ [m/s] (orange)", color="tab:orange")
    ac2.set_ylim(0, 1.6 * c["u_c"])
    for v, col, ls, lab in refs[:-1]:
        ac.axhline(v * MM, color=col, ls=ls, lw=0.8)
    ac.set_ylim(0, 4.0)
    ac.set_xlim(-0.1 * CM, 0.1 * CM)
    ac.set_xlabel("y [cm]")
    ac.set_ylabel("h [mm] (black)")
    ac.set_title(f"x = {c['x']:.3g} m, t = {tl:g} s: H = {c['H'] * MM:.3f} mm = {c['H/h_stop']:.3f} $h_{{stop}}$", fontsize=7)
    panel_label(ac, "c")
    t, h = probe_series(d)
    ad.plot(t, h / hs, "k-", lw=0.8, label="computed, y = 0")
    for v, col, ls, lab in refs:
        ad.axhline(v / hs, color=col, ls=ls, lw=0.8, label=lab)
    ad.set_ylim(0, 1.1 * c["h_start"] / hs)
    ad.set_xlabel("t [s]")
    ad.set_ylabel(rf"$h/h_{{stop}}$ at x = {d['probe_xy'][0, 0]:g} m")
    ad.legend(fontsize=5, loc="lower right")
    panel_label(ad, "d")
    fig.suptitle(f"Inviscid model of Mangeney et al. (2007): glass beads, 25°, $Q_M$ = {QM * G_PER_S:g} g/s, "
                 rf"$\nu$ = 0, $\kappa$ = {mat.kappa:g}, L = {mat.L * MM:g} mm; {grid_label(d)}", fontsize=7)
    return fig


@register("ch03", "fig3_mangeney2007", inputs=_inputs("mangeney2007"),
          caption="Section 4.5: the inviscid model (nu = 0) with the Pouliquen & Forterre (2002) friction law of Mangeney et al. (2007) (Gamma = 0, beta* = beta, kappa = 1e-3, L = 0.8 mm), glass beads at 25 deg, Q_M = 12 g/s, t = 145 s: (a) velocity, (b) thickness, (c) h(y) and u(y) at x = 1.5 m against h_stop, Mangeney et al.'s 1.03 h_stop = 2.754 mm and Felix & Thomas's (2004) 3.12 and 3.37 mm, (d) h/h_stop at x = 1.5 m, y = 0 against time. The grid is printed on the figure.")
def fig_mangeney(config=None):
    return plot_mangeney(load_run("mangeney2007"))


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
            _row(f"steady channel thickness H [mm], {at}", "qm85", d, "BVP H (thesis: withheld, 'good agreement'); issue: within 1 %",
                 c["H_bvp"] * MM, c["H"] * MM, "h at the centre cell"),
            _row(f"moving width W [cm], {at}", "qm85", d, "BVP W; issue: within 5 %", c["W_bvp"] * CM, c["W"] * CM,
                 f"cells with non-zero momentum x dy; resolution dy = {c['dy'] * MM:.3g} mm (the edge cells, where the BVP u "
                 "is below 1 % of u_c, are held static)"),
            _row(f"width where u >= 0.1 u_max [cm], {at}", "qm85", d, "same measure of the BVP profile", c["W10_bvp"] * CM,
                 c["W10"] * CM, "linear interpolation between cell centres (sub-cell)"),
            _row(f"centre-line velocity [m/s], {at}", "qm85", d, "BVP u(0)", c["u_c_bvp"], c["u_c"], ""),
            _row(f"mass flux through the section [g/s], {at}", "qm85", d, "inflow Q_M", params_of(d).schedule[0][1] * G_PER_S,
                 c["flux"] * G_PER_S, "the channel carries the whole inflow"),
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
                     f"({int(np.count_nonzero(sp > 1e-12))} faster than 1e-12 m/s): flank cells that slumped during the "
                     "drainage, decelerating to rest (notebook: creep check, which continues the deposit); every other "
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
                _row(f"fig 3.16 width where u >= 0.1 u_max [cm], {at}", "flux_change", d, "same measure of the BVP profile",
                     c["W10_bvp"] * CM, c["W10"] * CM, ""),
                _row(f"fig 3.16 thickness H [mm], {at}", "flux_change", d, "BVP H; thesis: H_before, H_after 'virtually the same'",
                     c["H_bvp"] * MM, c["H"] * MM, ""),
            ]
    d = runs.get("qm16")
    if d is not None:
        mat = params_of(d).material
        t, h = probe_series(d)
        per = wave_period(t, h)
        takagi = float(data.load("ch3_takagi2011_wave_period").table["wave_period"].iloc[0])
        rows += [
            _row("erosion-deposition wave period [s], x = 1.25 m, y = 0", "qm16", d,
                 "thesis's simulated period withheld in this copy; Takagi et al. (2011) experiment: about 11.5 s", takagi,
                 per["period"], f"median of {per['n_waves']} intervals after {per['t_from']:g} s; mean "
                 f"{per['period_mean']:.2f} +- {per['period_std']:.2f} s. The thesis also finds its period 'significantly' "
                 "shorter than 11.5 s"),
            _row("front arrival at x = 1.25 m, y = 0 [s]", "qm16", d, "78 s (fig 3.19 caption); 'approximately 90 s' (text)",
                 78.0, arrival_time(t, h), "the thesis gives two values; the arrival depends on the grid (the front speed converges slowly under refinement)"),
            _row("deposit (trough) thickness between waves [mm], after 150 s", "qm16", d,
                 f"'just over [withheld]', between h_stop = {fr.h_stop(mat) * MM:.2f} and h* = {fr.h_star(mat) * MM:.2f} mm",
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
                 "Mangeney et al. (2007): 1.03 h_stop = 2.754 mm (their grid 400 x 300)", float(ref["thickness"]) * MM, c["H"] * MM, ""),
            _row(f"§4.5 H / h_stop, {at}", "mangeney2007", d, "1.03", float(ref["thickness_over_hstop"]), c["H/h_stop"],
                 f"h_stop = {c['h_stop'] * MM:.3f} mm; inviscid steady family spans [h*, h_start] = "
                 f"[{c['h_stop'] * MM:.3f}, {c['h_start'] * MM:.3f}] mm"),
        ]
        for _, r in ft.iterrows():
            rows.append(_row(f"§4.5 H vs Félix & Thomas (2004) at {r['mass_flux'] * G_PER_S:g} g/s [mm]", "mangeney2007", d,
                             "experiment (thicker than the inviscid model)", float(r["thickness"]) * MM, c["H"] * MM, ""))
        rows.append(_row(f"§4.5 shear-layer width [mm], {at}", "mangeney2007", d,
                         "Mangeney et al.: W_boundary ~ 2.2 mm = 3.3 of their cells", float(ref["boundary_layer_width"]) * MM,
                         c["shear_layer"] * MM, f"(W_moving - W_{{u>=0.9u_max}})/2; {c['shear_layer'] / c['dy']:.2f} cells of dy = "
                         f"{c['dy'] * MM:.3g} mm: set by the grid, as the thesis argues"))
    return rows


SIM_RUNS = ("qm85", "flux_change", "qm16", "mangeney2007")


@register_table("ch03", "simulation_comparison",
                "Chapter 3 section 4: computed values of the 2-D runs (grid in the 'grid' column) against the steady theory "
                "(thesislib.channel), the thesis's statements and the quoted data.")
def table_simulation_comparison(config=None) -> pd.DataFrame:
    return pd.DataFrame(comparison_rows({r: load_run(r) for r in SIM_RUNS}))


# the result files this table reads (for a Snakemake table rule that tracks inputs, as figures do)
table_simulation_comparison.inputs = _inputs(*SIM_RUNS)


def creep_check(d: dict, duration: float = 0.5, caps=(None, 2.5e-4)) -> pd.DataFrame:
    """Continue the final state of a run (e.g. the drained deposit of ``qm85`` at 110 s, no inflow)
    for ``duration`` seconds with each time-step cap in ``caps`` (None: CFL alone) and report the
    cells that still move at the end: a deposit at rest has none (or only speeds at the
    floating-point floor of the force balance); a speed that scaled with the step would be a
    time-step creep."""
    import dataclasses

    from ..models import avalanche2d as av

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
                     "thickness of moving cells [mm]": (f"{h[mov].min() * MM:.2f}-{h[mov].max() * MM:.2f}" if np.any(mov) else ""),
                     "max speed [mm/s]": float(sp.max()) * 1e3,
                     "median speed of moving cells [mm/s]": float(np.median(sp[mov])) * 1e3 if np.any(mov) else 0.0,
                     "max |h change| [mm]": float(np.abs(h - h0).max()) * MM,
                     "sum |h change| dx dy [cm^3]": float(np.abs(h - h0).sum()) * p.dx * p.dy * 1e6})
    return pd.DataFrame(rows)
