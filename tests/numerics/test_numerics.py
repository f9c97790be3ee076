"""Tests of the shared Kurganov-Tadmor core (thesislib.numerics) and of the
chapter-3 2-D avalanche model built on it (thesislib.models.avalanche2d).

Every reference value comes from an analytic solution (Ritter 1892; the
Coulomb dam break on an incline of Mangeney et al. 2000 / Faccanoni & Mangeney
2012, test 2 case 1.2, as in AvaFrame ana1Tests/damBreak.py; the uniform
Coulomb slide), from the flow rule of thesislib.friction, or from exact
conservation.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import pytest

from thesislib import friction as fr
from thesislib.materials import SAND_TAKAGI2011, bidisperse_mixture, deg
from thesislib.models import avalanche2d as av
from thesislib.numerics import KT1D, KT2D

G = 9.81


# ---------------------------------------------------------------------------
# analytic solutions
def ritter(x, t, h0, g=G):
    """Ritter (1892) dam break into a dry bed, dam at x = 0, reservoir x < 0."""
    c0 = math.sqrt(g * h0)
    xi = x / t
    h = np.where(xi <= -c0, h0, np.where(xi >= 2 * c0, 0.0, (2 * c0 - xi) ** 2 / (9 * g)))
    u = np.where(xi <= -c0, 0.0, np.where(xi >= 2 * c0, 0.0, 2.0 / 3.0 * (c0 + xi)))
    return h, u


def coulomb_dambreak(x, t, h0, zeta, delta, g=G):
    """Dam break on an incline with Coulomb friction tan(delta) < tan(zeta) (dry bed):
    Ritter's solution in the frame accelerating at m0 = g cos(zeta)(tan zeta - tan delta)."""
    gz = g * math.cos(zeta)
    m0 = gz * (math.tan(zeta) - math.tan(delta))
    c0 = math.sqrt(gz * h0)
    x1 = (0.5 * m0 * t - c0) * t
    x2 = (2 * c0 + 0.5 * m0 * t) * t
    h = np.zeros_like(x)
    u = np.zeros_like(x)
    mid = (x > x1) & (x <= x2)
    h[mid] = (2 * c0 - x[mid] / t + 0.5 * m0 * t) ** 2 / (9 * gz)
    u[mid] = 2.0 / 3.0 * (c0 + x[mid] / t + m0 * t)
    h[x <= x1] = h0
    u[x <= x1] = m0 * t
    return h, u, x2


def l1_order(errors):
    e = np.asarray(errors)
    return np.log2(e[:-1] / e[1:])


# ---------------------------------------------------------------------------
def test_steady_uniform_flow_stays_uniform():
    """A uniform layer moving at the flow-rule velocity u_steady(H) (ch. 3 eq. 3.9)
    is a steady state of the discrete scheme: friction mu_b(H, Fr) from the
    solver balances gravity exactly."""
    m = SAND_TAKAGI2011
    H = 1.6 * fr.h_star(m)
    U = fr.u_steady(m, H)
    nx, ny = 12, 8
    s = KT2D(nx, ny, 2.5e-3, 1e-3, zeta=m.zeta, g=m.g, nu=fr.nu(m), law="basal", params=fr.friction_params(m))
    s.set_state(np.full((nx, ny), H), np.full((nx, ny), H * U))
    for _ in range(500):
        s.step()
    h, hu, hv = s.get_state()
    assert s.binding["cfl"] == 500
    assert np.all(h == H)
    assert np.all(hv == 0.0)
    assert np.all(hu == hu[0, 0])  # uniform, bit for bit
    assert abs(hu[0, 0] / (H * U) - 1.0) < 1e-12


def test_steady_uniform_flow_1d_dynamic_law():
    """Chapter-5 mixture (dynamic law only, no static law): the 1-D core keeps the
    flow-rule state u_steady(H) uniform and steady, viscous term included."""
    m = bidisperse_mixture(0.5)
    H = 2.0 * fr.h_stop(m)
    U = fr.u_steady(m, H)
    s = KT1D(16, 1e-3, zeta=m.zeta, g=m.g, nu=fr.nu(m), law="dynamic", params=fr.friction_params(m))
    s.set_state(np.full(16, H), np.full(16, H * U))
    for _ in range(500):
        s.step()
    h, hu = s.get_state()
    assert np.all(h == H) and np.all(hu == hu[0])
    assert abs(hu[0] / (H * U) - 1.0) < 1e-12


def _pile(nx=40, ny=40, d=2.5e-3, ha=2e-3, rad=0.04):
    x = (np.arange(nx) + 0.5) * d
    y = (np.arange(ny) + 0.5) * d - 0.5 * ny * d
    X, Y = np.meshgrid(x, y, indexing="ij")
    r2 = ((X - 0.5 * nx * d) ** 2 + Y**2) / rad**2
    return np.where(r2 < 1.0, ha * (1.0 - r2), 0.0)


@pytest.mark.parametrize("viscous", [True, False])
def test_pile_below_static_friction_stays_exactly_put(viscous):
    """A paraboloidal pile on the 32 deg slope whose surface satisfies
    |tan(zeta) i - grad h| <= 0.95 mu_start(h) everywhere is held at exactly zero
    momentum for 3000 CFL steps, its thickness unchanged bit for bit."""
    m = SAND_TAKAGI2011
    h0 = _pile()
    d = 2.5e-3
    gx, gy = np.gradient(h0, d, d)
    wet = h0 > 0
    ratio = np.hypot(m.tan_zeta - gx, gy)[wet] / fr.mu_start(h0[wet], m)
    assert ratio.max() < 0.95  # the precondition of the test, from the friction law
    s = KT2D(*h0.shape, d, d, zeta=m.zeta, g=m.g, nu=fr.nu(m) if viscous else 0.0, law="basal",
             params=fr.friction_params(m))
    s.set_state(h0)
    for _ in range(3000):
        s.step()
    h, hu, hv = s.get_state()
    assert s.binding["cfl"] == 3000  # the step is the CFL step, no cap
    assert np.all(hu == 0.0) and np.all(hv == 0.0)
    assert np.array_equal(h, h0)


def test_pile_above_static_friction_moves():
    """Control: the same pile at 40 deg (tan zeta > mu_start(h) for h > 0.85 mm) yields."""
    m = SAND_TAKAGI2011.at_slope(40.0)
    h0 = _pile()
    s = KT2D(*h0.shape, 2.5e-3, 2.5e-3, zeta=m.zeta, g=m.g, nu=fr.nu(m), law="basal",
             params=fr.friction_params(m))
    s.set_state(h0)
    for _ in range(200):
        s.step()
    h, hu, hv = s.get_state()
    assert hu.max() > 0.0 and not np.array_equal(h, h0)
    assert abs(s.volume() - h0.sum() * 2.5e-3**2 + s.outflow_volume) < 1e-15


