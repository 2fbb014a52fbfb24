"""The report's figures as deterministic SVG: RAOs with tank data, body plans, Lewis fits.

Matplotlib with the Agg backend (no display). SVG choices, for reproducible, small and fast
files: ``svg.fonttype = "none"`` (text stays text, in DejaVu Sans: half the size of glyph outlines,
selectable and searchable in the HTML and the PDF, and WeasyPrint draws the 90 figures of the full
report three times faster than with ``"path"``); ``svg.hashsalt`` fixed and no date in the
metadata, so equal inputs give byte-equal files.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from pathlib import Path

from typing import TYPE_CHECKING, Any

import numpy as np

from seakeeping.tools.files import atomic_write
from seakeeping.conventions.waves import PLOT_AXES, from_omega, to_omega
from seakeeping.validation.metrics import computed_column

if TYPE_CHECKING:
    import pandas as pd

    from seakeeping.validation.experiments import Experiment

logger = logging.getLogger(__name__)

#: Matplotlib settings applied to every figure of the report.
STYLE = {
    "svg.fonttype": "none",
    "svg.hashsalt": "seakeeping-report",
    "font.family": "DejaVu Sans",
    "font.size": 9.0,
    "axes.grid": True,
    "grid.linewidth": 0.4,
    "grid.alpha": 0.5,
    "lines.linewidth": 1.4,
    "legend.fontsize": 8.0,
    "legend.frameon": False,
    "figure.dpi": 100.0,
}

#: Y-axis label of each quantity: the project's normalisation (docs/conventions.md) and unit.
#: Plain Unicode, not mathtext: mathtext splits a label into ~20 SVG <tspan>s, which made
#: WeasyPrint draw an RAO figure 40 % slower (0.043 vs 0.031 s; 78 of them in the report's PDF).
QUANTITY_LABELS = {
    "heave": "Heave RAO |η₃|/ζₐ [-]",
    "pitch": "Pitch RAO |η₅|/(k ζₐ) [-]",
    "accel": "Vertical acceleration at CG a L/(g ζₐ) [-]",
}

#: X-axis label of each plot axis (config ``report.x_axis``), with its unit.
AXIS_LABELS = {
    "frequency_hz": "Wave frequency f [Hz]",
    "omega_sqrt_L_over_g": "Non-dimensional wave frequency ω√(L/g) [-]",
    "wavelength_over_L": "Wave length over hull length λ/L [-]",
}

#: Short names of the quantities for captions, as the seed paper words them.
QUANTITY_NAMES = {
    "heave": "Heave RAO",
    "pitch": "Pitch RAO",
    "accel": "Non-dimensional vertical acceleration",
}

_MARKERS = ("o", "s", "^", "D", "v")


def _pyplot():
    """matplotlib.pyplot with the Agg backend, imported on first use: the report's HTML and PDF
    jobs import this module for its names and captions only and need not pay ~0.35 s for it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt
_SIZE = (5.6, 3.4)  # [in]


def figure_pdf_path(svg_path) -> Path:
    """The PDF :func:`save_svg` writes next to the SVG ``svg_path``: same name, suffix ``.pdf``."""
    return Path(svg_path).with_suffix(".pdf")


def _tight_bbox(fig):
    """The ``bbox_inches="tight"`` box of ``fig`` [in], padded as savefig pads it, computed once:
    both formats then draw the figure once each (``"tight"`` made each savefig lay it out twice).

    No draw without output first (as ``savefig`` does before measuring) unless a real layout engine
    (constrained) lays the figure out in draw: ``get_tightbbox`` updates the ticks, label positions,
    aspect and legend placement itself, and without the dry draw all 264 SVG and PDF files of the
    shipped pipeline came out byte-equal (benchmarks/bench_figures.py), for one draw of three less."""
    plt = _pyplot()
    with plt.rc_context(STYLE):
        from matplotlib.layout_engine import PlaceHolderLayoutEngine

        engine = fig.get_layout_engine()
        if not (engine is None or isinstance(engine, PlaceHolderLayoutEngine)):
            fig.draw_without_rendering()  # a real layout engine (constrained) lays the figure out in draw
        return fig.get_tightbbox(fig.canvas.get_renderer()).padded(plt.rcParams["savefig.pad_inches"])


