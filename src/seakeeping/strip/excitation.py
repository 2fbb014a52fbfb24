"""Wave excitation of heave and pitch in head seas: STF's head-seas approximation, with transom.

Waves come from ahead. In the ship's frame (ξ from the CG, forward positive, time factor
e^{iωe t}) the incident wave elevation is ζ = ζa e^{i(ωe t + kξ)}, so its crest is at the CG at
t = 0 and every phase here is relative to that crest (docs/conventions.md). Deep water,
k = ω0²/g, ωe = ω0 + kU.

The head-seas approximation of Salvesen, Tuck & Faltinsen ([1]_, exciting forces for β = 180°;
the form the seed paper [3]_ and Maxsurf Seakeeper's "Salvesen et al. (1970) approximation" [4]_
use) replaces the depth attenuation e^{kz} of the incident wave on a section's contour by
e^{−k s d}, where d is the sectional draft and s = A/(b d) its area coefficient, so that
s d = A/b is the section's mean depth. Per unit wave amplitude and unit length:

    Froude–Krylov   f(ξ) = ρ g b e^{−k s d} e^{ikξ}
    diffraction     h(ξ) = −ω0 (ωe a33 − i b33) e^{−k s d} e^{ikξ}

(h is the force on the section held fixed in the incident flow: the radiation force of a
section moving with minus the water's vertical velocity iω0 ζ e^{−k s d}). STF's forward-speed
correction of the diffraction part gives the transom term and a pitch term:

    F3 = ∫ (f + h) dξ + (U/(iωe)) h(ξA)
    F5 = −∫ ξ (f + h) dξ − (U/(iωe)) ∫ h dξ − (U/(iωe)) ξA h(ξA)

with ξA the transom's position and h(ξA) built from its a33A, b33A. The signs are those of
STF's radiation transom terms (B33 = ∫b33 dξ + U a33A, ...), which the same derivation
reproduces. ``theory="zero_speed_coefficients"`` drops the U terms, ``transom=False`` the transom ones,
exactly as in :func:`~seakeeping.strip.coefficients.salvesen_tuck_faltinsen`.

**Relative-motion excitation** (``theory="ordinary"`` / ``"modified"``; derivation in
docs/strip-theory.md). The water's vertical velocity at the section's (Smith-corrected) mean
depth is v(ξ) = iω0 C(ξ) e^{ikξ}, C the depth attenuation (e^{−k s d} here), and the same
operator D/Dt = iωe − U∂/∂ξ that gives the radiation force gives the wave force
f = ρ g b C e^{ikξ} + D/Dt[c v] + (iωe(a33 − c) + b33) v, c as in
:func:`~seakeeping.strip.coefficients.convective_coefficient`. Integrated by parts, with
h = (iωe a33 + b33) v (identical to the h above)::

    F3 = ∫ (f + h) dξ + U cA v(ξA)
    F5 = −∫ ξ (f + h) dξ − U ξA cA v(ξA) − U ∫ c v dξ

For ``modified`` (c = a33 + b33/(iωe)) this is STF's formula above term by term; ``ordinary``
(c = a33) lacks its (U/(iωe)) b33 parts.

**Pressure integration** (``excitation="pressure_integration"``,
:func:`pressure_integration_wave_terms`): f from the incident pressure integrated over each
section's own contour (:func:`froude_krylov_exact`), C = f/(ρ g b) the contour's own
attenuation for the diffraction part, and the pitch moment of the horizontal Froude–Krylov
force, m5(ξ) = −ik e^{ikξ} ρ g ∫ (z − zG) e^{−k(T−z)} b(z) dz per unit length
(:func:`froude_krylov_pitch_lever`), which closes the long-wave pitch limit to 1.

Two consequences worth knowing (and tested): because s d = A/b, the Froude–Krylov attenuation
at first order in k is exactly the inertia of the displaced water, so in long waves the hull
follows the water (heave → 1, pitch → the wave slope, phase −90°); and when only vertical
forces enter (the head-seas approximation), the long-wave |η5|/(kζa) tends to
(ρg∫ξ²b dξ − C35²/C33)/(C55 − C35²/C33), which is 1 only when KG = KB — the missing horizontal
Froude–Krylov force times its lever (KB − KG) is what a 3-D theory (and pressure integration
here) adds.

:func:`froude_krylov_exact` integrates the Froude–Krylov pressure e^{−k·depth} exactly over the
sections' piecewise-linear contours, to show how far the e^{−k s d} approximation is.

References
----------
.. [1] Salvesen, N., Tuck, E. O. and Faltinsen, O. (1970). Ship motions and sea loads.
   Trans. SNAME 78, 250–287.
.. [2] Journée, J. M. J. and Adegeest, L. J. M. (2003). Theoretical manual of strip theory
   program SEAWAY for Windows. TU Delft Ship Hydromechanics Laboratory, report 1370.
.. [3] Ölmez, A. and Çakıcı, F. (2022). PRADS 2022 (the seed paper), excitation with
   "sectional draft d and area coefficient s = A/(bd)" and transom terms.
.. [4] Bentley/FDS, Seakeeper manual, "Salvesen et al. (1970) approximation" and "Head seas
   approximation" (citing STF Eqs. 32–33).
"""