def test_ritter_dam_break_converges_at_first_order():
    """Frictionless dam break against Ritter's solution: L1 error of h at t = 0.1 s
    on N = 100 .. 800 cells.  The solution has a kink at the rarefaction head and
    a dry front where u jumps, which limits a limited second-order scheme to
    first order in L1: the measured order must be at least 0.9 and the mass
    budget close to round-off."""
    h0, L, T = 1.0, 2.0, 0.1
    errs = []
    for N in (100, 200, 400, 800):
        dx = L / N
        x = -L / 2 + (np.arange(N) + 0.5) * dx
        s = KT1D(N, dx, g=G, h_dry=1e-12)
        s.set_state(np.where(x < 0, h0, 0.0))
        s.advance(T)
        h, hu = s.get_state()
        assert h.min() >= 0.0
        he, _ = ritter(x, T, h0)
        errs.append(np.sum(np.abs(h - he)) * dx)
        assert abs(s.volume() - h0 * L / 2 + s.outflow_volume) < 1e-14
    order = l1_order(errs)
    assert np.all(order > 0.9), order
    assert errs[-1] < 2e-3 * h0 * 3 * math.sqrt(G * h0) * T  # 0.2 % of the wave's extent x h0


@pytest.mark.parametrize("rules", [(True, True), (False, False), (True, False), (False, True)],
                         ids=["rules", "kt", "slowoff", "heldoff"])
def test_2d_uniform_in_y_equals_1d_bit_for_bit(rules):
    """The 1-D and 2-D solvers share their point kernels: a y-uniform 2-D dam
    break with friction and viscosity reproduces the 1-D run exactly, under every
    setting of the face rules (held_face, slow_face)."""
    m = SAND_TAKAGI2011
    N, dx = 80, 2.5e-3
    x = (np.arange(N) + 0.5) * dx
    h0 = np.where(x < 0.1, 8e-3, 1e-3)
    kw = dict(g=m.g, zeta=m.zeta, nu=fr.nu(m), law="basal", params=fr.friction_params(m))
    s1 = KT1D(N, dx, **kw)
    s1.set_state(h0)
    s1.set_face_rules(*rules)
    s2 = KT2D(N, 5, dx, 1e-3, **kw)
    s2.set_state(np.repeat(h0[:, None], 5, axis=1))
    s2.set_face_rules(*rules)
    s1_times = []
    for _ in range(300):
        dt2, _ = s2.step()  # the y-speeds make the 2-D CFL step smaller: impose it on the 1-D run
        s1.step(dt_limit=dt2)
        s1_times.append(dt2)
    h1, m1 = s1.get_state()
    h2, m2, n2 = s2.get_state()
    assert np.any(m1 != 0.0)
    for j in range(5):
        assert np.array_equal(h2[:, j], h1)
        assert np.array_equal(m2[:, j], m1)
    assert np.all(n2 == 0.0)
    if rules != (True, True):  # the switches reach the kernels: the result differs from the default scheme's
        s0 = KT1D(N, dx, **kw)
        s0.set_state(h0)
        for t in s1_times:
            s0.step(dt_limit=t)
        assert not np.array_equal(s0.get_state()[0], h1)


def test_coulomb_dam_break_on_incline():
    """Faccanoni & Mangeney (2012) test 2 case 1.2 (Mangeney et al. 2000): dam break
    of a 2 cm layer on a 30 deg slope with Coulomb friction tan 20 deg, dry bed.
    L1 error at t = 0.5 s relative to h0 x (extent of the wave) decreases at first
    order and is below 0.1 % on the finest grid; the flow front approaches
    x_f = (2 c0 + m0 t/2) t.  (h_dry is set far below h0: the threshold would
    otherwise stop the thin tip of the front.)"""
    zeta, delta, h0, T = deg(30.0), deg(20.0), 0.02, 0.5
    a, b = -0.5, 1.0
    errs, fronts = [], []
    for N in (150, 300, 600, 1200):
        dx = (b - a) / N
        x = a + (np.arange(N) + 0.5) * dx
        s = KT1D(N, dx, g=G, zeta=zeta, law="coulomb", params=[math.tan(delta)], h_dry=1e-10)
        s.set_state(np.where(x < 0, h0, 0.0))
        s.advance(T)
        h, hu = s.get_state()
        assert h.min() >= 0.0
        he, ue, xf = coulomb_dambreak(x, T, h0, zeta, delta)
        errs.append(np.sum(np.abs(h - he)) * dx / (h0 * xf))
        fronts.append(x[h > 1e-6].max())
        # mass budget: the reservoir is infinite (mass enters through the rear boundary)
        assert abs(s.volume() - h0 * 0.5 + s.outflow_volume) < 1e-15
    order = l1_order(errs)
    assert np.all(order > 0.9), order
    assert errs[-1] < 1e-3
    assert np.all(np.diff(fronts) > 0) and abs(fronts[-1] - xf) < 0.1 * xf


def test_friction_is_a_vector_projection():
    """A uniform layer sliding at (u0, v0) on a horizontal bed with Coulomb friction
    decelerates at mu g along its own direction, |u|(t) = |u0| - mu g t, keeps its
    direction exactly and stops at t = |u0|/(mu g), then stays at exactly zero."""
    mu, u0, v0, H = 0.3, 0.3, 0.4, 5e-3
    s = KT2D(6, 6, 1e-2, 1e-2, g=G, zeta=0.0, law="coulomb", params=[mu])
    s.set_state(np.full((6, 6), H), np.full((6, 6), H * u0), np.full((6, 6), H * v0))
    s.advance(0.1)
    h, hu, hv = s.get_state()
    speed = math.hypot(u0, v0) - mu * G * 0.1
    assert np.allclose(hu / H, u0 / 0.5 * speed, rtol=1e-12, atol=0)
    assert np.allclose(hv / H, v0 / 0.5 * speed, rtol=1e-12, atol=0)
    assert np.allclose(hv / hu, v0 / u0, rtol=1e-14, atol=0)
    s.advance(0.5 / (mu * G) + 0.05)
    h, hu, hv = s.get_state()
    assert np.all(hu == 0.0) and np.all(hv == 0.0)
    s.advance(s.t + 0.2)
    assert np.all(s.get_state()[1] == 0.0) and np.array_equal(s.get_state()[0], h)


@pytest.mark.parametrize("direction", ["u(y)", "v(x)"])
def test_viscous_shear_mode_decays_at_analytic_rate(direction):
    """On a uniform frictionless layer a shear mode u = U cos(k y) (or v = V cos(k x))
    obeys u_t = (nu sqrt(H)/2) u_yy (ch. 3 eqs 2.3-2.4: the shear stress is
    nu h^{3/2} (u_y + v_x)/2), so its amplitude decays at nu sqrt(H) k^2/2.  The
    measured rate converges at the second order of the centred viscous
    discretisation (the tangential momentum carries no KT diffusion, see
    thesislib.numerics.core); on the finest grid the explicit viscous limit
    sets the step and the run stays stable."""
    H, nu, U, L = 5e-3, 2.8e-3, 0.05, 0.05
    k = math.pi / L
    rate = 0.5 * nu * math.sqrt(H) * k**2
    errs = []
    for N in (16, 32, 64):
        d = L / N
        z = (np.arange(N) + 0.5) * d
        mode = np.cos(k * z)
        if direction == "u(y)":
            s = KT2D(4, N, 1.0, d, g=G, nu=nu)
            s.set_state(np.full((4, N), H), np.tile(H * U * mode, (4, 1)))
        else:
            s = KT2D(N, 4, d, 1.0, g=G, nu=nu)
            s.set_state(np.full((N, 4), H), None, np.tile(H * U * mode[:, None], (1, 4)))
        s.advance(1.0)
        h, hu, hv = s.get_state()
        prof = hu[0] if direction == "u(y)" else hv[:, 0]
        amp = np.sum(prof / H * mode) / np.sum(mode**2)
        errs.append(abs(-math.log(amp / U) - rate) / rate)
        assert np.all(h == H)
    assert s.binding["viscous"] > 0.9 * s.nsteps
    assert np.all(l1_order(errs) > 1.9), errs
    assert errs[-1] < 5e-4


