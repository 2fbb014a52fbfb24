"""Coupled heave–pitch motions in regular head seas, and their RAOs.

At each encounter frequency ωe the 2-DOF equations (docs/conventions.md; [1]_, [2]_)

    [−ωe² (M + A) + i ωe B + C] η = F,     η = (η3, η5),

are solved for all frequencies at once (one batched 2×2 complex solve). M33 = Δ, M55 = Δ kyy²,
no M35 with the origin at G. η is per unit wave amplitude, phases relative to the wave crest at
the CG, lead positive.

Phases and Journée (1992): the report writes z = za cos(ωt + εz), θ = θa cos(ωt + εθ) relative
to the wave elevation at midship, with ζ = ζa cos(ωt + kx) for head waves, x forward, and pitch
positive bow down (right-handed axes with y to port). With η = |η| e^{iφ} and the time factor
e^{iωe t}, Re(η e^{iωe t}) = |η| cos(ωe t + φ), so φ = ε once both refer to the same point.
The crest passes a midship ξM ahead of the CG kξM (of phase) before it reaches the CG, so
ours = ε + k ξM (mod 360°) (ξM = 0 for the Wigley hulls; as ``seakeeping.validation`` converts).

Strip theory is a slender-body, moderate-speed theory: above Fn = 0.4 (:data:`FROUDE_LIMIT`,
the commonly quoted limit of its range, e.g. Faltinsen [3]_ ch. 5 and Journée & Massie [4]_
ch. 6) a :class:`~seakeeping.diagnostics.FroudeNumberWarning` is raised and recorded.

References
----------
.. [1] Salvesen, N., Tuck, E. O. and Faltinsen, O. (1970). Ship motions and sea loads.
   Trans. SNAME 78, 250–287.
.. [2] Journée, J. M. J. and Adegeest, L. J. M. (2003). Theoretical manual of strip theory
   program SEAWAY for Windows. TU Delft Ship Hydromechanics Laboratory, report 1370.
.. [3] Faltinsen, O. M. (1990). Sea loads on ships and offshore structures. Cambridge UP.
.. [4] Journée, J. M. J. and Massie, W. W. (2001). Offshore hydromechanics. TU Delft.
.. [5] Journée, J. M. J. (1992). Experiments and calculations on four Wigley hullforms.
   TU Delft Ship Hydromechanics Laboratory, report 0909.
"""

from __future__ import annotations

import logging
import re
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from os import PathLike
from typing import Any

import numpy as np
import pandas as pd

from seakeeping.conventions import RAO_UNITS, SECTIONAL_COLUMNS, SECTIONAL_UNITS  # noqa: F401 (re-exported)
from seakeeping.conventions import (
    encounter_frequency,
    froude_speed,
    omega_sqrt_length_over_g,
    wavelength_over_length,
    wavenumber,
)
from seakeeping.diagnostics import Diagnostic, FroudeNumberWarning, GeometryWarning, SeakeepingWarning
from seakeeping.geometry import OffsetTable, Sections, read_offsets
from seakeeping.geometry.results import HullGeometry, hull_geometry
from seakeeping.sectional import lewis
from seakeeping.sectional.methods import check_section_method, section_coefficients
from seakeeping.tools.frames import without_attrs

from .added_resistance import ShortWave, gerritsma_beukelman
from .coefficients import (COEFFICIENT_NAMES, RESTORING_NAMES, Theory, integration_weights, speed_in_formulas,
                           transom_index)
from .excitation import EXCITATIONS, pressure_integration_once
from .response import COEFFICIENT_UNITS, heave_pitch_response

logger = logging.getLogger(__name__)

#: Froude number above which strip theory is considered doubtful (a warning, not an error).
FROUDE_LIMIT = 0.4
#: Relative difference between the given mass and ρ∇ of the offsets beyond which we warn.
MASS_TOLERANCE = 0.02
#: Fewest section spacings per wave length for which the integrals along the hull resolve the
#: wave factor e^{ikξ} (Simpson's error on ∫e^{ikξ}dξ is about (kh)⁴/180 per unit length: 3 % at 4).
SPACINGS_PER_WAVE = 4.0

_POINT_NAME = re.compile(r"^[A-Za-z0-9_]+$")


