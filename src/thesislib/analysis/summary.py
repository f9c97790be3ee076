"""The master reproduction table: every number the thesis states, beside the reproduced value.

The thesis's numbers are catalogued once, in ``data/thesis_numbers.csv`` (one row per stated number,
with the sentence fragment it comes from; see ``data/README.md``).  :data:`SOURCES` maps each id of
that file, in one place, to where this repository computes the same quantity:

* :class:`Cell` -- one cell of a registered chapter table (``thesislib.tables``); the table itself is
  computed by the caller (``tables.table_reproduction``) with the chapter table's own function, so the
  master table and the chapter tables come from the same computation;
* :class:`Func` -- a library function (``thesislib.channel``, ``friction``, ``profiles``, ...) for
  numbers that no chapter table holds;
* :class:`NotReproduced` -- numbers that are inputs (set-up and model parameters used as given) or
  quoted measurements with nothing to compare against; the reason goes into the status column.

:func:`reproduction_rows` assembles the table from the catalogue and the chapter tables (default
grid, and the thesis-grid summaries ``reproduced/paper/<chapter>_comparison.csv`` when present).
Nothing here re-implements a formula.

The page of a fragment is read from the bare page-number lines of the thesis text
(:func:`page_markers`, :func:`page_of`); this module imports no ``tables`` or ``figures``.
"""

from __future__ import annotations

import io
import math
import os
import re
from bisect import bisect_right
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from .. import channel as ch
from .. import friction as fr
from .. import profiles
from ..data import data_dir
from ..materials import GLASS_FELIX2004, GLASS_MANGENEY2007, SAND_TAKAGI2011, rad
from ..paths import repo_root

NUMBERS_FILE = "thesis_numbers.csv"
WITHHELD = "[withheld]"
NOT_IN_TEXT = "not available in this text"
#: Columns of data/thesis_numbers.csv, in order.
NUMBER_COLUMNS = ("id", "chapter", "section", "where", "page", "kind", "quantity", "thesis_value", "uncertainty",
                  "unit", "fragment", "note")
KINDS = ("theory", "simulation", "measurement", "parameter")

SAND, GLASS = SAND_TAKAGI2011, GLASS_FELIX2004


# ------------------------------------------------------------------ the catalogue
def read_numbers(path: str | Path | None = None) -> pd.DataFrame:
    """``data/thesis_numbers.csv`` (leading ``#`` lines are its header), every column as text."""
    p = Path(path) if path is not None else data_dir() / NUMBERS_FILE
    body = "".join(line for line in p.read_text(encoding="utf-8").splitlines(keepends=True)
                   if not line.startswith("#"))
    return pd.read_csv(io.StringIO(body), dtype=str, keep_default_na=False)


_POW = re.compile(r"^(?:(?P<m>[0-9.]+)\s*×\s*)?10[−-](?P<e>\d+)$")


def parse_value(s: str) -> float:
    """A thesis value as written ('7.9', '10−4', '3.0 × 10−4', '50 000') as a float; NaN when empty."""
    s = str(s).strip()
    if not s:
        return math.nan
    m = _POW.match(s)
    if m:
        return float(m["m"] or 1.0) * 10.0 ** -int(m["e"])
    return float(s.replace(" ", ""))


def rounding_tolerance(s: str) -> float:
    """Half a unit of the last digit written ('7.9' -> 0.05, '5' -> 0.5, '3.0 × 10−4' -> 0.05e-4)."""
    s = str(s).strip()
    m = _POW.match(s)
    if m:
        mant = m["m"] or "1"
        return rounding_tolerance(mant) * 10.0 ** -int(m["e"])
    s = s.replace(" ", "")
    return 0.5 * 10.0 ** -(len(s.split(".")[1]) if "." in s else 0)


# ------------------------------------------------------------------ the thesis text and its pages
def thesis_text_path() -> Path | None:
    """The thesis text: ``$THESISLIB_THESIS``, else ``shared/thesis/rocha-thesis.txt`` in or beside the
    repository root, else ``thesis/rocha-thesis.txt``; None when absent."""
    env = os.environ.get("THESISLIB_THESIS")
    root = repo_root()
    for p in ([Path(env)] if env else []) + [root / "shared" / "thesis" / "rocha-thesis.txt",
                                             root / "thesis" / "rocha-thesis.txt",
                                             root.parent / "shared" / "thesis" / "rocha-thesis.txt"]:
        if p.is_file():
            return p
    return None


def normalise(s: str) -> str:
    return re.sub(r"\s+", " ", s).strip()


#: Running heads next to a page number in the text (chapters 3 and 5 reproduce papers).
RUNNING_HEADS = ("F. M. Rocha, C. G. Johnson", "S. Viroulet", "CHAPTER", "Self-channelisation and levee formation")


def page_markers(lines: list[str]) -> list[tuple[int, int]]:
    """(line index, printed page) of every bare page-number line: a line holding only an integer that
    is at least 10 or stands next to a running head (smaller bare integers are equation debris)."""
    def neighbour(i, step):
        j = i + step
        while 0 <= j < len(lines) and not lines[j].strip():
            j += step
        return lines[j].strip() if 0 <= j < len(lines) else ""

    out = []
    for i, line in enumerate(lines):
        s = line.strip()
        if re.fullmatch(r"\d{1,3}", s) and (int(s) >= 10 or any(
                neighbour(i, k).startswith(h) for k in (-1, 1) for h in RUNNING_HEADS)):
            out.append((i, int(s)))
    return out


