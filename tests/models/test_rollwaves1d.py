"""Tests of the chapter-5 1-D roll-wave model (thesislib.models.rollwaves1d).

Reference values come from the flow rule of thesislib.friction (steady uniform
flow), exact conservation (budgets through x = 0 and x = Lx), the structure of
the transport equation (3.7) (A = 0: passive advection; pure phases stay pure),
the linear velocity profile (3.5) (surface speed (1 + A) u), the inviscid
travelling waves of thesislib.rollwaves (same mean flux and wavelength), and the
kinematics of a periodic inflow (one wave per forcing period).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import thesislib.rollwaves as rw
from thesislib import friction as fr
from thesislib.models import rollwaves1d as rw1


def _solver(**kw):
    base = dict(nx=200, Lx=0.5, perturbation="none", t_end=1.0)
    base.update(kw)
    return rw1.RollWaveSolver(rw1.RollWaves1DParams(**base))


def test_uniform_steady_flow_stays_uniform_bit_for_bit():
    """The steady uniform inflow h0 = 2 mm, phi0 = 0.8 of the thesis runs (6.1)-(6.2) without
    perturbation: h, hu and phi stay exactly (bit for bit) at their initial values for 2000
    steps, with segregation (A = 0.5) and the viscous term on.  The face fluxes of a uniform
    state cancel exactly for any mixture; bit-for-bit steadiness of hu also needs the flow-rule
    velocity to be a floating-point fixed point of the friction projection, which it is for
    this mixture (for phi0 = 0.4 it moves by one ulp: next test)."""
    s = _solver(phi0=0.8, A=0.5)
    h0, u0 = s.h_in0, s.u_in
    assert u0 == pytest.approx(float(fr.u_steady(s.run_params.material, 2e-3)), rel=0, abs=0)
    for _ in range(2000):
        s.step()
    st = s.full_state()
    assert np.all(st["h"] == h0)
    assert np.all(st["hu"] == h0 * u0)
    assert np.all(st["phi"] == 0.8)


def test_uniform_steady_flow_other_mixture_to_round_off():
    """phi0 = 0.4: the friction balance of the flow-rule velocity holds to round-off (the
    projection may move hu by one ulp), so the state stays uniform to 1e-12."""
    s = _solver(phi0=0.4, A=0.1)
    h0, u0 = s.h_in0, s.u_in
    for _ in range(2000):
        s.step()
    st = s.full_state()
    assert np.max(np.abs(st["h"] / h0 - 1)) < 1e-12
    assert np.max(np.abs(st["hu"] / (h0 * u0) - 1)) < 1e-12
    assert np.max(np.abs(st["phi"] - 0.4)) < 1e-12


@pytest.fixture(scope="module")
def wavy_run():
    """Perturbed inflow (delta = h0/10 so that waves form on a short domain), strong shear
    A = 1, tracer region and particles from t = 1 s; float64 frames."""
    p = rw1.RollWaves1DParams(nx=400, Lx=1.5, A=1.0, delta_rel=0.1, frequency=3.0, t_end=5.0,
                              output_times=tuple(np.arange(1.0, 5.01, 0.5)), tracer_t=1.0, tracer_x=(0.3, 0.5),
                              particles_x=(0.1,), probes=(1.0,), output_dtype="float64")
    return p, rw1.run(p, progress=False)


def test_mass_small_large_red_volumes_conserved(wavy_run):
    """Bulk, small-particle, large-particle and red-tracer volumes: final = initial + inflow -
    outflow to round-off (relative to the volume that passed through)."""
    p, r = wavy_run
    i = r["info"]
    v0, v, b = i["initial_volumes"], i["final_volumes"], i["budget"]
    scale = b["in_h"]
    assert scale > v0["h"]  # more than a domain volume passed through
    assert abs(v["h"] - (v0["h"] + b["in_h"] - b["out_h"])) < 1e-13 * scale
    assert abs(v["small"] - (v0["small"] + b["in_s"] - b["out_s"])) < 1e-13 * scale
    large0 = v0["h"] - v0["small"]
    assert abs(v["large"] - (large0 + (b["in_h"] - b["in_s"]) - (b["out_h"] - b["out_s"]))) < 1e-13 * scale
    # red particles: the tracer region's initial red volume, no red inflow (phi_R(0, t) = 1)
    F = r["frames"]
    k = int(np.argmin(np.abs(r["t"] - p.tracer_t)))
    red0 = float(np.sum(F[k, 0] * (1 - F[k, 3]))) * p.dx
    assert red0 > 0 and b["in_r"] == 0.0
    assert abs(v["red"] - (red0 - b["out_r"])) < 1e-13 * scale


def test_phi_bounded_and_segregated(wavy_run):
    """phi and phi_R stay in [0, 1] by the scheme itself (the kernel's safeguard clip is never
    used); the waves are strong enough for the small-particle concentration to come within 1 %
    of the pure phase phi = 1 (full internal shocks at A = 1)."""
    p, r = wavy_run
    assert r["info"]["phi_clipped_cells"] == 0
    F = r["frames"]
    assert F[:, 0].max() > 1.5 * p.h0  # roll waves formed
    for j in (2, 3):
        assert F[:, j].min() >= 0.0 and F[:, j].max() <= 1.0
    assert F[:, 2].max() > 0.99


def test_no_segregation_is_passive_advection():
    """A = 0: the concentration obeys (h phi)_t + (h u phi)_x = 0, so a uniform phi stays
    exactly uniform while h and u form roll waves."""
    p = rw1.RollWaves1DParams(nx=300, Lx=1.5, A=0.0, phi0=0.8, delta_rel=0.1, frequency=3.0, t_end=4.0,
                              output_times=(2.0, 4.0), output_dtype="float64")
    r = rw1.run(p, progress=False)
    F = r["frames"]
    assert F[-1, 0].max() > 1.5 * p.h0
    assert np.all(F[:, 2] == 0.8)


@pytest.mark.parametrize("flux, ratio", [("quadratic", 1.3), ("bagnold", 5.0 / 3.0)])
def test_surface_particles_move_at_surface_velocity(flux, ratio):
    """In the steady uniform flow a surface particle moves at u_s = (1 + A) u0 (3.5 at z = h, 6.5;
    A = 0.3), or 5/3 u0 for the Bagnold profile (thesislib.profiles.BAGNOLD_SURFACE_RATIO)."""
    s = _solver(A=0.3, flux=flux)
    s.start_tracer(0.1, 0.2)
    t = 0.0
    for _ in range(200):
        dt, _ = s.step()
        t += dt
    us = ratio * s.u_in
    assert s.xp == pytest.approx([0.1 + us * t, 0.2 + us * t], rel=1e-12)


def test_bagnold_flux_conserves_and_stays_bounded():
    """The Bagnold segregation flux G = (2/3)(1 - phi)(1 - (1 - phi)^{3/2}): small-particle volume
    conserved to round-off, phi in [0, 1] without the safeguard clip, and large grains
    concentrated at the wave crests (phi lowest where h is largest)."""
    p = rw1.RollWaves1DParams(nx=300, Lx=1.5, flux="bagnold", delta_rel=0.1, frequency=3.0, t_end=4.0,
                              output_times=(4.0,), output_dtype="float64")
    r = rw1.run(p, progress=False)
    i = r["info"]
    v0, v, b = i["initial_volumes"], i["final_volumes"], i["budget"]
    assert abs(v["small"] - (v0["small"] + b["in_s"] - b["out_s"])) < 1e-13 * b["in_h"]
    assert i["phi_clipped_cells"] == 0
    h, phi = r["frames"][-1, 0], r["frames"][-1, 2]
    assert 0.0 <= phi.min() and phi.max() <= 1.0
    assert h.max() > 1.5 * p.h0
    assert phi[np.argmax(h)] < p.phi0


def _speed_error(nx):
    Lx, te = 4.0, 12.0
    p = rw1.RollWaves1DParams(nx=nx, Lx=Lx, A=0.1, t_end=te,
                              output_times=tuple(np.round(np.arange(te - 2, te + 1e-9, 0.02), 6)))
    r = rw1.run(p, progress=False)
    x, F = r["x"], r["frames"][:, 0].astype(np.float64)
    v = rw1.wave_speed_from_frames(x, r["t"], F, (Lx - 1.0, Lx - 0.2))
    lam = float(np.median([rw1.last_wave(x, F[k], Lx - 0.2)[2] for k in range(len(r["t"]))]))
    w = rw.wave_at_wavelength(p.material, p.h0, lam)
    return v, lam, w


def test_roll_waves_approach_inviscid_travelling_wave():
    """f = 2 Hz inflow on a 4 m chute: near the end the waves travel at the speed of the
    inviscid travelling wave (4.14) with the inflow flux (4.23) and the measured wavelength,
    and the error falls under refinement.  Grid refinement (report): relative speed error
    -1.37 % (dx = 8 mm), -0.83 % (4 mm), -0.48 % (2 mm), i.e. about dx^0.8 towards < 0.1 %;
    the 1.2 % bound at dx = 4 mm covers the measured -0.83 %.  Kinematics: one wave per
    forcing period, wavelength/speed = 1/f."""
    v1, lam1, w1 = _speed_error(500)
    v2, lam2, w2 = _speed_error(1000)
    assert v1.size >= 3 and v2.size >= 3
    e1 = v1.mean() / w1.speed - 1
    e2 = v2.mean() / w2.speed - 1
    assert abs(e2) < 0.012
    assert abs(e2) < abs(e1)
    assert lam2 / v2.mean() == pytest.approx(0.5, rel=0.01)
    assert np.std(v2) / v2.mean() < 0.01  # a regular train: all fronts at the same speed


def test_checkpoint_restart_bit_for_bit(tmp_path):
    p = rw1.RollWaves1DParams(nx=300, Lx=1.5, A=0.5, delta_rel=0.05, t_end=1.5, output_times=(0.5, 1.0, 1.5),
                              tracer_t=0.4, tracer_x=(0.2, 0.3), particles_x=(0.05,), probes=(1.0,),
                              spacetime_start=0.2, spacetime_every=0.1, spacetime_x=(0.5, 1.5), spacetime_stride=2)
    full = rw1.run(p, progress=False)
    ck = tmp_path / "ck.npz"
    part = rw1.run(p, progress=False, checkpoint=ck, stop_after_steps=700)
    assert part["interrupted"]
    rest = rw1.run(p, progress=False, restart=ck)
    for k in ("frames", "particles", "st_frames", "st_t", "st_particles", "probe_v", "budget_rows", "final_h",
              "final_hu", "final_phi", "final_phiR", "final_particles"):
        np.testing.assert_array_equal(full[k], rest[k], err_msg=k)
    assert full["info"]["budget"] == rest["info"]["budget"]
    # the result file round-trips
    out = tmp_path / "r.nc"
    rw1.run(p, out=out, progress=False)
    d = rw1.load(out)
    assert d["info"]["params"] == p.to_json()
    np.testing.assert_array_equal(d["frames"], full["frames"])


@pytest.mark.parametrize(
    "kw, word",
    [
        (dict(phi0=1.2), "phi0"),
        (dict(phi0=-0.1), "phi0"),
        (dict(A=1.5), "A"),
        (dict(A=-0.1), "A"),
        (dict(nx=50), "too coarse"),
        (dict(perturbation="random", random_fmax=5.0, nx=200), "too coarse"),
        (dict(nu=-1e-3), "nu"),
        (dict(flux="cubic"), "flux"),
        (dict(perturbation="square"), "perturbation"),
        (dict(zeta_deg=35.0), "zeta"),
    ],
)
def test_bad_input_raises(kw, word):
    with pytest.raises(ValueError, match=word):
        rw1.RollWaves1DParams(**kw).validate()


def test_from_dict_rejects_unknown_keys():
    with pytest.raises(ValueError, match="unknown"):
        rw1.RollWaves1DParams.from_dict({"phi_0": 0.8})
    p = rw1.RollWaves1DParams.from_dict({"phi0": 0.4, "probes": [3.25], "tracer_x": [0.2, 0.4]})
    assert p.probes == (3.25,) and p.tracer_x == (0.2, 0.4)


def test_random_perturbation_bounded_and_reproducible():
    p = rw1.RollWaves1DParams(perturbation="random", random_seed=3)
    f = p.perturbation_function()
    t = np.linspace(0, 20, 4001)
    h1 = np.array([f(a) for a in t])
    assert np.max(np.abs(h1)) <= 1.0 and np.std(h1) > 0.1
    g = rw1.RollWaves1DParams(perturbation="random", random_seed=3).perturbation_function()
    assert all(f(a) == g(a) for a in t[:50])
    tab = p.random_modes_table()
    assert np.all((tab[:, 0] >= p.random_fmin) & (tab[:, 0] <= p.random_fmax))
    assert math.isclose(tab[:, 1].sum(), 1.0)


def _developing_train(nx, parallel, chunks=None, threads=None, steps=120, coupling="effective"):
    """A perturbed roll-wave train with the tracer on from step 40 (strong shear A = 1, so phi moves);
    ``coupling``: that of the friction (``"local"``: one packed friction row per cell)."""
    import numba

    old = numba.get_num_threads()
    if threads is not None:
        numba.set_num_threads(threads)
    try:
        s = rw1.RollWaveSolver(rw1.RollWaves1DParams(nx=nx, Lx=1.5, A=1.0, delta_rel=0.1, frequency=3.0, t_end=1.0,
                                                         coupling=coupling))
        s.parallel, s.chunks = parallel, chunks
        for k in range(steps):
            if k == 40:
                s.start_tracer(0.3, 0.5)
            s.step()
    finally:
        numba.set_num_threads(old)
    return s


@pytest.mark.parametrize("coupling", ["effective", "local"])
def test_blocked_stage_equals_the_separate_kernels(coupling):
    """kt1d_scalars.stage (blocks of BLOCK cells, several blocks and a partial one here; loop after loop
    over each block, the bulk loop with the dynamic law a compile-time constant) gives, bit for
    bit, what the separate kernels give: kt1d.primitives, kt1d.face_fluxes, scalar_fluxes,
    scalar_update and kt1d.update, in that order (the model before the blocked pass); with one
    friction row per cell too (the local coupling)."""
    from thesislib.numerics import kt1d
    from thesislib.numerics import kt1d_scalars as ks

    nx = 2 * ks.BLOCK + 277
    s = _developing_train(nx, parallel=False, steps=60, coupling=coupling)
    assert s.p.ndim == (2 if coupling == "local" else 1)
    assert s.tracer_on and np.ptp(s.phiR[2:-2]) > 0.1 and np.ptp(s.m[2:-2]) > 0
    U = s._fields()
    s._fill(U, s.t)
    dt = 0.5 * s.cfl / s._speeds()[0]
    for a0, a1 in ((0.0, 1.0), (0.5, 0.5)):
        got = [np.full_like(a, np.nan) for a in U]
        s._stage(U, U, a0, a1, dt, 0.0, got)
        w = kt1d.alloc(nx)
        kt1d.primitives(U[0], U[1], s.h_dry, s.sqrt_gc, w["u"], w["c"], w["h15"], w["st"], w["rowmax"])
        kt1d.face_fluxes(U[0], w["u"], w["c"], w["h15"], w["st"], s.face_rules, s.theta, s.half_gc, s.nu, s.dx,
                         w["Fh"], w["Fm"])
        want = [np.full_like(a, np.nan) for a in U]
        Fp, FpR = np.zeros(nx + 1), np.zeros(nx + 1)
        ks.scalar_fluxes(U[2], w["Fh"], s.theta, s.kind, s.A, Fp)
        ks.scalar_fluxes(U[3], w["Fh"], s.theta, s.kind, s.A, FpR)
        ks.scalar_update(U[0], U[2], U[0], U[2], w["Fh"], Fp, a0, a1, dt, s.dx, s.h_dry, want[2])
        ks.scalar_update(U[0], U[3], U[0], U[3], w["Fh"], FpR, a0, a1, dt, s.dx, s.h_dry, want[3])
        kt1d.update(U[0], U[1], U[0], U[1], w["u"], w["c"], w["Fh"], w["Fm"], s.src, 0.0, a0, a1, dt, s.dx,
                    s.g_sin, s.gc, s.h_dry, s.law, s.p, want[0], want[1])
        for g, wv in zip(got, want):
            assert np.array_equal(g[2:-2], wv[2:-2])
        assert tuple(s.ws["bnd"]) == (Fp[0], Fp[-1], FpR[0], FpR[-1], w["Fh"][0], w["Fh"][-1])


def test_parallel_kernels_do_not_depend_on_the_thread_count():
    """The parallel kernels (thesis grid: nx >= PARALLEL_MIN_CELLS) give the serial result bit for bit,
    for any split of the grid into chunks and with 1 or 2 numba threads."""
    import numba

    nx = 3 * 512 + 101
    ref = _developing_train(nx, parallel=False)
    # the split into chunks is the kernels' argument, so it is tested on one thread too (cheap on a loaded machine)
    runs = [_developing_train(nx, parallel=True, chunks=k, threads=1) for k in (1, 2, 3, 5)]
    if numba.config.NUMBA_NUM_THREADS >= 2:
        runs.append(_developing_train(nx, parallel=True, threads=2))
    a = ref.full_state()
    assert a["xp"].size == 2 and np.ptp(a["phiR"]) > 0.1
    for s in runs:
        b = s.full_state()
        assert all(np.array_equal(a[k], b[k]) for k in a)
        assert s.budget == ref.budget and s.clipped == ref.clipped and s.t == ref.t and s.binding == ref.binding
