"""Validation at forward speed, layer by layer: radiation coefficients -> wave loads -> motions.

Each layer pairs every measured point with the computed value at its abscissa, in the data's
own normalisation, so a figure and a metric say the same thing:

- ``radiation``: the eight A_jk, B_jk of a forced-oscillation file against
  :func:`seakeeping.strip.radiation.forced_oscillation_coefficients`, both normalised as Journée
  did (A33/(rho Vol), B33/(rho Vol) sqrt(L/g), cross terms with rho Vol L, pitch with rho Vol L^2;
  Vol = the file's ``volume_m3``), abscissa x = omega_e sqrt(L/g);
- ``excitation``: X3, X5 of a wave-load file against the computed restrained-hull excitation
  F3, F5 (the coefficient table's F3_re ... F5_im), as |X3|/(C33 zeta_a), |X5|/(k C55 zeta_a)
  with the file's reference C33, C55 (not the hull's), and their phases; x = lambda/L;
- ``motions``: heave |eta3|/zeta_a and pitch |eta5|/(k zeta_a) and their phases against the RAO
  table, and the mean added resistance R_aw/(rho g zeta_a^2 B^2/L) of the motion files' optional
  ``added_resistance`` column against the RAO table's ``added_resistance`` (Gerritsma & Beukelman
  1972, :mod:`seakeeping.strip.added_resistance`; no phase); x = lambda/L.

Computed values are interpolated linearly in x from the computed curve (never extrapolated:
points outside the computed range are counted in ``n_outside``); phases are interpolated on the
unwrapped computed phase and compared as circular differences (``phases.circular_difference_deg``).

Metrics per (layer, hull, Fn, quantity) (:func:`layer_metrics`), error e = computed - measured,
over the points that are not flagged suspect (those are counted in ``n_suspect``, drawn as open
markers, and left out here so that one doubtful reading does not decide a layer's verdict):

- ``rmse`` = sqrt(mean e^2), ``bias`` = mean e;
- ``mean_relative_error`` = mean(e/|m|) and ``median_abs_relative_error`` = median |e/|m||
  over the points with |m| >= :data:`RELATIVE_FLOOR` x the largest |m| of the quantity (a cross
  term crossing zero, or the tail of an RAO, would otherwise divide by nearly nothing);
- peaks (amplitudes only): the measured peak is the largest |mean| of the repeats at one
  abscissa (repeats: abscissae within 2 %), the computed peak the largest |value| of the
  computed curve between the lowest and highest measured abscissa; for a signed quantity
  (:data:`SIGNED`: the added resistance, whose readings may be negative) the largest mean and
  value instead, so that a strongly negative reading is not taken for the peak; ``peak_amplitude_error`` =
  computed - measured (and relative), ``peak_x_error`` = x computed - x measured;
  ``peak_at_edge`` when the measured peak is the first or last abscissa;
- ``worst_x``, ``worst_relative_error``: the point of largest |e/|m|| (above the floor);
  ``departure_x_low``/``_high``: the range of x whose points depart by more than
  :data:`DEPARTURE` (relative), NaN if none.

Phases: rmse and bias of the circular differences [deg], the worst point by |difference|.

References
----------
.. [1] Journée, J.M.J. (1992) *Experiments and calculations on four Wigley hullforms*, TU Delft
   Ship Hydromechanics Laboratory, report 0909.
"""

from __future__ import annotations

import contextlib
import contextvars
import logging
import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from seakeeping.conventions import fn_tag
from seakeeping.tools.scoped import scoped_cache
from seakeeping.validation.captive import COEFFICIENTS, CaptiveData
from seakeeping.validation.experiments import Experiment
from seakeeping.validation.phases import circular_difference_deg, wrap_deg

logger = logging.getLogger(__name__)

LAYERS = ("radiation", "excitation", "motions")
#: Relative errors only where |measured| >= this fraction of the quantity's largest |measured| [-].
RELATIVE_FLOOR = 0.2
#: A point "departs" when its relative error exceeds this [-] (for the report's paragraph).
DEPARTURE = 0.3
#: Abscissae within this relative distance are repeats of one condition [-].
REPEAT_TOLERANCE = 0.02