#: First line (0-based) of each chapter in the text, found from its first words.
CHAPTER_STARTS = (("ch01", " 1 | Introduction"), ("ch02", "2 | Deriving the governing equations"),
                  ("ch03", " Dense granular flows can spontaneously self-channelise"),
                  ("ch04", " 4 | Granular fingering on a cone"),
                  ("ch05", " Small perturbations to a steady uniform granular chute flow"),
                  ("ch06", " 6 | Conclusion"))


@dataclass(frozen=True)
class ThesisText:
    lines: list[str]
    flat: str                      # the text with its whitespace normalised
    offsets: list[int]             # offset in ``flat`` of each non-empty line
    line_of_offset: list[int]      # the line index of each entry of ``offsets``
    markers: list[tuple[int, int]]
    chapters: list[tuple[int, str]]

    @classmethod
    def read(cls, path: str | Path) -> "ThesisText":
        lines = Path(path).read_text(encoding="utf-8").split("\n")
        parts, offsets, idx, pos = [], [], [], 0
        for i, line in enumerate(lines):
            s = normalise(line)
            if s:
                offsets.append(pos)
                idx.append(i)
                parts.append(s)
                pos += len(s) + 1
        starts = []
        for name, head in CHAPTER_STARTS:
            hit = next((i for i, line in enumerate(lines) if line.startswith(head)), None)
            if hit is not None:
                starts.append((hit, name))
        return cls(lines, " ".join(parts), offsets, idx, page_markers(lines), sorted(starts))

    def find(self, fragment: str) -> int | None:
        """The line index where ``fragment`` (whitespace-normalised) first begins; None if absent."""
        k = self.flat.find(normalise(fragment))
        if k < 0:
            return None
        return self.line_of_offset[bisect_right(self.offsets, k) - 1]

    def chapter_of(self, line: int) -> str:
        names = [n for i, n in self.chapters if i <= line]
        return names[-1] if names else ""

    def withheld_lines(self, chapter: str) -> list[int]:
        """Line index of every occurrence of ``[withheld]`` in ``chapter`` (once per occurrence)."""
        return [i for i, line in enumerate(self.lines) if self.chapter_of(i) == chapter
                for _ in range(line.count(WITHHELD))]

    def page_of(self, line: int) -> str:
        """The printed page of ``line``: 'P' when the page-number lines pin it down, 'P-Q' when it lies
        between the page lines P and Q + 1 of its chapter, '<=Q' or '>=P' with one side only, '' when
        the chapter prints no page number."""
        chap = self.chapter_of(line)
        same = [(i, p) for i, p in self.markers if self.chapter_of(i) == chap]
        before = [p for i, p in same if i <= line]
        after = [p for i, p in same if i > line]
        if before and after:
            lo, hi = before[-1], after[0] - 1
            return str(lo) if hi <= lo else f"{lo}-{hi}"
        if before:
            return f">={before[-1]}"
        if after:
            return f"<={after[0] - 1}"
        return ""


# ------------------------------------------------------------------ where each number is reproduced
@dataclass(frozen=True)
class Cell:
    """Column ``column`` of the row of table ``chapter/table`` whose columns equal ``match`` (a string
    value ending in '*' matches as a prefix), times ``scale`` (to the thesis's unit)."""
    chapter: str
    table: str
    match: tuple
    column: str
    scale: float = 1.0

    def row(self, df: pd.DataFrame) -> pd.Series:
        """The one row of ``df`` that matches (KeyError naming the table otherwise)."""
        keep = np.ones(len(df), dtype=bool)
        for col, want in self.match:
            vals = df[col]
            if isinstance(want, str) and want.endswith("*"):
                keep &= vals.astype(str).str.startswith(want[:-1]).to_numpy()
            elif isinstance(want, str):
                keep &= (vals.astype(str) == want).to_numpy()
            else:
                keep &= np.isclose(pd.to_numeric(vals, errors="coerce"), want, rtol=1e-12, atol=0.0)
        rows = df[keep]
        if len(rows) != 1:
            raise KeyError(f"{self.chapter}/{self.table}: {len(rows)} rows match {dict(self.match)}")
        return rows.iloc[0]

    def select(self, df: pd.DataFrame) -> float:
        return _number(self.row(df)[self.column]) * self.scale

    def describe(self) -> str:
        keys = ", ".join(f"{c} = {v}" for c, v in self.match)
        return f"tables/{self.chapter}/{self.table}.csv [{keys}] '{self.column}'"


@dataclass(frozen=True)
class Func:
    """A library computation ``func()`` in the thesis's unit; ``what`` says what it is."""
    func: Callable[[], float]
    what: str

    def describe(self) -> str:
        return self.what


@dataclass(frozen=True)
class NotReproduced:
    reason: str

    def describe(self) -> str:
        return ""


def _number(v) -> float:
    """A table cell as a float: numbers as they are, text such as '0.493 +- 0.032 (39 waves)' by its
    leading number; NaN otherwise."""
    if isinstance(v, (int, float, np.floating, np.integer)) and not isinstance(v, bool):
        return float(v)
    m = re.match(r"\s*([-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)", str(v))
    return float(m.group(1)) if m else math.nan


