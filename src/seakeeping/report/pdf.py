"""The report's PDF: its self-contained HTML laid out by WeasyPrint, the figures stamped in as vector PDF.

WeasyPrint drawing the report's ~130 inline SVG figures was 80 % of the PDF job (its SVG code
cascades matplotlib's style attributes, parses every path and sets every label with Pango: 25 of
36 s under the profiler). The figure jobs write each figure's PDF next to its SVG
(:func:`seakeeping.report.figures.save_svg`; the HTML job's own figures by
:func:`~seakeeping.report.figures.write_inline_pdfs`), so :func:`write_pdf`

1. finds, for every ``<img src="data:image/svg+xml;base64,...">`` of the HTML, the figure PDF
   drawn with it (matched by the SHA-256 of the SVG's bytes, so a stale or foreign PDF is never
   used) and swaps the SVG for an empty one of the same intrinsic size (width, height, viewBox):
   the layout is exactly that of the full HTML;
2. lets WeasyPrint lay the document out and write it: text, tables (rows kept whole), the
   contents' links and the bookmarks, the figures' empty boxes; it notes where each box landed
   (page and rectangle, from WeasyPrint's box tree);
3. stamps each figure's PDF page into its box as a Form XObject with pypdf (scale + translate;
   the figure's own content stream is copied, not re-parsed), so the figures stay vector and
   their text (axis labels, legends) stays searchable.

A figure without a matching PDF (an HTML from another run, a figure kind that does not write
one) is drawn by WeasyPrint from its SVG as before; so is every figure when WeasyPrint's box tree
is not what this module expects (logged), so the PDF is always complete.

Apart from :mod:`seakeeping.report.html` so that the PDF job imports WeasyPrint and pypdf, not
pandas, Jinja2 and Matplotlib as well (~0.5 s of start-up on the pipeline's last, serial job).
"""

from __future__ import annotations

import base64
import hashlib
import io
import logging
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from seakeeping.tools.files import write_bytes

logger = logging.getLogger(__name__)

#: An inline SVG figure of the report's HTML: group 1 the attributes before ``src``, group 2 the base64.
_IMG = re.compile(r'<img\b([^>]*?)\ssrc="data:image/svg\+xml;base64,([^"]*)"')
_SVG_ROOT = re.compile(rb"<svg\b[^>]*>", re.S)
_SVG_ATTR = re.compile(rb'\s(width|height|viewBox)="([^"]*)"')
_DIGEST = re.compile(r"[0-9a-f]{64}")
#: The attribute that marks a figure's empty box for step 2.
_MARK = "data-pdf-figure"
#: CSS px -> PDF pt (WeasyPrint's 96 px per inch on PDF's 72 pt per inch).
_PT_PER_PX = 0.75


@dataclass(frozen=True)
class Placement:
    """Where a figure's box landed: page index (0-based) and content rectangle [CSS px] from the page's top left."""

    page: int
    x: float
    y: float
    width: float
    height: float


def figure_pdfs(paths: Iterable) -> dict[str, Path]:
    """``{SHA-256 of a figure's SVG: the figure's PDF}`` for the figure PDFs ``paths``.

    Each path is a PDF written by :func:`~seakeeping.report.figures.save_svg` (its SVG beside it,
    same name), one of :func:`~seakeeping.report.figures.write_inline_pdfs` (named by that hash),
    or a directory holding either kind (searched recursively). PDFs that are neither are skipped (logged).
    """
    found: dict[str, Path] = {}
    for path in map(Path, paths):
        for pdf in sorted(path.rglob("*.pdf")) if path.is_dir() else [path]:
            svg = pdf.with_suffix(".svg")
            if svg.is_file():
                found[hashlib.sha256(svg.read_bytes()).hexdigest()] = pdf
            elif _DIGEST.fullmatch(pdf.stem) and pdf.is_file():
                found[pdf.stem] = pdf
            else:
                logger.info("%s: no SVG beside it and not named by one's hash; not used", pdf)
    return found


def _placeholder(svg: bytes) -> str | None:
    """An empty SVG with ``svg``'s intrinsic size (its root's width, height, viewBox), base64; None
    when the root lacks width or height (the box could then differ from the figure's)."""
    root = _SVG_ROOT.search(svg[:4096])
    attrs = dict(_SVG_ATTR.findall(root.group(0))) if root else {}
    if b"width" not in attrs or b"height" not in attrs:
        return None
    text = b"".join(b' %s="%s"' % item for item in sorted(attrs.items()))
    return base64.b64encode(b'<svg xmlns="http://www.w3.org/2000/svg"%s/>' % text).decode("ascii")