def test_parallel_and_serial_kernels_bit_for_bit():
    """The prange (any thread count) and serial variants give identical results."""
    m = SAND_TAKAGI2011.at_slope(40.0)
    h0 = _pile()
    runs = []
    nmax = numba.get_num_threads()
    for par, nt in ((True, nmax), (True, 1), (False, 1)):
        numba.set_num_threads(nt)
        try:
            s = KT2D(*h0.shape, 2.5e-3, 2.5e-3, zeta=m.zeta, g=m.g, nu=fr.nu(m), law="basal",
                     params=fr.friction_params(m))
            s.parallel = par
            s.set_state(h0)
            for _ in range(100):
                s.step()
            runs.append(s.get_state())
        finally:
            numba.set_num_threads(nmax)
    for r in runs[1:]:
        for a, b in zip(runs[0], r):
            assert np.array_equal(a, b)


def test_2d_channel_section_approaches_steady_bvp():
    """The steady leveed channel of thesislib.channel (ch. 3 eqs 3.5-3.8, Q_M = 85 g/s,
    sand at 32 deg), laid on a 2-D grid uniform in x with static levees (half as
    steep as the minimal levee of appendix B), is a steady state of the 2-D
    scheme up to discretisation error: after 5 s the cross-slope velocity differs
    from the BVP by an amount that falls under refinement to < 1 % of u_centre,
    the flux is kept to 0.5 %, and the levees stay exactly static."""
    from thesislib import channel as ch

    m = SAND_TAKAGI2011
    sol = ch.steady_channel(m, 0.085)
    lev = ch.minimal_levee(m, sol.H)
    devs = []
    for N in (60, 120, 240):
        Ly = 0.3
        dy = Ly / N
        y = -Ly / 2 + (np.arange(N) + 0.5) * dy
        s_out = np.abs(y) - sol.W / 2
        h = np.where(s_out <= 0, sol.H, np.interp(s_out / 2.0, lev.s, lev.h, right=0.0))
        u = np.where(s_out <= 0, np.interp(y, sol.y, sol.u), 0.0)
        K = KT2D(4, N, 0.01, dy, zeta=m.zeta, g=m.g, nu=fr.nu(m), law="basal", params=fr.friction_params(m))
        K.set_state(np.tile(h, (4, 1)), np.tile(h * u, (4, 1)))
        K.advance(5.0)
        h2, hu2, hv2 = K.get_state()
        u2 = np.where(h2[0] > 1e-5, hu2[0] / np.maximum(h2[0], 1e-30), 0.0)
        devs.append(np.abs(u2 - u).max() / sol.u_centre)
        levee = s_out > 2 * dy
        assert np.all(hu2[:, levee] == 0.0) and np.all(hv2 == 0.0)
    assert devs[0] > devs[1] > devs[2] and devs[2] < 0.01, devs
    assert abs(m.rho * np.sum(hu2[0]) * dy / 0.085 - 1.0) < 5e-3


# ---------------------------------------------------------------------------
# the chapter-3 model
def _small(**kw):
    base = dict(Lx=0.45, Ly=0.2, nx=90, ny=40, t_end=7.0, output_times=(1.0, 2.0, 3.0, 4.0, 6.0, 7.0),
                schedule=((0.0, 0.085), (3.0, 0.0)))
    base.update(kw)
    return av.Avalanche2DParams(**base)


@pytest.fixture(scope="module")
def small_run():
    return av.run(_small(), progress=False)


def test_mass_conserved_with_inflow_and_outflow(small_run):
    """Volume = inflow - outflow to round-off at every output; the flow leaves
    through the bottom; inflow = integral of Q_M(t)/rho (85 g/s for 3 s)."""
    r = small_run
    info = r["info"]
    assert info["outflow_volume"] > 0.0
    vin = 0.085 * 3.0 / SAND_TAKAGI2011.rho
    assert abs(info["inflow_volume"] / vin - 1.0) < 1e-12
    err = r["volume"] - r["inflow_volume"] + r["outflow_volume"]
    assert np.max(np.abs(err)) < 1e-13 * vin
    assert abs(info["final_volume"] - info["inflow_volume"] + info["outflow_volume"]) < 1e-13 * vin


def test_thickness_never_negative_and_finite(small_run):
    r = small_run
    assert np.all(np.isfinite(r["h"])) and np.all(np.isfinite(r["hu"])) and np.all(np.isfinite(r["hv"]))
    assert r["h"].min() >= 0.0 and r["final_h"].min() >= 0.0
    dry = r["final_h"] <= 1e-5
    assert np.all(r["final_hu"][dry] == 0.0) and np.all(r["final_hv"][dry] == 0.0)


def test_bit_for_bit_repeatable_any_thread_count(small_run, tmp_path):
    """Same result on a rerun, with one numba thread, and after checkpoint/restart."""
    p = _small()
    nmax = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        r1 = av.run(p, progress=False)
    finally:
        numba.set_num_threads(nmax)
    ck = tmp_path / "ck.npz"
    part = av.run(p, progress=False, checkpoint=ck, stop_after_steps=1500)
    assert part["interrupted"]
    r2 = av.run(p, progress=False, restart=ck, out=tmp_path / "run.npz")
    for k in ("h", "hu", "hv", "final_h", "final_hu", "final_hv", "volume"):
        assert np.array_equal(r1[k], small_run[k]), k
        assert np.array_equal(r2[k], small_run[k]), k
    back = av.load(tmp_path / "run.npz")
    assert back["info"]["params"]["nx"] == p.nx and back["info"]["nsteps"] == small_run["info"]["nsteps"]
    assert np.array_equal(back["h"], small_run["h"])


def test_deposit_comes_to_exact_rest_after_inflow_stops(small_run):
    """85 g/s for 3 s, then no inflow: the flow drains and stops; from t = 6 s on
    every cell has exactly zero momentum and the deposit does not change at all
    (no creep, no numerical mass diffusion between static cells)."""
    r = small_run
    i6, i7 = list(r["t"]).index(6.0), list(r["t"]).index(7.0)
    assert r["hu"][3].astype(bool).any()  # still flowing at t = 4 s
    for k in (i6, i7):
        assert np.all(r["hu"][k] == 0.0) and np.all(r["hv"][k] == 0.0)
    assert np.array_equal(r["h"][i6], r["h"][i7])
    assert r["volume"][i7] == r["volume"][i6] and r["volume"][i7] > 0.5 * r["inflow_volume"][i7]


def test_default_time_step_is_cfl(small_run):
    """Without the optional cap the step is set by CFL (apart from the few steps
    shortened to land on output and schedule times and the first inflow step)."""
    info = small_run["info"]
    assert info["binding"]["cap"] == 0
    assert info["binding"]["cfl"] > 0.9 * info["nsteps"]