X_AXES = {"radiation": "omega_e_sqrt_L_over_g", "excitation": "wavelength_over_L",
          "motions": "wavelength_over_L"}

#: Columns of a layer-points table.
POINT_COLUMNS = ("layer", "hull", "froude", "quantity", "x", "measured", "computed", "error",
                 "suspect", "inside", "group", "source_ref")

#: Columns of a layer-metrics table (results/metrics/{hull}/speed.csv).
METRIC_COLUMNS = (
    "layer", "hull", "froude", "quantity", "unit", "x_axis", "n_points", "n_suspect", "n_outside",
    "rmse", "bias", "mean_relative_error", "median_abs_relative_error", "peak_measured",
    "peak_computed", "peak_amplitude_error", "peak_amplitude_error_relative", "peak_x_measured",
    "peak_x_computed", "peak_x_error", "peak_at_edge", "worst_x", "worst_error",
    "worst_relative_error", "departure_x_low", "departure_x_high", "sources",
)

#: Units (normalisation) of each quantity as the layer tables hold it.
UNITS = {
    "A33": "A33/(rho Vol)", "B33": "B33/(rho Vol) sqrt(L/g)", "A35": "A35/(rho Vol L)",
    "B35": "B35/(rho Vol L) sqrt(L/g)", "A53": "A53/(rho Vol L)", "B53": "B53/(rho Vol L) sqrt(L/g)",
    "A55": "A55/(rho Vol L^2)", "B55": "B55/(rho Vol L^2) sqrt(L/g)",
    "X3": "|X3|/(C33 zeta_a)", "X5": "|X5|/(k C55 zeta_a)", "X3_phase": "deg", "X5_phase": "deg",
    "heave": "|eta3|/zeta_a", "pitch": "|eta5|/(k zeta_a)", "heave_phase": "deg", "pitch_phase": "deg",
    "added_resistance": "R_aw/(rho g zeta_a^2 B^2/L)",
}

#: Signed quantities: their peak is the largest value, not the largest magnitude.
SIGNED = ("added_resistance",)

#: Quantities of the motions layer: amplitudes with a phase, then the mean added resistance (none).
MOTION_QUANTITIES = ("heave", "pitch", "added_resistance")


def coefficient_scale(name: str, *, rho: float, volume: float, length: float, g: float) -> float:
    """SI coefficient / this factor = Journée's non-dimensional form (rho Vol L^p [sqrt(g/L)])."""
    p = COEFFICIENTS[name]
    return rho * volume * length**p * (math.sqrt(g / length) if name.startswith("B") else 1.0)


def _interp(x_points, x_curve, y_curve):
    order = np.argsort(x_curve)
    xc, yc = np.asarray(x_curve, float)[order], np.asarray(y_curve, float)[order]
    inside = (x_points >= xc[0]) & (x_points <= xc[-1])
    return np.interp(x_points, xc, yc), inside


def _interp_phase(x_points, x_curve, phase_deg):
    order = np.argsort(x_curve)
    xc = np.asarray(x_curve, float)[order]
    unwrapped = np.degrees(np.unwrap(np.radians(np.asarray(phase_deg, float)[order])))
    inside = (x_points >= xc[0]) & (x_points <= xc[-1])
    return wrap_deg(np.interp(x_points, xc, unwrapped)), inside


def _columns(layer, hull, froude, quantity, x, measured, computed, inside, suspect, group, refs, phase=False):
    """One quantity's points as :data:`POINT_COLUMNS` -> numpy arrays (:func:`_concat` makes the frame)."""
    error = circular_difference_deg(computed, measured) if phase else computed - measured
    x = np.asarray(x)
    n = x.size

    def full(value):
        return np.full(n, value, dtype=object)

    return {"layer": full(layer), "hull": full(hull), "froude": np.full(n, float(froude)),
            "quantity": full(quantity), "x": x, "measured": np.asarray(measured),
            "computed": np.asarray(computed), "error": np.asarray(error),
            "suspect": np.asarray(suspect, bool), "inside": np.asarray(inside), "group": np.asarray(group),
            "source_ref": np.asarray(refs)}