#: The chapter comparison table that ``reproduced/paper/<chapter>_comparison.csv`` mirrors.
COMPARISON_TABLES = {"ch03": "simulation_comparison", "ch04": "rcrit_fingers", "ch05": "pde_wave_comparison"}

# short names for the rows of the chapter tables
_S, _G, _M = (("material", SAND.name),), (("material", GLASS.name),), (("material", GLASS_MANGENEY2007.name),)


def _t31(mat_key, col, scale=1.0):
    return Cell("ch03", "table3_1_parameters", mat_key, col, scale)


def _steady(mat_key, col, scale=1.0):
    return Cell("ch03", "derived_steady", mat_key, col, scale)


def _thr(mat_key, col):
    return Cell("ch02", "derived_thresholds", mat_key, col)


def _sim(run, quantity_prefix, scale=1.0):
    return Cell("ch03", "simulation_comparison", (("run", run), ("quantity", quantity_prefix + "*")), "computed",
                scale)


def _kappa(mat_key, col):
    return Cell("ch03", "kappa_check", mat_key + (("kappa [-]", 1e-3),), col)


def _cone(quantity):
    return Cell("ch04", "cone_geometry", (("quantity", quantity),), "value")


def _pde(run, quantity):
    return Cell("ch05", "pde_wave_comparison", (("run", run), ("quantity", quantity)), "PDE")


def _t51(which, col, scale=1.0):
    return Cell("ch05", "table5_1_parameters", (("constituent", which),), col, scale)


def _inv(which: str):
    """The inviscid glass channel at 12 g/s with H = h*, (h* + h_start)/2 or h_start (section 3.2)."""
    hs, hst = fr.h_star(GLASS), fr.h_start(GLASS)
    H = {"h*": hs, "mid": 0.5 * (hs + hst), "h_start": hst}[which]
    return ch.inviscid_channel(GLASS, 0.012, H)


def stopping_thickness_at_round_off(material=GLASS_MANGENEY2007, froude: float = 1e-16) -> float:
    """The thickest layer [m] that the intermediate friction at Froude number ``froude`` (round-off,
    section 4.5) still brings to rest: mu_I(h, Fr) = tan(zeta)."""
    from scipy.optimize import brentq

    return brentq(lambda h: fr.mu_intermediate(h, froude, material) - material.tan_zeta, 1e-5, 0.02)


_INPUT = NotReproduced("input: a set-up or model parameter used as given (config/*.yaml, thesislib.materials)")
_FIGPAR = NotReproduced("input: the parameter of a figure, used as given")
_QUOTED = NotReproduced("quoted measurement: nothing in the model to compare against")
_LIT = NotReproduced("quoted from the literature (a parameter of another law or apparatus); not used here")

