"""The "local" coupling of the chapter-5 roll-wave model (issue 14; ch. 5 section 7): the friction
and flow-rule parameters (3.14)-(3.17) of the local concentration phi(x, t), cell by cell.

Reference values: the mixture rule of thesislib.materials.bidisperse_mixture (the packed rows
must equal friction_params of that mixture), the structure of the transport equation (3.7) (a
pure phase stays pure, so a monodisperse inflow makes "local" and "effective" the same model),
exact conservation (budgets through x = 0 and x = Lx), and the ordering of table 5.1 (both
friction angles and L larger for the large particles: a large-rich patch brakes harder).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from thesislib import friction as fr
from thesislib.config import load_config
from thesislib.materials import CH5_TABLE1, bidisperse_mixture, constituent_table
from thesislib.models import rollwaves1d as rw1
from thesislib.simulate import run_params

# the budget checks of the effective model's test module (tests/models is on sys.path under pytest)
from test_rollwaves1d import test_mass_small_large_red_volumes_conserved as _budgets_close

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("phi", [0.0, 0.25, 0.4, 0.8, 1.0])
def test_local_rows_are_the_mixture_of_bidisperse_mixture(phi):
    """Every packed row equals friction_params(bidisperse_mixture(phi)) (mu1, mu2, beta, L,
    beta* = beta; mu3 NaN, Gamma 0 and kappa 1 kept from the packed inflow mixture)."""
    P = np.tile(fr.friction_params(bidisperse_mixture(0.8)), (5, 1))
    rw1.local_friction_params(np.full(5, phi), constituent_table(), P)
    ref = fr.friction_params(bidisperse_mixture(phi))
    for row in P:
        np.testing.assert_allclose(row, ref, rtol=1e-15, atol=0.0, equal_nan=True)


def test_table_5_1_ordering_used_below():
    """The physics of the sign test: small particles have the lower friction angles and L."""
    c = CH5_TABLE1
    assert c.zeta1_S < c.zeta1_L and c.zeta2_S < c.zeta2_L and c.L_S < c.L_L and c.beta_S == c.beta_L


def _wavy(phi0, coupling, frequency=3.0):
    """Perturbed inflow (delta = h0/10, 3 Hz) on a short chute: roll waves form within 5 s;
    strong shear A = 1 (segregation), tracer region and particles from t = 1 s; float64 frames."""
    p = rw1.RollWaves1DParams(phi0=phi0, coupling=coupling, nx=400, Lx=1.5, A=1.0, delta_rel=0.1, frequency=frequency,
                              t_end=5.0, output_times=tuple(np.arange(1.0, 5.01, 0.5)), tracer_t=1.0,
                              tracer_x=(0.3, 0.5), particles_x=(0.1,), probes=(1.0,), output_dtype="float64")
    return p, rw1.run(p, progress=False)


@pytest.mark.parametrize("phi0, frequency, h_max", [(0.0, 1.0, 1.01), (1.0, 3.0, 1.5)])
def test_monodisperse_inflow_local_equals_effective(phi0, frequency, h_max):
    """phi0 = 0 or 1: phi stays the pure phase, so the local mixture is the inflow's everywhere and
    the two couplings agree to round-off (relative 1e-12) in every output.  Pure small grains
    (Fr = 4.1) form roll waves; pure large ones (Fr = 0.65 < 2/3, below the roll-wave threshold
    of the Pouliquen-Forterre law) only carry the decaying perturbation (1 Hz: u0/f = 8.5 cm
    spans the 20 cells the model needs)."""
    pe, re_ = _wavy(phi0, "effective", frequency)
    pl, rl = _wavy(phi0, "local", frequency)
    assert re_["frames"][:, 0].max() > h_max * pe.h0  # unsteady flow (roll waves for phi0 = 1)
    for k in ("frames", "particles", "probe_v", "final_h", "final_hu", "final_phiR"):
        a, b = np.asarray(re_[k], dtype=np.float64), np.asarray(rl[k], dtype=np.float64)
        scale = np.nanmax(np.abs(a))
        assert np.nanmax(np.abs(a - b)) <= 1e-12 * scale, k
    assert np.all(rl["final_phi"] == phi0)


@pytest.fixture(scope="module")
def local_run():
    return _wavy(0.8, "local")


def test_local_budgets_close(local_run):
    """Bulk, small-, large- and red-particle volumes under "local": final = initial + inflow -
    outflow to round-off (the checks of the effective model's budget test, on this run)."""
    _budgets_close(local_run)
    assert local_run[1]["info"]["phi_clipped_cells"] == 0


def test_local_differs_for_a_mixture(local_run):
    """phi0 = 0.8 with segregating waves: the local coupling changes the flow (not a no-op)."""
    _, rl = local_run
    _, re_ = _wavy(0.8, "effective")
    assert rl["frames"][-1, 2].min() < 0.7  # the waves segregate: phi departs from phi0
    d = np.max(np.abs(rl["final_h"] - re_["final_h"])) / np.max(re_["final_h"])
    assert d > 1e-3


@pytest.mark.parametrize("phi_patch, sign", [(0.0, -1.0), (1.0, 1.0)])
def test_patch_brakes_by_its_composition(phi_patch, sign):
    """Steady uniform flow of the phi0 = 0.8 mixture with a patch of pure large (phi = 0) or pure
    small (phi = 1) grains, no segregation (A = 0: the patch is advected): with the effective
    coupling nothing happens (the flow is the steady uniform one of the phi0 mixture); with the
    local one the large-grain patch, of higher friction (table 5.1: zeta1, zeta2 and L larger),
    decelerates and the small-grain patch accelerates."""
    out = {}
    for coupling in ("effective", "local"):
        s = rw1.RollWaveSolver(rw1.RollWaves1DParams(nx=200, Lx=0.5, perturbation="none", A=0.0, coupling=coupling))
        x = (np.arange(s.nx) + 0.5) * s.dx
        patch = (x > 0.2) & (x < 0.3)
        s.set_fields(np.full(s.nx, s.h_in0), np.full(s.nx, s.h_in0 * s.u_in), np.where(patch, phi_patch, 0.8))
        for _ in range(100):
            s.step()
        out[coupling] = s.full_state()
    q0 = out["effective"]["hu"][0]
    assert np.max(np.abs(out["effective"]["hu"] / q0 - 1)) < 1e-12  # effective: still steady uniform
    ph = out["local"]["phi"]
    core = ph == phi_patch  # cells still wholly in the patch
    assert core.sum() > 20
    dq = out["local"]["hu"][core] / q0 - 1.0
    assert np.all(sign * dq > 1e-3)


@pytest.mark.parametrize("kw, word", [(dict(coupling="both"), "coupling"),
                                      (dict(coupling="local", nu=None), "nu")])
def test_bad_coupling_raises(kw, word):
    with pytest.raises(ValueError, match=word):
        rw1.RollWaves1DParams(**kw).validate()


def test_grid2_runs_are_the_default_runs_on_10000_cells():
    """config/ch05_grid2.yaml: each <run>_nx10000 is its config/config.yaml twin with nx = 10000."""
    cfg = load_config([str(ROOT / "config" / "config.yaml"), str(ROOT / "config" / "ch05_grid2.yaml")])
    names = [r for r in cfg["ch05"]["simulations"]["runs"] if r.endswith("_nx10000")]
    assert len(names) == 8
    for r in names:
        a = run_params(cfg, "rollwaves1d", r.removesuffix("_nx10000"))
        b = run_params(cfg, "rollwaves1d", r)
        assert a.pop("nx") == 5000 and b.pop("nx") == 10000
        a.pop("name"), b.pop("name")
        assert a == b, r