def _frame(layer, hull, froude, quantity, x, measured, computed, inside, suspect, group, refs, phase=False):
    return pd.DataFrame(_columns(layer, hull, froude, quantity, x, measured, computed, inside, suspect, group,
                                 refs, phase=phase), columns=list(POINT_COLUMNS))


def _phase_frame(layer, hull, froude, quantity, rows: dict, x, x_curve, phase_curve_deg):
    """The measured phases [deg] of ``rows`` (:func:`_selected`'s arrays; those rows that have a
    phase) against the computed phase curve."""
    has = ~np.isnan(rows["phase_deg"])
    if not has.any():
        return pd.DataFrame()
    phase, inside = _interp_phase(x[has], x_curve, phase_curve_deg)
    return _columns(layer, hull, froude, f"{quantity}_phase", x[has], rows["phase_deg"][has],
                    phase, inside, rows["phase_suspect"][has],
                    rows["wave_amplitude_m"][has], rows["source_ref"][has], phase=True)


#: The selections of measured rows kept while :func:`cached_selections` is active (None: not kept).
_SELECTIONS: contextvars.ContextVar[dict | None] = contextvars.ContextVar("layer_selections", default=None)


@contextlib.contextmanager
def cached_selections():
    """While active (a ``with`` block, or as a decorator), each selection of measured rows that
    :func:`radiation_points`, :func:`excitation_points` and :func:`motion_points` make is computed
    once per data table and reused: a caller that scores many computed curves against the same
    measurements (``method_comparison``: every combination of methods on every case) selects
    them once, not once per combination. The data tables must not change inside the block (the
    selections are keyed on the table object); the cached arrays are read-only and every call gets
    its own dict of them. Nested use keeps the outer cache."""
    with scoped_cache(_SELECTIONS):
        yield


def _selected(table: pd.DataFrame, column: str, value: str, wanted: dict) -> dict | None:
    """The rows of ``table`` whose ``column`` equals ``value`` as numpy arrays, one per ``wanted``
    column name -> dtype (None: as stored), each converted on the whole column and then masked
    (as ``table[mask][name].to_numpy(dtype)``, without a frame per selection); None if no row.
    Inside :func:`cached_selections`, computed once per (table, column, value, wanted)."""
    cache = _SELECTIONS.get()
    if cache is None:
        return _select(table, column, value, wanted)
    key = (id(table), column, value, tuple(wanted.items()))
    hit = cache.get(key)
    if hit is None or hit[0] is not table:  # the entry keeps its table alive: its id is not reused
        rows = _select(table, column, value, wanted)
        if rows is not None:
            for array in rows.values():
                array.setflags(write=False)
        hit = cache[key] = (table, rows)
    return None if hit[1] is None else dict(hit[1])


def _select(table: pd.DataFrame, column: str, value: str, wanted: dict) -> dict | None:
    """:func:`_selected` without the cache."""
    mask = (table[column] == value).to_numpy()
    if not mask.any():
        return None
    out = {}
    for name, dtype in wanted.items():
        out[name] = (table[name].to_numpy() if dtype is None else table[name].to_numpy(dtype))[mask]
    return out


_RADIATION_COLUMNS = {"omega_e_sqrt_L_over_g": float, "value": float, "suspect": None,
                      "amplitude_as_published": float, "source_ref": None}
_WAVE_COLUMNS = {"wavelength_over_L": float, "omega": float, "value": float, "suspect": None,
                 "wave_amplitude_m": float, "source_ref": None}
_PHASE_COLUMNS = {"phase_deg": float, "phase_suspect": bool}


def radiation_points(computed: pd.DataFrame, data: CaptiveData, *, g: float = 9.81) -> pd.DataFrame:
    """Measured forced-oscillation coefficients and the computed ones at their frequencies.

    Parameters
    ----------
    computed : :func:`~seakeeping.strip.radiation.forced_oscillation_coefficients` (SI)
    data : a ``forced_oscillation`` file (:func:`~seakeeping.validation.captive.read_forced_oscillation`)
    g : acceleration of gravity [m/s^2]

    Returns
    -------
    DataFrame with :data:`POINT_COLUMNS`; values in Journée's normalisation (:data:`UNITS`),
    ``group`` = the forced amplitude as published (cm or deg)
    """
    frames = []
    rho, vol, L = data.constants["rho_kg_m3"], data.constants["volume_m3"], data.length
    xc = computed["omega_e_sqrt_L_over_g"].to_numpy(float)
    for name in COEFFICIENTS:
        rows = _selected(data.data, "coefficient", name, _RADIATION_COLUMNS)
        if rows is None:
            continue
        scale = coefficient_scale(name, rho=rho, volume=vol, length=L, g=g)
        x = rows["omega_e_sqrt_L_over_g"]
        value, inside = _interp(x, xc, computed[name].to_numpy(float) / scale)
        frames.append(_columns("radiation", data.hull, data.froude, name, x,
                               rows["value"] / scale, value, inside,
                               rows["suspect"], rows["amplitude_as_published"], rows["source_ref"]))
    return _concat(frames)


