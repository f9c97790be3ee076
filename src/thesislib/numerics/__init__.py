"""The shared Kurganov-Tadmor (2000) semi-discrete central core and its one time-stepping driver.

Modules, from the bottom up (imports run downward only)
    :mod:`.core`      point kernels (``numba.njit(inline='always')``): generalised minmod,
                      KT flux, face diffusion speeds, viscous face coefficient, the SSP-RK2
                      stage value :func:`.core.ssp_combine` and the end of every cell update,
                      :func:`.core.project_cell` (wet/dry threshold and friction projection,
                      laws from :mod:`thesislib.friction`, packed parameters indexed by
                      ``thesislib.friction.P_*``);
    :mod:`.options`   :func:`.options.check_options` (cfl, theta, h_dry, nu, law, dt_max) and
                      :func:`.options.pack_friction` (the packed parameter array);
    :mod:`.kt1d`, :mod:`.kt2d`, :mod:`.ktradial`, :mod:`.kt1d_scalars`
                      array kernels over whole grids (boundary fill, primitives, face fluxes,
                      stage update), each calling the point kernels of :mod:`.core`;
    :mod:`.driver`    :class:`Solver`, the SSP-RK2 template: time step (CFL, viscous, inflow,
                      cap, event, positivity limits and the record of the binding one), the
                      two stages, the volume budget and the state check (``invalid_cell``),
                      written once;
    :mod:`.solver`    :class:`KT2D`, :class:`KT1D`; :mod:`.ktradial` :class:`KTRadial` (the cone).

The driver contract (details in :mod:`.driver`)
    A model subclasses :class:`Solver` and supplies hooks; the driver calls them in this order
    in every :meth:`Solver.step`:

    1. ``_fill(U^n, t)``        boundary fill (ghost cells) and primitives of the state;
    2. ``_speeds()``            (sum_d max(|u_d| + c)/dx_d, max h): the driver chooses dt;
    3. ``_begin_step(dt)``      optional (e.g. particle velocities at the step start);
    4. ``_stage(U^n, U^n, 0, 1, dt, qsrc, U^(1))``: by default ``_face_fluxes(U)`` (returns the
       boundary (inflow, outflow) rates) then ``_stage_update(...)``, one array kernel for the
       flux divergence, the sources and, last on each cell, the friction projection;
    5. ``_fill(U^(1), t + dt)`` and ``_speeds()``;
    6. ``_stage(U^n, U^(1), 1/2, 1/2, dt, qsrc, U^n)``; when dt times the speeds of U^(1) exceeds
       1/2 (beyond the positivity bound) and h < 0 results, U^n is restored and the step redone
       from 3 with a shorter dt (reason ``positivity``);
    7. ``_end_step(dt, s0, s1)`` optional (the model's own budgets, particles);
    8. the driver books the volume budget (rates averaged over the stages), t, the step count
       and the binding limit.

:func:`warm` compiles (or loads from the numba cache) every kernel on tiny
arrays; ``thesislib warm`` calls it before parallel Snakemake jobs start.
"""

from __future__ import annotations

from .core import CFL_THESIS, H_DRY, LAW_BASAL, LAW_COULOMB, LAW_DYNAMIC, LAW_NONE, LAWS, THETA_THESIS
from .driver import REASONS, Solver
from .ktradial import KTRadial
from .solver import KT1D, KT2D

__all__ = ["KT1D", "KT2D", "KTRadial", "Solver", "REASONS", "LAWS", "H_DRY", "CFL_THESIS", "THETA_THESIS", "warm",
           "LAW_NONE", "LAW_BASAL", "LAW_DYNAMIC", "LAW_COULOMB"]


def warm() -> None:
    """Compile/load every numerics kernel once (tiny grids, every friction law)."""
    import numpy as np

    from ..friction import friction_params
    from ..materials import SAND_TAKAGI2011

    p = friction_params(SAND_TAKAGI2011)
    for law, par, nu in (("basal", p, 1e-3), ("none", None, 0.0)):
        s2 = KT2D(4, 3, 1e-2, 1e-2, zeta=SAND_TAKAGI2011.zeta, nu=nu, law=law, params=par)
        h = np.full((4, 3), 2e-3)
        h[0] = 3e-3
        s2.set_state(h, 0.01 * h)
        for par in (False, True):
            s2.parallel = par
            for active in (False, True):  # the full-domain and the active-set kernels
                s2.active_set = active
                s2.step(dt_limit=1e-4)
        s1 = KT1D(4, 1e-2, zeta=SAND_TAKAGI2011.zeta, nu=nu, law=law, params=par)
        s1.set_state(h[:, 0], 0.01 * h[:, 0])
        s1.step(dt_limit=1e-4)