@dataclass(frozen=True)
class MotionResult:
    """Heave and pitch of a hull in regular head seas (see docs/architecture.md).

    raos          one row per wave frequency (ascending): ``frequency_hz`` [Hz], ``omega``,
                  ``omega_e`` [rad/s], ``wavelength_over_L``, ``omega_sqrt_L_over_g`` [-],
                  ``heave`` = |η3|/ζa [-], ``heave_phase_deg``, ``pitch`` = |η5|/(kζa) [-],
                  ``pitch_phase_deg`` [deg, lead on the crest at the CG], ``accel`` =
                  ωe²|η3|/ζa [1/s²] at the CG, ``accel_nd`` = accel·L/g [-], and
                  ``added_resistance`` = R_aw/(ρ g ζa² B²/L) [-] (Gerritsma & Beukelman 1972,
                  :mod:`seakeeping.strip.added_resistance`), and ``accel_<name>``,
                  ``accel_nd_<name>`` at each extra point
    coefficients  one row per wave frequency: ``omega``, ``omega_e``, A33 ... B55, C33 ... C55,
                  F3_re, F3_im, F5_re, F5_im (units in ``.attrs["units"]``)
    sections      the :class:`~seakeeping.geometry.Sections` used
    particulars   L, U, froude, mass, volume, lcg, lcb, kg, kb, kyy, xA (transom ξ), ... [SI]
    diagnostics   every doubtful case (Lewis fallbacks, Froude number, mass mismatch)
    """

    raos: pd.DataFrame
    coefficients: pd.DataFrame
    sections: Sections
    particulars: dict[str, Any]
    diagnostics: list[Diagnostic] = field(default_factory=list)
    #: sectional a33 [kg/m], b33 [kg/(m s)] at ωe, shape (sections, frequencies), bow first
    sectional_added_mass: np.ndarray | None = None
    sectional_damping: np.ndarray | None = None


def sectional_table(sections: Sections, omega, froude, *, rho=1000.0, g=9.81, terms=7,
                    length=None, section_method="lewis", mapping_terms=10,
                    frank_segments=20) -> pd.DataFrame:
    """Sectional heave added mass, damping and wave ratio at the encounter frequencies (tidy).

    Parameters
    ----------
    sections : seakeeping.geometry.Sections
        The hull's sections.
    omega : array_like, shape (F,)
        Wave frequencies ω0 [rad/s], positive and ascending.
    froude : float
        Froude number Fn [-]; U = Fn √(g L).
    rho : float
        Water density [kg/m³].
    g : float
        Gravitational acceleration [m/s²].
    terms : int
        Ursell–Tasai multipole terms M.
    length : float, optional
        L [m] for the speed; default the offset table's length.
    section_method : {"lewis", "close_fit", "frank"}
        Sectional method (:func:`~seakeeping.sectional.methods.section_coefficients`).
    mapping_terms : int
        Conformal-mapping coefficients N of ``close_fit``.
    frank_segments : int
        Segments per half-section of ``frank``.

    Returns
    -------
    pandas.DataFrame
        One row per section and frequency: ``section`` (1 = bow), ``x_m`` [m from AP],
        ``omega``, ``omega_e`` [rad/s], ``added_mass`` [kg/m], ``damping`` [kg/(m s)],
        ``wave_ratio`` [-]; ``.attrs`` holds froude, length_m, speed_m_per_s, rho, g, terms, the
        column units and the sectional diagnostics (Lewis fallbacks, multipole truncation).
    """
    w0 = _check_omega(omega)
    length_m = _length(None if sections.table is None else sections.table.length, length)
    speed = froude_speed(froude, length_m, g)
    we = encounter_frequency(w0, speed, g)
    coeffs = section_coefficients(sections, we, method=section_method, rho=rho, g=g, terms=terms,
                                  mapping_terms=mapping_terms, frank_segments=frank_segments)
    n, f = len(sections.x), w0.size
    table = pd.DataFrame({
        "section": np.repeat(np.asarray(sections.number), f),
        "x_m": np.repeat(np.asarray(sections.x, dtype=float), f),
        "omega": np.tile(w0, n),
        "omega_e": np.tile(we, n),
        "added_mass": np.asarray(coeffs.added_mass).reshape(-1),
        "damping": np.asarray(coeffs.damping).reshape(-1),
        "wave_ratio": np.asarray(coeffs.wave_ratio).reshape(-1),
    })
    table.attrs.update(froude=float(froude), length_m=length_m, speed_m_per_s=speed, rho=rho, g=g,
                       terms=terms, units=dict(SECTIONAL_UNITS), section_method=section_method,
                       diagnostics=list(coeffs.diagnostics))
    return table


