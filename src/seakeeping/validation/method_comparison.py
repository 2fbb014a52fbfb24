"""Choice of methods by measurement: every section method x theory x excitation against Journée.

For each case (hull, Froude number with tank data) and each combination of

- ``section_method`` (the sectional hydrodynamic methods of :mod:`seakeeping.sectional`),
- ``theory`` (:data:`seakeeping.strip.coefficients.THEORIES`),
- ``excitation`` (:data:`seakeeping.strip.excitation.EXCITATIONS`),

the three validation layers of :mod:`seakeeping.validation.layers` are paired with the data and
measured by its metrics (:func:`~seakeeping.validation.layers.layer_metrics`; no second
metrics implementation): radiation A_jk, B_jk (forced oscillation), excitation X3, X5 and
phases (restrained model), motions heave, pitch and phases, and the mean added resistance
(quantity ``added_resistance`` of the motions layer, scored as a column of its own) where the RAO
table and the data carry it.

The sectional coefficients a33, b33 depend on the section method only (theory and excitation
do not change them): they are computed once per (case, section method), at the wave grid's
encounter frequencies for the motions and at the forced-oscillation frequencies for the
radiation layer, and reused by every theory and excitation; the radiation layer's points and
metrics depend on the theory only and are reused by every excitation; the layer scores are
computed once and reused by every leave-one-case-out subset (a case's scores do not depend on
the other cases).

Criterion (:func:`method_ranking`), fixed before any number was looked at:

- per case and layer, the **layer score** = mean over the layer's amplitude quantities of the
  metrics' ``median_abs_relative_error`` (the report's "typical |rel. error|"): radiation the
  eight A_jk, B_jk; excitation |X3|, |X5|; motions heave and the **pitch resonance position**
  |peak_x_error| / peak_x_measured instead of the pitch amplitude (the data README: measured
  pitch lies 6–19 % above converged linear theory even far from resonance, so pitch is judged by
  the resonance position and by the captive layers; a peak at the edge of the measured range
  has no position and is left out);
- per combination and layer, the median of the layer scores over the cases that have that
  layer; the **overall score** = mean of the radiation, excitation and motions medians; lowest
  wins. Phases (rmse [deg]) and added resistance are tabulated beside it, not in the score
  (degrees do not add to relative errors; the added resistance is Gerritsma–Beukelman's formula
  on top of the motions, a method of its own that no switch here chooses).

References
----------
.. [1] Journée, J.M.J. (1992) *Experiments and calculations on four Wigley hullforms*, TU Delft
   Ship Hydromechanics Laboratory, report 0909.
.. [2] Salvesen, N., Tuck, E. O. and Faltinsen, O. (1970). Ship motions and sea loads.
   Trans. SNAME 78, 250–287.
"""

from __future__ import annotations

import logging
import math
import time
import warnings
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from seakeeping.conventions import COEFFICIENT_NAMES, fn_tag, froude_speed, omega_sqrt_length_over_g
from seakeeping.sectional.closefit import cached_close_fits
from seakeeping.strip.excitation import cached_wave_terms
from seakeeping.tools.frames import without_attrs
from seakeeping.validation import layers

logger = logging.getLogger(__name__)

#: The columns naming one combination of methods.
COMBINATION = ("section_method", "theory", "excitation")
#: Quantities of each layer's score (pitch amplitude replaced by its resonance position).
SCORE_QUANTITIES = {
    "radiation": ("A33", "B33", "A55", "B55", "A35", "B35", "A53", "B53"),
    "excitation": ("X3", "X5"),
    "motions": ("heave", "pitch_resonance"),
}
#: Phase quantities tabulated per layer (rmse [deg], not in the score).
PHASE_QUANTITIES = {"excitation": ("X3_phase", "X5_phase"), "motions": ("heave_phase", "pitch_phase")}
#: Layers of the overall score.
SCORED_LAYERS = ("radiation", "excitation", "motions")
#: Encounter-frequency points of the radiation curve (as the forward-speed section draws it).
RADIATION_POINTS = 120


def available_section_methods() -> tuple[str, ...]:
    """The section methods seakeeping offers (:data:`seakeeping.sectional.methods.SECTION_METHODS`)."""
    from seakeeping.sectional.methods import SECTION_METHODS

    return tuple(SECTION_METHODS)


