"""The validation report as a reader meets it: HTML in headless Chromium, the PDF's text.

Inputs are built in a temporary directory from small synthetic RAO tables (not the pipeline):
one reconstructed AMECRC-like hull in the figure order (Figures 4-9, no tank data) and Wigley III
with Journee's shipped Fn 0 data (body plan Figure 10, RAOs Figures 11-16); Figure S1, the
sectional validation, is drawn from the shipped Vugts (1968) data.
"""

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from chromium import dump_dom  # tests/chromium.py
from seakeeping.report.figures import rao_figure, save_svg, sectional_validation_figure
from seakeeping.report.html import build_context, tank_data, write_html, write_pdf
from seakeeping.validation.experiments import experiments_at
from seakeeping.validation.metrics import summary, validation_metrics
from seakeeping.validation.reference import VUGTS1968_PATH, read_vugts1968

ROOT = Path(__file__).resolve().parent.parent
WIGLEY_DATA = ROOT / "data/experiments/wigley-III_fn-0.000_journee1992.csv"
VUGTS_DATA = VUGTS1968_PATH
G = 9.81  # [m/s^2]


def synthetic_raos(length, f_range, f_n):
    """A damped-oscillator-shaped RAO table with the conventions.md columns."""
    f = np.linspace(*f_range, 60)
    omega = 2 * np.pi * f
    r = f / f_n
    h = 1 / np.sqrt((1 - r**2) ** 2 + (0.3 * r) ** 2)
    return pd.DataFrame({"frequency_hz": f, "omega": omega, "omega_e": omega,
                         "wavelength_over_L": 2 * np.pi * G / (omega**2 * length),
                         "heave": h, "heave_phase_deg": 0.0, "pitch": 0.9 * h, "pitch_phase_deg": 0.0,
                         "accel": omega**2 * h, "accel_nd": omega**2 * h * length / G})


def placeholder_svg(path, text):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(3, 2))
    ax.plot([0, 1], [0, 1])
    ax.set_title(text)
    save_svg(fig, path)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("report")
    config = {
        "g": G, "sections": 41, "terms": 7, "theory": "stf", "transom": True, "frequencies": 60,
        "report": {"title": "Test report", "x_axis": "frequency_hz", "tested_range_hz": [0.6, 1.4],
                   "figure_order": ["amecrc-03"], "first_figure_number": 4},
        # the shipped config's two groups: AMECRC (body plans in Figure 2), Wigley (body plans in its section)
        "groups": {"amecrc": {"title": "RAOs", "tested_range_hz": [0.6, 1.4]},
                   "wigley": {"title": "Wigley validation", "bodyplans": "section"}},
        "hulls": {
            "amecrc-03": {"title": "AMECRC model #03", "source": "reconstructed from principal particulars",
                          "group": "amecrc", "length": 1.6, "froude": [0.285, 0.57], "frequency_hz": [0.3, 2.0],
                          "experiments": []},
            # the title's markup must be escaped, not interpreted
            "wigley-III": {"title": "Wigley III <Journee & co>", "source": "published lines", "group": "wigley",
                           "length": 3.0, "froude": [0.0, 0.2], "frequency_hz": [0.41, 1.15],
                           "experiments": [str(WIGLEY_DATA)]},
        },
    }
    figures = tmp / "figures"
    tables, sidecars = [], []
    for hull, entry in config["hulls"].items():
        placeholder_svg(figures / hull / "bodyplan.svg", f"{hull} body plan")
        placeholder_svg(figures / hull / "lewis_fit.svg", f"{hull} Lewis fit")
        for fn in entry["froude"]:
            raos = synthetic_raos(entry["length"], entry["frequency_hz"], 0.8)
            tank, _ = experiments_at(entry["experiments"], fn, hull=hull, length=entry["length"], g=G)
            for q in ("heave", "pitch", "accel"):
                save_svg(rao_figure(raos, q, tank, length=entry["length"], g=G),
                         figures / hull / f"fn-{fn:.3f}_{q}.svg")
            tables.append(validation_metrics(raos, tank, hull=hull, froude=fn, length=entry["length"], g=G))
            sidecars.append({"hull": hull, "froude": fn, "title": entry["title"], "diagnostics": [
                {"kind": "lewis_fallback", "message": f"section 41 of {hull}: sigma outside the Lewis range",
                 "where": {"section": 41}}],
                "provenance": {"version": "0.1.0", "git_commit": "abc123", "config_hash": "f" * 64}})
    # results/particulars.csv layout (seakeeping.geometry.particulars_table)
    particulars = pd.DataFrame({"hull": ["amecrc-03", "wigley-III"],
                                "lines": ["reconstructed from principal particulars", "published lines"],
                                "displacement_published_kg": [11.454, 78.0],
                                "displacement_computed_kg": [11.454, 77.922],
                                "displacement_deviation_percent": [0.0, -0.1],
                                "cb_published": [0.447, np.nan], "cb_computed": [0.4471, 0.4622],
                                "cb_deviation_percent": [0.02, np.nan]})
    sectional = figures / "sections" / "vugts1968_semicircle.svg"
    save_svg(sectional_validation_figure(read_vugts1968(VUGTS_DATA), terms=config["terms"]), sectional)
    tank, unused = tank_data(config)
    context = build_context(config, summary=summary(tables), particulars=particulars, figures_dir=figures,
                            sidecars=sidecars, tank=tank, extra_warnings=unused,
                            provenance={"version": "0.1.0", "git_commit": "abc123", "config_hash": "e" * 64},
                            sections_figure=sectional)
    html, pdf = tmp / "validation.html", tmp / "validation.pdf"
    write_html(html, context)
    write_pdf(html, pdf, [figures])  # each figure's PDF (save_svg writes it beside the SVG) stamped in
    return {"html": html, "pdf": pdf, "context": context, "tmp": tmp, "figures": figures}


