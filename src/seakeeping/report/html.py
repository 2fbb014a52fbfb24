"""The validation report: one self-contained HTML file from a Jinja2 template, and its PDF.

The HTML embeds every figure as an SVG data URI, its style sheet and a ten-line script that
marks figures that failed to load (``<html data-figures-loaded="n/m">``), so it opens from disk
with no network; a Content-Security-Policy forbids any other source. The PDF is the same HTML
rendered by WeasyPrint (:func:`write_pdf`, in ``seakeeping.report.pdf``), so the two never disagree; figures stay vector.

Figure numbers follow the seed paper: Figure 2 the body plans, Figure 3 the Lewis fit of model
#03's sections 20 and 30, then per hull of ``report.figure_order`` and per Froude number the
heave, pitch and non-dimensional vertical acceleration RAOs from ``report.first_figure_number``
(Figures 4-45 for the seven AMECRC models at Fn 0.285 and 0.57). The RAO figures are in one
section per report group (``groups:``, :mod:`seakeeping.report.groups`), numbered on across the
groups: the shipped config's AMECRC group (Figures 4-45) and its Wigley group (body plans in its
section), and a user's own group with its own title and text. The check of the sectional
method against Vugts (1968), which the paper does not have, is Figure S1, outside that numbering.
"""

from __future__ import annotations

import base64
import logging
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import jinja2
import numpy as np
import pandas as pd

from seakeeping.conventions import fn_tag
from seakeeping.tools.files import write_bytes
from seakeeping.report.pdf import write_pdf  # noqa: F401  (re-exported: the report's two writers in one place)
from seakeeping.report.figures import PHASE_LABELS, QUANTITY_NAMES, figure3_sections, rao_figure_options
from seakeeping.report.groups import report_groups, tested_range_hz
from seakeeping.report.reconstruction import band_caption, band_members, band_rows
from seakeeping.validation.experiments import QUANTITIES, file_kind, read_experiment

logger = logging.getLogger(__name__)

#: The hull whose Lewis fit is Figure 3 in the seed paper (model #03); else the first hull.
LEWIS_FIT_HULL = "amecrc-03"

#: Wording used wherever a hull with reconstructed lines appears (config ``source``).
RECONSTRUCTED = "reconstructed from principal particulars"

_METRIC_LABELS = {
    "n_points": "n",
    "rmse": "RMSE",
    "rmse_over_peak": "RMSE / measured peak",
    "mean_signed_error": "mean signed error",
    "peak_amplitude_error": "peak amplitude error",
    "peak_frequency_error_hz": "peak frequency error [Hz]",
}


@dataclass
class Figure:
    """One numbered figure of the report: its number, caption, image and anchor."""

    number: int | str  # the paper's numbering; a lettered label ("S1") for figures outside it
    caption: str
    src: str  # data URI
    anchor: str
    hull: str = ""
    froude: float | None = None
    quantity: str = ""
    has_tank_data: bool = False
    kind: str = "rao"  # "rao", "geometry" (drawn smaller) or "sectional" (two panels, wider)
    panels: list[dict[str, str]] = field(default_factory=list)  # sub-figures (caption, src)


def svg_data_uri(path) -> str:
    """The file at ``path`` (an SVG) as a base64 ``data:`` URI."""
    data = Path(path).read_bytes()
    return "data:image/svg+xml;base64," + base64.b64encode(data).decode("ascii")


def _fn_text(froude: float) -> str:
    """Froude number as the seed paper prints it: 0.285, 0.57, 0."""
    return f"{float(froude):g}"


def _hull_title(config: Mapping[str, Any], hull: str) -> str:
    return config["hulls"][hull].get("title") or hull


def _lines_note(config: Mapping[str, Any], hull: str) -> str:
    """' Lines reconstructed from principal particulars.' for a reconstructed hull, else ''."""
    source = str(config["hulls"][hull].get("source") or "")
    return f" Lines {RECONSTRUCTED}." if "reconstructed" in source.lower() else ""


