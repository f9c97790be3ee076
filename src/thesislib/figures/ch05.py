"""Chapter 5 figures: inviscid and viscous travelling roll waves (figures 5.6-5.11, 5.16, 5.17).

Table 5.1 is ``ch05/table5_1_parameters`` in :mod:`thesislib.tables`.
Options come from ``config['figures']['ch05']``.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from matplotlib.colors import ListedColormap

from .. import rollwaves as rw
from ..analysis import frame_index
from ..analysis.ch05 import (
    experiment_amplitudes,
    experiment_speeds,
    flux_matched_wave,
    last_wave_comparison,
    load_sim,
    probe_wave_amplitudes,
    random_run_speeds,
    reference_front,
    sim_grid_label,
    sim_inputs,
    sim_params,
)
from ..materials import bidisperse_mixture
from . import register
from .style import MM, new_figure, panel_label

LARGE_GREEN = "#7fbf7f"


def _opts(config) -> dict:
    return (config or {}).get("figures", {}).get("ch05", {})


def _max_wavelength(o) -> float:
    return float(o.get("max_wavelength_m", rw.DEFAULT_MAX_WAVELENGTH))


# ---------------------------------------------------------------------------- 5.6
@register("ch05", "fig5_6_fixed_hstar_waves",
          caption="Roll waves with h* = 2 mm, phi0 = 0.5 and several troughs h+: (a) thickness, dotted h_min and "
                  "h_max; (b) depth-averaged velocity; crosses mark the critical point. All travel at u_w (4.14).")
def fig5_6(config=None):
    o = _opts(config)
    m = bidisperse_mixture(0.5)
    hs = 2e-3
    cs = rw.critical_state(m, hs)
    fr = np.array(o.get("fig5_6_trough_fractions", [0.95, 0.8, 0.6, 0.4, 0.2, 0.02]))
    n = int(o.get("profile_points", 300))
    fig, (a, b) = new_figure(2, 1, width=3.4, height=2.6)
    for k, r in enumerate(fr):
        w = rw.inviscid_wave(m, hs, cs.h_min + r * (hs - cs.h_min), n=n)
        c = f"C{k}"
        a.plot(w.xi, w.h * MM, c)
        a.plot([w.wavelength] * 2, [w.h_minus * MM, w.h_plus * MM], c, lw=0.7)
        b.plot(w.xi, w.u, c, label=f"h+ = {w.h_plus * MM:.2f} mm")
        b.plot([w.wavelength] * 2, [w.u[-1], w.u[0]], c, lw=0.7)
        xs = w.xi_star
        a.plot(xs, hs * MM, "x", color=c)
        b.plot(xs, cs.u_star, "x", color=c)
    for v in (cs.h_min, cs.h_max):
        a.axhline(v * MM, color="k", ls=":", lw=0.8)
    a.set_xlabel("xi [m]")
    a.set_ylabel("h [mm]")
    b.set_xlabel("xi [m]")
    b.set_ylabel("u [m/s]")
    b.legend(fontsize=6)
    a.set_title(f"u_w = {cs.speed:.3f} m/s", fontsize=8)
    panel_label(a, "a")
    panel_label(b, "b")
    return fig


# ---------------------------------------------------------------------------- 5.7
@register("ch05", "fig5_7_same_flux_family",
          caption="Family of roll waves with the flux of a steady uniform inflow h0 = 2 mm, phi0 = 0.5; crosses: h*, "
                  "dashed: h_min and h_max of each h*. The family is cut at the wavelength max_wavelength_m.")
def fig5_7(config=None):
    o = _opts(config)
    m = bidisperse_mixture(0.5)
    k = int(o.get("family_members", 8))
    fam = rw.same_flux_family(m, 2e-3, n=k, max_wavelength=_max_wavelength(o))
    fig, ax = new_figure(1, 1, width=6.0, height=3.0)
    x0 = 0.0
    for i in range(k):
        w = fam.wave(i, n=int(o.get("profile_points", 300)))
        c = f"C{i % 10}"
        ax.plot(x0 + w.xi, w.h * MM, c)
        ax.plot([x0 + w.wavelength] * 2, [w.h_minus * MM, w.h_plus * MM], c, lw=0.8)
        ax.plot(x0 + w.xi_star, w.h_star * MM, "x", color=c)
        ax.hlines([w.state.h_min * MM, w.state.h_max * MM], x0, x0 + w.wavelength, colors=c, linestyles="--", lw=0.7)
        x0 += w.wavelength
    ax.axhline(2.0, color="0.5", lw=0.6)
    ax.set_xlabel("xi [m] (members placed one after another)")
    ax.set_ylabel("h [mm]")
    ax.set_title(f"h0 = 2 mm, phi0 = 0.5, q0 = {fam.q0 * 1e4:.3f} cm^2/s", fontsize=8)
    return fig


# ---------------------------------------------------------------------------- 5.8
@register("ch05", "fig5_8_amplitude_speed_wavelength",
          caption="Amplitude against (a) wave speed and (b) wavelength for the families from h0 = 2 mm and several "
                  "phi0 (phi0 = 0 absent: h0 < h*_min). Shaded: measured speeds of the 80/20 and 40/60 mixtures.")
def fig5_8(config=None):
    o = _opts(config)
    phis = o.get("fig5_8_phi0", [0.2, 0.4, 0.6, 0.8, 1.0])
    n = int(o.get("fig5_8_members", 30))
    fig, (a, b) = new_figure(2, 1, width=3.4, height=2.8)
    for k, phi in enumerate(phis):
        fam = rw.same_flux_family(bidisperse_mixture(phi), 2e-3, n=n, max_wavelength=_max_wavelength(o))
        ok = fam.valid
        a.plot(fam.speed[ok], fam.amplitude[ok] * MM, f"C{k}", label=f"phi0 = {phi:g}")
        b.plot(fam.wavelength[ok], fam.amplitude[ok] * MM, f"C{k}")
    try:
        from ..data import load

        t = load("ch5_rollwave_experiments").table
        top = a.get_ylim()[1]
        for k, (_, r) in enumerate(t.iterrows()):
            a.axvspan(r["wave_speed"] - r["wave_speed_unc"], r["wave_speed"] + r["wave_speed_unc"], color="0.85",
                      zorder=0)
            a.text(r["wave_speed"], top * (0.95 - 0.06 * k), str(r["mixture"]), fontsize=6, ha="center", va="top")
    except Exception:  # data module unavailable: plot the theory alone
        pass
    a.set_xlabel("u_w [m/s]")
    a.set_ylabel("amplitude h- - h+ [mm]")
    b.set_xlabel("wavelength [m]")
    b.set_ylabel("amplitude h- - h+ [mm]")
    a.legend(fontsize=6)
    panel_label(a, "a")
    panel_label(b, "b")
    return fig


# ---------------------------------------------------------------------------- 5.9
@register("ch05", "fig5_9_concentration_roots",
          caption="Concentration roots phi(1) (5.3, blue) and phi(2) (5.4, red) against h for several Q2: solid "
                  "Q2 < Q1, dashed Q2 > Q1, bold Q2 = Q1; black marker: bifurcation h_b (5.14). h* = 2 mm, "
                  "phi0 = 0.5, A = 0.25.")
def fig5_9(config=None):
    o = _opts(config)
    m = bidisperse_mixture(0.5)
    A = 0.25
    cs = rw.critical_state(m, 2e-3)
    w = rw.inviscid_wave(m, 2e-3, cs.h_min + 1e-9 * (2e-3 - cs.h_min), n=2)
    hb = rw.bifurcation_thickness(w, A)
    h = np.linspace(cs.h_zero * 1.02, max(1.6 * hb, cs.h_max), int(o.get("n_points", 600)))
    fig, ax = new_figure(1, 1, width=4.4, height=3.2)
    for r in o.get("fig5_9_Q2_ratios", [0.25, 0.5, 0.75, 1.0, 1.02, 1.1]):
        p1, p2 = rw.concentration_roots(w, A, r * w.Q1, h)
        ls, lw = ("-", 1.0) if r < 1 else (("-", 2.4) if r == 1 else ("--", 1.0))
        ax.plot(h * MM, p1, color="tab:blue", ls=ls, lw=lw)
        ax.plot(h * MM, p2, color="tab:red", ls=ls, lw=lw)
    ax.plot(hb * MM, 1.0, "ko")
    ax.axhspan(0, 1, color="0.95", zorder=0)
    ax.set_ylim(0, 2.0)
    ax.set_xlabel("h [mm]")
    ax.set_ylabel("phi")
    ax.set_title(f"h_b = {hb * MM:.3f} mm", fontsize=8)
    return fig


# ---------------------------------------------------------------------------- 5.10
def _fig10_solutions(w, A, phi0):
    """Example solutions of each permissible class on wave w (thin lines) and the flux-matched one."""
    r = rw.regime(w, A)
    out = []
    for frac in (0.25, 0.5, 0.75):
        out.append(rw.continuous_solution(w, A, frac * w.Q1))
    out.append(rw.continuous_solution(w, A, w.Q1))  # bold: Q2 = Q1
    if r == 2:
        hb = rw.bifurcation_thickness(w, A)
        for s in (0.3, 0.6, 0.9):
            out.append(rw.full_shock_solution(w, A, hb + s * (w.h_minus - hb)))
    if r == 3:
        qs = rw.Q2_star(w, A)
        for frac in (0.4, 0.8):
            out.append(rw.continuous_solution(w, A, w.Q1 + frac * (qs - w.Q1)))
            out.append(rw.root2_solution(w, A, w.Q1 + frac * (qs - w.Q1)))
        for s in (0.3, 0.6, 0.9):
            out.append(rw.partial_shock_solution(w, A, w.h_plus + s * (w.h_minus - w.h_plus)))
    return out, rw.flux_matched_solution(w, A, phi0)


@register("ch05", "fig5_10_concentration_regimes",
          caption="Concentration solutions phi(xi) (a, c, e) and interfaces eta = h phi (b, d, f) on the wave "
                  "h* = 2.05 mm, h+ = 1.38 mm, phi0 = 0.8 for A = 0.2 (continuous), 0.6 (full internal shock) and 0.9 "
                  "(partial internal shock); green: large particles of the solution with the inflow small-particle "
                  "flux.")
def fig5_10(config=None):
    o = _opts(config)
    m = bidisperse_mixture(0.8)
    w = rw.inviscid_wave(m, 2.05e-3, 1.38e-3, n=int(o.get("profile_points", 300)))
    fig, axes = new_figure(2, 3, width=3.0, height=2.1)
    labels = "abcdef"
    for row, A in enumerate((0.2, 0.6, 0.9)):
        ap, ae = axes[row]
        sols, match = _fig10_solutions(w, A, 0.8)
        xi = w.xi
        for s in sols:
            lw = 2.0 if (s.kind == rw.CONTINUOUS and s.Q2 == w.Q1) else 0.9
            if s.kind == rw.CONTINUOUS_ROOT2:
                style = dict(color="tab:red", ls="--", lw=0.9)
            elif s.kind in (rw.FULL_SHOCK, rw.PARTIAL_SHOCK):
                style = dict(color="k", ls="-.", lw=0.8)
            else:
                style = dict(color="tab:blue", ls="-" if s.Q2 <= w.Q1 else "--", lw=lw)
            ap.plot(xi, s.phi, **style)
            ae.plot(xi, s.eta * MM, **style)
        ae.fill_between(xi, match.eta * MM, w.h * MM, color=LARGE_GREEN, alpha=0.7, lw=0)
        ap.plot(xi, match.phi, color="tab:green", lw=1.6)
        ae.plot(xi, w.h * MM, "k", lw=1.4)
        ap.axhline(1.0, color="k", lw=1.2)
        if rw.regime(w, A) == 2:
            hb = rw.bifurcation_thickness(w, A)
            xb = w.xi_of_h(hb)
            ap.plot(xb, 1.0, "ko", ms=4)
            ae.plot(xb, hb * MM, "ko", ms=4)
        ap.set_ylim(0, 1.05)
        ap.set_ylabel("phi")
        ae.set_ylabel("z [mm]")
        ap.set_title(f"A = {A:g}: {match.kind}", fontsize=8)
        panel_label(ap, labels[2 * row])
        panel_label(ae, labels[2 * row + 1])
    for ax in axes[-1]:
        ax.set_xlabel("xi [m]")
    return fig


# ---------------------------------------------------------------------------- 5.11
PHASE_COLOURS = ["0.75", "tab:blue", "tab:orange", "tab:purple", "tab:red"]


@register("ch05", "fig5_11_phase_diagram",
          caption="Classes of inviscid travelling-wave solutions forming from a steady uniform inflow h0 = 2 mm, "
                  "phi0 = 0.8, against perturbation frequency f and shear A (total and small-particle fluxes matched).")
def fig5_11(config=None):
    o = _opts(config)
    nf = int(o.get("phase_nf", 40))
    nA = int(o.get("phase_nA", 40))
    fmax = float(o.get("phase_fmax_hz", 5.0))
    f = np.linspace(fmax / nf, fmax, nf)
    A = np.linspace(0.0, 1.0, nA)
    pd = rw.phase_diagram(bidisperse_mixture(0.8), 2e-3, 0.8, f, A, max_wavelength=_max_wavelength(o))
    fig, ax = new_figure(1, 1, width=4.6, height=3.4)
    df, dA = f[1] - f[0], A[1] - A[0] if nA > 1 else 1.0
    fe = np.concatenate([[f[0] - df / 2], f + df / 2])
    Ae = np.concatenate([[A[0] - dA / 2], A + dA / 2])
    cmap = ListedColormap(PHASE_COLOURS)
    ax.pcolormesh(fe, Ae, pd.classes, cmap=cmap, vmin=-0.5, vmax=len(rw.CLASSES) - 0.5, shading="flat")
    present = sorted(set(pd.classes.ravel().tolist()))
    from matplotlib.patches import Patch

    ax.legend(handles=[Patch(color=PHASE_COLOURS[i], label=rw.CLASSES[i]) for i in present], fontsize=6,
              loc="upper right")
    ax.axvline(pd.f_min, color="k", lw=0.8, ls=":")
    ax.set_xlim(fe[0], fe[-1])
    ax.set_ylim(0, 1)
    ax.set_xlabel("f [Hz]")
    ax.set_ylabel("A")
    ax.set_title(f"f_min = {pd.f_min:.3f} Hz (wavelength {_max_wavelength(o):g} m)", fontsize=8)
    return fig


# ---------------------------------------------------------------------------- 5.16 / 5.17
@lru_cache(maxsize=4)
def viscous_family(wavelength: float = 0.3, steps: int = 8):
    """(material, continuation steps) of figures 5.16/5.17 (cached: both figures share it)."""
    m = bidisperse_mixture(0.4)
    return m, tuple(rw.viscous_continuation(m, 2e-3, wavelength, steps=steps))


def _viscous_family(o):
    return viscous_family(float(o.get("viscous_wavelength_m", 0.3)), int(o.get("viscous_steps", 8)))


@register("ch05", "fig5_16_viscous_bvp",
          caption="Viscous travelling waves from the BVP (A 6)-(A 10), h0 = 2 mm, phi0 = 0.4, nu from (3.19): (a) "
                  "h(xi), (b) phase plane (n, h). Black: continuation steps (all with the inflow flux q0); red: "
                  "wavelength 0.3 m.")
def fig5_16(config=None):
    o = _opts(config)
    m, waves = _viscous_family(o)
    fig, (a, b) = new_figure(2, 1, width=3.4, height=2.8)
    for w in waves[:-1]:
        a.plot(w.xi, w.h * MM, "k", lw=0.7)
        b.plot(w.n, w.h * MM, "k", lw=0.7)
    w = waves[-1]
    a.plot(w.xi, w.h * MM, "r", lw=1.5)
    b.plot(w.n, w.h * MM, "r", lw=1.5)
    a.set_xlabel("xi [m]")
    a.set_ylabel("h [mm]")
    b.set_xlabel("n = dh/dxi")
    b.set_ylabel("h [mm]")
    a.set_title(f"u_w = {w.speed:.4f} m/s at {w.wavelength:g} m", fontsize=8)
    panel_label(a, "a")
    panel_label(b, "b")
    return fig


@register("ch05", "fig5_17_viscous_vs_inviscid",
          caption="Viscous (BVP, nu from (3.19)) against inviscid travelling waves of the same wavelength 0.3 m and "
                  "inflow flux (h0 = 2 mm, phi0 = 0.4): (a) three periods, (b) close-up of the last wave front.")
def fig5_17(config=None):
    o = _opts(config)
    m, waves = _viscous_family(o)
    v = waves[-1]
    inv = rw.wave_at_wavelength(m, 2e-3, v.wavelength, n=int(o.get("profile_points", 300)) * 2)
    # both start at their trough (xi = 0); the inviscid shock sits at xi = wavelength
    fig, (a, b) = new_figure(2, 1, width=3.4, height=2.8)
    for j in range(4):
        for ax, lw in ((a, 1.0), (b, 1.3)):
            if ax is a and j == 3:
                continue
            ax.plot(v.xi + j * v.wavelength, v.h * MM, "k", lw=lw, label="viscous" if j == 0 else None)
            ax.plot(inv.xi + j * inv.wavelength, inv.h * MM, "r--", lw=lw, label="inviscid" if j == 0 else None)
            ax.plot([(j + 1) * inv.wavelength] * 2, [inv.h_minus * MM, inv.h_plus * MM], "r--", lw=lw)
    b.set_xlim(3 * inv.wavelength - 0.03, 3 * inv.wavelength + 0.01)
    a.legend(fontsize=6)
    a.set_xlabel("xi [m]")
    a.set_ylabel("h [mm]")
    b.set_xlabel("xi [m]")
    b.set_ylabel("h [mm]")
    a.set_title(f"u_w: viscous {v.speed:.4f}, inviscid {inv.speed:.4f} m/s", fontsize=8)
    panel_label(a, "a")
    panel_label(b, "b")
    return fig


# ============================================================================ section 6: PDE runs
# Figures 5.12-5.15 read results/ch05/rollwaves1d/<run> (thesislib.models.rollwaves1d, runs a01,
# a05, random_phi08, random_phi04 under ch05: simulations: runs: of the active config) through
# thesislib.analysis.ch05 (thesislib.results: a missing result raises MissingResultError naming its
# Snakemake target) and name them through ``inputs``; the measurements are thesislib.analysis.ch05.
# The plot_* functions take the loaded result dicts, so the chapter notebook can draw the same
# figures from small runs computed on the spot.  Every figure states the grid.
TRACER_RED = "#d62728"


def _layers(ax, x, h, phi, phiR=None, lw=1.3):
    """Thickness h (black), large grains between eta = h phi and h (green), red tracer grains between
    eta_R = h phi_R and h, small grains below eta (white)."""
    ax.fill_between(x, h * phi * MM, h * MM, color=LARGE_GREEN, lw=0)
    if phiR is not None and np.any(phiR < 1.0):
        ax.fill_between(x, h * phiR * MM, h * MM, where=phiR < 1.0, color=TRACER_RED, lw=0, interpolate=True)
    ax.plot(x, h * phi * MM, color="0.3", lw=0.5)
    ax.plot(x, h * MM, "k", lw=lw)


def plot_fig5_12(d01: dict, d05: dict, t: float = 20.0):
    fig, axes = new_figure(2, 2, width=4.0, height=2.2)
    for col, d in enumerate((d01, d05)):
        p = sim_params(d)
        k = frame_index(d, t)
        x = d["x"]
        h = d["frames"][k, 0].astype(np.float64)
        phi = d["frames"][k, 2].astype(np.float64)
        ax = axes[col][0]
        _layers(ax, x, h, phi, lw=0.9)
        ax.set_xlim(0, p.Lx)
        ax.set_ylim(0, None)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("z [mm]")
        ax.set_title(f"A = {p.A:g}, t = {d['t'][k]:g} s", fontsize=8)
        panel_label(ax, "ab"[col])
        c = last_wave_comparison(d, t)
        w, sol = flux_matched_wave(d)
        ax = axes[col][1]
        sel = (x > c["x_back"] - 0.03) & (x < c["x_front"] + 0.03)
        _layers(ax, x[sel], h[sel], phi[sel])
        xi = c["x_front"] - w.wavelength + w.xi  # inviscid shock placed at the computed front
        ax.plot(xi, w.h * MM, "r", lw=1.2, label="inviscid ODE")
        ax.plot(xi, sol.eta * MM, "r", lw=0.8)
        ax.plot([c["x_front"]] * 2, [w.h_plus * MM, w.h_minus * MM], "r", lw=1.2)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("z [mm]")
        ax.set_title(f"last wave: u_w {c.get('speed', float('nan')):.3f} m/s (ODE {w.speed:.3f}), "
                     f"wavelength {c['wavelength']:.3f} m (ODE {w.wavelength:.3f})\nODE concentration: {sol.kind}",
                     fontsize=6.5)
        ax.legend(fontsize=6, loc="upper center")
        panel_label(ax, "cd"[col])
    fig.suptitle(f"h0 = {sim_params(d01).h0 * MM:g} mm, phi0 = {sim_params(d01).phi0:g}, f = "
                 f"{sim_params(d01).frequency:g} Hz; {sim_grid_label(d01)}", fontsize=8)
    return fig


@register("ch05", "fig5_12_pde_periodic", inputs=sim_inputs("a01", "a05"),
          caption="PDE runs (3.7), (3.9)-(3.10) at t = 20 s from h0 = 2 mm, phi0 = 0.8 with a 2 Hz inflow "
                  "perturbation delta = h0/100: thickness h (black) and interface eta (large grains green, small "
                  "white) for (a) A = 0.1, (b) A = 0.5; (c, d) the last wave against the inviscid travelling wave "
                  "with the inflow total and small-particle fluxes and the forcing frequency (red). The grid is "
                  "printed on the figure.")
def fig5_12(config=None):
    return plot_fig5_12(load_sim("a01"), load_sim("a05"))


def plot_fig5_13(d01: dict, d05: dict, before: float = 0.5, after: float = 0.12):
    p0 = sim_params(d01)
    times = [t for t in d01["t"] if t >= p0.tracer_t - 1e-9]
    fig, axes = new_figure(2, len(times), width=3.4, height=1.45)
    axes = np.atleast_2d(axes)
    for col, d in enumerate((d01, d05)):
        p = sim_params(d)
        x = d["x"]
        x0, x1 = d["info"]["tracer_region"]
        xf0 = x1 - p.tracer_x[1] if p.tracer_front_x is not None else x1
        w, _ = flux_matched_wave(d)
        for row, t in enumerate(times):
            k = frame_index(d, t)
            ax = axes[row][col]
            xf = reference_front(d, k, xf0, p.tracer_t, w.speed)
            sel = (x > xf - before) & (x < xf + after)
            F = d["frames"][k].astype(np.float64)
            _layers(ax, x[sel], F[0, sel], F[2, sel], F[3, sel])
            xp = d["particles"][k]
            xp = xp[np.isfinite(xp)]
            # at the surface: the larger of the two cells around the particle (a particle on a front sits on the crest)
            ip = np.clip(np.searchsorted(x, xp), 1, x.size - 1)
            ax.plot(xp, np.maximum(F[0, ip - 1], F[0, ip]) * MM + 0.15, "o", color=TRACER_RED, ms=3, mec="k", mew=0.4)
            ax.plot(xf, np.interp(xf - 0.005, x, F[0]) * MM + 0.5, "*", color="k", ms=6)
            ax.set_xlim(xf - before, xf + after)
            ax.set_ylim(0, 5.5)
            ax.text(0.13, 0.95, f"t - {p.tracer_t:g} s = {t - p.tracer_t:.2g} s", transform=ax.transAxes, fontsize=6.5,
                    va="top")
            ax.set_ylabel("z [mm]", fontsize=7)
            if row == 0:
                ax.set_title(f"A = {p.A:g}", fontsize=8)
            if row == len(times) - 1:
                ax.set_xlabel("x [m]")
            panel_label(ax, "abcdefgh"[2 * row + col] if 2 * row + col < 8 else "")
    fig.suptitle(f"tracer region {x0:.3f}-{x1:.3f} m at {p0.tracer_t:g} s; {sim_grid_label(d01)}", fontsize=7)
    return fig


@register("ch05", "fig5_13_pde_tracer", inputs=sim_inputs("a01", "a05"),
          caption="Internal kinematics of the waves of fig. 5.12 for A = 0.1 (left) and A = 0.5 (right): thickness h "
                  "(black), large grains (green), red tracer grains (6.3)-(6.4) introduced 1 cm behind a wave front at "
                  "t = 20 s, small grains (white); red dots: surface particles (6.5) released at the tracer region's "
                  "edges; the star tracks the reference wave front. Times relative to the tracer's introduction.")
def fig5_13(config=None):
    return plot_fig5_13(load_sim("a01"), load_sim("a05"))


def _spacetime_rgb(S):
    """RGB image of the space-time frames: the large-grain concentration 1 - phi from white (its
    minimum in the plot) to green (its maximum), blended towards red by the fraction of the large
    grains that are red tracer grains, (1 - phi_R)/(1 - phi)."""
    phi = S[:, 1].astype(np.float64)
    phiR = S[:, 2].astype(np.float64)
    large = 1.0 - phi
    lo, hi = float(large.min()), float(large.max())
    ln = (large - lo) / max(hi - lo, 1e-12)
    q = np.clip(np.where(large > 1e-12, (1.0 - phiR) / np.maximum(large, 1e-12), 0.0), 0.0, 1.0)
    white = np.array([1.0, 1.0, 1.0])
    green = np.array([0.1, 0.5, 0.1])
    redc = np.array([0.85, 0.1, 0.1])
    base = (1 - ln)[..., None] * white + ln[..., None] * green
    return (1 - q)[..., None] * base + q[..., None] * redc


def plot_fig5_14(d08: dict, d04: dict):
    exp = experiment_speeds()
    fig, axes = new_figure(2, 1, width=3.5, height=4.2)
    for col, d in enumerate((d08, d04)):
        p = sim_params(d)
        x, t = d["x_spacetime"], d["st_t"]
        ax = axes[col]
        ax.imshow(_spacetime_rgb(d["st_frames"]), origin="lower", aspect="auto", interpolation="nearest",
                  extent=[x[0], x[-1], t[0], t[-1]])
        v = random_run_speeds(d)
        e = [val for key, val in exp.items() if abs(key - p.phi0) < 1e-9]
        txt = f"fronts: u_w = {v.mean():.3f} +- {v.std():.3f} m/s ({v.size} waves)" if v.size else "no fronts tracked"
        if e:
            txt += f"\nmeasured {e[0][0]:.2f} +- {e[0][1]:.3f} m/s"
        ax.set_title(f"phi0 = {p.phi0:g}, A = {p.A:g}\n{txt}", fontsize=7)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("t [s]")
        panel_label(ax, "ab"[col])
    fig.suptitle(sim_grid_label(d08), fontsize=7)
    return fig


@register("ch05", "fig5_14_pde_random_spacetime", inputs=sim_inputs("random_phi08", "random_phi04"),
          caption="Aerial space-time plots, 1 < x < 3.5 m, of runs with a pseudo-random inflow perturbation (A = 0.1): "
                  "(a) phi0 = 0.8, (b) phi0 = 0.4; green: large-grain concentration 1 - phi, red: tracer region "
                  "introduced near the inflow at t = 20 s. Titles: mean and spread of the tracked front speeds and the "
                  "measured wave speeds of the 80/20 and 40/60 mixtures.")
def fig5_14(config=None):
    return plot_fig5_14(load_sim("random_phi08"), load_sim("random_phi04"))


def plot_fig5_15(d08: dict, d04: dict):
    exp = experiment_amplitudes()
    fig, axes = new_figure(1, 2, width=6.5, height=1.7)
    for row, d in enumerate((d08, d04)):
        p = sim_params(d)
        t = d["probe_t"]
        v = d["probe_v"][:, 0].astype(np.float64)
        t0 = p.spacetime_start if p.spacetime_start is not None else (p.tracer_t or 0.0)
        sel = t >= t0
        ax = axes[row]
        _layers(ax, t[sel], v[sel, 0], v[sel, 2], lw=1.0)
        ax.set_xlim(t[sel][0], t[sel][-1])
        ax.set_ylim(0, None)
        ax.set_ylabel("z [mm]")
        amp = probe_wave_amplitudes(t[sel], v[sel, 0])
        e = [val for key, val in exp.items() if abs(key - p.phi0) < 1e-9]
        txt = f"; median wave amplitude {np.median(amp) * MM:.2f} mm ({amp.size} waves)" if amp.size else ""
        if e:
            txt += f", experiment ~{e[0] * MM:g} mm"
        ax.set_title(f"phi0 = {p.phi0:g}, x = {d['probe_x'][0]:.3g} m{txt}", fontsize=7)
        panel_label(ax, "ab"[row])
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(sim_grid_label(d08), fontsize=7)
    return fig


@register("ch05", "fig5_15_pde_random_internal", inputs=sim_inputs("random_phi08", "random_phi04"),
          caption="Internal space-time plots at x = 3.25 m of the runs of fig. 5.14: thickness h (black), large "
                  "grains (green) above the interface eta = h phi, small grains (white) below; (a) phi0 = 0.8, (b) "
                  "phi0 = 0.4.")
def fig5_15(config=None):
    return plot_fig5_15(load_sim("random_phi08"), load_sim("random_phi04"))


# ---------------------------------------------------------------------------
# Beyond the thesis (issue 14): the "local" coupling, friction and flow rule (3.14)-(3.17) of the
# local concentration phi(x, t), against the thesis's effectively monodisperse model.
LOCAL_COLOUR = "tab:blue"


def _coupled():
    from ..analysis import ch05 as an5

    return an5


# the Snakemake inputs of the coupling figures: the four runs and their local twins
_COUPLED_INPUTS = sim_inputs(*_coupled().COUPLED_RUNS, *_coupled().COUPLED_RUNS.values())


def _coupled_pairs(names=None):
    an5 = _coupled()
    names = names or an5.PDE_RUNS
    return {r: (load_sim(r), load_sim(an5.COUPLED_RUNS[r])) for r in names}


def plot_coupled_periodic(pairs: dict):
    """Last wave at the tracer time of the periodic runs, effective (black) and local (blue), each
    aligned at its own front; thin lines: the interface eta = h phi; red dashed: the inviscid
    travelling wave of the inflow mixture with the forcing frequency."""
    runs = [r for r in ("a01", "a05") if r in pairs]
    fig, axes = new_figure(len(runs), 2, width=3.4, height=1.9)
    axes = np.atleast_2d(axes).reshape(2, len(runs))
    for col, r in enumerate(runs):
        for d, colour, lab in zip(pairs[r], ("k", LOCAL_COLOUR), ("effective", "local")):
            p = sim_params(d)
            c = last_wave_comparison(d)
            k = frame_index(d, p.tracer_t)
            x = d["x"]
            h = d["frames"][k, 0].astype(np.float64)
            phi = d["frames"][k, 2].astype(np.float64)
            sel = (x > c["x_back"] - 0.05) & (x < c["x_front"] + 0.03)
            xi = x[sel] - c["x_front"]
            axes[0][col].plot(xi, h[sel] * MM, color=colour, lw=1.2,
                              label=f"{lab}: u_w {c['speed']:.3f} m/s, lambda {c['wavelength']:.3f} m")
            axes[0][col].plot(xi, h[sel] * phi[sel] * MM, color=colour, lw=0.6)
            axes[1][col].plot(xi, phi[sel], color=colour, lw=1.0, label=lab)
        w, sol = flux_matched_wave(pairs[r][0])
        axes[0][col].plot(w.xi - w.wavelength, w.h * MM, "r--", lw=0.9,
                          label=f"inviscid wave (phi0): u_w {w.speed:.3f} m/s")
        p = sim_params(pairs[r][0])
        axes[0][col].set_title(f"A = {p.A:g}, phi0 = {p.phi0:g}, t = {p.tracer_t:g} s", fontsize=8)
        axes[0][col].set_ylabel("h, eta = h phi [mm]")
        axes[0][col].set_ylim(0, 1.5 * axes[0][col].get_ylim()[1])
        axes[0][col].legend(fontsize=5.5, loc="upper right")
        axes[1][col].set_ylabel("phi")
        axes[1][col].set_xlabel("x - x_front [m]")
        axes[1][col].legend(fontsize=6, loc="lower left")
        for row in (0, 1):
            panel_label(axes[row][col], "abcd"[2 * row + col])
    fig.suptitle(sim_grid_label(pairs[runs[0]][0]), fontsize=7)
    return fig


@register("ch05", "coupled_periodic_waves",
          inputs=sim_inputs("a01", "a05", "a01_local", "a05_local"),
          caption="Beyond the thesis: the last wave at t = 20 s of the periodic runs of fig. 5.12 (2 Hz, phi0 = 0.8) "
                  "with the effectively monodisperse friction of phi0 (black) and with the friction of the local "
                  "concentration phi(x, t) (blue), each aligned at its front: (a, b) thickness h and interface "
                  "eta = h phi (thin), with the inviscid travelling wave of the phi0 mixture (red dashed); (c, d) phi. "
                  "Legends: front speeds and wavelengths.")
def coupled_periodic_waves(config=None):
    return plot_coupled_periodic(_coupled_pairs(("a01", "a05")))


def plot_coupled_speeds(pairs: dict, grid2: dict | None = None):
    """Tracked front speeds of the random runs (boxes: effective, local) beside the measured speeds
    (grey band: mean +- uncertainty) and the inviscid travelling wave of the phi0 mixture at the
    effective run's front spacing (red); periodic runs: the last wave's front speed (points)."""
    from .. import rollwaves as rw_

    an5 = _coupled()
    exp = experiment_speeds()
    fig, ax = new_figure(1, 1, width=6.0, height=3.0)
    pos, labels = [], []
    i = 0
    for r in ("random_phi08", "random_phi04"):
        if r not in pairs:
            continue
        p = sim_params(pairs[r][0])
        e = exp.get(p.phi0)
        if e:
            ax.fill_between([i - 0.45, i + 1.45], e[0] - e[1], e[0] + e[1], color="0.85", lw=0)
            ax.plot([i - 0.45, i + 1.45], [e[0]] * 2, color="0.5", lw=1.0)
        lam = an5.random_run_wavelength(pairs[r][0])
        w = rw_.wave_at_wavelength(p.material, p.h0, lam)
        ax.plot([i - 0.45, i + 1.45], [w.speed] * 2, "r--", lw=0.9)
        for j, (d, colour, lab) in enumerate(zip(pairs[r], ("k", LOCAL_COLOUR), ("effective", "local"))):
            v = random_run_speeds(d)
            b = ax.boxplot(v, positions=[i + j], widths=0.5, patch_artist=True, showfliers=True,
                           flierprops={"ms": 2}, medianprops={"color": colour})
            for patch in b["boxes"]:
                patch.set_facecolor("white")
                patch.set_edgecolor(colour)
            ax.plot(i + j, v.mean(), "D", color=colour, ms=4)
            g = (grid2 or {}).get(d["info"]["params"]["name"])
            if g is not None:
                vg = random_run_speeds(g)
                ax.plot(i + j + 0.32, vg.mean(), "s", mfc="none", mec=colour, ms=4)
            pos.append(i + j)
            labels.append(f"phi0 = {p.phi0:g}\n{lab}")
        i += 2
    for r in ("a01", "a05"):
        if r not in pairs:
            continue
        for j, (d, colour, lab) in enumerate(zip(pairs[r], ("k", LOCAL_COLOUR), ("effective", "local"))):
            c = last_wave_comparison(d)
            ax.plot(i + j, c["speed"], "o", color=colour, ms=4)
            pos.append(i + j)
            labels.append(f"2 Hz\nA = {sim_params(d).A:g}\n{lab}")
        w, _ = flux_matched_wave(pairs[r][0])
        ax.plot([i - 0.45, i + 1.45], [w.speed] * 2, "r--", lw=0.9)
        i += 2
    ax.set_xticks(pos)
    ax.set_xticklabels(labels, fontsize=6)
    ax.set_xlim(-0.6, i - 0.4)
    ax.set_ylabel("wave speed u_w [m/s]")
    d0 = next(iter(pairs.values()))[0]
    ax.set_title("boxes: tracked fronts, diamonds: their mean, open squares: 10 000 cells;\ngrey: measured, "
                 f"red dashed: inviscid wave of phi0, points: periodic runs\n{sim_grid_label(d0)}", fontsize=6)
    return fig


def _grid2_runs() -> dict:
    an5 = _coupled()
    out = {}
    for r in tuple(an5.COUPLED_RUNS) + tuple(an5.COUPLED_RUNS.values()):
        d = an5.load_optional(r + an5.GRID2_SUFFIX)
        if d is not None:
            out[r] = d
    return out


@register("ch05", "coupled_wave_speeds",
          inputs=_COUPLED_INPUTS,
          caption="Beyond the thesis: wave speeds with the effectively monodisperse friction of phi0 (black) and the "
                  "friction of the local concentration (blue). Random inflow (fig. 5.14), phi0 = 0.8 and 0.4: "
                  "speeds of the tracked fronts (boxes, means as diamonds), the measured speeds of the 80/20 and 40/60 "
                  "mixtures (grey band, Viroulet et al. 2018 as quoted in ch. 5 section 2) and the inviscid travelling "
                  "wave of the phi0 mixture at the effective run's front spacing (red dashed); periodic 2 Hz runs "
                  "(fig. 5.12): the last wave's front speed. Open squares: the 10 000-cell runs when present.")
def coupled_wave_speeds(config=None):
    return plot_coupled_speeds(_coupled_pairs(), _grid2_runs())


def plot_coupled_particles(pairs: dict):
    """Surface particles (6.5) released at the edges of the tracer region: their separation
    relative to the initial one against the time since release (the concertina effect);
    effective (black), local (blue)."""
    an5 = _coupled()
    names = [r for r in an5.PDE_RUNS if r in pairs]
    fig, axes = new_figure(len(names), 1, width=2.1, height=2.0)
    axes = np.atleast_1d(axes)
    for col, r in enumerate(names):
        ax = axes[col]
        for d, colour, lab in zip(pairs[r], ("k", LOCAL_COLOUR), ("effective", "local")):
            p = sim_params(d)
            P = np.asarray(d["st_particles"], dtype=np.float64)[:, :2]
            t = np.asarray(d["st_t"], dtype=np.float64)
            ok = np.all(np.isfinite(P), axis=1)
            s = (P[ok, 1] - P[ok, 0]) / (P[ok][0, 1] - P[ok][0, 0])
            m = an5.coupling_measures(d)["particles"]
            ax.plot(t[ok] - p.tracer_t, s, color=colour, lw=1.0,
                    label=f"{lab}: u_p/u_w = {m['speed_ratio']:.2f}")
        ax.set_title(f"{r}: phi0 = {p.phi0:g}, A = {p.A:g}", fontsize=7)
        ax.set_xlabel(f"t - {p.tracer_t:g} s [s]")
        ax.set_ylim(0, None)
        if col == 0:
            ax.set_ylabel("separation x1 - x0 / initial")
        ax.set_ylim(0, 1.3 * ax.get_ylim()[1])
        ax.legend(fontsize=5.5, loc="upper right")
        panel_label(ax, "abcd"[col])
    fig.suptitle(sim_grid_label(pairs[names[0]][0]), fontsize=7)
    return fig


@register("ch05", "coupled_surface_particles",
          inputs=_COUPLED_INPUTS,
          caption="Beyond the thesis: the surface particles (6.5) released at the two edges of the tracer region "
                  "(figs 5.13, 5.14): their separation, relative to the initial one, against the time since release, "
                  "with the friction of phi0 (black) and of the local concentration (blue). Oscillations: the "
                  "concertina effect (compression as a front passes, dilation along the wave's back); a separation "
                  "falling to zero: both particles carried at a front (A = 0.5). Legends: mean particle speed over "
                  "the wave speed.")
def coupled_surface_particles(config=None):
    return plot_coupled_particles(_coupled_pairs())


@register("ch05", "coupled_random_spacetime",
          inputs=sim_inputs("random_phi08_local", "random_phi04_local"),
          caption="Beyond the thesis: fig. 5.14 (aerial space-time plots, random inflow, A = 0.1; (a) phi0 = 0.8, "
                  "(b) phi0 = 0.4) with the friction of the local concentration phi(x, t).")
def coupled_random_spacetime(config=None):
    return plot_fig5_14(load_sim("random_phi08_local"), load_sim("random_phi04_local"))