def captions(context):
    from seakeeping.report.html import group_figures

    figs = [context["bodyplans"], context["lewis"], *group_figures(context)]
    return {f.number: f.caption for f in figs}


def test_figures_numbered_in_the_papers_order(report):
    caps = captions(report["context"])
    assert sorted(caps) == list(range(2, 17))
    assert caps[4].startswith("AMECRC model #03 Heave RAO at Fn = 0.285.")
    assert caps[5].startswith("AMECRC model #03 Pitch RAO at Fn = 0.285.")
    assert caps[6].startswith("AMECRC model #03 Non-dimensional vertical acceleration at Fn = 0.285.")
    assert caps[7].startswith("AMECRC model #03 Heave RAO at Fn = 0.57.")
    assert "body plan" in caps[10]
    assert caps[11].startswith("Wigley III <Journee & co> Heave RAO at Fn = 0.")
    for n in range(4, 10):
        assert "reconstructed from principal particulars" in caps[n]
        assert "No tank data available." in caps[n]
    assert "Tank data: Journee (1992)." in caps[11] and "Tank data" in caps[12]
    assert "No tank data available." in caps[13]  # Journee measured no accelerations
    assert "No tank data available." in caps[14]  # Fn 0.2


def test_html_is_self_contained_and_escaped(report):
    text = report["html"].read_text()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", text)
    sources = re.findall(r'<img src="([^"]*)"', text)
    # Figures 2-16 and S1, Figure 2 with one panel per hull of the figure order (here one)
    assert len(sources) == report["context"]["figure_count"] == 16
    assert all(s.startswith("data:image/svg+xml;base64,") for s in sources)
    assert "Wigley III &lt;Journee &amp; co&gt;" in text and "<Journee &" not in text
    assert "lewis_fallback" in text
    assert "78 / 77.92 (-0.10 %)" in text and "— / 0.4622" in text  # published / computed (deviation)




def test_html_in_headless_chromium(report, tmp_path):
    run = dump_dom(report["html"], tmp_path)
    assert run.returncode == 0, run.stderr[-2000:]
    dom = run.stdout
    loaded = re.search(r'data-figures-loaded="(\d+)/(\d+)"', dom)
    assert loaded, "the page script did not run (no data-figures-loaded)"
    assert loaded.group(1) == loaded.group(2) == str(report["context"]["figure_count"])
    errors = re.search(r'data-page-errors="(\d+)"', dom).group(1)
    listed = re.search(r'<pre id="page-errors">(.*?)</pre>', dom, re.S).group(1)
    assert errors == "0", listed
    console = [line for line in run.stderr.splitlines() if "CONSOLE" in line]
    assert not console, console


def test_pdf_has_every_figure_number_and_caption(report):
    from pypdf import PdfReader

    reader = PdfReader(report["pdf"])
    text = " ".join(page.extract_text() for page in reader.pages)
    flat = re.sub(r"\s+", " ", text)
    for number, caption in captions(report["context"]).items():
        assert f"Figure {number}." in flat
        assert re.sub(r"\s+", " ", caption) in flat, caption
    assert "reconstructed from principal particulars" in flat