def rao_figures(config: Mapping[str, Any], figures_dir,
                tank: Mapping[tuple[str, str], Mapping[str, Sequence[str]]],
                hulls: Sequence[str], first: int,
                bands: Mapping[tuple[str, str], int] | None = None) -> list[Figure]:
    """Numbered RAO figures of ``hulls``: per hull, per Fn, heave, pitch, acceleration.

    Parameters
    ----------
    config : the pipeline config
    figures_dir : directory holding ``{hull}/fn-{fn}_{quantity}.svg``
    tank : (hull, fn tag) -> quantity -> labels of the tank data of that quantity (:func:`tank_data`)
    hulls : hull ids in figure order
    first : number of the first figure
    bands : (hull, fn tag) -> reconstructions in the figure's reconstruction band
        (:func:`seakeeping.report.reconstruction.band_members`); a figure without one gets no
        band sentence
    """
    out = []
    number = first
    for hull in hulls:
        title = _hull_title(config, hull)
        for froude in config["hulls"][hull]["froude"]:
            tag = fn_tag(froude)
            for quantity in QUANTITIES:
                labels = list(tank.get((hull, tag), {}).get(quantity, ()))
                caption = f"{title} {QUANTITY_NAMES[quantity]} at Fn = {_fn_text(froude)}."
                caption += _lines_note(config, hull)
                if labels:
                    caption += f" Tank data: {'; '.join(labels)}."
                else:
                    caption += " No tank data available."
                if (hull, tag) in (bands or {}):
                    caption += band_caption(bands[(hull, tag)])
                phase = rao_figure_options(config.get("report") or {}, quantity)[1]
                if quantity in PHASE_LABELS and (phase == "always" or (
                        phase and tank.get((hull, tag), {}).get(f"{quantity}_phase"))):
                    caption += " Below: its phase [deg], lead on the wave crest at the CG."
                path = Path(figures_dir) / hull / f"fn-{tag}_{quantity}.svg"
                out.append(Figure(number, caption, svg_data_uri(path), f"figure-{number}", hull,
                                  float(froude), quantity, bool(labels)))
                number += 1
    return out


def _table(frame: pd.DataFrame, digits: int = 4) -> dict[str, list]:
    """A DataFrame as ``{"columns": [...], "rows": [[...], ...]}`` of text, numbers to ``digits``."""
    def cell(v):
        if isinstance(v, (float, np.floating)):
            return "" if not np.isfinite(v) else f"{v:.{digits}g}"
        return "" if v is None else str(v)

    return {"columns": [str(c) for c in frame.columns],
            "rows": [[cell(v) for v in row] for row in frame.itertuples(index=False)]}


_UNITS = {"kg": "kg", "m2": "m²", "m": "m", "m3": "m³"}


def particulars_table(particulars: pd.DataFrame, config: Mapping[str, Any]) -> dict[str, list]:
    """Published vs computed particulars, one row per hull, one cell "published / computed (dev %)".

    Reads the ``<quantity>_published[_<unit>]``, ``<quantity>_computed[_<unit>]`` and
    ``<quantity>_deviation_percent`` columns of ``results/particulars.csv``; a table without
    them is shown as it is.
    """
    pattern = re.compile(r"^(?P<q>.+)_published(?:_(?P<u>[a-z0-9]+))?$")
    found = [(m.group("q"), m.group("u")) for m in map(pattern.match, particulars.columns) if m]
    if not found or "hull" not in particulars.columns:
        return _table(particulars)
    columns = ["hull", "lines"]
    for q, u in found:
        name = {"cb": "CB", "cp": "CP", "cm": "CM", "cwp": "CWP"}.get(q, q.replace("_", " "))
        columns.append(name + (f" [{_UNITS.get(u, u)}]" if u else " [-]"))
    rows = []
    for _, row in particulars.iterrows():
        hull = str(row["hull"])
        cells = [_hull_title(config, hull) if hull in config["hulls"] else hull,
                 str(row.get("lines", config["hulls"].get(hull, {}).get("source", "")))]
        for q, u in found:
            suffix = f"_{u}" if u else ""
            pub, comp = row.get(f"{q}_published{suffix}"), row.get(f"{q}_computed{suffix}")
            dev = row.get(f"{q}_deviation_percent")
            pub_t = "—" if pd.isna(pub) else f"{pub:.4g}"
            comp_t = "—" if pd.isna(comp) else f"{comp:.4g}"
            dev_t = "" if dev is None or pd.isna(dev) else f" ({dev:+.2f} %)"
            cells.append(f"{pub_t} / {comp_t}{dev_t}")
        rows.append(cells)
    return {"columns": columns, "rows": rows}