def swap_figures(html: str, pdfs: dict[str, Path]) -> tuple[str, list[Path]]:
    """``html`` with every inline SVG figure that has a PDF in ``pdfs`` replaced by an empty SVG of
    its size marked ``data-pdf-figure="<n>"``, and the PDFs in order of ``n``."""
    order: list[Path] = []

    def swap(match: re.Match) -> str:
        svg = base64.b64decode(match.group(2))
        pdf = pdfs.get(hashlib.sha256(svg).hexdigest())
        empty = _placeholder(svg) if pdf is not None else None
        if empty is None:
            return match.group(0)  # WeasyPrint draws this one from its SVG
        order.append(pdf)
        return f'<img{match.group(1)} {_MARK}="{len(order) - 1}" src="data:image/svg+xml;base64,{empty}"'

    return _IMG.sub(swap, html), order


def placements(document) -> dict[int, Placement]:
    """Figure number (``data-pdf-figure``) -> where WeasyPrint's rendered ``document`` put its image."""
    from weasyprint.formatting_structure import boxes
    from weasyprint.layout.replaced import replacedbox_layout

    out: dict[int, Placement] = {}
    for index, page in enumerate(document.pages):
        for box in page._page_box.descendants():
            if not isinstance(box, boxes.ReplacedBox) or box.element is None:
                continue
            mark = box.element.get(_MARK)
            if mark is None:
                continue
            width, height, x, y = replacedbox_layout(box)  # as WeasyPrint would draw it (object-fit)
            out[int(mark)] = Placement(index, float(x), float(y), float(width), float(height))
    return out


class FigureForms:
    """The figure PDFs as Form XObjects of a new :class:`pypdf.PdfWriter` (each figure's first page:
    its content stream copied, not re-parsed; its resources cloned), ready to draw on pages that
    :meth:`stamp` appends; built while WeasyPrint lays the text out (:func:`write_pdf`)."""

    def __init__(self, figures: list[Path]):
        from pypdf import PdfReader, PdfWriter
        from pypdf.generic import ArrayObject, DecodedStreamObject, FloatObject, NameObject

        self.writer = PdfWriter()
        self.forms = []  # (reference, media box) per figure
        for path in figures:
            page = PdfReader(path).pages[0]
            box = page.mediabox
            form = DecodedStreamObject()
            form.set_data(page.get_contents().get_data())
            form.update({NameObject("/Type"): NameObject("/XObject"), NameObject("/Subtype"): NameObject("/Form"),
                         NameObject("/BBox"): ArrayObject(FloatObject(v) for v in
                                                          (box.left, box.bottom, box.right, box.top)),
                         NameObject("/Resources"): page["/Resources"].get_object().clone(self.writer)})
            self.forms.append((self.writer._add_object(form.flate_encode()), box))

    def stamp(self, pdf: bytes, where: dict[int, Placement], page_heights) -> bytes:
        """``pdf`` (WeasyPrint's) with figure ``n`` drawn into rectangle ``where[n]`` of its page.

        ``page_heights``: each page's height [CSS px] (WeasyPrint's y axis points down from the top
        of the page, PDF's up from the bottom). The page's own content is wrapped in q/Q and the
        figures are drawn after it; outlines, links, named destinations, language and metadata are
        WeasyPrint's.
        """
        from pypdf import PdfReader
        from pypdf.generic import ArrayObject, DecodedStreamObject, DictionaryObject, NameObject

        writer = self.writer
        reader = PdfReader(io.BytesIO(pdf))
        writer.append(reader)  # pages with their links, the outline, the named destinations
        for key in ("/Lang", "/ViewerPreferences", "/PageMode", "/MarkInfo"):
            if key in reader.root_object:
                writer.root_object[NameObject(key)] = reader.root_object[key].clone(writer)
        if reader.metadata:
            writer.add_metadata(dict(reader.metadata))

        def content(data: bytes):
            stream = DecodedStreamObject()
            stream.set_data(data)
            return writer._add_object(stream)

        by_page: dict[int, list[int]] = {}
        for n in sorted(where):
            by_page.setdefault(where[n].page, []).append(n)
        push = content(b"q\n")
        for index, numbers in by_page.items():
            page = writer.pages[index]
            resources = DictionaryObject(page["/Resources"].get_object())  # the page's own (WeasyPrint shares one)
            xobjects = DictionaryObject(resources.get("/XObject", DictionaryObject()).get_object())
            draw = [b"Q\n"]
            for n in numbers:
                ref, box = self.forms[n]
                name = f"/SkFigure{n}"
                xobjects[NameObject(name)] = ref
                place = where[n]
                sx = place.width * _PT_PER_PX / float(box.width)
                sy = place.height * _PT_PER_PX / float(box.height)
                tx = place.x * _PT_PER_PX - sx * float(box.left)
                ty = (page_heights[index] - place.y - place.height) * _PT_PER_PX - sy * float(box.bottom)
                draw.append(f"q {sx:.6f} 0 0 {sy:.6f} {tx:.4f} {ty:.4f} cm {name} Do Q\n".encode("ascii"))
            resources[NameObject("/XObject")] = xobjects
            page[NameObject("/Resources")] = resources
            contents = page.raw_get("/Contents")
            page[NameObject("/Contents")] = ArrayObject(
                [push, *(contents if isinstance(contents, ArrayObject) else [contents]), content(b"".join(draw))])
        # the figures' Type 3 fonts repeat the same glyph procedures (each matplotlib PDF embeds its
        # own subset of DejaVu Sans): merged, the shipped report is 1.5 MB instead of 3.2 (0.07 s);
        # this also drops the forms of figures that had no box
        writer.compress_identical_objects()
        out = io.BytesIO()
        writer.write(out)
        return out.getvalue()