def _method_keywords(method: str, *, mapping_terms: int, frank_segments: int) -> dict[str, Any]:
    """Keywords of the sectional functions for ``method`` (rejects an unknown one, naming the offered)."""
    from seakeeping.sectional.methods import check_section_method

    return {"section_method": check_section_method(method), "mapping_terms": int(mapping_terms),
            "frank_segments": int(frank_segments)}


@dataclass(frozen=True)
class ComparisonCase:
    """One hull at one Froude number with its tank data.

    Attributes
    ----------
    hull : hull id
    froude : Fn [-]
    geometry : :class:`~seakeeping.geometry.results.HullGeometry` with the section contours
        (``half_breadths``, for pressure integration): cut from the offsets or read back with
        the geometry job's half-breadth grid
    entry : the hull's config entry: length [m], kyy [m], kg [m], lcg [m from AP] or None,
        displacement [kg], rho [kg/m^3]
    omega : wave frequencies [rad/s] of the motions (ascending; the pipeline's
        ``seakeeping.io.config.wave_omega`` of the hull)
    forced, wave_loads : :class:`~seakeeping.validation.captive.CaptiveData` at this Fn
    motions : :class:`~seakeeping.validation.experiments.Experiment` at this Fn
    """

    hull: str
    froude: float
    geometry: Any
    entry: Mapping[str, Any]
    omega: Any
    forced: Sequence[Any] = field(default_factory=tuple)
    wave_loads: Sequence[Any] = field(default_factory=tuple)
    motions: Sequence[Any] = field(default_factory=tuple)


def comparison_cases(hull: str, entry: Mapping[str, Any], geometry, experiments: Iterable, *, omega,
                     g: float = 9.81) -> list[ComparisonCase]:
    """The hull's cases: one per Froude number (three decimals) of its tank-data files.

    Parameters
    ----------
    hull : hull id
    entry : the hull's config entry (see :class:`ComparisonCase`)
    geometry : the hull's HullGeometry (with section contours)
    experiments : tank-data files of any kind (motions, forced_oscillation, wave_loads)
    omega : wave frequencies [rad/s] of the motions
    g : acceleration of gravity [m/s^2]
    """
    from seakeeping.validation.captive import read_captive
    from seakeeping.validation.experiments import file_kind, read_experiment

    found: dict[str, dict[str, list]] = {}
    for path in experiments:
        kind = file_kind(path)
        reader = read_experiment if kind == "motions" else read_captive
        data = reader(path, hull=hull, length=float(entry["length"]), g=g)
        found.setdefault(fn_tag(data.froude), {"motions": [], "forced_oscillation": [], "wave_loads": []})[kind].append(data)
    return [ComparisonCase(hull, float(tag), geometry, entry, np.asarray(omega, float), tuple(v["forced_oscillation"]),
                           tuple(v["wave_loads"]), tuple(v["motions"]))
            for tag, v in sorted(found.items(), key=lambda item: float(item[0]))]


def _radiation_grid(forced: Sequence, length: float, g: float) -> np.ndarray:
    """Encounter frequencies [rad/s] spanning the forced-oscillation data (x 0.9 ... 1.05).

    The same span as the forward-speed section's curve (seakeeping.report.speed), so the
    radiation metrics here equal the report's for the shipped method.
    """
    x = np.concatenate([f.data["omega_e_sqrt_L_over_g"].to_numpy(float) for f in forced])
    return np.linspace(0.9 * x.min(), 1.05 * x.max(), RADIATION_POINTS) * math.sqrt(g / length)


def _arrays(table: pd.DataFrame, n_sections: int) -> tuple[np.ndarray, np.ndarray]:
    """a33 [kg/m], b33 [kg/(m s)] of a :func:`~seakeeping.strip.sectional_table`, (sections, F)."""
    return (table["added_mass"].to_numpy(float).reshape(n_sections, -1),
            table["damping"].to_numpy(float).reshape(n_sections, -1))