SOURCES: dict[str, object] = {
    # ---- chapter 3, introduction: red-sand experiments (a material the model is not calibrated for)
    **{k: NotReproduced("measurement of the red-sand experiments (figs. 1-4); the model's sand is Takagi et al.'s")
       for k in ("ch3.redsand_zeta", "ch3.redsand_W", "ch3.redsand_Wtotal", "ch3.redsand_QM", "ch3.redsand_Q17",
                 "ch3.redsand_W17", "ch3.redsand_Q7", "ch3.redsand_W7", "ch3.redsand_Q27", "ch3.redsand_W27")},
    "ch3.deboeuf_hour": _QUOTED,
    # ---- section 2.2
    "ch3.Gamma_FP2003": _t31(_S, "Gamma [-]"),
    "ch3.beta_FP2003": _t31(_S, "beta [-]"),
    "ch3.beta_glass_FP2003": NotReproduced("quoted from Forterre & Pouliquen (2003); table 1 uses beta = 0.143 "
                                           "for glass"),
    "ch3.kappa_PF2002": Cell("ch03", "kappa_check", _S + (("kappa [-]", 1e-3),), "kappa [-]"),
    "ch3.kappa_min_E2017": _LIT,
    "ch3.kappa": _t31(_S, "kappa [-]"),
    "ch3.Lambda_range": _t31(_S, "Lambda [-]"),
    "ch3.Lambda_russell": _QUOTED,
    "ch3.zeta3_offset": Func(lambda: rad(SAND.zeta3 - SAND.zeta1), "materials.SAND_TAKAGI2011: zeta3 - zeta1"),
    "ch3.fig6_h_sand": _FIGPAR,
    "ch3.fig6_h_glass": _FIGPAR,
    **{f"ch3.table1_sand_{k}": _t31(_S, c) for k, c in (
        ("zeta", "zeta [deg]"), ("zeta1", "zeta1 [deg]"), ("zeta2", "zeta2 [deg]"), ("zeta3", "zeta3 [deg]"),
        ("beta", "beta [-]"), ("L", "L [mm]"), ("d", "d [mm]"), ("Gamma", "Gamma [-]"), ("Lambda", "Lambda [-]"),
        ("rho", "rho [kg/m3]"))},
    **{f"ch3.table1_glass_{k}": _t31(_G, c) for k, c in (
        ("zeta", "zeta [deg]"), ("zeta1", "zeta1 [deg]"), ("zeta2", "zeta2 [deg]"), ("zeta3", "zeta3 [deg]"),
        ("beta", "beta [-]"), ("L", "L [mm]"), ("d", "d [mm]"), ("Gamma", "Gamma [-]"), ("Lambda", "Lambda [-]"),
        ("rho", "rho [kg/m3]"))},
    # ---- section 3.2: inviscid solutions (fig. 7)
    "ch3.fig7_QM": _FIGPAR,
    "ch3.fig7_lambda": Func(lambda: profiles.exponential_lambda(2.35), "profiles.exponential_lambda(2.35)"),
    "ch3.inv_W_hstar": Func(lambda: _inv("h*").W * 100, "channel.inviscid_channel(glass, 12 g/s, h*).W"),
    "ch3.inv_u_hstar": Func(lambda: _inv("h*").u * 100, "channel.inviscid_channel(glass, 12 g/s, h*).u"),
    "ch3.inv_hstar": _thr(_G, "h* [mm]"),
    "ch3.inv_W_hstart": Func(lambda: _inv("h_start").W * 100, "channel.inviscid_channel(glass, 12 g/s, h_start).W"),
    "ch3.inv_u_hstart": Func(lambda: _inv("h_start").u * 100, "channel.inviscid_channel(glass, 12 g/s, h_start).u"),
    "ch3.inv_hstart": _thr(_G, "h_start [mm]"),
    "ch3.inv_ratio": Func(lambda: _inv("h*").W / _inv("h_start").W, "inviscid W(h*) / W(h_start)"),
    "ch3.inv_Wtot_hstar": Func(lambda: _inv("h*").W_total * 100, "inviscid W_total(h*)"),
    "ch3.inv_Wtot_hstart": Func(lambda: _inv("h_start").W_total * 100, "inviscid W_total(h_start)"),
    "ch3.inv_Wtot_mid": Func(lambda: _inv("mid").W_total * 100, "inviscid W_total((h* + h_start)/2)"),
    # ---- section 3.3-3.5: viscous steady channel
    "ch3.fig8_H_a": Func(lambda: ch.flux_from_thickness(SAND, 8.2e-3) * 1e3,
                         "channel.flux_from_thickness(sand, 8.2 mm)"),
    "ch3.fig8_H_b": Func(lambda: ch.flux_from_thickness(SAND, 7.92e-3) * 1e3,
                         "channel.flux_from_thickness(sand, 7.92 mm)"),
    "ch3.sand_Hmin": _steady(_S, "H_min [mm]"),
    "ch3.sand_Hmax": _steady(_S, "H_max [mm]"),
    "ch3.sand_hstop": _steady(_S, "h_stop [mm]"),
    "ch3.sand_hstar": _steady(_S, "h* [mm]"),
    "ch3.glass_Hmin": _steady(_G, "H_min [mm]"),
    "ch3.glass_Hmax": _steady(_G, "H_max [mm]"),
    "ch3.glass_hstop": _steady(_G, "h_stop [mm]"),
    "ch3.sand_Winner": _steady(_S, "W_inner(H_min) [cm]", 10.0),
    "ch3.sand_Wouter": _steady(_S, "W_outer(H_min) [cm]", 10.0),
    "ch3.sand_flat": NotReproduced("read off fig. 9(d); the chapter-3 notebook computes it, no table holds it"),
    "ch3.sand_saturation": NotReproduced("read off fig. 11(a) (a trend, not a computed number)"),
    "ch3.sand_Qmin": _steady(_S, "Q_min [g/s]"),
    "ch3.takagi_H": Func(lambda: ch.thickness_from_flux(SAND, 0.05) * 1e3, "model H at 50 g/s (sand)"),
    "ch3.kappa3_sand": _kappa(_S, "H_min/h* - 1 [%]"),
    "ch3.us_ratio": NotReproduced("input: fitted by the thesis to Takagi et al.'s data and used as given"),
    "ch3.bagnold_ratio": Func(lambda: profiles.BAGNOLD_SURFACE_RATIO, "profiles.BAGNOLD_SURFACE_RATIO"),
    "ch3.takagi_piv_x": _QUOTED,
    "ch3.glass_Qmin": _steady(_G, "Q_min [g/s]"),
    "ch3.felix_duration": _QUOTED,
    "ch3.felix_chute": _QUOTED,
    "ch3.deboeuf_QM": _QUOTED,
    "ch3.deboeuf_t": _QUOTED,
    # ---- section 4: the 2-D simulations
    **{k: _INPUT for k in ("ch3.inflow_R", "ch3.inflow_x0", "ch3.domain_Lx", "ch3.domain_Ly", "ch3.grid_nx",
                           "ch3.grid_ny", "ch3.minmod_theta", "ch3.cfl", "ch3.dt_max", "ch3.h_threshold", "ch3.qm85",
                           "ch3.qm85_shutoff", "ch3.fc_Q70", "ch3.fc_Q100", "ch3.qm16", "ch3.mang_QM", "ch3.mang_t",
                           "ch3.mang_Lx", "ch3.mang_Ly", "ch3.mang_nx", "ch3.mang_ny", "ch3.froude_roundoff")},
    "ch3.qm85_H": _sim("qm85", "steady channel thickness H [mm]"),
    "ch3.qm85_creep": _sim("qm85", "largest speed anywhere in the deposit"),
    "ch3.takagi_20min": _QUOTED,
    "ch3.qm85_H100": _sim("flux_change", "fig 3.16 thickness H [mm], 85 g/s"),
    "ch3.fc_W70": _sim("flux_change", "fig 3.16 moving width W [cm], 70 g/s"),
    "ch3.fc_W85": _sim("flux_change", "fig 3.16 moving width W [cm], 85 g/s"),
    "ch3.fc_Hbefore": _sim("flux_change", "fig 3.16 thickness H [mm], 85 g/s"),
    "ch3.fc_Hafter": _sim("flux_change", "fig 3.16 thickness H [mm], 70 g/s"),
    "ch3.fc_W100": _sim("flux_change", "fig 3.16 moving width W [cm], 100 g/s"),
    "ch3.qm16_structured": NotReproduced("a description of the movie; not measured here"),
    "ch3.qm16_arrival_fig": _sim("qm16", "front arrival at x = 1.25 m"),
    "ch3.qm16_arrival_text": _sim("qm16", "front arrival at x = 1.25 m"),
    "ch3.qm16_Tinf": _sim("qm16", "erosion-deposition wave period [s]"),
    "ch3.qm16_deposit": _sim("qm16", "deposit (trough) thickness between waves"),
    "ch3.qm16_hstop": _thr(_S, "h_stop [mm]"),
    "ch3.qm16_hstar": _thr(_S, "h* [mm]"),
    "ch3.qm16_crest": _sim("qm16", "total thickness at the wave crests"),
    "ch3.qm16_period": _sim("qm16", "erosion-deposition wave period [s]"),
    "ch3.takagi_period": _sim("qm16", "erosion-deposition wave period [s]"),
    "ch3.qm16_period2": _sim("qm16", "erosion-deposition wave period [s]"),
    "ch3.mang_Wb": _sim("mangeney2007", "§4.5 shear-layer width [mm]", 1e-3),
    "ch3.mang_cells": NotReproduced("arithmetic on Mangeney et al.'s quoted width and grid"),
    "ch3.mang_L": Func(lambda: GLASS_MANGENEY2007.L * 1e3, "materials.GLASS_MANGENEY2007.L"),
    "ch3.mang_L_fit": _t31(_G, "L [mm]"),
    "ch3.mang_hstop25": Func(lambda: (fr.h_stop(GLASS_MANGENEY2007) / fr.h_stop(GLASS) - 1) * 100,
                             "friction.h_stop(Mangeney law) / friction.h_stop(glass) - 1"),
    "ch3.mang_ratio": _sim("mangeney2007", "§4.5 H / h_stop"),
    "ch3.mang_H": _sim("mangeney2007", "§4.5 inviscid channel thickness H [mm]"),
    "ch3.felix_H8": Func(lambda: ch.thickness_from_flux(GLASS, 0.008) * 1e3, "model H at 8 g/s (glass)"),
    "ch3.felix_H175": Func(lambda: ch.thickness_from_flux(GLASS, 0.0175) * 1e3, "model H at 17.5 g/s (glass)"),
    "ch3.mang_stop_thickness": Func(lambda: stopping_thickness_at_round_off() * 1e3,
                                    "summary.stopping_thickness_at_round_off (mu_I(h, 1e-16) = tan zeta)"),
    "ch3.kappa3_mang": _kappa(_M, "H_max/h* - 1 [%]"),
    # ---- additions: chapter 2, chapter 3 appendix A and figure parameters
    "ch2.kappa_insensitive": _LIT,
    "ch2.kappa_PF": Cell("ch03", "kappa_check", _M + (("kappa [-]", 1e-3),), "kappa [-]"),
    "ch3.appA_lambda_russell": Func(lambda: profiles.exponential_lambda(2.7), "profiles.exponential_lambda(2.7)"),
    "ch3.appA_us_russell": _QUOTED,
    "ch3.appA_within15": Func(lambda: (2.7 / 2.35 - 1) * 100, "arithmetic on the two quoted ratios"),
    **{k: _FIGPAR for k in ("ch3.fig9_QM", "ch3.fig13_QM_a", "ch3.fig13_QM_b", "ch3.fig13_QM_c", "ch3.fig13_QM_d",
                            "ch3.section_x", "ch3.qm85_t_mid")},
    # ---- chapter 4
    "ch4.cone_radius": _cone("base radius [mm]"),
    "ch4.cone_height": _cone("height [mm]"),
    "ch4.cone_zeta": _cone("zeta from base radius and height [deg]"),
    "ch4.Lr": _cone("slant length from base radius and height [mm]"),
    "ch4.Rgate": _cone("gate radius R_gate [mm]"),
    **{k: _INPUT for k in ("ch4.bar", "ch4.hopper_outer", "ch4.hopper_inner", "ch4.gate_diameter",
                           "ch4.hopper_volume", "ch4.nr", "ch4.cfl", "ch4.Q37", "ch4.Q_range_lo", "ch4.Q_range_hi",
                           "ch4.Q_step")},
    **{k: NotReproduced("experimental flux of a figure panel (input)")
       for k in ("ch4.exp_Q_a", "ch4.exp_Q_b", "ch4.exp_Q_c", "ch4.exp_Q_fig4")},
    "ch4.finger_width": NotReproduced("quoted measurement; the model's W_total (channel plus minimal levees, "
                                      "tables/ch04/rcrit_fingers.csv) is a different width"),
    "ch4.rcrit_a": NotReproduced("measurement; the model's r_crit at this flux is in fig. 4.8 (run meas_q11_93), "
                                 "not in a table"),
    "ch4.rcrit_b": NotReproduced("measurement; the model's r_crit at this flux is in fig. 4.8 (run meas_q35_16), "
                                 "not in a table"),
    **{f"ch4.table1_{k}": Cell("ch04", "table4_1_parameters", (), c) for k, c in (
        ("zeta1", "zeta1 [deg]"), ("zeta2", "zeta2 [deg]"), ("zeta3", "zeta3 [deg]"), ("beta", "beta [-]"),
        ("L", "L [mm]"), ("betastar", "beta* [-]"))},
    # ---- chapter 5
    "ch5.Fr_stability": _QUOTED,
    **{k: _INPUT for k in ("ch5.chute_length", "ch5.chute_zeta", "ch5.chute_width", "ch5.gate", "ch5.fig6_hstar",
                           "ch5.fig6_phi", "ch5.h0", "ch5.fig10_hstar", "ch5.fig10_hplus", "ch5.domain", "ch5.nx",
                           "ch5.nu", "ch5.f", "ch5.t20", "ch5.A01", "ch5.A05", "ch5.x_probe")},
    **{k: _FIGPAR for k in ("ch4.contour_dt", "ch4.contour_last", "ch5.fig10_phi", "ch5.fig10_A_a", "ch5.fig10_A_c",
                            "ch5.fig10_A_e")},
    **{k: _INPUT for k in ("ch5.mix_8020_small", "ch5.mix_8020_large", "ch5.mix_4060_small", "ch5.mix_4060_large",
                           "ch5.camera_fps", "ch5.camera_section", "ch5.camera_period", "ch5.phi_random_08",
                           "ch5.phi_random_04")},
    "ch5.instab_x": _QUOTED,
    "ch5.n_waves": _QUOTED,
    "ch5.uw_8020": _pde("random_phi08", "wave speed [m/s]"),
    "ch5.uw_4060": _pde("random_phi04", "wave speed [m/s]"),
    "ch5.wavelength": _pde("random_phi08", "median front spacing [m]"),
    "ch5.front_8020": _QUOTED,
    "ch5.front_4060": _QUOTED,
    "ch5.amp_8020": _pde("random_phi08", "median amplitude at x = 3.25 m [mm]"),
    "ch5.amp_4060": _pde("random_phi04", "median amplitude at x = 3.25 m [mm]"),
    "ch5.table1_zeta": _t51("small (S)", "zeta [deg]"),
    "ch5.table1_zeta1S": _t51("small (S)", "zeta1 [deg]"),
    "ch5.table1_zeta1L": _t51("large (L)", "zeta1 [deg]"),
    "ch5.table1_zeta2S": _t51("small (S)", "zeta2 [deg]"),
    "ch5.table1_zeta2L": _t51("large (L)", "zeta2 [deg]"),
    "ch5.table1_betaS": _t51("small (S)", "beta [-]"),
    "ch5.table1_betaL": _t51("large (L)", "beta [-]"),
    "ch5.table1_LS": _t51("small (S)", "L [mm]", 1e-3),
    "ch5.table1_LL": _t51("large (L)", "L [mm]", 1e-3),
}