def test_inflow_source_normalisation():
    """The discrete source integrates to Q = Q_M/rho exactly, and it converges to
    the analytic S~ (R^2 - r^2)^2 with S~ = 3 Q_M/(pi rho R^6) (eqs 4.6-4.9)."""
    R, x0, QM, rho = 0.025, 0.15, 0.085, 1500.0
    st = av.inflow_normalisation(QM, rho, R)
    prev = None
    for n in (40, 80, 160):
        d = 4 * R / n
        x = x0 - 2 * R + (np.arange(n) + 0.5) * d
        y = -2 * R + (np.arange(n) + 0.5) * d
        s = av.inflow_shape(x, y, x0, R) * (QM / rho)
        assert abs(s.sum() * d * d / (QM / rho) - 1.0) < 1e-12
        X, Y = np.meshgrid(x, y, indexing="ij")
        r2 = (X - x0) ** 2 + Y**2
        exact = np.where(r2 <= R * R, st * (R * R - r2) ** 2, 0.0)
        e = np.abs(s - exact).max() / exact.max()
        if prev is not None:
            assert e < prev
        prev = e
    assert prev < 0.02


def test_thesis_time_step_cap_is_an_option():
    p = _small(t_end=0.3, output_times=(), dt_max=1e-4)
    r = av.run(p, progress=False)
    assert r["info"]["dt_max"] <= 1e-4 and r["info"]["binding"]["cap"] > 0


@pytest.mark.parametrize(
    "kw, match",
    [
        (dict(nx=20, ny=40), "does not resolve the inflow circle"),
        (dict(cfl=0.0), "cfl must lie in"),
        (dict(cfl=0.6), "cfl must lie in"),
        (dict(material=SAND_TAKAGI2011.at_slope(28.0)), "zeta"),
        (dict(x0=0.01), "falls off the domain"),
        (dict(R=0.15), "falls off the domain"),
    ],
)
def test_value_errors(kw, match):
    with pytest.raises(ValueError, match=match):
        av.run(_small(**kw), progress=False)


def test_simulate_cli(tmp_path, capsys):
    """``thesislib simulate avalanche2d --config ... --run NAME --out F`` writes a
    self-describing result file with the run's parameters."""
    from thesislib import cli

    cfg = tmp_path / "c.yaml"
    cfg.write_text(
        "ch03:\n  simulations:\n    defaults: {material: sand, zeta_deg: 32.0, Lx: 0.3, Ly: 0.2, nx: 30, ny: 20}\n"
        "    runs:\n      tiny: {schedule_gs: [[0, 85]], t_end: 0.5, output_times: [0.25, 0.5]}\n"
    )
    out = tmp_path / "tiny.npz"
    assert cli.main(["simulate", "avalanche2d", "--config", str(cfg), "--run", "tiny", "--out", str(out),
                     "--no-progress"]) == 0
    d = av.load(out)
    assert d["h"].shape == (2, 30, 20) and list(d["t"]) == [0.25, 0.5]
    assert d["info"]["params"]["schedule"] == [[0.0, 0.085]] and d["info"]["params"]["name"] == "tiny"
    assert abs(d["volume"][-1] - 0.085 * 0.5 / 1500.0) < 1e-15
    # a user's error: one line on stderr, exit status 2 (thesislib.cli.main)
    assert cli.main(["simulate", "avalanche2d", "--config", str(cfg), "--run", "nope", "--out", str(out)]) == 2
    assert "not defined" in capsys.readouterr().err


# ---------------------------------------------------------------------------
# static levee flanks at, below and above the brink-of-yield slope of appendix B (B 4)
def _levee_section(f, dy, dx=1e-2, nx=4, plateau=0.02):
    """An x-uniform static levee on the 32 deg sand slope: a plateau of thickness
    H = 0.8 h_start (held: mu_start(H) > tan zeta) with flanks whose slope is f
    times the brink-of-yield slope dh/ds = sqrt(mu_start(h)^2 - tan^2 zeta) of
    (B 4) (thesislib.channel.minimal_levee stretched by 1/f), and a dry margin."""
    from thesislib.channel import minimal_levee

    m = SAND_TAKAGI2011
    H = 0.8 * fr.h_start(m)
    lev = minimal_levee(m, H, n=400)
    ny = int(math.ceil((plateau + 2 * lev.width / f) / dy)) + 12
    y = (np.arange(ny) + 0.5) * dy - 0.5 * ny * dy
    hy = np.interp(f * np.maximum(np.abs(y) - 0.5 * plateau, 0.0), lev.s, lev.h, right=0.0)
    h0 = np.tile(hy, (nx, 1))
    s = KT2D(nx, ny, dx, dy, zeta=m.zeta, g=m.g, nu=fr.nu(m), law="basal", params=fr.friction_params(m))
    s.set_state(h0)
    return s, h0, H


@pytest.mark.parametrize("dy", [8e-3, 4e-3, 2e-3])
def test_levee_flank_below_brink_slope_stays_exactly_static(dy):
    """Flanks at 0.9 x the (B 4) slope cannot yield: after a transient confined to the
    outermost wet cells (the thin partial cell at the toe), every cell holds exactly
    zero momentum and the thickness stays bit-for-bit constant for 3000 CFL steps."""
    s, h0, H = _levee_section(0.9, dy)
    for _ in range(300):
        s.step()
    h1, hu, hv = s.get_state()
    assert np.all(hu == 0.0) and np.all(hv == 0.0)
    wet = np.nonzero(h0[0] > 0)[0]
    changed = np.nonzero(np.any(h1 != h0, axis=0))[0]
    assert np.all((changed - wet.min() <= 2) | (wet.max() - changed <= 2))  # only the toe adjusted
    for _ in range(3000):
        s.step()
    h, hu, hv = s.get_state()
    assert s.binding["cfl"] == 3300
    assert np.all(hu == 0.0) and np.all(hv == 0.0)
    assert np.array_equal(h, h1)


@pytest.mark.parametrize("dy", [8e-3, 4e-3, 2e-3])
def test_levee_flank_above_brink_slope_fails(dy):
    """Control: flanks at 1.1 x the (B 4) slope yield; after 300 CFL steps every flank cell moves."""
    s, h0, H = _levee_section(1.1, dy)
    for _ in range(300):
        s.step()
    h, hu, hv = s.get_state()
    flank = (h0 > 0) & (h0 < H)
    assert np.all(((hu != 0) | (hv != 0))[flank])
    assert not np.array_equal(h, h0)
    assert abs(s.volume() - h0.sum() * s.dx * s.dy + s.outflow_volume) < 1e-15


