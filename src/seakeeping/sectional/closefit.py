"""Close-fit conformal mapping of ship sections and its Ursell–Tasai heave coefficients.

The Lewis form (two mapping coefficients) is generalised to N coefficients,

    z = Ms (zeta + sum_{n=1..N} a_{2n-1} zeta^-(2n-1)),

which maps the outside of the unit circle onto the outside of the section; on the contour
zeta = exp(i(theta - pi/2)), theta = 0 at the keel and pi/2 at the waterline, so that

    x0(theta) = sum_n b_n Re(zeta^p_n),   y0(theta) = -sum_n b_n Im(zeta^p_n)   (y0 positive down)

with b_0 = Ms, b_n = Ms a_{2n-1}, p_0 = 1, p_n = -(2n-1). The b_n are fitted to the section's
actual contour (from the offsets, :mod:`seakeeping.sectional.contour`) by least squares on the
contour points, with the beam, the draft and the immersed area as constraints:

    x0(pi/2) = sum b_n = B/2,   y0(0) = sum (-1)^n b_n = T,
    A = (pi/2) (b_0^2 - sum_{n>=1} (2n-1) b_n^2),

the same three conditions that define the Lewis form, so N = 2 (three unknowns, three
conditions) is the Lewis form (to round-off; a test). For N > 2 the remaining freedom goes to
the least-squares fit of the contour. The circle-plane angle of each contour point is not
known in advance; it is found by alternating (i) a projection of each point onto the current
mapped contour (Newton steps in theta) with (ii) the constrained least-squares solve (normal
equations with Lagrange multipliers, the quadratic area condition linearised about the last
iterate), starting from the Lewis form, until the coefficients change by less than
:data:`FIT_TOLERANCE` of Ms. This is the iterative least-squares close fit of Tasai (1961)
and de Jong (1973) as used in SEAWAY (Journée & Adegeest 2003); the constraints are our
choice (SEAWAY keeps the area too), made so that the close fit is a strict generalisation of
the Lewis form.

The fitted map must be one-to-one outside the unit circle: dz/dzeta = 0 has no root with
|zeta| > 1 (with s = zeta^2, the roots of b_0 s^N - sum (2n-1) b_n s^(N-n) all lie in |s| <= 1;
for N = 2 these are the Lewis bounds). A section whose contour cannot be represented (see
:func:`~seakeeping.sectional.contour.contour_problems`: a contour that doubles back or crosses
itself), whose fit does not converge, or whose map is not one-to-one is computed as a Lewis
form instead, with a Diagnostic (kind ``close_fit_fallback``): never a crash, never a silent
number.

The radiation problem on the mapped contour is Ursell–Tasai's (the module docstring of
:mod:`seakeeping.sectional.ursell_tasai`): the multipoles generalise directly,

    w_2m = zeta^-2m - i nu' sum_{n=0..N} (2n - 1) a_{2n-1} / (2m + 2n - 1) zeta^-(2m+2n-1),

a_-1 = 1, and :func:`~seakeeping.sectional.ursell_tasai.ursell_tasai_mapped` solves them for any coefficient set (with a1, a3
it is :func:`~seakeeping.sectional.heave_coefficients` to round-off; a test).

References
----------
Tasai, F. (1961) Hydrodynamic force and moment produced by swaying and rolling oscillation of
cylinders on the free surface. Reports of Research Institute for Applied Mechanics, Kyushu
University 9(35) (multi-parameter conformal mapping of ship sections).
de Jong, B. (1973) Computation of the hydrodynamic coefficients of oscillating cylinders.
Netherlands Ship Research Centre TNO, report 145 S (close-fit conformal mapping).
Ursell, F. (1949) On the heaving motion of a circular cylinder on the surface of a fluid.
Q. J. Mech. Appl. Math. 2, 218-231.
Journée, J.M.J. and Adegeest, L.J.M. (2003) Theoretical manual of strip theory program SEAWAY
for Windows. TU Delft Ship Hydromechanics Laboratory, report 1370 (N-parameter conformal
mapping, Ursell–Tasai potentials).
"""

