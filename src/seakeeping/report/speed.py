"""Report section "Validation at forward speed": figures, tables and the generated paragraph.

Per hull and Froude number with tank data, three figures, each computed line vs measured points
in the data's own normalisation (:mod:`seakeeping.validation.layers`):

- radiation: the eight A_jk, B_jk vs omega_e sqrt(L/g) (Journée's Tables 2, 3), both forced
  amplitudes as separate markers;
- excitation: |X3|/(C33 zeta_a), |X5|/(k C55 zeta_a) and their phases vs lambda/L (Table 6);
- motions: heave, pitch and their phases vs lambda/L (Tables 8, 10), and below them, where the
  motion files carry it, the mean added resistance R_aw/(rho g zeta_a^2 B^2/L) vs lambda/L
  (Gerritsma & Beukelman 1972 from the RAO table against Table 8).

Suspect points are open markers (and left out of the metrics). :func:`run_speed_validation` is
the pipeline job of one hull (every configured speed > 0); :func:`speed_context` gathers what the
template partial ``speed.html.j2`` shows, including a paragraph generated from the metrics.

References
----------
.. [1] Journée, J.M.J. (1992) *Experiments and calculations on four Wigley hullforms*, TU Delft
   Ship Hydromechanics Laboratory, report 0909.
"""

from __future__ import annotations

import json
import logging
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from seakeeping.conventions import fn_tag
from seakeeping.report.figures import STYLE, _phase_curve, _pyplot, save_svg
from seakeeping.validation import layers

logger = logging.getLogger(__name__)

#: Label prefix of the section's figures (outside the paper's Figures 2-45 numbering).
LABEL = "V"
#: Layer figure names, in the order the section shows them.
FIGURES = ("radiation", "excitation", "motions")
#: Panel order of the radiation figure: rows of (added mass, damping).
RADIATION_PANELS = (("A33", "B33"), ("A55", "B55"), ("A35", "B35"), ("A53", "B53"))
#: Readable names of the quantities for tables and captions.
NAMES = {"X3": "|X3|", "X5": "|X5|", "X3_phase": "X3 phase", "X5_phase": "X5 phase",
         "heave": "heave", "pitch": "pitch", "heave_phase": "heave phase", "pitch_phase": "pitch phase",
         "added_resistance": "added resistance"}
#: Axis labels of the layers' abscissae.
X_LABELS = {"omega_e_sqrt_L_over_g": "ωe√(L/g) [-]", "wavelength_over_L": "λ/L [-]"}
Y_LABELS = {
    "A33": "A33/(ρ∇)", "B33": "B33/(ρ∇)·√(L/g)", "A55": "A55/(ρ∇L²)", "B55": "B55/(ρ∇L²)·√(L/g)",
    "A35": "A35/(ρ∇L)", "B35": "B35/(ρ∇L)·√(L/g)", "A53": "A53/(ρ∇L)", "B53": "B53/(ρ∇L)·√(L/g)",
    "X3": "|X3|/(C33 ζa) [-]", "X5": "|X5|/(k C55 ζa) [-]", "X3_phase": "X3 phase [deg]",
    "X5_phase": "X5 phase [deg]", "heave": "|η3|/ζa [-]", "pitch": "|η5|/(k ζa) [-]",
    "heave_phase": "heave phase [deg]", "pitch_phase": "pitch phase [deg]",
    "added_resistance": "R_aw/(ρgζa²B²/L) [-]",
}
_MARKERS = ("o", "s", "^", "D", "v", "<", ">")
#: Legend and caption names of the speed formulations and excitations (the run's config).
THEORY_NAMES = {"stf": "STF", "ordinary": "ordinary, Gerritsma–Beukelman", "modified": "modified, Tasai",
                "zero_speed_coefficients": "zero-speed coefficients"}
EXCITATION_NAMES = {"head_sea_approximation": "head-seas approximation",
                    "pressure_integration": "pressure-integrated excitation"}