def _drop_placeholder_layout(fig) -> None:
    """Forget the do-nothing layout engine ``fig.tight_layout()`` leaves on ``fig``, once its tight box
    is known (:func:`_tight_bbox`): with any layout engine set, each ``savefig`` lays the figure out
    once more (a draw without output, and for the PDF a second PDF file opened) before drawing it;
    that placeholder lays nothing out, so the files are the same, for 2 of the 5 draws a figure cost."""
    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    if isinstance(fig.get_layout_engine(), PlaceHolderLayoutEngine):
        fig.set_layout_engine(None)


#: Matplotlib's settings for a figure's PDF: the report style, Type 3 fonts (see :func:`_savefig_pdf`).
_PDF_STYLE = {**STYLE, "pdf.fonttype": 3}


def _pdf_metadata(title: str | None = None) -> dict[str, Any]:
    """A figure PDF's metadata: no creation date (equal inputs, equal bytes), the title if any."""
    return {"CreationDate": None, **({"Title": title} if title else {})}


def _savefig_pdf(fig, target, title: str | None = None, **savefig) -> None:
    """``fig`` as a one-page vector PDF (Type 3 fonts: text stays searchable, ~19 kB per RAO figure;
    Type 42 subsetting costs 0.36 s a figure instead of 0.06 s), no date: equal inputs, equal bytes."""
    plt = _pyplot()
    with plt.rc_context(_PDF_STYLE):
        fig.savefig(target, format="pdf", metadata=_pdf_metadata(title), **{"bbox_inches": "tight", **savefig})


def save_svg(fig, path, title: str | None = None, **savefig) -> None:
    """Write ``fig`` as SVG to ``path`` and as PDF next to it (:func:`figure_pdf_path`), atomically
    (:func:`seakeeping.tools.files.atomic_write`), and close it.

    The SVG is the HTML report's figure; the PDF is the same drawing for the PDF report, which
    lays the HTML out with each figure as an empty box and stamps the figure's PDF into it
    (:func:`seakeeping.report.pdf.write_pdf`): WeasyPrint's own drawing of the SVGs took 80 % of
    that job. Every figure of the report goes through this function (or :func:`inline_svg` for
    figures drawn in the HTML job), so a new figure kind gets its PDF without further code.
    Both files come from one draw of the figure (:mod:`seakeeping.report.dualsave`: the SVG is
    byte-equal to a plain SVG ``savefig``'s), or, for a figure it cannot draw, two ``savefig`` calls.

    ``title``: the SVG's own title (its ``<title>`` metadata, shown by viewers and kept when the
    file is copied out of the report), e.g. the hull, Fn and "lines reconstructed ..." (issue 12);
    the PDF's Title too. ``savefig``: more :meth:`~matplotlib.figure.Figure.savefig` arguments
    (e.g. ``dpi`` for rasterised artists), the same for both formats (as :func:`inline_svg`).
    """
    plt = _pyplot()
    metadata = {"Date": None, **({"Title": title} if title else {})}
    try:
        bbox = _tight_bbox(fig)
        _drop_placeholder_layout(fig)

        def write(tmp: str) -> None:
            with plt.rc_context(STYLE):
                fig.savefig(tmp, format="svg", metadata=metadata, **savefig, bbox_inches=bbox)

        def write_both(svg_tmp: str) -> None:  # one draw for both files (report/dualsave.py), else two
            def write_pdf(pdf_tmp: str) -> None:
                from .dualsave import save_both

                with plt.rc_context(_PDF_STYLE):
                    if save_both(fig, svg_tmp, pdf_tmp, svg_metadata=metadata, bbox_inches=bbox, **savefig,
                                 pdf_metadata=_pdf_metadata(title)):
                        return
                write(svg_tmp)
                _savefig_pdf(fig, pdf_tmp, title, **savefig, bbox_inches=bbox)

            atomic_write(figure_pdf_path(path), write_pdf)

        atomic_write(path, write_both)
    finally:
        plt.close(fig)