def compute_motions(offsets: OffsetTable | HullGeometry | str | PathLike, *, froude, omega, kyy, kg,
                    lcg=None, mass=None, rho=1000.0, g=9.81, n_sections=41, theory: Theory = "stf",
                    transom=True, points: Mapping[str, float] | None = None, terms=7,
                    sectional: pd.DataFrame | None = None, length=None,
                    excitation: str = "head_sea_approximation", sections=None,
                    short_wave: ShortWave = "none", section_method="lewis", mapping_terms=10,
                    frank_segments=20) -> MotionResult:
    """Heave and pitch RAOs of a hull in regular head seas by STF strip theory.

    Three named steps: offsets → sections and hydrostatics (:func:`~seakeeping.geometry.hull_geometry`)
    → Lewis/Ursell–Tasai sectional coefficients at ωe (:func:`sectional_table`, or ``sectional``)
    → the response step (:func:`motion_response`: STF global coefficients with transom terms,
    restoring, head-seas excitation, batched 2×2 solve, RAO and coefficient tables).

    Parameters
    ----------
    offsets : OffsetTable, path or HullGeometry
        The hull's offset table, a file :func:`~seakeeping.geometry.read_offsets` reads, or its
        sections and hydrostatics already computed (:func:`~seakeeping.geometry.hull_geometry`,
        or :func:`~seakeeping.geometry.read_geometry` of the geometry job's files; then
        ``n_sections`` is theirs and ``rho`` must be the one of their hydrostatics).
    froude : float
        Froude number Fn [-], U = Fn √(g L).
    omega : array_like, shape (F,)
        Wave frequencies ω0 [rad/s], positive and strictly ascending.
    kyy : float
        Pitch radius of gyration [m].
    kg : float
        Height of the centre of gravity above the baseline [m].
    lcg : float, optional
        Longitudinal centre of gravity [m from AP]; default the LCB of the offsets.
    mass : float, optional
        Displacement Δ [kg]; default ρ∇ of the offsets (free floating at the table's draft).
    rho : float
        Water density [kg/m³].
    g : float
        Gravitational acceleration [m/s²].
    n_sections : int
        Number of sections N (equally spaced, 1 = bow). ``sections=`` is a deprecated alias.
    theory : {"stf", "ordinary", "modified", "zero_speed_coefficients"}
        Speed formulation: Salvesen–Tuck–Faltinsen (1970); ordinary strip theory of
        Korvin-Kroukovsky & Jacobs (1957) / Gerritsma & Beukelman (1967); Tasai's (1969)
        modified strip theory; or every U term dropped (ωe kept), which ``ordinary`` meant
        before issue 11 (docs/strip-theory.md).
    transom : bool
        Include the transom terms (coefficients and excitation).
    excitation : {"head_sea_approximation", "pressure_integration"}
        Wave terms of the excitation: STF's head-seas approximation (e^{−k s d}, the seed
        paper's), or the incident pressure integrated over each section's contour with the
        horizontal Froude–Krylov pitch moment (:mod:`seakeeping.strip.excitation`).
    points : mapping of str to float, optional
        Extra points name → ξ [m from the CG, forward positive] for vertical accelerations.
    terms : int
        Ursell–Tasai multipole terms M.
    sectional : pandas.DataFrame, optional
        The output of :func:`sectional_table` for these sections, frequencies and speed
        (lets a pipeline compute it in its own job); checked against them. Its diagnostics
        are taken from ``sectional.attrs["diagnostics"]`` (Diagnostic records or their dicts,
        as the pipeline's sidecar stores them); without them the Lewis fallbacks are
        re-derived from the sections.
    length : float, optional
        L [m] for U and the normalisations; default the offset table's length.
    short_wave : {"none", "faltinsen1980"}
        Short-wave correction of the added resistance
        (:func:`~seakeeping.strip.added_resistance.gerritsma_beukelman`).
    section_method : {"lewis", "close_fit", "frank"}
        Sectional method when ``sectional`` is not given
        (:func:`~seakeeping.sectional.methods.section_coefficients`).
    mapping_terms : int
        Conformal-mapping coefficients N of ``close_fit``.
    frank_segments : int
        Segments per half-section of ``frank``.

    Returns
    -------
    MotionResult

    Raises
    ------
    ValueError
        Bad frequencies, theory, point names, or a ``sectional`` table that does not match.
    """
    n_sections = _deprecated_sections(n_sections, sections)
    w0 = _check_omega(omega)
    _check_points(points)
    speed_in_formulas(0.0, theory)  # rejects an unknown theory before the expensive part
    check_section_method(section_method)
    geometry = _geometry(offsets, n_sections, rho)
    _check_excitation(excitation, geometry.sections)  # before the expensive part, too
    length_m = _length(geometry.length, length)
    options = dict(froude=froude, omega=w0, kyy=kyy, kg=kg, lcg=lcg, mass=mass, rho=rho, g=g, theory=theory,
                   transom=transom, points=points, terms=terms, length=length_m, excitation=excitation,
                   short_wave=short_wave)
    if sectional is not None:
        return motion_response(geometry, sectional, **options)
    # The sectional coefficients straight into the response step: the arrays sectional_table would
    # put in its tidy table and motion_response take out of it again (sorted and checked).
    we = encounter_frequency(w0, froude_speed(froude, length_m, g), g)
    coeffs = section_coefficients(geometry.sections, we, method=section_method, rho=rho, g=g, terms=terms,
                                  mapping_terms=mapping_terms, frank_segments=frank_segments)
    return _response(geometry, np.asarray(coeffs.added_mass), np.asarray(coeffs.damping),
                     list(coeffs.diagnostics), **options)