def _radiation_frame(case: ComparisonCase, a33, b33, we, *, theory, transom, g) -> pd.DataFrame:
    """Global A_jk, B_jk at ``we`` as :func:`~seakeeping.strip.radiation.forced_oscillation_coefficients`."""
    from seakeeping.strip.coefficients import strip_theory_coefficients

    secs, hydro = case.geometry.sections, case.geometry.hydrostatics
    length = float(case.entry["length"])
    lcg = case.entry.get("lcg")
    xi = np.asarray(secs.x, dtype=float) - (hydro.lcb if lcg is None else float(lcg))
    h = strip_theory_coefficients(xi, a33, b33, we, speed=froude_speed(case.froude, length, g),
                                  transom=transom, theory=theory)
    frame = pd.DataFrame({"omega_e": we, "omega_e_sqrt_L_over_g": omega_sqrt_length_over_g(we, length, g),
                          **{name: h[name] for name in COEFFICIENT_NAMES}})
    frame.attrs["volume_m3"] = hydro.volume
    return frame


def added_resistance_points(raos: pd.DataFrame, experiment) -> pd.DataFrame:
    """Measured mean added resistance R_aw/(rho g zeta_a^2 B^2/L) and the computed one at its lambda/L.

    Points of quantity ``added_resistance`` in layer ``motions`` (the free model's runs;
    :data:`~seakeeping.validation.layers.POINT_COLUMNS`), built like :func:`~seakeeping.validation.layers.motion_points`; empty when either side lacks it.
    """
    # the rows as motion_points selects them (once per data table inside compare_methods)
    rows = layers._selected(experiment.data, "quantity", "added_resistance", layers._WAVE_COLUMNS)
    if rows is None or "added_resistance" not in raos.columns:
        return pd.DataFrame(columns=list(layers.POINT_COLUMNS))
    x = rows["wavelength_over_L"]
    value, inside = layers._interp(x, raos["wavelength_over_L"].to_numpy(float),
                                   raos["added_resistance"].to_numpy(float))
    return layers._frame("motions", experiment.hull, experiment.froude, "added_resistance", x,
                         rows["value"], value, inside, rows["suspect"], rows["wave_amplitude_m"],
                         rows["source_ref"])


def _radiation_layer(case: ComparisonCase, radiation: pd.DataFrame | None, *, g: float) -> tuple[list, dict]:
    """Points and curves of the radiation layer of a case (:func:`compare_methods`); none without forced data."""
    length = float(case.entry["length"])
    points, curves = [], {}
    if radiation is not None and case.forced:
        data = case.forced[0]
        rho, vol = data.constants["rho_kg_m3"], data.constants["volume_m3"]
        x = radiation["omega_e_sqrt_L_over_g"].to_numpy(float)
        for n in layers.COEFFICIENTS:
            scale = layers.coefficient_scale(n, rho=rho, volume=vol, length=length, g=g)
            curves[("radiation", n)] = (x, radiation[n].to_numpy(float) / scale)
        points += [layers.radiation_points(radiation, d, g=g) for d in case.forced]
    return points, curves


def _wave_layers(case: ComparisonCase, coefficients: pd.DataFrame, raos: pd.DataFrame, *,
                 g: float) -> tuple[list, dict]:
    """Points and curves of the excitation and motions layers of a case (:func:`compare_methods`)."""
    length = float(case.entry["length"])
    points, curves = [], {}
    if case.wave_loads:
        ex = layers.excitation_curve(coefficients, case.wave_loads[0], length=length, g=g)
        for q in ("X3", "X5", "X3_phase", "X5_phase"):
            curves[("excitation", q)] = (ex["x"].to_numpy(), ex[q].to_numpy())
        points += [layers.excitation_points(coefficients, d, g=g) for d in case.wave_loads]
    xm = raos["wavelength_over_L"].to_numpy(float)
    for q in ("heave", "pitch", "added_resistance"):
        if q in raos.columns:
            curves[("motions", q)] = (xm, raos[q].to_numpy(float))
    points += [layers.motion_points(raos, d) for d in case.motions]
    points += [added_resistance_points(raos, d) for d in case.motions]
    return points, curves