def method_label(settings: Mapping[str, Any]) -> str:
    """'strip theory (STF)' etc. for the run's ``theory`` (the paper's STF when absent)."""
    theory = settings.get("theory") or "stf"
    return f"strip theory ({THEORY_NAMES.get(theory, theory)})"

# --------------------------------------------------------------------------- figures


def _scatter(ax, points: pd.DataFrame, *, by_group: bool, group_label: str = ""):
    groups = sorted(points["group"].dropna().unique()) if by_group else [None]
    for i, g in enumerate(groups):
        rows = points if g is None else points[points["group"] == g]
        marker = _MARKERS[i % len(_MARKERS)]
        good, bad = rows[~rows["suspect"].astype(bool)], rows[rows["suspect"].astype(bool)]
        rank = ("smaller", "larger")[i] if len(groups) == 2 else f"no. {i + 1}"
        label = "measured" if g is None else f"measured, {rank} {group_label}"
        ax.plot(good["x"], good["measured"], marker, ms=3.5, color="k", mfc="k", ls="none", label=label)
        if len(bad):
            ax.plot(bad["x"], bad["measured"], marker, ms=5, color="tab:red", mfc="none", ls="none",
                    label="suspect (not in metrics)")


def forced_amplitudes(data) -> str:
    """'heave 2.5 / 5 cm, pitch 1.5 / 3 deg' from a forced-oscillation file (as published)."""
    parts = []
    for driven, rows in data.data.groupby("driven", sort=True):
        unit = data.metadata.get(f"amplitude_unit_{driven}", "")
        values = " / ".join(f"{a:g}" for a in sorted(rows["amplitude_as_published"].unique()))
        parts.append(f"{driven} {values} {unit}".strip())
    return ", ".join(parts)


def _legend_entries(axes) -> tuple[list, list[str]]:
    """Every distinct legend entry of the panels ``axes``, first occurrence first (one figure legend)."""
    handles, labels = [], []
    for ax in axes.flat:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    return handles, labels


def radiation_figure(points: pd.DataFrame, curve: pd.DataFrame, *, title: str, label: str = "strip theory (STF)"):
    """The eight coefficients vs omega_e sqrt(L/g): line = computed, markers = measured."""
    plt = _pyplot()
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(4, 2, figsize=(7.0, 8.6), sharex=True)
        for r, pair in enumerate(RADIATION_PANELS):
            for c, name in enumerate(pair):
                ax = axes[r, c]
                ax.plot(curve["x"], curve[name], "-", color="tab:blue", label=label)
                mine = points[points["quantity"] == name]
                if len(mine):
                    _scatter(ax, mine, by_group=True, group_label="forced amplitude")
                ax.set_ylabel(Y_LABELS[name])
                ax.axhline(0.0, color="0.5", lw=0.6)
                if r == 3:
                    ax.set_xlabel(X_LABELS["omega_e_sqrt_L_over_g"])
        handles, labels = _legend_entries(axes)
        fig.suptitle(title, y=0.995, fontsize=9)
        fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.975), ncol=2, fontsize=7.5)
        # fixed margins: tight_layout measured every tick label and cost ~2 s per figure
        fig.subplots_adjust(left=0.1, right=0.98, bottom=0.06, top=0.91, hspace=0.12, wspace=0.32)
    return fig