def needed_tables() -> list[tuple[str, str]]:
    """The chapter tables that :data:`SOURCES` reads, sorted."""
    return sorted({(s.chapter, s.table) for s in SOURCES.values() if isinstance(s, Cell)})


#: Why a reproduced value differs from the thesis's beyond the rounding of the stated digits.
_GLASS_LOW = ("table 1 reproduces the thresholds through h_stop = L (tan zeta2 - tan zeta)/(tan zeta - tan zeta1); the "
              "thesis's glass-bead values are all 0.4-0.6 % lower (h_stop 2.16 against 2.173 mm, h_start 3.54 against "
              "3.553 mm), as if computed with slightly different unrounded parameters")
_INVISCID = ("the levee widths W_total - W agree (3.19 and 6.41 cm in the thesis, the same to 0.3 % here); the "
             "difference is in u_steady (3.9) and, through Q = rho H W u (3.11), in W: the thesis's u_steady is "
             "5 % lower, which a factor sqrt(cos zeta) = 0.952 on u reproduces to 0.4 % (u = 2.94 and 3.96 cm/s); the "
             "rest is the thesis's 0.4 % lower h_start")
_QMIN = ("Q_min is 2.5 % above the thesis's for sand and for glass beads alike (ratio 1.025 for both), while the "
         "thresholds, H_min and H_max agree to 0.1-0.5 %: a common factor in the flux integral (3.8), not identified")