#: The HTML job's own figures (:func:`inline_svg`): where their PDFs go (:func:`start_inline_pdfs`),
#: the child process writing the last one, the paths written or being written, the figures
#: whose PDFs wait for :func:`write_inline_pdfs` (no directory given yet, or no fork; or the PDF's
#: bytes where it was drawn with its SVG), and the PDFs drawn with their SVGs, by path, that it writes.
_INLINE: dict[str, Any] = {"dir": None, "child": None, "paths": [], "deferred": [], "pending": {}}


def start_inline_pdfs(directory) -> None:
    """Write the PDFs of :func:`inline_svg`'s figures into ``directory`` (created) as they are drawn.

    Where the OS can fork, a child process writes each figure's PDF while the HTML job draws the
    next figure (the job is the pipeline's serial tail: the second core is otherwise idle, and the
    PDFs of its eight figures cost as much as drawing them); :func:`write_inline_pdfs` waits for it.
    """
    try:
        _wait_inline_child()  # left over from a job that failed in this (persistent) process
    except RuntimeError:
        pass  # that job has failed already
    _INLINE.update({"dir": Path(directory), "child": None, "paths": [], "deferred": [], "pending": {}})
    _INLINE["dir"].mkdir(parents=True, exist_ok=True)


def _wait_inline_child() -> None:
    import os

    child, _INLINE["child"] = _INLINE["child"], None
    if child is not None:
        _, status = os.waitpid(child, 0)
        if os.waitstatus_to_exitcode(status) != 0:
            raise RuntimeError(f"writing a figure PDF into {_INLINE['dir']} failed in its child process "
                               "(see the log above)")


def _write_inline_pdf(fig, path: Path, options: Mapping[str, Any]) -> None:
    atomic_write(path, lambda tmp: _savefig_pdf(fig, tmp, **options))


def inline_svg(fig, **savefig) -> str:
    """``fig`` as an SVG ``data:`` URI for the HTML (figures the HTML job draws itself), closed.

    Its PDF, named by the SVG's SHA-256 (as :func:`save_svg` writes one next to each SVG file), goes
    to :func:`start_inline_pdfs`'s directory, or waits for :func:`write_inline_pdfs`.
    ``savefig``: more :meth:`~matplotlib.figure.Figure.savefig` arguments (e.g. ``dpi`` for
    rasterised artists), the same for both formats.
    """
    import base64
    import hashlib
    import io
    import os

    from .dualsave import save_both

    plt = _pyplot()
    svg, pdf = io.BytesIO(), io.BytesIO()
    try:
        # drawn as save_svg draws (one tight box without a dry draw, no placeholder layout engine, one
        # draw for SVG and PDF), so a figure embedded here and the same figure written by save_svg are
        # byte-equal, PDFs too
        options = {**savefig, "bbox_inches": _tight_bbox(fig)}
        _drop_placeholder_layout(fig)
        with plt.rc_context(_PDF_STYLE):
            teed = save_both(fig, svg, pdf, svg_metadata={"Date": None}, pdf_metadata=_pdf_metadata(), **options)
        if not teed:  # the PDF as before (below)
            svg = io.BytesIO()
            with plt.rc_context(STYLE):
                fig.savefig(svg, format="svg", metadata={"Date": None}, **options)
    except BaseException:
        plt.close(fig)
        raise
    data = svg.getvalue()
    digest = hashlib.sha256(data).hexdigest()
    folder = _INLINE["dir"]
    if teed:
        plt.close(fig)
        if folder is None:
            _INLINE["deferred"].append((digest, pdf.getvalue(), options))
        else:  # written by write_inline_pdfs, as a child's would be
            _INLINE["paths"].append(folder / f"{digest}.pdf")
            _INLINE["pending"][_INLINE["paths"][-1]] = pdf.getvalue()
    elif folder is None or not hasattr(os, "fork"):
        _INLINE["deferred"].append((digest, fig, options))
    else:
        path = folder / f"{digest}.pdf"
        _INLINE["paths"].append(path)
        _wait_inline_child()  # one child at a time: two cores
        child = os.fork()
        if child == 0:  # the child: this figure's PDF, then leave without Python's exit handlers
            try:
                _write_inline_pdf(fig, path, options)
            except BaseException:
                logger.exception("writing the figure PDF %s failed", path)
                os._exit(1)
            os._exit(0)
        _INLINE["child"] = child
        plt.close(fig)
    return "data:image/svg+xml;base64," + base64.b64encode(data).decode("ascii")