def test_sectional_validation_before_the_raos_outside_the_papers_numbering(report):
    sectional = report["context"]["sectional"]
    assert sectional.number == "S1"  # Figures 2-16 keep the paper's numbers (test above)
    assert "M = 7 multipole terms" in sectional.caption and "Vugts (1968)" in sectional.caption
    text = report["html"].read_text()
    heading, figure, raos = (text.index(s) for s in (
        '<h2 id="sections">3. Sectional method validation</h2>', 'id="figure-S1"', '<h2 id="group-amecrc">4. RAOs: Figures 4&ndash;9'))
    assert text.index('id="figure-3"') < heading < figure < raos
    from pypdf import PdfReader

    flat = re.sub(r"\s+", " ", " ".join(page.extract_text() for page in PdfReader(report["pdf"]).pages))
    assert "Figure S1. " + re.sub(r"\s+", " ", sectional.caption) in flat
    assert "3. Sectional method validation" in flat


def test_repeated_diagnostics_are_one_row_with_their_sections():
    from seakeeping.report.html import warnings_from_sidecars

    trunc = [{"kind": "multipole_truncation", "message": f"section {i}: not converged",
              "where": {"section_index": i}} for i in (0, 1, 2, 6, 8, 9)]
    froude = {"kind": "froude_number", "message": "Fn = 0.570 is above 0.4", "where": {}}
    rows = warnings_from_sidecars([{"hull": "h", "title": "Hull", "froude": 0.57,
                                    "diagnostics": [*trunc, froude]}])
    assert [r["kind"] for r in rows] == ["multipole_truncation", "froude_number"]
    # 0-based section_index -> section numbers 1 = bow
    assert rows[0]["message"] == "6 cases on sections 1-3, 7, 9-10; first: section 0: not converged"
    assert rows[1]["message"] == "Fn = 0.570 is above 0.4"


def test_tank_data_at_an_uncomputed_speed_is_a_warning():
    config = {"g": G, "hulls": {"wigley-III": {"title": "Wigley III", "length": 3.0, "froude": [0.2],
                                               "experiments": [str(WIGLEY_DATA)]}}}
    tank, warnings = tank_data(config)
    assert tank == {}
    assert len(warnings) == 1 and warnings[0]["kind"] == "tank_data_unused"
    assert "Fn = 0" in warnings[0]["message"] and str(WIGLEY_DATA) in warnings[0]["message"]


def test_tank_data_split_by_quantity():
    config = {"g": G, "hulls": {"wigley-III": {"title": "Wigley III", "length": 3.0, "froude": [0.0],
                                               "experiments": [str(WIGLEY_DATA)]}}}
    tank, warnings = tank_data(config)
    # Journee's motions give phases too: <quantity>_phase lists the files (the phase panels, report.rao)
    assert tank == {("wigley-III", "0.000"): {"heave": ["Journee (1992)"], "pitch": ["Journee (1992)"],
                                              "heave_phase": ["Journee (1992)"], "pitch_phase": ["Journee (1992)"]}}
    assert warnings == []


def test_toc_links_every_section_and_pdf_has_bookmarks(tmp_path):
    """Issue 12, item 6: a linked table of contents of every <h2 id>, before the first section, and
    PDF bookmarks for the same sections; table rows are kept whole across pages (CSS)."""
    from seakeeping.report.toc import add_toc

    page = ('<html><head><style>#toc h2.toc-title { bookmark-level: none; }</style></head><body><h1>T</h1><p>x</p>'
            '<h2 id="summary">1. Summary</h2><p>a</p><h2 id="hulls">2. Hulls &amp; <em>data</em></h2><p>b</p></body></html>')
    out = add_toc(page)
    assert out.index('<nav id="toc">') < out.index('<h2 id="summary">')
    assert '<li><a href="#summary">1. Summary</a></li><li><a href="#hulls">2. Hulls &amp; data</a></li>' in out
    assert add_toc("<p>no sections</p>") == "<p>no sections</p>"
    import pypdf
    import weasyprint

    (tmp_path / "r.html").write_text(out, encoding="utf-8")
    weasyprint.HTML(filename=str(tmp_path / "r.html")).write_pdf(tmp_path / "r.pdf")
    top, nested = pypdf.PdfReader(tmp_path / "r.pdf").outline
    assert top.title == "T" and [item.title for item in nested] == ["1. Summary", "2. Hulls & data"]
    # the template keeps table rows whole and gives the contents heading no bookmark
    from seakeeping.report.html import _environment

    source = _environment().loader.get_source(_environment(), "validation.html.j2")[0]
    assert "tr { break-inside: avoid;" in source and "bookmark-level: none" in source