def _layout(html: str, base: str, fallback: str) -> tuple[bytes, dict[int, Placement], list[float]]:
    """WeasyPrint's PDF of ``html``, where its figure boxes are, its page heights [CSS px]; if the
    box tree cannot be read, the PDF of ``fallback`` (every figure drawn from its SVG) and no boxes."""
    import weasyprint

    document = weasyprint.HTML(string=html, base_url=base).render()
    try:
        where = placements(document)
    except (AttributeError, ImportError, TypeError) as error:  # WeasyPrint's box tree is not public API
        logger.warning("WeasyPrint's layout boxes not readable (%s): drawing every figure from its SVG", error)
        document, where = weasyprint.HTML(string=fallback, base_url=base).render(), {}
    return document.write_pdf(), where, [page.height for page in document.pages]


def _in_child(function, *args):
    """``function(*args)`` in a forked child process, returned through a pipe, and a callable that
    waits for the result (re-raising the child's exception); without fork, called right here."""
    import os
    import pickle

    if not hasattr(os, "fork"):
        result = function(*args)
        return lambda: result
    read, write = os.pipe()
    child = os.fork()
    if child == 0:  # the child: compute, send, leave without Python's exit handlers
        os.close(read)
        try:
            payload = pickle.dumps((True, function(*args)))
        except BaseException as error:  # sent to the parent, which raises it
            payload = pickle.dumps((False, error))
        with os.fdopen(write, "wb") as pipe:
            pipe.write(payload)
        os._exit(0)
    os.close(write)

    def wait():
        with os.fdopen(read, "rb") as pipe:
            data = pipe.read()
        os.waitpid(child, 0)
        ok, value = pickle.loads(data) if data else (False, RuntimeError("the layout process died"))
        if not ok:
            raise value
        return value

    return wait


def _cache_language_fallback() -> None:
    """pyphen rebuilds a dict of all its languages on every call of ``language_fallback``, which
    WeasyPrint calls for every line of ``lang="en"`` text (~0.15 s for the report): cache it."""
    import functools

    import pyphen

    if not hasattr(pyphen.language_fallback, "cache_info"):
        pyphen.language_fallback = functools.lru_cache(maxsize=None)(pyphen.language_fallback)


def write_pdf(html_path, pdf_path, figures: Iterable = ()) -> None:
    """Render the report's HTML file ``html_path`` to PDF ``pdf_path``, atomically.

    ``figures``: the figure PDFs (or directories of them) to stamp in (:func:`figure_pdfs`); the
    figures without one, and all of them when ``figures`` is empty, are drawn by WeasyPrint
    from their SVG. Where the OS can fork, WeasyPrint lays the document out in a child process
    while this one prepares the figures (the PDF job is the pipeline's last: the second core is free).
    """
    import weasyprint  # noqa: F401  (imported once, before the fork)

    _cache_language_fallback()
    html = Path(html_path).read_text(encoding="utf-8")
    # the page script only checks figure loading in browsers; WeasyPrint ignores scripts anyway
    html = re.sub(r"<script\b.*?</script>", "", html, flags=re.S)
    swapped, order = swap_figures(html, figure_pdfs(figures))
    base = str(Path(html_path).parent)
    if not order:
        pdf, _, _ = _layout(html, base, html)
        write_bytes(pdf_path, pdf)
        return
    layout = _in_child(_layout, swapped, base, html)
    forms = FigureForms(order)
    pdf, where, heights = layout()
    # counted in swapped (one img per figure, as in html, but ~30x shorter: the figures' SVGs are out)
    logger.info("%d figures stamped from their PDFs, %d drawn from their SVGs, %d not displayed",
                len(where), len(_IMG.findall(swapped)) - len(order), len(order) - len(where))
    write_bytes(pdf_path, forms.stamp(pdf, where, heights) if where else pdf)