def write_inline_pdfs(directory) -> list[Path]:
    """The PDFs of :func:`inline_svg`'s figures in ``directory`` (created, also when empty) as
    ``<sha256 of the SVG>.pdf``: waits for those being written, writes those still waiting, closes
    their figures and returns the PDFs' paths."""
    plt = _pyplot()
    folder = Path(directory)
    folder.mkdir(parents=True, exist_ok=True)
    try:
        _wait_inline_child()
        paths = list(_INLINE["paths"])
        for path, data in _INLINE["pending"].items():  # drawn with their SVGs (report/dualsave.py)
            atomic_write(path, lambda tmp, data=data: Path(tmp).write_bytes(data))
        for digest, fig, options in _INLINE["deferred"]:  # fig: the PDF's bytes where drawn with the SVG
            paths.append(folder / f"{digest}.pdf")
            if isinstance(fig, bytes):
                atomic_write(paths[-1], lambda tmp, data=fig: Path(tmp).write_bytes(data))
            else:
                _write_inline_pdf(fig, paths[-1], options)
    finally:
        for _, fig, _ in _INLINE["deferred"]:
            if not isinstance(fig, bytes):
                plt.close(fig)
        _INLINE.update({"dir": None, "child": None, "paths": [], "deferred": [], "pending": {}})
    return paths


def svg_title(entry: Mapping[str, Any], hull: str, froude: float, quantity: str) -> str:
    """A figure file's own title: hull title (id), Fn, quantity and, for reconstructed lines, that warning."""
    return file_title(entry, hull, f"Fn = {froude:.3f}: {quantity} RAO")


def file_title(entry: Mapping[str, Any], hull: str, what: str) -> str:
    """``"<title> (<hull>), <what>"``, plus the reconstructed-lines warning where it applies."""
    name = entry.get("title") or hull
    warning = ("; lines RECONSTRUCTED from principal particulars, not the tank model's"
               if "reconstructed" in str(entry.get("source", "")).lower() else "")
    return f"{name} ({hull}), {what}{warning}"


#: Y-axis label of the phase panel of each quantity that has one (:func:`rao_figure`, ``phase``).
PHASE_LABELS = {"heave": "Heave phase [deg]", "pitch": "Pitch phase [deg]"}


def rao_figure_options(report: Mapping[str, Any], quantity: str) -> tuple[str, str | bool]:
    """(x axis, phase mode) of ``quantity``'s RAO figures from the ``report:`` block: ``report.rao.<quantity>``'s
    ``x_axis`` (null or absent = ``report.x_axis``) and ``phase`` (False, True or "always"; absent = False)."""
    kind = ((report.get("rao") or {}).get(quantity) or {})
    return kind.get("x_axis") or report.get("x_axis") or "frequency_hz", kind.get("phase", False)


def has_phase_panel(phase, quantity: str, experiments: Sequence[Experiment] = ()) -> bool:
    """Whether ``quantity``'s figure gets a phase panel: ``phase`` "always", or True and some tank
    file gives a phase of ``quantity``; never for a quantity without one (the acceleration)."""
    if quantity not in PHASE_LABELS or not phase:
        return False
    if phase == "always":
        return True
    return any(np.isfinite(exp.quantity(quantity)["phase_deg"].to_numpy(dtype=float)).any() for exp in experiments)


