"""The report's systematic-series section: design charts and peak-response regressions.

Per series (``results/series/<name>/summary.csv``) and Froude number: one chart with a row per
peak quantity (heave, pitch, vertical acceleration) and a column per varied parameter, each
variant a point, the variants that share every other parameter joined by a thin line (coloured
by the first other parameter), and the seven AMECRC models (whose hulls are RECONSTRUCTED from
their principal particulars, their RAOs from ``results/rao/amecrc-*/``) as labelled stars. Then
the least-squares regression of each peak on the parameters (:mod:`seakeeping.series.regression`:
terms chosen by forward selection on the 5-fold cross-validated RMSE), with R^2, the RMS and
largest residual, and the unrealisable variants with their reasons.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from seakeeping.series.batch import PEAK_QUANTITIES, peaks
from seakeeping.series.regression import FOLDS, MAX_DEGREE, MIN_GAIN, fit_peak_regression
from seakeeping.series.spec import amecrc_models

logger = logging.getLogger(__name__)

#: Axis labels of the parameters and the peak quantities (non-dimensional, named as in the summary).
LABELS = {
    "l_over_b": "L/B [-]", "b_over_t": "B/T [-]", "cb": "C_B [-]", "alpha": "Wigley alpha [-]",
    "lcb_over_length": "LCB/L [-]",
    "heave_peak": "peak heave |η3|/ζa [-]", "pitch_peak": "peak pitch |η5|/(kζa) [-]",
    "accel_nd_peak": "peak a·L/(gζa) [-]",
}
SHORT = {"l_over_b": "L/B", "b_over_t": "B/T", "cb": "CB", "alpha": "alpha", "lcb_over_length": "LCB/L"}
#: More points than this in a panel are drawn as an embedded bitmap (keeps the HTML small).
RASTER_ABOVE = 1500
#: Join variants by lines only if there are at most this many groups per panel.
MAX_LINES = 80


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


#: savefig options of the design charts (both formats): the resolution of rasterised panels (RASTER_ABOVE).
SAVEFIG = {"dpi": 110}


def _data_uri(fig) -> str:
    from .figures import inline_svg  # the SVG, and its PDF for the PDF report

    return inline_svg(fig, **SAVEFIG)


def chart_file(fn: float) -> str:
    """File name of a series' design chart at Froude number ``fn`` [-] in its charts directory
    (rule figures_series: ``results/figures/series/<name>/fn-<tag>.svg``, its PDF beside it)."""
    from seakeeping.conventions import fn_tag

    return f"fn-{fn_tag(fn)}.svg"


def write_series_charts(config: Mapping[str, Any], name: str, summary: pd.DataFrame, amecrc: pd.DataFrame,
                        directory) -> list[Path]:
    """Draw series ``name``'s design charts (one per Fn of its ``froude``, none when no parameter
    varies) and save each as SVG + PDF (:func:`seakeeping.report.figures.save_svg`) under
    ``directory`` (created) as :func:`chart_file`; byte-equal to what :func:`series_sections` draws
    inline. Returns the SVG paths."""
    from .figures import save_svg

    folder = Path(directory)
    folder.mkdir(parents=True, exist_ok=True)
    parameters = _parameters(summary) if len(summary) else []
    paths = []
    for fn in config["series"][name]["froude"] if parameters else ():
        paths.append(folder / chart_file(float(fn)))
        save_svg(design_chart(summary, float(fn), parameters, amecrc), paths[-1], **SAVEFIG)
    return paths


def amecrc_points(config: Mapping[str, Any], rao_dir: str | Path = "results/rao") -> pd.DataFrame:
    """Peaks of the configured AMECRC models (reconstructed hulls) at their computed speeds.

    Parameters from their ``published`` entries (L/B = L / beam_m, B/T = beam_m / draft_m, CB);
    peaks by :func:`seakeeping.series.batch.peaks` from ``<rao_dir>/<hull>/fn-<fn>.csv``. Hulls or
    speeds without an RAO file are left out.
    """
    rows = []
    for hull in amecrc_models(config):
        entry = config["hulls"][hull]
        published = entry["published"]
        for fn in entry["froude"]:
            path = Path(rao_dir) / hull / f"fn-{float(fn):.3f}.csv"
            if not path.is_file():
                continue
            rows.append({"hull": hull, "label": hull.removeprefix("amecrc-"), "fn": float(fn),
                         "l_over_b": entry["length"] / published["beam_m"],
                         "b_over_t": published["beam_m"] / published["draft_m"], "cb": published.get("cb"),
                         **peaks(pd.read_csv(path))})
    return pd.DataFrame(rows)


def _parameters(summary: pd.DataFrame) -> list[str]:
    return [p for p in SHORT if p in summary.columns and summary[p].notna().any() and summary[p].nunique() > 1]


def design_chart(summary: pd.DataFrame, fn: float, parameters: Sequence[str], amecrc: pd.DataFrame):
    """The chart of one Froude number (module docstring); returns the matplotlib figure."""
    plt = _pyplot()
    rows, cols = len(PEAK_QUANTITIES), len(parameters)
    fig, axes = plt.subplots(rows, cols, figsize=(3.1 * cols + 0.6, 2.4 * rows), squeeze=False)
    data = summary[np.isclose(summary["fn"], fn)]
    here = amecrc[np.isclose(amecrc["fn"], fn)] if len(amecrc) else amecrc
    cmap = plt.get_cmap("viridis")
    for i, q in enumerate(PEAK_QUANTITIES):
        column = f"{q}_peak"
        for j, p in enumerate(parameters):
            ax = axes[i, j]
            others = [o for o in parameters if o != p]
            colour_by = others[0] if others else p
            lo, hi = data[colour_by].min(), data[colour_by].max()
            colours = cmap((data[colour_by] - lo) / (hi - lo) if hi > lo else 0.5 + 0 * data[colour_by])
            groups = data.groupby(others) if others else [((), data)]
            if others and data.groupby(others).ngroups <= MAX_LINES:
                for _, g in groups:
                    g = g.sort_values(p)
                    c = cmap((g[colour_by].iloc[0] - lo) / (hi - lo) if hi > lo else 0.5)
                    ax.plot(g[p], g[column], "-", color=c, lw=0.6, alpha=0.6)
            ax.scatter(data[p], data[column], s=6, c=colours, rasterized=len(data) > RASTER_ABOVE, zorder=2)
            if len(here) and p in here.columns and here[p].notna().all():
                ax.scatter(here[p], here[column], marker="*", s=70, color="tab:red", edgecolor="k", lw=0.4,
                           zorder=3, label="AMECRC models (reconstructed)")
                for _, h in here.iterrows():
                    ax.annotate(h["label"], (h[p], h[column]), fontsize=6, xytext=(2, 2), textcoords="offset points")
            if i == rows - 1:
                ax.set_xlabel(LABELS[p])
            if j == 0:
                ax.set_ylabel(LABELS[column], fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
            if i == 0 and others:
                ax.set_title(f"colour: {SHORT[colour_by]} {lo:.3g} (dark) - {hi:.3g} (light)", fontsize=7)
    if len(here):
        axes[0, 0].legend(fontsize=6, loc="best")
    fig.suptitle(f"Fn = {fn:.3f}", fontsize=9)
    fig.tight_layout()
    return fig


def regression_rows(summary: pd.DataFrame, fn: float, parameters: Sequence[str]) -> list[list[str]]:
    """Table rows: quantity, formula, terms, R^2, RMS and max residual, CV RMSE, n."""
    data = summary[np.isclose(summary["fn"], fn)]
    rows = []
    for q in PEAK_QUANTITIES:
        column = f"{q}_peak"
        if len(data) < 3:
            rows.append([LABELS[column], "too few variants for a regression", "", "", "", "", "", str(len(data))])
            continue
        fit = fit_peak_regression(data[list(parameters)].to_numpy(), data[column].to_numpy(), parameters)
        rows.append([LABELS[column], fit.formula([SHORT[p] for p in parameters]), str(len(fit.terms)),
                     f"{fit.r2:.4f}", f"{fit.rms_residual:.3g}", f"{fit.max_residual:.3g}", f"{fit.cv_rmse:.3g}",
                     str(fit.n)])
    return rows


def series_regressions(config: Mapping[str, Any], name: str, summary: pd.DataFrame) -> list[dict[str, Any]]:
    """Series ``name``'s regression tables, one per Fn of its ``froude`` (none when no parameter
    varies): ``[{"fn": "0.285", "rows": regression_rows(...)}, ...]``, as :func:`series_sections` shows
    them; rule figures_series writes them (JSON) so that report_html need not fit them."""
    parameters = _parameters(summary) if len(summary) else []
    return [{"fn": f"{float(fn):.3f}", "rows": regression_rows(summary, float(fn), parameters)}
            for fn in (config["series"][name]["froude"] if parameters else ())]


def series_sections(config: Mapping[str, Any], summaries: Mapping[str, pd.DataFrame],
                    unrealisable: Mapping[str, pd.DataFrame], amecrc: pd.DataFrame | None,
                    charts: Mapping[str, Any] | None = None,
                    regressions: Mapping[str, Sequence[Mapping[str, Any]]] | None = None) -> list[dict[str, Any]]:
    """The template data of every series: title, counts, charts, regressions, unrealisable list.

    Parameters
    ----------
    config : the pipeline config (its ``series:`` block)
    summaries : series name -> ``results/series/<name>/summary.csv``
    unrealisable : series name -> ``results/series/<name>/unrealisable.csv``
    amecrc : :func:`amecrc_points` (unused with ``charts``)
    charts : series name -> the directory where rule figures_series saved its charts
        (:func:`write_series_charts`), embedded as they are; None draws them here
    regressions : series name -> its :func:`series_regressions` (rule figures_series); None fits them here
    """
    sections = []
    for name, entry in (config.get("series") or {}).items():
        summary, bad = summaries[name], unrealisable.get(name, pd.DataFrame())
        parameters = _parameters(summary) if len(summary) else []
        figures = []
        for k, fn in enumerate(entry["froude"]):
            if not parameters:
                continue
            if charts is None:
                src = _data_uri(design_chart(summary, float(fn), parameters, amecrc))
            else:
                from .html import svg_data_uri

                src = svg_data_uri(Path(charts[name]) / chart_file(float(fn)))
            caption = (f"Series {entry.get('title') or name}, Fn {float(fn):.3f}: peak responses over the wave-frequency "
                       f"range {entry['frequency_hz'][0]:g}-{entry['frequency_hz'][1]:g} Hz against each parameter "
                       "(points: variants; lines join variants sharing the other parameters). Red stars: the "
                       "AMECRC models, whose hulls are reconstructed from their principal particulars, not the "
                       "tank models' lines.")
            figures.append({"number": f"D{len(sections) + 1}.{k + 1}", "caption": caption, "src": src,
                            "anchor": f"figure-series-{name}-{k + 1}", "kind": "series"})
        diag = (summary["diagnostics"].fillna("").str.split(";").explode().loc[lambda s: s != ""].value_counts()
                if len(summary) and "diagnostics" in summary else pd.Series(dtype=int))
        variants = summary["variant"].nunique() if len(summary) else 0
        reference = (config.get("seastate") or {}).get("reference")
        significant = ""
        if reference and len(summary) and "heave_significant_m" in summary:
            full = entry.get("full_scale_length_m")
            significant = (f"Hs {float(reference['hs_m']):g} m, Tp {float(reference['tp_s']):g} s "
                           f"({(config.get('seastate') or {}).get('spectrum', 'jonswap')}), each variant Froude-scaled "
                           + (f"to L = {float(full):g} m" if full is not None else "not scaled (model scale)"))
        sections.append({
            "name": name, "title": entry.get("title") or name, "form": entry["form"],
            "form_text": ("AMECRC-like form reconstructed from principal particulars (seakeeping.geometry.hullforms)"
                          if entry["form"] == "amecrc" else "Wigley analytic surface (Journee 1992)"),
            "length": entry["length"], "froude": ", ".join(f"{float(f):.3f}" for f in entry["froude"]),
            "variants": variants, "unrealisable_count": len(bad),
            "unrealisable": [[str(r["variant"]), str(r["reason"])] for _, r in bad.head(20).iterrows()],
            "parameters": ", ".join(SHORT[p] for p in parameters),
            "figures": figures, "regressions": (series_regressions(config, name, summary) if regressions is None
                            else list(regressions[name])),
            "significant": significant,
            "diagnostics": [[k, int(v)] for k, v in diag.items()],
            "criterion": (f"monomials of the parameters up to total degree {MAX_DEGREE}, added one at a time "
                          f"(forward selection) while the {FOLDS}-fold cross-validated RMSE falls by at least "
                          f"{100 * MIN_GAIN:g} %; least squares on all points"),
        })
    return sections
