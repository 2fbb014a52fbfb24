"""Report section "Irregular seas, added resistance and operability" (template ``seastate.html.j2``).

Reads the sea-state job's tables (``results/seastate/{hull}/``, ``results/operability/{hull}/``)
and draws, per hull: response spectra at the reference sea state, significant responses vs Tp,
the limiting-Hs chart per speed; tables of the criteria at the reference sea state, the
limiting Hs at a few Tp with the limiting criterion, and the operability table (speed ×
criterion) when a scatter diagram is configured. Figures are lettered R1, R2, ... (outside the
paper's numbering, like Figure S1). :func:`seastate_warnings` turns the job's diagnostics into
rows of the report's warnings table. The added resistance in regular waves is validated in the
forward-speed section (:mod:`seakeeping.report.speed`), not here.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pandas as pd

from .figures import STYLE, _pyplot, inline_svg
from .html import RECONSTRUCTED, Figure, svg_data_uri

#: Responses drawn in the spectra and Tp figures: (response, label, scale, unit).
_SPECTRA = (("heave", "heave", 1.0, "m²"), ("pitch", "pitch", 1.0, "deg²"),
            ("accel_bow", "vertical acceleration, bow", 1.0, "(m/s²)²"))
_SWEEP = (("heave", "heave [m]", 1.0), ("pitch", "pitch [deg]", 1.0), ("accel_bow", "accel. bow [g]", None),
          ("accel_bridge", "accel. bridge [g]", None))


def _svg_uri(fig) -> str:
    return inline_svg(fig)  # and its PDF for the PDF report (seakeeping.report.figures)


def _spectra_figure(spectra: pd.DataFrame):
    plt = _pyplot()
    present = [s for s in _SPECTRA if s[0] in set(spectra["response"])]
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, len(present) + 1, figsize=(3.0 * (len(present) + 1), 2.6))
        for fn, part in spectra.groupby("fn"):
            wave = part[part.response == "wave"]
            axes[0].plot(wave["omega_e"], wave["spectrum"], label=f"Fn {fn:.3f}")
            for ax, (name, label, _, unit) in zip(axes[1:], present):
                r = part[part.response == name]
                ax.plot(r["omega_e"], r["spectrum"])
                ax.set_title(label, fontsize=9)
                ax.set_ylabel(f"S [{unit} s]")
        axes[0].set_title("wave (encounter)", fontsize=9)
        axes[0].set_ylabel("S [m² s]")
        axes[0].legend()
        for ax in axes:
            ax.set_xlabel("ωe [rad/s]")
        fig.tight_layout()
    return fig


def _sweep_figure(stats: pd.DataFrame, g: float):
    plt = _pyplot()
    sweep = stats[stats.case == "tp_sweep"]
    present = [s for s in _SWEEP if s[0] in set(sweep["response"])]
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, len(present), figsize=(3.0 * len(present), 2.6))
        for fn, part in sweep.groupby("fn"):
            for ax, (name, label, scale) in zip(axes, present):
                r = part[part.response == name]
                factor = (1.0 / g) if scale is None else scale
                value = r["significant"] if scale is not None else r["rms"]
                ax.plot(r["tp_s"], value * factor, label=f"Fn {fn:.3f}")
                ax.set_title(("significant " if scale is not None else "RMS ") + label, fontsize=9)
        for ax in axes:
            ax.set_xlabel("Tp [s]")
        axes[0].legend()
        fig.tight_layout()
    return fig


def _limiting_figure(limits: pd.DataFrame):
    plt = _pyplot()
    speeds = sorted(set(limits["fn"]))
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, len(speeds), figsize=(3.4 * len(speeds), 2.8), squeeze=False)
        for ax, fn in zip(axes[0], speeds):
            part = limits[limits.fn == fn]
            for name, r in part.groupby("criterion", sort=False):
                if name == "all":
                    continue
                ax.plot(r["tp_s"], r["hs_limit_m"], lw=1.0, label=name)
            overall = part[part.criterion == "all"]
            ax.plot(overall["tp_s"], overall["hs_limit_m"], color="black", lw=2.2, label="all (operational limit)")
            ax.set_title(f"Fn {fn:.3f}", fontsize=9)
            ax.set_xlabel("Tp [s]")
            ax.set_ylabel("limiting Hs [m]")
            ax.set_ylim(bottom=0)
        axes[0][0].legend(fontsize=7)
        fig.tight_layout()
    return fig


#: The sea-state figures of a hull, in report order (R1, R2, R3 of the first hull): file names
#: under ``results/figures/seastate/<hull>/`` (rule figures_seastate, :func:`write_seastate_figures`).
FIGURES = ("spectra", "sweep", "limiting")


def seastate_figures(spectra: pd.DataFrame, stats: pd.DataFrame, limits: pd.DataFrame, g: float) -> dict:
    """The hull's three figures (:data:`FIGURES` -> matplotlib Figure) from the sea-state job's
    ``spectra.csv``, ``statistics.csv`` and ``limiting_hs.csv``; ``g`` [m/s^2] scales the accelerations."""
    return {"spectra": _spectra_figure(spectra), "sweep": _sweep_figure(stats, g), "limiting": _limiting_figure(limits)}


def write_seastate_figures(hull: str, g: float, results_dir, paths: Mapping[str, Any]) -> None:
    """Draw ``hull``'s sea-state figures from ``results_dir`` and save each (SVG + PDF beside it,
    :func:`seakeeping.report.figures.save_svg`) to ``paths[name]`` (:data:`FIGURES`). The files are
    byte-equal to what :func:`seastate_section` draws inline (same options, no title)."""
    from .figures import save_svg

    results = Path(results_dir)
    figures = seastate_figures(pd.read_csv(results / "seastate" / hull / "spectra.csv"),
                               pd.read_csv(results / "seastate" / hull / "statistics.csv"),
                               pd.read_csv(results / "operability" / hull / "limiting_hs.csv"), g)
    for name in FIGURES:
        save_svg(figures[name], paths[name])


def _table(frame: pd.DataFrame, digits=3) -> dict[str, list]:
    def cell(v):
        if isinstance(v, float):
            return f"{v:.{digits}g}"
        return str(v)
    return {"columns": list(frame.columns), "rows": [[cell(v) for v in row] for row in frame.itertuples(index=False)]}


def _read_json(path: Path) -> dict[str, Any]:
    return json.loads(Path(path).read_text(encoding="utf-8"))


def seastate_section(config: Mapping[str, Any], results_dir="results", figures_dir=None) -> dict[str, Any] | None:
    """Section 7's data for the template (:func:`seakeeping.report.html.seastate_context`), or None
    without a ``seastate:`` block.

    ``figures_dir``: where rule figures_seastate saved the figures (``<figures_dir>/<hull>/<name>.svg``,
    :data:`FIGURES`), embedded as they are; None draws them here (:func:`~seakeeping.report.figures.inline_svg`).
    """
    block = config.get("seastate")
    if not block:
        return None
    results = Path(results_dir)
    g = float(config.get("g", 9.81))
    hulls, letter = [], 1
    for hull in block["hulls"]:
        meta = _read_json(results / "seastate" / hull / "seastate.json")
        stats = pd.read_csv(results / "seastate" / hull / "statistics.csv")
        criteria = pd.read_csv(results / "seastate" / hull / "criteria.csv")
        limits = pd.read_csv(results / "operability" / hull / "limiting_hs.csv")
        ops = pd.read_csv(results / "operability" / hull / "operability.csv")
        entry = config["hulls"][hull]
        title = entry.get("title") or hull
        note = " Lines reconstructed from principal particulars, not the tank model's." \
            if entry.get("source") == RECONSTRUCTED else ""
        scale_text = (f"Froude-scaled from L = {meta['model_length_m']:g} m to {meta['full_scale_length_m']:g} m "
                      f"(λ = {meta['froude_scale']:.4g})")
        ref = meta["reference"]
        if figures_dir is None:
            spectra = pd.read_csv(results / "seastate" / hull / "spectra.csv")  # only the figures read it
            drawn = seastate_figures(spectra, stats, limits, g)
            src = {name: _svg_uri(drawn[name]) for name in FIGURES}
        else:
            src = {name: svg_data_uri(Path(figures_dir) / hull / f"{name}.svg") for name in FIGURES}
        figures = [
            Figure(f"R{letter}", f"{title}: wave and response spectra in encounter frequency, Hs {ref['hs_m']:g} m, "
                   f"Tp {ref['tp_s']:g} s ({meta['spectrum']}), head seas; {scale_text}.{note}",
                   src["spectra"], f"figure-r{letter}", hull, kind="sectional"),
            Figure(f"R{letter + 1}", f"{title}: significant amplitudes (2√m0) and RMS accelerations vs Tp at "
                   f"Hs {ref['hs_m']:g} m; {scale_text}.{note}",
                   src["sweep"], f"figure-r{letter + 1}", hull, kind="sectional"),
            Figure(f"R{letter + 2}", f"{title}: limiting significant wave height vs Tp per speed and criterion; "
                   f"the black line is the operational limit; {scale_text}.{note}",
                   src["limiting"], f"figure-r{letter + 2}", hull, kind="sectional"),
        ]
        letter += 3
        crit = criteria.assign(satisfied=criteria["satisfied"].map({True: "yes", False: "NO"}))
        ref_rows = stats[(stats.case == "reference") & stats.response.isin(
            ["heave", "pitch", "accel_cg", "accel_bow", "accel_bridge", "relative_motion_bow", "added_resistance"])]
        ref_table = ref_rows[["fn", "response", "unit", "significant", "rms", "tz_s", "mean"]]
        overall = limits[limits.criterion == "all"]
        picks = sorted(set(overall["tp_s"]))
        picks = [picks[i] for i in sorted({0, len(picks) // 3, 2 * len(picks) // 3, len(picks) - 1})]
        lim_table = overall[overall.tp_s.isin(picks)][["fn", "tp_s", "hs_limit_m", "limiting"]]
        hulls.append({
            "hull": hull, "title": title, "note": note, "scale": scale_text, "figures": figures,
            "reference": _table(ref_table), "criteria": _table(crit[["fn", "criterion", "point", "value", "limit",
                                                                     "unit", "satisfied"]]),
            "limiting": _table(lim_table),
            "operability": _table(ops.pivot(index="fn", columns="criterion", values="operability_pct").reset_index())
            if len(ops) else None,
            "points": meta["points"],
        })
    # added resistance in regular waves is validated in section 5b (report.speed, motions figures);
    # the key stays (None: no figure here) for seakeeping.report.html._seastate_figures
    return {"hulls": hulls, "added_resistance": None,
            "spectrum": block["spectrum"], "gamma": block["gamma"],
            "reference": block["reference"], "scatter": block.get("scatter"),
            "default_criteria": not block.get("criteria")}


def seastate_warnings(config: Mapping[str, Any], results_dir="results") -> list[dict]:
    """The sea-state jobs' diagnostics as sidecar-like records (hull, froude, diagnostics)."""
    block = config.get("seastate")
    if not block:
        return []
    out = []
    for hull in block["hulls"]:
        meta = _read_json(Path(results_dir) / "seastate" / hull / "seastate.json")
        by_fn: dict[str, list] = {}
        for d in meta["diagnostics"]:
            by_fn.setdefault(d["where"].get("fn", ""), []).append(d)
        title = config["hulls"][hull].get("title") or hull
        out += [{"hull": hull, "title": title, "froude": float(fn), "diagnostics": ds} for fn, ds in by_fn.items()]
    return out