def rao_figure(raos: pd.DataFrame, quantity: str, experiments: Sequence[Experiment] = (), *,
               length: float, g: float = 9.81, x_axis: str = "frequency_hz",
               tested_range_hz: Sequence[float] | None = (0.6, 1.4), band=None, phase=False):
    """One RAO figure: the computed curve, tank data overlaid, the tested range shaded.

    Parameters
    ----------
    raos : RAO table (``docs/conventions.md``), one row per wave frequency
    quantity : ``heave``, ``pitch`` or ``accel`` (plotted as a L/(g zeta_a))
    experiments : tank data at this hull and speed (each a marker series)
    length : hull length L [m] for the non-dimensional axes
    g : acceleration of gravity [m/s^2]
    x_axis : ``frequency_hz`` [Hz], ``omega_sqrt_L_over_g`` [-] or ``wavelength_over_L`` [-]
    tested_range_hz : wave-frequency range of the tank tests [Hz], shaded; None for none
    band : the reconstruction band (:func:`seakeeping.report.reconstruction.band_of`), shaded
        behind the curve; None for none
    phase : False (default), True or "always": a phase panel under the amplitude
        (:func:`has_phase_panel`), the computed ``<quantity>_phase_deg`` and the tank files'
        ``phase_deg`` (both in the project's convention, lead on the wave crest at the CG [deg];
        the tank phases mapped by :mod:`seakeeping.validation.phases` when read)

    Returns
    -------
    matplotlib Figure
    """
    if x_axis not in PLOT_AXES:
        raise ValueError(f"x_axis must be one of {PLOT_AXES}, got {x_axis!r}")
    plt = _pyplot()
    with plt.rc_context(STYLE):
        if has_phase_panel(phase, quantity, experiments):
            fig, (ax, phase_ax) = plt.subplots(2, 1, figsize=(_SIZE[0], _SIZE[1] * 1.6), sharex=True,
                                               gridspec_kw={"height_ratios": (3, 2)})
        else:
            fig, ax = plt.subplots(figsize=_SIZE)
            phase_ax = None
        omega = raos["omega"].to_numpy(dtype=float)
        x = from_omega(omega, x_axis, length, g)
        y = raos[computed_column(raos, quantity)].to_numpy(dtype=float)
        if tested_range_hz is not None:
            ends = from_omega(to_omega(np.asarray(tested_range_hz, float), "frequency_hz", length, g),
                              x_axis, length, g)
            ax.axvspan(ends.min(), ends.max(), color="0.85", alpha=0.6, lw=0,
                       label=f"tested range {tested_range_hz[0]:g}-{tested_range_hz[1]:g} Hz")
        if band is not None:
            from seakeeping.report.reconstruction import draw_band

            draw_band(ax, band, quantity, x_axis, length, g)
        ax.plot(x, y, color="C0", label="computed (strip theory)")
        for n, exp in enumerate(experiments):
            data = exp.quantity(quantity)
            if data.empty:
                continue
            ax.plot(data[x_axis], data["value"], ls="none", marker=_MARKERS[n % len(_MARKERS)],
                    ms=4.5, mfc="none", color=f"C{n + 1}", label=f"tank: {exp.label}")
            if "suspect" in data and data["suspect"].any():  # the file's suspect column (the converter's)
                bad = data[data["suspect"].astype(bool)]
                ax.plot(bad[x_axis], bad["value"], ls="none", marker="o", ms=10, mfc="none", mew=1.2,
                        color="#b00020", label="suspect tank point (file's suspect column)")
        ax.set_xlabel(AXIS_LABELS[x_axis])
        ax.set_ylabel(QUANTITY_LABELS[quantity])
        ax.set_xlim(x.min(), x.max())
        ax.set_ylim(bottom=0.0)
        ax.legend(loc="best")
        if phase_ax is not None:
            _phase_panel(phase_ax, x, raos, quantity, experiments, x_axis)
            ax.set_xlabel("")
        fig.tight_layout()
    return fig


