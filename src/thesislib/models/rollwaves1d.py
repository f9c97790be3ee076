r"""Chapter 5 section 6: 1-D bidisperse roll waves on an inclined chute.

Equations (ch. 5 eqs 3.7, 3.9-3.10 with chi = 1), U = (h, hu, h phi):
    h_t + (h u)_x = 0,                                                    (3.9)
    (h u)_t + (h u^2 + g cos(zeta) h^2/2)_x
        = g h cos(zeta) (tan zeta - mu_b(h, Fr)) + (nu h^{3/2} u_x)_x,    (3.10)
    (h phi)_t + (h u phi)_x - (h u G(phi))_x = 0,  G = A phi (1 - phi),   (3.7), (3.8)
with the dynamic friction law of Pouliquen & Forterre (2002) (3.12) and the
concentration-weighted mixture parameters (3.14)-(3.17) of the inflow
concentration phi0 (:func:`thesislib.materials.bidisperse_mixture`; friction
from :func:`thesislib.friction.mu_dynamic_k` through law ``"dynamic"`` of
:mod:`thesislib.numerics`).  phi is the depth-averaged concentration of
*small* particles; the interface between the small (below) and large (above)
grains lies at eta = h phi (3.6).  The bulk does not depend on phi (``coupling="effective"``,
the thesis's model).

Beyond the thesis (ch. 5 section 7: "the basal friction law is then a function of the local
concentration"): with ``coupling="local"`` the parameters mu1, mu2, beta (= beta*) and L of
(3.14)-(3.17) are computed at every stage in every cell from the stage's local phi
(:func:`local_friction_params`, the weighting :func:`thesislib.materials.mixture_weight` of
``bidisperse_mixture`` compiled for the cells) and passed to the friction projection as one
packed row per cell (:func:`thesislib.numerics.core.cell_params`).  The viscosity nu (given),
the inflow state (the phi0 mixture's steady flow) and the segregation flux are those of the
effective model; a monodisperse inflow gives the effective model to round-off (tested).

The thesis's runs (section 6): 0 <= x <= 5 m on 50 000 cells, steady uniform
initial state (6.1) h0 = 2 mm, u0 from the flow rule (:func:`thesislib.friction.u_steady`),
phi0; inflow (6.2) h(0, t) = h0 + delta h1(t), u(0, t) = u0, phi(0, t) = phi0,
delta = h0/100, h1 = sin(2 pi f t) with f = 2 Hz (6.1) or a pseudo-random sum
of Fourier modes (6.2); nu = 0.001 m^{3/2}/s ("The numerics are computed using
the viscous form of the momentum equation (3.10) with nu = 0.001", section 6;
the mixture value of (3.19) would be 2.8e-4 for phi0 = 0.8).
Red tracer field (6.3)-(6.4): from ``tracer_t`` on, phi_R obeys (3.7) with
phi_R = phi inside (x0, x1) and 1 elsewhere at that time and phi_R(0, t) = 1;
the red large grains lie between eta_R = h phi_R and h.  Surface particles
(6.5): dx/dt = u_s = (1 + A) u (z = h in the linear profile 3.5), released at
the edges of the tracer region (and at ``particles_x``).

Numerics: the bulk is :class:`thesislib.numerics.KT1D` (Kurganov-Tadmor 2000,
generalised minmod theta = 2, SSP-RK2, CFL 0.225, explicit viscous term,
friction as the vector projection of :mod:`thesislib.numerics.core`) with a
Dirichlet inflow (both upstream ghost cells hold the inflow state of the
stage's time) and zero-gradient outflow at x = Lx; phi and phi_R use the
kernels of :mod:`thesislib.numerics.kt1d_scalars` (upwinded with the KT mass
flux, increment form).  The time step satisfies the CFL condition for the
gravity waves (|u| + c) and for the concentration, whose fastest
characteristic is the surface velocity (1 + A) u (5/3 u for Bagnold), which
exceeds |u| + c when (1 + A) Fr > 1 + Fr (e.g. A = 0.5, Fr = 2.6).

Differences from the thesis (see the chapter notebook): KT with the
generalised minmod limiter and SSP-RK2 instead of a WENO reconstruction with a
Runge-Kutta-Chebyshev stepper; the random perturbation is a sum of
``random_modes`` sines with random frequencies in [random_fmin, random_fmax],
amplitudes and phases (seeded), normalised by the sum of the amplitudes so
that |h1| <= 1 (the thesis states only "a random sum of Fourier modes and
coefficients").

Output (:data:`SCHEMA`, written by :func:`thesislib.results.write` as NetCDF): x and the frames (h, hu, phi, phi_R) at
``output_times``, space-time frames (h, phi, phi_R every ``spacetime_every``
seconds from ``spacetime_start`` on ``spacetime_x`` with stride
``spacetime_stride``), probe time series (h, u, phi, phi_R at ``probes``
every step, or every ``probe_every`` seconds), surface-particle positions at every frame, the budgets of
volume, small- and red-particle volume (inflow and outflow separately), the final state and
the run record ``info`` (every parameter, steps, budgets).  :func:`load` reads it.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass

import numba
import numba as nb
import numpy as np

from .. import friction as fr
from .. import results
from ..materials import bidisperse_mixture, constituent_table, mixture_weight
from ..numerics import CFL_THESIS, H_DRY, KT1D, THETA_THESIS
from ..numerics import kt1d as _kt1d
from ..numerics import kt1d_scalars as ks
from ..numerics.solver import PARALLEL_MIN_CELLS
from .base import FaceRules, ModelParams
from .registry import register_model
from .runner import Callback, Frames, Runner, Series

FORMAT = "thesislib.rollwaves1d/1"
NU_THESIS = 1e-3  # m^1.5/s, section 6
MIN_CELLS_PER_WAVELENGTH = 20  # the shortest inflow perturbation wavelength u0/f must span this many cells
PERTURBATIONS = ("sine", "random", "none")
COUPLINGS = ("effective", "local")  # friction mixture from phi0 (the thesis) or from the local phi(x, t)


@dataclass(frozen=True)
class RollWaves1DParams(ModelParams, FaceRules):
    """Parameters of one chapter-5 run (SI units)."""

    MODEL = "rollwaves1d"
    TUPLE_FIELDS = ("output_times", "spacetime_x", "tracer_x", "particles_x", "probes")

    phi0: float = 0.8  # inflow small-particle concentration (and the friction mixture, 3.14-3.17)
    A: float = 0.1  # shear parameter of the linear profile (3.5), in [0, 1]
    flux: str = "quadratic"  # segregation flux G: "quadratic" (3.8) or "bagnold"
    coupling: str = "effective"  # "effective": (3.14)-(3.17) of phi0 everywhere; "local": of phi(x, t), cell by cell
    h0: float = 2e-3
    nu: float | None = NU_THESIS  # None: the mixture's (3.19)
    zeta_deg: float | None = None  # None: table 5.1 (29 deg)
    Lx: float = 5.0
    nx: int = 5000
    delta_rel: float = 0.01  # delta / h0
    perturbation: str = "sine"
    frequency: float = 2.0  # Hz (sine)
    random_modes: int = 16
    random_fmin: float = 0.5  # Hz
    random_fmax: float = 4.0  # Hz
    random_seed: int = 1
    t_end: float = 20.0
    output_times: tuple = ()
    spacetime_start: float | None = None  # None: no space-time frames
    spacetime_every: float = 0.05
    spacetime_x: tuple = (0.0, 5.0)
    spacetime_stride: int = 1
    tracer_t: float | None = None  # time at which the tracer region/particles are introduced
    tracer_x: tuple = (1.0, 1.05)  # (x0, x1); relative to a wave front if tracer_front_x is set
    tracer_front_x: float | None = None  # anchor: the first wave front downstream of this x at tracer_t
    particles_x: tuple = ()  # extra surface particles released at tracer_t (absolute x)
    probes: tuple = ()  # x positions whose h, u, phi, phi_R are recorded
    probe_every: float = 0.0  # s between probe records (at the first step end past it); 0: every step
    cfl: float = CFL_THESIS
    theta: float = THETA_THESIS
    h_dry: float = H_DRY
    dt_max: float | None = None
    output_dtype: str = "float32"
    name: str = ""

    # ----------------------------------------------------------------- derived
    @property
    def material(self):
        m = bidisperse_mixture(self.phi0)
        return m if self.zeta_deg is None else m.at_slope(float(self.zeta_deg))

    @property
    def dx(self) -> float:
        return self.Lx / self.nx

    @property
    def delta(self) -> float:
        return self.delta_rel * self.h0

    def grid(self) -> np.ndarray:
        return (np.arange(self.nx) + 0.5) * self.dx

    def u0(self) -> float:
        """Steady uniform velocity of the inflow (flow rule, ch. 3 eq. 3.9 / (4.23))."""
        return float(fr.u_steady(self.material, self.h0))

    def nu_value(self) -> float:
        return float(fr.nu(self.material)) if self.nu is None else float(self.nu)

    def surface_ratio(self) -> float:
        """u_s / u at z = h: 1 + A (linear profile 3.5) or 5/3 (Bagnold)."""
        return 1.0 + self.A if self.flux == "quadratic" else 5.0 / 3.0

    def shortest_period(self) -> float:
        if self.perturbation == "sine":
            return 1.0 / self.frequency
        if self.perturbation == "random":
            return 1.0 / self.random_fmax
        return math.inf

    def validate(self) -> None:
        """Raise ValueError naming the parameter and its valid range."""
        if not (math.isfinite(self.phi0) and 0.0 <= self.phi0 <= 1.0):
            raise ValueError(f"phi0 (inflow small-particle concentration) must lie in [0, 1], got {self.phi0!r}")
        if self.coupling not in COUPLINGS:
            raise ValueError(f"coupling must be one of {COUPLINGS}, got {self.coupling!r}")
        if self.coupling == "local" and self.nu is None:
            raise ValueError("nu must be a number (m^1.5/s) with coupling 'local': the mixture viscosity (3.19) "
                             "is that of phi0 only, got nu = None")
        if self.flux not in ks.FLUXES:
            raise ValueError(f"flux must be one of {sorted(ks.FLUXES)}, got {self.flux!r}")
        if not (math.isfinite(self.A) and 0.0 <= self.A <= 1.0):
            raise ValueError(f"shear parameter A must lie in [0, 1] (linear profile 3.5), got {self.A!r}")
        self.check_common()  # cfl, theta, h_dry, dt_max, t_end, output_times, output_dtype
        for pname in ("Lx", "h0"):
            v = getattr(self, pname)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{pname} must be a positive finite number, got {v!r}")
        if int(self.nx) != self.nx or self.nx < 8:
            raise ValueError(f"nx must be an integer >= 8, got {self.nx!r}")
        if self.nu is not None and not (math.isfinite(self.nu) and self.nu >= 0.0):
            raise ValueError(f"nu must be >= 0 m^1.5/s (valid range [0, inf)) or None for (3.19), got {self.nu!r}")
        if not (0.0 <= self.delta_rel < 1.0):
            raise ValueError(f"delta_rel (perturbation amplitude delta/h0) must lie in [0, 1), got {self.delta_rel!r}")
        if self.perturbation not in PERTURBATIONS:
            raise ValueError(f"perturbation must be one of {PERTURBATIONS}, got {self.perturbation!r}")
        if self.perturbation == "sine" and not (self.frequency > 0 and math.isfinite(self.frequency)):
            raise ValueError(f"frequency must be > 0 Hz, got {self.frequency!r}")
        if self.perturbation == "random":
            if not (0 < self.random_fmin <= self.random_fmax < math.inf):
                raise ValueError(f"need 0 < random_fmin <= random_fmax, got {self.random_fmin!r}, {self.random_fmax!r}")
            if int(self.random_modes) != self.random_modes or self.random_modes < 1:
                raise ValueError(f"random_modes must be an integer >= 1, got {self.random_modes!r}")
        m = self.material  # slope and mixture
        fr.check_slope(m, None, "the chapter-5 model (nu > 0, steady uniform inflow)")
        if self.coupling == "local":  # every local mixture: (3.14)-(3.17) are monotone in phi, so the two ends
            for ph in (0.0, 1.0):
                me = bidisperse_mixture(ph)
                fr.check_slope(me if self.zeta_deg is None else me.at_slope(float(self.zeta_deg)), None,
                               f"coupling 'local' (the pure phase phi = {ph:g})")
        # the inflow must be a steady uniform flow of the dynamic law: h0 >= h* (u_steady raises otherwise)
        u0 = self.u0()
        lam = u0 * self.shortest_period()
        if lam < MIN_CELLS_PER_WAVELENGTH * self.dx:
            raise ValueError(
                f"the grid is too coarse for the inflow perturbation: its shortest wavelength u0/f = {lam:.4g} m "
                f"must span at least {MIN_CELLS_PER_WAVELENGTH} cells (dx <= {lam / MIN_CELLS_PER_WAVELENGTH:.4g} m, "
                f"nx >= {math.ceil(MIN_CELLS_PER_WAVELENGTH * self.Lx / lam)}); got dx = {self.dx:.4g} m"
            )
        if self.tracer_t is not None:
            if not (0.0 <= self.tracer_t <= self.t_end):
                raise ValueError(f"tracer_t must lie in [0, t_end] s, got {self.tracer_t!r}")
            x0, x1 = self.tracer_x
            if not x0 < x1:
                raise ValueError(f"tracer_x = (x0, x1) needs x0 < x1, got {self.tracer_x!r}")
            if self.tracer_front_x is None and not (0.0 <= x0 and x1 <= self.Lx):
                raise ValueError(f"tracer_x must lie in [0, Lx = {self.Lx}] m, got {self.tracer_x!r}")
        if self.spacetime_start is not None:
            if not (self.spacetime_every > 0):
                raise ValueError(f"spacetime_every must be > 0 s, got {self.spacetime_every!r}")
            a, b = self.spacetime_x
            if not (0.0 <= a < b <= self.Lx):
                raise ValueError(f"spacetime_x must satisfy 0 <= x_lo < x_hi <= Lx, got {self.spacetime_x!r}")
            if int(self.spacetime_stride) != self.spacetime_stride or self.spacetime_stride < 1:
                raise ValueError(f"spacetime_stride must be an integer >= 1, got {self.spacetime_stride!r}")
        if not (math.isfinite(self.probe_every) and self.probe_every >= 0):
            raise ValueError(f"probe_every must be >= 0 s, got {self.probe_every!r}")
        for x in tuple(self.probes) + tuple(self.particles_x):
            if not (0.0 <= x <= self.Lx):
                raise ValueError(f"probe/particle position {x!r} lies outside [0, Lx = {self.Lx}] m")

    # --------------------------------------------------------------- inflow
    def random_modes_table(self) -> np.ndarray:
        """(frequency [Hz], amplitude, phase) of the random perturbation's modes (amplitudes sum to 1)."""
        rng = np.random.default_rng(int(self.random_seed))
        n = int(self.random_modes)
        f = rng.uniform(self.random_fmin, self.random_fmax, n)
        a = rng.uniform(0.0, 1.0, n)
        ph = rng.uniform(0.0, 2.0 * math.pi, n)
        return np.column_stack([f, a / a.sum(), ph])

    def perturbation_function(self):
        """h1(t), |h1| <= 1 (6.2)."""
        if self.perturbation == "none" or self.delta_rel == 0.0:
            return lambda t: 0.0
        if self.perturbation == "sine":
            w = 2.0 * math.pi * self.frequency
            return lambda t: math.sin(w * t)
        tab = self.random_modes_table()
        om = 2.0 * math.pi * tab[:, 0]
        amp = tab[:, 1]
        ph = tab[:, 2]
        return lambda t: float(np.dot(amp, np.sin(om * t + ph)))