from __future__ import annotations

import contextlib
import contextvars
import copy
import warnings
from dataclasses import dataclass, field

import numpy as np

from seakeeping import conventions
from seakeeping.diagnostics import Diagnostic, GeometryWarning
from seakeeping.tools.numerics import exp_i
from seakeeping.tools.scoped import scoped_cache

from .coefficients import (
    RELATIVE_MOTION_THEORIES,
    Theory,
    convective_coefficient,
    integrate,
    integration_weights,
    speed_in_formulas,
    transom_index,
)

#: The excitation models (docs/strip-theory.md, "Excitation").
EXCITATIONS = ("head_sea_approximation", "pressure_integration")
#: Below this x the moments E_n(x) = ∫₀¹ tⁿ e^{−xt} dt are summed as a series; above it the
#: recurrence loses at most ~eps/x² (2e-14 at 0.1). 10 terms leave < 0.1¹⁰/10! ≈ 3e-17.
_SERIES_BELOW = 0.1
_SERIES_TERMS = 10


def froude_krylov_head_seas(beam, draft, sigma, wavenumber, *, rho=1000.0, g=9.81) -> np.ndarray:
    """Sectional Froude–Krylov heave force amplitude of the head-seas approximation.

    f = ρ g b e^{−k s d} per unit wave amplitude, without the phase factor e^{ikξ} ([1]_).

    Parameters
    ----------
    beam, draft, sigma : array_like, shape (n,)
        Sectional waterline beam b [m], draft d [m] and area coefficient s = A/(b d) [-].
    wavenumber : array_like, shape (F,)
        Wave numbers k [rad/m].
    rho : float
        Water density [kg/m³].
    g : float
        Gravitational acceleration [m/s²].

    Returns
    -------
    numpy.ndarray, shape (n, F)
        Force per unit length per unit wave amplitude [N/m²].
    """
    mean_depth = np.asarray(sigma, dtype=float) * np.asarray(draft, dtype=float)
    k = np.asarray(wavenumber, dtype=float)
    return rho * g * np.asarray(beam, dtype=float)[:, None] * np.exp(-np.outer(mean_depth, k))