def test_levee_flank_near_brink_slumps_and_stops():
    """Flanks at 0.97 x the (B 4) slope on the default cross-slope cell (dy = 4 mm): the
    discrete force exceeds the static friction by 0.4-1.5 % at the plateau kink and next to
    the toe, so a slump starts; it must relieve the slope and stop, every cell holding
    exactly zero momentum.  (Before the moving/held face treatment of numerics.core, two
    cells per row hovered at ~0.4 mm/s for ever, held by the KT diffusion at speed c.)"""
    s, h0, H = _levee_section(0.97, 4e-3)
    for _ in range(3000):
        s.step()
    h, hu, hv = s.get_state()
    assert np.all(hu == 0.0) and np.all(hv == 0.0)
    changed = np.any(h != h0, axis=0)
    assert changed[(h0[0] > 0) & (h0[0] < H)].sum() >= 8  # it did slump: flank cells away from the toe moved
    assert abs(s.volume() - h0.sum() * s.dx * s.dy + s.outflow_volume) < 1e-15
    for _ in range(1000):
        s.step()
    h2, hu2, hv2 = s.get_state()
    assert np.array_equal(h2, h) and np.all(hu2 == 0.0) and np.all(hv2 == 0.0)


def test_levee_flank_near_brink_fine_grid_comes_to_rest_to_round_off():
    """The same flank on dy = 2 mm: the slumping cells decelerate exponentially, as their
    driving force approaches the friction, down to the floating-point floor of the force
    balance (|u| ~ 1e-14 m/s), where the state freezes: the thickness stays bit-for-bit
    constant and nothing creeps."""
    s, h0, H = _levee_section(0.97, 2e-3)
    for _ in range(5000):
        s.step()
    h, hu, hv = s.get_state()
    wet = h > s.h_dry
    speed = np.hypot(hu[wet], hv[wet]) / h[wet]
    assert speed.max() < 1e-12
    for _ in range(1000):
        s.step()
    h2 = s.get_state()[0]
    assert np.array_equal(h2, h)


def test_face_diffusion_speeds():
    """The face rule of numerics.core.face_speeds: no mass diffusion between two cells at
    rest or dry; at the moving cell's own normal speed next to a held cell; between two
    slow moving cells (Fr < fr_slow) scaled by max(Fr)/fr_slow, continuous with the KT
    speed a at Fr = fr_slow and vanishing as the flow stops; the momentum diffusion always a."""
    from thesislib.numerics.core import ST_DRY, ST_HELD, ST_MOVING, face_speeds

    a, c, bs = 0.3, 0.2, 0.1
    on = (1.0, bs)  # the packed rules (held-face on, slow-face threshold bs)
    assert face_speeds(a, ST_HELD, ST_HELD, 0.0, 0.0, 0.0, 0.0, c, c, on) == (a, 0.0)
    assert face_speeds(a, ST_HELD, ST_DRY, 0.0, 0.0, 0.0, 0.0, c, 0.0, on) == (a, 0.0)
    assert face_speeds(a, ST_MOVING, ST_HELD, -2e-3, 0.0, 5e-6, 0.0, c, c, on) == (a, 2e-3)
    assert face_speeds(a, ST_MOVING, ST_DRY, 1e-3, 0.0, 1e-6, 0.0, c, 0.0, on) == (a, a)  # fronts: standard KT
    for fr_ in (0.05, 0.5):  # slow and fast pairs; u = Fr c, the other cell at half that Froude number
        u = fr_ * c
        am, ah = face_speeds(a, ST_MOVING, ST_MOVING, u, u / 2, u * u, u * u / 4, c, c, on)
        assert am == a and ah == pytest.approx(a * min(1.0, fr_ / bs), rel=1e-14)
    just_below = face_speeds(a, ST_MOVING, ST_MOVING, 0.0, 0.0, (bs * c * (1 - 1e-12)) ** 2, 0.0, c, c, on)[1]
    assert just_below == pytest.approx(a, rel=1e-11)  # continuous at Fr = fr_slow
    assert face_speeds(a, ST_MOVING, ST_MOVING, 0.0, 0.0, 1e-8, 1e-8, c, c, (1.0, 0.0)) == (a, a)  # rule off
    s = KT2D(4, 4, 0.01, 0.01, zeta=SAND_TAKAGI2011.zeta, g=SAND_TAKAGI2011.g, nu=0.0, law="basal",
             params=fr.friction_params(SAND_TAKAGI2011))
    # the velocity-weakening range 0 < Fr < beta*
    assert s.fr_slow == pytest.approx(SAND_TAKAGI2011.beta_star, rel=1e-15)
    assert KT2D(4, 4, 0.01, 0.01, zeta=0.5, g=9.81, nu=0.0, law="none").fr_slow == 0.0


def test_face_rule_switches():
    """The switches of numerics.core.face_speeds (packed by core.face_rules, set by
    Solver.set_face_rules): the held-face rule off gives the KT speed a on faces with no moving
    cell or a held one, the slow-face rule off gives a on slow faces, both off give the standard
    KT local speeds (a, a) on every kind of face; a non-boolean switch is refused in one line."""
    from thesislib.numerics.core import ST_DRY, ST_HELD, ST_MOVING, face_rules, face_speeds

    a, c, bs = 0.3, 0.2, 0.1
    u = 0.05 * c  # a slow moving cell (Fr = 0.05 < bs)
    faces = [(ST_HELD, ST_HELD, 0.0, 0.0, 0.0, 0.0, c, c), (ST_HELD, ST_DRY, 0.0, 0.0, 0.0, 0.0, c, 0.0),
             (ST_DRY, ST_DRY, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), (ST_MOVING, ST_HELD, -2e-3, 0.0, 4e-6, 0.0, c, c),
             (ST_MOVING, ST_DRY, 1e-3, 0.0, 1e-6, 0.0, c, 0.0), (ST_MOVING, ST_MOVING, u, u, u * u, u * u, c, c)]
    both = [face_speeds(a, *f, (1.0, bs)) for f in faces]
    assert [ah for _, ah in both] == [0.0, 0.0, 0.0, 2e-3, a, pytest.approx(a * 0.05 / bs, rel=1e-14)]
    held_off = [face_speeds(a, *f, (0.0, bs)) for f in faces]
    assert [ah for _, ah in held_off] == [a, a, a, a, a, pytest.approx(a * 0.05 / bs, rel=1e-14)]
    slow_off = [face_speeds(a, *f, (1.0, 0.0)) for f in faces]
    assert slow_off[:5] == both[:5] and slow_off[5] == (a, a)
    assert [face_speeds(a, *f, (0.0, 0.0)) for f in faces] == [(a, a)] * len(faces)  # standard KT
    assert all(am == a for am, _ in both + held_off + slow_off)  # momentum diffusion: always a
    assert face_rules() == (1.0, 0.0) and face_rules(True, True, bs) == (1.0, bs)
    assert face_rules(False, False, bs) == (0.0, 0.0) and face_rules(True, False, bs) == (1.0, 0.0)
    s = KT2D(4, 4, 0.01, 0.01, zeta=SAND_TAKAGI2011.zeta, g=SAND_TAKAGI2011.g, nu=0.0, law="basal",
             params=fr.friction_params(SAND_TAKAGI2011))
    assert s.face_rules == (1.0, s.fr_slow) and s.held_face and s.slow_face  # the defaults
    s.set_face_rules(held_face=False, slow_face=True)
    assert s.face_rules == (0.0, s.fr_slow) and not s.held_face
    with pytest.raises(ValueError, match="held_face .* must be true or false"):
        s.set_face_rules(held_face="no")
    with pytest.raises(ValueError, match="slow_face .* must be true or false"):
        face_rules(True, 1)


