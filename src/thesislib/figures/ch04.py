r"""Chapter 4 (granular fingering on a cone): figures 4.6-4.8 and tables.

* fig. 4.6 the developed cone (:func:`thesislib.models.cone.removed_wedge_angle`);
* fig. 4.7 the axisymmetric run at Q = 37 cm^3/s (run ``q37`` under
  ``ch04: simulations: runs:``): h(r), u(r), Fr(r) at its output times;
* fig. 4.8 (a) r_crit(Q) of the sweep runs ``rcrit_q*`` against the two
  measured radii quoted in the text (data/ch4_critical_radius.csv), (b) the
  number of fully developed fingers from (4.4)-(4.6) with the chapter 3 channel,
  (c) the finger width W_total(Q_finger) against the measured mean 18 mm
  (data/ch4_finger_width.csv);
* tables ``ch04/cone_geometry`` (quoted geometry and what follows from it) and
  ``ch04/rcrit_fingers`` (the sweep).

Result files ``results/ch04/cone/<run>.nc`` come from the Snakemake rule
``simulate`` and are declared through ``inputs``.  When a file is missing (a
figure made outside the workflow, or the chapter notebook under the test
configuration) the run is computed on the spot from the active config: the
runs take seconds.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .. import data
from .. import fingering as fg
from .. import results
from ..materials import rad
from ..tables import register_table
from . import register
from .style import MM, new_figure, panel_label

RUNS_DIR = "results/ch04/cone"
SWEEP_PREFIX = "rcrit_q"
MAIN_RUN = "q37"
CM3 = 1e6  # m^3 -> cm^3


# ------------------------------------------------------------------ runs
def _cfg(config) -> dict:
    """The given config, or the active workflow config when it has no ``ch04`` section."""
    if (config or {}).get("ch04"):
        return config
    from ..paths import load_config

    return load_config()


def _runs(config) -> dict:
    return ((_cfg(config)).get("ch04", {}) or {}).get("simulations", {}).get("runs", {}) or {}


def sweep_runs(config) -> list[str]:
    """The r_crit sweep runs of the config (names ``rcrit_q*``), by increasing flux."""
    from ..simulate import run_params

    config = _cfg(config)
    names = [r for r in _runs(config) if r.startswith(SWEEP_PREFIX)]
    return sorted(names, key=lambda r: float(run_params(config, "cone", r).get("Q_cm3s", run_params(config, "cone", r).get("Q", 0) * CM3)))


def _inputs_main(config):
    return [str(results.result_path("ch04", "cone", MAIN_RUN, relative=True))] if MAIN_RUN in _runs(config) else []


def _inputs_sweep(config):
    return [str(results.result_path("ch04", "cone", r, relative=True)) for r in sweep_runs(config)]


def result_path(run: str):
    return results.result_path("ch04", "cone", run)


def get_run(config, run: str, compute_missing: bool = True) -> dict:
    """``results/ch04/cone/<run>.nc`` if present, else (``compute_missing``) the run computed now."""
    from ..models import cone
    from ..simulate import run_params

    p = result_path(run)
    if p.is_file():
        return results.load(p)
    if not compute_missing:
        return results.load_run("ch04", "cone", run)  # raises MissingResultError naming the target
    return cone.run(cone.ConeParams.from_dict(run_params(_cfg(config), "cone", run)), out=None, progress=False)


def grid_label(d: dict) -> str:
    i = d["info"]
    return f"nr = {i['params']['nr']} (dr = {i['dr'] * MM:.3g} mm)"


def sweep(config, compute_missing: bool = True) -> pd.DataFrame:
    """r_crit and the finger number of every sweep run (SI columns)."""
    from ..models import cone

    config = _cfg(config)
    rows = []
    for r in sweep_runs(config):
        d = get_run(config, r, compute_missing)
        c = fg.critical_radius(d)
        p = cone.ConeParams.from_dict(d["info"]["params"])
        row = {"run": r, "Q": c.Q, "r_crit": c.r_crit, "t_crit": c.t_crit, "r_Fr_min": c.r_Fr_min,
               "nr": p.nr, "dr": p.dr, "gate_crossing": bool(c.r_Fr_min < p.R_gate + 5 * p.dr)}
        try:
            f = fg.finger_number(c.Q, c.r_crit, p.material)
            row.update(Q_finger=f.Q_finger, W_total=f.W_total, n=f.n, q_perimeter=f.q_perimeter)
        except ValueError:
            row.update(Q_finger=math.nan, W_total=math.nan, n=math.nan, q_perimeter=math.nan)
        rows.append(row)
    return pd.DataFrame(rows)


# ------------------------------------------------------------------ fig 4.6
def plot_developed_cone(geom: dict | None = None):
    from ..models import cone

    if geom is None:
        geom = cone_geometry()
    zeta = geom["zeta"]
    Lr, Rg = geom["Lr"], geom["R_gate"]
    wedge = cone.removed_wedge_angle(zeta)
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


def cone_geometry() -> dict:
    """Quoted geometry (data/ch4_cone_geometry.csv, SI) and what follows from it."""
    from ..models import cone

    t = data.load("ch4_cone_geometry").table.iloc[0]
    zeta_geom, slant = cone.cone_slope_from_geometry(float(t["base_radius"]), float(t["height"]))
    return {
        "base_radius": float(t["base_radius"]), "height": float(t["height"]),
        "zeta": float(t["inclination"]), "zeta_from_geometry": zeta_geom, "slant": slant,
        "Lr": float(t["model_domain_length"]), "R_gate": float(t["model_gate_radius"]),
        "gate_diameter": float(t["gate_diameter"]),
    }


@register("ch04", "fig4_6_developed_cone",
          caption="Fig. 4.6: (a) the cone of slope zeta = 28.6 deg (section through the apex); (b) its development, a "
                  "flat disk of radius L_r with a removed wedge of angle 2 pi (1 - cos zeta), so that a circle r = const "
                  "has perimeter 2 pi r cos zeta; red: inside the gate radius R_gate = 85 mm.")
def fig4_6(config=None):
    return plot_developed_cone()


# ------------------------------------------------------------------ fig 4.7
def plot_axisymmetric(d: dict, crit: "fg.CriticalRadius | None" = None):
    from ..models import cone

    p = cone.ConeParams.from_dict(d["info"]["params"])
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
        u = np.where(wet, cone.velocity(h, hu, p.h_dry), np.nan)
        axes[1].plot(r, u * 1e3, color=col)
        F = np.where(wet, cone.froude_profile(h, hu, m, p.h_dry), np.nan)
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


@register("ch04", "fig4_7_axisymmetric_q37", inputs=_inputs_main,
          caption="Fig. 4.7: axisymmetric run at Q = 37 cm^3/s (gate at R = 85 mm with Fr = 1, eq. 4.3): (a) thickness, "
                  "(b) depth-averaged radial velocity, (c) Froude number against r at several times; r_crit is the front "
                  "when the minimum of Fr behind it reaches beta* = 0.2.")
def fig4_7(config=None):
    return plot_axisymmetric(get_run(config, MAIN_RUN))


# ------------------------------------------------------------------ fig 4.8
def measured_critical_radius() -> pd.DataFrame:
    return data.load("ch4_critical_radius").table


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


@register("ch04", "fig4_8_rcrit_fingers", inputs=_inputs_sweep,
          caption="Fig. 4.8: (a) critical radius r_crit(Q) of the axisymmetric model (one run per flux) against the "
                  "critical radii quoted in the text; (b) number of fully developed fingers n = Q/Q_finger from "
                  "(4.4)-(4.6) with the chapter 3 leveed channel on a plane at the cone's slope; (c) the width "
                  "W_total(Q_finger) of those fingers against the measured mean width.")
def fig4_8(config=None):
    return plot_rcrit_fingers(sweep(config))


# ------------------------------------------------------------------ tables
@register_table("ch04", "cone_geometry",
                "Chapter 4 section 2: the cone geometry as quoted, and what follows from it (slope and slant length "
                "from base radius and height; the developed cone).")
def table_cone_geometry(config=None) -> pd.DataFrame:
    from ..models import cone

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
        ("developed cone: removed wedge 2 pi (1 - cos zeta) [deg]", rad(cone.removed_wedge_angle(z)), "fig. 4.6"),
        ("developed cone: angle 2 pi cos zeta [deg]", rad(cone.developed_cone_angle(z)), "perimeter 2 pi r cos zeta"),
    ]
    return pd.DataFrame(rows, columns=["quantity", "value", "note"])


@register_table("ch04", "rcrit_fingers",
                "Chapter 4 section 4: critical radius and number of fully developed fingers of the axisymmetric model "
                "for each flux of the sweep (grid in the 'nr' column).")
def table_rcrit_fingers(config=None) -> pd.DataFrame:
    sw = sweep(config)
    return pd.DataFrame({
        "Q [cm3/s]": sw["Q"] * CM3, "r_crit [mm]": sw["r_crit"] * MM, "t_crit [s]": sw["t_crit"],
        "r of Fr_min [mm]": sw["r_Fr_min"] * MM, "Q_finger [cm3/s]": sw["Q_finger"] * CM3,
        "W_total [mm]": sw["W_total"] * MM, "n fingers": sw["n"], "nr": sw["nr"],
        "crossing at the gate (spurious)": sw["gate_crossing"],
    })


table_rcrit_fingers.inputs = _inputs_sweep