# ---------------------------------------------------------------------------
class RollWaveSolver(KT1D):
    """:class:`KT1D` for the bulk with the inflow (6.2), plus phi, phi_R and surface particles."""

    _field_names = ("h", "hu", "phi", "phi_R")
    _retry_attrs = ("clipped",)  # a step redone by the driver (positivity) counts its clippings once

    def __init__(self, p: RollWaves1DParams):
        p.validate()
        m = p.material
        super().__init__(p.nx, p.dx, g=m.g, zeta=m.zeta, nu=p.nu_value(), law="dynamic",
                         params=fr.friction_params(m), theta=p.theta, cfl=p.cfl, h_dry=p.h_dry, dt_max=p.dt_max)
        p.apply_face_rules(self)  # (the dynamic law has no slow-face threshold: slow_face has no effect)
        self.run_params = p  # (self.p is KT1D's packed friction parameters)
        self.h_in0 = float(p.h0)
        self.u_in = p.u0()
        self.delta = p.delta
        self.h1 = p.perturbation_function()
        self.phi_in = float(p.phi0)
        self.kind = ks.FLUXES[p.flux]
        self.A = float(p.A)
        self.ratio = p.surface_ratio()
        P = self.nx + 4
        self.local = p.coupling == "local"
        if self.local:  # one packed friction row per padded cell, refilled from phi at every stage
            self._mix_tab = constituent_table()
            self.p = np.ascontiguousarray(np.broadcast_to(self.p, (P, self.p.size)))
        self.phi = np.zeros(P)
        self.phiR = np.ones(P)
        self._phi1 = np.zeros(P)
        self._phiR1 = np.ones(P)
        self.ws = ks.alloc(self.nx)
        self.parallel = None  # None: parallel kernels when nx >= PARALLEL_MIN_CELLS (see _par)
        self.chunks = None  # chunks of the parallel kernels; None: numba's thread count (results do not depend on it)
        self.tracer_on = False
        self.clipped = 0  # cell updates of phi or phi_R clipped to [0, 1] (a safeguard; expected 0)
        self.xp = np.zeros(0)
        self._vp = np.zeros(0)
        self._vp1 = np.zeros(0)
        # budgets [m^2]: inflow and outflow of h, h phi (small) and h (1 - phi_R) (red, from tracer_t on)
        # through x = 0 and x = Lx
        self.budget = {k: 0.0 for k in ("in_h", "out_h", "in_s", "out_s", "in_r", "out_r")}
        self.set_uniform()

    # ---------------------------------------------------------------- state
    def set_uniform(self):
        """Steady uniform state (6.1)."""
        n = self.nx
        self.set_state(np.full(n, self.h_in0), np.full(n, self.h_in0 * self.u_in))
        self.phi[2:-2] = self.phi_in

    def set_fields(self, h, hu, phi, phiR=None):
        self.set_state(h, hu)
        phi = np.asarray(phi, dtype=np.float64)
        if phi.shape != (self.nx,) or np.any(phi < 0) or np.any(phi > 1):
            raise ValueError(f"phi must have shape {(self.nx,)} and lie in [0, 1]")
        self.phi[2:-2] = phi
        if phiR is not None:
            self.phiR[2:-2] = phiR

    def inflow_h(self, t: float) -> float:
        return self.h_in0 + self.delta * self.h1(t)

    def start_tracer(self, x0: float, x1: float, particles=()):
        """Tracer region (6.3): phi_R = phi on x0 < x < x1, 1 elsewhere; particles at x0, x1 and ``particles``."""
        x = (np.arange(self.nx) + 0.5) * self.dx
        inside = (x > x0) & (x < x1)
        self.phiR[2:-2] = np.where(inside, self.phi[2:-2], 1.0)
        self.tracer_on = True
        self.xp = np.array([x0, x1, *particles], dtype=np.float64)
        self._vp = np.zeros_like(self.xp)
        self._vp1 = np.zeros_like(self.xp)

    # ------------------------------------------------------------- stepping (hooks of numerics.driver.Solver)
    def _fields(self):
        return self.h, self.m, self.phi, self.phiR

    def _fields1(self):
        return self._h1, self._m1, self._phi1, self._phiR1

    def _fill(self, U, t):
        """Inflow (6.2) at time t upstream, outflow downstream, then the maxima of the bulk primitives."""
        h, m, phi, phiR = U
        _kt1d.fill_ghosts(h, m)
        hi = self.inflow_h(t)
        h[0] = h[1] = hi
        m[0] = m[1] = hi * self.u_in
        ks.fill_scalar_ghosts(phi, self.phi_in)
        if self.tracer_on:
            ks.fill_scalar_ghosts(phiR, 1.0)
        # the maxima of the primitives only: the stage kernel computes the primitives block by block
        if self._par():
            _kt1d.maxima_parallel(h, m, self.h_dry, self.sqrt_gc, self.w["rowmax"], self._chunks())
        else:
            _kt1d.maxima(h, m, self.h_dry, self.sqrt_gc, self.w["rowmax"])

    def _speeds(self):
        """The CFL speed also bounds the concentration waves, at most the surface velocity ratio * |u|."""
        ax, umax, hmax = self.w["rowmax"]  # max |u| + c, max |u|, max h (kt1d.primitives)
        return max(float(ax), self.ratio * float(umax)) / self.dx, float(hmax)

    def _par(self) -> bool:
        """Parallel kernels (same results, any thread count) when :attr:`parallel` says so or, by
        default (None), when nx >= :data:`thesislib.numerics.solver.PARALLEL_MIN_CELLS`."""
        if self.parallel is None:
            return self.nx >= PARALLEL_MIN_CELLS
        return bool(self.parallel)

    def _chunks(self) -> int:
        return int(self.chunks) if self.chunks else numba.get_num_threads()

    def _begin_step(self, dt):
        if self.xp.size:
            ks.surface_velocity(self.xp, self.h, self.m, self.dx, self.h_dry, self.ratio, self._vp)

    def _stage(self, U0, U, a0, a1, dt, qsrc, Uout):
        """Fluxes of the stage state (h, m, phi, phiR), then the scalar and bulk updates (no mass source).

        Returns (0, net outflow rate of h, the six boundary rates of :attr:`budget`)."""
        if self.local:  # the friction of (3.14)-(3.17) at the stage's local concentration
            local_friction_params(U[2], self._mix_tab, self.p)
        bnd = self.ws["bnd"]
        # one pass in blocks: bulk primitives and face fluxes, the concentration fluxes and updates
        # of phi (and phi_R), then the bulk update (kt1d_scalars.stage_block)
        args = (*U0, *U, self.face_rules, self.theta, self.half_gc, self.nu, self.sqrt_gc, a0, a1, dt, self.dx,
                self.g_sin, self.gc, self.h_dry, self.law, self.p, self.kind, self.A, self.tracer_on, *Uout, bnd)
        if self._par():
            self.clipped += ks.stage_parallel(*args, self._chunks())
        else:
            self.clipped += ks.stage(*args)
        fh0, fh1 = float(bnd[4]), float(bnd[5])
        b = (fh0, fh1, float(bnd[0]), float(bnd[1]), 0.0, 0.0)
        if self.tracer_on:  # red (large tracer) particles: mass flux minus the flux of h phi_R
            b = b[:4] + (fh0 - float(bnd[2]), fh1 - float(bnd[3]))
        return 0.0, b[1] - b[0], b

    def _end_step(self, dt, s0, s1):
        bd = self.budget
        for k, (a, c) in zip(("in_h", "out_h", "in_s", "out_s", "in_r", "out_r"), zip(s0[2], s1[2])):
            bd[k] += 0.5 * dt * (a + c)
        if self.xp.size:  # Heun, consistent with SSP-RK2: x* = x + dt v(x, t); x' = x + dt/2 (v(x, t) + v(x*, t + dt))
            xs = self.xp + dt * self._vp
            ks.surface_velocity(xs, self.h, self.m, self.dx, self.h_dry, self.ratio, self._vp1)
            self.xp = self.xp + 0.5 * dt * (self._vp + self._vp1)

    # ------------------------------------------------------------- budgets
    def volumes(self) -> dict:
        """Volumes per unit width [m^2]: bulk, small particles, large particles, red (phi_R < 1) particles."""
        h = self.h[2:-2]
        hs = h * self.phi[2:-2]
        out = {"h": float(np.sum(h)) * self.dx, "small": float(np.sum(hs)) * self.dx}
        out["large"] = out["h"] - out["small"]
        out["red"] = float(np.sum(h * (1.0 - self.phiR[2:-2]))) * self.dx if self.tracer_on else 0.0
        return out

    def full_state(self) -> dict:
        return {"h": self.h[2:-2].copy(), "hu": self.m[2:-2].copy(), "phi": self.phi[2:-2].copy(),
                "phiR": self.phiR[2:-2].copy(), "xp": self.xp.copy()}

    def state_dict(self) -> dict:
        d = super().state_dict()
        d["budget"] = dict(self.budget)
        d["tracer_on"] = self.tracer_on
        d["clipped"] = self.clipped
        return d

    def load_state_dict(self, d: dict) -> None:
        super().load_state_dict(d)
        self.budget = {k: float(v) for k, v in d["budget"].items()}
        self.tracer_on = bool(d["tracer_on"])
        self.clipped = int(d["clipped"])

    def restore(self, st: dict) -> None:
        self.h[2:-2] = st["h"]
        self.m[2:-2] = st["hu"]
        self.phi[2:-2] = st["phi"]
        self.phiR[2:-2] = st["phiR"]
        self.xp = np.array(st["xp"], dtype=np.float64)
        self._vp = np.zeros_like(self.xp)
        self._vp1 = np.zeros_like(self.xp)