# ---------------------------------------------------------------------------
# the driver (thesislib.numerics.driver.Solver) and its point kernels
class _Decay:
    """A toy model on the driver, written as a contributor would: dq/dt = -k q in every cell
    (no fluxes), a boundary inflow rate ``r_in`` and an outflow rate sum(q) dx (stage state)."""

    @staticmethod
    def make(k, q0, dx=0.1, speed=2.0, r_in=3.0, **kw):
        from thesislib.numerics import Solver

        class Decay(Solver):
            def __init__(self):
                self._init_common(9.81, 0.0, 0.0, "none", None, 2.0, kw.get("cfl", 0.25), 1e-5, kw.get("dt_max"))
                self._init_grid((dx,), dx)
                self.q = np.array(q0, dtype=np.float64)
                self.shape = self.q.shape
                self.h = self.q  # volume() sums the interior of h
                self._q1 = np.zeros_like(self.q)
                self.set_source(None)
                self.calls = []

            @staticmethod
            def _interior(a):
                return a

            def _fields(self):
                return (self.q,)

            def _fields1(self):
                return (self._q1,)

            def _fill(self, U, t):
                self.calls.append(("fill", t))

            def _speeds(self):
                self.calls.append(("speeds",))
                return speed / dx, float(self.q.max())

            def _face_fluxes(self, U):
                self.calls.append(("fluxes",))
                return r_in, float(np.sum(U[0])) * dx

            def _stage_update(self, U0, U, a0, a1, dt, qsrc, Uout):
                self.calls.append(("update", a0, a1))
                Uout[0][...] = a0 * U0[0] + a1 * (U[0] + dt * (-k * U[0]))

            def _begin_step(self, dt):
                self.calls.append(("begin",))

            def _end_step(self, dt, s0, s1):
                self.calls.append(("end",))

        return Decay()


def test_driver_ssp_rk2_order_of_hooks_and_budget():
    """Heun's amplification factor 1 - k dt + (k dt)^2/2, the hook order of the contract, the
    CFL step cfl dx/a, and the outflow averaged over the two stages (dt/2 (S0 + S1))."""
    from thesislib.numerics import REASONS

    k, dx, a, cfl = 3.0, 0.1, 2.0, 0.25
    q0 = np.array([1.0, 2.0, 0.5])
    s = _Decay.make(k, q0, dx=dx, speed=a)
    dt = cfl * dx / a
    kd = k * dt
    R = 1.0 - kd + 0.5 * kd * kd
    out_expected = 0.0
    S = float(np.sum(q0)) * dx
    for n in range(1, 6):
        dtn, reason = s.step()
        assert dtn == pytest.approx(dt, rel=1e-15) and reason == "cfl"
        out_expected += 0.5 * dt * (S + S * (1.0 - kd))
        S *= R
        np.testing.assert_allclose(s.q, q0 * R**n, rtol=1e-14)
    assert s.t == pytest.approx(5 * dt, rel=1e-14) and s.nsteps == 5
    assert s.binding == {r: (5 if r == "cfl" else 0) for r in REASONS} and s.last_reason == "cfl"
    assert s.inflow_volume == pytest.approx(3.0 * 5 * dt, rel=1e-14)
    assert s.outflow_volume == pytest.approx(out_expected, rel=1e-14)
    t4 = 4 * dt
    # (the second "speeds": the stage-2 positivity check of the driver)
    assert s.calls[-10:] == [("fill", pytest.approx(t4)), ("speeds",), ("begin",), ("fluxes",), ("update", 0.0, 1.0),
                             ("fill", pytest.approx(t4 + dt)), ("speeds",), ("fluxes",), ("update", 0.5, 0.5),
                             ("end",)]


def test_driver_time_step_limits():
    """The step is the smallest of the limits; ties go to the earlier reason of REASONS."""
    s = _Decay.make(1.0, [1.0], dx=0.1, speed=2.0, dt_max=1e-3)  # cfl limit 0.25 * 0.1 / 2 = 0.0125
    assert s.step() == (pytest.approx(1e-3), "cap")
    assert s.step(dt_limit=2e-4) == (pytest.approx(2e-4), "event")
    s = _Decay.make(1.0, [1.0], dx=0.1, speed=2.0, dt_max=0.0125)
    assert s.step()[1] == "cfl"  # tie cfl = cap: cfl
    assert s.advance(0.05) == 3 and s.t == 0.05  # 0.0125 + 2 x 0.0125 + the shortened last step 0.0125


def test_every_solver_uses_the_one_driver():
    """KT1D, KT2D, KTRadial and the roll-wave solver inherit step/_choose_dt/advance unchanged."""
    from thesislib.models.cone import KTRadial as KTRadialCone
    from thesislib.models.rollwaves1d import RollWaveSolver
    from thesislib.numerics import KTRadial, Solver

    assert KTRadialCone is KTRadial
    for cls in (KT1D, KT2D, KTRadial, RollWaveSolver):
        assert issubclass(cls, Solver)
        for name in ("step", "_choose_dt", "advance", "state_dict", "load_state_dict"):
            if cls is RollWaveSolver and name in ("state_dict", "load_state_dict"):
                continue  # extends them with its own budgets
            assert getattr(cls, name) is getattr(Solver, name), (cls.__name__, name)


def test_project_cell_coulomb_and_basal():
    """One cell of the friction projection (ch. 3 eqs 2.5-2.6) against hand-computed numbers."""
    from thesislib.numerics.core import LAW_BASAL, LAW_COULOMB, LAW_NONE, project_cell
    from thesislib.numerics.options import pack_friction

    p = pack_friction("coulomb", [0.5])
    tau_gc = 0.01 * 9.81  # tau = 0.01 s, g cos(zeta) = 9.81
    # moving: |q*| = 0.05 > tau mu g cos h = 0.0981 * 0.5 * 0.01 = 4.905e-4
    f = 1.0 - 4.905e-4 / 0.05
    m, n = project_cell(LAW_COULOMB, p, tau_gc, 1e-5, 0.01, 0.03, 0.04, 0.05, 1.0, 0.3, False)
    assert (m, n) == (pytest.approx(0.03 * f, rel=1e-14), pytest.approx(0.04 * f, rel=1e-14))
    # held: |q*| = 4e-4 below the friction impulse: exactly at rest
    assert project_cell(LAW_COULOMB, p, tau_gc, 1e-5, 0.01, 4e-4, 0.0, 4e-4, 0.0, 0.3, True) == (0.0, 0.0)
    # at or below h_dry: no momentum, whatever the law
    assert project_cell(LAW_NONE, p, tau_gc, 1e-5, 1e-5, 0.03, 0.04, 0.05, 1.0, 0.3, False) == (0.0, 0.0)
    assert project_cell(LAW_NONE, p, tau_gc, 1e-5, 2e-5, 0.03, 0.04, 0.05, 1.0, 0.3, False) == (0.03, 0.04)
    # basal law, cell at rest: mu = mu_start(h) = mu3 + (mu2 - mu1)/(1 + h/L) (ch. 3 eq. 2.11)
    M = SAND_TAKAGI2011
    pb = pack_friction("basal", fr.friction_params(M))
    h = 2e-3
    mu_s = math.tan(M.zeta3) + (M.mu2 - M.mu1) / (1.0 + h / M.L)
    q = 2.0 * tau_gc * mu_s * h
    m, n = project_cell(LAW_BASAL, pb, tau_gc, 1e-5, h, q, 0.0, q, 0.0, 0.1, True)
    assert m == pytest.approx(0.5 * q, rel=1e-13) and n == 0.0
    # basal law, moving at Fr = speed/c = 2 >= beta*: mu_D(h, Fr) = mu1 + (mu2 - mu1)/(1 + h beta/(L (Fr + Gamma)))
    Fr = 2.0
    assert Fr >= M.beta_star
    mu_d = M.mu1 + (M.mu2 - M.mu1) / (1.0 + h * M.beta / (M.L * (Fr + M.Gamma)))
    m, n = project_cell(LAW_BASAL, pb, tau_gc, 1e-5, h, q, 0.0, q, 0.2, 0.1, False)
    assert m == pytest.approx(q * (1.0 - tau_gc * mu_d * h / q), rel=1e-13)