def _amplitude_phase_figure(points, curves, names, *, title: str, extra: str | None = None,
                            label: str = "strip theory (STF)"):
    """Amplitude (left) and phase (right) of each of ``names`` vs lambda/L; ``extra`` = a quantity
    without a phase (the added resistance) drawn full width below them; ``label`` names the line."""
    plt = _pyplot()
    with plt.rc_context(STYLE):
        if extra is None:
            fig, axes = plt.subplots(2, 2, figsize=(7.0, 5.2), sharex=True)
        else:
            fig = plt.figure(figsize=(7.0, 7.6))
            grid = fig.add_gridspec(3, 2)
            first = fig.add_subplot(grid[0, 0])
            axes = np.array([[first, fig.add_subplot(grid[0, 1], sharex=first)],
                             [fig.add_subplot(grid[1, 0], sharex=first), fig.add_subplot(grid[1, 1], sharex=first)]])
            bottom = fig.add_subplot(grid[2, :], sharex=first)
            x, y = curves[extra]
            bottom.plot(x, y, "-", color="tab:blue", label=label)
            mine = points[points["quantity"] == extra]
            if len(mine):
                _scatter(bottom, mine, by_group=False)
            bottom.axhline(0.0, color="0.5", lw=0.6)
            bottom.set_ylabel(Y_LABELS[extra])
            bottom.set_xlabel(X_LABELS["wavelength_over_L"])
            for ax in axes[0]:
                ax.tick_params(labelbottom=False)
        for r, name in enumerate(names):
            for c, q in enumerate((name, f"{name}_phase")):
                ax = axes[r, c]
                x, y = curves[q]
                if c == 1:
                    x, y = _phase_curve(x, y)
                ax.plot(x, y, "-", color="tab:blue", label=label)
                mine = points[points["quantity"] == q]
                if len(mine):
                    _scatter(ax, mine, by_group=False)
                ax.set_ylabel(Y_LABELS[q])
                if c == 1:
                    ax.set_ylim(-180, 180)
                    ax.set_yticks([-180, -90, 0, 90, 180])
                if r == 1:
                    ax.set_xlabel(X_LABELS["wavelength_over_L"])
        handles, labels = _legend_entries(axes if extra is None else np.append(axes.flat, bottom))
        fig.suptitle(title, y=0.995, fontsize=9)
        if extra is None:
            fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.965), ncol=3, fontsize=7.5)
            fig.subplots_adjust(left=0.1, right=0.98, bottom=0.09, top=0.87, hspace=0.12, wspace=0.3)
        else:
            fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.975), ncol=3, fontsize=7.5)
            fig.subplots_adjust(left=0.1, right=0.98, bottom=0.07, top=0.9, hspace=0.3, wspace=0.3)
    return fig


# --------------------------------------------------------------------------- the pipeline job


def _encounter_grid(forced: Sequence, length: float, g: float, n: int = 120) -> np.ndarray:
    """Encounter frequencies [rad/s] spanning the forced-oscillation data (x 0.9 ... 1.05)."""
    lo, hi = 0.5, 7.0  # [-] omega_e sqrt(L/g): Journée's range when there are no data
    if forced:
        x = np.concatenate([f.data["omega_e_sqrt_L_over_g"].to_numpy(float) for f in forced])
        lo, hi = 0.9 * x.min(), 1.05 * x.max()
    return np.linspace(lo, hi, n) * math.sqrt(g / length)


