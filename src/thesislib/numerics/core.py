r"""Point kernels shared by the 1-D and 2-D Kurganov-Tadmor (2000) solvers.

Everything here is a scalar ``numba.njit(inline='always')`` function, called
from the array kernels of :mod:`.kt1d`, :mod:`.ktradial` and :mod:`.kt2d`, so that the 1-D
roll-wave model, the axisymmetric cone model and the 2-D avalanche model use
the very same arithmetic.

Reconstruction (Kurganov & Tadmor 2000, eq. 2.6 with the generalised minmod)
    s_j = minmod(theta (q_j - q_{j-1}), (q_{j+1} - q_{j-1})/2, theta (q_{j+1} - q_j)),
    q_{j+1/2}^- = q_j + s_j/2,   q_{j-1/2}^+ = q_j - s_j/2,     1 <= theta <= 2.
    The reconstructed variables are the primitive ones (h, u, v); the face
    momenta are m^\pm = h^\pm u^\pm.  With theta <= 2 every face value lies
    between the cell value and its neighbour on that side, so h^\pm >= 0 and
    |u^\pm| is bounded by the cell speeds: no desingularisation is needed.
Numerical flux (KT 2000 eq. 3.4)
    H_{j+1/2} = [f(U^-) + f(U^+)]/2 - a_{j+1/2} [U^+ - U^-]/2,
    with the local speed a_{j+1/2} = max(|u_j| + c_j, |u_{j+1}| + c_{j+1}),
    c = sqrt(g cos(zeta) h), taken from the two neighbouring cells (an upper
    bound of the spectral radius at the reconstructed face values, because
    those lie between the two cell values).
Tangential momentum
    The tangential velocity v is a passive field of the hyperbolic part (it is
    advected by the normal velocity through the shear wave, speed u, not
    u + c), so its flux is the mass flux times the upwind face value,
    H_v = H_h v^{L or R} (as in HLLC; consistent, conservative, and it keeps a
    maximum principle for v).  The KT value [f(U^-) + f(U^+)]/2 - a [hv]/2
    would diffuse tangential momentum with the gravity-wave speed a ~ c: at
    the edge of a leveed channel, where the static levee cell reconstructs v =
    0, that numerical shear stress is a few times the physical nu h^{3/2} one
    on the thesis grid, and the static levee (held by friction) absorbs it, so
    the channel edges freeze inwards.  With the upwinded flux the lateral
    stress at a static/moving face is the physical viscous one.
Static faces (rest flags ST_MOVING, ST_DRY, ST_HELD; :func:`face_speeds`)
    When both neighbours of a face are at rest (zero momentum), their velocity
    slopes vanish, so m^\pm = 0 and the only mass flux left would be the
    numerical diffusion -a (h^+ - h^-)/2.  That term is dropped: mass never
    diffuses between two static cells.
Moving/held faces
    Between a moving cell and a wet cell held at rest, the mass diffusion acts
    at the moving cell's own normal speed |u_n| instead of a = |u| + c (the
    momentum diffusion keeps a).  With the full speed a, a cell marginally
    above yield next to held cells (a levee flank at the brink of (B 4)) found
    a spurious equilibrium: the momentum diffusion at speed c ~ sqrt(g h cos)
    held it at a creep speed ~ (force excess) dy/c, and the mass diffusion
    a (h^+ - h^-)/2, anti-diffusive at the kinks of the theta = 2
    reconstruction, cancelled its advective mass flux h u/2, so the slope that
    drove it was never relieved and it crept for ever (about 1 % of the
    channel velocity after the drainage of fig. 3.15, independent of dt,
    halving with dy).  With the mass diffusion scaled by the cell's own speed
    the advection wins, the slump relieves the slope and the cell stops
    (tests/numerics/test_numerics.py, levee flanks).  The mass flux stays conservative
    and positivity-preserving: the moving cell's outflow is at most its upwind
    flux h u, and the held cell loses at most h |u_n|/2 per unit length.
    Faces next to dry cells (wet/dry fronts) keep the standard speed a.
Slow faces
    For the same reason, between two moving cells that are both slow
    (Fr = |u|/c < fr_slow = beta*, the velocity-weakening intermediate regime
    of the basal law, where no steady flow is stable) the mass diffusion is
    scaled by max(Fr)/beta*: it tends continuously to the rule for static
    faces as the flow stops and is the standard KT one from Fr = beta* up.
    Without it, slowly slumping cells on the outer levee flanks found the same
    spurious equilibrium between their downslope advection and a mass diffusion
    at speed c (about 0.2 mm/s after the drainage on a 500 x 150 grid).  The
    momentum diffusion keeps the speed a everywhere (stability).
Switches (run parameters ``held_face``, ``slow_face`` of the models; :func:`face_rules`)
    The held-face rule (the static and the moving/held faces above: on a face
    with no moving cell, or with a held one, the mass diffusion is at the
    larger normal speed of the two cells, which is 0 when both are at rest)
    and the slow-face rule can each be switched off; both are on by default.
    With both off every face uses the standard KT local speed a for mass and
    momentum (Kurganov & Tadmor 2000, the scheme of the thesis).  Both rules
    are conservative, positivity-preserving and vanish as dx -> 0 in smooth
    flow, but in the stick-slip erosion-deposition regime (Q_M = 16 g/s) they
    change the wave period that a grid reaches: docs/architecture.md, face
    rules, and the chapter-3 scheme study.
Friction (ch. 3 eqs 2.5-2.6; :func:`project_cell`, the end of every cell update)
    After the explicit part of a stage, q* = (m*, n*),
        q <- max(0, 1 - tau mu g cos(zeta) h / |q*|) q*,
    a vector projection.  For a cell at rest at the start of the stage mu is the
    maximum static friction mu_start(h), so the cell is held at exactly zero
    momentum whenever the full discrete driving force |F| = |q*|/tau is at most
    mu_start(h) g cos(zeta) h, and otherwise starts in the direction of F
    (eq. 2.6).  For a moving cell mu = mu_b(h, Fr) with Fr from the stage's
    start state; a steady state therefore balances exactly, whatever the step.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from ..friction import P_BETA, P_GAMMA, P_L, P_MU1, P_MU2, P_TAN_DELTA, mu_basal_p, mu_dynamic_k, mu_start_p

# friction laws understood by the solvers
LAW_NONE = 0  # frictionless (Ritter dam break)
LAW_BASAL = 1  # three-regime law of ch. 3 eqs 2.7-2.12 (mu_basal_p; static: mu_start_p)
LAW_DYNAMIC = 2  # dynamic law only (ch. 5, Pouliquen & Forterre 2002): mu_D(h, Fr), at rest mu_D(h, 0)
LAW_COULOMB = 3  # constant Coulomb coefficient p[P_TAN_DELTA] = tan(delta) (Faccanoni & Mangeney 2012 test)

LAWS = {"none": LAW_NONE, "basal": LAW_BASAL, "dynamic": LAW_DYNAMIC, "coulomb": LAW_COULOMB}

H_DRY = 1e-5  # m, the thesis's wet/dry threshold (ch. 3 section 4.1)
CFL_THESIS = 0.225
THETA_THESIS = 2.0


@nb.njit(inline="always", cache=True)
def minmod3(a, b, c):
    """Minmod of three numbers: the smallest when all three are > 0, the largest when all are
    < 0, else 0.0; with plain comparisons (no NaN-aware min/max), written as selects so that
    the compiler need not branch."""
    lo = b if b < a else a
    lo = c if c < lo else lo
    hi = b if b > a else a
    hi = c if c > hi else hi
    r = lo if lo > 0.0 else 0.0
    return hi if hi < 0.0 else r


@nb.njit(inline="always", cache=True)
def gt_max(acc, x):
    """``x`` where x > acc, else ``acc`` (a plain comparison: a NaN never enters, and from acc = 0.0
    the result is the largest positive x or +0.0, whatever the order: maxima folded this way in any
    grouping are the same bits; the kernels fold their maxima into several accumulators, because
    LLVM does not vectorise a max reduction)."""
    return x if x > acc else acc


@nb.njit(inline="always", cache=True)
def limited_slope(qm, q0, qp, theta):
    """Generalised minmod slope (undivided) of a cell with neighbours qm, qp."""
    return minmod3(theta * (q0 - qm), 0.5 * (qp - qm), theta * (qp - q0))


@nb.njit(inline="always", cache=True)
def kt_flux(hL, uL, vL, hR, uR, vR, a, ah, half_gc):
    """KT flux through a face whose normal velocity is u and tangential v.

    Returns (mass, normal momentum, tangential momentum) fluxes; the tangential
    one is the mass flux times the upwind tangential velocity (module doc).  ``a`` is the
    momentum-diffusion speed (the local speed), ``ah`` the mass-diffusion speed
    (:func:`face_speeds`)."""
    mL = hL * uL
    mR = hR * uR
    fh = 0.5 * (mL + mR) - 0.5 * ah * (hR - hL)
    fm = 0.5 * (mL * uL + half_gc * hL * hL + mR * uR + half_gc * hR * hR) - 0.5 * a * (mR - mL)
    # tangential momentum: carried by the mass flux, upwinded (the shear wave moves at u, not u + c)
    fn = fh * (vL if fh >= 0.0 else vR)
    return fh, fm, fn


# rest flags of a cell (array ``st`` of the kernels)
ST_MOVING = 0.0  # non-zero momentum
ST_DRY = 1.0  # h <= h_dry (momentum zero)
ST_HELD = 2.0  # wet, exactly zero momentum (at rest, held by friction or about to start)


@nb.njit(inline="always", cache=True)
def rest_flag(h, at_rest, h_dry):
    """ST_MOVING, ST_DRY or ST_HELD (module doc, static faces)."""
    if not at_rest:
        return ST_MOVING
    if h > h_dry:
        return ST_HELD
    return ST_DRY


@nb.njit(inline="always", cache=True)
def face_speeds(a, st0, st1, un0, un1, q0, q1, c0, c1, rules):
    """Numerical-diffusion speeds (momentum, mass) of a face (module doc, static faces).

    ``a``: the KT local speed; ``st0, st1``: rest flags of the two cells;
    ``un0, un1``: their velocities normal to the face; ``q0, q1``: their squared
    speeds |u|^2 and ``c0, c1`` their wave speeds; ``rules = (held, fr_slow)``
    (packed by :func:`face_rules`): ``held`` != 0 switches the held-face rule on
    (faces with no moving cell or with a held one), ``fr_slow`` > 0 the slow-face rule (the
    Froude number below which a flow is slow, beta* of the basal law).  With ``rules = (0, 0)``
    both speeds are the standard KT local speed ``a`` on every face."""
    held, fr_slow = rules
    if held != 0.0:
        if st0 != ST_MOVING and st1 != ST_MOVING:
            return a, 0.0  # two cells at rest (or dry): no mass diffusion
        if st0 == ST_HELD or st1 == ST_HELD:
            # a moving cell next to a wet cell at rest: mass diffusion at the moving cell's own speed
            u0 = abs(un0)
            u1 = abs(un1)
            return a, (u0 if u0 > u1 else u1)
    if fr_slow > 0.0 and st0 == ST_MOVING and st1 == ST_MOVING:
        b0 = fr_slow * c0
        b1 = fr_slow * c1
        if q0 < b0 * b0 and q1 < b1 * b1:
            # two slow cells: mass diffusion scaled by max(Fr)/fr_slow
            f0 = math.sqrt(q0) / c0
            f1 = math.sqrt(q1) / c1
            return a, a * ((f0 if f0 > f1 else f1) / fr_slow)
    return a, a


def face_rules(held_face: bool = True, slow_face: bool = True, fr_slow: float = 0.0) -> tuple:
    """The packed ``rules`` argument of :func:`face_speeds` (and of the face-flux kernels):
    ``(1.0 or 0.0, fr_slow or 0.0)``.  ``fr_slow``: the slow-face threshold of the friction law
    (beta* for the basal law, 0 for a law without one: the slow-face rule then does nothing).
    Raises ValueError unless both switches are true or false."""
    for name, v in (("held_face", held_face), ("slow_face", slow_face)):
        if not isinstance(v, (bool, np.bool_)):
            raise ValueError(f"{name} (face rule of numerics.core.face_speeds) must be true or false, got {v!r}")
    if not (fr_slow >= 0.0 and math.isfinite(fr_slow)):
        raise ValueError(f"fr_slow (slow-face Froude threshold) must be a finite number >= 0, got {fr_slow!r}")
    return (1.0 if held_face else 0.0, float(fr_slow) if slow_face else 0.0)


@nb.njit(inline="always", cache=True)
def face_coef(A, B):
    """Face value of h^{3/2} for the viscous flux: the harmonic mean 2AB/(A+B).

    Second-order accurate where h is smooth, zero next to a dry cell, and never
    more than twice the smaller neighbour, which bounds the explicit viscous
    step by 1/(4 nu sqrt(h_max) (1/dx^2 + 1/dy^2))."""
    s = A + B
    if s > 0.0:
        return 2.0 * A * B / s
    return 0.0


@nb.njit(inline="always", cache=True)
def friction_mu(law, p, h, Fr, at_rest):
    """Friction coefficient used by the projection (from thesislib.friction).

    (The dynamic law calls ``mu_dynamic_k`` directly: one more level of non-inlined njit
    calls, a packed-parameter wrapper, made the 1-D and radial update kernels 2-5 times slower.)"""
    if law == LAW_BASAL:
        if at_rest:
            return mu_start_p(h, p)
        return mu_basal_p(h, Fr, p)
    if law == LAW_DYNAMIC:
        if at_rest:
            return mu_dynamic_k(h, 0.0, p[P_MU1], p[P_MU2], p[P_BETA], p[P_L], p[P_GAMMA])
        return mu_dynamic_k(h, Fr, p[P_MU1], p[P_MU2], p[P_BETA], p[P_L], p[P_GAMMA])
    if law == LAW_COULOMB:
        return p[P_TAN_DELTA]
    return 0.0


@nb.njit(inline="always", cache=True)
def friction_factor(law, p, tau_gc, h, qn, at_rest, Fr):
    """Factor max(0, 1 - tau mu g cos(zeta) h/|q*|) of the vector projection.

    ``tau_gc`` = (stage weight x dt) x g cos(zeta); ``qn`` = |q*|."""
    if law == LAW_NONE:
        return 1.0
    fr = tau_gc * friction_mu(law, p, h, Fr, at_rest) * h
    if qn > fr:
        return 1.0 - fr / qn
    return 0.0


@nb.njit(inline="always", cache=True)
def ssp_combine(a0, q0, a1, q, dt, rate):
    """One conserved value of an SSP-RK2 stage, a0 q0 + a1 (q + dt rate).

    ``q0``: the value at the start of the step, ``q``: at the start of the stage,
    ``rate``: its right-hand side L(U) (flux divergence plus sources); the stage
    weights are (a0, a1) = (0, 1), then (1/2, 1/2) (:class:`.driver.Solver`)."""
    return a0 * q0 + a1 * (q + dt * rate)


def cell_params(p, i):
    """The friction parameters of cell ``i``: ``p`` itself when it is one packed row (the same for
    every cell), row ``p[i]`` when it holds one row per padded cell (a 2-D array; e.g. the "local"
    mixture coupling of :mod:`thesislib.models.rollwaves1d`).  Chosen at compile time (numba
    overload below), so the 1-D case compiles to the very code that passes ``p`` directly."""
    return p if p.ndim == 1 else p[i]


@nb.extending.overload(cell_params, inline="always")
def _cell_params_ol(p, i):
    if p.ndim == 1:
        return lambda p, i: p
    return lambda p, i: p[i]


@nb.njit(inline="always", cache=True)
def project_cell(law, p, tau_gc, h_dry, hn, mq, nq, qn, speed, c, at_rest):
    """The last operation on every cell of a stage: wet/dry threshold and friction projection.

    ``hn``: the new thickness; ``(mq, nq)``: the explicit new momentum q* (``nq`` = 0 in 1-D),
    ``qn`` = |q*|; ``speed`` = |u| and ``c`` of the stage-start state, ``at_rest``: its momentum
    is exactly zero; ``tau_gc`` = (a1 dt) g cos(zeta).  Returns the momentum to store: zero
    in a cell at or below ``h_dry``, else f q* with f of :func:`friction_factor` (module doc).
    The callers compute ``qn`` and ``speed`` with the expressions of their dimension (the
    results are only used in wet cells)."""
    if hn > h_dry:
        Fr = 0.0
        if not at_rest:
            Fr = speed / c
        f = friction_factor(law, p, tau_gc, hn, qn, at_rest, Fr)
        return mq * f, nq * f
    return 0.0, 0.0


# ---- the active set (numerics.driver): cells that a stage provably leaves as they are
HELD_MARGIN = 1e-9  # relative margin of the static-friction test below (rounding is ~1e-15)
_RATE_MIN = 1e-150  # a non-zero rate below this (or above 1/_RATE_MIN) is not trusted to scale with dt
_H_NORMAL = 2.0 ** -1021  # h at least this: h/2 is a normal number, so h/2 + h/2 == h exactly


@nb.njit(inline="always", cache=True)
def same_bits(a, b):
    """a and b are the same float64, bit for bit (== plus the sign of zero; a NaN is never the same)."""
    return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)


@nb.njit(inline="always", cache=True)
def rest_is_fixed(law, p, gc, h_dry, h, m, n, rh, rm, rn):
    """True when the stage update of a cell at rest gives a result that depends on neither dt nor
    the stage weights (a0, a1), given the cell's state U = (h, m, n) at the start of the stage, the
    same state U0 at the start of the step, no mass source in the cell, and the explicit rates
    (rh, rm, rn) of L(U) (flux divergence and gravity; functions of the stencil's state alone).

    The conditions (the update is ``ssp_combine`` then :func:`project_cell`):
      * at rest, m = n = 0 (either sign), and rh = 0: hn = a0 h + a1 (h + dt rh) = h exactly,
        for h = +0 or h >= 2^-1021 (h/2 + h/2 == h);
      * dry (h <= h_dry): the momentum stored is the literal (0, 0);
      * wet with rm = rn = 0: q* is a signed zero whose sign follows from the signs of m and
        the rates alone, for either stage;
      * wet and held: |(rm, rn)| <= (1 - HELD_MARGIN) mu_start(h) g cos(zeta) h (the factor of
        :func:`friction_factor` is 0 for every tau = a1 dt: the rounding of q* = a1 dt (rm, rn)
        and of tau mu g cos h is ~1e-15 relative, far inside the margin, and the ratio of the two
        does not depend on a1 dt); the stored momentum is then a zero with the sign of the rate,
        |rm|, |rn| zero or in [1e-150, 1e150] so that dt rm is a normal number for dt > 1e-150 s.
    A cell that is also left unchanged (bit for bit) by one stage is then a fixed point of every
    later stage whose stencil inputs are the same."""
    if not (m == 0.0 and n == 0.0 and rh == 0.0):
        return False
    if not (h >= _H_NORMAL or (h == 0.0 and math.copysign(1.0, h) > 0.0)):
        return False
    if h <= h_dry or (rm == 0.0 and rn == 0.0):
        return True
    for r in (rm, rn):
        a = abs(r)
        if a != 0.0 and not (_RATE_MIN <= a <= 1.0 / _RATE_MIN):
            return False
    if law == LAW_NONE:
        return False
    bound = gc * friction_mu(law, p, h, 0.0, True) * h
    return math.sqrt(rm * rm + rn * rn) <= (1.0 - HELD_MARGIN) * bound
