r"""Chapter 3 section 4: figures 3.14-3.19, the section 4.5 Mangeney et al. (2007)
comparison and the table ``ch03/simulation_comparison``, from the 2-D runs of
:mod:`thesislib.models.avalanche2d`.

Each figure reads result files ``results/ch03/avalanche2d/<run>`` written by
the Snakemake rule ``simulate`` (runs ``qm85``, ``flux_change``, ``qm16``,
``mangeney2007`` under ``ch03: simulations: runs:`` of the active config) through
:mod:`thesislib.results` (a missing result raises
:class:`~thesislib.results.MissingResultError` naming its Snakemake target) and
names them through ``inputs`` so that Snakemake makes the figure depend on them.
The plotting functions ``plot_*`` take the loaded result dicts themselves, so
that the chapter notebook can draw the same figures from a small run computed on
the spot when the results are absent.  Every figure states the grid.  The
measurements (sections, widths, thickness, wave period, the comparison rows, the
creep check) are :mod:`thesislib.analysis.ch03`.
"""

from __future__ import annotations

import numpy as np

from .. import data
from .. import friction as fr
from ..analysis import CM, G_PER_S, MM, frame_index, velocity
from ..analysis.ch03 import (
    FLUX_PROFILE_TIMES,
    flux_change_states,
    grid_label,
    load_run,
    mangeney_comparison,
    params_of,
    probe_series,
    section,
    section_x,
    space_time,
    steady_theory,
    wave_period,
)
from ..analysis.ch03 import inputs as _inputs
from . import register
from .style import RC, panel_label

U_MAX = 0.10  # colour scale of the velocity fields [m/s] (figs 3.14, 3.16, 3.17)
H_MAX = 0.010  # colour scale of the thickness fields [m] (figs 3.15, 3.16, 3.18)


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
          caption="2-D run, sand at 32 deg, Q_M = 85 g/s (inflow stopped at 100 s): downslope velocity at (a) 20 s "
                  "(front laying down levees), (b) 80 s (steady channel), (c) 105 s (draining); (d) u(y) at "
                  "x = 1.75 m at t = 31-91 s (markers) against the steady BVP solution (line). The grid is printed on "
                  "the figure.")
def fig3_14(config=None):
    return plot_fig3_14(load_run("qm85"))


@register("ch03", "fig3_15_qm85_thickness", inputs=_inputs("qm85"),
          caption="As fig. 3.14, thickness h at (a) 20, (b) 80, (c) 105 s; (d) h(y) at x = 1.75 m at t = 100, 105.3 "
                  "and 110 s (drainage leaves super-elevated levees and a central deposit just above h_stop), with "
                  "the steady BVP thickness H and h_stop.")
def fig3_15(config=None):
    return plot_fig3_15(load_run("qm85"))


# ------------------------------------------------------------------ fig 3.16
FLUX_FIELD_TIMES = (105.5, 155.0)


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
          caption="Changes of the inflow flux, sand at 32 deg: Q_M = 85 -> 70 g/s at 100 s and 70 -> 100 g/s at "
                  "150 s. Velocity (a, c) and thickness (b, d) at 105.5 s (the channel narrows by deposition on the "
                  "inside of the levees) and 155 s (it widens by eroding them); (e) h(y) and (f) u(y) at x = 1.75 m "
                  "at 100, 150, 200 s (markers) against the steady BVP for 85, 70 and 100 g/s (lines). The grid is "
                  "printed on the figure.")
def fig3_16(config=None):
    return plot_fig3_16(load_run("flux_change"))


# ------------------------------------------------------------------ figs 3.17-3.19
QM16_FIELD_TIMES = (125.5, 127.3, 250.0)


def plot_fig3_17_18(d: dict, which: str):
    QM = params_of(d).schedule[0][1]
    fig = _figure(7.0, 3.6)
    gs = fig.add_gridspec(1, 1)
    _fields_block(fig, gs[0], d, QM16_FIELD_TIMES, which, "abc", xsec=section_x(d))
    fig.suptitle(f"Sand, 32°, $Q_M$ = {QM * G_PER_S:g} g/s (erosion-deposition waves); {grid_label(d)}", fontsize=8)
    return fig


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
          caption="2-D run, sand at 32 deg, Q_M = 16 g/s: downslope velocity at (a) 125.5 s, (b) 127.3 s, (c) 250 s: "
                  "erosion-deposition waves run over the deposit laid down by earlier waves and stop at its front. "
                  "The grid is printed on the figure.")
def fig3_17(config=None):
    return plot_fig3_17_18(load_run("qm16"), "u")


@register("ch03", "fig3_18_qm16_thickness", inputs=_inputs("qm16"),
          caption="As fig. 3.17, thickness h at (a) 125.5 s, (b) 127.3 s, (c) 250 s.")
def fig3_18(config=None):
    return plot_fig3_17_18(load_run("qm16"), "h")


@register("ch03", "fig3_19_qm16_probe", inputs=_inputs("qm16"),
          caption="Q_M = 16 g/s: thickness at x = 1.25 m, y = 0 against time (every step) with h_stop and h*, the "
                  "computed wave period (median interval between up-crossings of the mid level after 150 s; the "
                  "thesis's own value is withheld in this copy; Takagi et al. 2011 measured about 11.5 s), and "
                  "(inset) h along y = 0 against x and t over 200-240 s.")
def fig3_19(config=None):
    return plot_fig3_19(load_run("qm16"))


# ------------------------------------------------------------------ section 4.5: Mangeney et al. (2007)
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
    refs.append((c["h_start"], "tab:purple", ":",
                 rf"$h_{{start}}$ = {c['h_start'] * MM:.3f} mm (inviscid family: [$h_*$, $h_{{start}}$])"))
    ac.plot(sec["y"] * CM, sec["h"] * MM, "ko", ms=2)
    ac2 = ac.twinx()
    ac2.plot(sec["y"] * CM, sec["u"], "s", color="tab:orange", ms=2)
    ac2.set_ylabel(r"$\bar u$ [m/s] (orange)", color="tab:orange")
    ac2.set_ylim(0, 1.6 * c["u_c"])
    for v, col, ls, _lab in refs[:-1]:
        ac.axhline(v * MM, color=col, ls=ls, lw=0.8)
    ac.set_ylim(0, 4.0)
    ac.set_xlim(-0.1 * CM, 0.1 * CM)
    ac.set_xlabel("y [cm]")
    ac.set_ylabel("h [mm] (black)")
    ac.set_title(f"x = {c['x']:.3g} m, t = {tl:g} s: H = {c['H'] * MM:.3f} mm = {c['H/h_stop']:.3f} $h_{{stop}}$",
                 fontsize=7)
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
          caption="Section 4.5: the inviscid model (nu = 0) with the Pouliquen & Forterre (2002) friction law of "
                  "Mangeney et al. (2007) (Gamma = 0, beta* = beta, kappa = 1e-3, L = 0.8 mm), glass beads at 25 deg, "
                  "Q_M = 12 g/s, t = 145 s: (a) velocity, (b) thickness, (c) h(y) and u(y) at x = 1.5 m against "
                  "h_stop, Mangeney et al.'s 1.03 h_stop = 2.754 mm and Felix & Thomas's (2004) 3.12 and 3.37 mm, (d) "
                  "h/h_stop at x = 1.5 m, y = 0 against time. The grid is printed on the figure.")
def fig_mangeney(config=None):
    return plot_mangeney(load_run("mangeney2007"))