def test_rao_captions_name_the_warnings_of_their_hull_and_speed():
    """Issue 12, item 6: Fn above the range, Lewis fallbacks ... in the caption of the figure."""
    from seakeeping.report.captions import add_caption_warnings
    from seakeeping.report.html import Figure

    sidecars = [{"hull": "h", "froude": 0.57, "diagnostics": [
        {"kind": "froude_number", "message": "m"}, {"kind": "lewis_fallback", "message": "a"},
        {"kind": "lewis_fallback", "message": "b"}]}, {"hull": "h", "froude": 0.285, "diagnostics": []}]
    fast = Figure(5, "Heave at Fn = 0.57.", "", "figure-5", "h", 0.57, "heave")
    slow = Figure(4, "Heave at Fn = 0.285.", "", "figure-4", "h", 0.285, "heave")
    plan = Figure(2, "Body plan.", "", "figure-2", "h", kind="geometry")
    context = {"numbered": [slow, fast], "wigley": [{"hull": "h", "figures": [plan, fast]}], "title": "T"}
    add_caption_warnings(context, sidecars)
    expected = ("Heave at Fn = 0.57. Warnings: Fn above the range strip theory is validated for; "
                "Lewis fallback (2 cases) (details in the Warnings section).")
    assert [f.caption for f in context["numbered"]] == ["Heave at Fn = 0.285.", expected]
    assert [f.caption for f in context["wigley"][0]["figures"]] == ["Body plan.", expected]


def test_series_prose_only_for_the_configured_series():
    """Issue 12, item 1: a one-hull own-design config gets no AMECRC/Wigley text and '1 hull'; the
    series' text is the shipped groups' (tests/test_report_groups.py), the tested range sentence
    names the groups that have one."""
    from seakeeping.report.html import prose_context

    own = {"hulls": {"my-hull": {"source": "own design"}}}
    assert prose_context(own) == {"hull_count_text": "1 hull", "any_reconstructed": False, "tested_ranges": []}
    shipped = {"groups": {"amecrc": {"title": "AMECRC", "tested_range_hz": [0.6, 1.4]}, "wigley": {}},
               "hulls": {"amecrc-01": {"group": "amecrc", "source": "reconstructed from principal particulars"},
                         "wigley-III": {"group": "wigley"}, "wigley-I": {"group": "wigley"}}}
    assert prose_context(shipped) == {"hull_count_text": "3 hulls", "any_reconstructed": True,
                                      "tested_ranges": [{"where": "AMECRC", "range": "0.6–1.4"}]}


# The PDF report with the figures' own PDFs stamped into their boxes (seakeeping.report.pdf).


def _stamped_layout(report):
    """(figure PDFs in box order, {box: Placement}, {box: figure label}, page heights [px]) of the
    report's HTML, laid out again as write_pdf lays it out."""
    import weasyprint

    from seakeeping.report.pdf import figure_pdfs, placements, swap_figures

    html = report["html"].read_text(encoding="utf-8")
    swapped, order = swap_figures(html, figure_pdfs([report["figures"]]))
    labels = {int(n): label for n, label in
              re.findall(r'<img\b[^>]*data-pdf-figure="(\d+)"[^>]*alt="Figure ([^ ]+)\. ', swapped)}
    document = weasyprint.HTML(string=swapped, base_url=str(report["tmp"])).render()
    return order, placements(document), labels, [page.height for page in document.pages]


