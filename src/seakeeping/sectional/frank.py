"""Frank's close-fit source method for the heave added mass and damping of ship sections.

The section contour (from the offsets, :mod:`seakeeping.sectional.contour`) is cut into N straight
segments per side, equally spaced in arc length, each carrying a constant-strength pulsating
source; the strengths follow from the body boundary condition at the segment midpoints
(Frank 1967). Coordinates: z = x + i y, y up, fluid in y < 0, free surface y = 0, nu = omega^2/g,
time factor e^{i omega t}. The deep-water heave Green function of a unit source at zeta is

    G = ln|z - zeta| - ln|z - conj(zeta)| - 2 PV int_0^inf e^{k(y+eta)} cos k(x-xi) / (k - nu) dk
        + 2 pi i e^{nu(y+eta)} cos nu(x-xi),

which satisfies dG/dy = nu G on y = 0, tends to ln r1 + ln r2 as nu -> 0 and to ln(r1/r2) as
nu -> infinity, and behaves as 2 pi i e^{nu(y+eta)} e^{-i nu |x-xi|} far away (outgoing waves;
the i multiplies the time factor, not the plane). With q = -i (z - conj(zeta)) (Re q <= 0) the
principal-value integral is, in closed form,

    J(q) = PV int_0^inf e^{kq}/(k - nu) dk = e^{nu q} [E1(nu q) + i pi sgn(Im q)] = -e^{nu q} Ei(-nu q),

analytic in Re q < 0 (E1 on its principal branch; evaluated by the vectorised series / continued
fraction of :mod:`seakeeping.sectional.ursell_tasai`). Along a straight segment conj(zeta) is
linear in the arc length, and J' = nu J - 1/q, so every segment integral is closed-form in the
endpoint values (as in Frank's paper):

    int J ds = -i e^{ia} [K]_A^B,  K = (J + ln(-q))/nu;   d/dz of it: the same with J for K,

and the Rankine parts are the integrals of the logarithm (H(w) = w ln w - w in the segment's
own frame, so no branch cut is crossed). The normal velocity at a segment's own midpoint is pi
times its strength (the limit from the fluid side). Symmetry: the port segments are the mirror
images with the same strengths, so N unknowns per section.

Irregular frequencies (where the interior Dirichlet problem has eigenvalues and a source
distribution on the contour alone is not unique) are suppressed with an interior lid (Ohmatsu
1975): more sources on the interior waterline y = 0, |x| < B/2, and the condition phi = 0 at the
lid's midpoints. The exterior problem is unchanged (the Green function satisfies the
free-surface condition everywhere on y = 0, the lid lies inside the body), and the interior
problem becomes a Dirichlet problem without eigenvalues. ``lid=False`` gives Frank's original
method (to show the irregular frequencies in tests).

Frequencies: the wave parts of the system matrix are not computed at every frequency. At a
source-field pair, J = [B(nu) + i pi sgn(Im q) A(nu)] - ln(nu) A(nu) with A = e^{nu q} and
B = e^{nu q} (E1(nu q) + ln nu) = e^{nu q} (-gamma - ln q + Ein(nu q)) both entire in nu, and
each matrix entry is real-linear in J, e^{nu q} and ln(-q), times 1 (velocities) or 1/nu
(potentials). So the entries are P1(nu) - ln(nu) P2(nu) + i P3(nu) (over nu for potentials),
P1, P2, P3 entire, computed at Chebyshev points spanning the frequencies' nu and interpolated
(barycentric formula); the number of points follows from a bound of e^{nu q}'s Chebyshev
coefficients (23 for the 200-frequency Wigley III case instead of 200; no interpolation when
that is not fewer than the frequencies). ln nu, 1/nu, the Rankine parts, the solution and the
coefficients are computed at every frequency; the far field's e^{i nu conj(zeta)} at the segment
ends is interpolated like the entries. Equal to the direct evaluation to ~1e-14 of the peaks
(``interpolate=False`` keeps it as the reference). In the
series region of E1 (as in :mod:`~seakeeping.sectional.ursell_tasai`) e^{u/2} is a product of a
field-point and an end factor, so no exponential is taken per pair.

Hydrodynamic quantities (heave velocity V = 1): potential phi at the midpoints, pressure
p = -i omega rho phi, a33 = -2 rho Re(sum phi n_y ds), b33 = 2 rho omega Im(sum phi n_y ds)
(midpoint rule over the starboard segments, times two), and the radiated-wave ratio
Abar = nu |2 pi sum_j Q_j int_j e^{i nu conj(zeta)} ds| from the far field. The damping is
from the pressure, so the energy identity b33 = rho g^2 Abar^2/omega^3 is a check of the
solution (``energy_residual``), reported per section where it fails by more than about 1 % of
a typical peak (as for the multipoles).

References
----------
Frank, W. (1967) Oscillation of cylinders in or below the free surface of deep fluids.
Naval Ship Research and Development Center, Washington, report 2375.
Ohmatsu, S. (1975) On the irregular frequencies in the theory of oscillating bodies in a free
surface. Papers of the Ship Research Institute, Tokyo, 48.
Wehausen, J.V. and Laitone, E.V. (1960) Surface waves. Handbuch der Physik 9, Springer (the
2-D pulsating-source potential).
Journée, J.M.J. and Adegeest, L.J.M. (2003) Theoretical manual of strip theory program SEAWAY
for Windows. TU Delft report 1370 (Frank close-fit method as a section option).
Trefethen, L.N. (2013) Approximation theory and approximation practice. SIAM (Chebyshev
interpolation of entire functions, the barycentric formula).
"""