def froude_krylov_contour(z, y, waterline, wavenumber, *, rho=1000.0, g=9.81) -> np.ndarray:
    """Sectional Froude–Krylov heave force, integrated exactly over piecewise-linear contours.

    The incident pressure ρ g ζa e^{−k (T − z)} acts on the half-breadth curve y(z) of each
    section (z above the baseline, T the design waterline). The upward force is the line
    integral 2 ∫ p dy from the keel (y = 0) to the waterline; on a straight segment from
    (z0, y0) to (z1, y1) it is exactly 2 ρ g ζa (y1 − y0) e^{−k (T − z0)} (e^{kΔz} − 1)/(kΔz).
    For a box this is ρ g b e^{−kT}, for k → 0 it is ρ g b.

    Parameters
    ----------
    z : array_like, shape (m,) or (n, m)
        Heights of the contour points above the baseline [m], ascending along each contour.
    y : array_like, shape (n, m)
        Half-breadths at those heights [m] (0 where the section has no breadth).
    waterline : float
        Height of the design waterline above the baseline [m].
    wavenumber : array_like, shape (F,)
        Wave numbers k [rad/m].
    rho : float
        Water density [kg/m³].
    g : float
        Gravitational acceleration [m/s²].

    Returns
    -------
    numpy.ndarray, shape (n, F)
        Force per unit length per unit wave amplitude [N/m²], without the phase factor e^{ikξ}.
    """
    y = np.atleast_2d(np.asarray(y, dtype=float))
    z = np.broadcast_to(np.asarray(z, dtype=float), y.shape)
    k = np.asarray(wavenumber, dtype=float)
    # Start every contour on the centreline at its lowest point: a flat bottom is a segment too.
    y_path = np.concatenate([np.zeros((y.shape[0], 1)), y], axis=1)
    z_path = np.concatenate([z[:, :1], z], axis=1)
    dy = np.diff(y_path, axis=1)[:, :, None]                    # (n, m, 1)
    z0 = z_path[:, :-1, None]
    kdz = np.diff(z_path, axis=1)[:, :, None] * k               # (n, m, F)
    mean_factor = np.ones_like(kdz)                             # (e^x − 1)/x, = 1 at x = 0
    nonzero = kdz != 0.0
    mean_factor[nonzero] = np.expm1(kdz[nonzero]) / kdz[nonzero]
    segment = dy * np.exp(-k * (waterline - z0)) * mean_factor
    return 2.0 * rho * g * segment.sum(axis=1)


def froude_krylov_exact(sections, wavenumber, *, rho=1000.0, g=9.81) -> np.ndarray:
    """Sectional Froude–Krylov heave force from the sections' own offsets (no e^{−k s d}).

    Applies :func:`froude_krylov_contour` to every section's interpolated half-breadth curve
    (``sections.half_breadth_curve(number)``, piecewise linear between the table's waterlines),
    all sections and frequencies at once.

    Parameters
    ----------
    sections : seakeeping.geometry.Sections
        The hull's sections.
    wavenumber : array_like, shape (F,)
        Wave numbers k [rad/m].
    rho : float
        Water density [kg/m³].
    g : float
        Gravitational acceleration [m/s²].

    Returns
    -------
    numpy.ndarray, shape (n, F)
        Force per unit length per unit wave amplitude [N/m²], without the phase factor e^{ikξ}.
    """
    z, y = _contour_arrays(sections)
    return froude_krylov_contour(z, y, sections.design_draft, wavenumber, rho=rho, g=g)


@dataclass(frozen=True)
class IncidentWaveTerms:
    """What the excitation needs from the incident wave on each section (shapes (n, F)).

    froude_krylov  vertical Froude–Krylov force amplitude per unit length and wave amplitude,
                   without the phase factor e^{ikξ} [N/m²]
    attenuation    depth attenuation C of the water's vertical velocity and acceleration at the
                   section [-] (the diffraction part uses v = iω0 C e^{ikξ} ζa)
    pitch_lever    ρ g ∫ (z − zG) e^{−k(T−z)} b(z) dz [N/m] of the horizontal Froude–Krylov
                   force (pitch moment per unit length −ik e^{ikξ} pitch_lever), or None to
                   leave the horizontal force out (strip theory's classical vertical-only form)
    """

    froude_krylov: np.ndarray
    attenuation: np.ndarray
    pitch_lever: np.ndarray | None = None
    diagnostics: list[Diagnostic] = field(default_factory=list)