def validation_table(summary: pd.DataFrame, config: Mapping[str, Any], region: str = "all") -> dict:
    """The summary's rows of one region that have measurements, with readable headings."""
    if "layer" in summary.columns:  # the forward-speed layers have their own section (report.speed)
        summary = summary[(summary["layer"] == "motions") & summary["quantity"].isin(QUANTITIES)]
    rows = summary[(summary["region"] == region) & (summary["n_points"] > 0)] if len(summary) else summary
    if rows.empty:
        return {"columns": [], "rows": []}
    frame = pd.DataFrame({
        "hull": [_hull_title(config, h) if h in config["hulls"] else h for h in rows["hull"]],
        "Fn": [_fn_text(f) for f in rows["froude"]],
        "quantity": [QUANTITY_NAMES.get(q, q) for q in rows["quantity"]],
        **({} if region == "all" else {"region [Hz]": [
            f"{lo:.3g}-{hi:.3g}" for lo, hi in zip(rows["region_low_hz"], rows["region_high_hz"])]}),
        **{label: rows[col].to_numpy() for col, label in _METRIC_LABELS.items()},
        "peak at data edge": ["yes" if bool(v) else "" for v in rows["peak_at_edge"]],
    })
    frame["n"] = frame["n"].astype(int)
    return _table(frame, digits=3)


def warnings_from_sidecars(sidecars: Sequence[Mapping[str, Any]]) -> list[dict[str, str]]:
    """The diagnostics of the RAO sidecars as {hull, fn, kind, message}, in sidecar order.

    Diagnostics of one kind for one hull and speed are one row: a single case keeps its own
    message; several (e.g. multipole truncation on 30 of 41 sections) give the count, the
    section numbers (1 = bow) and the first case's message as an example, so the table stays
    readable while every case is still counted.
    """
    out = []
    for car in sidecars:
        groups: dict[str, list[Mapping[str, Any]]] = {}
        for diag in car.get("diagnostics") or []:
            groups.setdefault(str(diag.get("kind", "")), []).append(diag)
        for kind, diags in groups.items():
            message = str(diags[0].get("message", ""))
            if len(diags) > 1:
                numbers = sorted({n for n in map(_section_number, diags) if n is not None})
                where = f" on sections {_ranges(numbers)}" if numbers else ""
                message = f"{len(diags)} cases{where}; first: {message}"
            out.append({"hull": str(car.get("title") or car.get("hull", "")),
                        "fn": _fn_text(car.get("froude", float("nan"))),
                        "kind": kind, "message": message})
    return out


def _section_number(diag: Mapping[str, Any]) -> int | None:
    """Section number (1 = bow) of a diagnostic's location, if it names one."""
    where = diag.get("where") or {}
    if "section" in where:
        return int(where["section"])
    if "section_index" in where:  # 0-based position in the bow-to-stern arrays
        return int(where["section_index"]) + 1
    return None


