"""One draw of a Matplotlib figure for both of its files: the SVG (HTML report) and the PDF (PDF report).

:func:`seakeeping.report.figures.save_svg` wrote every figure twice, ``savefig`` as SVG then as PDF:
about half of each ``savefig`` is Matplotlib's artist-side work (ticks, text layout, transforms),
the same for both formats, and the pipeline's figures spent ~8 s of CPU doing it twice. Here the
figure is drawn once, by an SVG ``savefig`` whose canvas (:class:`FigureCanvas`, passed as
``backend="module://seakeeping.report.dualsave"``) hands ``Figure.draw`` a renderer that forwards
every drawing call to both a ``RendererSVG`` and a ``RendererPdf`` (:class:`_TeeRenderer`), set up
as Matplotlib's ``print_svg`` and ``print_pdf`` set them up, inside one ``MixedModeRenderer``
(rasterised artists are rendered once by Agg and the image goes to both).

- The SVG is byte-equal to a plain ``fig.savefig(format="svg", bbox_inches=<Bbox>)``: the SVG
  renderer gets the same calls in the same order, and every question an artist asks the renderer
  (text metrics, canvas size, ``flipy``, image magnification) is answered by the SVG renderer.
- The PDF therefore is laid out with the SVG renderer's text metrics (``TextToPath`` at 100 pt,
  scaled; the PDF renderer measures FreeType at the font size, each glyph's advance rounded to
  1/64 px): right-aligned and centred text, and a legend's handles beside its longest entry,
  may sit up to ~0.2 pt from where a plain PDF ``savefig`` puts them (0.175 pt = 0.24 px at 100 dpi
  at most in the shipped pipeline's 136 figures). Mathtext's two metrics differ by up to ~1 pt,
  so a figure with mathtext is not drawn by the tee. ``Text.draw`` flips ``y`` for a renderer
  whose ``flipy()`` is true (the SVG one), so :meth:`_TeeRenderer.draw_text` flips it back for
  the PDF.
- Whatever the tee does not forward (an attribute of a renderer or graphics context it does not
  know, mathtext, ``draw_tex``, an agg filter, an iterator argument that one backend would exhaust for the
  other), a path effect, a layout engine, a Matplotlib version other than :data:`MIRRORED`, or any
  exception while drawing makes :func:`save_both`
  return False: the caller then writes both files with two plain ``savefig`` calls, as before.

References: Matplotlib 3.11 ``backend_bases.FigureCanvasBase.print_figure``,
``backend_svg.FigureCanvasSVG.print_svg``, ``backend_pdf.FigureCanvasPdf.print_pdf``,
``backend_mixed.MixedModeRenderer``.
"""

from __future__ import annotations

import codecs
import logging
from collections.abc import Iterator, Mapping
from typing import Any

import matplotlib as mpl
from matplotlib import cbook
from matplotlib.font_manager import fontManager
from matplotlib.backends.backend_mixed import MixedModeRenderer
from matplotlib.backends.backend_pdf import PdfFile, RendererPdf
from matplotlib.backends.backend_svg import FigureCanvasSVG, RendererSVG

logger = logging.getLogger(__name__)

#: The Matplotlib (major, minor) versions whose print_svg / print_pdf set-up :class:`FigureCanvas`
#: mirrors and tests/test_dualsave.py has checked (SVG byte-equal to a plain savefig's); any other
#: version gets two plain savefig calls.
MIRRORED = ((3, 11),)

#: ``savefig(backend=...)`` naming this module: its :class:`FigureCanvas` draws both files.
BACKEND = "module://seakeeping.report.dualsave"

#: Drawing calls forwarded to both renderers, each with its own graphics context (first argument).
_DRAW_CALLS = ("draw_path", "draw_markers", "draw_path_collection", "draw_quad_mesh",
               "draw_gouraud_triangles", "draw_image")
#: Questions answered by the SVG renderer for both: the SVG must come out as a plain SVG savefig's.
#: (The PDF renderer's answers are the same except flipy, handled in draw_text, and the text
#: metrics, which lay the PDF out as the SVG.)
_QUERIES = ("flipy", "get_canvas_width_height", "points_to_pixels", "option_image_nocomposite",
            "option_scale_image", "get_image_magnification")
#: Attributes the SVG renderer lacks and the PDF renderer has, whose absence is right for both:
#: ``_get_font_height_metrics`` is (None, None, None) in the PDF renderer unless pdf.use14corefonts
#: (checked in :func:`save_both`), which is what ``Text`` computes itself without it.
_ABSENT_FOR_BOTH = frozenset({"_get_font_height_metrics"})