def run_speed_validation(hull: str, entry: Mapping[str, Any], settings: Mapping[str, Any], *,
                         tags: Sequence[str], geometry, coefficients: Sequence, raos: Sequence,
                         experiments: Sequence, out_dir, metrics_path) -> dict[str, Any]:
    """One hull at every configured speed > 0: layer points, metrics, figures and an index.

    Parameters
    ----------
    hull : hull id
    entry : the hull's config entry (length [m], lcg, rho, title, ...)
    settings : the global settings (g, sections, terms, theory, transom; section_method,
        mapping_terms, frank_segments, default lewis)
    tags : the Froude tags (three decimals) of ``coefficients`` and ``raos``, in order
    geometry : the hull's :class:`~seakeeping.geometry.results.HullGeometry` (the geometry job's
        files read back), or its offsets (table or file), cut into ``settings['sections']`` sections
    coefficients, raos : ``results/coefficients/{hull}/fn-{tag}.csv``, ``results/rao/...``
    experiments : the hull's tank-data files (every kind)
    out_dir : directory for ``points.csv``, ``index.json`` and ``fn-{tag}_{layer}.svg``
    metrics_path : the layer-metrics table to write (:data:`~seakeeping.validation.layers.METRIC_COLUMNS`)

    Returns
    -------
    the index written to ``out_dir/index.json``
    """
    from seakeeping.tools.files import write_bytes
    from seakeeping.strip.radiation import forced_oscillation_coefficients
    from seakeeping.validation.captive import read_captive
    from seakeeping.validation.experiments import file_kind, read_experiment

    g, L = float(settings["g"]), float(entry["length"])
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    read = {"motions": [], "forced_oscillation": [], "wave_loads": []}
    for path in experiments:
        kind = file_kind(path)
        reader = read_experiment if kind == "motions" else read_captive
        read[kind].append(reader(path, hull=hull, length=L, g=g))
    title = entry.get("title") or hull
    all_points, all_metrics, cases = [], [], []
    for tag, coeff_path, rao_path in zip(tags, coefficients, raos):
        fn = float(tag)
        mine = {k: [d for d in v if fn_tag(d.froude) == tag] for k, v in read.items()}
        if not any(mine.values()):
            continue
        case = {"fn": tag, "figures": {}, "sources": {}, "counts": {}, "theory": settings.get("theory") or "stf",
                "excitation": settings.get("excitation") or "head_sea_approximation"}
        points, curves = [], {}
        # radiation
        computed = forced_oscillation_coefficients(
            geometry, froude=fn, omega_e=_encounter_grid(mine["forced_oscillation"], L, g),
            lcg=entry.get("lcg"), rho=entry.get("rho", 1000.0), g=g, n_sections=settings["sections"],
            theory=settings["theory"], transom=settings["transom"], terms=settings["terms"], length=L,
            section_method=settings.get("section_method", "lewis"),
            mapping_terms=settings.get("mapping_terms", 10), frank_segments=settings.get("frank_segments", 20))
        if mine["forced_oscillation"]:
            data = mine["forced_oscillation"][0]
            rho, vol = data.constants["rho_kg_m3"], data.constants["volume_m3"]
        else:
            rho, vol = entry.get("rho", 1000.0), computed.attrs["volume_m3"]
        curve = pd.DataFrame({"x": computed["omega_e_sqrt_L_over_g"], **{
            n: computed[n] / layers.coefficient_scale(n, rho=rho, volume=vol, length=L, g=g)
            for n in layers.COEFFICIENTS}})
        for n in layers.COEFFICIENTS:
            curves[("radiation", n)] = (curve["x"].to_numpy(), curve[n].to_numpy())
        for data in mine["forced_oscillation"]:
            points.append(layers.radiation_points(computed, data, g=g))
        # excitation and motions from the pipeline's coefficient and RAO tables
        coeffs, rao = pd.read_csv(coeff_path), pd.read_csv(rao_path)
        loads = mine["wave_loads"][0] if mine["wave_loads"] else None
        if loads is not None:
            ex = layers.excitation_curve(coeffs, loads, length=L, g=g)
            for q in ("X3", "X5", "X3_phase", "X5_phase"):
                curves[("excitation", q)] = (ex["x"].to_numpy(), ex[q].to_numpy())
            for data in mine["wave_loads"]:
                points.append(layers.excitation_points(coeffs, data, g=g))
        for q in ("heave", "pitch"):
            curves[("motions", q)] = (rao["wavelength_over_L"].to_numpy(), rao[q].to_numpy())
            curves[("motions", f"{q}_phase")] = (rao["wavelength_over_L"].to_numpy(),
                                                 rao[f"{q}_phase_deg"].to_numpy())
        if "added_resistance" in rao:  # Gerritsma & Beukelman (1972), R_aw/(rho g zeta_a^2 B^2/L)
            curves[("motions", "added_resistance")] = (rao["wavelength_over_L"].to_numpy(),
                                                       rao["added_resistance"].to_numpy())
        for data in mine["motions"]:
            points.append(layers.motion_points(rao, data))
        frame = layers._concat(points)
        labels = sorted({d.label for v in mine.values() for d in v})
        metrics = layers.layer_metrics(frame, curves, sources="; ".join(labels))
        all_points.append(frame)
        all_metrics.append(metrics)
        heading = f"{title}, Fn = {fn:g}"
        for layer in FIGURES:
            kind = {"radiation": "forced_oscillation", "excitation": "wave_loads", "motions": "motions"}[layer]
            if not mine[kind]:
                continue  # no measurement of this layer at this speed
            lp = frame[frame["layer"] == layer]
            if layer == "radiation":
                amplitudes = forced_amplitudes(mine["forced_oscillation"][0])
                case["amplitudes"] = amplitudes
                fig = radiation_figure(lp, curve, title=f"{heading} (forced amplitudes: {amplitudes})",
                                       label=method_label(settings))
            elif layer == "excitation":
                fig = _amplitude_phase_figure(lp, {q: curves[("excitation", q)] for q in
                                                   ("X3", "X5", "X3_phase", "X5_phase")},
                                              ("X3", "X5"), title=heading, label=method_label(settings))
            else:
                resistance = (lp["quantity"] == "added_resistance").any()
                case["added_resistance"] = bool(resistance)
                fig = _amplitude_phase_figure(lp, {q: curves[("motions", q)] for q in
                                                   ("heave", "pitch", "heave_phase", "pitch_phase",
                                                    *(["added_resistance"] if resistance else []))},
                                              ("heave", "pitch"), title=heading,
                                              extra="added_resistance" if resistance else None,
                                              label=method_label(settings))
            name = f"fn-{tag}_{layer}.svg"
            save_svg(fig, out / name)
            case["figures"][layer] = name
            case["sources"][layer] = [str(d.path) for d in mine[kind]]
            case["counts"][layer] = {"points": int(len(lp)), "suspect": int(lp["suspect"].astype(bool).sum())}
        if mine["wave_loads"]:
            case["constants"] = mine["wave_loads"][0].constants
        cases.append(case)
    points = layers._concat(all_points)
    metrics = layers.concat_metrics(all_metrics)
    signs = layers.cross_term_signs(points)
    unused = sorted(str(d.path) for kind in ("forced_oscillation", "wave_loads") for d in read[kind]
                    if fn_tag(d.froude) not in tags)
    for path in unused:
        logger.warning("%s: captive-model data at a speed not computed for %s (froude: %s)", path, hull, list(tags))
    index = {"hull": hull, "title": title, "cases": cases, "unused": unused,
             "cross_term_signs": signs.to_dict(orient="records")}
    points.to_csv(out / "points.csv", index=False)
    write_bytes(out / "index.json", json.dumps(index, indent=1, sort_keys=True).encode("utf-8"))
    metrics.to_csv(metrics_path, index=False)
    logger.info("%s: %d speeds with data, %d points, %d metric rows", hull, len(cases), len(points), len(metrics))
    return index


