"""The dam-break model (thesislib.models.dambreak) against Ritter's (1892) analytic solution.

Every number checked comes from the analytic solution: h = (2 sqrt(g h0) - (x - x_dam)/t)^2/(9 g)
in the rarefaction, h = 4 h0/9 and u = 2 sqrt(g h0)/3 at the dam, the front at
x_dam + 2 sqrt(g h0) t, a dry bed beyond; the convergence bounds are those the measured errors
justify (numbers in the test docstrings)."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from thesislib import results
from thesislib.models import dambreak as db
from thesislib.models import registry

H0, XDAM, G, T = 0.01, 0.5, 9.81, 0.5
C0 = math.sqrt(G * H0)


def _l1(nx, h_dry=1e-8):
    p = db.DamBreakParams(nx=nx, t_end=T, h_dry=h_dry)
    r = db.run(p)
    ha, _ = db.ritter(p.grid(), T, h0=H0, x_dam=XDAM, g=G)
    return float(np.sum(np.abs(r["final_h"] - ha)) * p.dx), p, r


def test_ritter_formula_at_known_points():
    """Independent values: the reservoir, the dam (4 h0/9, 2 c0/3), the rarefaction's tail and the front."""
    x = np.array([0.0, XDAM - C0 * T, XDAM, XDAM + C0 * T, XDAM + 2 * C0 * T, 0.99])
    h, u = db.ritter(x, T, h0=H0, x_dam=XDAM, g=G)
    assert h[0] == H0 and u[0] == 0.0
    assert h[1] == pytest.approx(H0, rel=1e-14) and u[1] == pytest.approx(0.0, abs=1e-15)
    assert h[2] == pytest.approx(4 * H0 / 9, rel=1e-14) and u[2] == pytest.approx(2 * C0 / 3, rel=1e-14)
    assert h[3] == pytest.approx(H0 / 9, rel=1e-14) and u[3] == pytest.approx(4 * C0 / 3, rel=1e-14)
    assert h[4] == 0.0 and u[4] == 0.0 and h[5] == 0.0 and u[5] == 0.0
    h0, u0 = db.ritter(x, 0.0, h0=H0, x_dam=XDAM, g=G)
    assert list(h0) == [H0, H0, 0.0, 0.0, 0.0, 0.0] and not np.any(u0)


def test_converges_to_ritter_at_first_order_in_l1():
    """Measured L1(h) errors (h_dry = 1e-8 m): 4.10e-5, 1.97e-5, 9.76e-6, 4.85e-6 m^2 on 100 ... 800
    cells, observed orders 1.05, 1.02, 1.01: first order, as expected of a limited second-order
    scheme at the kinks of the rarefaction and at the dry front."""
    errs = [_l1(nx)[0] for nx in (100, 200, 400, 800)]
    orders = [math.log2(a / b) for a, b in zip(errs, errs[1:])]
    assert all(b < a for a, b in zip(errs, errs[1:]))
    assert min(orders) > 0.95, orders
    assert errs[-1] < 5e-4 * H0 * 1.0  # relative to h0 L


def test_depth_at_the_dam_and_front_position():
    """h at the dam -> 4 h0/9 (measured relative errors 4.4e-3 on 400 cells, 2.2e-3 on 800), and the
    point where h falls to 1e-3 h0 -> its analytic position (lag 0.027 m, 0.014 m)."""
    lags, dam = [], []
    for nx in (400, 800):
        _, p, r = _l1(nx)
        x, h = p.grid(), r["final_h"]
        dam.append(abs(np.interp(XDAM, x, h) / (4 * H0 / 9) - 1))
        hs = 1e-3 * H0
        i = int(np.nonzero(h > hs)[0][-1])
        xn = x[i] + (h[i] - hs) / (h[i] - h[i + 1]) * p.dx
        lags.append(abs(xn - (XDAM + (2 * C0 - math.sqrt(9 * G * hs)) * T)))
        assert np.all(h[x > XDAM + 2 * C0 * T + 5 * p.dx] <= p.h_dry)  # dry bed ahead of the front
    assert dam[0] < 5e-3 and dam[1] < 0.6 * dam[0]
    assert lags[0] < 0.03 and lags[1] < 0.6 * lags[0]


def test_mass_is_conserved_to_round_off():
    """With the thesis's wet/dry threshold h_dry = 1e-5 m (the default)."""
    _, p, r = _l1(400, h_dry=db.DamBreakParams().h_dry)
    info = r["info"]
    assert info["outflow_volume"] == 0.0
    assert abs(info["final_volume"] - info["initial_volume"]) <= 1e-14 * info["initial_volume"]
    assert info["initial_volume"] == pytest.approx(H0 * XDAM, rel=1e-14)


def test_restart_is_bit_for_bit(tmp_path):
    p = db.DamBreakParams(nx=200, t_end=0.3, output_times=(0.1, 0.2, 0.3))
    full = db.run(p)
    ck = tmp_path / "ck.npz"
    assert db.run(p, checkpoint=ck, stop_after_steps=50)["interrupted"]
    again = db.run(p, restart=ck)
    for k in ("h", "hu", "t", "volume", "final_h", "final_hu"):
        assert np.array_equal(full[k], again[k]), k


def test_invalid_parameters_are_refused_with_one_line():
    with pytest.raises(ValueError, match=r"x_dam must lie in \(0, L"):
        db.make_solver(db.DamBreakParams(x_dam=1.5))
    with pytest.raises(ValueError, match="t_end must be at most"):
        db.make_solver(db.DamBreakParams(t_end=5.0))
    with pytest.raises(ValueError, match="unknown dambreak parameters"):
        db.DamBreakParams.from_dict({"h_0": 0.01})
    with pytest.raises(ValueError, match="it is now called 'cfl'"):
        db.DamBreakParams.from_dict({"CFL": 0.2})


def test_registered_under_ch02():
    spec = registry.get("dambreak")
    assert spec.chapter == "ch02" and spec.params is db.DamBreakParams and spec.run is db.run


def test_simulate_command_writes_netcdf(tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("ch02:\n  simulations:\n    defaults: {nx: 100}\n"
                   "    runs:\n      r: {t_end: 0.2, output_times: [0.1, 0.2]}\n")
    out = tmp_path / "x.nc"
    subprocess.run([sys.executable, "-m", "thesislib.cli", "simulate", "dambreak", "--config", str(cfg), "--run", "r",
                    "--out", str(out), "--no-progress"], check=True)
    ds = results.open_dataset(out)
    assert dict(ds.sizes) == {"time": 2, "x": 100}
    assert ds["h"].dims == ("time", "x") and ds["h"].attrs["units"] == "m"
    assert ds["hu"].attrs["units"] == "m2 s-1" and ds["x"].attrs["units"] == "m" and ds["time"].attrs["units"] == "s"
    assert list(ds["time"].values) == [0.1, 0.2] and ds.attrs["model"] == "dambreak"
    h, _ = db.ritter(ds["x"].values, 0.2, h0=H0, x_dam=XDAM)
    assert float(np.abs(ds["h"].values[-1] - h).sum() * 0.01) < 1e-4  # L1 on 100 cells (measured 3.0e-5 m^2)