from __future__ import annotations

import contextlib
import contextvars
import copy
import logging
import warnings
from dataclasses import dataclass, field

import numpy as np

from seakeeping.diagnostics import Diagnostic, SeakeepingWarning
from seakeeping.tools.scoped import scoped_cache

from .contour import contour_problems, resample_contour
from .lewis import LewisForm, fit_lewis_forms
from .ursell_tasai import _check_inputs, _damping_scale, _frequencies, _truncation_diagnostics, ursell_tasai_mapped

logger = logging.getLogger(__name__)

__all__ = [
    "CloseFitForm",
    "CloseFitWarning",
    "SectionCoefficients",
    "close_fit",
    "close_fit_coefficients",
    "close_fit_contour",
    "ursell_tasai_mapped",
]

#: The fit stops when no coefficient b_n changed by more than this fraction of Ms.
FIT_TOLERANCE = 1e-9
#: Alternations (projection + constrained solve) before a fit counts as not converged.
FIT_ITERATIONS = 60
#: Contour points per section for the fit (equally spaced in arc length): a few per harmonic
#: of the N = 10 map (highest sin 19 theta) and more than the 11-21 waterlines of our tables.
FIT_POINTS = 64
#: A fit whose rms distance from the contour exceeds this fraction of max(B/2, T) is reported
#: (not rejected): 2 % of the section's size is about the reading accuracy of a body plan.
FIT_REPORT = 0.02


class CloseFitWarning(SeakeepingWarning):
    """A section was computed as a Lewis form because its close fit failed (see diagnostics)."""


@dataclass(frozen=True)
class CloseFitForm:
    """N-parameter conformal maps of a set of sections (arrays over sections).

    Attributes
    ----------
    coefficients : (S, N + 1) [-]
        1, a1, a3, ..., a_{2N-1} (the Lewis a1, a3 and zeros beyond for fallback sections).
    scale : (S,) [m]
        Ms (0 for degenerate sections).
    rms : (S,) [m]
        Root-mean-square distance of the contour points from the mapped contour (the Lewis
        form's for fallback sections).
    iterations : (S,) int
        Gauss-Newton iterations used.
    n_used : (S,) int
        Parameters of each section's map (fewer than asked where the full map was not
        one-to-one; 2 for Lewis fallbacks).
    fallback : (S,) bool
        True where the section is computed as its Lewis form.
    degenerate : (S,) bool
        True where B, T or A is zero.
    lewis : LewisForm
        The Lewis forms (start of the fit, and the fallback).
    diagnostics : list of Diagnostic
        ``close_fit_fallback`` and ``close_fit_residual`` records.
    """

    coefficients: np.ndarray
    scale: np.ndarray
    rms: np.ndarray
    iterations: np.ndarray
    n_used: np.ndarray
    fallback: np.ndarray
    degenerate: np.ndarray
    lewis: LewisForm
    diagnostics: list[Diagnostic] = field(default_factory=list)


@dataclass(frozen=True)
class SectionCoefficients:
    """Sectional heave coefficients of a close-fit method, arrays of shape (sections, frequencies).

    Attributes
    ----------
    added_mass : [kg/m]
    damping : [kg/(m s)]
        From the pressure integral.
    wave_ratio : [-]
        Radiated wave amplitude far away over heave amplitude, Abar.
    energy_residual : [-]
        b33 omega^3 / (rho g^2 Abar^2) - 1 (0 for degenerate sections).
    omega : (frequencies,) [rad/s]
    method : str
        ``"close_fit"`` or ``"frank"``.
    fallback : (sections,) bool
        Sections computed as Lewis forms instead (see ``diagnostics``).
    diagnostics : list of Diagnostic
        Everything doubtful, including the Lewis fallbacks of sections computed as Lewis forms.
    """

    added_mass: np.ndarray
    damping: np.ndarray
    wave_ratio: np.ndarray
    energy_residual: np.ndarray
    omega: np.ndarray
    method: str
    fallback: np.ndarray
    diagnostics: list[Diagnostic] = field(default_factory=list)