# --------------------------------------------------------------------------- the report section


def _fmt(value, digits=3) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return ""
    if isinstance(value, (float, np.floating)):
        return f"{value:.{digits}g}"
    return str(value)


def _pct(value) -> str:
    return "" if not np.isfinite(value) else f"{100 * value:+.0f} %"


def summary_table(metrics: pd.DataFrame) -> dict[str, list]:
    """Per layer and Fn: typical (median |relative error|, rmse, bias) and worst errors."""
    columns = ["layer", "Fn", "quantity", "n (suspect)", "rmse", "bias", "mean rel. error",
               "typical |rel. error|", "worst rel. error at x", "peak error", "peak x error"]
    rows = []
    for r in metrics.sort_values(["layer", "froude"], key=lambda s: s.map(
            {l: i for i, l in enumerate(layers.LAYERS)}) if s.name == "layer" else s, kind="stable").itertuples():
        phase = str(r.quantity).endswith("_phase")
        unit = " deg" if phase else ""
        worst = (f"{r.worst_error:+.0f} deg at {r.worst_x:.3g}" if phase and np.isfinite(r.worst_x)
                 else (f"{_pct(r.worst_relative_error)} at {r.worst_x:.3g}" if np.isfinite(r.worst_relative_error) else ""))
        rows.append([r.layer, _fmt(r.froude), NAMES.get(r.quantity, r.quantity),
                     f"{int(r.n_points)} ({int(r.n_suspect)})", _fmt(r.rmse) + unit, _fmt(r.bias) + unit,
                     _pct(r.mean_relative_error), "" if phase else _pct(r.median_abs_relative_error).lstrip("+"),
                     worst, "" if phase else _pct(r.peak_amplitude_error_relative),
                     "" if phase else _fmt(r.peak_x_error)])
    return {"columns": columns, "rows": rows}


