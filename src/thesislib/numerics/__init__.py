"""The shared Kurganov-Tadmor (2000) semi-discrete central core.

* :mod:`.core`   point kernels: generalised minmod, KT flux, viscous face
                 coefficient, friction projection (laws from thesislib.friction);
* :mod:`.kt2d`   2-D array kernels (prange over rows), :mod:`.kt1d` 1-D kernels;
* :mod:`.solver` SSP-RK2 time stepping, CFL/viscous/inflow step, volume budget:
                 :class:`KT2D`, :class:`KT1D`.

:func:`warm` compiles (or loads from the numba cache) every kernel on tiny
arrays; ``thesislib warm`` calls it before parallel Snakemake jobs start.
"""

from __future__ import annotations


from .core import CFL_THESIS, H_DRY, LAW_BASAL, LAW_COULOMB, LAW_DYNAMIC, LAW_NONE, LAWS, THETA_THESIS
from .solver import KT1D, KT2D, REASONS

__all__ = ["KT1D", "KT2D", "REASONS", "LAWS", "H_DRY", "CFL_THESIS", "THETA_THESIS", "warm",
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
            s2.step(dt_limit=1e-4)
        s1 = KT1D(4, 1e-2, zeta=SAND_TAKAGI2011.zeta, nu=nu, law=law, params=par)
        s1.set_state(h[:, 0], 0.01 * h[:, 0])
        s1.step(dt_limit=1e-4)