from __future__ import annotations

import logging
import math
import warnings

import numpy as np

from seakeeping.diagnostics import Diagnostic, SeakeepingWarning

from .closefit import SectionCoefficients, _lewis_diagnostics_of, _warn_fallbacks
from .contour import contour_problems, resample_contour
from .lewis import fit_lewis_forms
from .ursell_tasai import (_EULER_GAMMA, _SERIES_LIMIT, _SERIES_RADIUS, _check_inputs, _damping_scale, _frequencies,
                           _series_coefficients, _series_terms, _solve, _wave_functions)

logger = logging.getLogger(__name__)

__all__ = ["FrankEnergyWarning", "frank_coefficients"]

#: Default segments per half-section (the issue's ~20).
SEGMENTS = 20
#: Frank's result is used where nu h <= FRANK_MAX_NU_H (h the longest of the N segments, i.e.
#: at least ~12 segments per wave length 2 pi/nu); beyond, the section's value at that frequency
#: is its Lewis (Ursell–Tasai) value, with a ``frank_unresolved`` Diagnostic. Measured on the
#: semicircle (20 segments, lid, Richardson): b33 within 1 % of the peak up to nu h = 0.47, and
#: wrong by 22 % of the peak at 0.79 (irregular behaviour of the unresolved wave).
FRANK_MAX_NU_H = 0.5
#: The lid covers |x| < LID_EXTENT B/2: a lid reaching the waterline corner admits the
#: singular solution of a source at the body-free-surface intersection (which, at a wall-sided
#: waterline, has no normal velocity on the body) and converged to a wrong a33 (+7 % on the
#: semicircle); 0.8 keeps the lid's sources off the corner and still removed the irregular
#: frequency of the semicircle (measured, tests/test_sections_frank.py).
LID_EXTENT = 0.8
#: Damping mismatch b33 vs rho g^2 Abar^2/omega^3, in b33/(rho A) sqrt(B/2g), above which a
#: section is reported: 0.005 is about 1 % of a typical peak (0.3-0.7), as for the multipoles.
_ENERGY_REPORT = 0.005
#: Size of a batch of (sections, Chebyshev nodes, field points, segment ends) work arrays: small
#: enough for them to stay near the cache, large enough that numpy's per-call overhead does not
#: show. Measured on Wigley III (41 x 200, 20 + 10 segments, one core, machine shared): 5e4
#: elements 256 ms CPU, 1e5 238 ms, 2e5 241 ms, 8e5 312 ms.
_BATCH_ELEMENTS = 200_000
#: Largest m n k of one BLAS matrix product (:func:`_matmul`): OpenBLAS runs products above
#: 65536 x 4 on all cores, and on this shared 2-core machine a second thread that is not
#: scheduled stalls the product, and its spinning afterwards slows the rest of the process:
#: measured, (200 x 54) @ (54 x 1000) 1.8 ms on one thread, 122 ms wall (61 ms CPU) with two
#: under load; the whole method 0.25 s vs 1.5-2 s CPU. In blocks below the limit it stays on
#: the calling thread at the same speed.
_GEMM_SIZE = 200_000
#: The wave parts are interpolated in nu from Chebyshev points (:func:`_node_count`): the degree
#: is the first whose bound on e^{nu q}'s Chebyshev coefficients is below _CHEBYSHEV_TAIL
#: (relative to the largest |e^{nu q}| on the interval), plus _CHEBYSHEV_MARGIN. Measured on
#: the Wigley III case (nu 1.38-25.8 1/m, |q| <= 0.48 m), largest error of the interpolated
#: e^{nu q} E1(nu q) over 30 directions of q, relative to its peak: tail 1e-16 + 2 points: 31
#: points, 3e-15; 1e-14 + 1: 28, 3e-15; 1e-13: 26, 2e-14; 1e-12: 25, 2e-13; 1e-11: 24, 1.5e-12
#: (the bound is close to the error). a33, b33 and Abar of the 41 sections against the direct
#: evaluation at every frequency: 1.0e-14 of their peaks at 1e-13, 9e-13 at 1e-9. 1e-13 keeps
#: the entries four digits inside the 1e-10 of tests/test_sections_frank_interpolation.py.
_CHEBYSHEV_TAIL = 1e-13
_CHEBYSHEV_MARGIN = 0