_GRID = ("a time-dependent measurement on the default grid, coarser than the thesis's (1000 x 300); the thesis-grid "
         "column gives the value at the thesis's resolution")
_PERIOD = ("the thesis itself finds the simulated period 'significantly' shorter than Takagi et al.'s 11.5 s: the "
           "depth-averaged model does not capture the failure of the pile at the source (section 4.4)")
EXPLANATIONS: dict[str, str] = {
    "ch3.inv_W_hstar": _INVISCID, "ch3.inv_u_hstar": _INVISCID, "ch3.inv_W_hstart": _INVISCID,
    "ch3.inv_u_hstart": _INVISCID,
    "ch3.inv_Wtot_hstar": "W_total = W + 2 W_levee: the levee widths agree, W differs as explained for W (h*)",
    "ch3.inv_Wtot_hstart": "W_total = W + 2 W_levee: the levee widths agree, W differs as explained for W (h*)",
    "ch3.inv_Wtot_mid": "W_total = W + 2 W_levee: the levee widths agree, W differs as explained for W (h*)",
    "ch3.inv_hstart": _GLASS_LOW, "ch3.glass_hstop": _GLASS_LOW,
    "ch3.glass_Hmin": _GLASS_LOW + "; H_min and H_max follow h_stop", "ch3.glass_Hmax": _GLASS_LOW + "; H_min and "
    "H_max follow h_stop",
    "ch3.fig8_H_a": ("Q_M is steep in H near H_min: the thesis's 9.6 g/s is the flux of H = 8.22 mm, within the "
                     "rounding of the stated 8.2 mm"),
    "ch3.fig8_H_b": ("Q_M is steep in H near H_min: the thesis's 28.4 g/s is the flux of H = 7.925 mm, within the "
                     "rounding of the stated 7.92 mm"),
    "ch3.sand_Winner": ("W_inner = y_transition(H_min), (3.17)-(3.18), at the computed H_min = 7.911 mm is 0.65 % "
                        "above the thesis's 7.16 mm; not identified (the outer width agrees to 0.04 %)"),
    "ch3.appA_lambda_russell": ("lambda of the exponential profile (A 2) with u_s/u = 2.7 is 2.472; the thesis's 2.45 "
                                "is 0.9 % low, while the same relation reproduces its lambda = 2.05 for u_s/u = 2.35"),
    "ch3.sand_Qmin": _QMIN, "ch3.glass_Qmin": _QMIN,
    "ch3.takagi_H": "the model H at 50 g/s lies inside the measured 8.3 +- 0.4 mm",
    "ch3.qm85_creep": ("the thesis's 1 % is an upper bound for its explicit friction at dt = 1e-4 s; the exact static "
                       "friction here (thesislib.numerics.core.project_cell) holds static cells at rest exactly, so "
                       "the deposit does not creep (the residual motion is flank cells decelerating after the "
                       "inflow stops)"),
    "ch3.qm16_arrival_fig": ("the thesis gives two arrival times (78 s in the caption of fig. 19, about 90 s in the "
                             "text); the arrival depends on the grid (the front speed converges slowly under "
                             "refinement); " + _GRID),
    "ch3.qm16_arrival_text": ("the thesis gives two arrival times (78 s in the caption of fig. 19, about 90 s in the "
                              "text); the arrival depends on the grid; " + _GRID),
    "ch3.takagi_period": _PERIOD,
    "ch3.mang_Wb": ("the computed shear layer is one to two cells wide on every grid: its width is set by the grid, "
                    "as the thesis argues (Mangeney et al.'s 2.2 mm is 3.3 of their cells)"),
    "ch3.mang_hstop25": "the ratio is exactly 0.8/0.65 - 1 = 23.1 %; the thesis rounds it to 'about 25 %'",
    "ch3.mang_ratio": ("re-run of Mangeney et al.'s inviscid model (kappa = 1e-3, nu = 0) with this scheme on a "
                       "coarser grid than their 400 x 300: the inviscid steady states form a family spanning "
                       "[h*, h_start], so the thickness reached by t = 145 s depends on the transient and the grid"),
    "ch3.mang_H": ("re-run of Mangeney et al.'s inviscid model (kappa = 1e-3, nu = 0) with this scheme on a coarser "
                   "grid than their 400 x 300: the inviscid steady states form a family spanning [h*, h_start], so "
                   "the thickness reached by t = 145 s depends on the transient and the grid"),
    "ch3.felix_H8": ("the viscous model's H is almost independent of the flux (it tends to H_min = 3.165 mm): 1.5 % "
                     "above the measurement"),
    "ch3.felix_H175": ("the model's H decreases with Q_M (towards H_min) and cannot rise from 3.12 to 3.37 mm as "
                       "measured; the slope angle of these measurements is not stated with them"),
    "ch3.kappa3_mang": "the thesis states an order of magnitude ('slightly (~ 0.1%)'); the computed excess is smaller",
    "ch4.cone_zeta": ("the quoted geometry is itself inconsistent: atan(244.4/446.4) = 28.70 deg against the quoted "
                      "28.6 deg; the model uses zeta = 28.6 deg (table 4.1)"),
    "ch4.Lr": ("the slant length from the quoted radius and height is hypot(446.4, 244.4) = 508.9 mm against the "
               "quoted domain length 508.4 mm ('the same length as the cone'); the model uses 508.4 mm"),
    "ch5.uw_8020": ("the PDE with a random inflow perturbation (not the experiment's) and table 5.1's friction gives "
                    "waves faster than measured, as does the inviscid travelling wave of the same inflow "
                    "(tables/ch05/pde_wave_comparison.csv); the thesis compares speeds only qualitatively (slower "
                    "with more large particles, which is reproduced)"),
    "ch5.uw_4060": ("the PDE with a random inflow perturbation (not the experiment's) and table 5.1's friction; the "
                    "thesis compares speeds only qualitatively (slower with more large particles, which is "
                    "reproduced)"),
    "ch5.amp_8020": ("the thesis itself finds the computed amplitudes higher than the measured ones (section 6.2: "
                     "inflow conditions, friction parameters and imposed perturbations differ from the experiment)"),
    "ch5.amp_4060": ("the thesis itself finds the computed amplitudes higher than the measured ones (section 6.2: "
                     "inflow conditions, friction parameters and imposed perturbations differ from the experiment)"),
}