# ---------------------------------------------------------------------------
_mix_k = nb.njit(cache=True, inline="always")(mixture_weight)  # the weighting of materials, compiled


@nb.njit(cache=True, error_model="numpy", boundscheck=False)
def local_friction_params(phi, tab, P):
    """Coupling "local": row i of the packed dynamic-law parameters P (:func:`thesislib.friction.friction_params`
    order) from the concentration phi[i] of padded cell i, by the mixture rules (3.14)-(3.17)
    (:func:`thesislib.materials.mixture_weight` of the rows of :func:`thesislib.materials.constituent_table`:
    zeta1, zeta2, beta, L; mu = tan(zeta), beta* = beta).  mu3 (NaN), Gamma (0) and kappa (1) stay as packed."""
    for i in range(phi.shape[0]):
        ph = phi[i]
        P[i, fr.P_MU1] = math.tan(_mix_k(ph, tab[0, 0], tab[0, 1]))
        P[i, fr.P_MU2] = math.tan(_mix_k(ph, tab[1, 0], tab[1, 1]))
        b = _mix_k(ph, tab[2, 0], tab[2, 1])
        P[i, fr.P_BETA] = b
        P[i, fr.P_BETA_STAR] = b
        P[i, fr.P_L] = _mix_k(ph, tab[3, 0], tab[3, 1])