def _phase_curve(x, phase):
    """Phases [deg] sorted by ``x``, with NaN at the wraps, so the line does not draw the 360 deg
    jump (the RAO figures' phase panels and the forward-speed figures)."""
    order = np.argsort(x)
    x, p = np.asarray(x, float)[order], np.asarray(phase, float)[order]
    jump = np.abs(np.diff(p)) > 180
    if jump.any():
        cut = np.flatnonzero(jump) + 1
        x, p = np.insert(x, cut, np.nan), np.insert(p, cut, np.nan)
    return x, p


def _phase_panel(ax, x, raos: pd.DataFrame, quantity: str, experiments: Sequence[Experiment], x_axis: str) -> None:
    """The phase panel of :func:`rao_figure`: computed phase (line, not drawn across the wrap) and
    the tank files' phases (markers, suspect phases ringed), [deg] in (-180, 180]."""
    from seakeeping.validation.phases import wrap_deg

    ax.plot(*_phase_curve(x, wrap_deg(raos[f"{quantity}_phase_deg"].to_numpy(dtype=float))), color="C0")
    for n, exp in enumerate(experiments):
        data = exp.quantity(quantity)
        data = data[np.isfinite(data["phase_deg"].to_numpy(dtype=float))]
        if data.empty:
            continue
        ax.plot(data[x_axis], wrap_deg(data["phase_deg"]), ls="none", marker=_MARKERS[n % len(_MARKERS)],
                ms=4.5, mfc="none", color=f"C{n + 1}")
        if "phase_suspect" in data and data["phase_suspect"].astype(bool).any():
            bad = data[data["phase_suspect"].astype(bool)]
            ax.plot(bad[x_axis], wrap_deg(bad["phase_deg"]), ls="none", marker="o", ms=10, mfc="none",
                    mew=1.2, color="#b00020")
    ax.set_ylim(-180.0, 180.0)
    ax.set_yticks([-180, -90, 0, 90, 180])
    ax.set_ylabel(PHASE_LABELS[quantity])
    ax.set_xlabel(AXIS_LABELS[x_axis])


#: Body plan axes box [in]: its usual width (with the margins about the 4.2 in the report's
#: half-width panels were made for, so their text keeps its size), the least height that keeps
#: the waterline and the keel apart, and the largest width and height.
_BODYPLAN_WIDTH, _BODYPLAN_MIN_HEIGHT, _BODYPLAN_MAX = 3.3, 0.8, (4.4, 3.0)
#: Room around the axes box for the tick labels and axis labels [in] (horizontal, vertical).
_BODYPLAN_MARGINS = (0.95, 0.7)


def bodyplan_size(beam: float, draft: float) -> tuple[float, float]:
    """Figure size [in] (width, height) of a body plan of beam ``beam`` [m] and draft ``draft`` [m].

    The axes box has the sections' own aspect T/B (equal scale on y and z), 3.3 in wide; widened
    (up to 4.4 in) when that leaves it lower than 0.8 in (B/T > 4.1), narrowed when it would be
    taller than 3 in (B/T < 1.1). So the figure's height follows B/T instead of a fixed canvas
    whose unused part only the tight bounding box hid: AMECRC #01 (B/T = 4) 4.25 x 1.5 in,
    Wigley III (B/T = 1.6) 4.25 x 2.76 in.
    """
    if not (beam > 0.0 and draft > 0.0):
        raise ValueError(f"body plan needs a positive beam and draft, got B = {beam} m, T = {draft} m")
    ratio = draft / beam
    width = _BODYPLAN_WIDTH
    if width * ratio < _BODYPLAN_MIN_HEIGHT:
        width = min(_BODYPLAN_MIN_HEIGHT / ratio, _BODYPLAN_MAX[0])
    if width * ratio > _BODYPLAN_MAX[1]:
        width = _BODYPLAN_MAX[1] / ratio
    return width + _BODYPLAN_MARGINS[0], width * ratio + _BODYPLAN_MARGINS[1]


