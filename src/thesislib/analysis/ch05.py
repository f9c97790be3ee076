r"""Chapter 5 analysis: measurements on the 1-D roll-wave PDE runs against the travelling waves.

Results ``results/ch05/rollwaves1d/<run>`` of :mod:`thesislib.models.rollwaves1d`
(runs ``a01``, ``a05``, ``random_phi08``, ``random_phi04`` under
``ch05: simulations: runs:``) are read through :mod:`thesislib.results`.  The
last wave of a periodic run, the tracked front speeds, spacings and probe
amplitudes of the random runs are compared with the inviscid travelling waves
of :mod:`thesislib.rollwaves` (same inflow flux and forcing frequency or front
spacing, section 6) and the measured speeds and amplitudes
(data/ch5_rollwave_experiments.csv).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .. import results
from .. import rollwaves as rw
from ..models import rollwaves1d as rw1
from . import MM, frame_index

CHAPTER, MODEL = "ch05", "rollwaves1d"
PDE_RUNS = ("a01", "a05", "random_phi08", "random_phi04")


# ------------------------------------------------------------------ result files
def sim_inputs(*runs):
    """The ``inputs`` callable of a figure or table reading these runs: their Snakemake targets."""
    return lambda config: results.targets(CHAPTER, MODEL, runs)


def load_sim(run: str) -> dict:
    """``results/ch05/rollwaves1d/<run>`` through :func:`thesislib.results.load_run`
    (:class:`~thesislib.results.MissingResultError` names the Snakemake target when absent)."""
    return results.load_run(CHAPTER, MODEL, run)


def sim_params(d: dict):
    return rw1.RollWaves1DParams.from_dict(d["info"]["params"])


def sim_grid_label(d: dict) -> str:
    p = d["info"]["params"]
    return f"{p['nx']} cells on {p['Lx']:g} m (dx = {p['Lx'] / p['nx'] * MM:.3g} mm), nu = {d['info']['nu']:g} m^1.5/s"


# ------------------------------------------------------------------ periodic runs
def flux_matched_wave(d: dict, n: int = 400):
    """The inviscid travelling wave with the inflow flux q0 (4.23) and the forcing frequency of a
    periodic run, and its concentration solution with the inflow small-particle flux (section 5.4)."""
    p = sim_params(d)
    w = rw.wave_at_frequency(p.material, p.h0, p.frequency, n=n)
    return w, rw.flux_matched_solution(w, p.A, p.phi0)


def last_wave_comparison(d: dict, t: float | None = None) -> dict:
    """The last complete wave of a periodic run at time t (default: the tracer time, 20 s) against
    the flux-matched inviscid wave: wavelength, crest, trough, front speed (fronts tracked over the
    run's space-time frames in x >= Lx - 1.5 m, before t), and the mean concentration of the wave."""
    p = sim_params(d)
    t = p.tracer_t if t is None else t
    k = frame_index(d, t)
    x = d["x"]
    h = d["frames"][k, 0].astype(np.float64)
    phi = d["frames"][k, 2].astype(np.float64)
    a, b, lam, hmax, hmin = rw1.last_wave(x, h)
    sel = (x > a) & (x < b)
    w, sol = flux_matched_wave(d)
    out = {"x_back": a, "x_front": b, "wavelength": lam, "h_max": hmax, "h_min": hmin,
           "mean_phi": float(np.sum(h[sel] * phi[sel]) / np.sum(h[sel])),
           "theory_wavelength": w.wavelength, "theory_h_max": w.h_minus, "theory_h_min": w.h_plus,
           "theory_speed": w.speed, "theory_kind": sol.kind,
           "theory_mean_phi": float(w.mean(lambda hh: hh * sol.phi_of_h(hh)) / w.mean_h)}
    if d["st_t"].size:
        ks = d["st_t"] <= t + 1e-9
        xs = d["x_spacetime"]
        v = rw1.wave_speed_from_frames(xs, d["st_t"][ks], d["st_frames"][ks, 0], (xs[0], xs[-1] - 0.1))
        out["speed"] = float(v.mean()) if v.size else float("nan")
        out["speed_std"] = float(v.std()) if v.size else float("nan")
    return out


def reference_front(d: dict, k: int, x_ref0: float, t0: float, speed: float) -> float:
    """The front nearest x_ref0 + speed (t - t0) in frame k (the star of fig. 5.13)."""
    x = d["x"]
    f = rw1.find_fronts(x, d["frames"][k, 0].astype(np.float64))
    guess = x_ref0 + speed * (d["t"][k] - t0)
    return float(f[np.argmin(np.abs(f - guess))]) if f.size else guess


# ------------------------------------------------------------------ random runs
def random_run_speeds(d: dict, min_points: int = 10) -> np.ndarray:
    """Front speeds of a random-perturbation run: fronts tracked over its space-time frames
    (whole window) with :func:`thesislib.models.rollwaves1d.wave_tracks`; tracks of at least
    ``min_points`` frames [m/s]."""
    x = d["x_spacetime"]
    t = d["st_t"]
    H = d["st_frames"][:, 0].astype(np.float64)
    lev = float(H.mean())
    sp = [np.median(np.diff(f)) for f in (rw1.find_fronts(x, H[k], lev) for k in range(len(t))) if f.size > 1]
    spacing = float(np.median(sp)) if sp else float(x[-1] - x[0])
    tracks = rw1.wave_tracks(x, t, H, lev, max(0.25 * spacing, 3 * (x[1] - x[0])))
    return rw1.track_speeds(tracks, min_points)


def probe_wave_pieces(t, h):
    """Index ranges (a, b) of the complete waves passing a probe: the series cut where h rises
    through its mean (a front arriving); used by :func:`probe_wave_amplitudes`."""
    h = np.asarray(h, dtype=np.float64)
    lev = float(h.mean())
    cut = np.nonzero((h[:-1] < lev) & (h[1:] >= lev))[0] + 1
    return [(a, b) for a, b in zip(cut[:-1], cut[1:]) if b > a]


def probe_wave_amplitudes(t, h) -> np.ndarray:
    """Crest-to-trough amplitude of each wave passing a probe: the series is cut where h rises
    through its mean (a front arriving); each complete piece gives max - min [m]."""
    h = np.asarray(h, dtype=np.float64)
    return np.array([h[a:b].max() - h[a:b].min() for a, b in probe_wave_pieces(t, h)])


def random_run_wavelength(d: dict) -> float:
    """Median front spacing of a random-perturbation run over its space-time frames [m]."""
    x = d["x_spacetime"]
    H = d["st_frames"][:, 0].astype(np.float64)
    lev = float(H.mean())
    sp = np.concatenate([np.diff(f) for f in (rw1.find_fronts(x, H[k], lev) for k in range(len(H))) if f.size > 1])
    return float(np.median(sp))


def experiment_speeds() -> dict:
    try:
        from ..data import load

        t = load("ch5_rollwave_experiments").table
        return {float(r["small_fraction"]): (float(r["wave_speed"]), float(r["wave_speed_unc"]))
                for _, r in t.iterrows()}
    except Exception:  # the data module unavailable: plot without the measurement
        return {}


def experiment_amplitudes() -> dict:
    try:
        from ..data import load

        t = load("ch5_rollwave_experiments").table
        return {float(r["small_fraction"]): float(r["rollwave_amplitude"]) for _, r in t.iterrows()}
    except Exception:  # the data module unavailable
        return {}


# ------------------------------------------------------------------ the comparison table
def pde_comparison(runs: dict) -> pd.DataFrame:
    """Simulated waves against the inviscid travelling waves of thesislib.rollwaves and the experiments.

    ``runs``: loaded result dicts by run name (a01, a05, random_phi08, random_phi04; missing ones are
    skipped).  Periodic runs: the last wave at t = 20 s against the wave with the inflow flux and the
    forcing frequency.  Random runs: tracked front speeds (mean and standard deviation over waves),
    median front spacing and median wave amplitude at the probe, against the wave with the inflow
    flux and that spacing, and the measured speeds/amplitudes (data/ch5_rollwave_experiments.csv).
    The PDE column carries one digit more than the theory columns, so that the convergence table
    (:func:`thesislib.reproduced.convergence_rows`) sees the change from grid to grid."""
    rows = []

    def row(run, q, pde, theory, exp="", note=""):
        rows.append({"run": run, "quantity": q, "PDE": pde, "inviscid travelling wave": theory,
                     "experiment": exp, "note": note})

    for r in ("a01", "a05"):
        if r not in runs:
            continue
        d = runs[r]
        c = last_wave_comparison(d)
        g = sim_grid_label(d)
        row(r, "wave speed [m/s]", f"{c['speed']:.5f}", f"{c['theory_speed']:.4f}", "", g)
        row(r, "wavelength [m]", f"{c['wavelength']:.5f}", f"{c['theory_wavelength']:.4f}")
        row(r, "crest h- [mm]", f"{c['h_max'] * MM:.4f}", f"{c['theory_h_max'] * MM:.3f}")
        row(r, "trough h+ [mm]", f"{c['h_min'] * MM:.4f}", f"{c['theory_h_min'] * MM:.3f}")
        row(r, "mean phi over the wave", f"{c['mean_phi']:.5f}", f"{c['theory_mean_phi']:.4f}", "",
            f"ODE class: {c['theory_kind']}")
    exp_v = experiment_speeds()
    exp_a = experiment_amplitudes()
    for r in ("random_phi08", "random_phi04"):
        if r not in runs:
            continue
        d = runs[r]
        p = sim_params(d)
        v = random_run_speeds(d)
        lam = random_run_wavelength(d)
        w = rw.wave_at_wavelength(p.material, p.h0, lam)
        t = d["probe_t"]
        sel = t >= (p.spacetime_start or 0.0)
        amp = probe_wave_amplitudes(t[sel], d["probe_v"][sel, 0, 0])
        e = exp_v.get(p.phi0)
        row(r, "wave speed [m/s]", f"{v.mean():.4f} +- {v.std():.3f} ({v.size} waves)", f"{w.speed:.3f}",
            f"{e[0]:.2f} +- {e[1]:.3f}" if e else "", sim_grid_label(d))
        row(r, "median front spacing [m]", f"{lam:.4f}", "(input)", "~0.2")
        ea = exp_a.get(p.phi0)
        row(r, "median amplitude at x = 3.25 m [mm]", f"{np.median(amp) * MM:.3f}" if amp.size else "",
            f"{w.amplitude * MM:.2f}", f"~{ea * MM:g}" if ea else "")
    return pd.DataFrame(rows)


# ------------------------------------------------------------------ beyond the thesis: the local coupling
# Issue 14 (ch. 5 section 7): the four runs above ("effective": friction and flow rule (3.14)-(3.17)
# of the inflow phi0) against their twins `<run>_local` (the same rules applied to the local
# concentration phi(x, t), cell by cell).  A second grid, `<run>_nx10000` (config/ch05_grid2.yaml,
# not part of the default workflow), is read when its result files are present.
COUPLED_RUNS = {r: f"{r}_local" for r in PDE_RUNS}
GRID2_SUFFIX = "_nx10000"


def load_optional(run: str):
    """:func:`load_sim` of ``run``, or None when its result file is absent (the grid-2 runs)."""
    try:
        return load_sim(run)
    except results.MissingResultError:
        return None


def crest_concentrations(x, h, phi) -> np.ndarray:
    """phi at the crest (the cell of largest h) of every complete wave of a profile, the waves
    lying between consecutive fronts (:func:`thesislib.models.rollwaves1d.find_fronts`)."""
    x = np.asarray(x, dtype=np.float64)
    h = np.asarray(h, dtype=np.float64)
    phi = np.asarray(phi, dtype=np.float64)
    f = rw1.find_fronts(x, h)
    out = []
    for a, b in zip(f[:-1], f[1:]):
        sel = np.nonzero((x > a) & (x < b))[0]
        if sel.size:
            out.append(phi[sel[np.argmax(h[sel])]])
    return np.array(out)


def surface_particle_motion(d: dict, wave_speed: float) -> dict:
    """The two surface particles (6.5) released at the edges x0 < x1 of the tracer region, over the
    space-time frames while both are in the domain: their mean speed (least squares of x(t), mean
    of the two) against the wave speed, and the range of their separation s(t) = x1 - x0 relative
    to the initial one (the concertina effect: s shrinks as a front passes and grows along the
    wave's back; particles trapped at a front travel at the wave speed)."""
    P = np.asarray(d["st_particles"], dtype=np.float64)[:, :2]
    t = np.asarray(d["st_t"], dtype=np.float64)
    ok = np.all(np.isfinite(P), axis=1)
    if ok.sum() < 3:
        return {"speed": float("nan"), "speed_ratio": float("nan"), "s_min": float("nan"),
                "s_max": float("nan"), "duration": 0.0}
    t, P = t[ok], P[ok]
    v = float(np.mean([np.polyfit(t, P[:, j], 1)[0] for j in range(2)]))
    s = (P[:, 1] - P[:, 0]) / (P[0, 1] - P[0, 0])
    return {"speed": v, "speed_ratio": v / wave_speed, "s_min": float(s.min()), "s_max": float(s.max()),
            "duration": float(t[-1] - t[0])}


def coupling_measures(d: dict) -> dict:
    """The measurements of one run for the coupling comparison (SI units).

    Periodic runs (``perturbation: sine``): the last wave at the tracer time
    (:func:`last_wave_comparison`: front speed from the space-time frames, wavelength, crest
    and trough), phi at its crest, and the mean and extreme phi over it.  Random runs: the
    tracked front speeds (:func:`random_run_speeds`, mean and spread), the median front spacing
    (:func:`random_run_wavelength`), and the median crest-to-trough amplitude and median phi at
    the crest of the waves passing the probe.  Both: :func:`surface_particle_motion`."""
    p = sim_params(d)
    out = {"coupling": p.coupling, "phi0": p.phi0, "A": p.A, "nx": p.nx, "grid": sim_grid_label(d)}
    if p.perturbation == "sine":
        c = last_wave_comparison(d)
        k = frame_index(d, p.tracer_t)
        x = d["x"]
        h = d["frames"][k, 0].astype(np.float64)
        phi = d["frames"][k, 2].astype(np.float64)
        sel = (x > c["x_back"]) & (x < c["x_front"])
        out.update(speed=c["speed"], speed_std=c["speed_std"], n_waves=None, wavelength=c["wavelength"],
                   amplitude=c["h_max"] - c["h_min"], h_max=c["h_max"], h_min=c["h_min"],
                   crest_phi=float(phi[sel][np.argmax(h[sel])]), mean_phi=c["mean_phi"],
                   max_phi=float(phi[sel].max()), theory_speed=c["theory_speed"],
                   theory_wavelength=c["theory_wavelength"],
                   theory_amplitude=c["theory_h_max"] - c["theory_h_min"], theory_kind=c["theory_kind"])
    else:
        v = random_run_speeds(d)
        lam = random_run_wavelength(d)
        t = d["probe_t"]
        sel = t >= (p.spacetime_start or 0.0)
        hp = d["probe_v"][sel, 0, 0].astype(np.float64)
        php = d["probe_v"][sel, 0, 2].astype(np.float64)
        pieces = probe_wave_pieces(t[sel], hp)
        amp = np.array([hp[a:b].max() - hp[a:b].min() for a, b in pieces])
        crest = np.array([php[a + int(np.argmax(hp[a:b]))] for a, b in pieces])
        out.update(speed=float(v.mean()), speed_std=float(v.std()), n_waves=int(v.size), wavelength=lam,
                   amplitude=float(np.median(amp)) if amp.size else float("nan"),
                   crest_phi=float(np.median(crest)) if crest.size else float("nan"),
                   mean_phi=float(np.sum(hp * php) / np.sum(hp)), max_phi=float(php.max()))
    out["particles"] = surface_particle_motion(d, out["speed"])
    return out


def _fmt_speed(m: dict) -> str:
    if m["n_waves"] is None:
        return f"{m['speed']:.4f}"
    return f"{m['speed']:.3f} +- {m['speed_std']:.3f} ({m['n_waves']} waves)"


def coupling_comparison(runs: dict) -> pd.DataFrame:
    """Effective against local coupling, beside the travelling-wave theory and the experiments.

    ``runs``: loaded result dicts by run name (the four of :data:`PDE_RUNS`, their
    :data:`COUPLED_RUNS` twins, and optionally the ``<run>_nx10000`` grid-2 runs; a pair with a
    missing default-grid run is skipped, missing grid-2 runs leave their columns empty).  The
    travelling wave is the inviscid one of the inflow mixture phi0 (effective friction): flux and
    forcing frequency (periodic runs) or the effective run's median front spacing (random runs)."""
    exp_v = experiment_speeds()
    exp_a = experiment_amplitudes()
    rows = []
    for r, rl in COUPLED_RUNS.items():
        if r not in runs or rl not in runs:
            continue
        me, ml = coupling_measures(runs[r]), coupling_measures(runs[rl])
        g2 = [runs.get(n + GRID2_SUFFIX) for n in (r, rl)]
        g2 = [coupling_measures(d) if d is not None else None for d in g2]
        p = sim_params(runs[r])
        periodic = p.perturbation == "sine"
        if periodic:
            th = {"speed": f"{me['theory_speed']:.4f}", "wavelength": f"{me['theory_wavelength']:.4f}",
                  "amplitude": f"{me['theory_amplitude'] * MM:.3f}"}
        else:
            w = rw.wave_at_wavelength(p.material, p.h0, me["wavelength"])
            th = {"speed": f"{w.speed:.3f}", "wavelength": "(input)", "amplitude": f"{w.amplitude * MM:.2f}"}
        e = exp_v.get(p.phi0)
        ea = exp_a.get(p.phi0)
        ex = {"speed": f"{e[0]:.2f} +- {e[1]:.3f}" if e and not periodic else "",
              "wavelength": "~0.2" if not periodic else "", "amplitude": f"~{ea * MM:g}" if ea and not periodic else ""}
        where = "last wave at t = 20 s" if periodic else f"median over the waves at x = {runs[r]['probe_x'][0]:.3g} m"
        spec = [
            ("wave speed [m/s]", _fmt_speed, "speed", ""),
            ("wavelength [m]" if periodic else "median front spacing [m]",
             (lambda m: f"{m['wavelength']:.4f}") if periodic else (lambda m: f"{m['wavelength']:.3f}"),
             "wavelength", ""),
            ("amplitude crest - trough [mm]", lambda m: f"{m['amplitude'] * MM:.3f}", "amplitude", where),
            ("phi at the crest", lambda m: f"{m['crest_phi']:.4f}", None, where),
            ("mean phi (h-weighted)", lambda m: f"{m['mean_phi']:.4f}", None,
             "over the last wave" if periodic else "at the probe"),
            ("max phi", lambda m: f"{m['max_phi']:.4f}", None, "1: a pure small-grain region (internal shock)"),
            ("surface-particle speed / wave speed", lambda m: f"{m['particles']['speed_ratio']:.3f}", None,
             "< 1: the waves overtake the particles; 1: carried with a front"),
            ("particle separation min-max / initial",
             lambda m: f"{m['particles']['s_min']:.2f}-{m['particles']['s_max']:.2f}", None,
             f"concertina, over {me['particles']['duration']:.3g} s"),
        ]
        def change(m0, m1):
            return f"{100.0 * (m1['speed'] / m0['speed'] - 1.0):+.2f}" if m0 and m1 else ""

        for q, fmt, key, note in spec:
            rows.append({"run": r, "quantity": q, "effective": fmt(me), "local": fmt(ml),
                         "effective (10 000 cells)": fmt(g2[0]) if g2[0] else "",
                         "local (10 000 cells)": fmt(g2[1]) if g2[1] else "",
                         "inviscid travelling wave (effective)": th.get(key, "") if key else "",
                         "experiment": ex.get(key, "") if key else "",
                         "note": "; ".join(n for n in (me["grid"] if q.startswith("wave speed") else "", note) if n)})
            if q.startswith("wave speed"):
                rows.append({"run": r, "quantity": "wave speed change, local / effective - 1 [%]", "effective": "",
                             "local": change(me, ml), "effective (10 000 cells)": "",
                             "local (10 000 cells)": change(*g2), "inviscid travelling wave (effective)": "",
                             "experiment": "", "note": "mean speeds at full precision"})
                if e and not periodic:
                    z = [f"{(m['speed'] - e[0]) / e[1]:+.2f}" if m else "" for m in (me, ml, *g2)]
                    rows.append({"run": r, "quantity": "(wave speed - measured) / uncertainty", "effective": z[0],
                                 "local": z[1], "effective (10 000 cells)": z[2], "local (10 000 cells)": z[3],
                                 "inviscid travelling wave (effective)": "", "experiment": "",
                                 "note": "mean speed against the measured mean and its quoted uncertainty"})
    return pd.DataFrame(rows)


# ---- the coupled-friction runs at the thesis grid (config/paper.yaml, 50 000 cells): a committed summary
COUPLING_SUMMARY = Path("reproduced/paper/ch05_coupling_comparison.csv")
COUPLING_REMAKE = ("snakemake " + " ".join(f"results/ch05/rollwaves1d/{r}.nc" for pair in COUPLED_RUNS.items()
                                           for r in pair)
                   + " --cores all --configfile config/paper.yaml && thesislib summarise ch05_coupling --config "
                     "config/config.yaml config/paper.yaml --out " + COUPLING_SUMMARY.as_posix())
#: the columns of :func:`coupling_comparison` that the summary keeps (the 10 000-cell ones are another grid)
COUPLING_KEPT = ("run", "quantity", "effective", "local", "inviscid travelling wave (effective)", "experiment",
                 "note")
#: the columns that table ch05/coupling_comparison adds from the summary
THESIS_GRID_COLUMNS = {"effective": "effective (50 000 cells)", "local": "local (50 000 cells)"}


def save_coupling_summary(config, configs, out):
    """Write :data:`COUPLING_SUMMARY` (``out``): the rows of :func:`coupling_comparison` (its columns
    :data:`COUPLING_KEPT`) of the pairs ``<run>``, ``<run>_local`` whose results under results/ were
    made with ``config`` (the thesis resolution, config/paper.yaml), and for the other pairs the rows
    of the summary already committed (so that it grows pair by pair); the header records per run the
    git revision, grid and wall time that made it, the numerics hash, and under ``missing`` the pairs
    with no row yet.  ValueError (one line) for another resolution or a result on another grid;
    MissingResultError when no pair is complete; all or nothing."""
    from .. import reproduced
    from ..simulate import run_params

    if not is_thesis_resolution(config):
        raise ValueError("--config must be the thesis resolution (config/config.yaml config/paper.yaml) for "
                         f"{COUPLING_SUMMARY}; this one is {str((config or {}).get('resolution', 'default'))!r}")
    runs, infos, made_by = {}, {}, {}
    for r, rl in COUPLED_RUNS.items():
        paths = {n: results.result_path(CHAPTER, MODEL, n) for n in (r, rl)}
        if not all(p.exists() for p in paths.values()):
            continue
        for n, p in paths.items():
            info = results.read_info(p)
            reproduced.check_grid(n, info, run_params(config, MODEL, n))
            runs[n], infos[n], made_by[n] = load_sim(n), info, results.read_revision(p)
    if not runs:
        raise results.MissingResultError(f"no complete pair of coupled runs under results/{CHAPTER}/{MODEL}/: "
                                         f"make them first ({COUPLING_REMAKE.split(' && ')[0]})")
    df = coupling_comparison(runs)[list(COUPLING_KEPT)]
    meta = reproduced.summary_record(CHAPTER, config, configs, infos, made_by, out=out)
    meta["remake"] = COUPLING_REMAKE
    meta["model"] = MODEL
    old = reproduced.read_summary(out, dtype=str) if Path(out).exists() else None  # cells kept as written
    df, meta = reproduced.merge_runs(df, meta, old, list(COUPLED_RUNS), members=lambda r: (r, COUPLED_RUNS[r]))
    reproduced.write_summary(out, df, meta)
    return Path(out)


def coupling_summary_inputs(config) -> list[str]:
    """The results :func:`save_coupling_summary` reads: the eight runs of the pairs (Snakemake targets)."""
    return results.targets(CHAPTER, MODEL, [r for pair in COUPLED_RUNS.items() for r in pair])


def is_thesis_resolution(config) -> bool:
    """The config is the thesis resolution (:func:`thesislib.reproduced.is_paper`)."""
    from .. import reproduced

    return reproduced.is_paper(config)


def load_coupling_summary():
    """``(table, header)`` of the committed :data:`COUPLING_SUMMARY`, its cells as written (strings), or
    None where it has not been made."""
    from .. import reproduced

    path = reproduced.repo_root() / COUPLING_SUMMARY
    return reproduced.read_summary(path, dtype=str) if path.exists() else None


def with_thesis_grid(df: pd.DataFrame, summary) -> pd.DataFrame:
    """Table ch05/coupling_comparison ``df`` with the 50 000-cell values of each row beside its own:
    columns :data:`THESIS_GRID_COLUMNS` from ``summary`` (the ``(table, header)`` of
    :data:`COUPLING_SUMMARY`, or None: empty columns), matched on (run, quantity)."""
    out = df.copy()
    for src, col in THESIS_GRID_COLUMNS.items():
        if summary is None or not len(out):
            out[col] = ""
            continue
        ref = summary[0].astype(str).drop_duplicates(["run", "quantity"]).set_index(["run", "quantity"])[src]
        keys = pd.MultiIndex.from_frame(out[["run", "quantity"]].astype(str))
        out[col] = ref.reindex(keys).fillna("").to_numpy()
    # after the other grids' columns (effective, local and their 10 000-cell twins)
    cols = [c for c in out.columns if c not in THESIS_GRID_COLUMNS.values()]
    at = max(i for i, c in enumerate(cols) if c.startswith(("effective", "local"))) + 1
    return out[cols[:at] + list(THESIS_GRID_COLUMNS.values()) + cols[at:]]