def excitation_curve(coefficients: pd.DataFrame, data: CaptiveData, *, length: float,
                     g: float = 9.81) -> pd.DataFrame:
    """The computed excitation in the data's normalisation: x = lambda/L, X3, X5 and phases [deg].

    |X3|/(C33 zeta_a) and |X5|/(k C55 zeta_a) with the file's reference constants; phases of
    F3, F5 (e^{i omega_e t}, lead on the crest at the CG) as they are.
    """
    w = coefficients["omega"].to_numpy(float)
    k = w**2 / g
    f3 = coefficients["F3_re"].to_numpy(float) + 1j * coefficients["F3_im"].to_numpy(float)
    f5 = coefficients["F5_re"].to_numpy(float) + 1j * coefficients["F5_im"].to_numpy(float)
    # a file in SI (no reference constants) is compared in SI: |X3|/zeta_a [N/m], |X5|/zeta_a [N m/m]
    c33 = data.constants.get("reference_C33_N_per_m")
    c55 = data.constants.get("reference_C55_N_m")
    return pd.DataFrame({"x": 2 * np.pi / k / length, "X3": np.abs(f3) / (c33 or 1.0),
                         "X5": np.abs(f5) / (k * c55 if c55 else 1.0), "X3_phase": np.angle(f3, deg=True),
                         "X5_phase": np.angle(f5, deg=True)})


def excitation_points(coefficients: pd.DataFrame, data: CaptiveData, *, g: float = 9.81) -> pd.DataFrame:
    """Measured wave loads and the computed excitation at their wave lengths (:data:`POINT_COLUMNS`)."""
    curve = excitation_curve(coefficients, data, length=data.length, g=g)
    frames = []
    for q in ("X3", "X5"):
        rows = _selected(data.data, "quantity", q, {**_WAVE_COLUMNS, **_PHASE_COLUMNS})
        if rows is None:
            continue
        x = rows["wavelength_over_L"]
        # SI back to the publication's normalisation with its constants (or SI without them)
        k = rows["omega"] ** 2 / g
        c33 = data.constants.get("reference_C33_N_per_m")
        c55 = data.constants.get("reference_C55_N_m")
        scale = (c33 or 1.0) if q == "X3" else (k * c55 if c55 else 1.0)
        measured = rows["value"] / scale
        value, inside = _interp(x, curve["x"], curve[q])
        frames.append(_columns("excitation", data.hull, data.froude, q, x, measured, value, inside,
                               rows["suspect"], rows["wave_amplitude_m"], rows["source_ref"]))
        frames.append(_phase_frame("excitation", data.hull, data.froude, q, rows, x, curve["x"],
                                   curve[f"{q}_phase"]))
    return _concat(frames)