def bodyplan_figure(sections, *, every: int = 2):
    """Body plan: forebody sections right, afterbody left, as in the seed paper's Figure 2.

    Drawn at true aspect (equal scale on y and z, as a naval architect reads a body plan); the
    figure's size follows the hull's B/T (:func:`bodyplan_size`) so shallow hulls stay legible.

    Parameters
    ----------
    sections : :class:`seakeeping.geometry.Sections` (1 = bow ... n = stern)
    every : draw every ``every``-th section (and always the first and last) [-]
    """
    n = sections.number.size
    numbers = sorted({1, n, *range(1, n + 1, every)})
    mid = 0.5 * (sections.x.max() + sections.x.min())
    plt = _pyplot()
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=bodyplan_size(float(sections.beam.max()), float(sections.design_draft)))
        for i in numbers:
            z, y = sections.half_breadth_curve(i)
            side = 1.0 if sections.x[i - 1] >= mid else -1.0
            ax.plot(side * y, z, color="C0" if side > 0 else "C3", lw=0.8)
        ax.axhline(sections.design_draft, color="0.4", lw=0.6, ls="--")
        ax.axvline(0.0, color="0.4", lw=0.6)
        ax.set_aspect("equal", adjustable="box")
        # at most 5 labelled ticks across the beam: a narrow plan has no room for more
        from matplotlib.ticker import MaxNLocator  # matplotlib is imported lazily (see _pyplot)

        ax.xaxis.set_major_locator(MaxNLocator(nbins=4, symmetric=True))
        ax.set_xlabel("half-breadth y [m] (left: aft, right: fore)")
        ax.set_ylabel("z above base [m]")
        fig.tight_layout()
    return fig


def figure3_sections(n: int) -> tuple[int, ...]:
    """The sections of the seed paper's Figure 3 (20 and 30 of 41) in a hull cut into ``n``.

    Scaled by position along the hull, 1 + floor((i - 1) (n - 1) / 40 + 1/2) (halves round up):
    the identity for n = 41, sections 6 and 8 for n = 11.
    """
    return tuple(sorted({1 + int(np.floor((i - 1) * (n - 1) / 40 + 0.5)) for i in (20, 30)}))


def lewis_fit_figure(sections, numbers: Sequence[int] = (20, 30)):
    """Offsets of sections ``numbers`` and their Lewis forms, as in the seed paper's Figure 3.

    The Lewis form (``seakeeping.sectional.lewis``) is fitted to each section's waterline beam,
    sectional draft and area; its contour is drawn from the design waterline downwards.

    Parameters
    ----------
    sections : :class:`seakeeping.geometry.Sections`
    numbers : section numbers (1 = bow) to draw; those beyond the last section are skipped
    """
    from seakeeping.sectional import lewis, lewis_contour

    n = sections.number.size
    chosen = [int(i) for i in numbers if 1 <= int(i) <= n]
    index = np.array(chosen, dtype=int) - 1
    form = lewis(sections.beam[index], sections.draft[index], sections.area[index])
    y_lewis, z_lewis = (np.atleast_2d(np.asarray(a, dtype=float)) for a in lewis_contour(form))
    plt = _pyplot()
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, len(chosen), figsize=(2.8 * len(chosen), 2.8), sharey=True,
                                 squeeze=False)
        for k, (ax, i) in enumerate(zip(axes[0], chosen)):
            z, y = sections.half_breadth_curve(i)
            ax.plot(y, z, "o", ms=3, mfc="none", color="C1", label="offsets")
            ax.plot(y_lewis[k], sections.design_draft - z_lewis[k], color="C0", label="Lewis form")
            ax.axhline(sections.design_draft, color="0.4", lw=0.6, ls="--")
            ax.set_title(f"section {i}", fontsize=9)
            ax.set_aspect("equal")
            ax.set_xlabel("y [m]")
        axes[0][0].set_ylabel("z above base [m]")
        fig.tight_layout()
        # below the panels, never over the section curves (issue 12: it hid the bilge of section 20)
        handles, labels = axes[0][0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=len(labels), frameon=False)
    return fig