class FrankEnergyWarning(SeakeepingWarning):
    """Frank's solution fails the energy identity for a section (too few segments?)."""


def _lid_segments(n: int) -> int:
    """Lid segments per side: a quarter of the contour's (at least 3)."""
    return max(3, n // 4)


def frank_coefficients(contours, beam, draft, area, omega, *, rho: float = 1025.0, g: float = 9.81,
                       segments: int = SEGMENTS, lid: bool = True, richardson: bool = True,
                       terms: int = 7, interpolate: bool = True) -> SectionCoefficients:
    """Heave added mass and damping per unit length by Frank's close-fit source method.

    Parameters
    ----------
    contours : sequence of (y, depth) pairs [m]
        Starboard contour of each section, keel (y = 0) to waterline (depth 0).
    beam, draft, area : array_like [m], [m], [m^2]
        B, T, A of each section (for the Lewis fallback and the normalisations).
    omega : array_like [rad/s]
        Frequencies of oscillation (> 0).
    rho : float [kg/m^3]
    g : float [m/s^2]
    segments : int
        Segments per half-section N (>= 3).
    lid : bool
        Suppress the irregular frequencies with an interior lid (default).
    richardson : bool
        Remove the first-order discretisation error by Richardson extrapolation,
        2 R(N) - R(N/2) (default; N must then be even). Constant-strength segments with
        midpoint collocation converge like 1/N here (measured on the semicircle: the error
        halves with every doubling of N, 1.5 % of the peak a33 at N = 20), so the two-level
        combination is the cheap way (+25 % work) to the ~0.2 % the cross-checks need.
    terms : int
        Multipole terms M of the Ursell–Tasai solution for sections computed as Lewis forms.
    interpolate : bool
        Compute the frequency-dependent (wave) parts of the system matrix at Chebyshev points in
        nu and interpolate them to the frequencies (default; equal to the direct evaluation to
        round-off, tests/test_sections_frank_interpolation.py), or compute them at every
        frequency (False; the reference). The solution is computed at every frequency either way.

    Returns
    -------
    SectionCoefficients
        ``added_mass`` [kg/m], ``damping`` [kg/(m s)], ``wave_ratio`` [-], (sections,
        frequencies). A section whose contour cannot be represented (doubles back, crosses
        itself) is computed as its Lewis form (Ursell–Tasai) with a ``frank_fallback`` Diagnostic;
        frequencies the segments do not resolve (nu h > :data:`FRANK_MAX_NU_H`) get the Lewis
        value with a ``frank_unresolved`` Diagnostic; energy-identity failures give
        ``frank_energy`` Diagnostics.

    References
    ----------
    Frank (1967); Ohmatsu (1975); Journée & Adegeest (2003).
    """
    terms = _check_inputs(rho, g, terms)
    if int(segments) != segments or segments < 3 or (richardson and (segments % 2 or segments < 6)):
        raise ValueError(f"segments = {segments!r} must be an integer >= 3 (even and >= 6 with richardson)")
    segments = int(segments)
    w = _frequencies(omega)
    form = fit_lewis_forms(beam, draft, area)
    s = len(form)
    if len(contours) != s:
        raise ValueError(f"{len(contours)} contours for {s} sections")
    out = {key: np.zeros((s, w.size)) for key in ("a33", "b33", "abar")}
    ok = ~form.degenerate
    problems = {}
    for i in np.flatnonzero(ok):
        problem = contour_problems(*contours[i])
        if problem is not None:
            problems[int(i)] = problem
    fallback = np.zeros(s, dtype=bool)
    fallback[list(problems)] = True
    use = np.flatnonzero(ok & ~fallback)
    if use.size:
        levels = [(segments, 1.0)]
        if richardson:
            levels = [(segments, 2.0), (segments // 2, -1.0)]
        for n_seg, factor in levels:
            nodes = np.array([resample_contour(*contours[i], n_seg) for i in use])  # (s', 2, N+1)
            nl = _lid_segments(n_seg) if lid else 0
            per_node = (n_seg + nl) * 2 * (n_seg + nl + 2)
            batch = max(1, _BATCH_ELEMENTS // (per_node * 32))  # sections per batch (~30 nodes)
            for start in range(0, use.size, batch):
                sl = slice(start, start + batch)
                solved = _frank(nodes[sl, 0] + -1j * nodes[sl, 1], w, rho, g, lid, interpolate)
                for key in out:
                    out[key][use[sl]] += factor * solved[key]
    unresolved = np.zeros((s, w.size), dtype=bool)
    if use.size:
        h_fine = np.array([np.hypot(*np.diff(resample_contour(*contours[i], segments), axis=1)).max() for i in use])
        unresolved[use] = (w[None, :] ** 2 / g) * h_fine[:, None] > FRANK_MAX_NU_H
    lewis_rows = fallback | unresolved.any(axis=1)
    if lewis_rows.any():
        idx = np.flatnonzero(lewis_rows)
        solved = _solve(form.a1[idx], form.a3[idx], form.scale[idx], w, rho, g, terms)
        take = fallback[idx, None] | unresolved[idx]
        for key in out:
            out[key][idx] = np.where(take, solved[key], out[key][idx])
    diagnostics = _lewis_diagnostics_of(form, lewis_rows)
    fallback_records = [
        Diagnostic(
            kind="frank_fallback",
            message=(f"section {i + 1}: its contour {problems[i]}; computed as its Lewis form "
                     f"(a1 = {form.a1[i]:.4f}, a3 = {form.a3[i]:.4f}) instead"),
            where={"section_index": int(i), "method": "frank", "reason": problems[i]},
        )
        for i in sorted(problems)
    ]
    diagnostics += fallback_records
    for i in np.flatnonzero(unresolved.any(axis=1) & ~fallback):
        j = int(np.argmax(unresolved[i]))
        diagnostics.append(
            Diagnostic(
                kind="frank_unresolved",
                message=(f"section {i + 1}: {segments} segments do not resolve the radiated wave above "
                         f"omega = {w[j]:.3f} rad/s (nu h > {FRANK_MAX_NU_H}); its Lewis-form values "
                         f"are used at those {int(unresolved[i].sum())} frequencies"),
                where={"section_index": int(i), "omega_from_rad_s": float(w[j]),
                       "frequencies": int(unresolved[i].sum()), "segments": segments},
            )
        )
    _warn_fallbacks(fallback_records, "frank", s)
    energy = rho * g**2 * out["abar"] ** 2 / w**3
    with np.errstate(divide="ignore", invalid="ignore"):
        residual = np.where(out["b33"] != 0.0, energy / out["b33"] - 1.0, 0.0)
    residual = np.where(ok[:, None], residual, 0.0)
    diagnostics += _energy_diagnostics(out["b33"], energy, form, w, segments, lid, rho, g)
    return SectionCoefficients(
        added_mass=out["a33"], damping=out["b33"], wave_ratio=out["abar"], energy_residual=residual,
        omega=w, method="frank", fallback=fallback, diagnostics=diagnostics,
    )


def _energy_diagnostics(b33, energy, form, omega, segments, lid, rho, g) -> list[Diagnostic]:
    ok = ~form.degenerate
    score = np.abs(b33 - energy) / _damping_scale(form, ok, rho, g)[:, None]
    diagnostics = []
    for i in np.flatnonzero(ok & (score.max(axis=1) > _ENERGY_REPORT)):
        j = int(score[i].argmax())
        diagnostics.append(
            Diagnostic(
                kind="frank_energy",
                message=(
                    f"section {i + 1}: Frank's damping from the pressure and from the radiated "
                    f"wave differ by {score[i, j]:.4f} in b33/(rho A) sqrt(B/2g) at omega = "
                    f"{omega[j]:.3f} rad/s ({segments} segments, lid {'on' if lid else 'off'}); "
                    "more segments, or an irregular frequency"
                ),
                where={"section_index": int(i), "omega_rad_s": float(omega[j]),
                       "mismatch_nd": float(score[i, j]), "segments": segments, "lid": bool(lid)},
            )
        )
    if diagnostics:
        message = (f"Frank's method fails the energy identity for {len(diagnostics)} section(s); "
                   "see the diagnostics")
        logger.info(message)
        warnings.warn(message, FrankEnergyWarning, stacklevel=3)
    return diagnostics


def _log_integral(c, length, log_c, log_cl):
    """int_0^L ln(c - t) dt = H(c) - H(c - L), H(w) = w ln w - w (real part used).

    ``log_c``, ``log_cl``: ln c and ln(c - L), computed once by the caller.
    """
    return (c * log_c - c) - ((c - length) * log_cl - (c - length))


def _node_count(half_width: float, radius: float) -> int:
    """Chebyshev–Lobatto points in nu for the wave parts: degree from a bound of the series' tail.

    ``half_width``: h, half the width of the nu interval [1/m] (so h |q| is non-dimensional).

    The wave parts at a source-field pair are entire in nu apart from an explicit ln nu (see
    :func:`_frank`): e^{nu q} and e^{nu q} (E1(nu q) + ln nu). On nu = c + h t, t in [-1, 1],
    e^{nu q} = e^{c q} sum' 2 I_k(h q) T_k(t) with |I_k(h q)| <= I_k(h |q|) <= (x/2)^k / k!
    e^{x^2 / (4 (k + 1))}, x = h |q|, and |e^{c q}| is at most the largest |e^{nu q}| on the
    interval (Re q <= 0). The degree is the first k whose bound is below _CHEBYSHEV_TAIL, plus
    _CHEBYSHEV_MARGIN (the E1 part grows off the real axis like e^{nu q}, and measured it is
    interpolated as accurately: see the constants). ``radius`` [m] is the largest |q| (and |zeta|, for the far field).
    """
    x = half_width * radius
    k = 1
    while k < 4 * x + 8 and (k * math.log(max(0.5 * x, 1e-300)) - math.lgamma(k + 1) + x * x / (4.0 * (k + 1))
                             > math.log(_CHEBYSHEV_TAIL)):
        k += 1
    return k + _CHEBYSHEV_MARGIN + 1  # points = degree + 1


def _chebyshev_interpolation(nu: np.ndarray, radius: float):
    """Nodes nu_m [1/m] and the barycentric interpolation matrix (F, M) onto ``nu``, or (nu, None).

    None (evaluate at every frequency) when the interpolation would need as many points as there
    are frequencies.
    """
    lo, hi = float(nu.min()), float(nu.max())
    m = _node_count(0.5 * (hi - lo), radius)
    if m >= nu.size or hi <= lo:
        return nu, None
    j = np.arange(m)
    nodes = 0.5 * (hi + lo) + 0.5 * (hi - lo) * np.cos(np.pi * j / (m - 1))
    nodes[0], nodes[-1] = hi, lo
    weight = np.where(j % 2 == 0, 1.0, -1.0)
    weight[0] *= 0.5
    weight[-1] *= 0.5
    d = nu[:, None] - nodes[None, :]
    exact = d == 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        t = weight / d
        matrix = t / t.sum(axis=1, keepdims=True)
    hit = exact.any(axis=1)
    matrix[hit] = exact[hit]
    return nodes, matrix


def _matmul(a: np.ndarray, b: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """a @ b (numpy broadcasting of the batch axes) as products of at most _GEMM_SIZE m n k each.

    Row blocks of ``a`` times column blocks of ``b``, so that OpenBLAS keeps every product on
    the calling thread (see _GEMM_SIZE); the same arithmetic as one product, block by block.
    """
    m, k = a.shape[-2:]
    c = b.shape[-1]
    rows = max(1, min(m, _GEMM_SIZE // max(1, 8 * k)))
    width = max(1, _GEMM_SIZE // max(1, rows * k))
    if rows >= m and width >= c:
        return np.matmul(a, b, out=out)
    if out is None:
        out = np.empty(np.broadcast_shapes(a.shape[:-2], b.shape[:-2]) + (m, c), np.result_type(a, b))
    for r in range(0, m, rows):
        for start in range(0, c, width):
            np.matmul(a[..., r:r + rows, :], b[..., start:start + width], out=out[..., r:r + rows, start:start + width])
    return out


def _wave_parts(nu: np.ndarray, field: np.ndarray, ends: np.ndarray, zp: np.ndarray, mirror: np.ndarray,
                shift: complex = 0.0, out=None):
    """e^u and B + shift e^u, B = e^u (E1(u) + ln nu) the entire part, at u = -i nu zp, (S, M, Nf E).

    nu : (M,) [1/m]; field (S, Nf), ends (S, E) complex [m]; zp = |X| + iY (S, Nf E) with
    X + iY = z - conj(zeta); mirror (S, 1, Nf, E): -1 where X < 0. Where the whole batch is
    inside the series region of :func:`~seakeeping.sectional.ursell_tasai._wave_functions`
    (the same test), the same Ramanujan series is summed as the same matrix product, but
    e^{u/2} is a product of a field-point and an end factor, e^{-i nu z/2} e^{i nu conj(zeta)/2}
    (conjugated where X < 0), not an exponential per pair, and
    B = e^u (-gamma - ln(-i zp)) - e^{u/2} sum_n c_n (-u)^n has no ln nu. Otherwise it is
    ``_wave_functions``' e^u E1(u) + ln(nu) e^u. ``out``: optional (e^u, B) arrays to write.
    """
    if out is None:
        out = (
            np.empty((field.shape[0], nu.size, zp.shape[1]), complex),
            np.empty((field.shape[0], nu.size, zp.shape[1]), complex))
    eu_out, b_out = out
    s, nf, n_ends = field.shape[0], field.shape[1], ends.shape[1]
    m = nu.size
    z_abs = np.abs(zp)
    nu_max = float(nu.max(initial=0.0))
    radius = nu_max * float(z_abs.max(initial=0.0))
    margin = 1.0 + 1e-9
    lam = z_abs.min(axis=1)
    separable = (zp.size > 0 and bool(np.all(lam > 0.0))
                 and nu_max * float((z_abs + zp.imag).max()) * margin < _SERIES_LIMIT
                 and radius * margin < _SERIES_RADIUS)
    if separable:
        terms = _series_terms(radius)
        separable = not bool(np.any(terms * np.log(z_abs.max(axis=1) / lam) > 650.0))
    if not separable:
        eu, f = _wave_functions(np.ascontiguousarray(np.broadcast_to(nu, (s, m))), zp)
        eu_out[...] = eu
        np.add(f, (np.log(nu)[None, :, None] + shift) * eu, out=b_out)
        return eu_out, b_out
    c = _series_coefficients(terms)
    half_f = np.exp(-0.5j * nu[None, :, None] * field[:, None, :])  # (S, M, Nf)
    half_e = np.exp(0.5j * nu[None, :, None] * np.conj(ends)[:, None, :])  # (S, M, E)
    e_half = half_f[:, :, :, None] * half_e[:, :, None, :]  # e^{-i nu (z - conj zeta)/2}
    np.multiply(e_half.imag, mirror, out=e_half.imag)  # e^{u/2} (conjugate where X < 0)
    e_half = e_half.reshape(s, m, nf * n_ends)
    eu = np.multiply(e_half, e_half, out=eu_out)
    x = nu[None, :] * lam[:, None]  # (S, M)
    powers = np.empty((s, terms, m))
    powers[:, 0] = c[0] * x
    for k in range(1, terms):
        powers[:, k] = powers[:, k - 1] * x * (c[k] / c[k - 1])
    ray = np.empty((s, terms, zp.shape[1]), complex)  # (i zp / lam)^n, n = 1..N, (S, N, K)
    ray[:, 0] = 1j * zp / lam[:, None]
    for k in range(1, terms):
        np.multiply(ray[:, k - 1], ray[:, 0], out=ray[:, k])
    sum_t = _matmul(np.swapaxes(powers, 1, 2), ray.view(np.float64)).view(complex)  # sum c_n (-u)^n, (S, M, K)
    b = np.multiply(eu, (-_EULER_GAMMA + shift - np.log(-1j * zp))[:, None, :], out=b_out)
    b -= e_half * sum_t
    return eu, b


def _frank(nodes: np.ndarray, omega: np.ndarray, rho: float, g: float, lid: bool,
           interpolate: bool = True) -> dict:
    """Frank's method for sections given by starboard nodes (S, N+1), keel first, complex x + iy.

    The geometry and the Rankine parts are computed once. The wave parts of the system matrix
    are computed at Chebyshev points in nu and interpolated to the frequencies (``interpolate``;
    else at every frequency): at a pair, J = e^{nu q} E1(nu q) + i pi sgn e^{nu q} =
    [B(nu) + i pi sgn A(nu)] - ln(nu) A(nu) with A = e^{nu q} and B = e^{nu q} (E1(nu q) +
    ln nu) = e^{nu q} (-gamma - ln q + Ein(nu q)) both entire in nu, and every matrix entry is
    real-linear in J, e^{nu q} and ln(-q), times 1 (velocities) or 1/nu (potentials). So each
    entry is P1(nu) - ln(nu) P2(nu) + i P3(nu) (times 1/nu for potentials) with P1, P2, P3
    entire: those are interpolated (they converge like the Chebyshev series of e^{nu q}, see
    :func:`_node_count`), and ln nu, 1/nu and the Rankine potentials are applied at each
    frequency (the Rankine velocities, constants, are added at the nodes). The solution, the
    coefficients and the far-field sum are computed at every frequency (its end values
    e^{i nu conj(zeta)} interpolated likewise).
    """
    s, n1 = nodes.shape
    n = n1 - 1
    half_beam = nodes[:, -1].real
    # Sources: body segments (starboard, port mirror), lid segments (starboard, port).
    a_st, b_st = nodes[:, :-1], nodes[:, 1:]
    seg_len = np.abs(b_st - a_st)
    dir_st = (b_st - a_st) / seg_len
    mid = 0.5 * (a_st + b_st)
    normal = -1j * dir_st  # out of the body, into the fluid
    nl = _lid_segments(n) if lid else 0
    if lid:
        lid_nodes = LID_EXTENT * half_beam[:, None] * np.linspace(0.0, 1.0, nl + 1)[None, :] + 0j
        lid_mid = 0.5 * (lid_nodes[:, :-1] + lid_nodes[:, 1:])
    else:
        lid_nodes = np.zeros((s, 0), complex)
        lid_mid = np.zeros((s, 0), complex)
    # Endpoint sets: body starboard, body port, lid starboard, lid port (the lid's shared
    # nodes are computed twice, which keeps the indexing simple).
    ends = np.concatenate([nodes, -np.conj(nodes), lid_nodes, -np.conj(lid_nodes)], axis=1)  # (S, E)
    field = np.concatenate([mid, lid_mid], axis=1)  # (S, Nf)
    nf = field.shape[1]
    ns = n + nl  # unknowns
    d = field[:, :, None] - np.conj(ends)[:, None, :]  # z - conj(zeta), (S, Nf, E)
    x_rel, y_rel = d.real, d.imag
    dir_pt = -np.conj(dir_st)
    # Sign of Im J at each pair (conjugate where X < 0, real where X = 0 (a vertical segment's
    # end above a midpoint)) and of Im e^{nu q} (conjugate where X < 0), (S, 1, Nf, E).
    side = np.sign(x_rel)[:, None]
    mirror = np.where(x_rel < 0.0, -1.0, 1.0)[:, None]
    ln_mq = np.log(-y_rel + 1j * x_rel)[:, None]  # ln(-q), -q = -Y + iX in the right half-plane
    zp = (np.abs(x_rel) + 1j * y_rel).reshape(s, -1)
    # Rankine parts (frequency independent) at the body midpoints from the body segments.
    # (Only the body midpoints: on the lid's, y = 0, the Rankine parts vanish identically.)
    ones_len = seg_len[:, None, :]
    pot_r = np.zeros((s, nf, n))
    vel_r = np.zeros((s, n, n), complex)
    own = np.zeros((s, n, n), dtype=bool)
    own[:, np.arange(n), np.arange(n)] = True
    for a_seg, direction in ((a_st, dir_st), (-np.conj(a_st), dir_pt)):
        dr = direction[:, None, :]
        c = (mid[:, :, None] - a_seg[:, None, :]) * np.conj(dr)
        ci = (mid[:, :, None] - np.conj(a_seg)[:, None, :]) * dr
        if a_seg is a_st:  # own segment: the fluid side of the cut (Im c -> 0-)
            c = np.where(own, c.real - 1e-13j * ones_len, c)
        logs = [np.log(w) for w in (c, c - ones_len, ci, ci - ones_len)]
        pot_r[:, :n] += (_log_integral(c, ones_len, *logs[:2]) - _log_integral(ci, ones_len, *logs[2:])).real
        vel_r += np.conj(dr) * (logs[0] - logs[1]) - dr * (logs[2] - logs[3])
    weight = normal.imag * seg_len  # (S, N): a33, b33 from sum_i phi_i n_y,i ds_i
    nu = omega**2 / g
    if interpolate:
        nu_nodes, to_frequencies = _chebyshev_interpolation(
            nu, max(float(np.abs(zp).max(initial=0.0)), float(np.abs(ends).max(initial=0.0))))
    else:
        nu_nodes, to_frequencies = nu, None
    m = nu_nodes.size
    n_ends = ends.shape[1]
    # Segment integrals as a matrix on the end values: column j (a source) takes
    # direction_j (value at its end - value at its start), for the starboard and port images.
    ends_of = np.zeros((s, n_ends, ns), complex)
    j = np.arange(n)
    for offset, direction in ((0, dir_st), (n1, dir_pt)):
        ends_of[:, offset + j + 1, j] += direction
        ends_of[:, offset + j, j] -= direction
    if lid:
        j = np.arange(nl)
        for offset, sign in ((2 * n1, 1.0), (2 * n1 + nl + 1, -1.0)):
            ends_of[:, offset + j + 1, n + j] += sign
            ends_of[:, offset + j, n + j] -= sign
    # On the interleaved (re, im) end values: (Re, Im)(D v), one real product (the potentials
    # take Im, the velocities both).
    real_map = np.zeros((s, 2 * n_ends, 2 * ns))
    real_map[:, 0::2, :ns] = ends_of.real
    real_map[:, 1::2, :ns] = -ends_of.imag
    real_map[:, 0::2, ns:] = ends_of.imag
    real_map[:, 1::2, ns:] = ends_of.real

    # Wave parts at the nodes: three real-linear images [P1, P2, P3] of each entry, (S, 3, M, ...).
    # [B - i pi A with Im times sgn X, A with Im times sgn X, A with Im times the mirror]: the
    # last two differ only where X = 0 (a vertical segment's end level with a midpoint), so the
    # third is computed only if there is such a pair.
    on_axis = bool(np.any(x_rel == 0.0))
    images = np.empty((s, 3 if on_axis else 2, m, nf, n_ends), complex)
    _wave_parts(nu_nodes, field, ends, zp, mirror, shift=-1j * np.pi,
                out=(images[:, 1].reshape(s, m, -1), images[:, 0].reshape(s, m, -1)))
    sd = side[:, 0][:, None]
    if on_axis:
        images[:, 2] = images[:, 1]
        np.multiply(images[:, 2].imag, mirror[:, 0][:, None], out=images[:, 2].imag)
    np.multiply(images[:, 0].imag, sd, out=images[:, 0].imag)
    np.multiply(images[:, 1].imag, sd, out=images[:, 1].imag)
    mapped = _matmul(images.view(np.float64).reshape(s, -1, nf, 2 * n_ends), real_map[:, None])
    mapped = mapped.reshape(s, -1, m, nf, 2 * ns)
    if not on_axis:
        mapped = mapped[:, [0, 1, 1]]
    pot_factor = np.array([-2.0, -2.0, 2.0 * np.pi])[None, :, None, None, None]  # nu x potentials
    vel_factor = np.array([2.0, 2.0, -2.0 * np.pi])[None, :, None, None, None]
    pot = pot_factor * mapped[..., ns:]  # (S, 3, M, Nf, Ns)
    # nu K = J + ln(-q) (the antiderivative of J, times nu): the ln(-q) part is frequency independent.
    pot[:, 0] += -2.0 * _matmul(ln_mq[:, 0].view(np.float64), real_map[:, :, ns:])[:, None]
    nrm = normal[:, None, None, :, None]
    vel = vel_factor * (nrm.real * mapped[:, :, :, :n, :ns] - nrm.imag * mapped[:, :, :, :n, ns:])
    body_pot = np.einsum("si,skmij->skmj", weight, pot[:, :, :, :n])  # (S, 3, M, Ns)
    pot_rows = np.concatenate([pot[:, :, :, n:].reshape(s, 3, m, nl * ns), body_pot], axis=-1).reshape(s, 3 * m, -1)

    # To the frequencies: X(nu) = P1 - ln(nu) P2 + i P3 (potentials over nu), as one real product
    # of [W, -ln(nu) W] on the interleaved (re, im) values of [P1 + i P3; P2] straight into the
    # system matrix. The Rankine velocities are frequency independent: added to P1 at the nodes
    # (the interpolation reproduces constants).
    nfreq = omega.size
    if to_frequencies is None:
        to_frequencies = np.eye(nfreq)
    with_log = np.concatenate([to_frequencies, -np.log(nu)[:, None] * to_frequencies], axis=1)  # (F, 2M)

    def stacked(x):
        """[P1 + i P3; P2] (S, 2M, C) complex from x = [P1; P2; P3] (S, 3M, C) real."""
        out = np.zeros((s, 2 * m, x.shape[-1]), complex)
        out.real[:, :m] = x[:, :m]
        out.imag[:, :m] = x[:, 2 * m:]
        out.real[:, m:] = x[:, m:2 * m]
        return out.view(np.float64)

    vel = vel.reshape(s, 3, m, n, ns)
    vel[:, 0, :, :, :n] += (vel_r * normal[:, :, None]).real[:, None]
    matrix = np.empty((s, nfreq, ns, ns), complex)
    target = matrix.view(np.float64)[:, :, :n].reshape(s, nfreq, 2 * n * ns)
    if not np.shares_memory(target, matrix):  # pragma: no cover - numpy always gives the view
        raise RuntimeError("system matrix view")
    _matmul(with_log, stacked(vel.reshape(s, 3 * m, n * ns)), out=target)
    pot_values = _matmul(with_log / nu[:, None], stacked(pot_rows)).view(complex)  # (S, F, (NL + 1) Ns)
    matrix[:, :, n:] = pot_values[..., :nl * ns].reshape(s, nfreq, nl, ns)
    body_rank = np.zeros((s, 1, ns))
    body_rank[:, 0, :n] = np.einsum("si,sij->sj", weight, pot_r[:, :n])
    body_row = pot_values[..., nl * ns:] + body_rank  # (S, F, Ns)
    rhs = np.concatenate([normal.imag, np.zeros((s, nl))], axis=1)
    rhs = np.broadcast_to(rhs[:, None, :, None], matrix.shape[:-1] + (1,)).astype(complex)
    strength = np.linalg.solve(matrix, rhs)[..., 0]  # (S, F, N + NL)
    integral = 2.0 * np.sum(body_row * strength, axis=-1)
    a33 = -rho * integral.real
    b33 = rho * omega[None, :] * integral.imag
    # Far field: phi ~ 2 pi i e^{nu y} e^{-i nu x} sum_j Q_j int_j e^{i nu conj(zeta)} ds, the
    # segment integrals (e^{i nu conj(b)} - e^{i nu conj(a)}) e^{ia}/(i nu) from the end values.
    # e^{i nu conj(zeta)} at the ends is entire in nu, |zeta| within the nodes' radius: interpolated.
    wave_at_ends = np.exp(1j * nu_nodes[None, :, None] * np.conj(ends)[:, None, :])  # (S, M, E)
    wave_at_ends = _matmul(to_frequencies, wave_at_ends.view(np.float64)).view(complex)  # (S, F, E)
    amp = 0.0
    for offset, count, direction, cols in (
        (0, n, dir_st, slice(0, n)), (n1, n, dir_pt, slice(0, n)),
    ) + (((2 * n1, nl, 1.0, slice(n, ns)), (2 * n1 + nl + 1, nl, -1.0, slice(n, ns))) if lid else ()):
        step = wave_at_ends[..., offset + 1:offset + count + 1] - wave_at_ends[..., offset:offset + count]
        amp = amp + np.sum(strength[..., cols] * (direction[:, None, :] if np.ndim(direction) else direction) * step,
                           axis=-1)
    amp = amp / (1j * nu)
    abar = nu * 2.0 * np.pi * np.abs(amp)
    return {"a33": a33, "b33": b33, "abar": abar}