def motion_points(raos: pd.DataFrame, experiment: Experiment) -> pd.DataFrame:
    """Measured heave, pitch (and phases), added resistance and the computed RAOs at their wave lengths.

    Parameters
    ----------
    raos : an RAO table (``results/rao/...``): ``wavelength_over_L``, ``heave``, ``pitch``, their
        ``*_phase_deg`` and ``added_resistance`` = R_aw/(rho g zeta_a^2 B^2/L) [-]
    experiment : a motions file (:func:`~seakeeping.validation.experiments.read_experiment`)

    Returns
    -------
    DataFrame with :data:`POINT_COLUMNS`, quantities of :data:`MOTION_QUANTITIES` (+ phases);
    measured added resistance without an ``added_resistance`` column in ``raos`` (an RAO table
    written before it was computed) is left out with a warning.
    """
    frames = []
    xc = raos["wavelength_over_L"].to_numpy(float)
    for q in MOTION_QUANTITIES:
        rows = _selected(experiment.data, "quantity", q,
                         {**_WAVE_COLUMNS, **(_PHASE_COLUMNS if f"{q}_phase_deg" in raos else {})})
        if rows is None:
            continue
        if q not in raos:
            logger.warning("%s: measured %s not compared: the RAO table has no %r column",
                           experiment.path, q, q)
            continue
        x = rows["wavelength_over_L"]
        value, inside = _interp(x, xc, raos[q].to_numpy(float))
        frames.append(_columns("motions", experiment.hull, experiment.froude, q, x,
                               rows["value"], value, inside, rows["suspect"],
                               rows["wave_amplitude_m"], rows["source_ref"]))
        if f"{q}_phase_deg" in raos:
            frames.append(_phase_frame("motions", experiment.hull, experiment.froude, q, rows, x, xc,
                                       raos[f"{q}_phase_deg"].to_numpy(float)))
    return _concat(frames)


def _concat(frames) -> pd.DataFrame:
    """Point tables (frames, or :func:`_columns` dicts: then one frame is built, not one per quantity)."""
    frames = [f for f in frames if (f["x"].size if isinstance(f, dict) else len(f))]
    if not frames:
        return pd.DataFrame(columns=list(POINT_COLUMNS))
    if all(isinstance(f, dict) for f in frames):
        return pd.DataFrame({c: np.concatenate([f[c] for f in frames]) for c in POINT_COLUMNS},
                            columns=list(POINT_COLUMNS))
    frames = [pd.DataFrame(f, columns=list(POINT_COLUMNS)) if isinstance(f, dict) else f for f in frames]
    return pd.concat(frames, ignore_index=True)


def _clusters(x: np.ndarray) -> np.ndarray:
    """Cluster index of each abscissa: sorted values closer than REPEAT_TOLERANCE (relative) join."""
    order = np.argsort(x)
    labels = np.empty(x.size, dtype=int)
    label, last = 0, None
    values = x.tolist()  # Python floats: the same IEEE arithmetic as numpy's scalars, ~5 times faster
    for i in order.tolist():
        if last is not None and values[i] > last * (1 + REPEAT_TOLERANCE):
            label += 1
        labels[i] = label
        last = values[i] if last is None or values[i] > last * (1 + REPEAT_TOLERANCE) else last
    return labels


def _cluster_means(labels: np.ndarray, *values: np.ndarray) -> list[np.ndarray]:
    """Per cluster j = 0 ... labels.max() the mean of each of ``values``: the numbers of
    ``np.array([v[labels == j].mean() for j in ...])`` (the same elements, in the same order,
    summed by the same ``np.add.reduce`` and divided by their count), without a mask and a
    ``mean`` call per cluster."""
    order = np.argsort(labels, kind="stable")  # each cluster's elements in table order, as the masks give them
    counts = np.bincount(labels)
    bounds = np.cumsum(counts)[:-1]
    return [np.array([np.add.reduce(part) for part in np.split(np.asarray(v)[order], bounds)]) / counts
            for v in values]