@layers.cached_selections()  # the measured rows selected once per data table, not per combination
@cached_close_fits()  # a hull's close-fit maps fitted once, not per Froude number and frequency grid
@cached_wave_terms()  # a case's pressure-integration wave terms once, not per method and theory
def compare_methods(cases: Sequence[ComparisonCase], *, section_methods: Sequence[str] | None = None,
                    theories: Sequence[str] | None = None, excitations: Sequence[str] | None = None,
                    g: float = 9.81, terms: int = 7, transom: bool = True, mapping_terms: int = 10,
                    frank_segments: int = 20) -> pd.DataFrame:
    """Layer metrics of every combination of methods on every case.

    Parameters
    ----------
    cases : :func:`comparison_cases`
    section_methods : section methods to run (default: all of :func:`available_section_methods`)
    theories : strip-theory speed formulations (default: all of ``THEORIES``)
    excitations : excitation methods (default: all of ``EXCITATIONS``)
    g : acceleration of gravity [m/s^2]
    terms : Ursell–Tasai multipole terms M
    transom : include the transom terms
    mapping_terms : conformal-mapping coefficients N of ``close_fit``
    frank_segments : segments per half-section of ``frank``

    Returns
    -------
    DataFrame: :data:`COMBINATION` columns, then :data:`~seakeeping.validation.layers.METRIC_COLUMNS`;
    ``.attrs["seconds"]`` = {section method: CPU wall time [s] of its sectional solves and all
    its combinations}, ``.attrs["warnings"]`` = the distinct warning messages raised
    """
    from seakeeping.strip.coefficients import THEORIES
    from seakeeping.strip.excitation import EXCITATIONS
    from seakeeping.strip.motions import motion_response, sectional_table

    methods = tuple(section_methods or available_section_methods())
    theories = tuple(theories or THEORIES)
    excitations = tuple(excitations or EXCITATIONS)
    options = dict(mapping_terms=mapping_terms, frank_segments=frank_segments)
    for m in methods:
        _method_keywords(m, **options)
    tables, seconds, messages = [], {m: 0.0 for m in methods}, {}
    for case in cases:
        e = case.entry
        length, rho = float(e["length"]), float(e.get("rho", 1000.0))
        secs = case.geometry.sections
        w0 = np.asarray(case.omega, dtype=float)
        we_forced = _radiation_grid(case.forced, length, g) if case.forced else None
        for method in methods:
            start = time.perf_counter()
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                kw = _method_keywords(method, **options)
                motion_table = sectional_table(secs, w0, case.froude, rho=rho, g=g, terms=terms,
                                               length=length, **kw)
                forced = None
                if we_forced is not None:
                    # froude 0: the table's "wave" frequencies are then the encounter frequencies
                    forced = _arrays(sectional_table(secs, we_forced, 0.0, rho=rho, g=g, terms=terms,
                                                     length=length, **kw), len(secs.x))
                for theory in theories:
                    radiation = (None if forced is None else
                                 _radiation_frame(case, *forced, we_forced, theory=theory, transom=transom, g=g))
                    # the radiation layer's metrics depend on the theory only: once for every excitation
                    # (its groups come first and are disjoint from the others': the rows of one layer_metrics call)
                    rad_points, rad_curves = _radiation_layer(case, radiation, g=g)
                    rad_metrics = layers.layer_metrics(layers._concat(rad_points), rad_curves)
                    for excitation in excitations:
                        result = motion_response(
                            case.geometry, motion_table, froude=case.froude, omega=w0, kyy=e["kyy"],
                            kg=e["kg"], lcg=e.get("lcg"), mass=e.get("displacement"), rho=rho, g=g,
                            theory=theory, transom=transom, terms=terms, length=length,
                            excitation=excitation)
                        # the numbers only: without their diagnostics, which pandas would deep-copy into every column read
                        wave_points, wave_curves = _wave_layers(case, without_attrs(result.coefficients),
                                                                without_attrs(result.raos), g=g)
                        metrics = layers.layer_metrics(layers._concat(wave_points), wave_curves)
                        if len(rad_metrics):
                            metrics = (pd.concat([rad_metrics, metrics], ignore_index=True) if len(metrics)
                                       else rad_metrics.copy())
                        metrics.insert(0, "excitation", excitation)
                        metrics.insert(0, "theory", theory)
                        metrics.insert(0, "section_method", method)
                        tables.append(metrics)
            for w in caught:
                messages.setdefault(str(w.message), (case.hull, case.froude, method))
            seconds[method] += time.perf_counter() - start
            logger.info("%s Fn %.3f %s: %d combinations in %.2f s", case.hull, case.froude, method,
                        len(theories) * len(excitations), time.perf_counter() - start)
    frames = [t for t in tables if len(t)]
    out = (pd.concat(frames, ignore_index=True) if frames
           else pd.DataFrame(columns=[*COMBINATION, *layers.METRIC_COLUMNS]))
    out = out.drop(columns="sources")
    out.attrs.update(seconds=seconds, warnings=[f"{h} Fn {fn:g} {m}: {msg}" for msg, (h, fn, m) in messages.items()])
    return out