def motion_response(geometry: HullGeometry, sectional: pd.DataFrame, *, froude, omega, kyy, kg, lcg=None,
                    mass=None, rho=1000.0, g=9.81, theory: Theory = "stf", transom=True,
                    points: Mapping[str, float] | None = None, terms=7, length=None,
                    excitation: str = "head_sea_approximation", short_wave: ShortWave = "none") -> MotionResult:
    """The response step of :func:`compute_motions`: sectional coefficients → RAOs.

    Global coefficients of the chosen speed formulation (``theory``) with transom terms,
    restoring, the excitation (``excitation``: head-seas approximation, or pressure integration
    over the section contours, which needs ``geometry.sections.half_breadths``: sections cut
    from the offsets, or read back with the geometry job's half-breadth grid) and the batched
    2×2 heave–pitch solve (:func:`~seakeeping.strip.response.heave_pitch_response`), on the
    sections and hydrostatics of ``geometry`` and the :func:`sectional_table` ``sectional``
    (checked against them); the mean added resistance in regular waves (Gerritsma & Beukelman
    1972, :func:`~seakeeping.strip.added_resistance.gerritsma_beukelman`) from the same sectional
    coefficients and the solved motions. Parameters as :func:`compute_motions`.
    """
    secs = geometry.sections
    w0 = _check_omega(omega)
    length_m = _length(geometry.length, length)
    we = encounter_frequency(w0, froude_speed(froude, length_m, g), g)
    _check_points(points)  # the argument errors first, as before the table's
    speed_in_formulas(0.0, theory)
    _check_excitation(excitation, secs)
    a33, b33 = _sectional_arrays(sectional, secs, w0, we)
    return _response(geometry, a33, b33, _sectional_diagnostics(sectional, secs), froude=froude, omega=w0,
                     kyy=kyy, kg=kg, lcg=lcg, mass=mass, rho=rho, g=g, theory=theory, transom=transom,
                     points=points, terms=terms, length=length_m, excitation=excitation, short_wave=short_wave)