#: Columns of the master table, in order.
COLUMNS = ("chapter", "id", "section", "where", "page", "kind", "quantity", "unit", "thesis", "±",
           "reproduced (default grid)", "default grid", "reproduced (thesis grid)", "rel. diff (default grid)",
           "rel. diff (thesis grid)", "status", "source", "explanation")


def _grid_of(src: Cell, df: pd.DataFrame) -> str:
    """The grid a chapter-table value was computed on ('' for theory tables)."""
    if "grid" in df.columns:
        return str(src.row(df)["grid"])
    if "nr" in df.columns:
        return f"nr = {df['nr'].iloc[0]}"
    if "note" in df.columns and "run" in df.columns:
        run = dict(src.match).get("run")
        notes = [str(n) for r, n in zip(df["run"], df["note"]) if r == run and re.search(r"\d+ cells", str(n))]
        if notes:
            return re.search(r"\d+ cells on [^,(]+", notes[0]).group(0).strip()
    return ""


def _value(src, tables: dict | None) -> tuple[float, str]:
    """(value, grid label) of a source on the given chapter tables; NaN when not available."""
    if isinstance(src, Func):
        return float(src.func()), ""
    if isinstance(src, Cell):
        if tables is None or tables.get((src.chapter, src.table)) is None:
            return math.nan, ""
        df = tables[(src.chapter, src.table)]
        return src.select(df), _grid_of(src, df)
    return math.nan, ""


