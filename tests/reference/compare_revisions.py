"""Compare the numerics of an earlier git revision with this tree's, bit for bit, on thesis-grid states.

    python tests/reference/compare_revisions.py <revision> [case ...]

The proof that a change of the numerics sources (``thesislib.reproduced.NUMERICS_SOURCES``) changes no
result, at the cell counts of ``config/paper.yaml`` (the committed reference runs of
``test_reference_runs.py`` are small grids, one kernel block): ``src/`` of ``<revision>`` is
extracted with ``git archive`` into a temporary directory, every case below runs in a subprocess
once with that source tree and once with this tree's ``src/`` first on ``PYTHONPATH``, and every
array is compared byte for byte.  Prints one line per case (arrays, wall times of both) and exits
with status 0 only when every case is identical.  The result goes into
``reproduced/numerics_equivalence.json`` (``thesislib.reproduced.numerics_class``) as the evidence
that lets the committed summaries made by the earlier numerics stay current.

Cases (each returns named float64 arrays: fields, budgets, particle positions, time, counts):

* ``rollwaves_a05_50k``: the chapter-5 model at 50 000 cells (ch. 5 section 6: 5 m), A = 0.5,
  from a wavy state with sharp concentration fronts, tracer and two surface particles, 1500
  steps on one numba thread (the default kernels at this size: the parallel ones, one chunk);
* ``rollwaves_local_50k``: the same at phi0 = 0.4, random inflow forcing, the local friction
  coupling (one friction row per cell), two threads;
* ``rollwaves_bagnold_20k``: the Bagnold segregation flux, 20 000 cells, serial kernels;
* ``cone_q37_nr2000``: the axisymmetric cone (ch. 4) at the thesis's nr = 2000, 37 cm3/s, 3 s;
* ``cone2d_q37_paper``: the 2-D developed cone of ``config/paper.yaml`` (508 x 768, 96 gate modes), run
  q37 for its first 0.3 s, one thread (the polar solver uses the 2-D face fluxes);
* ``avalanche2d_qm85_default``: the chapter-3 2-D model on the default grid, 85 g/s, 4 s (250 x 75:
  the serial kernels);
* ``avalanche2d_qm85_grid2x``: the same on 500 x 150, 3 s, two threads (the parallel full-domain kernels);
* ``avalanche2d_qm85_thesis``: the same on the thesis's 1000 x 300, 3 s, two threads (the active set,
  on from 100 000 cells: the tile kernels, most of the chute still dry);
* ``avalanche2d_developed_thesis``: 400 steps at 85 g/s on 1000 x 300 from the developed leveed channel of
  ``thesislib bench`` (``developed_channel_state``: static levees, dry margins), the active set on, two
  threads (the tile kernels with held and fixed tiles; where the solver has ``active_max_fraction``, its
  switches to the full-domain kernels too: about 0.42 of the cells are computed).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def _wavy_rollwave_solver(nx, **kw):
    from thesislib.models import rollwaves1d as rw1

    p = rw1.RollWaves1DParams(nx=nx, t_end=1.0, **kw)
    s = rw1.RollWaveSolver(p)
    x = (np.arange(nx) + 0.5) * p.dx
    h = p.h0 * (1.0 + 0.3 * np.sin(2 * np.pi * x / 0.3) ** 3)
    hu = h * s.u_in * (1.0 + 0.2 * np.sin(2 * np.pi * x / 0.17))
    phi = np.clip(p.phi0 + 0.5 * np.sign(np.sin(2 * np.pi * x / 0.45)) * np.abs(np.sin(2 * np.pi * x / 0.9)), 0, 1)
    s.set_fields(h, hu, phi)
    s.start_tracer(1.0, 1.6, particles=(2.5,))
    return s


def _rollwave_arrays(s, steps):
    for _ in range(steps):
        s.step()
    out = {k: np.asarray(v, dtype=np.float64) for k, v in s.full_state().items()}
    out["budget"] = np.array([s.budget[k] for k in sorted(s.budget)])
    out["t_steps_clipped"] = np.array([s.t, s.nsteps, s.clipped], dtype=np.float64)
    return out


def _run_arrays(res):
    return {k: np.asarray(res[k], dtype=np.float64) for k in sorted(res)
            if k not in ("info", "params") and isinstance(res[k], np.ndarray) and res[k].dtype.kind == "f"}


def rollwaves_a05_50k():
    return _rollwave_arrays(_wavy_rollwave_solver(50_000, A=0.5), 1500)


def rollwaves_local_50k():
    return _rollwave_arrays(_wavy_rollwave_solver(50_000, A=0.1, phi0=0.4, perturbation="random",
                                                  coupling="local"), 1500)


def rollwaves_bagnold_20k():
    s = _wavy_rollwave_solver(20_000, flux="bagnold")
    s.parallel = False
    return _rollwave_arrays(s, 1500)


def cone_q37_nr2000():
    from thesislib.models import cone

    p = cone.ConeParams.from_dict({"material": "glass_cone", "Q_cm3s": 37, "R_gate": 0.085, "Lr": 0.5084,
                                   "nr": 2000, "t_end": 3.0, "output_times": [1.0, 2.0, 3.0]})
    return _run_arrays(cone.run(p, progress=False))


def cone2d_q37_paper():
    from thesislib import config, simulate
    from thesislib.models import cone2d

    cfg = config.load_config([str(ROOT / "config/config.yaml"), str(ROOT / "config/paper.yaml")])
    d = {**simulate.run_params(cfg, "cone2d", "q37"), "t_end": 0.3, "output_times": [0.15, 0.3],
         "output_dtype": "float64"}
    return _run_arrays(cone2d.run(cone2d.Cone2DParams.from_dict(d), progress=False))


def _avalanche2d_qm85(nx, ny, t_end):
    from thesislib.models import avalanche2d as a2

    p = a2.Avalanche2DParams.from_dict({"material": "sand", "zeta_deg": 32.0, "Lx": 2.5, "Ly": 0.3, "nx": nx,
                                        "ny": ny, "schedule_gs": [[0, 85]], "t_end": t_end,
                                        "output_times": [t_end / 2, t_end], "output_dtype": "float64"})
    return _run_arrays(a2.run(p, progress=False))


def avalanche2d_qm85_default():
    return _avalanche2d_qm85(250, 75, 4.0)


def avalanche2d_qm85_grid2x():
    return _avalanche2d_qm85(500, 150, 3.0)


def avalanche2d_qm85_thesis():
    return _avalanche2d_qm85(1000, 300, 3.0)


def avalanche2d_developed_thesis():
    from thesislib.bench.avalanche2d import developed_channel_state
    from thesislib.models import avalanche2d as a2

    p = a2.Avalanche2DParams()  # the thesis grid, 1000 x 300
    s = a2.make_solver(p)
    s.active_set = True
    s.set_state(*developed_channel_state(p))
    qsrc = p.qm_at(0.0) / p.material.rho
    for _ in range(400):
        s.step(qsrc=qsrc)
    out = dict(zip(("h", "hu", "hv"), s.get_state()))
    out["t_steps"] = np.array([s.t, s.nsteps], dtype=np.float64)  # not the counts of computed cells: a diagnostic
    return out


CASES = {f.__name__: (f, threads) for f, threads in (
    (rollwaves_a05_50k, 1), (rollwaves_local_50k, 2), (rollwaves_bagnold_20k, 1), (cone_q37_nr2000, 1),
    (cone2d_q37_paper, 1),
    (avalanche2d_qm85_default, 1), (avalanche2d_qm85_grid2x, 2), (avalanche2d_qm85_thesis, 2),
    (avalanche2d_developed_thesis, 2))}


def _child(case: str, out: str) -> None:
    import numba

    import thesislib

    src = Path(os.environ["PYTHONPATH"]).resolve()
    if not Path(thesislib.__file__).resolve().is_relative_to(src):
        raise RuntimeError(f"thesislib was imported from {thesislib.__file__}, not from {src}")
    f, threads = CASES[case]
    numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    np.savez(out, **f())


def _run(src: Path, case: str, out: Path) -> float:
    env = dict(os.environ, PYTHONPATH=str(src))
    t0 = time.perf_counter()
    subprocess.run([sys.executable, __file__, "--child", case, str(out)], env=env, check=True, cwd=ROOT)
    return time.perf_counter() - t0


def main(argv) -> int:
    if len(argv) >= 3 and argv[0] == "--child":
        _child(argv[1], argv[2])
        return 0
    if not argv:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    rev, cases = argv[0], argv[1:] or list(CASES)
    unknown = [c for c in cases if c not in CASES]
    if unknown:
        print(f"case must be one of {', '.join(CASES)}, got {', '.join(unknown)}", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        tar = tmp / "src.tar"
        subprocess.run(["git", "archive", "-o", str(tar), rev, "src"], cwd=ROOT, check=True)
        with tarfile.open(tar) as t:
            t.extractall(tmp / "old", filter="data")
        old_src, new_src = tmp / "old" / "src", ROOT / "src"
        same_all = True
        for case in cases:
            a_p, b_p = tmp / f"{case}_old.npz", tmp / f"{case}_new.npz"
            wa = _run(old_src, case, a_p)
            wb = _run(new_src, case, b_p)
            a, b = np.load(a_p), np.load(b_p)
            same = sorted(a.files) == sorted(b.files) and all(a[k].tobytes() == b[k].tobytes() for k in a.files)
            same_all &= same
            n = sum(a[k].size for k in a.files)
            print(f"{case}: {'identical' if same else 'DIFFERENT'} ({len(a.files)} arrays, {n} values; "
                  f"wall {wa:.1f} s at {rev}, {wb:.1f} s here)")
    return 0 if same_all else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