def head_sea_wave_terms(beam, draft, sigma, wavenumber, *, rho=1000.0, g=9.81) -> IncidentWaveTerms:
    """The head-seas approximation's wave terms: f = ρ g b e^{−k s d}, C = e^{−k s d}, no m5.

    Parameters as :func:`froude_krylov_head_seas`. References: [1]_, [3]_, [4]_.
    """
    mean_depth = np.asarray(sigma, dtype=float) * np.asarray(draft, dtype=float)
    attenuation = np.exp(-np.outer(mean_depth, np.asarray(wavenumber, dtype=float)))
    return IncidentWaveTerms(rho * g * np.asarray(beam, dtype=float)[:, None] * attenuation, attenuation)


def _contour_arrays(sections) -> tuple[np.ndarray, np.ndarray]:
    """(z, y) of every section's half-breadth curve, padded with its last point, (n, m)."""
    curves = [sections.half_breadth_curve(int(number)) for number in sections.number]
    size = max(len(zc) for zc, _ in curves)
    # Pad each contour with copies of its last point: zero-length segments add nothing.
    z = np.array([np.pad(np.asarray(zc, float), (0, size - len(zc)), mode="edge") for zc, _ in curves])
    y = np.array([np.pad(np.asarray(yc, float), (0, size - len(yc)), mode="edge") for _, yc in curves])
    return z, y


def exponential_moments(x, orders=3) -> list[np.ndarray]:
    """E_n(x) = ∫₀¹ tⁿ e^{−x t} dt for n = 0 .. orders−1, x ≥ 0 (any shape), to round-off.

    Series Σ_j (−x)^j/(j! (n + j + 1)) below |x| = 1, else the recurrence
    E_0 = (1 − e^{−x})/x, E_n = (n E_{n−1} − e^{−x})/x (stable there: it amplifies errors by n/x).
    """
    x = np.asarray(x, dtype=float)
    small = x < _SERIES_BELOW
    xs = np.where(small, x, 0.0)
    xl = np.where(small, 1.0, x)
    e = np.exp(-xl)
    large = [-np.expm1(-xl) / xl]
    for n in range(1, orders):
        large.append((n * large[-1] - e) / xl)
    result = []
    for n in range(orders):
        term = np.ones_like(xs)
        series = term / (n + 1)
        for j in range(1, _SERIES_TERMS):
            term = term * (-xs) / j
            series = series + term / (n + j + 1)
        result.append(np.where(small, series, large[n]))
    return result


def froude_krylov_pitch_lever(z, y, waterline, zg, wavenumber, *, rho=1000.0, g=9.81) -> np.ndarray:
    """ρ g ∫ (z − zG) e^{−k (T − z)} b(z) dz of each section, exact on piecewise-linear contours.

    The incident pressure p = ρ g ζa e^{−k(T−z)} e^{ikξ} pushes the hull along x with
    F1 = −∫_V ∂p/∂x dV (Gauss on the wetted surface; a transom face's own pressure is
    included, the waterplane has n1 = 0), and its moment about G, bow down positive,
    is ∫ (z − zG) dF1. Per unit length that is −ik e^{ikξ} times this function's value, b = 2y
    the section's breadth at height z. On a segment (z0, y0)–(z1, y1) of height h, with
    t = (z1 − z)/h and x = kh, the integral is exactly
    2 h e^{−k(T−z1)} [(z1 − zG) y1 E0 + ((z1 − zG)(y0 − y1) − h y1) E1 − h (y0 − y1) E2]
    with E_n = :func:`exponential_moments`. For k → 0 it is ρ g A (zB − zG).

    Parameters
    ----------
    z : array_like, shape (n, m)
        Heights of the contour points above the baseline [m], ascending along each contour.
    y : array_like, shape (n, m)
        Half-breadths at those heights [m].
    waterline : float
        Height T of the design waterline above the baseline [m].
    zg : float
        Height of the centre of gravity above the baseline KG [m].
    wavenumber : array_like, shape (F,)
        Wave numbers k [rad/m].
    rho : float
        Water density [kg/m³].
    g : float
        Gravitational acceleration [m/s²].

    Returns
    -------
    numpy.ndarray, shape (n, F)
        [N/m] per unit wave amplitude [N/m per m], real.
    """
    y = np.atleast_2d(np.asarray(y, dtype=float))
    z = np.broadcast_to(np.asarray(z, dtype=float), y.shape)
    k = np.asarray(wavenumber, dtype=float)
    z0, z1 = z[:, :-1, None], z[:, 1:, None]
    y0, y1 = y[:, :-1, None], y[:, 1:, None]
    h = z1 - z0
    lever = z1 - float(zg)
    e0, e1, e2 = exponential_moments(h * k)
    segment = h * np.exp(-k * (float(waterline) - z1)) * (
        lever * y1 * e0 + (lever * (y0 - y1) - h * y1) * e1 - h * (y0 - y1) * e2)
    return 2.0 * rho * g * segment.sum(axis=1)