def _powers(n_params: int) -> np.ndarray:
    """Exponents p_n of zeta: 1, -1, -3, ..., -(2N - 1)."""
    return np.concatenate([[1], -(2 * np.arange(1, n_params + 1) - 1)])


def _basis(theta: np.ndarray, powers: np.ndarray):
    """Re(zeta^p), -Im(zeta^p) and their theta-derivatives, shape theta.shape + (N + 1,).

    ``powers`` is 1, -1, -3, ...; the powers come from one complex exponential by products
    (zeta^-(2n+1) = zeta^-(2n-1) zeta^-2), which is what makes the fit cheap.
    """
    zeta = np.exp(1j * (theta - 0.5 * np.pi))
    inv = np.conj(zeta)
    zp = np.empty(theta.shape + (powers.size,), dtype=complex)
    zp[..., 0] = zeta
    if powers.size > 1:
        zp[..., 1] = inv
        if powers.size > 2:
            zp[..., 2:] = (inv * inv)[..., None]
            zp[..., 1:] = np.cumprod(zp[..., 1:], axis=-1)
    dzp = 1j * powers * zp
    return zp.real, -zp.imag, dzp.real, -dzp.imag


def _area_gradient(b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A(b) = (pi/2)(b0^2 - sum (2n-1) b_n^2) [m^2] and dA/db, for b of shape (..., N + 1)."""
    weight = np.concatenate([[1.0], -(2.0 * np.arange(1, b.shape[-1]) - 1.0)])
    return 0.5 * np.pi * np.sum(weight * b**2, axis=-1), np.pi * weight * b


def close_fit(contours, beam, draft, area, n_params: int = 10) -> CloseFitForm:
    """Fit N-parameter conformal maps to section contours (see the module docstring).

    Parameters
    ----------
    contours : sequence of (y, depth) pairs [m]
        Starboard contour of each section, keel (y = 0) to waterline (depth 0), e.g. from
        :func:`~seakeeping.sectional.contour.section_contours`.
    beam, draft, area : array_like [m], [m], [m^2]
        B, T and A of each section (the fit keeps them; as for :func:`~seakeeping.sectional.lewis`).
    n_params : int
        Number of mapping coefficients N (>= 2; 2 gives the Lewis form).

    Returns
    -------
    CloseFitForm
        Never raises for a contour it cannot fit: that section falls back to its Lewis form with
        a Diagnostic.

    References
    ----------
    Tasai (1961); de Jong (1973); Journée & Adegeest (2003), SEAWAY theoretical manual.
    """
    if int(n_params) != n_params or n_params < 2:
        raise ValueError(f"n_params = {n_params!r} must be an integer >= 2 (2 is the Lewis form)")
    n_params = int(n_params)
    form = fit_lewis_forms(beam, draft, area)
    s = len(form)
    if len(contours) != s:
        raise ValueError(f"{len(contours)} contours for {s} sections")
    powers = _powers(n_params)
    coeff = np.zeros((s, n_params + 1))
    coeff[:, 0] = 1.0
    coeff[:, 1], coeff[:, 2] = form.a1, form.a3
    ok = ~form.degenerate
    problems: dict[int, str] = {}
    for i in np.flatnonzero(ok):
        problem = contour_problems(*contours[i])
        if problem is not None:
            problems[int(i)] = f"its contour {problem}"
    fit = ok.copy()
    fit[list(problems)] = False
    idx = np.flatnonzero(fit)
    b = coeff * form.scale[:, None]
    rms = np.zeros(s)
    iterations = np.zeros(s, dtype=int)
    converged = np.ones(s, dtype=bool)
    used = np.full(s, n_params)
    if idx.size:
        pts = np.array([resample_contour(*contours[i], FIT_POINTS - 1) for i in idx])  # (s', 2, P)
        todo = np.arange(idx.size)
        last_reason: dict[int, str] = {}
        # Try N, then fewer parameters for the sections whose fit fails; Lewis if none works.
        for n_try in range(n_params, min(n_params, 3) - 1, -1):
            sel = idx[todo]
            b_fit, rms_fit, it_fit, conv_fit = _fit(
                pts[todo, 0], pts[todo, 1], form.beam[sel], form.draft[sel], form.area[sel],
                b[sel, : n_try + 1], _powers(n_try),
            )
            valid = conv_fit & _one_to_one(b_fit)
            for k, i in enumerate(sel):
                if not conv_fit[k]:
                    last_reason[int(i)] = (
                        f"the close fit did not converge in {FIT_ITERATIONS} iterations (last rms "
                        f"deviation {rms_fit[k]:.3g} m)"
                    )
                elif not valid[k]:
                    last_reason[int(i)] = "the fitted map is not one-to-one outside the unit circle"
            good_sel = sel[valid]
            b[good_sel] = 0.0
            b[good_sel, : n_try + 1] = b_fit[valid]
            rms[good_sel], iterations[good_sel], used[good_sel] = rms_fit[valid], it_fit[valid], n_try
            todo = todo[~valid]
            if todo.size == 0:
                break
        for i in idx[todo]:
            problems[int(i)] = last_reason[int(i)] + (
                f" for every N from {min(n_params, 3)} to {n_params}" if n_params > 2 else "")
        reduced = [int(i) for i in idx if used[i] < n_params and int(i) not in problems]
    else:
        reduced = []
    fallback = np.zeros(s, dtype=bool)
    fallback[list(problems)] = True
    good = ok & ~fallback
    scale = np.where(good, b[:, 0], form.scale)
    coeff = np.where(good[:, None], b / np.where(good, b[:, 0], 1.0)[:, None], coeff)
    diagnostics = []
    for i in sorted(problems):
        rms[i] = 0.0
        b[i] = 0.0
        diagnostics.append(
            Diagnostic(
                kind="close_fit_fallback",
                message=(
                    f"section {i + 1}: {problems[i]}; computed as its Lewis form (a1 = "
                    f"{form.a1[i]:.4f}, a3 = {form.a3[i]:.4f}) instead"
                ),
                where={"section_index": int(i), "method": "close_fit", "n_params": n_params,
                       "reason": problems[i]},
            )
        )
    for i in reduced:
        diagnostics.append(
            Diagnostic(
                kind="close_fit_reduced",
                message=(
                    f"section {i + 1}: the {n_params}-parameter map of this contour is not "
                    f"one-to-one (or did not converge); mapped with N = {used[i]} instead "
                    f"(rms deviation {rms[i]:.3g} m)"
                ),
                where={"section_index": i, "n_params": n_params, "n_used": int(used[i])},
            )
        )
    size = np.maximum(0.5 * form.beam, form.draft)
    for i in np.flatnonzero(good & (rms > FIT_REPORT * size)):
        diagnostics.append(
            Diagnostic(
                kind="close_fit_residual",
                message=(
                    f"section {i + 1}: the {n_params}-parameter map deviates from the contour by "
                    f"{rms[i]:.3g} m rms ({100 * rms[i] / size[i]:.1f} % of max(B/2, T)); more "
                    "parameters or a source method (frank) follow the shape closer"
                ),
                where={"section_index": int(i), "rms_m": float(rms[i]), "n_params": n_params},
            )
        )
    return CloseFitForm(
        coefficients=coeff, scale=scale, rms=rms, iterations=iterations, n_used=np.where(good, used, 2), fallback=fallback,
        degenerate=form.degenerate, lewis=form, diagnostics=diagnostics,
    )


def _fit(x, y, beam, draft, area, b, powers):
    """The alternating constrained least-squares fit, batched over sections (see module doc)."""
    s, npts = x.shape
    m = powers.size
    # Start: theta from the arc-length position (keel 0, waterline pi/2), refined below.
    theta = np.linspace(0.0, 0.5 * np.pi, npts)[None, :].repeat(s, axis=0)
    beam_row = np.ones(m)
    draft_row = (-1.0) ** np.arange(m)
    active = np.ones(s, dtype=bool)
    iterations = np.zeros(s, dtype=int)
    b = b.copy()
    for it in range(1, FIT_ITERATIONS + 1):
        ia = np.flatnonzero(active)
        th = theta[ia]
        bx = b[ia, None, :]
        for _ in range(2):  # project the points onto the current contour (Newton in theta)
            sx, cy, dsx, dcy = _basis(th, powers)
            ex = np.sum(sx * bx, axis=-1) - x[ia]
            ey = np.sum(cy * bx, axis=-1) - y[ia]
            tx, ty = np.sum(dsx * bx, axis=-1), np.sum(dcy * bx, axis=-1)
            step = (ex * tx + ey * ty) / np.maximum(tx**2 + ty**2, 1e-300)
            th = np.clip(th - step, 0.0, 0.5 * np.pi)
            th[:, 0], th[:, -1] = 0.0, 0.5 * np.pi
            th = np.maximum.accumulate(th, axis=1)  # keep the points' order along the contour
        theta[ia] = th
        sx, cy, dsx, dcy = _basis(th, powers)
        ex = np.sum(sx * bx, axis=-1) - x[ia]
        ey = np.sum(cy * bx, axis=-1) - y[ia]
        tx, ty = np.sum(dsx * bx, axis=-1), np.sum(dcy * bx, axis=-1)
        tn = np.maximum(np.hypot(tx, ty), 1e-300)
        nx, ny = ty / tn, -tx / tn
        # Gauss-Newton on the normal distances (theta eliminated by the projection), with the
        # beam, draft and (linearised) area conditions as Lagrange constraints.
        dist = nx * ex + ny * ey  # (s', P)
        jac = nx[..., None] * sx + ny[..., None] * cy  # (s', P, m)
        a_now, grad = _area_gradient(b[ia])
        n_a = ia.size
        kkt = np.zeros((n_a, m + 3, m + 3))
        kkt[:, :m, :m] = 2.0 * np.swapaxes(jac, 1, 2) @ jac
        cons = np.stack([np.broadcast_to(beam_row, (n_a, m)), np.broadcast_to(draft_row, (n_a, m)), grad], axis=1)
        kkt[:, :m, m:] = np.swapaxes(cons, 1, 2)
        kkt[:, m:, :m] = cons
        gap = np.stack([0.5 * beam[ia] - b[ia] @ beam_row, draft[ia] - b[ia] @ draft_row, area[ia] - a_now], axis=1)
        rhs = np.concatenate([-2.0 * np.einsum("skm,sk->sm", jac, dist), gap], axis=1)
        with np.errstate(all="ignore"):
            try:
                delta = np.linalg.solve(kkt, rhs[..., None])[..., 0][:, :m]
            except np.linalg.LinAlgError:
                delta = np.stack([_lstsq(k, r)[:m] for k, r in zip(kkt, rhs)])
        change = np.max(np.abs(delta), axis=1) / np.maximum(np.abs(b[ia, 0]), 1e-300)
        b[ia] = np.where(np.isfinite(delta), b[ia] + delta, b[ia])
        iterations[ia] = it
        done = ~np.isfinite(change) | (change < FIT_TOLERANCE)
        active[ia[done]] = False
        if not active.any():
            break
    converged = ~active & np.isfinite(b).all(axis=1)
    sx, cy, _, _ = _basis(theta, powers)
    ex = np.sum(sx * b[:, None, :], axis=-1) - x
    ey = np.sum(cy * b[:, None, :], axis=-1) - y
    rms = np.sqrt(np.mean(ex**2 + ey**2, axis=1))
    # The constraints must hold (a Newton iteration on the area can wander off to nan).
    a_fit, _ = _area_gradient(b)
    size = np.maximum(0.5 * beam, draft)
    held = (np.abs(b.sum(axis=1) - 0.5 * beam) < 1e-9 * size) & (np.abs(a_fit - area) < 1e-8 * size**2)
    return b, rms, iterations, converged & held


def _lstsq(matrix, rhs):
    return np.linalg.lstsq(matrix, rhs, rcond=None)[0]


def _one_to_one(b: np.ndarray) -> np.ndarray:
    """True where dz/dzeta has no zero with |zeta| > 1 (roots in s = zeta^2 inside |s| <= 1)."""
    m = b.shape[1] - 1
    # monic polynomial s^N - sum_n (2n-1) (b_n/b_0) s^(N-n); companion matrices, batched.
    c = -(2.0 * np.arange(1, m + 1) - 1.0) * b[:, 1:] / b[:, :1]  # coefficients of s^(N-1)..s^0
    comp = np.zeros((b.shape[0], m, m))
    comp[:, 0, :] = -c
    if m > 1:
        comp[:, np.arange(1, m), np.arange(m - 1)] = 1.0
    with np.errstate(all="ignore"):
        roots = np.linalg.eigvals(comp)
    # 1e-9: maps on the Lewis bounds themselves (a root on |s| = 1) are accepted, as lewis does.
    return np.isfinite(roots).all(axis=1) & (np.abs(roots).max(axis=1) <= 1.0 + 1e-9)


def close_fit_contour(form: CloseFitForm, n: int = 50) -> tuple[np.ndarray, np.ndarray]:
    """Starboard half of each mapped contour, keel to waterline, ``n`` points equally in theta.

    Returns
    -------
    y, depth : (sections, n) [m], half-breadth and depth below the waterline (positive down).
    """
    theta = np.linspace(0.0, 0.5 * np.pi, int(n))
    sx, cy, _, _ = _basis(theta, _powers(form.coefficients.shape[1] - 1))
    b = form.coefficients * form.scale[:, None]
    return b @ sx.T, b @ cy.T


#: The close fits kept while :func:`cached_close_fits` is active (None: not kept).
_FITS: contextvars.ContextVar[dict | None] = contextvars.ContextVar("close_fits", default=None)


@contextlib.contextmanager
def cached_close_fits():
    """While active (a ``with`` block, or as a decorator), :func:`close_fit_coefficients` fits the
    conformal maps of a set of sections once and reuses them for every later call on equal inputs
    (the same contours, B, T, A and N, compared exactly): the fit depends on the geometry alone,
    not on the frequencies, so a caller that solves the same sections at several frequency grids
    (``method_comparison``: the wave and the forced-oscillation frequencies of every Froude number
    of a hull) fits them once. Each call gets its own deep copy of the fit. Nested use keeps the
    outer cache."""
    with scoped_cache(_FITS):
        yield


def _fit_key(contours, beam, draft, area, n_params) -> tuple:
    """The exact content of :func:`close_fit`'s inputs, as a dict key."""
    arrays = [np.asarray(a, dtype=float) for a in (beam, draft, area)]
    parts: list = [n_params, *((a.shape, a.tobytes()) for a in arrays)]
    for y, depth in contours:
        y, depth = np.asarray(y, dtype=float), np.asarray(depth, dtype=float)
        parts.append((y.shape, y.tobytes(), depth.shape, depth.tobytes()))
    return tuple(parts)


def _close_fit_once(contours, beam, draft, area, n_params) -> CloseFitForm:
    """:func:`close_fit`, from the cache of :func:`cached_close_fits` when one is active."""
    cache = _FITS.get()
    if cache is None:
        return close_fit(contours, beam, draft, area, n_params=n_params)
    try:
        key = _fit_key(contours, beam, draft, area, n_params)
    except (TypeError, ValueError):  # inputs close_fit itself rejects: let it say why
        return close_fit(contours, beam, draft, area, n_params=n_params)
    form = cache.get(key)
    if form is None:
        form = cache[key] = close_fit(contours, beam, draft, area, n_params=n_params)
    return copy.deepcopy(form)


def close_fit_coefficients(contours, beam, draft, area, omega, *, rho: float = 1025.0,
                           g: float = 9.81, terms: int = 7, n_params: int = 10) -> SectionCoefficients:
    """Heave added mass and damping per unit length of close-fit sections (Ursell–Tasai).

    Parameters
    ----------
    contours : sequence of (y, depth) pairs [m]
        Starboard contour of each section (see :func:`close_fit`).
    beam, draft, area : array_like [m], [m], [m^2]
        B, T, A of each section.
    omega : array_like [rad/s]
        Frequencies of oscillation (> 0), scalar or 1-D.
    rho : float [kg/m^3]
    g : float [m/s^2]
    terms : int
        Multipole terms M.
    n_params : int
        Mapping coefficients N (default 10).

    Returns
    -------
    SectionCoefficients
        ``added_mass`` [kg/m], ``damping`` [kg/(m s)], ``wave_ratio`` [-], shape
        (sections, frequencies); diagnostics include the Lewis fallbacks (of sections computed
        as Lewis forms), close-fit fallbacks, poor fits and multipole truncation.

    References
    ----------
    Ursell (1949); Tasai (1961); de Jong (1973); Journée & Adegeest (2003).
    """
    terms = _check_inputs(rho, g, terms)
    w = _frequencies(omega)
    form = _close_fit_once(contours, beam, draft, area, n_params)  # close_fit (cached_close_fits)
    shape = (form.coefficients.shape[0], w.size)
    out = {key: np.zeros(shape) for key in ("a33", "b33", "abar", "res")}
    ok = ~form.degenerate
    if ok.any():
        solved = ursell_tasai_mapped(form.coefficients[ok], form.scale[ok], w, rho=rho, g=g, terms=terms)
        for key in out:
            out[key][ok] = solved[key]
    diagnostics = _lewis_diagnostics_of(form.lewis, form.fallback) + list(form.diagnostics)
    scale = _damping_scale(form.lewis, ok, rho, g)
    energy = rho * g**2 * out["abar"] ** 2 / w**3
    diagnostics += _truncation_diagnostics(out["b33"], energy, scale, w, terms)
    _warn_fallbacks(form.diagnostics, "close_fit", shape[0])
    return SectionCoefficients(
        added_mass=out["a33"], damping=out["b33"], wave_ratio=out["abar"], energy_residual=out["res"],
        omega=w, method="close_fit", fallback=form.fallback, diagnostics=diagnostics,
    )


def _lewis_diagnostics_of(form: LewisForm, used) -> list[Diagnostic]:
    """The Lewis-fallback diagnostics of the sections actually computed as Lewis forms."""
    return [d for d in form.diagnostics if used[d.where["section_index"]]]


def _warn_fallbacks(diagnostics, method: str, total: int) -> None:
    fallen = [d for d in diagnostics if d.kind.endswith("_fallback")]
    if not fallen:
        return
    numbers = ", ".join(str(d.where["section_index"] + 1) for d in fallen)
    message = (
        f"{method}: {len(fallen)} of {total} sections computed as Lewis forms instead (section "
        f"{numbers}, numbered from 1 in input order); see the diagnostics"
    )
    logger.info(message)
    warnings.warn(message, CloseFitWarning, stacklevel=4)
