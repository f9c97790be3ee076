"""Small reference runs of every time-dependent model (the refactoring guard).

Each case runs a model through its public Python API on a grid small enough for the
test suite and returns a flat dict of named float arrays: the output frames, the
final state, the volume budget and the probe series.  ``make_reference.py`` wrote
``<case>.npz`` beside this file from commit 9463bfc (before the architecture
refactor); ``tests/test_reference_runs.py`` re-runs every case and demands
bit-for-bit equality (``np.array_equal``), at one numba thread.

When a result container changes (for example ``.npz`` -> NetCDF), only the
extraction in :func:`arrays_of` may change; the stored arrays may not.
"""

from __future__ import annotations

import numpy as np


def arrays_of(res, keys) -> dict:
    """Named float64 arrays of a run result (today: the dict returned by ``run``)."""
    out = {}
    for k in keys:
        out[k] = np.asarray(res[k], dtype=np.float64)
    return out


def avalanche2d_channel(parallel: bool = False) -> dict:
    """Inflow on (0-3 s, 30 g/s), off (3-5 s), on again (5-6 s) on a 40 x 16 grid of
    0.5 m x 0.2 m: the flow forms, drains and re-fills; probes in the channel and on the flank."""
    from thesislib.models import avalanche2d as a2

    p = a2.Avalanche2DParams.from_dict({
        "material": "sand", "zeta_deg": 32.0, "Lx": 0.5, "Ly": 0.2, "nx": 40, "ny": 16, "x0": 0.06,
        "schedule_gs": [[0, 30], [3, 0], [5, 30]], "t_end": 6.0, "output_times": [1.0, 3.0, 4.0, 6.0],
        "probes": [[0.25, 0.0], [0.25, 0.03]], "output_dtype": "float64",
    })

    if parallel:
        from thesislib.numerics import solver as S
        old = S.PARALLEL_MIN_CELLS
        S.PARALLEL_MIN_CELLS = 0
        try:
            res = a2.run(p, progress=False)
        finally:
            S.PARALLEL_MIN_CELLS = old
    else:
        res = a2.run(p, progress=False)
    return arrays_of(res, ["t", "h", "hu", "hv", "volume", "inflow_volume", "outflow_volume",
                           "probe_t", "probe_v", "final_h", "final_hu", "final_hv"])


def avalanche2d_channel_parallel() -> dict:
    return avalanche2d_channel(parallel=True)


def cone_gate(viscous: bool = True) -> dict:
    """Gate inflow at 37 cm^3/s on a 400-cell cone, 2 s."""
    from thesislib.models import cone

    p = cone.ConeParams.from_dict({"material": "glass_cone", "Q_cm3s": 37, "R_gate": 0.085, "Lr": 0.5084,
                                   "nr": 400, "t_end": 2.0, "output_times": [0.5, 1.0, 2.0], "viscous": viscous})
    res = cone.run(p, progress=False)
    keys = [k for k in sorted(res) if k not in ("info", "params") and isinstance(res[k], np.ndarray)
            and res[k].dtype.kind == "f"]
    return arrays_of(res, keys)


def rollwaves1d_wavy() -> dict:
    """Perturbed inflow, strong shear A = 1, tracer and surface particles from t = 1 s; 300 cells."""
    from thesislib.models import rollwaves1d as rw1

    p = rw1.RollWaves1DParams(nx=300, Lx=1.5, A=1.0, delta_rel=0.1, frequency=3.0, t_end=3.0,
                              output_times=(1.0, 2.0, 3.0), tracer_t=1.0, tracer_x=(0.3, 0.5),
                              particles_x=(0.1,), probes=(1.0,), spacetime_start=2.0, spacetime_every=0.25,
                              spacetime_x=(0.5, 1.5), output_dtype="float64")
    res = rw1.run(p, progress=False)
    keys = [k for k in sorted(res) if k not in ("info", "params") and isinstance(res[k], np.ndarray)
            and res[k].dtype.kind == "f"]
    return arrays_of(res, keys)


def kt2d_ritter() -> dict:
    """Frictionless dam break (law 'none') on the bare 2-D solver, 60 x 4 cells, 200 steps."""
    from thesislib.numerics import KT2D

    s = KT2D(60, 4, 0.01, 0.01, law="none")
    h = np.where(np.arange(60)[:, None] < 30, 0.01, 0.0) * np.ones((1, 4))
    s.set_state(h)
    for _ in range(200):
        s.step()
    H, M, N = s.get_state()
    return {"h": H, "hu": M, "hv": N, "t": np.array([s.t])}


def kt1d_coulomb() -> dict:
    """Coulomb dam break on an incline (law 'coulomb', tan delta = 0.4 at 35 deg), 1-D solver, 300 steps."""
    import math

    from thesislib.numerics import KT1D

    s = KT1D(120, 0.005, zeta=math.radians(35.0), law="coulomb", params=[0.4])
    h = np.where(np.arange(120) < 40, 0.02, 0.0)
    s.set_state(h)
    for _ in range(300):
        s.step()
    H, M = s.get_state()
    return {"h": H, "hu": M, "t": np.array([s.t]), "outflow": np.array([s.outflow_volume])}


def dambreak_ritter() -> dict:
    """The dam-break model (added after the refactor, with the model; reference written by
    ``make_reference.py dambreak_ritter`` when the model was added): 120 cells, three frames."""
    from thesislib.models import dambreak as db

    res = db.run(db.DamBreakParams(nx=120, t_end=0.3, output_times=(0.1, 0.2, 0.3)))
    return arrays_of(res, ["t", "h", "hu", "volume", "outflow_volume", "final_h", "final_hu"])


CASES = {
    "avalanche2d_channel": avalanche2d_channel,
    "avalanche2d_channel_parallel": avalanche2d_channel_parallel,
    "cone_gate": cone_gate,
    "cone_gate_inviscid": lambda: cone_gate(viscous=False),
    "rollwaves1d_wavy": rollwaves1d_wavy,
    "kt2d_ritter": kt2d_ritter,
    "kt1d_coulomb": kt1d_coulomb,
    "dambreak_ritter": dambreak_ritter,
}