def waterline_kernels(waterlines, waterline, zg, wavenumber) -> tuple[np.ndarray, ...]:
    """Per-segment weights of the exact contour integrals on an offset table's waterline grid.

    With y_j the half-breadths of a section on the table's waterlines z_j (0 below its keel),
    the contour integrals of :func:`froude_krylov_contour` and :func:`froude_krylov_pitch_lever`
    are linear in the y_j, and their weights depend on z and k only (every section shares the
    waterlines), so all sections follow from three (nz − 1, F) kernels by matrix products:

        Froude–Krylov  2ρg [Σ_j (y_{j+1} − y_j) V_j + y_0 e^{−k(T − z_0)}]      (y_0: flat bottom)
        pitch lever    2ρg Σ_j (y_{j+1} P_j + y_j Q_j)

    V_j = e^{−k(T−z_j)} (e^{kh} − 1)/(kh); P_j = h e_j [(z_{j+1} − zG)(E0 − E1) − h(E1 − E2)],
    Q_j = h e_j [(z_{j+1} − zG) E1 − h E2], e_j = e^{−k(T − z_{j+1})}, h = z_{j+1} − z_j, E_n =
    :func:`exponential_moments` of kh. Returns (V, P, Q, bottom = e^{−k(T − z_0)} (F,)).
    """
    z = np.asarray(waterlines, dtype=float)[:, None]
    k = np.asarray(wavenumber, dtype=float)[None, :]
    h = np.diff(z, axis=0)
    kh = h * k
    top = np.exp(-k * (float(waterline) - z[1:]))
    bottom = np.exp(-k * (float(waterline) - z[:-1]))
    mean_factor = np.ones_like(kh)
    nonzero = kh != 0.0
    mean_factor[nonzero] = np.expm1(kh[nonzero]) / kh[nonzero]
    e0, e1, e2 = exponential_moments(kh)
    lever = z[1:] - float(zg)
    p = h * top * (lever * (e0 - e1) - h * (e1 - e2))
    q = h * top * (lever * e1 - h * e2)
    return bottom * mean_factor, p, q, bottom[0]


