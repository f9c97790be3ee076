"""Measurements of thesislib.analysis.ch03 (the chapter-3 2-D runs), on signals with known answers."""

import numpy as np
import pytest

from thesislib.analysis import ch03 as cs


def test_wave_period_of_a_triangle_wave():
    # linear ramps: the interpolated up-crossings are exact, so the period is recovered to round-off
    T = 4.3
    t = np.arange(0.0, 300.0, 0.01)
    ph = (t / T) % 1.0
    h = 6e-3 + 2e-3 * np.where(ph < 0.5, 2 * ph, 2 - 2 * ph)
    res = cs.wave_period(t, h, t_from=150.0)
    assert res["period"] == pytest.approx(T, rel=1e-9)
    assert res["period_std"] < 1e-9
    assert res["n_waves"] == pytest.approx((300 - 150) / T, abs=1.5)
    assert res["crest_max"] == pytest.approx(8e-3, rel=1e-3) and res["trough_min"] == pytest.approx(6e-3, rel=1e-3)


def test_wave_period_needs_samples():
    with pytest.raises(ValueError, match="too few samples"):
        cs.wave_period(np.arange(5.0), np.ones(5), t_from=0.0)


def test_threshold_width_of_a_parabola():
    # u = 1 - (y/a)^2 exceeds 0.1 for |y| < a sqrt(0.9)
    a = 0.05
    y = np.linspace(-0.1, 0.1, 4001)
    u = np.clip(1 - (y / a) ** 2, 0, None)
    assert cs.threshold_width(y, u, 0.1) == pytest.approx(2 * a * np.sqrt(0.9), rel=1e-5)
    # a profile that reaches the end of the section has no width
    assert np.isnan(cs.threshold_width(y, np.ones_like(y), 0.1))


def test_moving_width_counts_the_contiguous_moving_run():
    y = np.arange(-10, 11) * 4e-3
    hu = np.zeros_like(y)
    hu[7:14] = 1.0  # 7 moving cells around the centre
    hu[2] = 1e-3  # an isolated slumping cell on the levee flank is not channel
    u = hu.copy()
    assert cs.moving_width({"y": y, "hu": hu, "u": u}) == pytest.approx(7 * 4e-3)
    assert cs.moving_width({"y": y, "hu": np.zeros_like(y), "u": np.zeros_like(y)}) == 0.0


def test_inviscid_glass_rows_follow_from_3_9_and_3_11():
    # u_steady (3.9) is proportional to beta at fixed H, h* = Lambda gamma L and h_start do not depend
    # on beta, and W = Q_M / (rho H u_steady) (3.11): every entry of the beta = 0.136 row follows from
    # the table-1 row by these relations
    df = cs.inviscid_glass_rows(0.012)
    t1, b = df.iloc[0], df.iloc[1]
    assert t1["beta [-]"] == 0.143 and b["beta [-]"] == 0.136  # ch. 3 table 1, ch. 4 table 1
    assert b["h* [mm]"] == t1["h* [mm]"] and b["h_start [mm]"] == t1["h_start [mm]"]
    for H in ("h*", "h_start"):
        assert b[f"u_steady({H}) [cm/s]"] / t1[f"u_steady({H}) [cm/s]"] == pytest.approx(0.136 / 0.143, rel=1e-12)
        for row in (t1, b):  # rho H u W = Q_M with rho = 1500 kg/m^3 (ch. 3 table 1), in SI
            assert (1500.0 * row[f"{H} [mm]"] * 1e-3 * row[f"u_steady({H}) [cm/s]"] * 1e-2
                    * row[f"W({H}) [cm]"] * 1e-2) == pytest.approx(0.012, rel=1e-12)
    assert b["W(h*)/W(h_start) [-]"] == pytest.approx(t1["W(h*)/W(h_start) [-]"], rel=1e-12)


def test_development_rows_measure_the_excess_over_the_bvp_along_the_chute():
    # a synthetic run whose sections are the BVP channel (85 g/s, sand) with the velocity scaled by
    # 1 + a (2.4 - x) and the thickness by 1 + b (2.4 - x): the rows give back a (2.4 - x) and
    # b (2.4 - x) in per cent, nothing at x = 2.4 m, and W_10 % is that of the BVP (a scaling of u)
    from thesislib.materials import SAND_TAKAGI2011 as sand

    sol = cs.steady_theory(sand, 0.085)
    ny = 301
    y = (np.arange(ny) - ny // 2) * 1e-3  # a cell centre on y = 0, where the BVP u peaks
    x = 0.9975 + 0.01 * np.arange(150)
    a, b = 0.05, 0.01
    u0 = np.interp(y, sol.y, sol.u, left=0.0, right=0.0)
    fu = 1 + a * (2.4 - x)[:, None]
    fh = 1 + b * (2.4 - x)[:, None]
    h = np.where(np.abs(y) <= sol.W / 2, sol.H, 1e-3)[None, :] * fh
    hu = h * u0[None, :] * fu
    d = {"x": x, "y": y, "t": np.array([91.0]), "h": h[None], "hu": hu[None],
         "info": {"params": {"h_dry": 1e-6}}}
    rows = cs.development_rows(d, 91.0, 0.085, xs=(1.0, 1.75, 2.4), material=sand)
    xc = rows["x_m"].to_numpy()
    assert xc == pytest.approx([0.9975, 1.7475, 2.3975], abs=1e-9)  # the nearest cell columns
    assert rows["u_c_excess_pct"].to_numpy() == pytest.approx(100 * a * (2.4 - xc), rel=1e-9, abs=1e-9)
    assert rows["H_excess_pct"].to_numpy() == pytest.approx(100 * b * (2.4 - xc), rel=1e-9, abs=1e-9)
    assert rows["W10_cm"].to_numpy() == pytest.approx(rows["W10_bvp_cm"].to_numpy(), rel=2e-3)
