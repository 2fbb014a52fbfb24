"""The reconstruction band: RAOs of every accepted AMECRC reconstruction variant, and their envelope.

:func:`reconstruction_raos` computes, for one hull, the RAOs of every accepted variant of
:mod:`seakeeping.geometry.reconstruction_variants` at every speed with the same strip theory and
settings as the shipped RAO table; :func:`rao_envelope` takes the per-frequency minimum and
maximum over the shipped curve and the variants (so the band always holds the shipped curve);
:func:`band_summary` condenses an envelope and its variants' curves into the numbers the report
states (largest band widths, peak ranges, heave at 1 Hz).

References
----------
.. [1] Salvesen, N., Tuck, E. O. and Faltinsen, O. (1970). Ship motions and sea loads.
   Trans. SNAME 78, 250-287.
"""

from __future__ import annotations

import logging
import warnings
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from seakeeping.tools.frames import without_attrs

logger = logging.getLogger(__name__)

#: The quantities of the band (RAO table columns) and the envelope's columns.
BAND_QUANTITIES = ("heave", "pitch", "accel_nd")
ENVELOPE_COLUMNS = ("frequency_hz", "omega", "wavelength_over_L", "omega_sqrt_L_over_g",
                    *(f"{q}_{end}" for q in BAND_QUANTITIES for end in ("min", "max")))
ENVELOPE_UNITS = {
    "frequency_hz": "Hz", "omega": "rad/s", "wavelength_over_L": "-", "omega_sqrt_L_over_g": "-",
    "heave_min": "- (|eta3|/zeta_a)", "heave_max": "- (|eta3|/zeta_a)",
    "pitch_min": "- (|eta5|/(k zeta_a))", "pitch_max": "- (|eta5|/(k zeta_a))",
    "accel_nd_min": "- (a L/(g zeta_a))", "accel_nd_max": "- (a L/(g zeta_a))",
}
#: Relative agreement of two tables' wave frequencies for them to be enveloped together [-]
#: (both come from the same config grid; CSV round trips keep ~15 digits).
OMEGA_RTOL = 1e-9
#: The frequency at which the summary quotes the heave band [Hz] (the middle of the AMECRC
#: tank's tested range 0.6-1.4 Hz).
HEAVE_AT_HZ = 1.0


def reconstruction_raos(variants, *, froudes: Sequence[float], omega, kyy: float, kg: float,
                        lcg: float | None, mass: float | None, rho: float, g: float, n_sections: int,
                        theory: str, transom: bool, terms: int, length: float,
                        excitation: str = "head_sea_approximation",
                        section_method: str = "lewis", mapping_terms: int = 10,
                        frank_segments: int = 20) -> dict[float, list[pd.DataFrame]]:
    """RAO tables of every accepted variant at every Froude number.

    Parameters
    ----------
    variants : :class:`~seakeeping.geometry.reconstruction_variants.FittedVariant` list (the
        rejected ones are skipped)
    froudes : Froude numbers [-]
    omega : wave frequencies [rad/s] (the shipped table's grid)
    kyy, kg, lcg, mass, rho, g, n_sections, theory, transom, terms, length, excitation,
    section_method, mapping_terms, frank_segments : as
        :func:`seakeeping.strip.compute_motions` (kyy, kg [m], lcg [m from AP] or None = each
        variant's own LCB, mass [kg], rho [kg/m^3], g [m/s^2], number of sections N [-],
        length L [m])

    Returns
    -------
    dict Fn -> list of RAO tables (one per accepted variant, in order), each with
    ``.attrs["variant"]`` and ``.attrs["diagnostics"]``
    """
    from seakeeping.strip import compute_motions
    from seakeeping.strip.excitation import cached_wave_terms

    out: dict[float, list[pd.DataFrame]] = {float(fn): [] for fn in froudes}
    with cached_wave_terms():  # a variant's pressure-integration wave terms once, not once per speed
        for variant in variants:
            if not variant.accepted:
                continue
            with warnings.catch_warnings():
                # the Froude-number and Lewis warnings are the shipped table's too, reported there
                warnings.simplefilter("ignore")
                # the sections and hydrostatics do not depend on the speed: cut once per variant
                # (compute_motions would cut the same sections again for every Froude number)
                # (and the variant's check cut them already: reused when it cut as many at this rho)
                geometry = variant.hull_geometry(n_sections, rho)
                for fn in froudes:
                    result = compute_motions(geometry, froude=fn, omega=omega, kyy=kyy, kg=kg, lcg=lcg,
                                             mass=mass, rho=rho, g=g, theory=theory,
                                             transom=transom, terms=terms, length=length, excitation=excitation,
                                             section_method=section_method, mapping_terms=mapping_terms,
                                             frank_segments=frank_segments)
                    raos = result.raos
                    raos.attrs["variant"] = variant.name
                    out[float(fn)].append(raos)
    return out