def point_metrics(x, measured, computed, *, phase: bool = False, curve_x=None, curve_y=None,
                  signed: bool = False) -> dict:
    """Metrics of one quantity's points (module docstring); curve_* give the computed peak;
    ``signed``: the peak is the largest value rather than the largest magnitude."""
    size = (lambda v: v) if signed else np.abs
    x, m, c = (np.asarray(a, dtype=float) for a in (x, measured, computed))
    nan = float("nan")
    out = dict(n_points=int(x.size), rmse=nan, bias=nan, mean_relative_error=nan,
               median_abs_relative_error=nan, peak_measured=nan, peak_computed=nan,
               peak_amplitude_error=nan, peak_amplitude_error_relative=nan, peak_x_measured=nan,
               peak_x_computed=nan, peak_x_error=nan, peak_at_edge=False, worst_x=nan,
               worst_error=nan, worst_relative_error=nan, departure_x_low=nan, departure_x_high=nan)
    if x.size == 0:
        return out
    e = circular_difference_deg(c, m) if phase else c - m
    out.update(rmse=float(np.sqrt(np.mean(e**2))), bias=float(np.mean(e)))
    if phase:
        i = int(np.argmax(np.abs(e)))
        out.update(worst_x=float(x[i]), worst_error=float(e[i]))
        return out
    big = np.abs(m) >= RELATIVE_FLOOR * np.max(np.abs(m))
    if big.any():
        rel = e[big] / np.abs(m[big])
        out.update(mean_relative_error=float(np.mean(rel)),
                   median_abs_relative_error=float(np.median(np.abs(rel))))
        i = int(np.argmax(np.abs(rel)))
        out.update(worst_x=float(x[big][i]), worst_error=float(e[big][i]), worst_relative_error=float(rel[i]))
        far = np.abs(rel) > DEPARTURE
        if far.any():
            out.update(departure_x_low=float(x[big][far].min()), departure_x_high=float(x[big][far].max()))
    labels = _clusters(x)
    means, xs = _cluster_means(labels, m, x)
    j = int(np.argmax(size(means)))
    peak_m, x_m = float(means[j]), float(xs[j])
    if curve_x is not None and len(curve_x):
        cx, cy = np.asarray(curve_x, float), np.asarray(curve_y, float)
        window = (cx >= x.min()) & (cx <= x.max())
        if window.any():
            k = int(np.argmax(np.where(window, size(cy), -np.inf)))
            peak_c, x_c = float(cy[k]), float(cx[k])
        else:
            peak_c, x_c = float(np.interp(x_m, np.sort(cx), cy[np.argsort(cx)])), x_m
        out.update(peak_measured=peak_m, peak_computed=peak_c, peak_amplitude_error=peak_c - peak_m,
                   peak_amplitude_error_relative=(peak_c - peak_m) / abs(peak_m) if peak_m else nan,
                   peak_x_measured=x_m, peak_x_computed=x_c, peak_x_error=x_c - x_m,
                   peak_at_edge=bool(j in (0, xs.size - 1)))
    return out


def _group_codes(frame: pd.DataFrame, keys: Sequence[str]) -> np.ndarray:
    """``frame.groupby(keys, sort=False).ngroup()`` as a numpy int array, from one ``pd.factorize``
    per key (what groupby itself does) and the first-seen numbering of the combined codes, without
    groupby's machinery (~1 ms a call; ~0.1 ms here). -1 on rows with a missing key."""
    combined = np.zeros(len(frame), dtype=np.int64)
    missing = np.zeros(len(frame), dtype=bool)
    for key in keys:
        codes, uniques = pd.factorize(frame[key].to_numpy(), sort=False, use_na_sentinel=True)
        missing |= codes < 0
        combined = combined * max(len(uniques), 1) + codes  # mixed radix: distinct per combination
    out = np.full(len(frame), -1, dtype=np.int64)
    valid = np.flatnonzero(~missing)
    if valid.size:
        _, first, inverse = np.unique(combined[valid], return_index=True, return_inverse=True)
        rank = np.empty(first.size, dtype=np.int64)
        rank[np.argsort(first, kind="stable")] = np.arange(first.size)  # groups numbered as first seen
        out[valid] = rank[inverse.ravel()]
    return out


def group_rows(frame: pd.DataFrame, keys: Sequence[str]) -> list[np.ndarray]:
    """The row positions of each group of ``frame.groupby(keys, sort=False)``: groups in first-seen
    order, rows in table order, rows with a missing key left out (as groupby does), as numpy slices
    of one stable sort (a pandas frame per group cost ~1 ms; the method comparison has ~10^4 groups)."""
    if not len(frame):
        return []
    codes = _group_codes(frame, keys)
    kept = np.flatnonzero(codes >= 0)
    order = kept[np.argsort(codes[kept], kind="stable")]
    return np.split(order, np.flatnonzero(np.diff(codes[order])) + 1) if order.size else []