#: Plain text metrics of the SVG renderer [pt] by (string, font files, size [pt], font rcParams) (_TeeRenderer).
_TEXT_METRICS: dict[tuple, tuple[float, float, float]] = {}


class _Unsupported(Exception):
    """The tee was asked for something it does not forward (the names, in the message)."""


class _TeeGC:
    """A graphics context forwarding every setter (and ``restore``) to the SVG and the PDF
    renderer's own graphics contexts; getters answer from the SVG one (both have the same state)."""

    def __init__(self, tee: _TeeRenderer, svg, pdf):
        self._tee, self.svg, self.pdf = tee, svg, pdf

    def copy_properties(self, other) -> None:
        if not isinstance(other, _TeeGC):
            self._tee.unsupported.append(f"gc.copy_properties({type(other).__name__})")
            raise AttributeError("copy_properties of a foreign graphics context")
        self.svg.copy_properties(other.svg)
        self.pdf.copy_properties(other.pdf)

    def __getattr__(self, name: str):
        if name.startswith("set_") or name == "restore":
            svg, pdf = getattr(self.svg, name), getattr(self.pdf, name)

            def both(*args, **kwargs):
                svg(*args, **kwargs)
                pdf(*args, **kwargs)

            return both
        if name.startswith("get_"):
            return getattr(self.svg, name)
        if name.startswith("__"):
            raise AttributeError(name)
        self._tee.unsupported.append(f"gc.{name}")
        raise AttributeError(f"{type(self).__name__} does not forward {name!r}")


class _TeeRenderer:
    """The vector renderer of one ``Figure.draw`` for two files: see the module docstring."""

    _raster_depth = 0  # read by Artist.draw's rasterisation wrapper, as on a RendererBase
    _rasterizing = False

    def __init__(self, svg: RendererSVG, pdf: RendererPdf):
        self.svg, self.pdf = svg, pdf
        self.unsupported: list[str] = []

    def new_gc(self) -> _TeeGC:
        return _TeeGC(self, self.svg.new_gc(), self.pdf.new_gc())

    def open_group(self, s, gid=None) -> None:
        self.svg.open_group(s, gid=gid)
        self.pdf.open_group(s, gid=gid)

    def close_group(self, s) -> None:
        self.svg.close_group(s)
        self.pdf.close_group(s)

    def get_text_width_height_descent(self, s, prop, ismath):
        """The SVG renderer's text metrics [pt]; mathtext (or TeX) is recorded as not supported: its two
        metrics differ by up to ~1 pt (a ``$10^{-1}$`` tick label measured 0.85 pt wider in the PDF renderer),
        which would move the PDF's labels by more than a pixel at 100 dpi."""
        if ismath:
            self.unsupported.append("mathtext")
            return self.svg.get_text_width_height_descent(s, prop, ismath)
        # TextToPath's metrics of plain text depend on the string, the font files, the size and the
        # rcParams font_manager.get_font reads only: kept across figures (Matplotlib's own cache is
        # per renderer, i.e. per file), same numbers
        key = (s, tuple(fontManager._find_fonts_by_props(prop)), prop.get_size_in_points(),
               *(mpl.rcParams[k] for k in ("text.kerning_factor", "font.enable_last_resort", "text.hinting_factor")))
        metrics = _TEXT_METRICS.get(key)
        if metrics is None:
            if len(_TEXT_METRICS) >= 20_000:  # a bound for a long-lived worker process
                _TEXT_METRICS.clear()
            metrics = _TEXT_METRICS[key] = self.svg.get_text_width_height_descent(s, prop, ismath)
        return metrics

    def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None) -> None:
        self._check_args(gc, ())
        self.svg.draw_text(gc.svg, x, y, s, prop, angle, ismath=ismath, mtext=mtext)
        # Text.draw gave y from the top (the SVG renderer's flipy); the PDF renderer's is from the bottom
        self.pdf.draw_text(gc.pdf, x, self.svg.height - y, s, prop, angle, ismath=ismath, mtext=mtext)

    def _check_args(self, gc, args) -> None:
        if not isinstance(gc, _TeeGC):
            self.unsupported.append(f"a {type(gc).__name__} graphics context")
            raise _Unsupported(self.unsupported[-1])
        if any(isinstance(arg, Iterator) for arg in args):
            self.unsupported.append("an iterator argument")  # the first renderer would exhaust it
            raise _Unsupported(self.unsupported[-1])

    def __getattr__(self, name: str):
        if name in _QUERIES:
            return getattr(self.svg, name)
        if name.startswith("__") or name in _ABSENT_FOR_BOTH or not (
                hasattr(self.svg, name) or hasattr(self.pdf, name)):
            raise AttributeError(name)  # as either renderer would
        self.unsupported.append(name)
        raise AttributeError(f"{type(self).__name__} does not forward {name!r}")