def _pdftotext_words(path, page=None):
    """[(word, xMin, yMin, xMax, yMax)] [pt, from the top left] of one page (1-based) by Poppler's pdftotext."""
    pdftotext = shutil.which("pdftotext")
    if pdftotext is None:
        pytest.skip("Poppler's pdftotext is not installed (apt-get install poppler-utils; .ci/run installs it)")
    pages = ["-f", str(page), "-l", str(page)] if page else []
    out = subprocess.run([pdftotext, *pages, "-bbox", str(path), "-"], capture_output=True, text=True,
                         check=True).stdout
    return [(html_unescape(w), *map(float, box)) for *box, w in re.findall(
        r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">(.*?)</word>', out)]


def html_unescape(text):
    import html

    return html.unescape(text)


def test_pdf_stamps_every_figure_into_its_box(report):
    """Every figure comes from its own PDF (none fell back to WeasyPrint's SVG drawing), on the page
    of its caption, and each of its words lies where the box's scale + translate puts it: read by
    Poppler (a second PDF reader) in the report and in the figure's own PDF."""
    from pypdf import PdfReader

    order, where, labels, heights = _stamped_layout(report)
    assert len(order) == len(where) == len(labels) == report["context"]["figure_count"] == 16
    reader = PdfReader(report["pdf"])
    for n, place in where.items():
        page_text = reader.pages[place.page].extract_text()
        assert f"Figure {labels[n]}." in page_text, (n, labels[n], place.page)
        figure_page = PdfReader(order[n]).pages[0]
        width, height = float(figure_page.mediabox.width), float(figure_page.mediabox.height)
        sx, sy = 0.75 * place.width / width, 0.75 * place.height / height  # [pt of the page per pt of the figure]
        on_page = _pdftotext_words(report["pdf"], place.page + 1)
        words = _pdftotext_words(order[n])
        assert words, order[n]
        for word, x0, y0, x1, y1 in words:
            expected = (0.75 * place.x + sx * x0, 0.75 * place.y + sy * y0)
            # 0.5 pt: Poppler rounds glyph boxes to ~0.01 pt; the figure's own size differs from its
            # SVG's by < 0.03 pt (matplotlib's tight bounding box per backend), scaled away here
            assert any(w == word and abs(a - expected[0]) < 0.5 and abs(b - expected[1]) < 0.5
                       for w, a, b, _, _ in on_page), (labels[n], word, expected)
            # inside the box [pt] (the figure's words never leave its canvas)
            assert 0.75 * place.x - 0.5 <= expected[0] <= 0.75 * (place.x + place.width) + 0.5
            assert 0.75 * place.y - 0.5 <= expected[1] <= 0.75 * (place.y + place.height) + 0.5


def test_pdf_keeps_links_bookmarks_and_vector_figures(report, tmp_path):
    """Stamping keeps WeasyPrint's bookmarks (one per section) and the contents' links (each to the
    page of its section); no figure is a bitmap; the file stays within 1.6 x the SVG-drawn PDF."""
    from pypdf import PdfReader

    reader = PdfReader(report["pdf"])
    html = report["html"].read_text(encoding="utf-8")
    sections = re.findall(r'<li><a href="#([^"]+)">([^<]+)</a></li>', html)
    assert len(sections) >= 8
    top, nested = reader.outline
    level2 = [item.title for item in nested if not isinstance(item, list)]  # lists: the h3 under each
    assert level2 == [html_unescape(title) for _, title in sections]
    targets = {}
    for annot in reader.pages[0].get("/Annots") or []:
        annot = annot.get_object()
        action = annot.get("/A") or {}
        dest = annot.get("/Dest") or action.get("/D")
        if dest is not None:
            array = reader.named_destinations[dest] if isinstance(dest, str) else dest
            page = array.page if hasattr(array, "page") else array[0]
            targets[len(targets)] = reader.get_page_number(page.get_object() if hasattr(page, "get_object") else page)
    assert len(targets) == len(sections)
    for (anchor, title), page in zip(sections, targets.values()):
        assert html_unescape(title) in re.sub(r"\s+", " ", reader.pages[page].extract_text()), (anchor, page)
    for page in reader.pages:  # figures stay vector: no image XObject anywhere
        for form in (page["/Resources"].get("/XObject") or {}).values():
            assert form.get_object()["/Subtype"] == "/Form"
    drawn = tmp_path / "svg-drawn.pdf"
    write_pdf(report["html"], drawn)  # no figure PDFs: WeasyPrint draws every SVG
    flat = re.sub(r"\s+", " ", " ".join(p.extract_text() for p in PdfReader(drawn).pages))
    assert all(re.sub(r"\s+", " ", c) in flat for c in captions(report["context"]).values())
    # each matplotlib PDF embeds its own Type 3 subset of DejaVu Sans; merged duplicates leave 0.94 x
    # the SVG-drawn size here (0.7 x for the shipped report), 1.84 x without the merge: 1.2 x catches that
    assert report["pdf"].stat().st_size <= 1.2 * drawn.stat().st_size


def test_pdf_figures_match_by_content_never_by_name(tmp_path):
    """A figure PDF is used only for the SVG it was drawn with (SHA-256 of the SVG's bytes): an SVG
    changed after its PDF is drawn by WeasyPrint instead; the HTML job's own figures (inline_svg)
    find theirs by the hash in the file name."""
    import base64

    import matplotlib.pyplot as plt

    from seakeeping.report.figures import figure_pdf_path, inline_svg, write_inline_pdfs
    from seakeeping.report.pdf import figure_pdfs, swap_figures

    write_inline_pdfs(tmp_path / "earlier")  # figures an earlier test drew inline and left pending
    placeholder_svg(tmp_path / "a.svg", "figure a")
    uri = "data:image/svg+xml;base64," + base64.b64encode((tmp_path / "a.svg").read_bytes()).decode()
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.set_title("inline figure")
    inline = inline_svg(fig)
    written = write_inline_pdfs(tmp_path / "inline")
    html = f'<p><img src="{uri}" alt="a"></p><p><img src="{inline}" alt="b"></p>'
    swapped, order = swap_figures(html, figure_pdfs([tmp_path]))
    assert order == [figure_pdf_path(tmp_path / "a.svg"), *[p for p in written if p.stem in
                                                            {k for k in figure_pdfs([tmp_path / "inline"])}]]
    assert swapped.count('data-pdf-figure="') == 2 and uri not in swapped and inline not in swapped
    with open(tmp_path / "a.svg", "ab") as changed:
        changed.write(b"<!-- edited after its PDF -->\n")
    swapped, order = swap_figures(html, figure_pdfs([tmp_path / "a.pdf"]))
    assert order == [] and swapped == html


def test_pdf_draws_every_figure_itself_when_the_layout_boxes_are_unreadable(report, tmp_path, monkeypatch):
    """WeasyPrint's box tree is not public API: if it changes, the PDF is still complete (every
    figure drawn from its SVG; its axis label is then WeasyPrint's text), not a PDF of empty boxes."""
    from pypdf import PdfReader

    import seakeeping.report.pdf as pdf

    def unreadable(document):
        raise AttributeError("'Page' object has no attribute '_page_box'")

    monkeypatch.setattr(pdf, "placements", unreadable)
    out = tmp_path / "fallback.pdf"
    pdf.write_pdf(report["html"], out, [report["figures"]])
    reader = PdfReader(out)
    flat = re.sub(r"\s+", " ", " ".join(p.extract_text() for p in reader.pages))
    assert all(re.sub(r"\s+", " ", c) in flat for c in captions(report["context"]).values())
    assert flat.count("Wave frequency f [Hz]") == 12  # the RAO figures' x axis, drawn by WeasyPrint
    assert not any("/SkFigure0" in (p["/Resources"].get("/XObject") or {}) for p in reader.pages)


def test_inline_figure_pdfs_written_by_a_child_while_drawing(tmp_path):
    """The HTML job's own figures (start_inline_pdfs, then inline_svg per figure): each PDF is
    written, named by its SVG's hash, and matches that SVG's canvas; a figure the child fails to
    write is an error of the job, not a missing file found later."""
    import base64
    import hashlib

    import matplotlib.pyplot as plt
    from pypdf import PdfReader

    from seakeeping.report import figures

    figures.start_inline_pdfs(tmp_path / "inline")
    uris = []
    for k in range(3):
        fig, ax = plt.subplots(figsize=(2 + k, 2))
        ax.set_xlabel(f"inline axis {k} [m]")
        uris.append(figures.inline_svg(fig))
    paths = figures.write_inline_pdfs(tmp_path / "inline")
    for uri, path in zip(uris, paths):
        svg = base64.b64decode(uri.split(",", 1)[1])
        assert path.name == hashlib.sha256(svg).hexdigest() + ".pdf"
        width = float(re.search(rb'width="([\d.]+)pt"', svg).group(1))
        assert abs(float(PdfReader(path).pages[0].mediabox.width) - width) < 0.01  # [pt]: one bounding box, both formats; far below a visible difference, above both files' rounding
    assert [f"inline axis {k} [m]" in PdfReader(p).pages[0].extract_text() for k, p in enumerate(paths)] == [True] * 3

    figures.start_inline_pdfs(tmp_path / "broken")
    fig, ax = plt.subplots()
    (tmp_path / "broken").rmdir()
    (tmp_path / "broken").write_text("not a directory")  # the child cannot write into it
    figures.inline_svg(fig)
    with pytest.raises((RuntimeError, OSError)):
        figures.write_inline_pdfs(tmp_path / "elsewhere")