def find_fronts(x: np.ndarray, h: np.ndarray, level: float | None = None) -> np.ndarray:
    """Wave fronts: downward crossings of h through ``level`` (default: the mean of h), with
    linear interpolation between cell centres.  Roll-wave fronts are steep drops from the
    crest to the trough ahead, so this picks one point per front, at sub-cell accuracy."""
    h = np.asarray(h, dtype=np.float64)
    lev = float(np.mean(h)) if level is None else float(level)
    i = np.nonzero((h[:-1] >= lev) & (h[1:] < lev))[0]
    w = (h[i] - lev) / (h[i] - h[i + 1])
    return x[i] + w * (x[i + 1] - x[i])


def tracer_region(p: RollWaves1DParams, x: np.ndarray, h: np.ndarray) -> tuple:
    """(x0, x1) of the tracer region: ``tracer_x`` itself, or shifted to the first front downstream
    of ``tracer_front_x`` (level: the mean thickness downstream of it)."""
    x0, x1 = p.tracer_x
    if p.tracer_front_x is None:
        return float(x0), float(x1)
    sel = x >= p.tracer_front_x
    fr_ = find_fronts(x[sel], h[sel])
    if fr_.size == 0:
        raise ValueError(f"no wave front downstream of tracer_front_x = {p.tracer_front_x} m at t = {p.tracer_t} s")
    xf = float(fr_[0])
    a, b = xf + x0, xf + x1
    if not (0.0 <= a and b <= p.Lx):
        raise ValueError(f"the tracer region ({a:.4g}, {b:.4g}) m anchored at the front x = {xf:.4g} m "
                         "leaves the domain")
    return a, b