def test_ssp_combine():
    from thesislib.numerics.core import ssp_combine

    assert ssp_combine(0.0, 7.0, 1.0, 2.0, 0.5, 4.0) == 4.0  # first stage: q + dt L
    assert ssp_combine(0.5, 1.0, 0.5, 2.0, 0.5, 4.0) == 2.5  # second: (q0 + q + dt L)/2


def test_packed_friction_indices():
    """The named indices P_* address the fields that friction_params packs."""
    M = SAND_TAKAGI2011
    p = fr.friction_params(M)
    assert p.size == fr.N_PARAMS
    expect = {fr.P_MU1: M.mu1, fr.P_MU2: M.mu2, fr.P_MU3: math.tan(M.zeta3), fr.P_BETA: M.beta, fr.P_L: M.L,
              fr.P_GAMMA: M.Gamma, fr.P_BETA_STAR: M.beta_star, fr.P_KAPPA: M.kappa}
    assert sorted(expect) == list(range(fr.N_PARAMS))
    for i, v in expect.items():
        assert p[i] == v


@pytest.mark.parametrize("law, params, match", [
    ("basal", None, "needs params"),
    ("coulomb", [-0.1], "tan\\(delta\\)"),
    ("basal", fr.friction_params(bidisperse_mixture(0.5)), "static law"),
    ("basal", np.zeros(9), "at most 8"),
])
def test_pack_friction_errors(law, params, match):
    from thesislib.numerics.options import pack_friction

    with pytest.raises(ValueError, match=match):
        pack_friction(law, params)
    with pytest.raises(ValueError, match=match):
        KT1D(4, 1e-2, law=law, params=params)


def test_radial_solver_has_no_mass_source():
    from thesislib.numerics import KTRadial

    with pytest.raises(ValueError, match="set_gate"):
        KTRadial(8, 1e-3, 0.05).set_source(np.ones(8))


def _minmod3_definition(a, b, c):
    """The generalised minmod of Kurganov & Tadmor (2000, eq. 2.6), written from its definition:
    min(a, b, c) when all three are > 0, max(a, b, c) when all three are < 0, else 0."""
    if a > 0 and b > 0 and c > 0:
        return min(a, b, c)
    if a < 0 and b < 0 and c < 0:
        return max(a, b, c)
    return 0.0


def test_minmod3_is_the_definition_bit_for_bit():
    """core.minmod3 (written as selects, numba) against the definition, bit for bit, on random
    triples with ties, signed zeros and mixed signs."""
    from thesislib.numerics.core import minmod3

    @numba.njit
    def many(A, B, C, out):
        for k in range(A.size):
            out[k] = minmod3(A[k], B[k], C[k])

    rng = np.random.default_rng(3)
    pool = np.array([0.0, -0.0, 1.0, -1.0, 2.5, -2.5, 1e-300, -1e-300, 5e-324, 3.0])
    A, B, C = (np.concatenate([rng.normal(size=4000), rng.choice(pool, 4000)]) for _ in range(3))
    out = np.empty(A.size)
    many(A, B, C, out)
    ref = np.array([_minmod3_definition(a, b, c) for a, b, c in zip(A, B, C)])
    assert out.tobytes() == ref.tobytes()  # the same bits, +0.0 where the slope vanishes
    assert np.count_nonzero(ref) > 1000 and np.count_nonzero(ref == 0) > 1000  # both branches exercised


def test_face_fluxes_slopes_once_equal_slopes_per_face():
    """kt2d computes each cell's limited slopes once per direction (carried from row to row and
    along a row); the fluxes equal those of a plain per-face evaluation (every face reconstructing
    both its cells, written here from KT 2000 eq. 2.6 with the module's point kernels), bit for bit."""
    from thesislib.numerics import core, kt2d

    @numba.njit
    def per_face(h, u, v, c, h15, st, rules, theta, half_gc, nu, dx, dy, FXh, FXm, FXn, FYh, FYm, FYn):
        NX, NY = h.shape
        G = 2
        for i in range(1, NX - 2):
            for j in range(G, NY - G):
                h0, h1, u0, u1, v0, v1 = h[i, j], h[i + 1, j], u[i, j], u[i + 1, j], v[i, j], v[i + 1, j]
                hL = h0 + 0.5 * core.limited_slope(h[i - 1, j], h0, h1, theta)
                uL = u0 + 0.5 * core.limited_slope(u[i - 1, j], u0, u1, theta)
                vL = v0 + 0.5 * core.limited_slope(v[i - 1, j], v0, v1, theta)
                hR = h1 - 0.5 * core.limited_slope(h0, h1, h[i + 2, j], theta)
                uR = u1 - 0.5 * core.limited_slope(u0, u1, u[i + 2, j], theta)
                vR = v1 - 0.5 * core.limited_slope(v0, v1, v[i + 2, j], theta)
                aL = abs(u0) + c[i, j]
                aR = abs(u1) + c[i + 1, j]
                am, ah = core.face_speeds(aL if aL > aR else aR, st[i, j], st[i + 1, j], u0, u1,
                                          u0 * u0 + v0 * v0, u1 * u1 + v1 * v1, c[i, j], c[i + 1, j], rules)
                fh, fm, fn = core.kt_flux(hL, uL, vL, hR, uR, vR, am, ah, half_gc)
                cf = nu * core.face_coef(h15[i, j], h15[i + 1, j])
                uy = (u[i, j + 1] - u[i, j - 1] + u[i + 1, j + 1] - u[i + 1, j - 1]) * (0.25 / dy)
                FXh[i - 1, j - G] = fh
                FXm[i - 1, j - G] = fm - cf * ((u1 - u0) * (1.0 / dx))
                FXn[i - 1, j - G] = fn - cf * 0.5 * (uy + (v1 - v0) * (1.0 / dx))
        for i in range(G, NX - G):
            for j in range(1, NY - G):
                h0, h1, u0, u1, v0, v1 = h[i, j], h[i, j + 1], u[i, j], u[i, j + 1], v[i, j], v[i, j + 1]
                hL = h0 + 0.5 * core.limited_slope(h[i, j - 1], h0, h1, theta)
                uL = u0 + 0.5 * core.limited_slope(u[i, j - 1], u0, u1, theta)
                vL = v0 + 0.5 * core.limited_slope(v[i, j - 1], v0, v1, theta)
                hR = h1 - 0.5 * core.limited_slope(h0, h1, h[i, j + 2], theta)
                uR = u1 - 0.5 * core.limited_slope(u0, u1, u[i, j + 2], theta)
                vR = v1 - 0.5 * core.limited_slope(v0, v1, v[i, j + 2], theta)
                aL = abs(v0) + c[i, j]
                aR = abs(v1) + c[i, j + 1]
                am, ah = core.face_speeds(aL if aL > aR else aR, st[i, j], st[i, j + 1], v0, v1,
                                          u0 * u0 + v0 * v0, u1 * u1 + v1 * v1, c[i, j], c[i, j + 1], rules)
                fh, fn, fm = core.kt_flux(hL, vL, uL, hR, vR, uR, am, ah, half_gc)
                cf = nu * core.face_coef(h15[i, j], h15[i, j + 1])
                vx = (v[i + 1, j] - v[i - 1, j] + v[i + 1, j + 1] - v[i - 1, j + 1]) * (0.25 / dx)
                FYh[i - G, j - 1] = fh
                FYn[i - G, j - 1] = fn - cf * ((v1 - v0) * (1.0 / dy))
                FYm[i - G, j - 1] = fm - cf * 0.5 * ((u1 - u0) * (1.0 / dy) + vx)

    m = SAND_TAKAGI2011.at_slope(40.0)
    nx, ny = 37, 29  # more rows than kt2d.FLUX_CHUNK: chunks start afresh
    s = KT2D(nx, ny, 2.5e-3, 2.5e-3, zeta=m.zeta, g=m.g, nu=fr.nu(m), law="basal", params=fr.friction_params(m))
    s.set_state(_pile(nx, ny))
    for _ in range(40):  # a spreading pile: moving, held and dry cells, fronts
        s.step()
    U = s._fields()
    s._fill(U, s.t)
    w = s.w
    args = (U[0], w["u"], w["v"], w["c"], w["h15"], w["st"], s.face_rules, s.theta, s.half_gc, s.nu, s.dx, s.dy)
    names = ("FXh", "FXm", "FXn", "FYh", "FYm", "FYn")
    ref = [np.full_like(w[k], np.nan) for k in names]
    per_face(*args, *ref)
    assert np.count_nonzero(ref[1]) > 100 and np.count_nonzero(w["st"] == core.ST_HELD) > 0
    for kernel in (kt2d.face_fluxes, kt2d.face_fluxes_serial):
        got = [np.full_like(w[k], np.nan) for k in names]
        kernel(nx + 2, *args, *got)
        for k, a, b in zip(names, ref, got):
            assert a.tobytes() == b.tobytes(), k


