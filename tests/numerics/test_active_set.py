"""Active-set stepping (numerics.driver, "Active set") is bit-identical to full-domain stepping.

The runs form a channel, drain it and re-fill it (the schedule of the reference run
``avalanche2d_channel``, shortened), so tiles go from dry to moving, from moving to held and
back; each comparison is ``np.array_equal`` plus the sign bits (-0.0 vs 0.0) of every field and
of the time series, and each run must have skipped cells (else the test would prove nothing)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thesislib import friction as fr
from thesislib.materials import SAND_TAKAGI2011
from thesislib.models import avalanche2d as a2
from thesislib.numerics import KT2D
from thesislib.numerics import solver as S
from thesislib.numerics.core import HELD_MARGIN, LAW_BASAL, LAW_NONE, friction_mu, project_cell, rest_is_fixed
from thesislib.numerics.options import pack_friction

# 30 g/s for 1.5 s (the channel forms and reaches the bottom), off for 1 s (it drains and the
# levees stop), on again for 0.5 s (the re-fill runs over the held deposit)
CASE = {"material": "sand", "zeta_deg": 32.0, "Lx": 0.5, "Ly": 0.2, "nx": 40, "ny": 16, "x0": 0.06,
        "schedule_gs": [[0, 30], [1.5, 0], [2.5, 30]], "t_end": 3.0, "output_times": [1.0, 1.5, 2.5, 3.0],
        "probes": [[0.25, 0.0], [0.25, 0.03]], "output_dtype": "float64"}
KEYS = ["t", "h", "hu", "hv", "volume", "inflow_volume", "outflow_volume", "probe_t", "probe_v",
        "final_h", "final_hu", "final_hv"]


def _assert_identical(a: dict, b: dict) -> None:
    for k in KEYS:
        x, y = np.asarray(a[k]), np.asarray(b[k])
        assert x.shape == y.shape, k
        assert np.array_equal(x, y), f"{k}: max |diff| {np.max(np.abs(x - y)):.3e}"
        assert np.array_equal(np.signbit(x), np.signbit(y)), f"{k}: signs of zero differ"
    assert a["info"]["nsteps"] == b["info"]["nsteps"] and a["info"]["binding"] == b["info"]["binding"]


def _run(active: bool, parallel: bool = False, fmax=None, full_stages=None, **options):
    """Run CASE; ``fmax``: the solver's ``active_max_fraction`` (None here: the tile kernels on
    every stage, whatever the fraction), ``full_stages`` its ``ACTIVE_FULL_STAGES``."""
    made = []
    orig = a2.make_solver

    def make(p):
        s = orig(p)
        s.active_max_fraction = fmax
        if full_stages is not None:
            s.ACTIVE_FULL_STAGES = full_stages
        made.append(s)
        return s

    old = S.PARALLEL_MIN_CELLS
    a2.make_solver = make
    S.PARALLEL_MIN_CELLS = 0 if parallel else old
    try:
        res = a2.run(a2.Avalanche2DParams.from_dict({**CASE, "active_set": active}), progress=False, **options)
    finally:
        a2.make_solver = orig
        S.PARALLEL_MIN_CELLS = old
    return res, made[-1]


@pytest.mark.parametrize("parallel", [False, True], ids=["serial", "parallel"])
def test_fill_drain_refill_is_bit_identical(parallel):
    full, s_full = _run(False, parallel)
    act, s_act = _run(True, parallel)
    _assert_identical(full, act)
    assert s_full.active_fraction() == 1.0
    # cells were skipped (the margins and the held deposit), and the moving channel was not
    assert 0.2 < s_act.active_fraction() < 0.95
    # the run formed (moving at 1.5 s), drained (every cell at rest at 2.5 s) and re-filled (3 s)
    moving = [int(np.sum((hu != 0) | (hv != 0))) for hu, hv in zip(full["hu"], full["hv"])]
    assert moving[1] > 0 and moving[2] == 0 and moving[3] > 0, moving


@pytest.mark.parametrize("fmax", [0.0, 0.4])
def test_switch_to_the_full_domain_is_bit_identical(fmax):
    """``active_max_fraction``: after a stage that computed more than that fraction of the cells
    the full-domain kernels step ACTIVE_FULL_STAGES stages, then the record starts afresh; the
    run is that of full-domain stepping, bit for bit, and it did switch both ways."""
    full, _ = _run(False)
    stages = []
    orig = S.KT2D._active_begin

    def spy(self):
        orig(self)
        stages.append(self._act is not None)

    S.KT2D._active_begin = spy
    try:
        act, s = _run(True, fmax=fmax, full_stages=30)
    finally:
        S.KT2D._active_begin = orig
    _assert_identical(full, act)
    tiles = np.array(stages)
    switches = np.count_nonzero(tiles[1:] != tiles[:-1])
    assert np.count_nonzero(~tiles) >= 30 and switches >= 2  # to the full domain and back
    if fmax == 0.0:  # each tile-kernel phase is the reset stage and one more, then 30 full stages
        assert np.count_nonzero(tiles) <= 2 * (switches // 2 + 1)
    assert s.active_fraction() <= 1.0


@pytest.mark.parametrize("parallel", [False, True], ids=["serial", "parallel"])
def test_fill_on_tiles_stores_the_primitives_of_the_whole_state(parallel):
    """After a stage on tiles, ``_fill`` computes the primitives only in the tiles that stage
    computed (``_dirty``), the time step's maxima per tile.  Checked after every fill of the
    fill-drain-refill run: the work arrays, ghost cells included, and the maxima are those of the
    primitives of the whole state computed afresh (``kt2d.primitives``), bit for bit; and most
    fills were partial (else this would prove nothing)."""
    from thesislib.numerics import kt2d

    counts = {"partial": 0, "all": 0, "full": 0}
    orig = S.KT2D._fill

    def fill(self, U, t):
        d = self._dirty
        kind = ("full" if d is None else
                "all" if not self._tmax_ok or d.shape[0] == self._all_runs.shape[0] else "partial")
        orig(self, U, t)
        if not self._active_set:
            return
        counts[kind] += 1
        w = {k: np.empty_like(self.w[k]) for k in ("u", "v", "c", "h15", "st", "rowmax")}
        kt2d.primitives_serial(U[0].shape[0], *U, self.h_dry, self.sqrt_gc, w["u"], w["v"], w["c"], w["h15"], w["st"],
                               w["rowmax"])
        for k in ("u", "v", "c", "h15", "st"):
            assert np.array_equal(self.w[k], w[k]) and np.array_equal(np.signbit(self.w[k]), np.signbit(w[k])), k
        rm = w["rowmax"][2:-2]
        assert self._row_maxima() == (float(rm[:, 0].max()), float(rm[:, 1].max()), float(rm[:, 2].max()))

    S.KT2D._fill = fill
    try:
        act, s = _run(True, parallel)
    finally:
        S.KT2D._fill = orig
    full, _ = _run(False, parallel)
    _assert_identical(full, act)
    assert counts["partial"] > 0.8 * sum(counts.values()) and counts["full"] >= 1, counts


def test_restart_with_the_active_set_is_bit_identical(tmp_path):
    """A checkpoint does not hold the active set's record: it is rebuilt (the first stage after
    the restart computes every cell), and the restarted run is the uninterrupted one."""
    ck = tmp_path / "a.ckpt.npz"
    part, _ = _run(True, checkpoint=ck, stop_after_steps=300)
    assert part["interrupted"] and ck.exists()
    rest, s = _run(True, restart=ck)
    whole, _ = _run(False)
    _assert_identical(whole, rest)
    assert s.active_fraction() < 0.95


def test_switching_the_active_set_mid_run_is_exact():
    p = a2.Avalanche2DParams.from_dict(CASE)
    q = p.qm_at(0.0) / p.material.rho
    a, b = a2.make_solver(p), a2.make_solver(p)
    a.active_set, b.active_set = True, False
    for k in range(400):
        if k % 100 == 50:
            a.active_set = not a.active_set
        a.step(qsrc=q)
        b.step(qsrc=q)
    for x, y in zip(a.get_state(), b.get_state()):
        assert np.array_equal(x, y) and np.array_equal(np.signbit(x), np.signbit(y))
    assert (a.t, a.inflow_volume, a.outflow_volume) == (b.t, b.inflow_volume, b.outflow_volume)


def test_static_pile_is_skipped_and_stays_exact():
    """A wet pile held by friction on a flat bed with a dry margin: after the first stages every
    tile is fixed and skipped; the state and the clock are those of full-domain stepping."""
    m = SAND_TAKAGI2011
    kw = dict(g=m.g, zeta=0.0, nu=fr.nu(m), law="basal", params=fr.friction_params(m))
    h = np.zeros((48, 24))
    # uniform and as thick as a cell is wide: the pressure balances inside, and at the rim the
    # discrete force g cos h^2/(4 dx) is ~0.34 of the static friction mu_start(h) g cos h
    h[8:40, 4:20] = 2e-3
    a, b = KT2D(48, 24, 2e-3, 2e-3, active_set=True, **kw), KT2D(48, 24, 2e-3, 2e-3, active_set=False, **kw)
    a.active_max_fraction = None  # the tile kernels on every stage
    for s in (a, b):
        s.set_state(h)
        for _ in range(20):
            s.step(dt_limit=1e-4)
    for x, y in zip(a.get_state(), b.get_state()):
        assert np.array_equal(x, y) and np.array_equal(np.signbit(x), np.signbit(y))
    assert np.all(b.get_state()[1] == 0)  # held (the check is about a static state)
    assert a.active_fraction() < 0.2  # 2 full stages of 40, then the rims only while they settle
    # a source switched on over the skipped pile (set_source forgets the record): still exact
    src = np.zeros((48, 24))
    src[20:24, 10:14] = 1.0 / (16 * 4e-6)
    for s in (a, b):
        s.set_source(src)
        for _ in range(10):
            s.step(qsrc=1e-5, dt_limit=1e-4)
    for x, y in zip(a.get_state(), b.get_state()):
        assert np.array_equal(x, y) and np.array_equal(np.signbit(x), np.signbit(y))
    assert b.get_state()[0][21, 11] > 2e-3


def test_positivity_retry_with_the_active_set_is_exact():
    """The stage-2 positivity check redoes steps (h_dry = 1e-7 m on a 40 x 8 grid, see
    test_positivity): the active set forgets its record and the run is the full-domain one."""
    kw = dict(material="sand", zeta_deg=32.0, Lx=2.5, Ly=0.3, h_dry=1e-7, t_end=9.5, schedule_gs=[[0, 85]],
              nx=40, ny=8, R=0.13, x0=0.3)
    out = []
    for on in (False, True):
        p = a2.Avalanche2DParams.from_dict({**kw, "active_set": on})
        s = a2.make_solver(p)
        q = p.qm_at(0.0) / p.material.rho
        while s.binding["positivity"] < 2:
            s.step(qsrc=q, dt_limit=9.5 - s.t)
        out.append(s)
    a, b = out
    assert a.nsteps == b.nsteps and a.t == b.t
    for x, y in zip(a.get_state(), b.get_state()):
        assert np.array_equal(x, y) and np.array_equal(np.signbit(x), np.signbit(y))


# ---- the fixed-point test of one cell (core.rest_is_fixed) against project_cell
P = pack_friction("basal", fr.friction_params(SAND_TAKAGI2011))
GC = 9.81 * math.cos(SAND_TAKAGI2011.zeta)
H_DRY = 1e-5


def _stored(law, h, rm, rn, dt, a1):
    """The momentum a stage stores in a cell at rest (h, -0.0 or 0.0 momentum) with rates (rm, rn)."""
    mq = a1 * (0.0 + dt * rm)
    nq = a1 * (0.0 + dt * rn)
    return project_cell(law, P, a1 * dt * GC, H_DRY, h, mq, nq, math.sqrt(mq * mq + nq * nq), 0.0, 1.0, True)


def test_rest_is_fixed_held_cell_is_held_for_every_dt():
    h = 3e-3
    bound = GC * friction_mu(LAW_BASAL, P, h, 0.0, True) * h  # mu_start(h) g cos(zeta) h
    inside = (1.0 - 2 * HELD_MARGIN) * bound
    assert rest_is_fixed(LAW_BASAL, P, GC, H_DRY, h, 0.0, 0.0, 0.0, 0.6 * inside, -0.8 * inside)
    for dt in np.geomspace(1e-9, 1.0, 200):
        for a1 in (1.0, 0.5):
            m, n = _stored(LAW_BASAL, h, 0.6 * inside, -0.8 * inside, dt, a1)
            assert m == 0.0 and n == 0.0 and not np.signbit(m) and np.signbit(n)
    # beyond the margin the cell is not trusted (the rounding of dt could start it), past the bound it moves
    assert not rest_is_fixed(LAW_BASAL, P, GC, H_DRY, h, 0.0, 0.0, 0.0, (1.0 - 0.5 * HELD_MARGIN) * bound, 0.0)
    assert _stored(LAW_BASAL, h, 1.001 * bound, 0.0, 1e-3, 1.0)[0] > 0.0


@pytest.mark.parametrize("h, m, rh, rm, law, expected", [
    (3e-3, 0.0, 0.0, 0.0, LAW_NONE, True),      # no force, no friction needed
    (3e-3, 0.0, 0.0, 1e-6, LAW_NONE, False),    # frictionless: any force moves it
    (3e-3, 1e-9, 0.0, 0.0, LAW_BASAL, False),   # moving
    (3e-3, 0.0, 1e-12, 0.0, LAW_BASAL, False),  # gains mass
    (0.0, 0.0, 0.0, 5.0, LAW_BASAL, True),      # dry: no momentum whatever the force
    (-0.0, 0.0, 0.0, 0.0, LAW_BASAL, False),    # -0.0 thickness: h0/2 + h/2 may change its sign
    (1e-310, 0.0, 0.0, 0.0, LAW_BASAL, False),  # subnormal: h/2 + h/2 != h
    (3e-3, 0.0, 0.0, 1e-200, LAW_BASAL, False),  # a rate so small that dt * rate may underflow
])
def test_rest_is_fixed_cases(h, m, rh, rm, law, expected):
    assert rest_is_fixed(law, P, GC, H_DRY, h, m, 0.0, rh, rm, 0.0) is expected


def test_tiles_are_at_least_two_cells_wide():
    s = KT2D(33, 17, 1e-2, 1e-2)  # 33 = 2 x 16 + 1, 17 = 8 x 2 + 1: the one-cell remainders are merged
    widths = [np.diff(e) for e in s._tile_edges]
    assert all(w.min() >= 2 for w in widths) and [w.sum() for w in widths] == [33, 17]
    with pytest.raises(ValueError, match="at least 2 cells"):
        s._init_active(True, (1, 4))


def test_default_is_on_for_large_grids_only():
    assert KT2D(40, 16, 1e-2, 1e-2).active_set is False
    n = S.ACTIVE_MIN_CELLS
    assert KT2D(n // 100, 100, 1e-2, 1e-2).active_set is True
    assert KT2D(n // 100, 100, 1e-2, 1e-2, active_set=False).active_set is False
    assert a2.make_solver(a2.Avalanche2DParams.from_dict({**CASE, "active_set": True})).active_set is True
    with pytest.raises(ValueError, match="active_set"):
        a2.Avalanche2DParams.from_dict({**CASE, "active_set": "yes"})


def _choose_numpy(st, ch, e0, e1):
    """The tiles of a stage written with numpy (the driver's formulation before the numba pass):
    the 3 x 3 maximum of changed_at by shifted copies, then the runs from the edges of comp."""
    near = ch.copy()
    for ax in range(2):
        m = near.copy()
        lo = [slice(None)] * 2
        hi = [slice(None)] * 2
        lo[ax], hi[ax] = slice(None, -1), slice(1, None)
        np.maximum(m[tuple(lo)], near[tuple(hi)], out=m[tuple(lo)])
        np.maximum(m[tuple(hi)], near[tuple(lo)], out=m[tuple(hi)])
        near = m
    comp = ~((st >= 0) & (near < st))
    d = np.diff(np.pad(comp.astype(np.int8), ((0, 0), (1, 1))), axis=1)
    row, start = np.nonzero(d == 1)
    stop = np.nonzero(d == -1)[1]
    runs = np.stack([e0[row], e0[row + 1], e1[start], e1[stop]], axis=1) if row.size else np.empty((0, 4), np.int64)
    return comp.astype(np.uint8), runs


@pytest.mark.parametrize("seed", range(6))
def test_choice_of_tiles_and_record_equal_their_numpy_formulation(seed):
    """``driver._choose_tiles`` and ``driver._record_tiles`` (numba passes over the grid of tiles)
    give the tiles, runs and record of the array formulation, on random records of grids of
    1 x 1 to 9 x 13 tiles, fixed tiles and changes spread at random."""
    from thesislib.numerics import driver as D

    rng = np.random.default_rng(seed)
    for _ in range(40):
        TR, TC = int(rng.integers(1, 10)), int(rng.integers(1, 14))
        k = int(rng.integers(5, 50))
        st = np.where(rng.random((TR, TC)) < 0.6, rng.integers(0, k, (TR, TC)), -1).astype(np.int64)
        ch = rng.integers(-1, k, (TR, TC)).astype(np.int64)
        e0 = np.cumsum(np.r_[0, rng.integers(2, 20, TR)]).astype(np.int64)
        e1 = np.cumsum(np.r_[0, rng.integers(2, 5, TC)]).astype(np.int64)
        comp = np.empty((TR, TC), np.uint8)
        runs = np.empty((TR * ((TC + 1) // 2), 4), np.int64)
        r = D._choose_tiles(st, ch, e0, e1, comp, runs)
        want_comp, want_runs = _choose_numpy(st, ch, e0, e1)
        assert np.array_equal(comp, want_comp) and np.array_equal(runs[:r], want_runs)
        chg = (rng.random((TR, TC)) < 0.3).astype(np.uint8)
        fix = (rng.random((TR, TC)) < 0.5).astype(np.uint8)
        ncells = rng.integers(1, 40, (TR, TC)).astype(np.int64)
        st2, ch2 = st.copy(), ch.copy()
        done = D._record_tiles(comp, chg, fix, k, ch2, st2, ncells)
        c = comp != 0
        ch[c & (chg != 0)] = k
        st[c] = np.where(fix[c] != 0, k, -1)
        assert np.array_equal(ch2, ch) and np.array_equal(st2, st) and done == int(ncells[c].sum())