def reproduction_rows(numbers: pd.DataFrame, default_tables: dict, thesis_tables: dict | None = None) -> pd.DataFrame:
    """The master table: one row per thesis number of ``numbers`` (:func:`read_numbers`), with its
    reproduced value on the default grid (``default_tables``: {(chapter, name): DataFrame} of the
    chapter tables of :func:`needed_tables`) and on the thesis grid (``thesis_tables``:
    {chapter: DataFrame of reproduced/paper/<chapter>_comparison.csv}, a chapter missing when not run)."""
    thesis_tables = thesis_tables or {}
    missing = sorted(set(numbers["id"]) - set(SOURCES))
    if missing:
        raise KeyError(f"thesis numbers without an entry in summary.SOURCES: {missing}")
    rows = []
    for _, n in numbers.iterrows():
        src = SOURCES[n["id"]]
        thesis, unc = parse_value(n["thesis_value"]), parse_value(n["uncertainty"])
        try:
            value, grid, lookup_error = *_value(src, default_tables), ""
        except KeyError as err:  # a chapter table of another configuration may lack the row
            value, grid, lookup_error = math.nan, "", str(err.args[0])
        paper = math.nan
        sim_table = isinstance(src, Cell) and COMPARISON_TABLES.get(src.chapter) == src.table
        if sim_table:
            df = thesis_tables.get(src.chapter)
            if df is not None:
                try:
                    paper = src.select(df)
                except (KeyError, ValueError):
                    paper = math.nan
        rel = (value - thesis) / thesis if thesis else math.nan
        rel_p = (paper - thesis) / thesis if thesis else math.nan
        if isinstance(src, NotReproduced):
            status = "not reproduced: " + src.reason
        elif not math.isfinite(value):
            status = "not computed" + (f" ({lookup_error})" if lookup_error else "")
        elif not math.isfinite(thesis):
            status = "computed (thesis value " + NOT_IN_TEXT + ")"
        elif abs(value - thesis) <= rounding_tolerance(n["thesis_value"]) * (1 + 1e-9):
            status = "agrees within the rounding of the thesis value"
        elif math.isfinite(unc) and abs(value - thesis) <= unc:
            status = "agrees within the stated uncertainty"
        else:
            status = "differs: see explanation"
        if sim_table and src.chapter not in thesis_tables:
            status += "; thesis grid not yet run"
        rows.append({
            "chapter": n["chapter"], "id": n["id"], "section": n["section"], "where": n["where"],
            "page": n["page"], "kind": n["kind"], "quantity": n["quantity"], "unit": n["unit"],
            "thesis": n["thesis_value"] if n["thesis_value"] else NOT_IN_TEXT, "±": n["uncertainty"],
            "reproduced (default grid)": value, "default grid": grid, "reproduced (thesis grid)": paper,
            "rel. diff (default grid)": rel, "rel. diff (thesis grid)": rel_p, "status": status,
            "source": src.describe(), "explanation": EXPLANATIONS.get(n["id"], ""),
        })
    out = pd.DataFrame(rows, columns=list(COLUMNS))
    order = {c: i for i, c in enumerate(sorted(out["chapter"].unique()))}
    return out.sort_values("chapter", key=lambda s: s.map(order), kind="stable").reset_index(drop=True)