def pressure_integration_wave_terms(sections, wavenumber, *, kg, rho=1000.0, g=9.81) -> IncidentWaveTerms:
    """Wave terms from the incident pressure integrated over each section's own contour.

    froude_krylov = 2∫p dy over the piecewise-linear contour of each section's interpolated
    offsets (``Sections.half_breadths`` on ``Sections.waterlines``, the table's waterlines, also
    when read back from the geometry job's half_breadths.csv; the same numbers as
    :func:`froude_krylov_exact`); attenuation C = froude_krylov/(ρ g b), the contour's own mean
    of e^{−k·depth} across the waterline beam (for a section without waterline beam,
    e^{−k·depth of its area's centroid}; 1 if it has no area either); pitch_lever =
    :func:`froude_krylov_pitch_lever` with zG = KG. All sections and frequencies at once by
    :func:`waterline_kernels` (tested against the per-contour functions).

    Parameters
    ----------
    sections : seakeeping.geometry.Sections
        The hull's sections.
    wavenumber : array_like, shape (F,)
        Wave numbers k [rad/m].
    kg : float
        Height of the centre of gravity above the baseline [m].
    rho : float
        Water density [kg/m³].
    g : float
        Gravitational acceleration [m/s²].
    """
    k = np.asarray(wavenumber, dtype=float)
    if sections.half_breadths is None or sections.waterlines is None:
        raise ValueError("pressure integration needs the section contours (Sections.half_breadths and "
                         ".waterlines): cut the sections from the offsets or read them back with the "
                         "geometry job's half_breadths.csv (read_geometry)")
    z = np.asarray(sections.waterlines, dtype=float)
    y = np.asarray(sections.half_breadths, dtype=float)              # (nz, n)
    waterline = float(sections.design_draft)
    v, p, q, bottom = waterline_kernels(z, waterline, kg, k)
    scale = 2.0 * rho * g
    fk = scale * (np.einsum("jn,jf->nf", np.diff(y, axis=0), v) + np.outer(y[0], bottom))
    lever = scale * (np.einsum("jn,jf->nf", y[1:], p) + np.einsum("jn,jf->nf", y[:-1], q))
    beam = np.asarray(sections.beam, dtype=float)
    area = np.asarray(sections.area, dtype=float)
    # ρ g A (zB − T) from the k → 0 kernels: minus ρ g A times the depth of the area's centroid
    _, p0, q0, _ = waterline_kernels(z, waterline, waterline, np.zeros(1))
    lever0 = scale * (y[1:].T @ p0[:, 0] + y[:-1].T @ q0[:, 0])
    centroid_depth = np.divide(-lever0, rho * g * area, out=np.zeros_like(area), where=area > 0)
    has_beam = beam > 0.0
    attenuation = np.where(has_beam[:, None], fk / (rho * g * np.where(has_beam, beam, 1.0))[:, None],
                           np.exp(-np.outer(centroid_depth, k)))
    return IncidentWaveTerms(fk, attenuation, lever, _doubtful_contours(sections, area, has_beam, attenuation, k))


#: The pressure-integration wave terms kept while :func:`cached_wave_terms` is active (None: not kept).
_WAVE_TERMS: contextvars.ContextVar[dict | None] = contextvars.ContextVar("wave_terms", default=None)


@contextlib.contextmanager
def cached_wave_terms():
    """While active (a ``with`` block, or as a decorator), the motions' pressure-integration wave
    terms (:func:`pressure_integration_wave_terms`) are computed once per input and reused for
    every later call on equal inputs (the same sections' contours, B, A, wave numbers, KG, rho
    and g, compared exactly): they depend on the hull and the wave frequencies, not on the speed,
    the theory or the sectional method, so a caller that computes one hull at several of those
    (the reconstruction band: every variant at every speed; method_comparison: every
    combination) computes them once. Each call gets its own deep copy, and its warnings again.
    Nested use keeps the outer cache."""
    with scoped_cache(_WAVE_TERMS):
        yield


def _wave_terms_key(sections, wavenumber, kg, rho, g) -> tuple:
    """The exact content of what :func:`pressure_integration_wave_terms` reads, as a dict key."""
    arrays = [np.asarray(a, dtype=float) for a in (sections.waterlines, sections.half_breadths, sections.beam,
                                                   sections.area, sections.x, sections.number, wavenumber)]
    return (*((a.shape, a.tobytes()) for a in arrays), float(sections.design_draft), float(kg), float(rho), float(g))


def pressure_integration_once(sections, wavenumber, *, kg, rho=1000.0, g=9.81) -> IncidentWaveTerms:
    """:func:`pressure_integration_wave_terms`, from the cache of :func:`cached_wave_terms` when
    one is active (its GeometryWarnings raised again on a reuse)."""
    cache = _WAVE_TERMS.get()
    if cache is None or sections.half_breadths is None or sections.waterlines is None:
        return pressure_integration_wave_terms(sections, wavenumber, kg=kg, rho=rho, g=g)
    key = _wave_terms_key(sections, wavenumber, kg, rho, g)
    terms = cache.get(key)
    if terms is None:
        terms = cache[key] = pressure_integration_wave_terms(sections, wavenumber, kg=kg, rho=rho, g=g)
    else:
        for d in terms.diagnostics:
            warnings.warn(d.message, GeometryWarning, stacklevel=2)
    return copy.deepcopy(terms)