def _spacetime_times(p: RollWaves1DParams) -> np.ndarray:
    if p.spacetime_start is None:
        return np.zeros(0)
    n = int(math.floor((p.t_end - p.spacetime_start) / p.spacetime_every + 1e-9)) + 1
    return p.spacetime_start + p.spacetime_every * np.arange(max(n, 0))


def _events(p: RollWaves1DParams) -> np.ndarray:
    ev = {float(p.t_end)}
    ev.update(float(t) for t in p.output_times if 0.0 < t < p.t_end)
    ev.update(float(t) for t in _spacetime_times(p) if 0.0 < t < p.t_end)
    if p.tracer_t is not None and 0.0 < p.tracer_t < p.t_end:
        ev.add(float(p.tracer_t))
    return np.array(sorted(ev))


def _st_slice(p: RollWaves1DParams) -> slice:
    x = p.grid()
    a, b = p.spacetime_x
    i0 = int(np.searchsorted(x, a))
    i1 = int(np.searchsorted(x, b, side="right"))
    return slice(i0, i1, int(p.spacetime_stride))






# result arrays: dimensions, CF units, long names (thesislib.results); volumes are per unit width
_V = results.Var
_FIELDS = (("h", "m", "flow thickness"), ("hu", "m2 s-1", "volume flux per unit width h u"),
           ("phi", "1", "depth-averaged small-particle concentration"),
           ("phi_R", "1", "depth-averaged concentration of the non-red particles (red tracer 1 - phi_R)"))