def _forward(name: str):
    def method(self: _TeeRenderer, gc, *args, **kwargs):
        self._check_args(gc, (*args, *kwargs.values()))
        getattr(self.svg, name)(gc.svg, *args, **kwargs)
        getattr(self.pdf, name)(gc.pdf, *args, **kwargs)

    method.__name__ = name
    return method


for _name in _DRAW_CALLS:
    setattr(_TeeRenderer, _name, _forward(_name))


class FigureCanvas(FigureCanvasSVG):
    """The SVG canvas whose ``print_svg`` also writes the PDF ``pdf_target`` from the same draw."""

    def print_svg(self, filename, *, bbox_inches_restore=None, metadata=None, pdf_target=None,
                  pdf_metadata=None, **_print_figure_options):
        if pdf_target is None:  # e.g. print_figure's layout draw: a plain SVG canvas
            return super().print_svg(filename, bbox_inches_restore=bbox_inches_restore, metadata=metadata)
        # as FigureCanvasSVG.print_svg and FigureCanvasPdf.print_pdf (matplotlib 3.11) set up their renderers
        with cbook.open_file_cm(filename, "w", encoding="utf-8") as fh:
            if not cbook.file_requires_unicode(fh):
                fh = codecs.getwriter("utf-8")(fh)
            dpi = self.figure.dpi
            self.figure.dpi = 72
            width, height = self.figure.get_size_inches()
            svg = RendererSVG(width * 72, height * 72, fh, image_dpi=dpi, metadata=metadata)
            file = PdfFile(pdf_target, metadata=pdf_metadata)
            try:
                file.newPage(width, height)
                tee = _TeeRenderer(svg, RendererPdf(file, dpi, height, width))
                renderer = MixedModeRenderer(self.figure, width, height, dpi, tee,
                                             bbox_inches_restore=bbox_inches_restore)
                try:
                    self.figure.draw(renderer)
                except Exception as error:
                    raise _Unsupported(f"drawing failed: {error!r} (also asked for {tee.unsupported})") from error
                if tee.unsupported:
                    raise _Unsupported(", ".join(dict.fromkeys(tee.unsupported)))
                svg.finalize()
                tee.pdf.finalize()
                file.finalize()
            finally:
                file.close()


def save_both(fig, svg_target, pdf_target, *, svg_metadata: Mapping[str, Any] | None = None,
              pdf_metadata: Mapping[str, Any] | None = None, **savefig) -> bool:
    """Draw ``fig`` once into the SVG file ``svg_target`` and the PDF file ``pdf_target`` (paths).

    ``savefig``: more :meth:`~matplotlib.figure.Figure.savefig` arguments for both (``bbox_inches``
    must be a box, not "tight", e.g. ``dpi``). The caller sets the rcParams (style, pdf.fonttype).
    Returns True when both files are written; False (logged at debug level) when this figure is
    one the tee does not handle (see the module docstring): the files' contents are then
    undefined and the caller writes them with two plain ``savefig`` calls.
    """
    reason = None
    if tuple(mpl.__version_info__[:2]) not in MIRRORED:
        reason = f"matplotlib {mpl.__version__}: its renderers' set-up is not the one mirrored here"
    elif fig.get_layout_engine() is not None:
        reason = "a layout engine lays the figure out in savefig's extra draw"
    elif savefig.get("bbox_inches") == "tight":
        reason = 'bbox_inches="tight" lays the figure out in savefig\'s extra draw'
    elif mpl.rcParams["pdf.use14corefonts"]:
        reason = "pdf.use14corefonts: the PDF renderer measures text itself"
    elif mpl.rcParams["path.effects"] or any(artist.get_path_effects() for artist in fig.findobj()):
        reason = "path effects"
    if reason is None:
        try:
            fig.savefig(svg_target, format="svg", backend=BACKEND, metadata=svg_metadata,
                        pdf_target=pdf_target, pdf_metadata=pdf_metadata, **savefig)
            return True
        except _Unsupported as error:
            reason = str(error)
    logger.debug("figure %s: one draw for SVG and PDF not possible (%s); two savefig calls", svg_target, reason)
    return False