def _maxima_in_cell_order(h, m, i0, i1, h_dry, sqrt_gc):
    """(max |u| + c, max |u|, max h) over cells i0..i1-1, folded in order from +0.0 with plain
    comparisons, u = m (1/h) above h_dry (else 0), c = sqrt_gc sqrt(h) (Python floats: IEEE doubles)."""
    ax = um = hm = 0.0
    for i in range(i0, i1):
        hh, mm = float(h[i]), float(m[i])
        inv = 1.0 / hh if hh > h_dry else 0.0
        au = abs(mm * inv)
        sx = au + sqrt_gc * math.sqrt(hh if hh > 0.0 else 0.0)
        ax = sx if sx > ax else ax
        um = au if au > um else um
        hm = hh if hh > hm else hm
    return np.array([ax, um, hm])


@pytest.mark.parametrize("n", [1, 3, 4, 255, 256, 257, 1031, 6000])
def test_maxima_range_equal_a_fold_in_cell_order(n):
    """kt1d.maxima_range (blocks, scratch rows, four accumulators) and maxima_parallel (any split) give
    the bits of one fold in cell order: dry cells with momentum, signed zeros, negative velocities."""
    from thesislib.numerics import kt1d

    rng = np.random.default_rng(n)
    h_dry, sqrt_gc = 1e-5, 3.1
    N = n + 4
    h = 3e-3 * rng.random(N) ** 2
    h[rng.random(N) < 0.2] = 0.0
    h[rng.random(N) < 0.1] = 0.5 * h_dry  # dry, with momentum: u = 0 there
    m = h * rng.normal(0.0, 0.4, N)
    m[rng.random(N) < 0.1] = -0.0
    for arrays in ((h, m), (np.zeros(N), np.zeros(N))):
        ref = _maxima_in_cell_order(*arrays, 2, N - 2, h_dry, sqrt_gc)
        out = np.full(3, np.nan)
        kt1d.maxima(*arrays, h_dry, sqrt_gc, out)
        assert out.tobytes() == ref.tobytes()
        for nch in (1, 2, 3, 7):
            out = np.full(3, np.nan)
            kt1d.maxima_parallel(*arrays, h_dry, sqrt_gc, out, nch)
            assert out.tobytes() == ref.tobytes()
    assert ref.tobytes() == np.zeros(3).tobytes()  # the all-dry case: +0.0, not -0.0


@pytest.mark.parametrize("shape", [(3, 1), (5, 7), (9, 300)])
def test_kt2d_row_maxima_equal_a_fold_in_cell_order(shape):
    """kt2d.primitives (four accumulators per row maximum) gives per interior row the bits of one fold in
    cell order of |u| + c, |v| + c and h, zeros in the ghost rows, and the primitives of each cell."""
    from thesislib.numerics import kt2d

    rng = np.random.default_rng(shape[1])
    h_dry, sqrt_gc = 1e-5, 3.1
    P = (shape[0] + 4, shape[1] + 4)
    h = 3e-3 * rng.random(P) ** 2
    h[rng.random(P) < 0.2] = 0.0
    h[rng.random(P) < 0.1] = 0.5 * h_dry
    m = h * rng.normal(0.0, 0.4, P)
    n = h * rng.normal(0.0, 0.2, P)
    m[rng.random(P) < 0.1] = -0.0
    for kern in (kt2d.primitives, kt2d.primitives_serial):
        w = [np.full(P, np.nan) for _ in range(5)] + [np.full((P[0], 3), np.nan)]
        kern(P[0], h, m, n, h_dry, sqrt_gc, *w)
        u, v, c, h15, st, rowmax = w
        for i in range(P[0]):
            ax = ay = hm = 0.0
            for j in range(P[1]):
                hh = float(h[i, j])
                inv = 1.0 / hh if hh > h_dry else 0.0
                sq = math.sqrt(hh if hh > 0.0 else 0.0)
                uu, vv, cc = float(m[i, j]) * inv, float(n[i, j]) * inv, sqrt_gc * sq
                assert (u[i, j], v[i, j], c[i, j], h15[i, j]) == (uu, vv, cc, hh * sq)
                if 2 <= i < P[0] - 2 and 2 <= j < P[1] - 2:
                    sx, sy = abs(uu) + cc, abs(vv) + cc
                    ax = sx if sx > ax else ax
                    ay = sy if sy > ay else ay
                    hm = hh if hh > hm else hm
            assert rowmax[i].tobytes() == np.array([ax, ay, hm]).tobytes()