def layer_scores(metrics: pd.DataFrame) -> pd.DataFrame:
    """Per combination, case and layer: the layer score and the phase rmse (module docstring).

    Returns columns section_method, theory, excitation, hull, froude, layer, score [-] (mean of
    the layer's :data:`SCORE_QUANTITIES` errors), n_quantities, phase_rmse_deg (mean of the
    layer's phase rmse, NaN without phases).

    Groups in the order of their first row (as ``groupby(sort=False)``), each group's values in
    the table's order; means and counts on numpy slices of one sort by group (no pandas object
    per group: ~10^3 groups on the shipped run, and :func:`leave_one_case_out` reuses them).
    """
    keys = [*COMBINATION, "hull", "froude", "layer"]
    quantity = metrics["quantity"].to_numpy(dtype=object)
    layer = metrics["layer"].to_numpy(dtype=object).copy()
    layer[quantity == "added_resistance"] = "added_resistance"  # its own column
    pitch = np.flatnonzero((layer == "motions") & (quantity == "pitch"))
    rows = metrics.iloc[pitch]
    usable = ~rows["peak_at_edge"].astype(bool) & rows["peak_x_measured"].gt(0)
    resonance = np.where(usable, (rows["peak_x_error"] / rows["peak_x_measured"]).abs(), np.nan)
    # the pitch rows again, as quantity pitch_resonance, after all the others (as concatenated before)
    take = np.concatenate([np.arange(len(metrics)), pitch])
    frame = metrics[keys[:-1]].iloc[take].reset_index(drop=True)
    frame["layer"] = layer[take]
    quantity = np.concatenate([quantity, np.full(pitch.size, "pitch_resonance", dtype=object)])
    error = np.concatenate([metrics["median_abs_relative_error"].to_numpy(float), np.asarray(resonance, float)])
    rmse = np.concatenate([metrics["rmse"].to_numpy(float), metrics["rmse"].to_numpy(float)[pitch]])
    groups = layers.group_rows(frame, keys)
    firsts = [g[0] for g in groups]
    scores, counts, phase_rmse = [], [], []
    for g in groups:
        name = frame.at[g[0], "layer"]
        values = error[g][np.isin(quantity[g], SCORE_QUANTITIES.get(name, (name,)))]
        values = values[~np.isnan(values)]
        phases = rmse[g][np.isin(quantity[g], PHASE_QUANTITIES.get(name, ()))]
        phases = phases[~np.isnan(phases)]
        scores.append(float(values.mean()) if len(values) else np.nan)
        counts.append(int(values.size))
        phase_rmse.append(float(phases.mean()) if len(phases) else np.nan)
    out = {k: frame[k].to_numpy()[firsts] if firsts else [] for k in keys}
    out.update(score=scores, n_quantities=counts, phase_rmse_deg=phase_rmse)
    return pd.DataFrame(out, columns=[*keys, "score", "n_quantities", "phase_rmse_deg"])


def method_ranking(metrics: pd.DataFrame) -> pd.DataFrame:
    """One row per combination: the median over cases of each layer's score, the overall score, the rank.

    Columns: :data:`COMBINATION`; ``radiation_score``, ``excitation_score``, ``motions_score``,
    ``added_resistance_score`` (median layer score [-], NaN where no case has the layer); ``excitation_phase_deg``,
    ``motions_phase_deg`` (median phase rmse [deg]); ``overall`` = mean of the
    :data:`SCORED_LAYERS` medians that exist; ``n_cases``; ``rank`` (1 = lowest overall; ties
    keep the order of the methods).
    """
    return ranking_from_scores(layer_scores(metrics))