def layer_metrics(points: pd.DataFrame, curves: dict[tuple[str, str], tuple[np.ndarray, np.ndarray]],
                  *, sources: str = "") -> pd.DataFrame:
    """Metrics table (:data:`METRIC_COLUMNS`) of a points table, one row per (layer, Fn, quantity).

    Parameters
    ----------
    points : rows of :func:`radiation_points`, :func:`excitation_points`, :func:`motion_points`
    curves : (layer, quantity) or (layer, quantity, fn tag) -> (x, y) of the computed curve
        in the points' normalisation, for the computed peak
    sources : text for the ``sources`` column
    """
    rows = []
    if points.empty:
        return pd.DataFrame(columns=list(METRIC_COLUMNS))
    keys = ["layer", "hull", "froude", "quantity"]
    groups = group_rows(points, keys)
    values = {k: points[k].to_numpy() for k in keys}
    x, measured, computed = (points[k].to_numpy() for k in ("x", "measured", "computed"))
    inside, suspect = points["inside"].astype(bool).to_numpy(), points["suspect"].astype(bool).to_numpy()
    for g in groups:
        layer, hull, froude, quantity = (values[k][g[0]] for k in keys)
        used = g[inside[g] & ~suspect[g]]
        phase = quantity.endswith("_phase")
        curve = curves.get((layer, quantity, fn_tag(froude)), curves.get((layer, quantity), (None, None)))
        metrics = point_metrics(x[used], measured[used], computed[used], phase=phase,
                                curve_x=None if phase else curve[0], curve_y=None if phase else curve[1],
                                signed=quantity in SIGNED)
        rows.append(dict(layer=layer, hull=hull, froude=float(froude), quantity=quantity,
                         unit=UNITS.get(quantity, ""), x_axis=X_AXES[layer],
                         n_suspect=int(suspect[g].sum()), n_outside=int((~inside[g]).sum()), sources=sources,
                         **metrics))
    return pd.DataFrame(rows, columns=list(METRIC_COLUMNS))


def largest_departures(metrics: pd.DataFrame, count: int = 3) -> pd.DataFrame:
    """The amplitude rows (not phases) that depart most, largest first.

    Ranked by the typical error, ``median_abs_relative_error``, not by the single worst point:
    one scattered reading (two forced amplitudes 45 % apart at one frequency occur in the data)
    should not decide which quantity departs most. Ties keep the table's order.
    """
    if metrics.empty:
        return metrics
    amp = metrics[~metrics["quantity"].astype(str).str.endswith("_phase")
                  & metrics["median_abs_relative_error"].notna()].reset_index(drop=True)
    order = amp["median_abs_relative_error"].sort_values(ascending=False, kind="stable").index
    return amp.loc[order[:count]]


def concat_metrics(tables: Sequence[pd.DataFrame]) -> pd.DataFrame:
    """Layer-metrics tables in one (header only when all are empty)."""
    frames = [t for t in tables if len(t)]
    if not frames:
        return pd.DataFrame(columns=list(METRIC_COLUMNS))
    return pd.concat(frames, ignore_index=True)[list(METRIC_COLUMNS)]


def cross_term_signs(points: pd.DataFrame) -> pd.DataFrame:
    """Sign agreement of measured and computed cross terms (A35, A53, B35, B53) per hull and Fn.

    Over the non-suspect points with |measured| >= :data:`RELATIVE_FLOOR` x the largest: the
    count, the fraction whose measured and computed signs agree, and both means. A convention
    error in the data (pitch bow up, or force/motion indices swapped) shows as agreement near 0.
    """
    rows = []
    cross = points[(points["layer"] == "radiation") & points["quantity"].isin(["A35", "A53", "B35", "B53"])]
    for (hull, froude, quantity), group in cross.groupby(["hull", "froude", "quantity"], sort=True):
        group = group[~group["suspect"].astype(bool) & group["inside"].astype(bool)]
        big = group[group["measured"].abs() >= RELATIVE_FLOOR * group["measured"].abs().max()]
        if big.empty:
            continue
        rows.append(dict(hull=hull, froude=float(froude), quantity=quantity, n_points=len(big),
                         sign_agreement=float((np.sign(big["measured"]) == np.sign(big["computed"])).mean()),
                         measured_mean=float(big["measured"].mean()),
                         computed_mean=float(big["computed"].mean())))
    return pd.DataFrame(rows, columns=["hull", "froude", "quantity", "n_points", "sign_agreement",
                                       "measured_mean", "computed_mean"])