def _response(geometry: HullGeometry, a33: np.ndarray, b33: np.ndarray, sectional_diagnostics: list[Diagnostic],
              *, froude, omega, kyy, kg, lcg, mass, rho, g, theory, transom, points, terms, length, excitation,
              short_wave) -> MotionResult:
    """:func:`motion_response` on the sectional a33 [kg/m], b33 [kg/(m s)] (sections, frequencies)
    at the encounter frequencies and their diagnostics (what :func:`sectional_table` carries)."""
    secs, hydro = geometry.sections, geometry.hydrostatics
    w0 = _check_omega(omega)
    length_m = _length(geometry.length, length)
    speed = froude_speed(froude, length_m, g)
    k = wavenumber(w0, g)
    we = encounter_frequency(w0, speed, g)
    extra = _check_points(points)
    speed_in_formulas(speed, theory)
    _check_excitation(excitation, secs)

    diagnostics: list[Diagnostic] = [*secs.diagnostics, *sectional_diagnostics]
    lcg_m = hydro.lcb if lcg is None else float(lcg)
    mass_kg = hydro.displacement if mass is None else float(mass)
    diagnostics += _doubtful_cases(froude, mass_kg, hydro)
    diagnostics += _resolution(k, secs)

    xi = np.asarray(secs.x, dtype=float) - lcg_m
    weights = integration_weights(xi)  # one quadrature for the response and the added resistance
    wave = (pressure_integration_once(secs, k, kg=kg, rho=rho, g=g)  # (excitation.cached_wave_terms)
            if excitation == "pressure_integration" else None)
    if wave is not None:
        diagnostics += wave.diagnostics
    response = heave_pitch_response(
        xi, secs.beam, secs.draft, secs.sigma, a33, b33, w0, we, speed=speed, mass=mass_kg,
        kyy=kyy, volume=hydro.volume, kb=hydro.kb, kg=kg, rho=rho, g=g, theory=theory,
        transom=transom, wave=wave, weights=weights,
    )
    i_a = transom_index(xi)
    particulars = {
        "L": length_m, "U": speed, "froude": float(froude), "mass": mass_kg, "volume": hydro.volume,
        "lcg": lcg_m, "lcb": hydro.lcb, "kg": float(kg), "kb": hydro.kb, "kyy": float(kyy),
        "xA": float(xi[i_a]), "transom_beam": float(secs.beam[i_a]),
        "transom_draft": float(secs.draft[i_a]), "rho": rho, "g": g, "sections": len(xi),
        "terms": terms, "theory": theory, "transom": bool(transom), "excitation": excitation,
    }
    added_resistance = gerritsma_beukelman(
        xi, secs.beam, secs.draft, secs.sigma, a33, b33, response["eta"], w0, we, speed=speed,
        length=length_m, rho=rho, g=g, short_wave=short_wave, weights=weights)
    raos = _rao_table(w0, we, k, response["eta"], length_m, g, extra, added_resistance)
    raos.attrs["diagnostics"] = diagnostics
    raos.attrs["units"] = RAO_UNITS
    coefficients = _coefficient_table(w0, we, response)
    logger.debug("computed %d frequencies at Fn=%.3f (U=%.3f m/s)", w0.size, froude, speed)
    return MotionResult(raos=raos, coefficients=coefficients, sections=secs, particulars=particulars,
                        diagnostics=diagnostics, sectional_added_mass=a33, sectional_damping=b33)


def _check_excitation(excitation: str, sections: Sections) -> None:
    """Reject an unknown excitation, and pressure integration on sections without their contours."""
    if excitation not in EXCITATIONS:
        raise ValueError(f"excitation must be one of {', '.join(EXCITATIONS)}; got {excitation!r}")
    if excitation == "pressure_integration" and (sections.half_breadths is None or sections.waterlines is None):
        raise ValueError(
            "excitation 'pressure_integration' integrates over each section's contour, but these "
            "sections carry no half-breadths: cut them from the offsets (hull_geometry), or read "
            "them back with the geometry job's grid (read_geometry(sections_csv, hydrostatics_json, "
            "half_breadths_csv))"
        )


def _deprecated_sections(n_sections, sections) -> int:
    if sections is None:
        return int(n_sections)
    warnings.warn("compute_motions(sections=N) is deprecated; use n_sections=N", DeprecationWarning,
                  stacklevel=3)
    return int(sections)


def _geometry(offsets, n_sections: int, rho: float) -> HullGeometry:
    if isinstance(offsets, HullGeometry):
        if offsets.hydrostatics.rho != rho:
            raise ValueError(f"rho = {rho} kg/m^3, but the given hydrostatics were computed with "
                             f"rho = {offsets.hydrostatics.rho} kg/m^3")
        return offsets
    table = offsets if isinstance(offsets, OffsetTable) else read_offsets(offsets)
    return hull_geometry(table, n_sections=n_sections, rho=rho)