def ranking_from_scores(scores: pd.DataFrame) -> pd.DataFrame:
    """:func:`method_ranking` from the :func:`layer_scores` of its metrics (the scores of a subset
    of the cases are the rows of those cases: a layer score depends on its own case only)."""
    rows = []
    # the groups of groupby(COMBINATION, sort=False) as numpy slices (medians are exact: the same
    # middle values whatever the container)
    combination = {k: scores[k].to_numpy() for k in COMBINATION}
    layer_of, hull, froude = (scores[k].to_numpy() for k in ("layer", "hull", "froude"))
    score, phase = scores["score"].to_numpy(float), scores["phase_rmse_deg"].to_numpy(float)
    for g in layers.group_rows(scores, COMBINATION):
        row = {k: combination[k][g[0]] for k in COMBINATION}
        for layer in (*SCORED_LAYERS, "added_resistance"):
            mine = score[g][layer_of[g] == layer]
            mine = mine[~np.isnan(mine)]
            row[f"{layer}_score"] = float(np.median(mine)) if len(mine) else np.nan
        for layer in PHASE_QUANTITIES:
            mine = phase[g][layer_of[g] == layer]
            mine = mine[~np.isnan(mine)]
            row[f"{layer}_phase_deg"] = float(np.median(mine)) if len(mine) else np.nan
        scored = [row[f"{layer}_score"] for layer in SCORED_LAYERS if np.isfinite(row[f"{layer}_score"])]
        row["overall"] = float(np.mean(scored)) if scored else np.nan
        row["n_cases"] = len(set(zip(hull[g].tolist(), froude[g].tolist())))
        rows.append(row)
    table = pd.DataFrame(rows)
    if table.empty:
        return table
    table["rank"] = table["overall"].rank(method="first").astype("Int64")
    return table.sort_values("rank", kind="stable").reset_index(drop=True)


def headline(metrics: pd.DataFrame, hull: str, froude: float, combination: Sequence[str]) -> dict[str, float]:
    """Typical |rel. error| of A33, B33, B55, X5 and the heave and pitch peak errors of one case.

    Keys: A33, B33, B55, X5 (``median_abs_relative_error`` [-]); heave_peak, pitch_peak
    (``peak_amplitude_error_relative`` [-]); pitch_peak_x (``peak_x_error`` [-] in lambda/L).
    """
    sel = metrics
    for name, value in zip(COMBINATION, combination):
        sel = sel[sel[name] == value]
    sel = sel[(sel["hull"] == hull) & (sel["froude"].map(fn_tag) == fn_tag(froude))].set_index("quantity")

    def get(q, column):
        return float(sel.at[q, column]) if q in sel.index else float("nan")

    return {"A33": get("A33", "median_abs_relative_error"), "B33": get("B33", "median_abs_relative_error"),
            "B55": get("B55", "median_abs_relative_error"), "X5": get("X5", "median_abs_relative_error"),
            "heave_peak": get("heave", "peak_amplitude_error_relative"),
            "pitch_peak": get("pitch", "peak_amplitude_error_relative"),
            "pitch_peak_x": get("pitch", "peak_x_error")}