def rao_envelope(shipped: pd.DataFrame, variants: Sequence[pd.DataFrame]) -> pd.DataFrame:
    """Per-frequency minimum and maximum of heave, pitch and accel_nd over the shipped RAO table
    and the variants' (columns :data:`ENVELOPE_COLUMNS`, the shipped table's frequency grid).

    Raises ValueError if a variant's table has another frequency grid or lacks a column.
    """
    omega = shipped["omega"].to_numpy(dtype=float)
    stacks = {q: [shipped[q].to_numpy(dtype=float)] for q in BAND_QUANTITIES}
    for n, table in enumerate(variants):
        name = table.attrs.get("variant", f"#{n}")
        table = without_attrs(table)  # its diagnostics are not deep-copied into every column read
        missing = [c for c in ("omega", *BAND_QUANTITIES) if c not in table.columns]
        if missing:
            raise ValueError(f"RAO table of variant {name} lacks column(s) {missing}")
        other = table["omega"].to_numpy(dtype=float)
        if other.shape != omega.shape or not np.allclose(other, omega, rtol=OMEGA_RTOL, atol=0.0):
            raise ValueError(f"RAO table of variant {name} has another frequency grid than the shipped "
                             f"table ({other.size} vs {omega.size} frequencies)")
        for q in BAND_QUANTITIES:
            stacks[q].append(table[q].to_numpy(dtype=float))
    frame = {c: shipped[c].to_numpy(dtype=float) for c in ENVELOPE_COLUMNS[:4]}
    for q, curves in stacks.items():
        values = np.vstack(curves)
        frame[f"{q}_min"], frame[f"{q}_max"] = values.min(axis=0), values.max(axis=0)
    envelope = pd.DataFrame(frame, columns=list(ENVELOPE_COLUMNS))
    envelope.attrs["units"] = dict(ENVELOPE_UNITS)
    envelope.attrs["members"] = 1 + len(variants)
    return envelope


def curve_numbers(raos: pd.DataFrame, at_hz: float = HEAVE_AT_HZ) -> dict[str, float]:
    """Heave and pitch peaks (maxima over the computed frequencies) [-] and heave at ``at_hz``
    [Hz] (linear interpolation; NaN outside the table's range) of one RAO table."""
    raos = without_attrs(raos)  # its diagnostics are not deep-copied into every column read
    f = raos["frequency_hz"].to_numpy(dtype=float)
    heave = raos["heave"].to_numpy(dtype=float)
    inside = f.min() <= at_hz <= f.max()
    return {"heave_peak": float(heave.max()), "pitch_peak": float(raos["pitch"].max()),
            "accel_nd_peak": float(raos["accel_nd"].max()),
            "heave_at_hz": float(np.interp(at_hz, f, heave)) if inside else float("nan")}


def band_summary(envelope: pd.DataFrame, shipped: pd.DataFrame, variants: Sequence[pd.DataFrame],
                 at_hz: float = HEAVE_AT_HZ) -> dict[str, Any]:
    """The band's numbers: per quantity the largest width max - min [-] and the frequency [Hz]
    where it occurs; the shipped value and the range over all members of the heave and pitch
    peaks and of the heave at ``at_hz``."""
    f = envelope["frequency_hz"].to_numpy(dtype=float)
    out: dict[str, Any] = {"members": 1 + len(variants), "at_hz": at_hz}
    for q in BAND_QUANTITIES:
        width = envelope[f"{q}_max"].to_numpy(dtype=float) - envelope[f"{q}_min"].to_numpy(dtype=float)
        i = int(np.argmax(width))
        out[f"{q}_width_max"], out[f"{q}_width_max_at_hz"] = float(width[i]), float(f[i])
    numbers = [curve_numbers(shipped, at_hz)] + [curve_numbers(v, at_hz) for v in variants]
    for key in numbers[0]:
        values = np.array([n[key] for n in numbers])
        out[key] = {"shipped": float(values[0]), "min": float(np.nanmin(values)), "max": float(np.nanmax(values))}
    return out