def departure_paragraph(metrics: pd.DataFrame, title: str) -> str:
    """A numeric paragraph, generated from the metrics, naming where the prediction departs most."""
    if metrics.empty:
        return f"{title}: no tank data at forward speed."
    worst = layers.largest_departures(metrics, 3)
    if worst.empty:
        return f"{title}: no measured amplitude large enough for a relative error."
    axis_name = {"omega_e_sqrt_L_over_g": "ωe√(L/g)", "wavelength_over_L": "λ/L"}
    parts = []
    for r in worst.itertuples():
        verb = "over-predicted" if r.worst_relative_error > 0 else "under-predicted"
        span = ""
        if np.isfinite(r.departure_x_low) and r.departure_x_high > r.departure_x_low:
            span = (f"; it departs by more than {100 * layers.DEPARTURE:.0f} % over "
                    f"{axis_name[r.x_axis]} {r.departure_x_low:.3g}–{r.departure_x_high:.3g}")
        parts.append(f"{NAMES.get(r.quantity, r.quantity)} ({r.layer}) at Fn {r.froude:g}: typical "
                     f"|error| {100 * r.median_abs_relative_error:.0f} %, {verb} by "
                     f"{abs(100 * r.worst_relative_error):.0f} % at {axis_name[r.x_axis]} ≈ {r.worst_x:.3g}{span}")
    first = worst.iloc[0]
    by_layer = (metrics[~metrics["quantity"].astype(str).str.endswith("_phase")]
                .groupby("layer")["median_abs_relative_error"].median())
    layer_text = ", ".join(f"{layer} {100 * by_layer[layer]:.0f} %" for layer in layers.LAYERS if layer in by_layer)
    return (f"{title}: the prediction departs most in the {first.layer} layer. "
            + "; ".join(parts) + f". Median typical |relative error| per layer: {layer_text}.")