def _ranges(numbers: Sequence[int]) -> str:
    """[1, 2, 3, 7, 9, 10] -> '1-3, 7, 9-10'."""
    parts: list[str] = []
    start = prev = None
    for n in [*numbers, None]:
        if start is not None and (n is None or n != prev + 1):
            parts.append(f"{start}" if start == prev else f"{start}-{prev}")
            start = None
        if n is not None and start is None:
            start = n
        prev = n
    return ", ".join(parts)


def tank_data(config: Mapping[str, Any]) -> tuple[dict, list[dict[str, str]]]:
    """Labels of the tank data per (hull, fn tag) and quantity, and warnings for unused files.

    Returns ``({(hull, fn_tag): {quantity: [label, ...]}}, warnings)``; the key
    ``<quantity>_phase`` lists the files that give that quantity's phase too.

    Reads every file of ``hulls.<id>.experiments`` (errors as
    :func:`~seakeeping.validation.experiments.read_experiment`).
    """
    tank: dict[tuple[str, str], dict[str, list[str]]] = {}
    warnings = []
    g = float(config.get("g", 9.81))
    for hull, entry in config["hulls"].items():
        tags = {fn_tag(f) for f in entry["froude"]}
        for path in entry.get("experiments") or []:
            if file_kind(path) != "motions":
                continue  # captive-model data: section "Validation at forward speed" (report.speed)
            exp = read_experiment(path, hull=hull, length=entry["length"], g=g)
            tag = fn_tag(exp.froude)
            if tag in tags:
                for quantity in sorted(set(exp.data["quantity"]) & set(QUANTITIES)):
                    tank.setdefault((hull, tag), {}).setdefault(quantity, []).append(exp.label)
                    if np.isfinite(exp.quantity(quantity)["phase_deg"].to_numpy(dtype=float)).any():
                        tank[(hull, tag)].setdefault(f"{quantity}_phase", []).append(exp.label)  # phase panel
            else:
                warnings.append({"hull": _hull_title(config, hull), "fn": _fn_text(exp.froude),
                                 "kind": "tank_data_unused",
                                 "message": f"{path} is for Fn = {_fn_text(exp.froude)}, which is not "
                                            f"computed for this hull (froude: {entry['froude']})"})
    return tank, warnings


#: Label of the sectional validation figure (not one of the paper's Figures 2-45).
SECTIONAL_LABEL = "S1"


def sectional_figure(path, terms: int) -> Figure:
    """Figure S1: the semicircle's heave added mass and damping against Vugts (1968).

    Parameters
    ----------
    path : the SVG of :func:`seakeeping.report.figures.sectional_validation_figure`
    terms : Ursell–Tasai multipole terms M it was computed with (config ``terms``)
    """
    caption = ("Heave added mass a33/(ρA) and damping b33/(ρA)·√(R/g) of a half-immersed circular "
               "cylinder (radius R, A = πR²/2; the Lewis form a1 = a3 = 0) against ω√(R/g): Lewis + "
               f"Ursell–Tasai with M = {terms} multipole terms (line), the theory curve of Vugts (1968) "
               "(dashed) and his measurements (markers), digitised with a few % of full scale "
               "reading error. Deviations in % of full scale in each panel.")
    return Figure(SECTIONAL_LABEL, caption, svg_data_uri(path), f"figure-{SECTIONAL_LABEL}",
                  kind="sectional")