def markdown_table(ranking: pd.DataFrame) -> str:
    """The ranking as a markdown table (percentages for the relative scores, degrees for phases)."""
    head = ("| rank | section method | theory | excitation | radiation | excitation | motions | overall "
            "| X phase rmse | motion phase rmse | added resistance |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]

    def pct(v):
        return "" if not np.isfinite(v) else f"{100 * v:.1f} %"

    def deg(v):
        return "" if not np.isfinite(v) else f"{v:.0f}°"

    for r in ranking.itertuples():
        lines.append(f"| {r.rank} | {r.section_method} | {r.theory} | {r.excitation} | {pct(r.radiation_score)} "
                     f"| {pct(r.excitation_score)} | {pct(r.motions_score)} | {pct(r.overall)} "
                     f"| {deg(r.excitation_phase_deg)} | {deg(r.motions_phase_deg)} | {pct(r.added_resistance_score)} |")
    return "\n".join(lines) + "\n"


def run_method_comparison(hulls: Mapping[str, Mapping[str, Any]], *, section_methods: Sequence[str],
                          settings: Mapping[str, Any], out_dir, shipped: Sequence[str],
                          paper: Sequence[str]) -> dict[str, Any]:
    """The pipeline job: every combination on every configured hull with tank data, written to ``out_dir``.

    Parameters
    ----------
    hulls : hull id -> {"entry": config entry, "geometry": HullGeometry with contours,
        "experiments": tank-data files, "omega": wave frequencies [rad/s]}
    section_methods : the section methods to run (``report.method_comparison.section_methods``)
    settings : the global settings (g [m/s^2], terms, transom, mapping_terms, frank_segments)
    out_dir : directory for ``metrics.csv``, ``ranking.csv``, ``ranking.md``, ``index.json``
    shipped : (section_method, theory, excitation) of the run's config
    paper : the same of the ``paper`` preset

    Returns
    -------
    the index written to ``out_dir/index.json``: cases, section methods run and offered, the
    run time [s] per section method, the shipped and the paper's combination with their ranks,
    the distinct warnings, and ``shipped_minus_paper_leave_one_out`` (:func:`leave_one_case_out`
    of the shipped against the paper's combination [-], when both were run and differ)
    """
    import json
    from pathlib import Path

    from seakeeping.tools.files import write_bytes

    start = time.perf_counter()
    g = float(settings["g"])
    cases = []
    for hull, h in hulls.items():
        cases += comparison_cases(hull, h["entry"], h["geometry"], h["experiments"], omega=h["omega"], g=g)
    metrics = compare_methods(cases, section_methods=section_methods, g=g, terms=int(settings["terms"]),
                              transom=bool(settings["transom"]), mapping_terms=int(settings.get("mapping_terms", 10)),
                              frank_segments=int(settings.get("frank_segments", 20)))
    ranking = method_ranking(metrics)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)

    def rank_of(combination):
        sel = ranking
        for name, value in zip(COMBINATION, combination):
            sel = sel[sel[name] == value]
        return int(sel["rank"].iloc[0]) if len(sel) else None

    index = {
        "cases": [{"hull": c.hull, "froude": c.froude,
                   "layers": [k for k, v in (("radiation", c.forced), ("excitation", c.wave_loads),
                                             ("motions", c.motions)) if v]} for c in cases],
        "section_methods": list(section_methods), "offered": list(available_section_methods()),
        "seconds": {**metrics.attrs["seconds"], "total": time.perf_counter() - start},
        "shipped": {"combination": list(shipped), "rank": rank_of(shipped)},
        "paper": {"combination": list(paper), "rank": rank_of(paper)},
        "combinations": int(len(ranking)), "warnings": metrics.attrs["warnings"],
    }
    if index["shipped"]["rank"] and index["paper"]["rank"] and tuple(shipped) != tuple(paper) and len(cases) > 1:
        low, high = leave_one_case_out(metrics, shipped, paper)
        index["shipped_minus_paper_leave_one_out"] = [low, high]
    metrics.to_csv(out / "metrics.csv", index=False)
    ranking.to_csv(out / "ranking.csv", index=False)
    write_bytes(out / "ranking.md", markdown_table(ranking).encode("utf-8"))
    write_bytes(out / "index.json", json.dumps(index, indent=1, sort_keys=True).encode("utf-8"))
    logger.info("%d cases x %d combinations in %.1f s", len(cases), len(ranking), index["seconds"]["total"])
    return index


def leave_one_case_out(metrics: pd.DataFrame, combination: Sequence[str],
                       reference: Sequence[str]) -> tuple[float, float]:
    """Range of overall(combination) - overall(reference) [-] over the subsets that leave one case out.

    A switch is robustly better when the difference is negative in every subset: no single hull-speed
    case decides it. Both combinations must be in ``metrics``; the cases are its (hull, froude) pairs.
    """
    cases = metrics[["hull", "froude"]].drop_duplicates().itertuples(index=False)
    scores = layer_scores(metrics)  # once: each case's scores do not depend on the other cases
    diffs = []
    for hull, froude in cases:
        ranking = ranking_from_scores(scores[~((scores["hull"] == hull) & (scores["froude"] == froude))])
        overall = ranking.set_index(list(COMBINATION))["overall"]
        diffs.append(float(overall.loc[tuple(combination)] - overall.loc[tuple(reference)]))
    return (min(diffs), max(diffs)) if diffs else (float("nan"), float("nan"))