def envelope_sidecar(hull: str, froude: float, summary: Mapping[str, Any], shipped: Mapping[str, Any],
                     variants: Sequence[Mapping[str, Any]], tolerances: Mapping[str, float]) -> dict[str, Any]:
    """The envelope's JSON sidecar: what the band is, the shipped reconstruction and every
    alternative (used or rejected, with its parameters and fitted particulars), the tolerances and
    the band's numbers. ``members`` = 1 (the shipped one) + the alternatives used."""
    used = [v["name"] for v in variants if v["accepted"]]
    if summary["members"] != 1 + len(used):
        raise ValueError(f"band summary over {summary['members']} curves, but 1 + {len(used)} reconstructions used")
    return {
        "hull": hull, "froude": float(froude),
        "what": ("per-frequency range of the RAOs over the shipped reconstruction and the alternative "
                 "reconstructions that match Table 1 (docs/amecrc-reconstruction.md); NOT the tank models' lines"),
        "members": 1 + len(used), "used": used,
        "rejected": {v["name"]: v["rejected_because"] for v in variants if not v["accepted"]},
        "tolerances": dict(tolerances), "units": dict(ENVELOPE_UNITS), "summary": dict(summary),
        "shipped": dict(shipped), "variants": list(variants),
    }


def reconstruction_band(offsets, shipped_raos: Sequence[pd.DataFrame], settings: Mapping[str, Any],
                        variant_names: Sequence[str], *, omega, source: str = "offsets"
                        ) -> list[tuple[pd.DataFrame, dict[str, Any]]]:
    """The pipeline's band job for one hull: refit, check, compute, envelope, at every speed.

    Parameters
    ----------
    offsets : the shipped :class:`~seakeeping.geometry.OffsetTable` (with its ``form_*`` and
        target metadata, as ``scripts/make_offsets.py`` writes it)
    shipped_raos : the shipped RAO tables, one per Froude number of ``settings["entry"]["froude"]``
    settings : :func:`seakeeping.io.config.rule_settings` of the hull for rule ``reconstruction``
        (its entry keys and globals in :data:`seakeeping.io.config.RULE_KEYS`)
    variant_names : keys of :data:`~seakeeping.geometry.reconstruction_variants.VARIANTS`
    omega : wave frequencies [rad/s] of the shipped RAO tables (the motions job's grid,
        :func:`seakeeping.io.config.wave_omega` of the hull's ``frequency_hz`` and ``frequencies``)
    source : the offsets' file name, for error messages

    Returns
    -------
    one (envelope table, sidecar dict) per Froude number, in the entry's order
    """
    from seakeeping.geometry.reconstruction_variants import (
        TOLERANCES, FittedVariant, check_table, fit_variants, particulars_from, shipped_form)

    entry, glob = settings["entry"], settings["global"]
    froudes = [float(fn) for fn in entry["froude"]]
    if len(shipped_raos) != len(froudes):
        raise ValueError(f"{len(shipped_raos)} shipped RAO tables for {len(froudes)} Froude numbers")
    cb = (entry.get("published") or {}).get("cb")
    target = particulars_from(offsets, cb=float("nan") if cb is None else float(cb), source=source)
    shipped = shipped_form(offsets, source=source)
    measured, reasons = check_table(offsets, target)
    if reasons:
        logger.warning("%s: the shipped reconstruction itself misses Table 1: %s", source, "; ".join(reasons))
    fitted = fit_variants(variant_names, target, shipped)
    for v in fitted:
        if not v.accepted:
            logger.warning("%s: variant %s not used: %s", source, v.name, "; ".join(v.reasons))
    shipped_record = FittedVariant("shipped", shipped, offsets, measured, not reasons, reasons).as_dict()
    records = [v.as_dict() for v in fitted]
    curves = reconstruction_raos(
        fitted, froudes=froudes, omega=omega, kyy=entry["kyy"], kg=entry["kg"], lcg=entry["lcg"],
        mass=entry["displacement"], rho=entry["rho"], g=glob["g"], n_sections=glob["sections"],
        theory=glob["theory"], transom=glob["transom"], terms=glob["terms"], length=entry["length"],
        excitation=glob["excitation"], section_method=glob["section_method"],
        mapping_terms=glob["mapping_terms"], frank_segments=glob["frank_segments"])
    out = []
    for fn, shipped_table in zip(froudes, shipped_raos):
        envelope = rao_envelope(shipped_table, curves[fn])
        summary = band_summary(envelope, shipped_table, curves[fn])
        out.append((envelope, envelope_sidecar(settings["hull"], fn, summary, shipped_record, records, TOLERANCES)))
    return out