def build_context(config: Mapping[str, Any], *, summary: pd.DataFrame, particulars: pd.DataFrame,
                  figures_dir, sidecars: Sequence[Mapping[str, Any]],
                  tank: Mapping[tuple[str, str], Mapping[str, Sequence[str]]],
                  extra_warnings: Sequence[dict[str, str]] = (),
                  provenance: Mapping[str, Any] | None = None,
                  sections_figure=None, speed: Mapping[str, Any] | None = None,
                  results_dir=None, envelopes: Sequence[Mapping[str, Any]] = (),
                  series: Sequence[Mapping[str, Any]] = (), seastate_figures=None) -> dict[str, Any]:
    """Everything the template shows, as plain data (no I/O except reading the figures).

    Parameters
    ----------
    config : the pipeline config (``docs/architecture.md`` keys)
    summary : ``results/metrics/summary.csv``
    particulars : ``results/particulars.csv``
    figures_dir : directory of the figures (``results/figures``)
    sidecars : the RAO JSON sidecars (``results/rao/{hull}/fn-{fn}.json``)
    tank : (hull, fn tag) -> quantity -> labels of the tank data (:func:`tank_data`)
    extra_warnings : more warnings, e.g. tank-data files at a speed that is not computed
    provenance : the report's provenance record (``seakeeping.io.provenance.provenance``)
    sections_figure : the SVG of the sectional validation (Figure S1,
        ``results/figures/sections/vugts1968_semicircle.svg``); None leaves section 3 without it
    speed : the section "Validation at forward speed" (:func:`seakeeping.report.speed.speed_context`);
        None: the section says there are no forward-speed data
    results_dir : the results directory (``results``) holding the sea-state job's tables
        (``seastate/{hull}/``, ``operability/{hull}/``) and the RAO tables of section 7
        (:func:`seastate_context`); None, or a config without a ``seastate:`` block, leaves it out
    envelopes : the reconstruction band's JSON sidecars (``results/rao/{hull}/fn-{fn}_envelope.json``,
        reconstructed hulls only): the band sentence in those figures' captions and the summary's
        band-width table (:func:`reconstruction_context`)
    series : the systematic-series sections (:func:`seakeeping.report.series.series_sections`)
    seastate_figures : where rule figures_seastate saved section 7's figures
        (``results/figures/seastate``); None draws them in this job (:func:`seastate_context`)
    """
    report = config.get("report", {})
    first = int(report.get("first_figure_number", 4))
    figures_dir = Path(figures_dir)
    bands = band_members(envelopes)
    groups = groups_context(config, figures_dir, tank, first, bands)
    context = {
        **title_context(config),
        **hulls_context(config, [h for g in groups["groups"] for h in g["ids"]]),
        **geometry_context(config, figures_dir, groups["figure_2_hulls"]),
        **sectional_context(config, sections_figure),
        **groups,
        **forward_speed_context(speed),
        **validation_context(summary, particulars, config),
        **reconstruction_context(config, envelopes),
        **seastate_context(config, results_dir, seastate_figures),
        **series_context(series),
        **method_comparison_context(config, results_dir),
        **warnings_context(sidecars, extra_warnings),
        **provenance_context(provenance, sidecars),
        **prose_context(config),
    }
    from .captions import add_caption_warnings

    add_caption_warnings(context, sidecars)  # each RAO figure's caption names its warnings
    context["figure_count"] = figure_count(context)
    context["generated_utc"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
    return context


# One function per section of the report; each returns its part of the template context.


def prose_context(config: Mapping[str, Any]) -> dict[str, Any]:
    """The report's own wording for whatever the config holds (issue 12): "1 hull" not "1 hulls";
    whether any hull's lines are reconstructed; the tested ranges shaded, per group (or hull). The
    series-specific text (AMECRC, Journee's Wigley hulls) is the shipped groups' ``text``."""
    hulls = list(config["hulls"])
    return {
        "hull_count_text": f"{len(hulls)} hull" + ("" if len(hulls) == 1 else "s"),
        "any_reconstructed": any(_lines_note(config, h) for h in hulls),
        "tested_ranges": tested_ranges(config),
    }


def tested_ranges(config: Mapping[str, Any]) -> list[dict[str, str]]:
    """[{"where": group title (or hull titles), "range": "0.6-1.4"}] of the tested ranges shaded
    (:func:`seakeeping.report.groups.tested_range_hz`): a group's title when all its hulls share one."""
    out = []
    for group in report_groups(config):
        ranges = {h: tested_range_hz(config, h) for h in group.hulls}
        shared = {tuple(r) if r else None for r in ranges.values()}
        if len(shared) == 1 and None not in shared:
            out.append({"where": group.title, "range": _range_text(ranges[group.hulls[0]])})
        else:
            out.extend({"where": _hull_title(config, h), "range": _range_text(r)} for h, r in ranges.items() if r)
    return out


def _range_text(low_high: Sequence[float]) -> str:
    return f"{low_high[0]:g}–{low_high[1]:g}"


def title_context(config: Mapping[str, Any]) -> dict[str, Any]:
    """Section 1 (title and settings): title and the global settings."""
    report = config.get("report", {})
    return {
        "title": report.get("title") or "Strip-theory seakeeping validation",
        "settings": {k: config.get(k) for k in ("g", "sections", "terms", "theory", "transom", "frequencies",
                                                "excitation", "preset")},
        "reconstructed_wording": RECONSTRUCTED,
    }


def hulls_context(config: Mapping[str, Any], hulls: Sequence[str]) -> dict[str, Any]:
    """The hulls table: id, title, source, reconstructed?, Froude numbers, frequency range, tank data."""
    rows = [{"id": h, "title": _hull_title(config, h), "source": config["hulls"][h].get("source") or "",
             "reconstructed": bool(_lines_note(config, h)),
             "froude": ", ".join(_fn_text(f) for f in config["hulls"][h]["froude"]),
             "frequency_hz": "-".join(f"{f:g}" for f in config["hulls"][h]["frequency_hz"]),
             "experiments": [str(p) for p in config["hulls"][h].get("experiments") or []]}
            for h in hulls]
    return {"hulls": rows, "titles": {h["id"]: h["title"] for h in rows}}


def geometry_context(config: Mapping[str, Any], figures_dir: Path, order: Sequence[str]) -> dict[str, Any]:
    """Section 2 (geometry): Figure 2, the body plans of the hulls ``order`` (those of the groups
    with ``bodyplans: figure_2``), and Figure 3, the Lewis fit."""
    bodyplans = Figure(2, "Body plans (fore body right, after body left) of the models.",
                       "", "figure-2")
    for hull in order:
        note = _lines_note(config, hull)
        bodyplans.panels.append({"caption": f"{_hull_title(config, hull)}.{note}",
                                 "src": svg_data_uri(figures_dir / hull / "bodyplan.svg")})
    default = LEWIS_FIT_HULL if LEWIS_FIT_HULL in config["hulls"] else (order or list(config["hulls"]))[0]
    lewis_hull = config.get("report", {}).get("lewis_fit_hull") or default  # report.lewis_fit_hull (issue 12)
    numbers = " and ".join(str(i) for i in figure3_sections(int(config.get("sections", 41))))
    lewis = Figure(3, f"{_hull_title(config, lewis_hull)}: offsets of sections {numbers} and their "
                      f"Lewis conformal-mapping approximation.{_lines_note(config, lewis_hull)}",
                   svg_data_uri(figures_dir / lewis_hull / "lewis_fit.svg"), "figure-3",
                   hull=lewis_hull, kind="geometry")
    return {"bodyplans": bodyplans, "lewis": lewis}


def sectional_context(config: Mapping[str, Any], sections_figure) -> dict[str, Any]:
    """Section 3 (sectional method validation): Figure S1, or None without its SVG."""
    sectional = (sectional_figure(sections_figure, int(config.get("terms", 7)))
                 if sections_figure is not None else None)
    return {"sectional": sectional}


#: Number of the first group section (sections 1-3: summary, hulls, sectional method).
FIRST_GROUP_SECTION = 4


def groups_context(config: Mapping[str, Any], figures_dir: Path,
                   tank: Mapping[tuple[str, str], Mapping[str, Sequence[str]]], first: int,
                   bands: Mapping[tuple[str, str], int] | None = None) -> dict[str, Any]:
    """The RAO sections, one per report group (:func:`seakeeping.report.groups.report_groups`), numbered
    from section 4, their figures numbered on from ``first`` (``bands`` as :func:`rao_figures`).

    Returns ``{"groups": [...], "figure_2_hulls": [...], "section_numbers": {...}, "axes_note": str}``:
    per group its number, anchor, title, paragraphs, hull ids and per hull its title, source and
    figures (a group with ``bodyplans: section`` opens each hull with its body plan); the hulls whose
    body plans are Figure 2's panels; the numbers of the sections after the groups.
    """
    sections, figure_2, number = [], [], first
    for i, group in enumerate(report_groups(config)):
        start, hulls = number, []
        for hull in group.hulls:
            figures = []
            if group.bodyplans == "section":
                figures.append(Figure(number, f"{_hull_title(config, hull)}: body plan.{_lines_note(config, hull)}",
                                      svg_data_uri(figures_dir / hull / "bodyplan.svg"), f"figure-{number}", hull,
                                      kind="geometry"))
                number += 1
            else:
                figure_2.append(hull)
            raos = rao_figures(config, figures_dir, tank, [hull], number, bands)
            number += len(raos)
            hulls.append({"hull": hull, "title": _hull_title(config, hull),
                          "source": config["hulls"][hull].get("source") or "",
                          "bodyplan_in_section": group.bodyplans == "section", "figures": [*figures, *raos]})
        sections.append({"id": group.id, "number": FIRST_GROUP_SECTION + i, "anchor": f"group-{group.id}",
                         "title": group.title, "paragraphs": group.paragraphs, "ids": list(group.hulls),
                         "hulls": hulls, "first": start, "last": number - 1})
    last = sections[-1]["number"] if sections else FIRST_GROUP_SECTION - 1
    return {"groups": sections, "figure_2_hulls": figure_2, "axes_note": axes_note(config),
            "section_numbers": {"speed": f"{last}b", "metrics": last + 1}}


_AXIS_TEXT = {"frequency_hz": "wave frequency f [Hz]", "wavelength_over_L": "wave length over hull length λ/L",
              "omega_sqrt_L_over_g": "non-dimensional wave frequency ω√(L/g)"}


def axes_note(config: Mapping[str, Any]) -> str:
    """The abscissa of the RAO figures (``report.x_axis``, or per kind ``report.rao.<kind>.x_axis``)."""
    report = config.get("report") or {}
    axes = {q: rao_figure_options(report, q)[0] for q in QUANTITIES}
    if len(set(axes.values())) == 1:
        return _AXIS_TEXT[next(iter(axes.values()))]
    return "; ".join(f"{QUANTITY_NAMES[q].lower()} {_AXIS_TEXT[a]}" for q, a in axes.items())


def forward_speed_context(speed: Mapping[str, Any] | None) -> dict[str, Any]:
    """Section 5b (validation at forward speed): the context of
    :func:`seakeeping.report.speed.speed_context`, or an empty section without forward-speed data."""
    return {"speed": dict(speed or {"hulls": [], "figures": []})}


def validation_context(summary: pd.DataFrame, particulars: pd.DataFrame,
                       config: Mapping[str, Any]) -> dict[str, Any]:
    """The error-metrics tables (all and per frequency region) and the particulars table."""
    return {
        "validation": validation_table(summary, config),
        "validation_regions": [
            {"region": r, "table": validation_table(summary, config, r)}
            for r in ("hydrostatic", "resonant", "inertial")],
        "region_rules": sorted(set(summary["region_rule"].dropna())) if len(summary) else [],
        "particulars": particulars_table(particulars, config),
    }


def reconstruction_context(config: Mapping[str, Any], envelopes: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """The summary's reconstruction band (issue 15): per reconstructed hull and speed the largest band
    widths (:func:`seakeeping.report.reconstruction.band_rows`); no rows without envelope sidecars."""
    titles = {hull: _hull_title(config, hull) for hull in config["hulls"]}
    return {"reconstruction_band": band_rows(envelopes, titles)}


def seastate_context(config: Mapping[str, Any], results_dir, figures_dir=None) -> dict[str, Any]:
    """Section 7 (irregular seas, added resistance, operability; template ``seastate.html.j2``).

    ``{"seastate": None}`` without a ``seastate:`` block or without ``results_dir``; else the
    section's figures (R1-R3n) and tables drawn from the sea-state job's results
    (:func:`seakeeping.report.seastate.seastate_section`, imported only when needed).
    """
    if not config.get("seastate") or results_dir is None:
        return {"seastate": None}
    from seakeeping.report.seastate import seastate_section

    return {"seastate": seastate_section(config, results_dir, figures_dir)}


def series_context(series: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """Section 8 (systematic series; template ``series.html.j2``): the sections of
    :func:`seakeeping.report.series.series_sections`, one per series; empty without a ``series:`` block."""
    return {"series": list(series)}


def method_comparison_context(config: Mapping[str, Any], results_dir) -> dict[str, Any]:
    """Appendix "Choice of methods" (template ``method_comparison.html.j2``) from ``results_dir/method_comparison``.

    ``{"method_comparison": None}`` without ``results_dir`` or before the job has run
    (:func:`seakeeping.report.method_choice.method_comparison_section`, imported only when needed).
    """
    from seakeeping.report.method_choice import method_comparison_context_from

    return method_comparison_context_from(config, results_dir)


def warnings_context(sidecars: Sequence[Mapping[str, Any]],
                     extra_warnings: Sequence[dict[str, str]]) -> dict[str, Any]:
    """The warnings section: the sidecars' diagnostics, then the extra warnings."""
    return {"warnings": [*warnings_from_sidecars(sidecars), *extra_warnings]}


def provenance_context(provenance: Mapping[str, Any] | None,
                       sidecars: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """The provenance section: the report's record and one row per RAO sidecar."""
    return {
        "provenance": dict(provenance or {}),
        "sidecar_provenance": [
            {"hull": c.get("hull", ""), "fn": _fn_text(c.get("froude", float("nan"))),
             "version": (c.get("provenance") or {}).get("version", ""),
             "git_commit": (c.get("provenance") or {}).get("git_commit") or "",
             "config_hash": ((c.get("provenance") or {}).get("config_hash") or "")[:12]}
            for c in sidecars],
    }


def figure_count(context: Mapping[str, Any]) -> int:
    """Figures in the report, each panel of a multi-panel figure counted."""
    all_figures = [context["bodyplans"], context["lewis"], *([context["sectional"]] if context["sectional"] else []),
                   *group_figures(context),
                   *context["speed"]["figures"], *_seastate_figures(context.get("seastate"))]
    return (len(all_figures) + sum(max(len(f.panels) - 1, 0) for f in all_figures)
            + sum(len(s["figures"]) for s in context.get("series", ())))  # design charts: one panel each


def group_figures(context: Mapping[str, Any]) -> list[Figure]:
    """The figures of the group sections (body plans in sections and RAO figures), in report order."""
    return [f for g in context["groups"] for h in g["hulls"] for f in h["figures"]]


def _seastate_figures(seastate: Mapping[str, Any] | None) -> list[Figure]:
    if not seastate:
        return []
    validation = seastate.get("added_resistance")
    return [*([validation["figure"]] if validation else []), *(f for h in seastate["hulls"] for f in h["figures"])]


def _environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.PackageLoader("seakeeping.report", "templates"),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )


def render_html(context: Mapping[str, Any]) -> str:
    """The report's HTML text from :func:`build_context`'s context (template ``validation.html.j2``)."""
    from .toc import add_toc

    return add_toc(_environment().get_template("validation.html.j2").render(**context))


def write_html(path, context: Mapping[str, Any]) -> None:
    """Render the report and write it to ``path`` atomically."""
    write_bytes(path, render_html(context).encode("utf-8"))