_BUDGET = (("budget_time", "s", "time of the budget record"),
           ("volume", "m2", "bulk volume per unit width"),
           ("inflow_volume", "m2", "bulk volume in through x = 0 since t = 0"),
           ("outflow_volume", "m2", "bulk volume out through x = Lx since t = 0"),
           ("small_volume", "m2", "small-particle volume h phi per unit width"),
           ("small_inflow_volume", "m2", "small-particle volume in through x = 0"),
           ("small_outflow_volume", "m2", "small-particle volume out through x = Lx"),
           ("red_volume", "m2", "red-particle volume h (1 - phi_R) per unit width"),
           ("red_inflow_volume", "m2", "red-particle volume in through x = 0"),
           ("red_outflow_volume", "m2", "red-particle volume out through x = Lx"))
SCHEMA = {
    "x": _V(("x",), "m", "downslope position of the cell centre"),
    "x_spacetime": _V(("x_spacetime",), "m", "downslope position of the space-time cells"),
    "t": _V(("time",), "s", "time of the output frame", name="time"),
    "frames": _V(("time", "field", "x"), axis=1, parts=_FIELDS),
    "particles": _V(("time", "particle"), "m", "surface-particle position (NaN: not released)",
                    name="particle_x"),
    "st_t": _V(("spacetime_time",), "s", "time of the space-time frame", name="spacetime_time"),
    "st_frames": _V(("spacetime_time", "field", "x_spacetime"), axis=1, parts=tuple(
        (f"spacetime_{n}", u, ln) for n, u, ln in (_FIELDS[0], _FIELDS[2], _FIELDS[3]))),
    "st_particles": _V(("spacetime_time", "particle"), "m", "surface-particle position at the space-time frames",
                       name="spacetime_particle_x"),
    "budget_rows": _V(("time", "budget"), axis=1, parts=_BUDGET),
    "probe_x": _V(("probe",), "m", "position of the probe cell centre"),
    "probe_t": _V(("probe_time",), "s", "time of the probe record", name="probe_time"),
    "probe_v": _V(("probe_time", "probe", "field"), axis=2, parts=(
        ("probe_h", "m", "flow thickness at the probe"), ("probe_u", "m s-1", "depth-averaged velocity at the probe"),
        ("probe_phi", "1", "small-particle concentration at the probe"),
        ("probe_phi_R", "1", "non-red concentration phi_R at the probe"))),
    "final_h": _V(("x",), "m", "flow thickness at the end of the run"),
    "final_hu": _V(("x",), "m2 s-1", "volume flux per unit width at the end of the run"),
    "final_phi": _V(("x",), "1", "small-particle concentration at the end of the run"),
    "final_phiR": _V(("x",), "1", "non-red concentration phi_R at the end of the run"),
    "final_particles": _V(("final_particle",), "m", "surface-particle positions at the end of the run"),
}