#: Panels of the sectional validation figure: quantity of the Vugts file and its y-axis label.
SECTIONAL_LABELS = {
    "a33_nd": "Added mass a₃₃/(ρA) [-]",
    "b33_nd": "Damping b₃₃/(ρA)·√(R/g) [-]",
}


def sectional_validation_figure(reference: pd.DataFrame, *, terms: int = 7, omega_nd_max: float = 2.0):
    """Heave added mass and damping of a semicircle against Vugts (1968): the sectional layer's check.

    Two panels, a33/(rho A) and b33/(rho A) sqrt(R/g) against omega sqrt(R/g) (A = pi R^2/2):
    Lewis + Ursell–Tasai (:func:`seakeeping.validation.reference.semicircle_heave`) as a line,
    Vugts' theory curve dashed and his measurements as markers. Each panel states the largest
    deviation from the theory curve and the RMS and largest deviation from the measurements, in
    % of full scale over :data:`~seakeeping.validation.reference.COMPARISON_RANGES`.

    Parameters
    ----------
    reference : :func:`seakeeping.validation.reference.read_vugts1968`'s table
    terms : Ursell–Tasai multipole terms M (config ``terms``)
    omega_nd_max : right end of the omega sqrt(R/g) axis [-]

    Returns
    -------
    matplotlib Figure

    References
    ----------
    Vugts, J.H. (1968) Int. Shipbuilding Progress 15(167), 251-276.
    """
    from seakeeping.validation.reference import semicircle_heave, vugts_deviation

    # from 0.1: in 2-D a33 grows like -ln(omega) as omega -> 0 (a33/(rho A) = 3.3 at 0.1)
    computed = semicircle_heave(np.linspace(0.1, omega_nd_max, 191), terms=terms)
    plt = _pyplot()
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, 2, figsize=(7.2, 3.0))
        for ax, (quantity, label) in zip(axes, SECTIONAL_LABELS.items()):
            rows = reference[reference["quantity"] == quantity]
            theory = rows[rows["kind"] == "theory_curve_in_Vugts_paper"].sort_values("omega_nd")
            measured = rows[rows["kind"] == "experiment"]
            ax.plot(computed["omega_nd"], computed[quantity], color="C0",
                    label=f"Lewis + Ursell–Tasai, M = {terms}")
            ax.plot(theory["omega_nd"], theory["value"], color="0.2", ls="--", lw=1.0,
                    label="Vugts (1968), theory")
            ax.plot(measured["omega_nd"], measured["value"], ls="none", marker="o", ms=4.0,
                    mfc="none", color="C1", label="Vugts (1968), measured")
            on_theory = vugts_deviation(reference, quantity, "theory_curve_in_Vugts_paper", terms=terms)
            on_measured = vugts_deviation(reference, quantity, "experiment", terms=terms)
            ax.text(0.97, 0.97,
                    f"vs theory ({on_theory.low:g}–{on_theory.high:g}): max {100 * on_theory.max_over_full_scale:.1f} %\n"
                    f"vs measured ({on_measured.low:g}–{on_measured.high:g}): RMS "
                    f"{100 * on_measured.rms_over_full_scale:.1f} %, max {100 * on_measured.max_over_full_scale:.1f} %\n"
                    "of full scale", transform=ax.transAxes, ha="right", va="top", fontsize=7.0)
            ax.set_xlabel("Non-dimensional frequency ω√(R/g) [-]")
            ax.set_ylabel(label)
            ax.set_xlim(0.0, omega_nd_max)
            ax.set_ylim(0.0, 1.3 * float(rows["value"].max()) if quantity == "b33_nd" else 2.6)
        # below the deviations, where the added mass panel is empty (the damping points fill the other)
        axes[0].legend(loc="upper right", bbox_to_anchor=(1.0, 0.82))
        fig.tight_layout()
    return fig