def _sectional_diagnostics(sectional: pd.DataFrame, secs: Sections) -> list[Diagnostic]:
    """The sectional job's diagnostics (Lewis fallbacks, multipole truncation) from ``.attrs``.

    A table read back from CSV without them gets the Lewis fallbacks re-derived from the sections
    (the truncation check needs the multipole solution itself).
    """
    carried = sectional.attrs.get("diagnostics")
    if carried is None:
        carried = lewis(secs.beam, secs.draft, secs.area).diagnostics
    return [d if isinstance(d, Diagnostic) else Diagnostic(**d) for d in carried]


def _float_frame(columns: Mapping[str, np.ndarray], rows: int) -> pd.DataFrame:
    """A DataFrame of float columns built from one fresh (columns, rows) block, the layout
    pandas makes of a dict of float arrays, without its per-column checks and consolidation
    (~40 against ~80-100 us for 12-18 columns of 200 rows)."""
    block = np.empty((len(columns), rows))
    for i, values in enumerate(columns.values()):
        block[i] = values
    return pd.DataFrame(block.T, columns=list(columns), copy=False)


def _coefficient_table(w0, we, response) -> pd.DataFrame:
    f3, f5 = response["F3"], response["F5"]
    coefficients = _float_frame({
        "omega": w0, "omega_e": we,
        **{name: response[name] for name in COEFFICIENT_NAMES},
        **{name: np.full(w0.size, response[name]) for name in RESTORING_NAMES},
        "F3_re": f3.real, "F3_im": f3.imag, "F5_re": f5.real, "F5_im": f5.imag,
    }, w0.size)
    coefficients.attrs["units"] = COEFFICIENT_UNITS
    return coefficients


def head_sea_raos(offsets, **kwargs) -> pd.DataFrame:
    """The RAO table of :func:`compute_motions` (same arguments), diagnostics in ``.attrs``."""
    return compute_motions(offsets, **kwargs).raos


def _rao_table(w0, we, k, eta, length_m, g, extra, added_resistance) -> pd.DataFrame:
    heave, pitch = eta[:, 0], eta[:, 1]
    raos = {
        "frequency_hz": w0 / (2 * np.pi),
        "omega": w0,
        "omega_e": we,
        "wavelength_over_L": wavelength_over_length(w0, length_m, g),
        "omega_sqrt_L_over_g": omega_sqrt_length_over_g(w0, length_m, g),
        "heave": np.abs(heave),
        "heave_phase_deg": np.angle(heave, deg=True),
        "pitch": np.abs(pitch) / k,
        "pitch_phase_deg": np.angle(pitch, deg=True),
        "accel": we**2 * np.abs(heave),
    }
    raos["accel_nd"] = raos["accel"] * length_m / g
    raos["added_resistance"] = added_resistance
    for name, xi_p in extra.items():
        raos[f"accel_{name}"] = we**2 * np.abs(heave - xi_p * pitch)
        raos[f"accel_nd_{name}"] = raos[f"accel_{name}"] * length_m / g
    return _float_frame(raos, w0.size)


def _check_omega(omega) -> np.ndarray:
    w0 = np.atleast_1d(np.asarray(omega, dtype=float))
    if w0.ndim != 1 or w0.size == 0:
        raise ValueError(f"omega must be a non-empty 1-D array of wave frequencies [rad/s], got shape {w0.shape}")
    if not np.all(np.isfinite(w0)) or np.any(w0 <= 0):
        raise ValueError(f"omega must be finite and > 0 rad/s; got min {np.nanmin(w0)!r}")
    if np.any(np.diff(w0) <= 0):
        bad = int(np.argmax(np.diff(w0) <= 0))
        raise ValueError(f"omega must be strictly ascending; omega[{bad + 1}] = {w0[bad + 1]} "
                         f"follows omega[{bad}] = {w0[bad]} rad/s")
    return w0


def _length(default, length) -> float:
    if length is None and default is None:
        raise ValueError("length L [m] is required for sections read back without their offset table")
    length_m = float(default) if length is None else float(length)
    if not length_m > 0:
        raise ValueError(f"length must be > 0 m, got {length_m}")
    return length_m