def run(p: RollWaves1DParams, out: str | os.PathLike | None = None, **options) -> dict:
    """Run one simulation; returns the result dict (also written to ``out`` if given).

    ``options`` are those of :meth:`thesislib.models.runner.Runner.run` (``checkpoint``,
    ``checkpoint_every``, ``checkpoint_every_sim``, ``restart``, ``progress``, ``stop_after_steps``).
    A restarted run gives bit-for-bit the result of an uninterrupted one (same thread count)."""
    s = RollWaveSolver(p)
    odt = np.dtype(p.output_dtype)
    nxp = len(p.particles_x) + 2 if p.tracer_t is not None else 0
    sl = _st_slice(p)
    n_st = len(range(p.nx)[sl])
    probes_i = np.array([int(min(p.nx - 1, max(0, round(x / p.dx - 0.5)))) for x in p.probes], dtype=np.intp)
    pc = probes_i + 2

    def xp_row():
        r = np.full(nxp, np.nan)
        r[: s.xp.size] = s.xp
        return r

    def frame():
        st = s.full_state()
        v, b = s.volumes(), s.budget
        return {"t": s.t, "frames": np.stack([st["h"], st["hu"], st["phi"], st["phiR"]]).astype(odt),
                "particles": xp_row(), "budget_rows": (s.t, v["h"], b["in_h"], b["out_h"], v["small"], b["in_s"],
                                                       b["out_s"], v["red"], b["in_r"], b["out_r"])}

    def st_frame():
        return {"st_t": s.t, "st_frames": np.stack([s.h[2:-2][sl], s.phi[2:-2][sl], s.phiR[2:-2][sl]]).astype(odt),
                "st_particles": xp_row()}

    def probe():
        hh, mm = s.h[pc], s.m[pc]
        u = np.divide(mm, hh, out=np.zeros_like(hh), where=hh > p.h_dry)
        return np.stack([hh, u, s.phi[pc], s.phiR[pc]], axis=1)

    def tracer(run):
        if p.tracer_t is not None and not s.tracer_on and s.t >= p.tracer_t:
            x0, x1 = tracer_region(p, p.grid(), s.h[2:-2])
            s.start_tracer(x0, x1, p.particles_x)
            run.record["tracer_xy"] = [x0, x1]

    trackers = [
        Series("probes", probe, (len(probes_i), 4), t_key="probe_t", v_key="probe_v", every_s=p.probe_every,
               enabled=bool(len(probes_i))),
        Callback("tracer", tracer),
        Frames("frames", p.output_times, record=frame, items={
            "t": ((), np.float64), "frames": ((4, p.nx), odt), "particles": ((nxp,), np.float64),
            "budget_rows": ((10,), np.float64)}),
        Frames("spacetime", _spacetime_times(p), slack=True, record=st_frame, items={
            "st_t": ((), np.float64), "st_frames": ((3, n_st), odt), "st_particles": ((nxp,), np.float64)}),
    ]
    runner = Runner(s, p, trackers=trackers, events=_events(p), state=(s.full_state, s.restore),
                    record={"v0": s.volumes(), "tracer_xy": [math.nan, math.nan]}, desc=p.name or "rollwaves1d")
    if not runner.run(**options):
        return runner.interruption()
    x = p.grid()
    fin = s.full_state()
    info = runner.info(FORMAT)
    info.update({
        "u0": s.u_in,
        "nu": s.nu,
        "nu_3_19": float(fr.nu(p.material)),
        "q0": p.h0 * s.u_in,
        "initial_volumes": runner.record["v0"],
        "final_volumes": s.volumes(),
        "budget": dict(s.budget),
        "tracer_region": list(runner.record["tracer_xy"]),
        "phi_clipped_cells": s.clipped,
    })
    res = {"x": x, "x_spacetime": x[sl], **runner.results(), "probe_x": x[probes_i],
           "final_h": fin["h"], "final_hu": fin["hu"], "final_phi": fin["phi"], "final_phiR": fin["phiR"],
           "final_particles": fin["xp"], "params": json.dumps(info, sort_keys=True)}
    if out is not None:
        results.write(out, res, info, SCHEMA, model="rollwaves1d")
    res["info"] = info
    return res


