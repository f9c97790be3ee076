r"""Chapter 4 beyond the thesis: measurements on the 2-D developed-cone runs (:mod:`thesislib.models.cone2d`).

Runs ``results/ch04/cone2d/<run>`` (config ``ch04: simulations_cone2d: runs:``).  Measured per run:

* break-up: the first time a cell beyond the gate layer is at rest (the experiment's t*, the first
  material stops) and r_crit_2d, the mean front radius then (the experiment's <r>(t*), ch. 4 eq. 2.1);
  also the mean front when the minimum Froude number first reaches beta* (the thesis's axisymmetric
  criterion applied to the 2-D run);
* fingers: at radius r on a frame, the azimuthal runs (periodic) of flowing cells (thicker than
  h_front and moving); their number n(r), mean width (r dtheta times the cells) and the spacing
  2 pi r cos(zeta) / n; the wet width (runs of cells thicker than h_front, levees included);
* fingers reaching the bottom: n at ``R_COUNT_FROM_RIM`` inside the rim on the last frame;
* the adjustment region: from r_crit_2d to the radius beyond which n(r) on the last frame stays
  within one of its value at the bottom.
Compared with the axisymmetric r_crit (:mod:`thesislib.analysis.ch04` sweep, interpolated in Q), the
finger number (4.4)-(4.6) (:func:`thesislib.fingering.finger_number`) with either r_crit, the
measured r_crit (data/ch4_critical_radius.csv) and the measured mean finger width 18 mm
(data/ch4_finger_width.csv).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from .. import data, paths, reproduced, results
from .. import fingering as fg
from ..models import cone2d
from ..simulate import run_params
from . import CM3, MM
from . import ch04 as an4

CHAPTER, MODEL = "ch04", "cone2d"
MOVIE_RUN = "q37"
R_COUNT_FROM_RIM = 0.02  # fingers that reach the bottom are counted 20 mm inside the rim [m]


def runs(config) -> list[str]:
    """The cone2d runs of the config (``ch04: simulations_cone2d: runs:``), by increasing flux."""
    config = an4.config_or_active(config)
    names = list(((config.get(CHAPTER) or {}).get(cone2d.SECTION) or {}).get("runs") or {})
    return sorted(names, key=lambda r: cone2d.Cone2DParams.from_dict(run_params(config, MODEL, r)).Q)


def inputs(config) -> list[str]:
    return results.targets(CHAPTER, MODEL, runs(config))


def inputs_movie(config) -> list[str]:
    return results.targets(CHAPTER, MODEL, [MOVIE_RUN]) if MOVIE_RUN in runs(config) else []


def get_run(config, run: str, compute_missing: bool = False) -> dict:
    """``results/ch04/cone2d/<run>``; missing: MissingResultError, or computed now (notebook only)."""
    try:
        return results.load_run(CHAPTER, MODEL, run)
    except results.MissingResultError:
        if not compute_missing:
            raise
    p = cone2d.Cone2DParams.from_dict(run_params(an4.config_or_active(config), MODEL, run))
    return cone2d.run(p, out=None, progress=False)


def params_of(d: dict) -> cone2d.Cone2DParams:
    return cone2d.Cone2DParams.from_dict(d["info"]["params"])


# ------------------------------------------------------------------ fingers
def azimuthal_runs(mask: np.ndarray) -> np.ndarray:
    """Lengths (cells) of the runs of True in a periodic 1-D mask (all True: one run of its length)."""
    mask = np.asarray(mask, dtype=bool)
    if mask.all():
        return np.array([mask.size])
    if not mask.any():
        return np.array([], dtype=int)
    k = int(np.argmin(mask))  # start the scan on a False cell: no run wraps round
    m = np.roll(mask, -k).astype(np.int8)
    d = np.diff(np.concatenate([[0], m, [0]]))
    return np.flatnonzero(d == -1) - np.flatnonzero(d == 1)


def fingers_at(h_row, hu_row, hv_row, r: float, dtheta: float, h_front: float) -> dict:
    """Fingers on the circle r of one frame (module doc): number, mean flowing width, spacing, wet width [m]."""
    h_row = np.asarray(h_row, dtype=float)
    moving = (h_row > h_front) & ((np.asarray(hu_row) != 0) | (np.asarray(hv_row) != 0))
    flow = azimuthal_runs(moving)
    wet = azimuthal_runs(h_row > h_front)
    per = h_row.size * dtheta * r
    n = int(flow.size)
    return {"n": n, "width": float(flow.mean() * dtheta * r) if n else math.nan,
            "spacing": per / n if n else math.nan,
            "wet_width": float(wet.mean() * dtheta * r) if wet.size else math.nan,
            "wet_fraction": float((h_row > h_front).mean())}


def finger_profile(d: dict, frame: int = -1) -> pd.DataFrame:
    """n(r), widths and spacing on every radius of a frame (-1: the final state)."""
    p = params_of(d)
    dth = float(d["info"]["dtheta"])
    if frame == -1:
        H, HU, HV = d["final_h"], d["final_hu"], d["final_hv"]
    else:
        H, HU, HV = d["h"][frame], d["hu"][frame], d["hv"][frame]
    rows = [{"r": float(r), **fingers_at(H[i], HU[i], HV[i], float(r), dth, p.h_front)} for i, r in enumerate(d["r"])]
    return pd.DataFrame(rows)


def break_up(d: dict) -> dict:
    """t* and r_crit_2d (first material at rest), the front spread then, and the Fr_min = beta* crossing."""
    t = np.asarray(d["diag_t"], float)
    nst = np.asarray(d["diag_n_static"], float)
    out = {"t_stop": math.nan, "r_crit_2d": math.nan, "r_front_min_stop": math.nan, "r_front_max_stop": math.nan}
    k = np.flatnonzero(nst > 0)
    if k.size:
        k = int(k[0])
        out.update(t_stop=float(t[k]), r_crit_2d=float(d["diag_r_front_mean"][k]),
                   r_front_min_stop=float(d["diag_r_front_min"][k]), r_front_max_stop=float(d["diag_r_front_max"][k]))
    tc, rc, _ = fg.crossing(t, d["diag_r_front_mean"], d["diag_Fr_min"], float(d["info"]["beta_star"]))
    out.update(t_Fr_beta=tc, r_front_Fr_beta=rc)
    return out


def adjustment(prof: pd.DataFrame, r_from: float, r_bottom: float) -> dict:
    """Finger number at the bottom and the radius beyond which n(r) stays within 1 of it (the end of
    the adjustment region that starts at ``r_from``)."""
    sel = prof[(prof["r"] >= r_from) & (prof["r"] <= r_bottom)]
    if sel.empty:
        return {"n_bottom": math.nan, "r_settled": math.nan}
    nb = int(prof.iloc[(prof["r"] - r_bottom).abs().argmin()]["n"])
    off = np.flatnonzero(np.abs(sel["n"].to_numpy() - nb) > 1)
    r = sel["r"].to_numpy()
    if off.size == 0:
        r_set = float(r[0])
    else:
        r_set = float(r[off[-1] + 1]) if off[-1] + 1 < r.size else math.nan
    return {"n_bottom": nb, "r_settled": r_set}


def measure(d: dict) -> dict:
    """All the measurements of one run (SI)."""
    p = params_of(d)
    b = break_up(d)
    prof = finger_profile(d)
    r_bottom = p.r_outer - R_COUNT_FROM_RIM
    bottom = prof.iloc[(prof["r"] - r_bottom).abs().argmin()]
    adj = adjustment(prof, b["r_crit_2d"] if math.isfinite(b["r_crit_2d"]) else p.R_gate, r_bottom)
    front_reached = float(d["diag_r_front_max"][-1]) >= p.r_outer - 1e-9
    inside = prof[(prof["r"] > p.R_gate + p.diag_skip) & (prof["r"] < r_bottom)]
    passage = passage_to_bottom(inside)
    k_max = int(inside["n"].to_numpy().argmax()) if len(inside) else -1
    return {"Q": p.Q, "nr": p.nr, "ntheta": p.ntheta, "dr": p.dr, "perturbation": p.perturbation,
            "modes": p.perturbation_modes, "seed": p.seed, "t_end": float(d["info"]["t_final"]), **b,
            "n_bottom": int(bottom["n"]), "width_bottom": float(bottom["width"]),
            "spacing_bottom": float(bottom["spacing"]), "wet_width_bottom": float(bottom["wet_width"]),
            "r_settled": adj["r_settled"], "front_reached_rim": front_reached,
            "n_max": int(inside["n"].max()) if len(inside) else 0,
            "r_n_max": float(inside["r"].iloc[k_max]) if len(inside) else math.nan,
            "width_n_max": float(inside["width"].iloc[k_max]) if len(inside) else math.nan,
            **passage, "front_spread_end": float(d["diag_r_front_max"][-1] - d["diag_r_front_min"][-1]),
            "r_front_mean_end": float(d["diag_r_front_mean"][-1])}


def passage_to_bottom(prof: pd.DataFrame) -> dict:
    """The narrowest flowing passage from the gate to the bottom on a frame's profile (:func:`finger_profile`
    rows between the gate layer and the counting radius): where something flows on every circle, the
    smallest total flowing width n * width and its radius; nan where some circle has nothing flowing."""
    if not len(prof) or (prof["n"] == 0).any():
        return {"passage_width": math.nan, "r_passage": math.nan}
    total = (prof["n"] * prof["width"]).to_numpy()
    k = int(np.argmin(total))
    return {"passage_width": float(total[k]), "r_passage": float(prof["r"].iloc[k])}


def axisymmetric_rcrit(config, Q) -> float:
    """r_crit of the axisymmetric sweep interpolated at Q (nan without the sweep results)."""
    try:
        sw = an4.sweep(config)
    except results.MissingResultError:
        return math.nan
    sw = sw[~sw["gate_crossing"]].sort_values("Q")
    if len(sw) < 2:
        return math.nan
    return float(np.interp(Q, sw["Q"], sw["r_crit"], left=math.nan, right=math.nan))


def axisymmetric_same_grid(p: cone2d.Cone2DParams, t_end: float | None = None) -> dict:
    """The axisymmetric model (:mod:`thesislib.models.cone`) on the radial grid of a 2-D run: the same
    material, flux, gate radius and gate state (Fr_gate = :meth:`~thesislib.models.cone2d.Cone2DParams.gate_froude`),
    domain, nr, scheme parameters and diagnostics, run to its Fr_min = beta* crossing (or ``t_end``, by
    default the 2-D run's): ``t_Fr_beta_axi_grid``, ``r_Fr_beta_axi_grid`` (front then), the 2-D run's
    "mean front at Fr_min = beta*" without the azimuth.  With azimuthally uniform data the 2-D model is
    this model bit for bit (tests/models/test_cone2d.py), so a 2-D crossing that this run shares is set
    by the radial grid and the gate, not by the azimuthal dynamics."""
    from dataclasses import fields

    from ..models import cone

    kw = {f.name: getattr(p, f.name) for f in fields(cone.ConeParams)}
    kw.update(Fr_gate=p.gate_froude(), stop_after_crit=0.0, output_times=(), output_dtype="float64",
              t_end=p.t_end if t_end is None else t_end, name="")
    c = fg.critical_radius(cone.run(cone.ConeParams(**kw), progress=False))
    return {"t_Fr_beta_axi_grid": c.t_crit, "r_Fr_beta_axi_grid": c.r_crit}


def comparison(config, compute_missing: bool = False, with_axisymmetric: bool = True) -> pd.DataFrame:
    """One row per cone2d run: the measurements, the axisymmetric r_crit and the finger numbers of
    (4.4)-(4.6) with the axisymmetric and the 2-D r_crit (SI)."""
    rows = []
    for run in runs(config):
        d = get_run(config, run, compute_missing)
        Q = params_of(d).Q
        rows.append(row(run, d, axisymmetric_rcrit(config, Q) if with_axisymmetric else math.nan))
    return pd.DataFrame(rows)


def row(run: str, d: dict, r_crit_axi: float) -> dict:
    """One row of :func:`comparison`: :func:`measure` of ``d``, the axisymmetric r_crit given, the
    axisymmetric model on the run's own radial grid (:func:`axisymmetric_same_grid`), and the finger
    numbers (4.4)-(4.6) with the axisymmetric and with the 2-D r_crit (nan where undefined)."""
    m = {"run": run, **measure(d), "r_crit_axi": r_crit_axi}
    m.update(axisymmetric_same_grid(params_of(d), m["t_end"]))  # (to the time the 2-D run reached)
    mat = params_of(d).material
    for key, rc in (("n_theory_axi", r_crit_axi), ("n_theory_2d", m["r_crit_2d"])):
        try:
            m[key] = fg.finger_number(m["Q"], rc, mat).n if math.isfinite(rc) else math.nan
        except ValueError:
            m[key] = math.nan
    return m


def _col(df: pd.DataFrame, name: str) -> pd.Series:
    """A column of ``df``, or nan (rows of a summary written before the column existed)."""
    return df[name] if name in df else pd.Series(math.nan, index=df.index)


def table_rows(df: pd.DataFrame) -> pd.DataFrame:
    """Rows of ``ch04/cone2d_fingers`` (display units); column ``source`` where ``df`` has it
    (:func:`with_paper_rows`)."""
    w = float(data.load("ch4_finger_width").table.iloc[0]["mean_finger_width"])
    out = pd.DataFrame({
        "Q [cm3/s]": df["Q"] * CM3, "grid nr x ntheta": [f"{a} x {b}" for a, b in zip(df["nr"], df["ntheta"])],
        "perturbation": df["perturbation"], "modes": df["modes"], "t_end [s]": df["t_end"],
        "t* first stop [s]": df["t_stop"], "r_crit 2-D (mean front at t*) [mm]": df["r_crit_2d"] * MM,
        "front min-max at t* [mm]": [f"{a * MM:.0f}-{b * MM:.0f}" for a, b in
                                     zip(df["r_front_min_stop"], df["r_front_max_stop"])],
        "mean front at Fr_min = beta* [mm]": df["r_front_Fr_beta"] * MM,
        "r_crit axisymmetric [mm]": df["r_crit_axi"] * MM,
        "axisymmetric on this radial grid: front at Fr_min = beta* [mm]": _col(df, "r_Fr_beta_axi_grid") * MM,
        "axisymmetric on this radial grid: its time [s]": _col(df, "t_Fr_beta_axi_grid"),
        "fingers at the bottom (2-D)": df["n_bottom"], "n (4.4)-(4.6), axisymmetric r_crit": df["n_theory_axi"],
        "n (4.4)-(4.6), 2-D r_crit": df["n_theory_2d"],
        "finger width at the bottom [mm]": df["width_bottom"] * MM,
        "wet width at the bottom [mm]": df["wet_width_bottom"] * MM,
        "spacing at the bottom [mm]": df["spacing_bottom"] * MM,
        "measured mean finger width [mm]": w * MM,
        "n settled beyond r [mm]": df["r_settled"] * MM, "front reached the rim": df["front_reached_rim"],
    })
    if "source" in df:
        out["source"] = df["source"].to_numpy()
    return out


# ------------------------------------------------------------------ the runs of config/paper.yaml
#: the committed summary of the cone2d runs of config/paper.yaml (508 x 768 cells, 96 gate modes): their
#: rows of :func:`comparison` (SI), read by table and figure ch04/cone2d_fingers where those results are
#: absent (relative to the repository root)
PAPER_SUMMARY = Path("reproduced") / "paper" / "ch04_cone2d_comparison.csv"
PAPER_SOURCE = "results/"  # the ``source`` of a row measured on a result present here


def paper_remake(config) -> str:
    """The commands that make the paper config's cone2d runs and then :data:`PAPER_SUMMARY`."""
    return ("snakemake " + " ".join(paper_inputs(config)) + " --cores all --configfile config/paper.yaml && "
            "thesislib summarise ch04_cone2d --config config/config.yaml config/paper.yaml --out "
            + PAPER_SUMMARY.as_posix())


def paper_inputs(config) -> list[str]:
    """The results :func:`save_paper_summary` reads: the config's cone2d runs and the axisymmetric sweep."""
    return inputs(config) + an4.inputs_sweep(config)


def save_paper_summary(config, configs, out) -> Path:
    """Write :data:`PAPER_SUMMARY` (``out``): the rows of :func:`comparison` of the cone2d runs of
    ``config`` (the thesis resolution: config/config.yaml config/paper.yaml) whose results are under
    results/, and for the other runs the rows of the summary already committed (it grows run by run);
    the header records per run the git revision, grid (nr x ntheta) and wall time that made it, the
    numerics hash, and under ``missing`` the runs with no row yet.  The axisymmetric r_crit of every row
    needs the chapter-4 sweep of the same config.  ValueError (one line) for another resolution or a
    result on another grid; MissingResultError when no run or no sweep is there; all or nothing."""
    from ..simulate import run_params

    if not reproduced.is_paper(config):
        raise ValueError(f"--config must be the thesis resolution (config/config.yaml config/paper.yaml) for "
                         f"{PAPER_SUMMARY}; this one is {str((config or {}).get('resolution', 'default'))!r}")
    names = [r for r in runs(config) if results.result_path(CHAPTER, MODEL, r).exists()]
    if not names:
        raise results.MissingResultError(f"no cone2d run of the config under results/{CHAPTER}/{MODEL}/: make them "
                                         f"first (snakemake {' '.join(inputs(config))} --cores all --configfile "
                                         f"config/paper.yaml)")
    try:
        an4.sweep(config)
    except results.MissingResultError as e:
        raise results.MissingResultError(f"the axisymmetric sweep is needed for r_crit: {e}") from None
    infos, made_by, rows = {}, {}, []
    for r in names:
        path = results.result_path(CHAPTER, MODEL, r)
        info = results.read_info(path)
        reproduced.check_grid(r, info, run_params(config, MODEL, r))
        infos[r], made_by[r] = info, results.read_revision(path)
        d = get_run(config, r)
        rows.append(row(r, d, axisymmetric_rcrit(config, params_of(d).Q)))
    meta = reproduced.summary_record(CHAPTER, config, configs, infos, made_by, out=out)
    meta["remake"] = paper_remake(config)
    meta["model"] = MODEL  # (its runs share names with the axisymmetric model's: thesislib.reproduced.paper_runs)
    old = reproduced.read_summary(out) if Path(out).exists() else None
    df, meta = reproduced.merge_runs(pd.DataFrame(rows), meta, old, runs(config))
    reproduced.write_summary(out, df, meta)
    return Path(out)


def load_paper_summary():
    """``(rows, header)`` of the committed :data:`PAPER_SUMMARY` (SI, as :func:`comparison`), or None."""
    path = paths.repo_root() / PAPER_SUMMARY
    return reproduced.read_summary(path) if path.exists() else None


def paper_summary_inputs(config) -> list[str]:
    """The committed :data:`PAPER_SUMMARY`, an input of what reads it at any resolution but the thesis's
    own (where the runs themselves are the inputs); never a reason to make it."""
    return [] if reproduced.is_paper(config) else paths.existing_inputs(PAPER_SUMMARY)


def paper_rows(df: pd.DataFrame, summary) -> pd.DataFrame:
    """The rows of ``summary`` (``(rows, header)`` of :data:`PAPER_SUMMARY`, or None) whose run and grid
    are not among the rows ``df`` of :func:`comparison`, with their ``source``: the summary, the
    revision that made it, and "stale" where the numerics changed since."""
    if summary is None or not len(summary[0]):
        return pd.DataFrame(columns=[*df.columns, "source"])
    ref, meta = summary
    have = set(zip(df["run"], df["nr"], df["ntheta"])) if len(df) else set()
    keep = [k not in have for k in zip(ref["run"], ref["nr"], ref["ntheta"])]
    src = (f"{PAPER_SUMMARY.as_posix()} (made by {str(meta.get('git_revision', ''))[:7]})"
           + (" (stale: the numerics changed since)" if reproduced.is_stale(meta) else ""))
    return ref[keep].assign(source=src).reset_index(drop=True)


def with_paper_rows(df: pd.DataFrame, config, summary) -> pd.DataFrame:
    """Table ch04/cone2d_fingers's rows: ``df`` (:func:`comparison` of the config's runs, source
    ``results/``), then at any resolution but the thesis's own the rows of :func:`paper_rows`."""
    live = df.assign(source=PAPER_SOURCE)
    if reproduced.is_paper(config):
        return live
    more = paper_rows(df, summary)
    return pd.concat([live, more], ignore_index=True) if len(more) else live


# ------------------------------------------------------------------ the resolution and perturbation study
STUDY_SUMMARY = Path("reproduced") / "cone2d_study" / "ch04_cone2d_study.csv"  # relative to the repository root
STUDY_COLUMNS = ("run", "base", "variant", "Q", "nr", "ntheta", "dr", "perturbation", "modes", "seed", "t_end",
                 "t_stop", "r_crit_2d", "r_front_Fr_beta", "n_bottom", "width_bottom", "spacing_bottom", "n_max",
                 "r_n_max", "width_n_max",
                 "passage_width", "r_passage", "front_spread_end", "r_front_mean_end", "front_reached_rim", "wall_s")


def _study_config(config) -> dict:
    """The given config, or the active workflow config when it lists no ``ch04: cone2d_study: study:``."""
    from ..config import cone2d_study_jobs

    config = an4.config_or_active(config)
    return config if cone2d_study_jobs(config) else paths.load_config()


def study_names(config=None) -> dict:
    """Run name -> (base, variant) of the study runs ``cs_<base>_<variant>`` of the config, and each
    base run itself as variant ``reference`` (the run of ``simulations_cone2d: runs:``)."""
    from ..config import cone2d_study_jobs

    jobs = cone2d_study_jobs(_study_config(config))
    out = {b: (b, "reference") for b, _, _ in jobs.values()}
    out.update({name: (b, v) for name, (b, v, _) in jobs.items()})
    return out


def study_inputs(config) -> list[str]:
    """Snakemake targets of the study runs and their base runs (table ``ch04/cone2d_study``)."""
    return results.targets(CHAPTER, MODEL, list(study_names(config)))


def _wall(d: dict) -> float:
    info = d["info"]
    return float(info.get("wall_s_total", info.get("wall_s_this_session", math.nan)))


def study_rows(config=None) -> pd.DataFrame:
    """One row per study run of the config whose result exists (:func:`measure`, column ``source``
    ``results/``), then the rows of the committed summary :data:`STUDY_SUMMARY` of runs without a
    result here (source: the summary; ``stale`` where the numerics changed since it was made)."""
    rows = []
    for name, (base, variant) in study_names(config).items():
        try:
            d = results.load_run(CHAPTER, MODEL, name)
        except results.MissingResultError:
            continue
        m = measure(d)
        rows.append({"run": name, "base": base, "variant": variant,
                     **{k: m[k] for k in STUDY_COLUMNS if k in m}, "wall_s": _wall(d), "source": "results/"})
    df = pd.DataFrame(rows, columns=[*STUDY_COLUMNS, "source"]) if rows else pd.DataFrame()
    path = paths.repo_root() / STUDY_SUMMARY
    if path.exists():
        ref, meta = reproduced.read_summary(path)
        have = set(df["run"]) if len(df) else set()
        src = str(STUDY_SUMMARY) + (" (stale: the numerics changed since)" if reproduced.is_stale(meta) else "")
        ref = ref[~ref["run"].isin(have)].assign(source=src)
        df = pd.concat([df, ref], ignore_index=True) if len(df) else ref.reset_index(drop=True)
    if len(df):
        df = df.sort_values(["base", "variant", "nr", "perturbation", "seed"]).reset_index(drop=True)
    return df


STUDY_FLUX_VARIANT = "a30"  # the study variant run across the flux range (config/cone2d_study.yaml)


def study_flux_rows(config=None) -> pd.DataFrame:
    """The rows of :func:`study_rows` of the variant :data:`STUDY_FLUX_VARIANT`, by flux (empty if none)."""
    df = study_rows(config)
    if not len(df):
        return df
    return df[df["variant"] == STUDY_FLUX_VARIANT].sort_values("Q").reset_index(drop=True)


# the study's grid refinements at Q = 37 cm3/s: label -> variants on dr = 4, 2 and 1 mm (config/cone2d_study.yaml)
STUDY_GRID_SETS = {"2 % gate": ("coarse", "reference", "fine"), "30 % gate": ("a30coarse", "a30", "a30fine")}


def study_findings(df: pd.DataFrame) -> pd.DataFrame:
    """What the study shows, as numbers (display units: mm, cm3/s): the break-up radius and the fingers
    at the bottom under grid refinement (:data:`STUDY_GRID_SETS`), their ranges over the 30 s runs at
    Q = 37 cm3/s by gate amplitude, and the fit r_crit = a Q + b of the reference runs (2 %) and of the
    :data:`STUDY_FLUX_VARIANT` runs across Q.  Rows only for runs present; columns quantity, value, runs."""
    rows = []
    if not len(df):
        return pd.DataFrame(columns=["quantity", "value", "runs"])
    q37 = df[np.isclose(df["Q"] * CM3, 37.0)]
    for label, variants in STUDY_GRID_SETS.items():
        for v, grid in zip(variants, ("dr = 4 mm", "dr = 2 mm", "dr = 1 mm")):
            r = q37[(q37["variant"] == v) & (q37["t_end"] == 30.0)]
            if len(r):
                r = r.iloc[0]
                rows += [{"quantity": f"r_crit 2-D, Q = 37, {label}, {grid} [mm]", "value": r["r_crit_2d"] * MM,
                          "runs": r["run"]},
                         {"quantity": f"fingers at the bottom, Q = 37, {label}, {grid}", "value": r["n_bottom"],
                          "runs": r["run"]}]
    short = q37[q37["t_end"] == 30.0]
    for label, sel in (("amplitude <= 2 %", short["perturbation"] <= 0.02 + 1e-12),
                       ("amplitude <= 10 %", short["perturbation"] <= 0.10 + 1e-12),
                       ("amplitude 30 %", np.isclose(short["perturbation"], 0.30))):
        g = short[sel]
        if len(g):
            runs = ", ".join(g["run"])
            rows += [{"quantity": f"r_crit 2-D min, Q = 37, 30 s, {label} [mm]", "value": g["r_crit_2d"].min() * MM,
                      "runs": runs},
                     {"quantity": f"r_crit 2-D max, Q = 37, 30 s, {label} [mm]", "value": g["r_crit_2d"].max() * MM,
                      "runs": runs},
                     {"quantity": f"fingers at the bottom min, Q = 37, 30 s, {label}", "value": g["n_bottom"].min(),
                      "runs": runs},
                     {"quantity": f"fingers at the bottom max, Q = 37, 30 s, {label}", "value": g["n_bottom"].max(),
                      "runs": runs},
                     {"quantity": f"flowing width at the bottom min, Q = 37, 30 s, {label} [mm]",
                      "value": g["width_bottom"].min() * MM, "runs": runs},
                     {"quantity": f"flowing width at the bottom max, Q = 37, 30 s, {label} [mm]",
                      "value": g["width_bottom"].max() * MM, "runs": runs}]
    flux = df[df["variant"] == STUDY_FLUX_VARIANT]
    flux_label = (f"{flux['perturbation'].iloc[0] * 100:g} % gate ({STUDY_FLUX_VARIANT} runs)" if len(flux)
                  else STUDY_FLUX_VARIANT)
    for label, g in (("2 % gate (reference runs)", df[df["variant"] == "reference"]), (flux_label, flux)):
        if len(g) >= 2:
            try:
                a, b = fg.linear_fit(g["Q"] * CM3, g["r_crit_2d"] * MM)
            except ValueError:  # fewer than two finite points
                a, b = math.nan, math.nan
            runs = ", ".join(g.sort_values("Q")["run"])
            rows += [{"quantity": f"r_crit 2-D(Q) slope, {label} [mm per cm3/s]", "value": a, "runs": runs},
                     {"quantity": f"r_crit 2-D(Q) intercept, {label} [mm]", "value": b, "runs": runs}]
            for _, r in g.sort_values("Q").iterrows():
                rows.append({"quantity": f"fingers at the bottom, {label}, Q = {r['Q'] * CM3:g}",
                             "value": r["n_bottom"], "runs": r["run"]})
    return pd.DataFrame(rows, columns=["quantity", "value", "runs"])


def study_summary_inputs() -> list[str]:
    """The committed study summary if it exists (an input of what reads it; never a reason to make the study)."""
    return paths.existing_inputs(STUDY_SUMMARY)


def study_record(config, configs, names) -> dict:
    """Header of the committed study summary: what made it (git revision, numerics hash, configs,
    grids and wall time of every run)."""
    from .. import simulate  # noqa: F401  (the runs' params are in their results)

    infos = {n: results.load_run(CHAPTER, MODEL, n)["info"] for n in names}
    return {"study": "ch04: cone2d_study: (thesislib.analysis.ch04_cone2d.study_rows)",
            "git_revision": results.git_revision(ignore=[STUDY_SUMMARY]), "numerics_hash": reproduced.numerics_hash(),
            "configs": [reproduced._relative(c) for c in configs],
            "grids": {n: f"{i['params']['nr']} x {i['params']['ntheta']}" for n, i in infos.items()},
            "wall_s": {n: _wall({"info": i}) for n, i in infos.items()},
            "remake": "snakemake reproduced/cone2d_study/ch04_cone2d_study.csv --cores all --configfile "
                      "config/cone2d_study.yaml"}


def save_study_summary(config, configs, out) -> Path:
    """Write :data:`STUDY_SUMMARY` (``out``) from the study results present (all or nothing)."""
    df = study_rows(config)
    df = df[df["source"] == "results/"].drop(columns="source") if len(df) else df
    if not len(df):
        raise results.MissingResultError("no cone2d study result under results/ch04/cone2d/: run "
                                         "`snakemake --cores all --configfile config/cone2d_study.yaml` first")
    reproduced.write_summary(out, df, study_record(config, configs, list(df["run"])))
    return Path(out)


def study_table_rows(df: pd.DataFrame) -> pd.DataFrame:
    """Rows of ``ch04/cone2d_study`` (display units)."""
    if not len(df):
        return pd.DataFrame()
    return pd.DataFrame({
        "run": df["run"], "variant": df["variant"], "Q [cm3/s]": df["Q"] * CM3,
        "grid nr x ntheta": [f"{int(a)} x {int(b)}" for a, b in zip(df["nr"], df["ntheta"])],
        "dr [mm]": df["dr"] * MM, "perturbation": df["perturbation"], "modes": df["modes"], "seed": df["seed"],
        "t_end [s]": df["t_end"], "t* first stop [s]": df["t_stop"],
        "r_crit 2-D (mean front at t*) [mm]": df["r_crit_2d"] * MM,
        "mean front at Fr_min = beta* [mm]": df["r_front_Fr_beta"] * MM,
        "fingers at the bottom": df["n_bottom"], "their mean flowing width [mm]": df["width_bottom"] * MM,
        "most flowing streams on one circle": df["n_max"], "at r [mm]": df["r_n_max"] * MM,
        "their mean width [mm]": df["width_n_max"] * MM,
        "narrowest flowing passage to the bottom [mm]": df["passage_width"] * MM,
        "passage at r [mm]": df["r_passage"] * MM, "front spread max-min at t_end [mm]": df["front_spread_end"] * MM,
        "mean front at t_end [mm]": df["r_front_mean_end"] * MM, "front reached the rim": df["front_reached_rim"],
        "wall time [s]": df["wall_s"], "source": df["source"],
    })