def _doubtful_contours(sections, area, has_beam, attenuation, k) -> list[Diagnostic]:
    """Diagnostics (and GeometryWarnings) for sections whose contour attenuation is doubtful.

    ``no_waterline_beam``: immersed area without waterline beam (a submerged bulb or a
    section cut below a raised deck line): C = e^{−k·centroid depth} is used. ``attenuation_not_positive``:
    the contour's net vertical Froude–Krylov force is downward or nil at some frequency (a
    section much wider below than at the waterline), so the diffraction estimate C·(iωe a33 + b33)
    is doubtful there.
    """
    found = []
    number, x = np.asarray(sections.number), np.asarray(sections.x, dtype=float)
    for i in np.flatnonzero(~has_beam & (area > 0)):
        found.append(Diagnostic(
            "no_waterline_beam",
            f"section {number[i]} at x = {x[i]:.4g} m has immersed area {area[i]:.4g} m^2 but no "
            "waterline beam; pressure integration takes its diffraction attenuation at the depth "
            "of the area's centroid",
            {"section": int(number[i]), "x_m": float(x[i])},
        ))
    bad = has_beam & np.any(attenuation <= 0.0, axis=1)
    for i in np.flatnonzero(bad):
        first = float(k[np.argmax(attenuation[i] <= 0.0)])
        found.append(Diagnostic(
            "attenuation_not_positive",
            f"section {number[i]} at x = {x[i]:.4g} m: the incident pressure integrated over its "
            f"contour pushes it down (attenuation <= 0 from k = {first:.4g} rad/m), the section "
            "being much wider below the waterline than at it; its diffraction force is doubtful there",
            {"section": int(number[i]), "x_m": float(x[i]), "wavenumber_rad_per_m": first},
        ))
    for d in found:
        warnings.warn(d.message, GeometryWarning, stacklevel=3)
    return found


def strip_excitation(xi, wave: IncidentWaveTerms, added_mass, damping, omega, omega_e, *, speed,
                     g=9.81, transom=True, theory: Theory = "stf", weights=None) -> tuple[np.ndarray, np.ndarray]:
    """Heave force F3 and pitch moment F5 in head seas for any theory and wave terms.

    One code path (the module docstring gives the formulas and sources): f = froude_krylov
    e^{ikξ}, v = iω0 C e^{ikξ}, h = (iωe a33 + b33) v; ``stf`` and ``zero_speed_coefficients``
    add STF's (U/(iωe)) h terms ([1]_; U = 0 for the latter), ``ordinary`` and ``modified``
    the relative-motion end and convective terms U cA v(ξA), U∫c v; with ``wave.pitch_lever``
    F5 gains ∫ −ik e^{ikξ} pitch_lever dξ.

    Parameters
    ----------
    xi : array_like, shape (n,)
        Section positions ξ = x − LCG [m].
    wave : IncidentWaveTerms
        From :func:`head_sea_wave_terms` or :func:`pressure_integration_wave_terms`.
    added_mass, damping : array_like, shape (n, F)
        Sectional a33 [kg/m] and b33 [kg/(m s)] at the encounter frequencies.
    omega, omega_e : array_like, shape (F,)
        Wave and encounter frequencies [rad/s].
    speed : float
        Forward speed U [m/s].
    g : float
        Gravitational acceleration [m/s²].
    transom : bool
        Include the transom terms.
    theory : {"stf", "ordinary", "modified", "zero_speed_coefficients"}
        Strip-theory speed formulation.
    weights : array_like, shape (n,), optional
        Quadrature weights [m].

    Returns
    -------
    F3, F5 : numpy.ndarray of complex, shape (F,)
        Per unit wave amplitude [N/m, N m/m], phases relative to the crest at the CG.
    """
    xi = np.asarray(xi, dtype=float)
    w0 = np.asarray(omega, dtype=float)
    we = np.asarray(omega_e, dtype=float)
    k = conventions.wavenumber(w0, g)
    a33 = np.asarray(added_mass, dtype=float)
    b33 = np.asarray(damping, dtype=float)
    w = integration_weights(xi) if weights is None else np.asarray(weights, dtype=float)
    u = speed_in_formulas(speed, theory)

    phase = exp_i(np.outer(xi, k))                                         # e^{ikξ}
    froude_krylov = np.asarray(wave.froude_krylov) * phase
    velocity = 1j * w0 * np.asarray(wave.attenuation) * phase              # v / ζa
    diffraction = (1j * we * a33 + b33) * velocity                         # h
    i_a = transom_index(xi)
    on = 1.0 if transom else 0.0

    total = froude_krylov + diffraction
    f3 = integrate(w, total)
    f5 = -integrate(w * xi, total)
    if theory in RELATIVE_MOTION_THEORIES:
        c = convective_coefficient(a33, b33, we, theory)
        end = on * u * c[i_a] * velocity[i_a]
        f3 = f3 + end
        f5 = f5 - xi[i_a] * end - u * integrate(w, c * velocity)
    else:
        speed_factor = u / (1j * we)
        h_a = on * diffraction[i_a]
        f3 = f3 + speed_factor * h_a
        f5 = f5 - speed_factor * integrate(w, diffraction) - speed_factor * xi[i_a] * h_a
    if wave.pitch_lever is not None:
        f5 = f5 + integrate(w, -1j * k * np.asarray(wave.pitch_lever) * phase)
    return f3, f5