def speed_context(config: Mapping[str, Any], indexes: Sequence[Mapping[str, Any]],
                  metrics: Sequence[pd.DataFrame], speed_dirs: Sequence, *, first: int = 1) -> dict[str, Any]:
    """What ``speed.html.j2`` shows: per hull the paragraph, summary table and figures V1, V2, ...

    Parameters
    ----------
    config : the pipeline config
    indexes : each hull's ``results/speed/{hull}/index.json``
    metrics : each hull's ``results/metrics/{hull}/speed.csv``, in the same order
    speed_dirs : each hull's ``results/speed/{hull}`` directory, in the same order
    first : number of the first figure (label V<first>)
    """
    from seakeeping.report.html import Figure, svg_data_uri

    number, hulls, figures = first, [], []
    for index, table, folder in zip(indexes, metrics, speed_dirs):
        title = index.get("title") or index["hull"]
        cases = []
        for case in index["cases"]:
            mine = table[table["froude"].map(fn_tag) == case["fn"]]
            shown = []
            for layer in FIGURES:
                name = case["figures"].get(layer)
                if name is None:
                    continue
                fig = Figure(f"{LABEL}{number}", caption(layer, title, case, mine),
                             svg_data_uri(Path(folder) / name), f"figure-{LABEL}{number}",
                             index["hull"], kind=f"speed {layer}")
                shown.append(fig)
                figures.append(fig)
                number += 1
            missing = [layer for layer in FIGURES if layer not in case["figures"]]
            cases.append({"fn": f"{float(case['fn']):g}", "figures": shown,
                          "missing": missing, "table": summary_table(mine)})
        signs = [s for s in index.get("cross_term_signs", []) if abs(s["froude"] - 0.2) < 1e-9]
        sign_text = ""
        if signs:
            agree = sum(s["sign_agreement"] * s["n_points"] for s in signs) / sum(s["n_points"] for s in signs)
            sign_text = (f"Cross terms at Fn 0.2: the measured signs of "
                         f"{', '.join(s['quantity'] for s in signs)} agree with strip theory at "
                         f"{100 * agree:.0f} % of the {sum(s['n_points'] for s in signs)} points above 20 % "
                         f"of each term's largest value (means measured / computed: "
                         + "; ".join(f"{s['quantity']} {s['measured_mean']:+.3f} / {s['computed_mean']:+.3f}"
                                     for s in signs) + ").")
        hulls.append({"hull": index["hull"], "title": title, "cases": cases, "unused": index.get("unused", []),
                      "paragraph": departure_paragraph(table, title), "signs": sign_text})
    return {"hulls": hulls, "figures": figures}


def caption(layer: str, title: str, case: Mapping[str, Any], metrics: pd.DataFrame) -> str:
    """The caption of one layer figure, with its data source and counts."""
    fn = f"{float(case['fn']):g}"
    counts = case["counts"][layer]
    theory = THEORY_NAMES.get(case.get("theory", "stf"), case.get("theory", "stf"))
    excitation = EXCITATION_NAMES.get(case.get("excitation", "head_sea_approximation"), case.get("excitation"))
    suspect = (f"; {counts['suspect']} suspect point(s) as open red markers, left out of the metrics"
               if counts["suspect"] else "")
    if layer == "radiation":
        text = (f"{title}, Fn = {fn}: radiation coefficients from forced heave and pitch oscillation, "
                "A33, B33, A55, B55, A35, B35, A53, B53 (force row, motion column; pitch bow down) "
                "normalised with ρ∇, ρ∇L, ρ∇L² (and √(L/g) for damping) against ωe√(L/g): "
                f"strip theory, {theory} (line) and Journée (1992) Tables 2 and 3 (markers, one style per "
                f"forced amplitude: {case.get('amplitudes', '')})")
    elif layer == "excitation":
        c = case.get("constants", {})
        text = (f"{title}, Fn = {fn}: wave excitation of the restrained hull in head waves, "
                f"|X3|/(C33 ζa) and |X5|/(k C55 ζa) with the report's constants C33 = "
                f"{c.get('reference_C33_N_per_m', float('nan')):g} N/m, C55 = "
                f"{c.get('reference_C55_N_m', float('nan')):g} N m (not the hull's own), and phases "
                f"(lead on the wave crest at the CG) against λ/L: strip theory, {theory}, {excitation} (line) and "
                "Journée (1992) Table 6 (markers)")
    else:
        text = (f"{title}, Fn = {fn}: heave |η3|/ζa and pitch |η5|/(kζa) (Journée's θa/(2πζa/L) × λ/L) "
                "with their phases (lead on the wave crest at the CG, pitch bow down) against λ/L: "
                f"strip theory, {theory}, {excitation} (line) and Journée (1992) Tables 8/10, every run (markers)")
        if case.get("added_resistance"):
            text += ("; below, the mean added resistance R_aw/(ρgζa²B²/L) against λ/L: Gerritsma & Beukelman "
                     f"(1972) radiated energy on the sectional coefficients, {theory} (line) and Journée (1992) "
                     "Table 8, every run (markers)")
    return f"{text}; {counts['points']} measured values{suspect}."