def _check_points(points) -> dict[str, float]:
    extra = {} if points is None else {str(name): float(x) for name, x in points.items()}
    for name in extra:
        if not _POINT_NAME.match(name):
            raise ValueError(f"point name {name!r} must match {_POINT_NAME.pattern} (it names a column)")
    return extra


def _doubtful_cases(froude, mass_kg, hydro) -> list[Diagnostic]:
    found = []
    if froude > FROUDE_LIMIT:
        found.append(Diagnostic(
            "froude_number",
            f"Fn = {froude:.3f} is above {FROUDE_LIMIT}, beyond the usual range of strip theory; "
            "treat the RAOs as indicative",
            {"froude": float(froude), "limit": FROUDE_LIMIT},
        ))
        warnings.warn(found[-1].message, FroudeNumberWarning, stacklevel=3)
    mismatch = mass_kg / hydro.displacement - 1.0
    if abs(mismatch) > MASS_TOLERANCE:
        found.append(Diagnostic(
            "mass_mismatch",
            f"mass {mass_kg:.4g} kg differs from rho*volume of the offsets {hydro.displacement:.4g} kg "
            f"by {100 * mismatch:+.1f} %: the hull does not float at the table's draft",
            {"mass_kg": mass_kg, "rho_volume_kg": hydro.displacement},
        ))
        warnings.warn(found[-1].message, GeometryWarning, stacklevel=3)
    return found


def _resolution(k, secs) -> list[Diagnostic]:
    spacing = abs(float(secs.x[0] - secs.x[1]))
    short = 2 * np.pi / k < SPACINGS_PER_WAVE * spacing
    if not short.any():
        return []
    found = Diagnostic(
        "wave_resolution",
        f"{int(short.sum())} wave frequencies have wave lengths below {SPACINGS_PER_WAVE:g} section "
        f"spacings ({SPACINGS_PER_WAVE * spacing:.3g} m; shortest {2 * np.pi / k.max():.3g} m): the "
        "integrals along the hull do not resolve them; use more sections",
        {"frequencies": int(short.sum()), "section_spacing_m": spacing},
    )
    warnings.warn(found.message, SeakeepingWarning, stacklevel=3)
    return [found]


def _sorted_by_section_and_omega(table: pd.DataFrame) -> bool:
    """True when the rows already run by section, then by ascending omega (as sectional_table
    writes them): the stable sort would return them unchanged."""
    section = table["section"].to_numpy()
    omega = table["omega"].to_numpy()
    step_section, step_omega = np.diff(section), np.diff(omega)
    return bool(np.all((step_section > 0) | ((step_section == 0) & (step_omega > 0))))


def _sectional_arrays(sectional: pd.DataFrame, secs: Sections, w0, we) -> tuple[np.ndarray, np.ndarray]:
    """(a33, b33) of shape (sections, frequencies) from a :func:`sectional_table`, checked."""
    sectional = without_attrs(sectional)  # the numbers: pandas would deep-copy its diagnostics into every column
    missing = [c for c in SECTIONAL_COLUMNS if c not in sectional.columns]
    if missing:
        raise ValueError(f"sectional table lacks column(s) {missing}; expected {list(SECTIONAL_COLUMNS)}")
    n, f = len(secs.x), w0.size
    if len(sectional) != n * f:
        raise ValueError(f"sectional table has {len(sectional)} rows; expected {n} sections x {f} "
                         f"frequencies = {n * f}")
    tidy = sectional if _sorted_by_section_and_omega(sectional) else sectional.sort_values(
        ["section", "omega"], kind="stable")
    expected = {
        "section": np.repeat(np.asarray(secs.number), f),
        "x_m": np.repeat(np.asarray(secs.x, dtype=float), f),
        "omega": np.tile(w0, n),
        "omega_e": np.tile(we, n),
    }
    for column, want in expected.items():
        got = tidy[column].to_numpy(dtype=float)
        bad = ~np.isclose(got, want, rtol=1e-6, atol=1e-9)
        if bad.any():
            row = int(tidy.index[np.argmax(bad)])
            raise ValueError(f"sectional table row {row}: {column} = {got[bad][0]!r}, expected "
                             f"{want[bad][0]!r} (computed for other sections, frequencies or speed?)")
    return (tidy["added_mass"].to_numpy(dtype=float).reshape(n, f),
            tidy["damping"].to_numpy(dtype=float).reshape(n, f))