def head_sea_excitation(xi, beam, draft, sigma, added_mass, damping, omega, omega_e, *, speed,
                        rho=1000.0, g=9.81, transom=True, theory: Theory = "stf",
                        weights=None) -> tuple[np.ndarray, np.ndarray]:
    """Heave force F3 and pitch moment F5 in head seas, STF head-seas approximation.

    See the module docstring for the formulas and their source ([1]_; [3]_; [4]_):
    :func:`strip_excitation` with :func:`head_sea_wave_terms`.

    Parameters
    ----------
    xi : array_like, shape (n,)
        Section positions ξ = x − LCG [m].
    beam, draft, sigma : array_like, shape (n,)
        Sectional waterline beam b [m], draft d [m], area coefficient s = A/(b d) [-].
    added_mass : array_like, shape (n, F)
        Sectional heave added mass a33 at the encounter frequencies [kg/m].
    damping : array_like, shape (n, F)
        Sectional heave damping b33 at the encounter frequencies [kg/(m s)].
    omega : array_like, shape (F,)
        Wave frequencies ω0 [rad/s].
    omega_e : array_like, shape (F,)
        Encounter frequencies ωe [rad/s].
    speed : float
        Forward speed U [m/s].
    rho : float
        Water density [kg/m³].
    g : float
        Gravitational acceleration [m/s²].
    transom : bool
        Include the transom term.
    theory : {"stf", "ordinary", "modified", "zero_speed_coefficients"}
        Strip-theory speed formulation.
    weights : array_like, shape (n,), optional
        Quadrature weights [m]; default :func:`~seakeeping.strip.coefficients.integration_weights`.

    Returns
    -------
    F3 : numpy.ndarray of complex, shape (F,)
        Heave force per unit wave amplitude [N/m], phase relative to the crest at the CG.
    F5 : numpy.ndarray of complex, shape (F,)
        Pitch moment (bow down positive) per unit wave amplitude [N m/m].
    """
    k = conventions.wavenumber(omega, g)
    wave = head_sea_wave_terms(beam, draft, sigma, k, rho=rho, g=g)
    return strip_excitation(xi, wave, added_mass, damping, omega, omega_e, speed=speed, g=g,
                            transom=transom, theory=theory, weights=weights)
