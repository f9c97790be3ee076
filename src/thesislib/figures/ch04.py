r"""Chapter 4 (granular fingering on a cone): figures 4.6-4.8 and tables.

* fig. 4.6 the developed cone (:func:`thesislib.analysis.ch04.cone_geometry`);
* fig. 4.7 the axisymmetric run at Q = 37 cm^3/s (run ``q37`` under
  ``ch04: simulations: runs:``): h(r), u(r), Fr(r) at its output times;
* fig. 4.8 (a) r_crit(Q) of the sweep runs ``rcrit_q*`` against the two
  measured radii quoted in the text (data/ch4_critical_radius.csv), (b) the
  number of fully developed fingers from (4.4)-(4.6) with the chapter 3 channel,
  (c) the finger width W_total(Q_finger) against the measured mean 18 mm
  (data/ch4_finger_width.csv);

Result files ``results/ch04/cone/<run>`` come from the Snakemake rule
``simulate``, are declared through ``inputs`` and read through
:mod:`thesislib.analysis.ch04` (:mod:`thesislib.results`): a missing file raises
:class:`~thesislib.results.MissingResultError` naming its Snakemake target (the
figures never run a simulation; the chapter notebook computes small runs itself).
The tables are :mod:`thesislib.tables`.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .. import data
from .. import fingering as fg
from ..materials import rad
from ..analysis import CM3, velocity
from ..analysis.ch04 import (
    MAIN_RUN,
    cone_geometry,
    froude_profile,
    get_run,
    grid_label,
    inputs_main,
    inputs_sweep,
    measured_critical_radius,
    params_of,
    sweep,
)
from . import register
from .style import MM, new_figure, panel_label


# ------------------------------------------------------------------ runs


# ------------------------------------------------------------------ fig 4.6
def plot_developed_cone(geom: dict | None = None):
    if geom is None:
        geom = cone_geometry()
    zeta = geom["zeta"]
    Lr, Rg = geom["Lr"], geom["R_gate"]
    wedge = geom["removed_wedge"]
    fig, (a, b) = new_figure(2, 1, width=3.3, height=3.1)
    # (a) side view of the cone
    Rb, H = geom["base_radius"], geom["height"]
    a.fill([-Rb * MM, 0, Rb * MM], [0, H * MM, 0], color="0.85", ec="k", lw=1)
    a.plot([0, Rg * math.cos(zeta) * MM], [H * MM, (H - Rg * math.sin(zeta)) * MM], "C3", lw=2.5,
           label=f"r < R_gate = {Rg * MM:.0f} mm")
    ang = np.linspace(math.pi - zeta, math.pi, 30)
    a.plot(Rb * MM + 80 * np.cos(ang), 80 * np.sin(ang), "k", lw=0.8)
    a.text(Rb * MM - 240, 14, rf"$\zeta = {rad(zeta):.1f}^\circ$", fontsize=7)
    a.annotate("", xy=(Rb * MM, -20), xytext=(0, -20), arrowprops=dict(arrowstyle="<->", lw=0.8))
    a.text(Rb * MM / 2, -55, f"{Rb * MM:.1f} mm", ha="center", fontsize=7)
    a.annotate("", xy=(-Rb * MM - 20, H * MM), xytext=(-Rb * MM - 20, 0), arrowprops=dict(arrowstyle="<->", lw=0.8))
    a.text(-Rb * MM - 30, H * MM / 2, f"{H * MM:.1f} mm", ha="right", va="center", fontsize=7, rotation=90)
    a.text(Rb * MM / 2 + 10, H * MM / 2 + 15, f"r (generatrix),\nslant {geom['slant'] * MM:.1f} mm",
           fontsize=7, rotation=-rad(zeta), rotation_mode="anchor", ha="center", va="bottom")
    a.set_aspect("equal")
    a.set_xlim(-Rb * MM - 90, Rb * MM + 30)
    a.set_ylim(-80, H * MM + 120)
    a.set_xlabel("horizontal distance [mm]")
    a.set_ylabel("z [mm]")
    a.legend(loc="upper right", fontsize=7)
    panel_label(a, "a")
    # (b) developed cone: disk of radius Lr without a wedge of angle 2 pi (1 - cos zeta)
    th0 = 0.5 * wedge
    th = np.linspace(th0, 2 * math.pi - th0, 400) + 0.5 * math.pi
    xs = np.concatenate([[0], Lr * np.cos(th), [0]]) * MM
    ys = np.concatenate([[0], Lr * np.sin(th), [0]]) * MM
    b.fill(xs, ys, color="0.85", ec="k", lw=1)
    b.fill(Rg * MM * np.concatenate([[0], np.cos(th), [0]]), Rg * MM * np.concatenate([[0], np.sin(th), [0]]),
           color="C3", alpha=0.5, lw=0)
    b.plot(Rg * MM * np.cos(th), Rg * MM * np.sin(th), "C3", lw=1.2, label=f"gate, R = {Rg * MM:.0f} mm")
    tw = np.linspace(-th0, th0, 50) + 0.5 * math.pi
    b.plot(0.35 * Lr * MM * np.cos(tw), 0.35 * Lr * MM * np.sin(tw), "k", lw=0.8)
    b.text(0, 0.42 * Lr * MM, rf"$2\pi(1-\cos\zeta) = {rad(wedge):.1f}^\circ$", ha="center", fontsize=7)
    b.text(0, -0.6 * Lr * MM, rf"$0 \leq \theta \leq 2\pi\cos\zeta = {rad(2 * math.pi - wedge):.1f}^\circ$",
           ha="center", fontsize=7)
    b.set_aspect("equal")
    b.set_xlabel("[mm]")
    b.legend(loc="lower right", fontsize=7)
    b.set_title(f"developed cone, L_r = {Lr * MM:.1f} mm", fontsize=8)
    panel_label(b, "b")
    return fig


@register("ch04", "fig4_6_developed_cone",
          caption="Fig. 4.6: (a) the cone of slope zeta = 28.6 deg (section through the apex); (b) its development, a "
                  "flat disk of radius L_r with a removed wedge of angle 2 pi (1 - cos zeta), so that a circle "
                  "r = const has perimeter 2 pi r cos zeta; red: inside the gate radius R_gate = 85 mm.")
def fig4_6(config=None):
    return plot_developed_cone()


# ------------------------------------------------------------------ fig 4.7
def plot_axisymmetric(d: dict, crit: "fg.CriticalRadius | None" = None):
    p = params_of(d)
    m = p.material
    crit = fg.critical_radius(d) if crit is None else crit
    fig, axes = new_figure(3, 1, width=2.9, height=2.6)
    r = d["r"] * MM
    cmap = __import__("matplotlib").colormaps["viridis"]
    nt = len(d["t"])
    for k in range(nt):
        h = d["h"][k].astype(float)
        hu = d["hu"][k].astype(float)
        wet = h > p.h_front
        col = cmap(k / max(nt - 1, 1))
        lab = f"t = {d['t'][k]:g} s"
        hp = np.where(h > p.h_dry, h, np.nan)
        axes[0].plot(r, hp * MM, color=col, label=lab)
        u = np.where(wet, velocity(h, hu, p.h_dry), np.nan)
        axes[1].plot(r, u * 1e3, color=col)
        F = np.where(wet, froude_profile(h, hu, m, p.h_dry), np.nan)
        axes[2].plot(r, F, color=col)
    axes[2].axhline(m.beta_star, color="k", ls="--", lw=0.9)
    axes[2].text(r[-1], m.beta_star * 1.08, r"$\beta^* = %g$" % m.beta_star, ha="right", fontsize=7)
    if math.isfinite(crit.r_crit):
        for ax in axes:
            ax.axvline(crit.r_crit * MM, color="C3", lw=0.9, ls=":")
        axes[2].text(crit.r_crit * MM, 1.5, f" r_crit = {crit.r_crit * MM:.0f} mm\n t = {crit.t_crit:.2f} s",
                     color="C3", fontsize=7, va="bottom")
    axes[0].set_ylabel("h [mm]")
    axes[1].set_ylabel(r"$\bar u_r$ [mm/s]")
    axes[2].set_ylabel("Fr")
    axes[2].set_yscale("log")
    axes[2].set_ylim(0.1, 5)
    for ax, lab in zip(axes, "abc"):
        ax.set_xlabel("r [mm]")
        ax.set_xlim(p.R_gate * MM - 5, p.r_outer * MM)
        panel_label(ax, lab)
    axes[0].legend(fontsize=6, loc="upper right", ncol=1)
    fig.suptitle(f"Q = {p.Q * CM3:g} cm$^3$/s, gate Fr = {p.Fr_gate:g} at R = {p.R_gate * MM:g} mm, {grid_label(d)}; "
                 f"Fr on cells thicker than {p.h_front * MM:g} mm", fontsize=8)
    return fig


@register("ch04", "fig4_7_axisymmetric_q37", inputs=inputs_main,
          caption="Fig. 4.7: axisymmetric run at Q = 37 cm^3/s (gate at R = 85 mm with Fr = 1, eq. 4.3): (a) "
                  "thickness, (b) depth-averaged radial velocity, (c) Froude number against r at several times; "
                  "r_crit is the front when the minimum of Fr behind it reaches beta* = 0.2.")
def fig4_7(config=None):
    return plot_axisymmetric(get_run(config, MAIN_RUN))


# ------------------------------------------------------------------ fig 4.8


def plot_rcrit_fingers(sw: pd.DataFrame):
    meas = measured_critical_radius()
    wmeas = float(data.load("ch4_finger_width").table.iloc[0]["mean_finger_width"])
    fig, (a, b, c) = new_figure(3, 1, width=2.8, height=2.6)
    Q = sw["Q"].to_numpy() * CM3
    ok = ~sw["gate_crossing"].to_numpy(bool)
    a.plot(Q[ok], sw["r_crit"][ok] * MM, "o", color="0.5", mec="k", ms=4, label="axisymmetric model")
    if np.any(~ok):
        a.plot(Q[~ok], sw["r_crit"][~ok] * MM, "x", color="C3", label="spurious (at the gate)")
    a.plot(meas["volume_flux"] * CM3, meas["critical_radius"] * MM, "^", color="C2", mec="k", ms=6,
           label="experiment (quoted)")
    if ok.sum() >= 2:
        s, i0 = fg.linear_fit(Q[ok], sw["r_crit"][ok] * MM)
        qq = np.linspace(min(Q.min(), 10), max(Q.max(), 37), 10)
        a.plot(qq, s * qq + i0, color="0.5", lw=0.8, label=f"fit {s:.1f} mm/(cm$^3$/s)")
    a.set_xlabel(r"Q [cm$^3$/s]")
    a.set_ylabel(r"$r_{crit}$ [mm]")
    a.legend(fontsize=6, loc="lower right")
    panel_label(a, "a")
    ok2 = ok & np.isfinite(sw["n"].to_numpy(float))
    b.plot(Q[ok2], sw["n"][ok2], "o", color="0.5", mec="k", ms=4, label="(4.4)-(4.6), ch. 3 channel")
    b.set_xlabel(r"Q [cm$^3$/s]")
    b.set_ylabel("number of fingers n")
    b.text(0.97, 0.03, "measured numbers not quoted in the text", transform=b.transAxes, fontsize=6, ha="right")
    b.legend(fontsize=6, loc="lower right", bbox_to_anchor=(1.0, 0.08))
    panel_label(b, "b")
    c.plot(Q[ok2], sw["W_total"][ok2] * MM, "o", color="0.5", mec="k", ms=4, label=r"$W_{total}(Q_{finger})$")
    c.axhline(wmeas * MM, color="C2", ls="--", label=f"measured mean width {wmeas * MM:g} mm")
    c.set_xlabel(r"Q [cm$^3$/s]")
    c.set_ylabel("finger width [mm]")
    c.set_ylim(0, None)
    c.legend(fontsize=6, loc="lower right")
    panel_label(c, "c")
    if len(sw):
        fig.suptitle(f"sweep grid nr = {int(sw['nr'].iloc[0])} (dr = {sw['dr'].iloc[0] * MM:.3g} mm)", fontsize=8)
    return fig


@register("ch04", "fig4_8_rcrit_fingers", inputs=inputs_sweep,
          caption="Fig. 4.8: (a) critical radius r_crit(Q) of the axisymmetric model (one run per flux) against the "
                  "critical radii quoted in the text; (b) number of fully developed fingers n = Q/Q_finger from "
                  "(4.4)-(4.6) with the chapter 3 leveed channel on a plane at the cone's slope; (c) the width "
                  "W_total(Q_finger) of those fingers against the measured mean width.")
def fig4_8(config=None):
    return plot_rcrit_fingers(sweep(config))


# ------------------------------------------------------------------ beyond the thesis (steady onset, 2-D cone)
from . import ch04_beyond  # noqa: E402,F401  (registers its figures)