load = results.load  # read a result file (``info``: the parsed run record)

register_model("rollwaves1d", chapter="ch05", params=RollWaves1DParams, run=run,
               multithreaded=False, warm=lambda: warm())  # warm(): below, with the measurements


# ---------------------------------------------------------------------------
# measurements on the results (one definition each: figures, notebook and tests use them)
def wave_tracks(x: np.ndarray, t: np.ndarray, h_frames: np.ndarray, level: float, max_jump: float):
    """Link the fronts (:func:`find_fronts` at ``level``) of successive frames into tracks:
    a front continues the track whose last front lies behind it by at most ``max_jump``
    (0 <= advance <= max_jump).  Returns a list of (t, x) arrays."""
    tracks: list = []
    open_: list = []
    for k in range(len(t)):
        fx = find_fronts(x, h_frames[k], level)
        new_open = []
        used = set()
        for xf in fx:
            best = None
            for j, tr in enumerate(open_):
                if j in used:
                    continue
                d = xf - tr[-1][1]
                if 0.0 <= d <= max_jump and (best is None or d < xf - open_[best][-1][1]):
                    best = j
            if best is None:
                tr = [(t[k], xf)]
                tracks.append(tr)
            else:
                used.add(best)
                tr = open_[best]
                tr.append((t[k], xf))
            new_open.append(tr)
        open_ = new_open
    return [np.array(tr) for tr in tracks]


def track_speeds(tracks, min_points: int = 5) -> np.ndarray:
    """Least-squares speed of each track with at least ``min_points`` points [m/s]."""
    out = []
    for tr in tracks:
        if len(tr) >= min_points:
            out.append(np.polyfit(tr[:, 0], tr[:, 1], 1)[0])
    return np.array(out)


def last_wave(x: np.ndarray, h: np.ndarray, x_max: float | None = None):
    """The last complete wave before ``x_max`` (default: the end of the domain): the part of the
    profile between the last two fronts; returns (x_back_front, x_front, wavelength, h_max, h_min)."""
    f = find_fronts(x, h)
    if x_max is not None:
        f = f[f <= x_max]
    if f.size < 2:
        raise ValueError("fewer than two wave fronts: no complete wave")
    a, b = float(f[-2]), float(f[-1])
    sel = (x > a) & (x < b)
    return a, b, b - a, float(h[sel].max()), float(h[sel].min())


def wave_speed_from_frames(x, t, h_frames, x_window):
    """Mean front speed in ``x_window`` over the frames: fronts tracked with :func:`wave_tracks`
    (level: the mean thickness of the window, max jump: a quarter of the mean front spacing)."""
    a, b = x_window
    sel = (x >= a) & (x <= b)
    xs = x[sel]
    H = np.asarray(h_frames)[:, sel].astype(np.float64)
    lev = float(H.mean())
    sp = []
    for k in range(len(t)):
        f = find_fronts(xs, H[k], lev)
        if f.size > 1:
            sp.append(np.median(np.diff(f)))
    spacing = float(np.median(sp)) if sp else (b - a)
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    tracks = wave_tracks(xs, t, H, lev, max(0.25 * spacing, 3 * (xs[1] - xs[0])))
    v = track_speeds(tracks)
    v = v[(v > 0) & (v * dt < 0.25 * spacing)]
    return v


def warm() -> None:
    """Compile (or load from the numba cache) the kernels of this model on a tiny grid, both fluxes."""
    for flux in ks.FLUXES:
        for coupling in COUPLINGS:
            for par in (False, True):  # the serial and the parallel kernels (nx >= PARALLEL_MIN_CELLS)
                s = RollWaveSolver(RollWaves1DParams(nx=16, Lx=0.2, perturbation="none", flux=flux, coupling=coupling))
                s.parallel = par
                s.start_tracer(0.05, 0.1)
                s.step()
